//! Controller doStep in process (N = 4): `MrDamperController::outputs` at a sample then
//! `advance` over h = 1 ms, for each force law with the adaptive inverse, on inputs recorded from
//! the plant's response to the band-limited random excitation. Target: <= 1 us per sample.

use benches::{controller, excitation, four_story, recorded_samples};
use criterion::{criterion_group, criterion_main, Criterion};
use semiactive::controller::{ControllerOutputs, ForceLaw};
use semiactive::voltage::VoltageLaw;
use std::hint::black_box;

fn controller_step(c: &mut Criterion) {
    let samples = recorded_samples(&excitation(20.0));
    let mut g = c.benchmark_group("controller_step_n4");
    for (name, law) in [
        ("none", ForceLaw::None),
        ("bilinear_hinf", ForceLaw::BilinearHinf),
        ("lqr", ForceLaw::Lqr),
    ] {
        let mut ctrl = controller(four_story(), law, VoltageLaw::AdaptiveInverse);
        let mut out = ControllerOutputs::default();
        let mut k = 0usize;
        g.bench_function(format!("{name}+adaptive_inverse"), |b| {
            b.iter(|| {
                let s = &samples[k % samples.len()];
                k += 1;
                let u = s.inputs();
                ctrl.outputs(&u, &mut out);
                ctrl.advance(&u, out.v, 1e-3);
                black_box(out.v)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, controller_step);
criterion_main!(benches);
