//! The delayed controller's delay compensation (issue 14, `delayCompensation`): against the
//! plant itself (semiactive, the controller's design model, no damper, driven by actuator force
//! pulses held over the steps; ag = 0, or a constant 0.5 m/s2 from t = 0.1 s), the compensated
//! delayed controller's f_d published at t_(k+1) is the feedthrough controller's f_d from the
//! true states at t_(k+1), to the plant integrator's tolerance (under the ground-acceleration
//! step once two samples after it exist: the held ag_hat is the step's); the uncompensated one
//! is a step late, and a prediction with ag = 0 misses the step. No effect with direct
//! feedthrough; no allocation in doStep; a step the Kalman filter cannot be sampled with leaves
//! the outputs of t_k. In the closed loop of the ideal cases (the published f_d / f_sa drives the
//! actuator, f_meas is the force of the step before) the prediction is exact when it holds the
//! published output (`predictionForce`), and not when it holds f_meas.

use fmi2_export::types::*;
use mr_damper_controller::*;
use semiactive::damper::Damper;
use semiactive::design_model::force_input;
use semiactive::design_model::state_matrix;
use semiactive::plant::{IsolatedPlant, PlantConfig, PlantInputs, PlantOutputs};
use semiactive::prediction::StatePredictor;
use semiactive::sampling::zero_order_hold;
use semiactive::structure::StructureFile;

#[global_allocator]
static GLOBAL: fmi2_export::testing::CountingAllocator = fmi2_export::testing::CountingAllocator;

mod support;
use support::{delayed, input_vrs, quiet_warnings, set_all, Ctrl};

const H: f64 = 1e-3;
const STEPS: usize = 1500;

/// The actuator force over [t_k, t_k+1]: +-20 N pulses of 40 ms every 300 ms.
fn pulse(k: usize) -> f64 {
    let sign = if (k / 300).is_multiple_of(2) {
        1.0
    } else {
        -1.0
    };
    match k % 300 {
        0..40 => 20.0 * sign,
        _ => 0.0,
    }
}

/// The ground acceleration step: 0.5 m/s2 over [t_k, t_k+1] from t = 0.1 s (k = 100) on.
const AG_STEP: f64 = 0.5;
const AG_FROM: usize = 100;

fn ag_step(k: usize) -> f64 {
    if k >= AG_FROM {
        AG_STEP
    } else {
        0.0
    }
}

/// The plant's measurements at each t_k (x, xd, a, f_meas = f_total = f_act), from 5 mm of
/// isolation-layer displacement at rest, ag = 0, with the default integrator tolerances.
fn plant_run() -> Vec<[f64; 13]> {
    plant_run_with(|_| 0.0)
}

/// The four-story lab plant with `damper` (its vMax `v_max`), the isolation layer displaced by
/// `x1` [m] at rest, the default integrator tolerances.
fn lab_plant(damper: Damper, v_max: f64, x1: f64) -> IsolatedPlant {
    let building = StructureFile::four_story_lab().building().unwrap();
    let mut plant = IsolatedPlant::new(PlantConfig::new(building, damper, v_max)).unwrap();
    let mut y = plant.state().to_vec();
    y[0] = x1;
    plant.set_state(&y).unwrap();
    plant
}

/// The controller's inputs from the plant's outputs: x, xd, a, then `f_meas`.
fn measured(out: &PlantOutputs, f_meas: f64) -> [f64; 13] {
    let mut vals = [0.0; 13];
    vals[..4].copy_from_slice(&out.x);
    vals[4..8].copy_from_slice(&out.xd);
    vals[8..12].copy_from_slice(&out.a);
    vals[12] = f_meas;
    vals
}

