//! A master's step (fmi2SetReal of the inputs, fmi2DoStep, fmi2GetReal) allocates nothing:
//! a counting global allocator sees no allocation on this thread during 2000 steps.

mod common;
use common::*;

#[global_allocator]
static GLOBAL: fmi2_export::testing::CountingAllocator = fmi2_export::testing::CountingAllocator;

#[test]
fn do_step_does_not_allocate() {
    for damper in [0, 1, 2] {
        let p = Plant::instantiate(&format!("alloc-{damper}"));
        assert_eq!(p.set_int("damperModel", damper), 0);
        if damper == 2 {
            assert_eq!(p.set("vMax", 2.25), 0);
        }
        p.init();
        let (ag_vr, v_vr, x_vr) = (p.vr("ag"), p.vr("v"), p.vr("x[1]"));
        let before = fmi2_export::testing::allocations();
        let mut x = 0.0;
        for k in 0..2000 {
            unsafe {
                let (a, v) = (ag(k), v(k));
                isolated_structure::fmi2SetReal(p.c, &ag_vr, 1, &a);
                isolated_structure::fmi2SetReal(p.c, &v_vr, 1, &v);
                assert_eq!(
                    isolated_structure::fmi2DoStep(p.c, k as f64 * 1e-3, 1e-3, 1),
                    0
                );
                isolated_structure::fmi2GetReal(p.c, &x_vr, 1, &mut x);
            }
        }
        let after = fmi2_export::testing::allocations();
        assert!(x != 0.0);
        assert_eq!(
            after - before,
            0,
            "damperModel {damper}: {} allocations in 2000 steps",
            after - before
        );
    }
}
