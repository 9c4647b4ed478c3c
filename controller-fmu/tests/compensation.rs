//! The delayed controller's delay compensation (issue 14, `delayCompensation`): against the
//! plant itself (semiactive, the controller's design model, no damper, ag = 0, driven by
//! actuator force pulses held over the steps), the compensated delayed controller's f_d
//! published at t_(k+1) is the feedthrough controller's f_d from the true states at t_(k+1), to
//! the plant integrator's tolerance; the uncompensated one is a step late. No effect with direct
//! feedthrough; no allocation in doStep; a step the Kalman filter cannot be sampled with leaves
//! the outputs of t_k.

use fmi2_export::types::*;
use mr_damper_controller::*;
use semiactive::damper::Damper;
use semiactive::plant::{
    IsolatedPlant, PlantConfig, PlantInputs, PlantOutputs, DEFAULT_ABS_TOL, DEFAULT_REL_TOL,
};
use semiactive::structure::StructureFile;

#[global_allocator]
static GLOBAL: fmi2_export::testing::CountingAllocator = fmi2_export::testing::CountingAllocator;

mod support;
use support::{delayed, input_vrs, set_all, Ctrl};

const H: f64 = 1e-3;
const STEPS: usize = 1500;

/// The actuator force over [t_k, t_k+1]: +-20 N pulses of 40 ms every 300 ms.
fn pulse(k: usize) -> f64 {
    match k % 300 {
        0..40 => 20.0 * if (k / 300) % 2 == 0 { 1.0 } else { -1.0 },
        _ => 0.0,
    }
}

/// The plant's measurements at each t_k (x, xd, a, f_meas = f_total = f_act), from 5 mm of
/// isolation-layer displacement at rest, ag = 0, with the default integrator tolerances.
fn plant_run() -> Vec<[f64; 13]> {
    let building = StructureFile::four_story_lab().building().unwrap();
    let mut plant = IsolatedPlant::new(PlantConfig {
        building,
        damper: Damper::None,
        isolation_locked: false,
        v_max: 0.0,
        rel_tol: DEFAULT_REL_TOL,
        abs_tol: DEFAULT_ABS_TOL,
    })
    .unwrap();
    let mut y = plant.state().to_vec();
    y[0] = 5e-3;
    plant.set_state(&y).unwrap();
    let mut out = PlantOutputs::zeros(4);
    let mut scratch = vec![0.0; plant.dim()];
    (0..=STEPS)
        .map(|k| {
            let u = PlantInputs {
                ag: 0.0,
                v: 0.0,
                f_act: pulse(k),
            };
            plant.outputs(&u, &mut out, &mut scratch);
            let mut vals = [0.0; 13];
            vals[..4].copy_from_slice(&out.x);
            vals[4..8].copy_from_slice(&out.xd);
            vals[8..12].copy_from_slice(&out.a);
            vals[12] = u.f_act;
            if k < STEPS {
                plant.step(&u, H).unwrap();
            }
            vals
        })
        .collect()
}

/// f_d read at each t_k of the controller driven by `samples`.
fn f_d_run(c: &Ctrl, samples: &[[f64; 13]]) -> Vec<f64> {
    let vrs = input_vrs(c);
    assert_eq!(c.enter_init(), fmi2OK);
    set_all(c, &vrs, &samples[0]);
    assert_eq!(c.exit_init(), fmi2OK, "{}", c.last_error());
    let mut f_d = Vec::with_capacity(samples.len());
    for (k, s) in samples.iter().enumerate() {
        set_all(c, &vrs, s);
        f_d.push(c.get("f_d"));
        if k + 1 < samples.len() {
            assert_eq!(c.step(k as f64 * H, H), fmi2OK, "{}", c.last_error());
        }
    }
    f_d
}

fn configure(c: &Ctrl, force_law: i32, compensated: bool) {
    assert_eq!(c.set_int("forceLaw", force_law), fmi2OK);
    assert_eq!(c.set_bool("delayCompensation", compensated), fmi2OK);
}

/// Largest |a_k - b_k| over k >= 1, relative to the peak |b|.
fn worst(a: &[f64], b: &[f64]) -> f64 {
    let peak = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(peak > 1.0, "the law asks for a force: peak {peak} N");
    a.iter()
        .zip(b)
        .skip(1)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / peak
}

