//! The adaptive identifier (SPEC 2.2) on simulated and measured data.
//!
//! Simulated data: a modified LuGre damper with Table I "converged" parameters, its internal
//! state z integrated accurately (Dopri5, tolerances 1e-9) between the 1 kHz samples, driven by
//! the paper's kind of excitation (Fig. 3): random stepwise velocity and voltage. The identifier
//! starts from Table I "initial" values. Run with `--nocapture` to see the tables.

// Index loops over the parameter arrays read like the equations; negated comparisons are
// deliberate so that NaN fails every range check.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use semiactive::damper::LuGreParams;
use semiactive::identification::{
    bounded_params, theta_from_params, Identifier, IdentifierConfig, Intersample, NUM_PARAMS,
    PAPER_L,
};
use semiactive::integrator::Dopri5;
use std::f64::consts::PI;
use std::time::Instant;

mod support;
use support::nees_dir;

const TRUTH: LuGreParams = LuGreParams::TABLE_I_CONVERGED;
const DT: f64 = 1e-3;

#[derive(Clone, Copy, PartialEq)]
enum Velocity {
    /// Random steps (hold 0.1-0.5 s, level uniform in +-0.05 m/s) through a first-order lag of
    /// 10 ms (an actuator cannot jump).
    Steps,
    /// 0.04 sin(2 pi 1 t) + 0.01 sin(2 pi 3.7 t) m/s, slowly amplitude-modulated (0.6 +- 0.4).
    Sines,
}

/// The "true" damper and its excitation; one sample per call.
struct Rig {
    kind: Velocity,
    rng: ChaCha8Rng,
    /// [z, x', t]
    y: [f64; 3],
    ode: Dopri5,
    u: f64,
    v: f64,
    next_u: f64,
    next_v: f64,
    k: u64,
}

struct Sample {
    t: f64,
    xd: f64,
    v: f64,
    f: f64,
    z: f64,
}

impl Rig {
    fn new(kind: Velocity, seed: u64) -> Self {
        Rig {
            kind,
            rng: ChaCha8Rng::seed_from_u64(seed),
            y: [0.0; 3],
            ode: Dopri5::new(vec![TRUTH.fc / TRUTH.sigma0a, 0.05, 1.0], 1e-9, 1e-9),
            u: 0.0,
            v: 0.0,
            next_u: 0.0,
            next_v: 0.0,
            k: 0,
        }
    }

    /// The sample at t_k (voltage v acting on [t_k, t_k+1), force measured at t_k with it), then
    /// advance the truth to t_k+1.
    fn sample(&mut self) -> Sample {
        let t = self.k as f64 * DT;
        if t >= self.next_u {
            self.u = self.rng.gen_range(-0.05..0.05);
            self.next_u = t + self.rng.gen_range(0.1..0.5);
        }
        if t >= self.next_v {
            self.v = self.rng.gen_range(0.0..LuGreParams::V_MAX);
            self.next_v = t + self.rng.gen_range(0.1..0.5);
        }
        let s = Sample {
            t,
            xd: self.y[1],
            v: self.v,
            f: TRUTH.force(self.y[0], self.y[1], self.v),
            z: self.y[0],
        };
        let (u, kind) = (self.u, self.kind);
        self.ode
            .integrate(&mut self.y, DT, &mut |y, dy| {
                let target = match kind {
                    Velocity::Steps => u,
                    Velocity::Sines => {
                        let tt = y[2];
                        (0.04 * (2.0 * PI * tt).sin() + 0.01 * (2.0 * PI * 3.7 * tt).sin())
                            * (0.6 + 0.4 * (2.0 * PI * 0.13 * tt).sin())
                    }
                };
                dy[0] = TRUTH.z_rate(y[1], y[0]);
                dy[1] = (target - y[1]) / 0.01;
                dy[2] = 1.0;
            })
            .unwrap();
        self.k += 1;
        s
    }
}

/// [s0a, s0b, a0, Fc, s2a, s2b]
fn physical(p: &LuGreParams) -> [f64; 6] {
    [p.sigma0a, p.sigma0b, p.a0(), p.fc, p.sigma2a, p.sigma2b]
}

const NAMES: [&str; 6] = ["s0a", "s0b", "a0", "Fc", "s2a", "s2b"];

