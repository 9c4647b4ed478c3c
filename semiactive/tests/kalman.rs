//! The Kalman estimator (semiactive::kalman, SPEC section 7) against closed forms, and the
//! structure files it is verified on.

use semiactive::structure::StructureFile;

fn structure(name: &str) -> StructureFile {
    let path = format!("{}/../structures/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    StructureFile::parse(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

#[test]
fn the_dyke_file_rebuilds_the_published_stiffness_and_damping_matrices() {
    // Dyke, Spencer, Sain & Carlson (1996), as SPEC section 8 prints them.
    let k_paper = [[12.0, -6.84, 0.0], [-6.84, 13.7, -6.84], [0.0, -6.84, 6.84]];
    let c_paper = [
        [175.0, -50.0, 0.0],
        [-50.0, 100.0, -50.0],
        [0.0, -50.0, 50.0],
    ];
    let s = structure("dyke_1996");
    assert_eq!(s.name, "dyke_1996");
    assert_eq!(s.m, [98.3; 3]);
    let b = s.building().unwrap();
    let (k, c) = (b.stiffness_matrix(), b.damping_matrix());
    for i in 0..3 {
        for j in 0..3 {
            // The paper prints K to 3 digits (13.7 for k2 + k3 = 13.68): half its last digit.
            assert!(
                (k[(i, j)] - 1e5 * k_paper[i][j]).abs() <= 0.05e5,
                "K[{i}][{j}]"
            );
            assert!((c[(i, j)] - c_paper[i][j]).abs() < 1e-12, "C[{i}][{j}]");
        }
    }
}

use nalgebra::{DMatrix, DVector};
use semiactive::damper::{Damper, LuGreParams};
use semiactive::design_model::DesignError;
use semiactive::excitation::BandLimitedRandom;
use semiactive::kalman::{KalmanDesign, KalmanNoise, Sensors};
use semiactive::linalg::spectral_abscissa;
use semiactive::plant::{IsolatedPlant, PlantConfig, PlantInputs, PlantOutputs};
use semiactive::structure::ShearBuilding;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

#[test]
fn one_story_with_a_displacement_sensor_matches_the_riccati_solution_by_hand() {
    // N = 1, c = 0 (w^2 = k/m), y = x: A P + P A^T - P C^T C P / r + e q e^T = 0 by its entries
    // (1,1): 2 p12 = p11^2 / r; (2,2): -2 w^2 p12 - p12^2 / r + q = 0;
    // (1,2): p22 = w^2 p11 + p11 p12 / r.
    let (m, k, q, r): (f64, f64, f64, f64) = (2.0, 50.0, 0.3, 1e-4);
    let w2 = k / m;
    let p12 = r * (-w2 + (w2 * w2 + q / r).sqrt());
    let p11 = (2.0 * r * p12).sqrt();
    let p22 = w2 * p11 + p11 * p12 / r;
    let b = ShearBuilding::new(vec![m], vec![k], vec![0.0]).unwrap();
    let sensors = Sensors {
        accelerations: vec![],
        displacement_x1: true,
    };
    let noise = KalmanNoise {
        q,
        r_disp: r,
        ..KalmanNoise::default()
    };
    let d = KalmanDesign::new(&b, &sensors, &noise).unwrap();
    for (got, want) in [
        (d.p[(0, 0)], p11),
        (d.p[(0, 1)], p12),
        (d.p[(1, 0)], p12),
        (d.p[(1, 1)], p22),
        (d.l[(0, 0)], p11 / r),
        (d.l[(1, 0)], p12 / r),
    ] {
        assert!(rel(got, want) < 1e-10, "{got} vs {want}");
    }
}

#[test]
fn one_story_with_an_acceleration_sensor_sees_the_force_as_a_known_input() {
    // y = a = (-k x - c x' - f) / m: C is A's second row, d = -1/m, b = [0, -1/m], e = [0, -1].
    let b = ShearBuilding::new(vec![2.0], vec![50.0], vec![0.5]).unwrap();
    let sensors = Sensors {
        accelerations: vec![0],
        displacement_x1: false,
    };
    let d = KalmanDesign::new(&b, &sensors, &KalmanNoise::default()).unwrap();
    assert_eq!(d.c.as_slice(), [-25.0, -0.25]);
    assert_eq!((d.d[0], d.b[1], d.e[1]), (-0.5, -0.5, -1.0));
    // The filter's residual computed here, not by the solver.
    let r_inv = 1.0 / d.r[0];
    let lhs = &d.a * &d.p + &d.p * d.a.transpose() - &d.p * d.c.transpose() * &d.c * &d.p * r_inv
        + &d.e * d.e.transpose() * d.noise.q;
    assert!(lhs.norm() < 1e-9 * (d.p.norm() * d.a.norm()), "{lhs}");
}

fn check_design(name: &str) -> KalmanDesign {
    let b = structure(name).building().unwrap();
    let n = b.stories();
    let d = KalmanDesign::new(&b, &Sensors::full(n), &KalmanNoise::default()).unwrap();
    let p = &d.p;
    assert!(
        (p - p.transpose()).norm() <= 1e-12 * p.norm(),
        "{name}: P symmetric"
    );
    assert!(
        p.clone().cholesky().is_some(),
        "{name}: P positive definite (every state is uncertain)"
    );
    let r_inv = DMatrix::from_diagonal(&d.r.map(|x| 1.0 / x));
    let l = p * d.c.transpose() * &r_inv;
    assert!(
        (&l - &d.l).norm() <= 1e-12 * l.norm(),
        "{name}: L = P C^T R^-1"
    );
    let lhs = &d.a * p + p * d.a.transpose() - p * d.c.transpose() * &r_inv * &d.c * p
        + &d.e * d.e.transpose() * d.noise.q;
    let scale = 2.0 * d.a.norm() * p.norm()
        + (d.c.transpose() * &r_inv * &d.c).norm() * p.norm().powi(2)
        + d.noise.q * d.e.norm_squared();
    assert!(
        lhs.norm() < 1e-11 * scale,
        "{name}: residual {:e}",
        lhs.norm() / scale
    );
    let (abscissa, _) = spectral_abscissa(&d.estimator_matrix()).unwrap();
    assert!(abscissa < 0.0, "{name}: A - L C Hurwitz ({abscissa})");
    d
}

#[test]
fn the_designs_of_the_three_structures_solve_the_filter_riccati_equation() {
    for name in ["four_story_lab", "ten_story_lab", "dyke_1996"] {
        check_design(name);
    }
}

#[test]
fn a_sensor_at_a_node_of_a_mode_is_refused_as_unobservable() {
    // m = [1, 1, 1], k = [1, 1, 2], c = k / 10: the mode [1, 0, -1/2] (K v = 2 M v, C v = 0.2 M v)
    // does not move floor 2, so a[2] alone cannot see it (2 of the 6 states).
    let b = ShearBuilding::new(vec![1.0; 3], vec![1.0, 1.0, 2.0], vec![0.1, 0.1, 0.2]).unwrap();
    let alone = Sensors {
        accelerations: vec![1],
        displacement_x1: false,
    };
    let e = KalmanDesign::new(&b, &alone, &KalmanNoise::default()).unwrap_err();
    assert!(matches!(e, DesignError::Unobservable(_)), "{e:?}");
    let text = e.to_string();
    assert!(
        text.contains("2 of the design model's 6 states") && text.contains("a[2]"),
        "{text}"
    );
    // One more sensor off the node sees it; no sensors see nothing.
    let more = Sensors {
        accelerations: vec![1, 2],
        displacement_x1: false,
    };
    assert!(KalmanDesign::new(&b, &more, &KalmanNoise::default()).is_ok());
    let none = Sensors {
        accelerations: vec![],
        displacement_x1: false,
    };
    let text = KalmanDesign::new(&b, &none, &KalmanNoise::default())
        .unwrap_err()
        .to_string();
    assert!(
        text.contains("6 of the design model's 6") && text.contains("no sensors"),
        "{text}"
    );
}

/// A change to valid defaults that makes one parameter invalid.
type Invalidate<W> = fn(&mut W);

#[test]
fn noise_intensities_must_be_positive_and_finite() {
    let b = structure("four_story_lab").building().unwrap();
    let full = Sensors::full(4);
    let cases: [(&str, Invalidate<KalmanNoise>); 3] = [
        ("kfQ", |n| n.q = 0.0),
        ("kfRa", |n| n.r_accel = -1.0),
        ("kfRx", |n| n.r_disp = f64::NAN),
    ];
    for (name, change) in cases {
        let mut noise = KalmanNoise::default();
        change(&mut noise);
        match KalmanDesign::new(&b, &full, &noise) {
            Err(DesignError::Parameter(p)) => assert_eq!(p.name, name),
            other => panic!("{name}: {other:?}"),
        }
    }
}

#[test]
fn the_estimator_step_is_exact_for_held_inputs() {
    let d = check_design("four_story_lab");
    let (a, x) = ([0.3, -0.2, 0.5, 0.1], [2e-3, 0.0, 0.0, 0.0]);
    // One step of h equals two of h/2 (exp(F h) = exp(F h/2)^2): exact, not a one-step rule.
    let mut one = d.estimator();
    let mut two = d.estimator();
    one.advance(1.5, &a, &x, 2e-3);
    two.advance(1.5, &a, &x, 1e-3);
    two.advance(1.5, &a, &x, 1e-3);
    let (e1, e2) = (
        DVector::from_column_slice(one.estimate()),
        DVector::from_column_slice(two.estimate()),
    );
    assert!((&e1 - &e2).norm() < 1e-12 * e1.norm(), "{e1} vs {e2}");
    // Held long enough, it reaches the equilibrium -F^-1 G_u u of x_hat' = F x_hat + G_u u.
    let u = DVector::from_column_slice(&[1.5, 0.3, -0.2, 0.5, 0.1, 2e-3]);
    let want = -d
        .estimator_matrix()
        .lu()
        .solve(&(d.input_matrix() * u))
        .unwrap();
    for _ in 0..400 {
        one.advance(1.5, &a, &x, 0.5);
    }
    let got = DVector::from_column_slice(one.estimate());
    assert!(
        (&got - &want).norm() < 1e-9 * want.norm(),
        "{got} vs {want}"
    );
    // The slowest error mode decays faster than the structure's slowest mode.
    let slowest = |m: &DMatrix<f64>| spectral_abscissa(m).unwrap().0;
    let (filter, open) = (slowest(&d.estimator_matrix()), slowest(&d.a));
    println!("slowest pole: estimator {filter}, structure {open}");
    assert!(
        filter < 2.0 * open,
        "slowest estimator pole {filter}, structure {open}"
    );
}

/// The four-story lab building and the plant of it with `damper` (tight integrator tolerances).
fn four_story_plant(damper: Damper) -> (ShearBuilding, IsolatedPlant) {
    let b = structure("four_story_lab").building().unwrap();
    let plant = IsolatedPlant::new(PlantConfig {
        rel_tol: 1e-8,
        abs_tol: 1e-12,
        ..PlantConfig::new(b.clone(), damper, LuGreParams::V_MAX)
    })
    .unwrap();
    (b, plant)
}

/// Runs the four-story plant with `damper` at voltage `v` under 4 s of the 0-20 Hz random motion
/// at 1 ms; `estimate` gets the plant's outputs at each sample, advances its estimator over the
/// step and returns the estimate of (x[1], xd[1]) at that sample. Returns the RMS errors of
/// x[1] and xd[1] after 1 s relative to their RMS, and the one-step floor h RMS(ag) / RMS(xd[1]).
fn estimation_run(
    damper: Damper,
    v: f64,
    mut estimate: impl FnMut(&PlantOutputs) -> (f64, f64),
) -> ([f64; 2], f64) {
    let (_, mut plant) = four_story_plant(damper);
    let ag = BandLimitedRandom::lasting(4.0).samples();
    let (mut out, mut scratch) = plant.output_buffers();
    let (mut err, mut sig, mut ag2) = ([0.0; 2], [0.0; 2], 0.0);
    for (k, &g) in ag.iter().enumerate() {
        let u = PlantInputs {
            ag: g,
            v,
            f_act: 0.0,
        };
        plant.outputs(&u, &mut out, &mut scratch);
        let (x1_hat, xd1_hat) = estimate(&out);
        if k >= 1000 {
            for (j, (truth, hat)) in [(out.x[0], x1_hat), (out.xd[0], xd1_hat)]
                .into_iter()
                .enumerate()
            {
                err[j] += (truth - hat).powi(2);
                sig[j] += truth * truth;
            }
            ag2 += g * g;
        }
        plant.step(&u, 1e-3).unwrap();
    }
    let floor = 1e-3 * (ag2 / sig[1]).sqrt();
    ([(err[0] / sig[0]).sqrt(), (err[1] / sig[1]).sqrt()], floor)
}

/// [`estimation_run`] with the continuous filter: the estimate at t_k from the samples up to
/// t_(k-1), each held over its step.
fn estimation_errors(damper: Damper, v: f64) -> ([f64; 2], f64) {
    let (b, _) = four_story_plant(damper);
    let d = KalmanDesign::new(&b, &Sensors::full(4), &KalmanNoise::default()).unwrap();
    let mut est = d.estimator();
    estimation_run(damper, v, |out| {
        let e = est.estimate();
        let hat = (e[0], e[4]);
        est.advance(out.f, &out.a, &out.x, 1e-3);
        hat
    })
}

#[test]
fn the_estimate_follows_the_plant_up_to_the_unknown_ground_motion_of_one_step() {
    // The plant (design model = plant) under the 0-20 Hz random motion; the estimator sees
    // a[i], x[1] and f at each 1 ms sample, held over the step (the FMU's timing), never ag. The
    // estimate at t_k uses the samples up to t_(k-1), so xd[1] misses the unknown ground motion
    // of the last step, about h RMS(ag): the floor no estimator without ag can beat. With the
    // damper the force moves within the step while the estimator holds its sample (the damper
    // nearly locks the isolation layer, so xd[1] is small against h RMS(ag)).
    for (what, damper, v, xd_bound) in [
        ("no damper", Damper::None, 0.0, 0.02),
        (
            "LuGre at 0 V",
            Damper::LuGre(LuGreParams::TABLE_I_CONVERGED),
            0.0,
            0.35,
        ),
        (
            "LuGre at 0.5 V",
            Damper::LuGre(LuGreParams::TABLE_I_CONVERGED),
            0.5,
            0.75,
        ),
    ] {
        let ([ex, exd], floor) = estimation_errors(damper, v);
        println!(
            "{what}: RMS error / RMS: x[1] {ex:.2e}, xd[1] {exd:.2e} (one-step floor {floor:.2e})"
        );
        assert!(ex < 0.02, "{what}: x[1] {ex}");
        assert!(
            exd < xd_bound && exd < 3.0 * floor,
            "{what}: xd[1] {exd}, floor {floor}"
        );
    }
}

#[test]
fn the_sampled_gain_tends_to_the_continuous_gain_times_h_as_the_step_shrinks() {
    // With R_d = R / h and Q_d ~ Q h, the measurement update M of a short step is L h (the
    // continuous filter's correction over the step); the force error kfQf is a sampling effect.
    let b = structure("four_story_lab").building().unwrap();
    let exact_force = KalmanNoise {
        q_force: 0.0,
        ..KalmanNoise::default()
    };
    let d = KalmanDesign::new(&b, &Sensors::full(4), &exact_force).unwrap();
    for (h, bound) in [(1e-5, 5e-2), (1e-7, 5e-4)] {
        let s = d.sampled(h).unwrap();
        let rel = (&s.m / h - &d.l).norm() / d.l.norm();
        println!(
            "h = {h:e}: |M/h - L| / |L| = {rel:.2e}, residual {:.1e}",
            s.residual_normalized
        );
        assert!(rel < bound, "h = {h}: {rel}");
    }
}

/// RMS errors of x[1] and xd[1] after 1 s relative to their RMS for the current estimator of the
/// sampled filter (correct with the sample of t_k, then predict) on the four-story plant with
/// the LuGre damper at `v`.
fn current_estimation_errors(v: f64) -> [f64; 2] {
    let damper = Damper::LuGre(LuGreParams::TABLE_I_CONVERGED);
    let (b, _) = four_story_plant(damper);
    let d = KalmanDesign::new(&b, &Sensors::full(4), &KalmanNoise::default()).unwrap();
    let mut est = d.current_estimator();
    estimation_run(damper, v, |out| {
        est.measure(out.f, &out.a, &out.x);
        let e = est.estimate();
        let hat = (e[0], e[4]);
        est.advance(out.f, &out.a, &out.x, 1e-3).unwrap();
        hat
    })
    .0
}

#[test]
fn the_current_estimate_follows_the_plant_with_the_friction_damper() {
    // The same runs as the continuous filter's above (27 % / 68 % for xd[1]; here 4.6 % / 10 %,
    // the 0.5 V damper nearly locks the layer: RMS xd[1] 1.7 mm/s): corrected with the
    // sample of t_k and with the force held over the step as an uncertain input (kfQf), the
    // sampled filter estimates the sticking and slipping isolation layer.
    for v in [0.0, 0.5] {
        let [ex, exd] = current_estimation_errors(v);
        println!(
            "LuGre at {v} V, current estimator: RMS error / RMS: x[1] {ex:.2e}, xd[1] {exd:.2e}"
        );
        assert!(ex < 0.01 && exd < 0.15, "{v} V: x[1] {ex}, xd[1] {exd}");
    }
}

/// A master that counts time in integer nanoseconds (OSP libcosim) hands over 1 ms steps that
/// differ in the last bits: they share one design (no redesign, so no allocation, per step); a
/// step that really differs gets its own.
#[test]
fn steps_that_differ_in_the_last_bits_share_one_sampled_design() {
    let (b, _) = four_story_plant(Damper::LuGre(LuGreParams::TABLE_I_CONVERGED));
    let d = KalmanDesign::new(&b, &Sensors::full(4), &KalmanNoise::default()).unwrap();
    let mut est = d.current_estimator();
    let designed_for = |est: &semiactive::kalman::CurrentEstimator| {
        let mut s = Vec::new();
        est.state(&mut s);
        *s.last().unwrap()
    };
    est.prepare(1e-3).unwrap();
    // 0.001 s as libcosim's nanosecond clock gives it between t = 2.001 s and 2.002 s.
    let from_nanoseconds: f64 = 2_002_000_000.0 * 1e-9 - 2_001_000_000.0 * 1e-9;
    assert_ne!(from_nanoseconds.to_bits(), 1e-3f64.to_bits());
    est.prepare(from_nanoseconds).unwrap();
    assert_eq!(designed_for(&est).to_bits(), 1e-3f64.to_bits());
    est.prepare(1.001e-3).unwrap();
    assert_eq!(designed_for(&est), 1.001e-3);
}

/// A controller state that is refused changes nothing. The refusal here comes from the last
/// part checked (the delay compensation's prediction, a negative step), after the voltage law's,
/// the weight filter's and the Kalman estimator's slices, which are all valid and differ from
/// the controller's own: a restore that set the parts one by one would keep those.
#[test]
fn a_refused_controller_state_changes_nothing() {
    use semiactive::controller::{ControllerConfig, ControllerInputs, MrDamperController};
    use semiactive::kalman::Feedback;
    let config = ControllerConfig {
        feedback: Feedback::Kalman,
        delay_compensation: true,
        ..ControllerConfig::default()
    };
    let stepped = |scale: f64| {
        let mut c = MrDamperController::new(config.clone()).unwrap();
        let n = c.stories();
        let x: Vec<f64> = (0..n).map(|i| scale * 1e-3 * (i + 1) as f64).collect();
        let xd = vec![scale * 0.02; n];
        let a = vec![scale * 0.5; n];
        for k in 0..20 {
            let u = ControllerInputs {
                x: &x,
                xd: &xd,
                a: &a,
                f_meas: scale * 30.0 * (k as f64 * 0.3).sin(),
                v_meas: 1.0,
            };
            c.advance(&u, 1.0, 1e-3).unwrap();
        }
        c
    };
    let mut c = stepped(1.0);
    let mut before = Vec::new();
    c.state(&mut before);
    let mut other = Vec::new();
    stepped(-2.0).state(&mut other);
    assert_ne!(other, before);
    stepped(-2.0)
        .set_state(&other)
        .expect("the other controller's state is valid");
    *other.last_mut().unwrap() = -1e-3;
    let err = c.set_state(&other).unwrap_err();
    assert!(err.contains("step size"), "{err}");
    let mut after = Vec::new();
    c.state(&mut after);
    let bits = |s: &[f64]| s.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(
        bits(&after),
        bits(&before),
        "a refused state changed the controller"
    );
}
