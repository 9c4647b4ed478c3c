//! The built-in excitations' samples: what the GroundMotion FMU computes at initialization and
//! `cosim --motion random` before a run (60 s at 1 ms, the defaults: 60 001 samples of a sum of
//! 1200 cosines).

use criterion::{criterion_group, criterion_main, Criterion};
use semiactive::excitation::BandLimitedRandom;
use std::hint::black_box;

fn band_limited_random(c: &mut Criterion) {
    let mut g = c.benchmark_group("excitation");
    g.sample_size(20);
    let motion = BandLimitedRandom::lasting(60.0);
    g.bench_function("band_limited_random_60s_1ms", |b| {
        b.iter(|| black_box(motion.samples()))
    });
    // The same samples, each summed before the phasors are rotated (as until 2026-12).
    g.bench_function("band_limited_random_60s_1ms_sum_then_rotate", |b| {
        b.iter(|| black_box(motion.samples_summed_then_rotated()))
    });
    g.finish();
}

criterion_group!(benches, band_limited_random);
criterion_main!(benches);