struct RunResult {
    /// RMS(f_hat - f)/RMS(f) from 2 s on.
    rms_ratio: f64,
    /// Relative error of [s0a, s0b, a0, Fc, s2a, s2b] at the end.
    final_err: [f64; 6],
    /// First time after which each relative error stays below 5 %.
    settle_5pct: [f64; 6],
    /// First time after which each relative error stays below 2 %.
    settle_2pct: [f64; 6],
}

impl RunResult {
    /// f_hat follows f: RMS(f_hat - f)/RMS(f) from 2 s on below 1 %.
    fn assert_force_tracked(&self) {
        assert!(self.rms_ratio < 0.01, "RMS ratio {}", self.rms_ratio);
    }

    /// Each of the first `tol.len()` parameters (in [`NAMES`] order) within its relative
    /// tolerance at the end of the run.
    fn assert_final_errors_below(&self, tol: &[f64]) {
        for (i, tol) in tol.iter().enumerate() {
            assert!(
                self.final_err[i] < *tol,
                "{}: relative error {} at the end (tolerance {tol})",
                NAMES[i],
                self.final_err[i]
            );
        }
    }
}

fn run(title: &str, cfg: IdentifierConfig, kind: Velocity, t_end: f64, seed: u64) -> RunResult {
    let mut id = Identifier::new(cfg).unwrap();
    let mut rig = Rig::new(kind, seed);
    let truth = physical(&TRUTH);
    let n = (t_end / DT).round() as u64;
    let report = [0.0, 1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 45.0, 60.0];
    // Collected and printed at once: the tests run in parallel.
    let mut out = String::new();
    use std::fmt::Write;
    writeln!(out, "\n{title}").unwrap();
    writeln!(
        out,
        "{:>7} {:>10} {:>10} {:>8} {:>7} {:>8} {:>8}   rel. errors",
        "t [s]", NAMES[0], NAMES[1], NAMES[2], NAMES[3], NAMES[4], NAMES[5]
    )
    .unwrap();
    let (mut se, mut sf) = (0.0, 0.0);
    let mut settle = [0.0; 6];
    let mut settle2 = [0.0; 6];
    for k in 0..=n {
        let s = rig.sample();
        let e = physical(&id.estimates());
        let rel: [f64; 6] = std::array::from_fn(|i| (e[i] - truth[i]) / truth[i]);
        for i in 0..6 {
            if rel[i].abs() >= 0.05 {
                settle[i] = s.t + DT;
            }
            if rel[i].abs() >= 0.02 {
                settle2[i] = s.t + DT;
            }
        }
        if report.iter().any(|&r| (r - s.t).abs() < 0.5 * DT) || k == n {
            writeln!(
                out,
                "{:7.1} {:10.4e} {:10.4e} {:8.1} {:7.3} {:8.2} {:8.2}   {}",
                s.t,
                e[0],
                e[1],
                e[2],
                e[3],
                e[4],
                e[5],
                rel.iter()
                    .map(|r| format!("{:+.3}", r))
                    .collect::<Vec<_>>()
                    .join(" ")
            )
            .unwrap();
        }
        if k == n {
            break;
        }
        id.update(s.xd, s.v, s.f, DT);
        assert!(id.f_hat().is_finite());
        if s.t >= 2.0 {
            se += id.eps() * id.eps();
            sf += s.f * s.f;
        }
    }
    writeln!(
        out,
        "{:>7} {:10.4e} {:10.4e} {:8.1} {:7.3} {:8.2} {:8.2}",
        "truth", truth[0], truth[1], truth[2], truth[3], truth[4], truth[5]
    )
    .unwrap();
    let e = physical(&id.estimates());
    let r = RunResult {
        rms_ratio: (se / sf).sqrt(),
        final_err: std::array::from_fn(|i| ((e[i] - truth[i]) / truth[i]).abs()),
        settle_5pct: settle,
        settle_2pct: settle2,
    };
    let settled = |st: [f64; 6]| {
        NAMES
            .iter()
            .zip(st)
            .map(|(n, t)| {
                if t > t_end - 0.5 {
                    format!("{n} never")
                } else {
                    format!("{n} {t:.1}")
                }
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    writeln!(
        out,
        "RMS(f_hat - f)/RMS(f) from 2 s on: {:.5}\nwithin 5 % of the truth from [s] on: {}\n\
         within 2 % of the truth from [s] on: {}",
        r.rms_ratio,
        settled(r.settle_5pct),
        settled(r.settle_2pct)
    )
    .unwrap();
    println!("{out}");
    r
}

fn config_l(l: f64) -> IdentifierConfig {
    IdentifierConfig {
        l,
        ..IdentifierConfig::default()
    }
}

#[test]
fn fig3_random_steps_default_configuration_converges_to_the_truth() {
    let r = run(
        "Fig. 3 excitation, default configuration (L = 0)",
        IdentifierConfig::default(),
        Velocity::Steps,
        60.0,
        1,
    );
    r.assert_force_tracked();
    r.assert_final_errors_below(&[0.02, 0.02, 0.02, 0.02, 0.05, 0.15]);
    // Fc (the sliding force level) is found first; s2a and s2b take longest.
    assert!(
        r.settle_5pct[3] < 15.0,
        "Fc settles late: {:?}",
        r.settle_5pct
    );
}

#[test]
fn fig3_random_steps_papers_observer_gain_tracks_the_force_but_biases_the_parameters() {
    // L = 0.05: the observer pulls z_hat so that f_hat follows f within a sample (its time
    // constant 1/(L df/dz) ~ 0.2-0.7 ms), which hides the parameter error from the adaptation.
    let r = run(
        "Fig. 3 excitation, the paper's L = 0.05",
        config_l(PAPER_L),
        Velocity::Steps,
        60.0,
        1,
    );
    r.assert_force_tracked();
}

#[test]
fn sinusoidal_velocity_converges_except_the_voltage_dependent_damping_is_slower() {
    let r = run(
        "Modulated two-sine velocity, random stepwise voltage, default configuration (L = 0)",
        IdentifierConfig::default(),
        Velocity::Sines,
        60.0,
        2,
    );
    r.assert_force_tracked();
    r.assert_final_errors_below(&[0.05; 5]);
    let r = run(
        "Modulated two-sine velocity, the paper's L = 0.05",
        config_l(PAPER_L),
        Velocity::Sines,
        30.0,
        2,
    );
    r.assert_force_tracked();
}

#[test]
fn held_inputs_bias_the_estimates_more_than_the_midpoint_rule() {
    let cfg = |intersample| IdentifierConfig {
        intersample,
        ..IdentifierConfig::default()
    };
    let mid = run(
        "Midpoint intersample rule (default), L = 0",
        cfg(Intersample::Midpoint),
        Velocity::Steps,
        30.0,
        3,
    );
    let held = run(
        "Inputs held over the sample, L = 0",
        cfg(Intersample::Held),
        Velocity::Steps,
        30.0,
        3,
    );
    let worst = |r: &RunResult| r.final_err.iter().cloned().fold(0.0, f64::max);
    println!(
        "worst relative parameter error at 30 s: midpoint {:.4}, held {:.4}",
        worst(&mid),
        worst(&held)
    );
    assert!(worst(&mid) < 0.5 * worst(&held));
}

/// Plain explicit Euler of (17)-(18), no projection: what a naive sampled implementation does.
struct Euler {
    theta: [f64; NUM_PARAMS],
    z: f64,
}

impl Euler {
    fn update(&mut self, cfg: &IdentifierConfig, xd: f64, v: f64, f: f64, dt: f64) -> f64 {
        let s1 = cfg.initial.sigma1;
        let z = self.z;
        let phi = [z, z * v, -xd.abs() * z, xd, xd * v];
        let f_hat: f64 = (0..NUM_PARAMS).map(|i| self.theta[i] * phi[i]).sum();
        let eps = f_hat - f;
        let n2 = cfg.rho_n + phi.iter().map(|p| p * p).sum::<f64>();
        for i in 0..NUM_PARAMS {
            self.theta[i] -= dt * cfg.adaptation_gain[i] * phi[i] * eps / n2;
        }
        self.z += dt * (xd - self.theta[2] / s1 * xd.abs() * z - cfg.l * eps);
        eps
    }
}

/// Runs the plain Euler update and the identifier side by side; returns (time Euler diverged,
/// max x = dt phi'Gamma phi/N^2, identifier's RMS ratio from 2 s on).
fn euler_vs_exact(cfg: &IdentifierConfig, t_end: f64) -> (Option<f64>, f64, f64) {
    let th0 = theta_from_params(&cfg.initial);
    let mut euler = Euler { theta: th0, z: 0.0 };
    let mut id = Identifier::new(cfg.clone()).unwrap();
    let (lo, hi) = id.theta_bounds();
    let mut rig = Rig::new(Velocity::Steps, 4);
    let mut diverged_at = None;
    let (mut se, mut sf) = (0.0, 0.0);
    let mut max_x: f64 = 0.0;
    for _ in 0..(t_end / DT) as usize {
        let s = rig.sample();
        let phi = [s.z, s.z * s.v, -s.xd.abs() * s.z, s.xd, s.xd * s.v];
        let q: f64 = (0..NUM_PARAMS)
            .map(|i| cfg.adaptation_gain[i] * phi[i] * phi[i])
            .sum();
        max_x = max_x.max(DT * q / (cfg.rho_n + phi.iter().map(|p| p * p).sum::<f64>()));
        if diverged_at.is_none() {
            let e = euler.update(cfg, s.xd, s.v, s.f, DT);
            if !(e.abs() < 1e3 * TRUTH.fc)
                || (0..NUM_PARAMS).any(|i| !(euler.theta[i].abs() < 1e3 * th0[i]))
            {
                diverged_at = Some(s.t);
            }
        }
        id.update(s.xd, s.v, s.f, DT);
        let th = id.theta();
        for i in 0..NUM_PARAMS {
            assert!(th[i] >= lo[i] && th[i] <= hi[i]);
        }
        assert!(id.eps().is_finite());
        if s.t >= 2.0 {
            se += id.eps() * id.eps();
            sf += s.f * s.f;
        }
    }
    (diverged_at, max_x, (se / sf).sqrt())
}

#[test]
fn explicit_euler_diverges_with_the_papers_gains_and_the_exact_update_does_not() {
    // The paper's gains (with our th3 entry), a small rhoN, L = 0 (the adaptive law alone).
    for (rho_n, l) in [(1e-4, 0.0), (1e-4, PAPER_L)] {
        let cfg = IdentifierConfig {
            rho_n,
            l,
            ..IdentifierConfig::default()
        };
        let (div, max_x, rms) = euler_vs_exact(&cfg, 10.0);
        println!(
            "rhoN = {rho_n:e}, L = {l}, Gamma = {:?}: max dt phi'Gamma phi/N^2 = {max_x:.0} \
             (explicit Euler needs < 2): Euler diverged at t = {div:?} s; exact update stays \
             bounded, RMS ratio from 2 s {rms:.4}",
            cfg.adaptation_gain
        );
        assert!(max_x > 2.0);
        assert!(div.is_some(), "explicit Euler did not diverge");
        assert!(rms < 0.02, "RMS ratio {rms}");
    }
    // Control: the same Euler code with a large rhoN (x << 2) does not diverge, so the
    // divergence above is the step, not the law.
    let cfg = IdentifierConfig {
        rho_n: 10.0,
        l: 0.0,
        ..IdentifierConfig::default()
    };
    let (div, max_x, _) = euler_vs_exact(&cfg, 10.0);
    println!("rhoN = 10, L = 0: max x = {max_x:.3}, Euler diverged at {div:?}");
    assert!(max_x < 2.0);
    assert!(div.is_none());
}

/// Standard normal by Box-Muller.
fn gauss(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = rng.gen_range(f64::EPSILON..1.0);
    let u2: f64 = rng.gen::<f64>();
    (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
}

/// 1 % sensor noise on f_meas and x' (of their RMS levels, 15 N and 0.03 m/s).
fn long_run(t_end: f64, cfg: IdentifierConfig) -> f64 {
    let start = Instant::now();
    let mut id = Identifier::new(cfg.clone()).unwrap();
    let mut rig = Rig::new(Velocity::Steps, 5);
    let mut noise = ChaCha8Rng::seed_from_u64(6);
    let (sig_f, sig_v) = (0.01 * 15.0, 0.01 * 0.03);
    let n = (t_end / DT).round() as u64;
    let (th_lo, th_hi) = id.theta_bounds();
    let (mut se, mut sf) = (0.0, 0.0);
    for k in 0..n {
        let s = rig.sample();
        let xd = s.xd + sig_v * gauss(&mut noise);
        let f = s.f + sig_f * gauss(&mut noise);
        id.update(xd, s.v, f, DT);
        let th = id.theta();
        for i in 0..NUM_PARAMS {
            assert!(
                th[i].is_finite() && th[i] >= th_lo[i] && th[i] <= th_hi[i],
                "theta[{i}] = {} outside [{}, {}] at {} s",
                th[i],
                th_lo[i],
                th_hi[i],
                s.t
            );
        }
        let z = id.z_hat();
        assert!(z.is_finite() && z.abs() <= cfg.initial.sigma1 / th[2] * (1.0 + 1e-12));
        assert!(id.f_hat().is_finite());
        if k >= n - (60.0 / DT) as u64 {
            se += (id.f_hat() - s.f).powi(2);
            sf += s.f * s.f;
        }
    }
    let e = id.estimates();
    let p = bounded_params(&e);
    for i in 0..NUM_PARAMS {
        assert!(p[i] >= cfg.lower[i] * (1.0 - 1e-12) && p[i] <= cfg.upper[i] * (1.0 + 1e-12));
    }
    println!(
        "{t_end} s simulated with 1 % noise, L = {}, in {:.2} s wall: estimates s0a {:.4e} \
         s0b {:.4e} a0 {:.1} Fc {:.3} s2a {:.2} s2b {:.2}; RMS(f_hat - f_true)/RMS(f) over the \
         last minute {:.4}",
        cfg.l,
        start.elapsed().as_secs_f64(),
        e.sigma0a,
        e.sigma0b,
        e.a0(),
        e.fc,
        e.sigma2a,
        e.sigma2b,
        (se / sf).sqrt()
    );
    assert!((se / sf).sqrt() < 0.03);
    let truth = physical(&TRUTH);
    let e = physical(&e);
    (0..6)
        .map(|i| ((e[i] - truth[i]) / truth[i]).abs())
        .fold(0.0, f64::max)
}

/// Twice ten minutes: ignored by a plain `cargo test`, run once by scripts/test.sh's release
/// pass (`-- --include-ignored`).
#[test]
#[ignore = "slow (two ten-minute runs): cargo test --release -p semiactive --test identification -- --include-ignored"]
fn long_run_ten_minutes_with_noise_stays_bounded() {
    let worst = long_run(600.0, IdentifierConfig::default());
    assert!(worst < 0.3, "worst relative parameter error {worst}");
    // With the paper's L the estimates drift (within the bounds) but stay bounded.
    long_run(600.0, config_l(PAPER_L));
}

/// One hour; runs by default in release builds (`cargo test --release`), ignored in debug.
#[test]
#[cfg_attr(debug_assertions, ignore)]
fn long_run_one_hour_with_noise_stays_bounded() {
    let worst = long_run(3600.0, IdentifierConfig::default());
    assert!(worst < 0.3, "worst relative parameter error {worst}");
}

// ---------------------------------------------------------------------------------------------
// Measured data: NEES prototype damper (Spencer et al. 1997), white-noise test.

struct Record {
    t: Vec<f64>,
    /// Voltage command [V]
    y: Vec<f64>,
    /// Piston velocity [m/s]
    xd: Vec<f64>,
    /// Force [N]
    f: Vec<f64>,
}

fn read_nees(path: &std::path::Path) -> Record {
    let text = std::fs::read_to_string(path).unwrap();
    let mut r = Record {
        t: vec![],
        y: vec![],
        xd: vec![],
        f: vec![],
    };
    for (i, line) in text.lines().enumerate().skip(1) {
        let c: Vec<&str> = line.split(',').map(str::trim).collect();
        if c.iter().all(|s| s.is_empty()) {
            continue;
        }
        let num = |j: usize| -> f64 {
            c[j].parse()
                .unwrap_or_else(|e| panic!("line {}: column {j} {:?}: {e}", i + 1, c[j]))
        };
        r.t.push(num(0));
        r.y.push(num(3));
        r.xd.push(num(5) / 100.0); // cm/s -> m/s
        r.f.push(num(6));
    }
    r
}

/// Table I initial values with every force scaled by K (a0 = s0a/Fc and hence the pre-sliding
/// displacement Fc/s0a unchanged), s1 included. K = 40: a sliding fit of the record gives a 0 V
/// friction force of 250-350 N against Table I's 7.2 N, and the peak forces are 1.9 kN against
/// about 28 N for the small damper at 1.25 V and 0.05 m/s (x 70). (SPEC's "about 200 times
/// stronger" overstates it: with K = 200 the initial friction force, 1440 N, is five times the
/// record's and the identifier tracks worse, NRMSE about 0.2-0.5.)
const NEES_K: f64 = 40.0;

fn nees_config() -> IdentifierConfig {
    let p = LuGreParams::TABLE_I_INITIAL;
    let k = NEES_K;
    let init = LuGreParams {
        sigma0a: p.sigma0a * k,
        sigma0b: p.sigma0b * k,
        sigma1: p.sigma1 * k,
        sigma2a: p.sigma2a * k,
        sigma2b: p.sigma2b * k,
        fc: p.fc * k,
    };
    // Gamma unchanged: theta and eps both scale with K, so theta'/theta does not change.
    // L scaled by 1/K keeps the observer's loop gain L df/dz unchanged.
    IdentifierConfig {
        l: PAPER_L / k,
        ..IdentifierConfig::with_initial(init)
    }
}

/// NRMSE = RMS(f_hat - F)/RMS(F) after the first 2 s. `eta` > 0: the voltage is passed through
/// the first-order lag u' = eta (v - u) of Spencer's model (eta = 190 1/s) before it reaches the
/// identifier, which has no voltage dynamics of its own.
fn nees_nrmse(r: &Record, cfg: IdentifierConfig, eta: f64) -> (f64, LuGreParams) {
    let mut id = Identifier::new(cfg).unwrap();
    let n = r.t.len();
    let (mut se, mut sf) = (0.0, 0.0);
    let mut u = r.y[0];
    for i in 0..n {
        let dt = if i + 1 < n {
            r.t[i + 1] - r.t[i]
        } else {
            r.t[i] - r.t[i - 1]
        };
        if eta > 0.0 && i > 0 {
            let h = r.t[i] - r.t[i - 1];
            u += (r.y[i] - u) * -(-eta * h).exp_m1();
        } else if eta == 0.0 {
            u = r.y[i];
        }
        id.update(r.xd[i], u.max(0.0), r.f[i], dt);
        if r.t[i] - r.t[0] >= 2.0 {
            se += id.eps() * id.eps();
            sf += r.f[i] * r.f[i];
        }
    }
    ((se / sf).sqrt(), id.estimates())
}

#[test]
fn nees_measured_damper_force_is_tracked() {
    let Some(dir) = nees_dir() else {
        return;
    };
    let path = dir.join("ranran_50_converted.csv");
    let r = read_nees(&path);
    let n = r.t.len();
    assert!(n > 70_000, "{n} rows");
    let dt = (r.t[n - 1] - r.t[0]) / (n - 1) as f64;
    let rms = |x: &[f64]| (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    println!(
        "NEES record: {n} samples, dt = {dt:.4e} s ({:.1} Hz), RMS F = {:.1} N, RMS x' = {:.3} m/s, \
         mean F = {:.1} N",
        1.0 / dt,
        rms(&r.f),
        rms(&r.xd),
        r.f.iter().sum::<f64>() / n as f64
    );
    let show = |label: &str, (e, p): (f64, LuGreParams)| {
        println!(
            "  {label}: NRMSE {e:.4}; final s0a {:.3e} s0b {:.3e} s2a {:.1} s2b {:.1} Fc {:.1} a0 {:.0}",
            p.sigma0a,
            p.sigma0b,
            p.sigma2a,
            p.sigma2b,
            p.fc,
            p.a0()
        );
        e
    };
    let raw = show(
        "command voltage, L = 0.05/K",
        nees_nrmse(&r, nees_config(), 0.0),
    );
    let lag = show(
        "voltage through 190 1/s lag, L = 0.05/K",
        nees_nrmse(&r, nees_config(), 190.0),
    );
    let no_l = show(
        "command voltage, L = 0",
        nees_nrmse(
            &r,
            IdentifierConfig {
                l: 0.0,
                ..nees_config()
            },
            0.0,
        ),
    );
    let fixed = show(
        "no adaptation (Gamma = 0), L = 0.05/K",
        nees_nrmse(&r, nees_config().frozen(), 0.0),
    );
    assert!(raw < 0.12, "NRMSE {raw}");
    assert!(lag < 0.08, "NRMSE {lag}");
    assert!(no_l < 0.3, "NRMSE {no_l}");
    assert!(raw < fixed, "adaptation does not help: {raw} vs {fixed}");
}
