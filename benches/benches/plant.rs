//! Plant doStep in process: `IsolatedPlant::step` over h = 1 ms with the default tolerances
//! (1e-10/1e-10) plus `outputs` (what the FMU's doStep computes), under the band-limited random
//! excitation, for each damper model.

use benches::{damper, excitation, plant};
use criterion::{criterion_group, criterion_main, Criterion};
use semiactive::plant::{PlantInputs, PlantOutputs};
use std::hint::black_box;

fn plant_step(c: &mut Criterion) {
    let ag = excitation(60.0);
    let mut g = c.benchmark_group("plant_step_1ms");
    for name in ["none", "lugre", "bouc_wen"] {
        let mut p = plant(damper(name));
        let v = 0.5 * p.config.v_max;
        let mut out = PlantOutputs::zeros(p.stories());
        let mut scratch = vec![0.0; p.dim()];
        let mut k = 0usize;
        g.bench_function(name, |b| {
            b.iter(|| {
                let u = PlantInputs {
                    ag: ag[k % ag.len()],
                    v,
                    f_act: 0.0,
                };
                k += 1;
                p.step(&u, 1e-3).unwrap();
                p.outputs(&u, &mut out, &mut scratch);
                black_box(out.f)
            })
        });
        let s = p.stats();
        eprintln!("plant_step_1ms/{name}: integrator stats after the run: {s:?}");
    }
    g.finish();
}

criterion_group!(benches, plant_step);
criterion_main!(benches);
