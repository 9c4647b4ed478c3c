//! Soak run of the closed loop through the packed FMUs: case (d) (bilinear H-infinity + adaptive
//! inverse, LuGre plant) on the built-in band-limited random excitation (tiled: the record is
//! periodic with its duration) with seeded Gaussian sensor noise on x, xd and f_meas, for
//! `--minutes` simulated minutes at 1 ms. Checks: no NaN, every adaptive estimate inside its
//! projection bounds, resident memory not growing after the first simulated minute.
//!
//! `cargo run --release -p master --example soak -- --minutes 60` (after `cargo run --release -p packer`).

#[path = "../tests/support/reliability.rs"]
mod reliability;

use semiactive::excitation::BandLimitedRandom;

fn main() {
    let mut minutes = 60usize;
    let mut noise = 0.01;
    let mut rms = 2.0;
    let mut seed = 7u64;
    let mut margin_kb = 2048u64;
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut i = 0;
    while i < args.len() {
        let val = |i: usize| {
            args.get(i + 1)
                .unwrap_or_else(|| panic!("{} needs a value", args[i]))
                .clone()
        };
        match args[i].as_str() {
            "--minutes" => minutes = val(i).parse().expect("--minutes N"),
            "--noise" => noise = val(i).parse().expect("--noise FRACTION"),
            "--rms" => rms = val(i).parse().expect("--rms M/S2"),
            "--seed" => seed = val(i).parse().expect("--seed N"),
            "--margin-kb" => margin_kb = val(i).parse().expect("--margin-kb KB"),
            "-h" | "--help" => {
                println!(
                    "soak [--minutes 60] [--noise 0.01] [--rms 2.0] [--seed 7] [--margin-kb 2048]"
                );
                return;
            }
            a => panic!("unknown argument {a} (see --help)"),
        }
        i += 2;
    }
    let ag = BandLimitedRandom {
        rms,
        duration: 60.0,
        ..Default::default()
    }
    .samples();
    println!("soak: case (d), random 0-20 Hz {rms} m/s2 RMS (60 s record tiled), {minutes} simulated minutes at 1 ms, sensor noise {} % of RMS, seed {seed}", noise * 100.0);
    let s = reliability::soak(&ag, minutes, noise, seed, true)
        .unwrap_or_else(|e| panic!("soak run failed: {e}"));
    println!(
        "steps: {}   wall time: {:.1} s ({:.2} us/step)",
        s.steps,
        s.wall.as_secs_f64(),
        s.wall.as_secs_f64() * 1e6 / s.steps as f64
    );
    println!(
        "noise reference RMS (x[1..4], xd[1..4], f): {:?}",
        s.noise_ref
            .iter()
            .map(|v| format!("{v:.3e}"))
            .collect::<Vec<_>>()
    );
    println!(
        "non-finite samples: {}   estimates out of bounds: {}",
        s.non_finite, s.out_of_bounds
    );
    if let Some(e) = &s.first_out_of_bounds {
        println!("  first: {e}");
    }
    println!(
        "peak x1: {:.4e} m   peak floor acceleration: {:.4} m/s2",
        s.peak_x1, s.peak_a
    );
    println!(
        "{:<12} {:>13} {:>13} {:>13} {:>13}",
        "estimate", "min", "max", "lower bound", "upper bound"
    );
    for (n, lo, hi, blo, bhi) in &s.estimates {
        println!("{n:<12} {lo:>13.5e} {hi:>13.5e} {blo:>13.5e} {bhi:>13.5e}");
    }
    let kb: Vec<u64> = s.rss.iter().map(|r| r.1).collect();
    let (first, last, max) = (
        kb.first().copied().unwrap_or(0),
        kb.last().copied().unwrap_or(0),
        kb.iter().copied().max().unwrap_or(0),
    );
    println!("VmRSS (end of each simulated minute) [kB]: first {first}, last {last}, max {max}, last - first {}", last as i64 - first as i64);
    let mut ok = s.non_finite == 0 && s.out_of_bounds == 0;
    if last > first + margin_kb {
        println!("FAIL: resident memory grew by more than {margin_kb} kB after the first minute");
        ok = false;
    }
    if !ok {
        println!("FAIL");
        std::process::exit(1);
    }
    println!("OK");
}
