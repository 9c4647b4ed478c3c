//! The controller's Kalman estimate (`feedback = kalman`) against the plant's true isolation-layer
//! states in closed loop, with 1 % Gaussian sensor noise on every measurement (a[i], x[1],
//! f_meas: standard deviation 1 % of each signal's RMS), under the built-in random excitation with
//! the proposed law (d): the building alone (no damper: the estimator's own, linear model) and
//! with the LuGre damper (stick-slip friction). Writes one figure each and prints the RMS
//! estimation errors with and without the noise.
//!
//! ```text
//! cargo run --release -p master --example kalman_estimate -- [OUT_DIR]
//! ```
//! (after `cargo run --release -p packer`; OUT_DIR defaults to out/validation: files
//! kalman_estimate_no_damper.png and kalman_estimate_lugre.png)

use master::cosim::Value;
use master::estimation::{run_estimation, EstimationSetup};
use semiactive::excitation::BandLimitedRandom;
use std::path::PathBuf;

fn main() -> Result<(), String> {
    let out_dir = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| project_data::repo_root().join("out/validation"));
    let ag = BandLimitedRandom {
        duration: 10.0,
        ..Default::default()
    }
    .samples();
    let plant = project_data::packed_fmu("IsolatedStructure");
    let ctrl = project_data::packed_fmu("MRDamperController");
    for (damper_model, file, what) in [
        (0, "kalman_estimate_no_damper.png", "building alone"),
        (
            1,
            "kalman_estimate_lugre.png",
            "LuGre damper, proposed law (d)",
        ),
    ] {
        let setup = EstimationSetup {
            plant_fmu: &plant,
            controller_fmu: &ctrl,
            plant_parameters: &[("damperModel".into(), Value::Integer(damper_model))],
            controller_parameters: &[
                ("forceLaw".into(), Value::Integer(1)),
                ("voltageLaw".into(), Value::Integer(1)),
            ],
            ag: &ag,
            h: 1e-3,
        };
        for noise in [0.0, 0.01] {
            let run = run_estimation(&setup, noise, 7)?;
            let (ex, exd) = run.relative_errors(1.0);
            println!(
                "{what}, sensor noise {:.0} %: RMS(estimate - true) / RMS(true) after 1 s: \
                 x[1] {:.3} %, xd[1] {:.3} %",
                100.0 * noise,
                100.0 * ex,
                100.0 * exd
            );
            if noise > 0.0 {
                let out = out_dir.join(file);
                master::plots::write_estimation_plot(
                    &out,
                    &format!("Kalman estimate of the isolation layer, 1 % sensor noise ({what})"),
                    "band-limited random 0-20 Hz, 0.5 m/s² RMS, seed 1",
                    &run.traces((ex, exd)),
                    (4.0, 6.0),
                )?;
                println!("{}", out.display());
            }
        }
    }
    Ok(())
}