/// As [`plant_run`] with the ground acceleration `ag(k)` held over [t_k, t_k+1].
fn plant_run_with(ag: impl Fn(usize) -> f64) -> Vec<[f64; 13]> {
    let mut plant = lab_plant(Damper::None, 0.0, 5e-3);
    let (mut out, mut scratch) = plant.output_buffers();
    (0..=STEPS)
        .map(|k| {
            let u = PlantInputs {
                ag: ag(k),
                v: 0.0,
                f_act: pulse(k),
            };
            plant.outputs(&u, &mut out, &mut scratch);
            let vals = measured(&out, u.f_act);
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

/// predictionForce: 0 measured, 1 identified (the default), 2 desired, 3 semiActive.
const MEASURED: i32 = 0;
const IDENTIFIED: i32 = 1;
const DESIRED: i32 = 2;
const SEMI_ACTIVE: i32 = 3;

/// The law, the compensation, and predictionForce = measured: these samples' f_meas is the force
/// over [t_k, t_k+1] (the actuator pulse), not a damper's.
fn configure(c: &Ctrl, force_law: i32, compensated: bool) {
    assert_eq!(c.set_int("forceLaw", force_law), fmi2OK);
    assert_eq!(c.set_bool("delayCompensation", compensated), fmi2OK);
    assert_eq!(c.set_int("predictionForce", MEASURED), fmi2OK);
}

/// Largest |a_k - b_k| over k >= 1, relative to the peak |b|.
fn worst(a: &[f64], b: &[f64]) -> f64 {
    worst_but(a, b, &[])
}

/// [`worst`] over k >= 1 but the samples `skip`.
fn worst_but(a: &[f64], b: &[f64], skip: &[usize]) -> f64 {
    let peak = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(peak > 1.0, "the law asks for a force: peak {peak} N");
    a.iter()
        .zip(b)
        .enumerate()
        .skip(1)
        .filter(|(k, _)| !skip.contains(k))
        .fold(0.0f64, |m, (_, (x, y))| m.max((x - y).abs()))
        / peak
}

/// The samples with x, xd at t_k (k >= 1) replaced by the prediction with ag = 0 from t_k-1,
/// Phi s + gamma f_meas (the compensation before ag_hat; nalgebra's exponential of the
/// four-story design model).
fn predicted_with_ag_zero(samples: &[[f64; 13]]) -> Vec<[f64; 13]> {
    let building = StructureFile::four_story_lab().building().unwrap();
    let (phi, gamma) = zero_order_hold(&state_matrix(&building), &force_input(&building), H);
    let mut out = samples.to_vec();
    for k in 1..samples.len() {
        let (s, f) = (&samples[k - 1][..8], samples[k - 1][12]);
        for i in 0..8 {
            out[k][i] = (0..8).map(|j| phi[(i, j)] * s[j]).sum::<f64>() + gamma[i] * f;
        }
    }
    out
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
        // Measured: 6.0e-12 (H-infinity) and 3.7e-12 (LQR) of peak f_d with the plant's
        // default tolerances (1e-10; 5.2e-12 / 3.6e-12 with ag = 0 held); a step late
        // 7.9e-2 / 4.9e-2.
        assert!(e_with < 1e-9, "{name}: {e_with:e}");
        assert!(e_without > 1e-3, "{name}: {e_without:e}");
    }
}

#[test]
fn under_a_ground_acceleration_step_the_held_ag_hat_makes_the_prediction_exact_again() {
    let samples = plant_run_with(ag_step);
    // The prediction published at t_101 was made at t_100 with the miss of [t_99, t_100] (ag 0):
    // the one sample that cannot know the step.
    let blind = [AG_FROM + 1];
    for (law, name) in [(1, "hinf"), (2, "lqr")] {
        let normal = Ctrl::instantiate(&format!("ag-truth-{name}"));
        let compensated = delayed(&format!("ag-compensated-{name}"));
        configure(&normal, law, false);
        configure(&compensated, law, true);
        let truth = f_d_run(&normal, &samples);
        let with = f_d_run(&compensated, &samples);
        let e_with = worst_but(&with, &truth, &blind);
        let e_blind = (with[AG_FROM + 1] - truth[AG_FROM + 1]).abs();
        println!("{name}: ag step, compensated {e_with:.2e} of peak f_d, at t_101 {e_blind:.2e} N");
        // Measured: 6.1e-12 (H-infinity) / 3.7e-12 (LQR) of peak f_d; at t_101 10 N / 1.7e-2 N.
        assert!(e_with < 1e-9, "{name}: {e_with:e}");
        assert!(
            e_blind > 1e-3,
            "{name}: the step is not seen at t_101: {e_blind:e}"
        );
    }
    // The ag = 0 prediction of the same states through the LQR law (static: f_d = f_d(state)):
    // it misses gamma_ag 0.5 m/s2 at every step after the step.
    let lqr_truth = {
        let c = Ctrl::instantiate("ag-truth-lqr-2");
        configure(&c, 2, false);
        f_d_run(&c, &samples)
    };
    let ag_zero = Ctrl::instantiate("ag-zero-lqr");
    configure(&ag_zero, 2, false);
    let ag_zero = f_d_run(&ag_zero, &predicted_with_ag_zero(&samples));
    let e_zero = worst_but(&ag_zero, &lqr_truth, &blind);
    let e_zero_before = worst_but(&ag_zero[..=AG_FROM], &lqr_truth[..=AG_FROM], &[]);
    println!(
        "lqr: prediction with ag = 0 {e_zero:.2e} of peak f_d, before the step {e_zero_before:.2e}"
    );
    assert!(
        e_zero_before < 1e-9,
        "the ag = 0 prediction before the step: {e_zero_before:e}"
    );
    // Measured: 3.5e-4 of peak f_d (5.6e-13 before the step).
    assert!(e_zero > 1e-6, "ag = 0 under the step: {e_zero:e}");
}

#[test]
fn the_held_ground_acceleration_is_zero_without_and_the_step_with_it() {
    // semiactive's predictor on the plant's full states: ag_hat = 0 to round-off with ag = 0,
    // 0.5 m/s2 from the second sample after the step.
    let building = StructureFile::four_story_lab().building().unwrap();
    for (ag, name) in [(0.0, "ag = 0"), (AG_STEP, "ag step")] {
        let samples = plant_run_with(|k| if k >= AG_FROM { ag } else { 0.0 });
        let mut p = StatePredictor::new(&building);
        let mut worst_before = 0.0f64;
        let mut worst_after = 0.0f64;
        for (k, s) in samples.iter().enumerate() {
            p.predict(&s[..4], &s[4..8], s[12], H);
            // ag_hat(k) from the miss over [t_k-1, t_k], which held ag(k-1).
            let expected = if k > AG_FROM { ag } else { 0.0 };
            let e = (p.ag_hat() - expected).abs();
            if k <= AG_FROM {
                worst_before = worst_before.max(e);
            } else {
                worst_after = worst_after.max(e);
            }
        }
        println!("{name}: |ag_hat - ag| before {worst_before:.2e}, after {worst_after:.2e} m/s2");
        // Measured: 6.1e-11 before, 2.5e-10 m/s2 after t_100, with ag = 0 and with the step (the
        // plant integrator's 1e-10 tolerances over h = 1 ms, divided by about h)
        assert!(worst_before < 1e-9 && worst_after < 1e-9, "{name}");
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
        quiet_warnings(&c);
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

#[test]
fn the_fmu_state_carries_what_the_held_ground_acceleration_needs() {
    // Under the ground-acceleration step: a fresh instance restored from the serialized state
    // repeats the run bit for bit only if the state holds the previous prediction (else its
    // first ag_hat would be 0).
    let samples = plant_run_with(ag_step);
    for feedback in [0, 1] {
        let run = |c: &Ctrl, from: usize, to: usize| -> Vec<f64> {
            let vrs = input_vrs(c);
            let mut all = Vec::new();
            for (k, s) in samples.iter().enumerate().take(to).skip(from) {
                set_all(c, &vrs, s);
                all.extend(c.outputs());
                assert_eq!(c.step(k as f64 * H, H), fmi2OK);
            }
            all
        };
        let c = delayed(&format!("state-{feedback}"));
        configure(&c, 1, true);
        assert_eq!(c.set_int("feedback", feedback), fmi2OK);
        c.init();
        run(&c, 0, 150);
        let mut s = c.get_fmu_state();
        let bytes = c.serialize(s);
        let first = run(&c, 150, 300);
        assert_eq!(unsafe { fmi2SetFMUstate(c.c, s) }, fmi2OK);
        assert_eq!(run(&c, 150, 300), first, "feedback {feedback}: set state");
        let fresh = delayed(&format!("state-fresh-{feedback}"));
        configure(&fresh, 1, true);
        assert_eq!(fresh.set_int("feedback", feedback), fmi2OK);
        fresh.init();
        let mut t = fresh.restore(&bytes);
        assert_eq!(
            run(&fresh, 150, 300),
            first,
            "feedback {feedback}: fresh instance"
        );
        unsafe {
            fmi2FreeFMUstate(fresh.c, &mut t);
            fmi2FreeFMUstate(c.c, &mut s);
        }
    }
}

/// The closed loop of study cases (i) and (j): the delayed, compensated controller's `output`
/// (f_d or f_sa) read at t_k drives the ideal actuator over [t_k, t_k+1] (no damper; 5 mm initial
/// offset; ground acceleration `ag(k)`), and the controller measures, as every master gives it,
/// f_meas = the plant's f_total read at t_k before the new f_act is set: the force of the step
/// before. Returns that output at each t_k and the same output of a feedthrough controller set
/// to the true states at each t_k (what the compensation is to reproduce).
fn ideal_loop(
    output: &str,
    prediction_force: i32,
    ag: impl Fn(usize) -> f64,
    name: &str,
) -> (Vec<f64>, Vec<f64>) {
    let mut plant = lab_plant(Damper::None, 0.0, 5e-3);
    let compensated = delayed(&format!("loop-{name}"));
    let truth = Ctrl::instantiate(&format!("loop-truth-{name}"));
    configure(&compensated, 1, true);
    configure(&truth, 1, false);
    assert_eq!(
        compensated.set_int("predictionForce", prediction_force),
        fmi2OK
    );
    let (vrs, truth_vrs) = (input_vrs(&compensated), input_vrs(&truth));
    let (mut out, mut scratch) = plant.output_buffers();
    let mut f_before = 0.0;
    let (mut published, mut expected) = (Vec::new(), Vec::new());
    for k in 0..=STEPS {
        let mut u = PlantInputs {
            ag: ag(k),
            v: 0.0,
            f_act: f_before,
        };
        plant.outputs(&u, &mut out, &mut scratch);
        let vals = measured(&out, f_before);
        set_all(&compensated, &vrs, &vals);
        set_all(&truth, &truth_vrs, &vals);
        if k == 0 {
            for c in [&compensated, &truth] {
                assert_eq!(c.enter_init(), fmi2OK);
                assert_eq!(c.exit_init(), fmi2OK, "{}", c.last_error());
            }
        }
        published.push(compensated.get(output));
        expected.push(truth.get(output));
        if k == STEPS {
            break;
        }
        u.f_act = compensated.get(output);
        plant.step(&u, H).unwrap();
        f_before = u.f_act;
        let t = k as f64 * H;
        assert_eq!(
            compensated.step(t, H),
            fmi2OK,
            "{}",
            compensated.last_error()
        );
        assert_eq!(truth.step(t, H), fmi2OK, "{}", truth.last_error());
    }
    (published, expected)
}

#[test]
fn driving_an_ideal_actuator_the_prediction_holds_the_published_force_and_is_exact() {
    // predictionForce desired (f_d drives the actuator, case (i)), semiActive (f_sa, (j)).
    for (output, force, case) in [("f_d", DESIRED, "i"), ("f_sa", SEMI_ACTIVE, "j")] {
        for (ag_name, blind) in [("ag = 0", vec![]), ("ag step", vec![AG_FROM + 1])] {
            let ag = |k: usize| {
                if ag_name == "ag step" {
                    ag_step(k)
                } else {
                    0.0
                }
            };
            let tag = format!("{case}-{}", blind.len());
            let (held, truth) = ideal_loop(output, force, ag, &format!("{tag}-held"));
            let (measured, truth_m) = ideal_loop(output, MEASURED, ag, &format!("{tag}-measured"));
            let e_held = worst_but(&held, &truth, &blind);
            let e_measured = worst_but(&measured, &truth_m, &blind);
            println!(
                "({case}) {ag_name}: holding {output} {e_held:.2e}, holding f_meas {e_measured:.2e} of peak {output}"
            );
            // Measured: holding the published output 1.1e-11 to 2.6e-11 of peak, holding f_meas
            // (the force of the step before) 1.4e-1.
            assert!(e_held < 1e-9, "({case}) {ag_name}: {e_held:e}");
            assert!(e_measured > 1e-4, "({case}) {ag_name}: {e_measured:e}");
        }
    }
}

/// The closed loop with the MR damper (the plant's LuGre model, Table I; the proposed law,
/// bilinear H-infinity + adaptive inverse): the delayed, compensated controller's v read at t_k
/// drives the plant over [t_k, t_k+1]; ground acceleration 3 m/s2 at 1.5 Hz. Returns the RMS
/// over the run of the miss of the published xd_hat[1] (the prediction for t_k made at t_k-1)
/// against the plant's xd[1] at t_k, relative to the RMS one-step change of xd[1] (1: no better
/// than no prediction).
fn damper_loop_miss(prediction_force: i32, name: &str) -> f64 {
    use semiactive::damper::LuGreParams;
    let mut plant = lab_plant(
        Damper::LuGre(LuGreParams::TABLE_I_CONVERGED),
        LuGreParams::V_MAX,
        0.0,
    );
    let c = delayed(&format!("damper-loop-{name}"));
    assert_eq!(c.set_bool("delayCompensation", true), fmi2OK);
    assert_eq!(c.set_int("predictionForce", prediction_force), fmi2OK);
    let vrs = input_vrs(&c);
    let (mut out, mut scratch) = plant.output_buffers();
    let mut v = 0.0;
    let (mut miss, mut change, mut xd_before) = (0.0, 0.0, 0.0);
    let steps = 3000;
    for k in 0..=steps {
        let t = k as f64 * H;
        let mut u = PlantInputs {
            ag: 3.0 * (2.0 * std::f64::consts::PI * 1.5 * t).sin(),
            v,
            f_act: 0.0,
        };
        plant.outputs(&u, &mut out, &mut scratch);
        let vals = measured(&out, out.f);
        set_all(&c, &vrs, &vals);
        if k == 0 {
            assert_eq!(c.enter_init(), fmi2OK);
            assert_eq!(c.exit_init(), fmi2OK, "{}", c.last_error());
        }
        if k >= 2 {
            miss += (c.get("xd_hat[1]") - out.xd[0]).powi(2);
            change += (out.xd[0] - xd_before).powi(2);
        }
        xd_before = out.xd[0];
        if k == steps {
            break;
        }
        v = c.get("v");
        u.v = v;
        plant.step(&u, H).unwrap();
        assert_eq!(c.step(t, H), fmi2OK, "{}", c.last_error());
    }
    (miss / change).sqrt()
}

#[test]
fn with_the_damper_the_identified_voltage_effect_makes_the_prediction_better() {
    let measured = damper_loop_miss(MEASURED, "measured");
    let identified = damper_loop_miss(IDENTIFIED, "identified");
    println!("MR damper loop, RMS miss of xd_hat[1] / RMS one-step change: f_meas held {measured:.3}, identified {identified:.3}");
    // Measured: 1.270 holding f_meas (worse than no prediction: the force under the new voltage
    // is not the force at t_k), 0.046 with the identified change for the voltage step.
    assert!(identified < 0.5 * measured, "{identified} vs {measured}");
}
