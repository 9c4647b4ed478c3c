//! The damper characterization of `cosim fit` (`semiactive::damper::characterize`) on a record
//! the project's own Bouc-Wen model generated from known parameters: the fit must give the
//! record's force back (NRMSE < 1e-3) and the parameters within 2 %.
//!
//! Identifiable are all but A: the force is unchanged when z is scaled by s and A by 1/s,
//! alpha_a and alpha_b by s, gamma and beta by s^(1-n), so the fit holds A (at Spencer's 301,
//! the value the record was made with) and n (2, likewise; `FitOptions::fit_n` frees it).
//! x0 is fitted as the offset -k1 x0.
//!
//! Release only (`scripts/test.sh` runs it with `--release`): a few thousand runs of the model
//! over the record take about a minute in a debug build.

use semiactive::damper::characterize::{bouc_wen_named, fit_bouc_wen, FitOptions};
use semiactive::damper::fit::{force_error, simulate, DamperRecord};
use semiactive::damper::{BoucWenParams, Damper};
use std::f64::consts::PI;

mod support;

/// Spencer's published set with every fitted parameter moved by 15-35 %.
const TRUTH: BoucWenParams = BoucWenParams {
    c0a: 2600.0,
    c0b: 280.0,
    k0: 3900.0,
    c1a: 24000.0,
    c1b: 380.0,
    k1: 620.0,
    x0: 0.10,
    alpha_a: 16500.0,
    alpha_b: 61000.0,
    gamma: 3.0e6,
    beta: 4.2e6,
    a: 301.0,
    n: 2.0,
    eta: 150.0,
    kappa: 0.0,
};

/// `seconds` at 3 kHz: a displacement of three sines (1.3, 3.1 and 7.7 Hz, 2-6 mm), the voltage
/// stepping through 0, 0.75, 2.25, 1.5 V every 0.25 s (each level several times), the force of
/// `truth` with the FMU's timing.
fn generated_record(truth: &BoucWenParams, seconds: f64) -> DamperRecord {
    let levels = [0.0, 0.75, 2.25, 1.5];
    let v = |t: f64| levels[(t / 0.25) as usize % levels.len()];
    record_of(
        truth,
        seconds,
        &[(0.006, 1.3), (0.004, 3.1), (0.002, 7.7)],
        (&v, &v),
        0.0,
        0,
    )
}

/// The fit of these tests: Spencer's voltage range (vMax = 2.25 V), two Nelder-Mead starts.
fn two_starts() -> FitOptions {
    FitOptions {
        v_max: BoucWenParams::V_MAX,
        starts: 2,
        ..FitOptions::default()
    }
}

