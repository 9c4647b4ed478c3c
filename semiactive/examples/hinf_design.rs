//! Bilinear H-infinity and LQR design for a shear building, printed as JSON (for checks against
//! SciPy / python-control in tests/python/test_hinf_design.py, and for inspection).
//!
//! ```text
//! cargo run -q --release -p semiactive --example hinf_design -- \
//!     [--structure structures/ten_story_lab.toml] [--rho 1] [--m0 0] [--wc 20] \
//!     [--gamma-factor 1.2] [--gamma 0] [--eps-rel 1e-6] \
//!     [--q-accel 1] [--q-drift 0] [--q-vel 0] [--r-force 1e-3] \
//!     [--samples 8] [--seed 1] [--h 1e-3] [--kf-q 1e-2] [--kf-ra 1e-7] [--kf-rx 1e-13]
//! ```
//!
//! Without `--structure` the built-in four-story lab model is used. The output has the design
//! matrices (A, b1, C11, C_p, P, ...; matrices as arrays of rows), gamma_min and gamma, the
//! Riccati residuals and iteration counts, the LQR problem (A, B, Q, S, R) with X and K, and
//! `samples` seeded random generalized states x_s with the law's c_d, f_d, the LQR force and
//! one weighting-filter step of length h from each; and the Kalman design of SPEC 7 (the
//! estimator model b, e, C, d, R, the covariance P and gain L) with one exact estimator step of
//! length h from a seeded x_hat and input u = [f; y] (tests/python/test_kalman.py).

use clap::Parser;
use nalgebra::DMatrix;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use semiactive::hinf::{DesiredDamping, HinfDesign, HinfWeights};
use semiactive::kalman::{KalmanDesign, KalmanNoise, Sensors};
use semiactive::lqr::{self, LqrDesign, LqrWeights};
use semiactive::structure::{ShearBuilding, StructureFile};
use serde_json::json;
use std::process::ExitCode;

/// A matrix as an array of rows (a non-finite entry becomes null, as serde_json writes it).
fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

/// The weights' defaults are the library's (HinfWeights, lqr::DEFAULT_*, KalmanNoise).
#[derive(Parser)]
#[command(name = "hinf_design", allow_negative_numbers = true)]
struct Args {
    /// Structure file (TOML); without it the built-in four-story lab model
    #[arg(long)]
    structure: Option<String>,
    #[arg(long, default_value_t = HinfWeights::default().rho)]
    rho: f64,
    #[arg(long, default_value_t = HinfWeights::default().m0)]
    m0: f64,
    /// Cutoff of W1 [Hz]
    #[arg(long, default_value_t = HinfWeights::default().wc_hz)]
    wc: f64,
    #[arg(long, default_value_t = HinfWeights::default().gamma_factor)]
    gamma_factor: f64,
    #[arg(long, default_value_t = HinfWeights::default().gamma)]
    gamma: f64,
    #[arg(long, default_value_t = HinfWeights::default().eps_rel)]
    eps_rel: f64,
    /// LQR state weights: one value for every floor, or one per floor (comma separated)
    #[arg(long, value_delimiter = ',', default_values_t = [lqr::DEFAULT_Q_ACCEL])]
    q_accel: Vec<f64>,
    #[arg(long, value_delimiter = ',', default_values_t = [lqr::DEFAULT_Q_DRIFT])]
    q_drift: Vec<f64>,
    #[arg(long, value_delimiter = ',', default_values_t = [lqr::DEFAULT_Q_VEL])]
    q_vel: Vec<f64>,
    #[arg(long, default_value_t = lqr::DEFAULT_R_FORCE)]
    r_force: f64,
    #[arg(long = "kf-q", default_value_t = KalmanNoise::default().q)]
    kf_q: f64,
    #[arg(long = "kf-ra", default_value_t = KalmanNoise::default().r_accel)]
    kf_ra: f64,
    #[arg(long = "kf-rx", default_value_t = KalmanNoise::default().r_disp)]
    kf_rx: f64,
    #[arg(long = "kf-qf", default_value_t = KalmanNoise::default().q_force)]
    kf_qf: f64,
    /// Seeded random generalized states evaluated by the laws
    #[arg(long, default_value_t = 8)]
    samples: usize,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Step of the weighting-filter and estimator samples [s]
    #[arg(long, default_value_t = 1e-3)]
    h: f64,
}