#[test]
fn the_compensated_f_d_is_the_feedthrough_f_d_of_the_true_state_at_the_next_sample() {
    let samples = plant_run();
    // forceLaw: bilinear H-infinity (its W1 filter advanced to t_k+1 by both), LQR
    for (law, name) in [(1, "hinf"), (2, "lqr")] {
        let normal = Ctrl::instantiate(&format!("truth-{name}"));
        let compensated = delayed(&format!("compensated-{name}"));
        let late = delayed(&format!("late-{name}"));
        configure(&normal, law, false);
        configure(&compensated, law, true);
        configure(&late, law, false);
        let truth = f_d_run(&normal, &samples);
        let (with, without) = (f_d_run(&compensated, &samples), f_d_run(&late, &samples));
        let (e_with, e_without) = (worst(&with, &truth), worst(&without, &truth));
        println!("{name}: compensated {e_with:.2e}, uncompensated {e_without:.2e} of peak f_d");
        // Measured: 5.2e-12 (H-infinity) and 3.6e-12 (LQR) of peak f_d with the plant's
        // default tolerances (1e-10); a step late 7.9e-2 / 4.9e-2.
        assert!(e_with < 1e-9, "{name}: {e_with:e}");
        assert!(e_without > 1e-3, "{name}: {e_without:e}");
    }
}

#[test]
fn with_direct_feedthrough_the_compensation_changes_nothing() {
    let samples = plant_run();
    let plain = Ctrl::instantiate("feedthrough-plain");
    let flagged = Ctrl::instantiate("feedthrough-flagged");
    configure(&plain, 1, false);
    configure(&flagged, 1, true);
    assert_eq!(f_d_run(&plain, &samples), f_d_run(&flagged, &samples));
}

#[test]
fn compensated_steps_do_not_allocate() {
    let samples = plant_run();
    for feedback in [0, 1] {
        let c = delayed(&format!("alloc-{feedback}"));
        configure(&c, 1, true);
        assert_eq!(c.set_int("feedback", feedback), fmi2OK);
        c.init();
        let vrs = input_vrs(&c);
        // the first step samples the model for its step size (allocates once)
        set_all(&c, &vrs, &samples[0]);
        assert_eq!(c.step(0.0, H), fmi2OK);
        let v = c.vr("f_d");
        let mut out = 0.0;
        let before = fmi2_export::testing::allocations();
        for (k, s) in samples.iter().enumerate().take(300).skip(1) {
            set_all(&c, &vrs, s);
            unsafe { fmi2GetReal(c.c, &v, 1, &mut out) };
            assert_eq!(c.step(k as f64 * H, H), fmi2OK);
        }
        assert_eq!(fmi2_export::testing::allocations() - before, 0);
        assert!(out.is_finite() && out != 0.0);
    }
}

#[test]
fn a_step_the_kalman_filter_cannot_take_leaves_the_outputs_of_t_k() {
    // A 1000 s step: the discrete Riccati equation of the model sampled with it has no
    // stabilizing solution (semiactive's KalmanDesign::sampled refuses it).
    let samples = plant_run();
    for compensated in [false, true] {
        let c = delayed(&format!("discard-{compensated}"));
        configure(&c, 1, compensated);
        assert_eq!(c.set_int("feedback", 1), fmi2OK);
        c.init();
        let vrs = input_vrs(&c);
        for (k, s) in samples.iter().enumerate().take(100) {
            set_all(&c, &vrs, s);
            assert_eq!(c.step(k as f64 * H, H), fmi2OK);
        }
        set_all(&c, &vrs, &samples[100]);
        let before = c.outputs();
        assert!(before.iter().any(|x| *x != 0.0));
        assert_eq!(c.step(100.0 * H, 1e3), fmi2Discard);
        let said: Vec<_> = fmi2_export::testing::messages(&c.name)
            .into_iter()
            .map(|m| m.text)
            .collect();
        assert!(
            said.iter()
                .any(|m| m.contains("Kalman filter for the step h = 1000")),
            "{said:?}"
        );
        assert_eq!(c.outputs(), before, "compensated {compensated}");
    }
}