/// Fit `truth`'s record with `opts`, print, and check the force and the parameters.
fn recovers(truth: &BoucWenParams, seconds: f64, opts: &FitOptions) {
    let rec = generated_record(truth, seconds);
    let t0 = std::time::Instant::now();
    let fit = fit_bouc_wen(std::slice::from_ref(&rec), opts, &|_| {}).unwrap();
    let f = simulate(&Damper::BoucWen(fit.params), &rec, 2.25, 1e-10, 1e-10).unwrap();
    let e = force_error(&f, &rec.f, 0, rec.len());
    println!(
        "{} model runs in {:.1} s; start NRMSE {:?}; force NRMSE {:.2e}; converged {}",
        fit.evaluations,
        t0.elapsed().as_secs_f64(),
        fit.start_nrmse,
        e.nrmse,
        fit.converged
    );
    let mut worst = (0.0f64, "");
    for ((name, unit, got), (_, _, want)) in bouc_wen_named(&fit.params)
        .iter()
        .zip(bouc_wen_named(truth))
    {
        let rel = got / want - 1.0;
        println!(
            "  {name:<12} {got:>14.6e} {unit:<10} truth {want:>12.4e}  {:+.3} %",
            100.0 * rel
        );
        if rel.abs() > worst.0 {
            worst = (rel.abs(), name);
        }
    }
    assert!(e.nrmse < 1e-3, "force NRMSE {}", e.nrmse);
    assert!(
        worst.0 < 0.02,
        "{} is {:.2} % off",
        worst.1,
        100.0 * worst.0
    );
    // The start was not the truth already.
    let start_off = bouc_wen_named(&fit.start)
        .iter()
        .zip(bouc_wen_named(truth))
        .map(|((_, _, s), (_, _, t))| (s / t - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(start_off > 0.1, "{start_off}");
}

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: run with --release")]
fn a_generated_record_gives_its_bouc_wen_parameters_back() {
    let opts = two_starts();
    recovers(&TRUTH, 3.0, &opts);
}

/// The same with the exponent fitted too (`--fit-n`): n = 1.8 from the start's 2, on 1.5 s (a run
/// with n != 2 takes about 3.5 times as long).
#[test]
#[cfg_attr(debug_assertions, ignore = "release only: run with --release")]
fn with_fit_n_the_exponent_comes_back_too() {
    let truth = BoucWenParams { n: 1.8, ..TRUTH };
    let opts = FitOptions {
        fit_n: true,
        ..two_starts()
    };
    recovers(&truth, 1.5, &opts);
}

/// The NEES record; a failure in CI and a skip elsewhere when it is missing.
fn nees_record() -> Option<DamperRecord> {
    let dir = support::nees_dir()?;
    let text = std::fs::read_to_string(dir.join("ranran_50_converted.csv")).unwrap();
    Some(DamperRecord::parse_nees_csv(&text).unwrap())
}

/// Spencer's published set on the test part of the NEES record, as `nees_validation` measures
/// it on its second half (0.233; the 40 % test part here: printed).
const PUBLISHED_NRMSE: f64 = 0.233;

/// `cosim fit`'s defaults on the NEES record (fit on the first 60 %, vMax the record's largest
/// voltage), seeds 1 and 2: the fitted Bouc-Wen set beats the published one on the test part,
/// and the two seeds agree to 0.01 in test NRMSE.
#[test]
#[cfg_attr(debug_assertions, ignore = "release only: run with --release")]
fn on_the_nees_record_the_fitted_bouc_wen_beats_the_published_set_whatever_the_seed() {
    use semiactive::damper::characterize::{fit_lugre_model, judge, split_index};
    let Some(rec) = nees_record() else {
        return;
    };
    let split = split_index(rec.len(), 0.6).unwrap();
    let v_max = rec.v.iter().fold(0.0f64, |m, &v| m.max(v));
    let fit_part = rec.slice(0, split);
    let published = judge(
        &Damper::BoucWen(BoucWenParams::SPENCER_1997),
        &rec,
        split,
        v_max,
        1e-7,
        1e-7,
    )
    .unwrap();
    let mut test_nrmse = vec![];
    for seed in [1, 2] {
        let t0 = std::time::Instant::now();
        let opts = FitOptions {
            seed,
            v_max,
            ..FitOptions::default()
        };
        let fit = fit_bouc_wen(std::slice::from_ref(&fit_part), &opts, &|_| {}).unwrap();
        let j = judge(&Damper::BoucWen(fit.params), &rec, split, v_max, 1e-7, 1e-7).unwrap();
        println!(
            "seed {seed}: {} runs in {:.1} s, starts {:?}, converged {}; NRMSE fit {:.4}, test {:.4} \
             (peak error {:.0} N of {:.0} N)",
            fit.evaluations,
            t0.elapsed().as_secs_f64(),
            fit.start_nrmse,
            fit.converged,
            j.fit.nrmse,
            j.test.nrmse,
            j.test.peak,
            j.test.peak_measured
        );
        for (name, unit, v) in bouc_wen_named(&fit.params) {
            println!("  {name:<12} {v:>14.6e} {unit}");
        }
        test_nrmse.push(j.test.nrmse);
    }
    let lugre = fit_lugre_model(std::slice::from_ref(&fit_part), v_max);
    let jl = judge(&Damper::LuGre(lugre.params), &rec, split, v_max, 1e-7, 1e-7).unwrap();
    println!(
        "test part: published Bouc-Wen {:.4}, fitted LuGre {:.4} (valid {})",
        published.test.nrmse, jl.test.nrmse, lugre.valid
    );
    for &e in &test_nrmse {
        assert!(
            e < PUBLISHED_NRMSE - 0.02 && e < published.test.nrmse - 0.02,
            "fitted {e} vs published {} / {PUBLISHED_NRMSE}",
            published.test.nrmse
        );
    }
    assert!(
        (test_nrmse[0] - test_nrmse[1]).abs() < 0.01,
        "seeds 1 and 2: {test_nrmse:?}"
    );
    assert!(jl.test.nrmse < 0.4, "LuGre {}", jl.test.nrmse);
}

/// The saturating truth of the voltage-form tests: TRUTH with bw_kappa = 0.8 1/V, so that at
/// 2.25 V the voltage acts as g = 0.93 V, 41 % of its linear effect, and at 1.1 V as 0.73 V; and
/// a fast voltage lag, eta = 1000 1/s (a current driver: u settles within 3 ms), so that u passes
/// between an on-off record's levels in a few samples only.
const SATURATING: BoucWenParams = BoucWenParams {
    kappa: 0.8,
    eta: 1000.0,
    ..TRUTH
};

/// `seconds` at 3 kHz of `truth` driven by a displacement of sines (amplitude [m], frequency
/// [Hz]) and the voltage `driven(t)`, with `recorded(t)` as the record's voltage column, the
/// force with uniform noise of RMS `noise` times its RMS.
fn record_of(
    truth: &BoucWenParams,
    seconds: f64,
    parts: &[(f64, f64)],
    (recorded, driven): (&dyn Fn(f64) -> f64, &dyn Fn(f64) -> f64),
    noise: f64,
    seed: u64,
) -> DamperRecord {
    use rand::{Rng, SeedableRng};
    let fs = 3000.0;
    let mut rec = DamperRecord::default();
    for i in 0..(seconds * fs) as usize {
        let t = i as f64 / fs;
        rec.t.push(t);
        rec.x.push(
            parts
                .iter()
                .map(|(a, f)| a * (2.0 * PI * f * t).sin())
                .sum(),
        );
        rec.xd.push(
            parts
                .iter()
                .map(|(a, f)| a * 2.0 * PI * f * (2.0 * PI * f * t).cos())
                .sum(),
        );
        rec.v.push(driven(t));
    }
    rec.f = simulate(&Damper::BoucWen(*truth), &rec, 2.25, 1e-10, 1e-10).unwrap();
    for (i, v) in rec.v.iter_mut().enumerate() {
        *v = recorded(i as f64 / fs);
    }
    let rms = (rec.f.iter().map(|f| f * f).sum::<f64>() / rec.len() as f64).sqrt();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    for f in &mut rec.f {
        *f += noise * rms * 3f64.sqrt() * rng.gen_range(-1.0..1.0);
    }
    rec
}

/// Force noise of the voltage-form tests: 1 % of the force's RMS.
const NOISE: f64 = 0.01;

/// An on-off test: the command 0 or 2.25 V, switching after random holds of 100-400 ms; the
/// driver switches the damper 0-2 ms after the command, at random (the recorded voltage is the
/// command, as a driver's own dynamics are not in the record: the NEES record's driver
/// overshoots to -0.43 V and 2.69 V when it switches).
fn on_off_record() -> DamperRecord {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let (mut command, mut driver) = (vec![], vec![]);
    let mut t = 0.0;
    while t < 5.0 {
        t += rng.gen_range(0.1..0.4);
        command.push(t);
        driver.push(t + rng.gen_range(0.0..0.002));
    }
    let level = |switches: &[f64], t: f64| {
        if switches
            .iter()
            .filter(|&&s| s <= t)
            .count()
            .is_multiple_of(2)
        {
            0.0
        } else {
            2.25
        }
    };
    record_of(
        &SATURATING,
        4.0,
        &[(0.006, 1.3), (0.004, 3.1), (0.002, 7.7)],
        (&|t| level(&command, t), &|t| level(&driver, t)),
        NOISE,
        11,
    )
}

/// A test with the voltage varied continuously and slowly over [0, 2.25] V (a period of 2.5 s),
/// another motion.
fn continuous_record() -> DamperRecord {
    let voltage = |t: f64| 1.125 * (1.0 - (2.0 * PI * 0.4 * t).cos());
    record_of(
        &SATURATING,
        4.0,
        &[(0.005, 1.1), (0.004, 2.9), (0.002, 6.1)],
        (&voltage, &voltage),
        NOISE,
        12,
    )
}

/// Issue 22: records generated by the project's own model with a saturating voltage dependence
/// ([`SATURATING`]), one on-off ([`on_off_record`]), one with the voltage varied continuously
/// ([`continuous_record`]), 1 % force noise. Fitted on the on-off record alone (`cosim fit`'s
/// computation, `joint::characterize`), the coverage warns that the voltage between the two
/// levels has not been seen held, and the set written (the form the held-out part supports)
/// predicts the continuous record poorly (NRMSE above 0.05, five times the noise; measured 0.090,
/// and 0.057 for the saturating set, whose kappa the switching transients alone leave at 0.30).
/// Fitted on both, the warning is gone, the saturating form is chosen by the
/// leave-one-record-out errors, the continuous record's held-out part is predicted to the noise,
/// and every parameter comes back within 6 % (measured: kappa 2.1 %, the worst beta 5.4 %) but
/// eta: the driver's jitter, which the model does not have, blurs the transients, the only place
/// eta shows (486 1/s for 1000; printed, not checked). Without the jitter the transients alone
/// identify kappa (0.805 from the on-off record), which is what the saturating fit of the NEES
/// record draws on (docs/fit.md).
#[test]
#[cfg_attr(debug_assertions, ignore = "release only: run with --release")]
fn the_voltage_form_needs_a_record_with_intermediate_voltages() {
    use semiactive::damper::characterize::VoltageForm;
    use semiactive::damper::joint::{characterize, TestRecord};
    let opts = two_starts();
    let (on_off, continuous) = (on_off_record(), continuous_record());
    let test = |name: &str, r: &DamperRecord| TestRecord::new(name.into(), r.clone(), 0.6).unwrap();
    let t0 = std::time::Instant::now();

    let alone = characterize(
        vec![test("on-off", &on_off)],
        &opts,
        &VoltageForm::ALL,
        &|_| {},
    )
    .unwrap();
    let warnings = alone.coverage.warnings(None, None);
    println!(
        "on-off alone ({:.1} s): {warnings:#?}",
        t0.elapsed().as_secs_f64()
    );
    assert!(alone.coverage.few_levels());
    assert!(
        warnings
            .iter()
            .any(|w| w.contains("have not seen the voltage held within")),
        "{warnings:?}"
    );
    let on_continuous = |d: &Damper| {
        let f = simulate(d, &continuous, 2.25, 1e-8, 1e-8).unwrap();
        force_error(&f, &continuous.f, 0, continuous.len()).nrmse
    };
    for b in &alone.bouc_wen {
        println!(
            "  {}: test part {:.4}, the continuous record {:.4}, kappa {:.3}",
            b.model.label,
            b.model.judged[0].test.nrmse,
            on_continuous(&b.model.damper),
            b.fit.params.kappa
        );
    }
    let written = on_continuous(&alone.selected().model.damper);
    assert!(
        written > 0.05,
        "the set from the on-off record alone: {written}"
    );

    let t1 = std::time::Instant::now();
    let both = characterize(
        vec![test("on-off", &on_off), test("continuous", &continuous)],
        &opts,
        &VoltageForm::ALL,
        &|_| {},
    )
    .unwrap();
    let warnings = both.coverage.warnings(None, None);
    println!("both ({:.1} s): {warnings:?}", t1.elapsed().as_secs_f64());
    for b in &both.bouc_wen {
        let left: Vec<f64> = b.model.left_out.iter().map(|l| l.error.nrmse).collect();
        let test: Vec<f64> = b.model.judged.iter().map(|j| j.test.nrmse).collect();
        println!(
            "  {}: test parts {test:.4?}, left out {left:.4?}",
            b.model.label
        );
    }
    assert!(warnings.is_empty(), "{warnings:?}");
    let fit = &both.selected().fit;
    assert_eq!(fit.form, VoltageForm::Saturating);
    let mut worst = (0.0f64, "");
    for ((name, unit, got), (_, _, want)) in bouc_wen_named(&fit.params)
        .iter()
        .zip(bouc_wen_named(&SATURATING))
    {
        let rel = got / want - 1.0;
        println!(
            "  {name:<12} {got:>14.6e} {unit:<10} truth {want:>12.4e}  {:+.3} %",
            100.0 * rel
        );
        if name != &"bw_eta" && rel.abs() > worst.0 {
            worst = (rel.abs(), name);
        }
    }
    assert!(
        worst.0 < 0.06,
        "{} is {:.2} % off",
        worst.1,
        100.0 * worst.0
    );
    let continuous_test = both.selected().model.judged[1].test.nrmse;
    assert!(continuous_test < 1.5 * NOISE, "{continuous_test}");
}
