//! The controller's steady-state Kalman estimate in closed loop with the packed plant FMU (SPEC
//! section 7): with exact sensors the estimate of the isolation layer's displacement and velocity
//! converges to the plant's true states; with 1 % sensor noise it stays close. The truth is the
//! plant FMU's own state, which the controller never sees (it gets a[i], x[1] and f_meas only).

use master::cosim::Value;
use master::estimation::{run_estimation, EstimationSetup};
use project_data::packed_fmu;
use semiactive::excitation::BandLimitedRandom;

/// RMS errors of the estimate after 1 s (x[1], xd[1]) relative to the true RMS, on 10 s of the
/// built-in random excitation, with the plant's `damperModel` and the controller's laws given.
fn setup_run(noise: f64, damper_model: i32, force_law: i32, voltage_law: i32) -> (f64, f64) {
    let ag = BandLimitedRandom {
        duration: 10.0,
        ..Default::default()
    }
    .samples();
    let plant = packed_fmu("IsolatedStructure");
    let ctrl = packed_fmu("MRDamperController");
    let s = EstimationSetup {
        plant_fmu: &plant,
        controller_fmu: &ctrl,
        plant_parameters: &[("damperModel".into(), Value::Integer(damper_model))],
        controller_parameters: &[
            ("forceLaw".into(), Value::Integer(force_law)),
            ("voltageLaw".into(), Value::Integer(voltage_law)),
        ],
        ag: &ag,
        h: 1e-3,
    };
    let run = run_estimation(&s, noise, 7).unwrap();
    assert!(
        run.x1_hat.iter().chain(&run.xd1_hat).all(|v| v.is_finite()),
        "the estimate must stay finite"
    );
    run.relative_errors(1.0)
}

#[test]
fn the_estimate_converges_to_the_true_state_without_sensor_noise() {
    // The building without the damper is the estimator's own model (linear, known force 0; the
    // controller's voltage acts on nothing): the estimate must converge.
    let (ex, exd) = setup_run(0.0, 0, 1, 1);
    println!(
        "no damper: RMS error after 1 s: x[1] {:.3} %, xd[1] {:.3} %",
        100.0 * ex,
        100.0 * exd
    );
    assert!(ex < 0.02, "x[1]: RMS error {ex:.4} of RMS x[1]");
    assert!(exd < 0.02, "xd[1]: RMS error {exd:.4} of RMS xd[1]");
}

#[test]
fn with_the_friction_damper_the_displacement_is_estimated_and_the_velocity_less_well() {
    // With the LuGre damper the isolation layer sticks and slips: its force changes within a
    // 1 ms step by about 5 % of its RMS, and the estimator holds the measured force over the step
    // (as a sampled controller must). x[1] stays within 2 %; xd[1], small while the layer
    // sticks, is the weak part (25-28 % at 1 kHz, 6 % at 5 kHz: docs/model.md section 7). The
    // bound below guards that figure against getting worse unnoticed.
    for (force_law, voltage_law) in [(1, 1), (2, 3)] {
        let (ex, exd) = setup_run(0.0, 1, force_law, voltage_law);
        println!(
            "LuGre damper, forceLaw {force_law}, voltageLaw {voltage_law}: RMS error after 1 s: \
             x[1] {:.3} %, xd[1] {:.3} %",
            100.0 * ex,
            100.0 * exd
        );
        assert!(ex < 0.05, "x[1]: RMS error {ex:.4} of RMS x[1]");
        assert!(exd < 0.5, "xd[1]: RMS error {exd:.4} of RMS xd[1]");
    }
}

#[test]
fn with_one_percent_sensor_noise_the_estimate_stays_close() {
    let (ex, exd) = setup_run(0.01, 0, 1, 1);
    println!(
        "no damper, 1 % sensor noise: RMS error after 1 s: x[1] {:.3} %, xd[1] {:.3} %",
        100.0 * ex,
        100.0 * exd
    );
    assert!(ex < 0.1 && exd < 0.1, "x[1] {ex}, xd[1] {exd}");
}