/// One value for every one of `n` floors, or exactly `n` values.
fn per_floor(name: &str, v: &[f64], n: usize) -> Result<Vec<f64>, String> {
    match v.len() {
        1 => Ok(vec![v[0]; n]),
        len if len == n => Ok(v.to_vec()),
        len => Err(format!(
            "{name}: {len} values for {n} floors (give 1 or {n})"
        )),
    }
}

fn run() -> Result<String, String> {
    let args = Args::parse();
    let hinf = HinfWeights {
        rho: args.rho,
        m0: args.m0,
        wc_hz: args.wc,
        gamma_factor: args.gamma_factor,
        gamma: args.gamma,
        eps_rel: args.eps_rel,
    };
    let noise = KalmanNoise {
        q: args.kf_q,
        r_accel: args.kf_ra,
        r_disp: args.kf_rx,
        q_force: args.kf_qf,
    };
    let (name, building): (String, ShearBuilding) = match &args.structure {
        None => (
            "four_story_lab (built-in)".into(),
            ShearBuilding::four_story_lab(),
        ),
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
            let f = StructureFile::parse(&text)?;
            (f.name.clone(), f.building().map_err(|e| e.to_string())?)
        }
    };
    let d = HinfDesign::new(&building, &hinf).map_err(|e| e.to_string())?;
    let n_floors = building.stories();
    let weights = LqrWeights {
        q_accel: per_floor("--q-accel", &args.q_accel, n_floors)?,
        q_drift: per_floor("--q-drift", &args.q_drift, n_floors)?,
        q_vel: per_floor("--q-vel", &args.q_vel, n_floors)?,
        r_force: args.r_force,
    };
    let lqr = LqrDesign::new(&building, &weights).map_err(|e| e.to_string())?;
    let law = d.law();
    let lqr_law = lqr.law();
    let filter = d.weight_filter(args.h).map_err(|e| e.to_string())?;
    let p = &d.plant;
    let n = p.stories;
    let nw = p.filter_states();

    // seeded states at lab scale: x ~ 1 cm, x' ~ 0.1 m/s, x_w ~ 1 m/s^2
    let mut rng = ChaCha8Rng::seed_from_u64(args.seed);
    let mut states = Vec::new();
    for _ in 0..args.samples {
        let xs: Vec<f64> = (0..p.states())
            .map(|j| {
                let scale = if j < n {
                    1e-2
                } else if j < 2 * n {
                    1e-1
                } else {
                    1.0
                };
                scale * rng.gen_range(-1.0..1.0)
            })
            .collect();
        states.push(xs);
    }

    let hw = &d.weights;
    let r = &d.riccati;
    let lw = &lqr.weights;
    let lr = &lqr.riccati;
    let mut out = json!({
        "structure": name,
        "m": building.m, "k": building.k, "c": building.c,
        "weights": {
            "rho": hw.rho, "m0": hw.m0, "wc_hz": hw.wc_hz,
            "gamma_factor": hw.gamma_factor, "gamma": hw.gamma, "eps_rel": hw.eps_rel,
        },
        "stories": n, "filter_states": nw, "states": p.states(),
        "weighted_floors": p.weighted_floors,
        "wc_rad_s": p.wc_rad_s,
        "A": rows(&p.a), "b1": p.b1.as_slice(), "C11": rows(&p.c11), "Cp": rows(&p.c_p),
        "eps": d.eps,
        "gamma_min": d.gamma_min,
        "norm": {
            "lower": d.norm.lower, "upper": d.norm.upper,
            "peak_frequency_rad_s": d.norm.peak_frequency, "iterations": d.norm.iterations,
        },
        "gamma": d.gamma,
        "P": rows(&d.p),
        "riccati": {
            "residual": r.residual, "residual_normalized": r.residual_normalized,
            "residual_sign": r.residual_sign, "sign_iterations": r.sign_iterations,
            "newton_steps": r.newton_steps,
        },
        "lqr": {
            "q_accel": lw.q_accel, "q_drift": lw.q_drift, "q_vel": lw.q_vel,
            "r_force": lw.r_force,
            "A": rows(&lqr.a), "B": lqr.b.as_slice(), "Q": rows(&lqr.q), "S": lqr.s.as_slice(),
            "R": lqr.r, "X": rows(&lqr.x), "K": lqr.k.as_slice(),
            "residual": lqr.residual, "sign_iterations": lr.sign_iterations,
            "newton_steps": lr.newton_steps,
        },
    });
    let kf = KalmanDesign::new(&building, &Sensors::full(n), &noise).map_err(|e| e.to_string())?;
    let mut estimator = kf.estimator();
    let x_hat: Vec<f64> = (0..2 * n)
        .map(|j| if j < n { 1e-2 } else { 1e-1 } * rng.gen_range(-1.0..1.0))
        .collect();
    let (f, a, x1) = (
        10.0 * rng.gen_range(-1.0..1.0),
        (0..n).map(|_| rng.gen_range(-1.0..1.0)).collect::<Vec<_>>(),
        1e-2 * rng.gen_range(-1.0..1.0),
    );
    estimator.set_estimate(&x_hat)?;
    let mut x = vec![0.0; n];
    x[0] = x1;
    estimator.advance(f, &a, &x, args.h);
    let mut u = vec![f];
    u.extend_from_slice(&a);
    u.push(x1);
    // The sampled-data filter the controller runs (SPEC 7), and one current-estimator sample:
    // x(k|k) from the prediction x_hat and the measurements u, then x(k+1|k).
    let sd = kf.sampled(args.h).map_err(|e| e.to_string())?;
    let mut current = kf.current_estimator();
    let mut state = x_hat.clone();
    state.push(args.h);
    current.set_state(&state)?;
    current.measure(f, &a, &x);
    let corrected = current.estimate().to_vec();
    current.predict(f);
    out["kalman"] = json!({
        "q": kf.noise.q, "q_force": kf.noise.q_force, "r": kf.r.as_slice(),
        "b": kf.b.as_slice(), "e": kf.e.as_slice(), "C": rows(&kf.c), "d": kf.d.as_slice(),
        "P": rows(&kf.p), "L": rows(&kf.l),
        "residual_normalized": kf.riccati.residual_normalized,
        "step": { "x_hat": x_hat, "u": u, "x_hat_next": estimator.estimate() },
        "sampled": {
            "h": sd.h,
            "Phi": rows(&sd.phi), "gamma": sd.gamma.as_slice(), "Qd": rows(&sd.qd),
            "Rd": sd.rd.as_slice(), "P": rows(&sd.p), "M": rows(&sd.m),
            "residual_normalized": sd.residual_normalized, "doubling_steps": sd.doubling_steps,
            "step": { "corrected": corrected, "predicted": current.estimate() },
        },
    });
    out["h"] = json!(filter.h);
    let samples: Vec<_> = states
        .iter()
        .map(|xs| {
            let DesiredDamping { c_d, f_d } = law.desired_damping(xs);
            let c_d2 = law
                .desired_damping_parts(&xs[..n], &xs[n..2 * n], &xs[2 * n..])
                .c_d;
            assert_eq!(c_d, c_d2);
            let f_lqr = lqr_law.desired_force(&xs[..2 * n]);
            let mut xw = xs[2 * n..].to_vec();
            filter.step(&xs[..2 * n], &mut xw);
            json!({ "x_s": xs, "c_d": c_d, "f_d": f_d, "f_lqr": f_lqr, "x_w_next": xw })
        })
        .collect();
    out["samples"] = json!(samples);
    serde_json::to_string_pretty(&out).map_err(|e| e.to_string())
}

fn main() -> ExitCode {
    match run() {
        Ok(s) => {
            println!("{s}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("hinf_design: {e}");
            ExitCode::FAILURE
        }
    }
}
