//! A master's step (fmi2SetReal of the inputs, fmi2DoStep, fmi2GetReal) allocates nothing:
//! a counting global allocator sees no allocation on this thread during 2000 steps.

mod common;
use common::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        COUNT.with(|c| c.set(c.get() + 1));
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        COUNT.with(|c| c.set(c.get() + 1));
        System.realloc(p, l, n)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn do_step_does_not_allocate() {
    for damper in [0, 1, 2] {
        let p = instantiate(&format!("alloc-{damper}"));
        assert_eq!(p.set_int("damperModel", damper), 0);
        if damper == 2 {
            assert_eq!(p.set("vMax", 2.25), 0);
        }
        p.init();
        let (ag_vr, v_vr, x_vr) = (p.vr("ag"), p.vr("v"), p.vr("x[1]"));
        let before = COUNT.with(|c| c.get());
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
        let after = COUNT.with(|c| c.get());
        assert!(x != 0.0);
        assert_eq!(
            after - before,
            0,
            "damperModel {damper}: {} allocations in 2000 steps",
            after - before
        );
    }
}
