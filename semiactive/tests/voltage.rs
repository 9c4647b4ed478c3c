//! The voltage laws (SPEC 2, 2.3) against the damper model of `damper/lugre.rs`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use semiactive::damper::LuGreParams;
use semiactive::identification::{theta_from_params, IdentifierConfig, PAPER_L, STATE_LEN};
use semiactive::integrator::Dopri5;
use semiactive::voltage::{
    clipped_on_off, inverse_voltage, VoltageController, VoltageLaw, VoltageLawConfig,
    DEFAULT_DELTA, VOLTAGE_STATE_LEN,
};
use std::f64::consts::PI;

const TRUTH: LuGreParams = LuGreParams::TABLE_I_CONVERGED;
const VMAX: f64 = LuGreParams::V_MAX;

fn controller(law: VoltageLaw) -> VoltageController {
    VoltageController::new(
        VoltageLawConfig {
            law,
            ..Default::default()
        },
        IdentifierConfig::default(),
    )
    .unwrap()
}

#[test]
fn exact_parameters_give_exactly_the_desired_force() {
    // The identifier holds the true parameters and the true z; then for every reachable f_d the
    // model force (LuGreParams::force, independent code) at the commanded voltage equals f_d.
    let mut ctrl = controller(VoltageLaw::AdaptiveInverse);
    let theta = theta_from_params(&TRUTH);
    let zmax = TRUTH.fc / TRUTH.sigma0a;
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    for _ in 0..20_000 {
        let z = rng.gen_range(-zmax..zmax);
        let xd = rng.gen_range(-0.1..0.1);
        let v_target = rng.gen_range(0.0..VMAX);
        let f_d = TRUTH.force(z, xd, v_target);
        let rho1 = TRUTH.sigma0b * z + TRUTH.sigma2b * xd;
        if rho1.abs() <= DEFAULT_DELTA || f_d.abs() < 1e-3 {
            continue; // delta region: v is not determined by the model; near-zero target
        }
        ctrl.identifier_mut().set_estimates(theta, z);
        // f_meas and v_prev only enter through the observer's completion, absent after
        // set_estimates.
        let v = ctrl.command(f_d, xd, 0.0, 0.0);
        let direct = inverse_voltage(f_d, xd, &theta, z, VMAX, DEFAULT_DELTA);
        assert_eq!(v, direct.v);
        let f = TRUTH.force(z, xd, v);
        let rel = (f - f_d).abs() / f_d.abs();
        worst = worst.max(rel);
        assert!(
            rel <= 1e-9,
            "z {z:e} xd {xd} v_target {v_target}: v {v}, f {f} vs f_d {f_d}"
        );
        assert!((v - v_target).abs() <= 1e-9 * (1.0 + f_d.abs() / rho1.abs()));
        checked += 1;
    }
    println!("{checked} reachable targets, worst relative force error {worst:e}");
    assert!(checked > 15_000);
}

#[test]
fn unreachable_targets_clip_at_zero_and_vmax() {
    let theta = theta_from_params(&TRUTH);
    let zmax = TRUTH.fc / TRUTH.sigma0a;
    // Sliding with x' > 0: the force grows with v (rho1 > 0).
    let (z, xd) = (zmax, 0.04);
    let f0 = TRUTH.force(z, xd, 0.0);
    let f1 = TRUTH.force(z, xd, VMAX);
    assert!(f1 > f0);
    let hi = inverse_voltage(f1 * 1.5, xd, &theta, z, VMAX, DEFAULT_DELTA);
    assert_eq!(hi.v, VMAX);
    assert!(hi.v_c > VMAX);
    let lo = inverse_voltage(0.5 * f0, xd, &theta, z, VMAX, DEFAULT_DELTA);
    assert_eq!(lo.v, 0.0);
    assert!(lo.v_c < 0.0);
    let opposite = inverse_voltage(-10.0, xd, &theta, z, VMAX, DEFAULT_DELTA);
    assert_eq!(
        opposite.v, 0.0,
        "a force against the velocity's dissipative sign"
    );
    // Just after a reversal, z against x': here the force falls with v (rho1 < 0), so a larger
    // target needs less voltage; still clipped into [0, vMax].
    let (z, xd) = (-0.2 * zmax, 0.05);
    let rho1 = TRUTH.sigma0b * z + TRUTH.sigma2b * xd;
    assert!(rho1 < -DEFAULT_DELTA, "{rho1}");
    let f0 = TRUTH.force(z, xd, 0.0);
    let f1 = TRUTH.force(z, xd, VMAX);
    assert!(f1 < f0);
    assert_eq!(
        inverse_voltage(f0 + 1.0, xd, &theta, z, VMAX, DEFAULT_DELTA).v,
        0.0
    );
    assert_eq!(
        inverse_voltage(f1 - 1.0, xd, &theta, z, VMAX, DEFAULT_DELTA).v,
        VMAX
    );
    let mid = inverse_voltage(0.5 * (f0 + f1), xd, &theta, z, VMAX, DEFAULT_DELTA);
    assert!((TRUTH.force(z, xd, mid.v) - 0.5 * (f0 + f1)).abs() < 1e-9 * f0.abs());
}

#[test]
fn constant_clipped_on_off_and_fixed_inverse_laws() {
    let c = VoltageController::new(
        VoltageLawConfig {
            law: VoltageLaw::Constant,
            v_const: 0.7,
            ..Default::default()
        },
        IdentifierConfig::default(),
    )
    .unwrap();
    assert_eq!(c.command(100.0, 0.1, 3.0, 0.0), 0.7);

    let c = controller(VoltageLaw::ClippedOnOff);
    assert_eq!(c.command(10.0, 0.1, 5.0, 0.0), VMAX);
    assert_eq!(c.command(4.0, 0.1, 5.0, 0.0), 0.0);
    assert_eq!(c.command(-10.0, 0.1, -5.0, 0.0), VMAX);
    assert_eq!(c.command(10.0, 0.1, -5.0, 0.0), 0.0);
    assert_eq!(clipped_on_off(10.0, 5.0, 2.0), 2.0);

    // The fixed inverse keeps the initial parameters while the adaptive identifier moves.
    let mut fixed = controller(VoltageLaw::FixedInverse);
    let mut adaptive = controller(VoltageLaw::AdaptiveInverse);
    let init = theta_from_params(&LuGreParams::TABLE_I_INITIAL);
    let mut z = 0.0;
    let dt = 1e-3;
    for k in 0..2000 {
        let t = k as f64 * dt;
        let xd = 0.04 * (2.0 * PI * t).sin();
        let v = 0.6 + 0.5 * (2.0 * PI * 0.7 * t).sin();
        let f = TRUTH.force(z, xd, v);
        fixed.update(xd, v, f, dt);
        adaptive.update(xd, v, f, dt);
        z += dt * TRUTH.z_rate(xd, z);
    }
    assert_eq!(fixed.fixed_observer().theta(), init);
    assert_ne!(fixed.identifier().theta(), init);
    let (f_d, xd, f_meas, v_prev) = (15.0, 0.03, 12.0, 0.5);
    let obs = fixed.fixed_observer();
    let z_fixed = obs.z_hat_at(xd, v_prev, f_meas);
    let expect = inverse_voltage(f_d, xd, &init, z_fixed, VMAX, DEFAULT_DELTA).v;
    assert_eq!(fixed.command(f_d, xd, f_meas, v_prev), expect);
    // Same inputs, adaptive law: uses the adapted theta.
    let id = adaptive.identifier();
    let expect = inverse_voltage(
        f_d,
        xd,
        &id.theta(),
        id.z_hat_at(xd, v_prev, f_meas),
        VMAX,
        DEFAULT_DELTA,
    )
    .v;
    assert_eq!(adaptive.command(f_d, xd, f_meas, v_prev), expect);
}

#[test]
fn controller_state_round_trip() {
    let mut a = controller(VoltageLaw::AdaptiveInverse);
    let mut z = 0.0;
    for k in 0..500 {
        let t = k as f64 * 1e-3;
        let xd = 0.03 * (5.0 * t).sin();
        let f = TRUTH.force(z, xd, 0.4);
        a.update(xd, 0.4, f, 1e-3);
        z += 1e-3 * TRUTH.z_rate(xd, z);
    }
    let s = a.state();
    assert_eq!(s.len(), VOLTAGE_STATE_LEN);
    let mut b = controller(VoltageLaw::AdaptiveInverse);
    b.set_state(&s).unwrap();
    assert_eq!(a, b);
    assert_eq!(
        a.command(10.0, 0.02, 8.0, 0.4),
        b.command(10.0, 0.02, 8.0, 0.4)
    );
    let mut bad = s;
    bad[16] = f64::NAN; // the frozen observer's z_hat
    assert!(b.set_state(&bad).is_err());
    assert_eq!(a, b, "a rejected state changes nothing");
}

/// Closed loop with the true damper (SPEC 4 ordering at 1 kHz): at t_k read x'_k and f_k
/// (measured with the previous voltage), command v_k, advance the controller, apply v_k over
/// [t_k, t_k+1]. The velocity is prescribed (a damper test rig). f_d = c x' with c stepping
/// randomly in [100, 600] N s/m. Returns RMS(f - f_d*)/RMS(f_d*) from 5 s on, f_d* = f_d clipped
/// to what the damper can give at that instant (force at 0 V .. at vMax), f = the force right
/// after the command.
fn tracking(law: VoltageLaw, l: f64) -> f64 {
    let mut ctrl = VoltageController::new(
        VoltageLawConfig {
            law,
            ..Default::default()
        },
        IdentifierConfig {
            l,
            ..IdentifierConfig::default()
        },
    )
    .unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let dt = 1e-3;
    let mut y = [0.0, 0.0, 0.0]; // z, x', t
    let mut ode = Dopri5::new(vec![TRUTH.fc / TRUTH.sigma0a, 0.05, 1.0], 1e-9, 1e-9);
    let (mut c, mut next) = (200.0, 0.0);
    let mut v_prev = 0.0;
    let (mut se, mut sf) = (0.0, 0.0);
    for k in 0..30_000 {
        let t = k as f64 * dt;
        if t >= next {
            c = rng.gen_range(100.0..600.0);
            next = t + rng.gen_range(0.2..1.0);
        }
        let (z, xd) = (y[0], y[1]);
        let f_meas = TRUTH.force(z, xd, v_prev);
        let f_d = c * xd;
        let v = ctrl.command(f_d, xd, f_meas, v_prev);
        assert!((0.0..=VMAX).contains(&v));
        ctrl.update(xd, v_prev, f_meas, dt);
        let (f_lo, f_hi) = (TRUTH.force(z, xd, 0.0), TRUTH.force(z, xd, VMAX));
        let target = f_d.clamp(f_lo.min(f_hi), f_lo.max(f_hi));
        if t >= 5.0 {
            se += (TRUTH.force(z, xd, v) - target).powi(2);
            sf += target * target;
        }
        v_prev = v;
        ode.integrate(&mut y, dt, &mut |y, dy| {
            let tt = y[2];
            let w = 2.0 * PI;
            let u = 0.04 * (w * 0.7 * tt).sin()
                + 0.015 * (w * 2.3 * tt).sin()
                + 0.005 * (w * 6.1 * tt).sin();
            dy[0] = TRUTH.z_rate(y[1], y[0]);
            dy[1] = (u - y[1]) / 0.01;
            dy[2] = 1.0;
        })
        .unwrap();
    }
    (se / sf).sqrt()
}

#[test]
fn adaptation_improves_force_tracking() {
    let adaptive = tracking(VoltageLaw::AdaptiveInverse, 0.0);
    let adaptive_l = tracking(VoltageLaw::AdaptiveInverse, PAPER_L);
    let fixed = tracking(VoltageLaw::FixedInverse, 0.0);
    let on_off = tracking(VoltageLaw::ClippedOnOff, 0.0);
    println!(
        "RMS(f - f_d*)/RMS(f_d*) from 5 s on: adaptive inverse {adaptive:.4} (L = 0), \
         {adaptive_l:.4} (L = 0.05); fixed inverse {fixed:.4}; clipped on-off {on_off:.4}"
    );
    assert!(adaptive < 0.01, "{adaptive}");
    assert!(adaptive_l < 0.02, "{adaptive_l}");
    assert!(fixed > 3.0 * adaptive, "{fixed} vs {adaptive}");
    assert!(on_off > fixed);
}

#[test]
fn the_force_change_for_a_voltage_step_is_the_damper_models() {
    // With the true parameters and z held, force_change_with_voltage (the delay compensation's
    // `identified` force) equals LuGreParams::force (independent code) at the new voltage minus
    // at the old one, for the adaptive identifier's model and the fixed inverse's.
    let theta = theta_from_params(&TRUTH);
    let zmax = TRUTH.fc / TRUTH.sigma0a;
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let mut worst: f64 = 0.0;
    for law in [VoltageLaw::AdaptiveInverse, VoltageLaw::FixedInverse] {
        // Both models start from the true parameters (the fixed inverse's stay there).
        let mut ctrl = VoltageController::new(
            VoltageLawConfig {
                law,
                ..Default::default()
            },
            IdentifierConfig::with_initial(TRUTH),
        )
        .unwrap();
        for _ in 0..5_000 {
            let z = rng.gen_range(-zmax..zmax);
            let xd = rng.gen_range(-0.1..0.1);
            let (v_from, v_to) = (rng.gen_range(0.0..VMAX), rng.gen_range(0.0..VMAX));
            // set_estimates forgets the previous sample, so z_hat_at is this z.
            ctrl.identifier_mut().set_estimates(theta, z);
            if law == VoltageLaw::FixedInverse {
                // the fixed inverse's own observer at this z: the adaptive one's state copied
                // into it (the same true parameters)
                let mut s = ctrl.state();
                let (adaptive, fixed) = s.split_at_mut(STATE_LEN);
                fixed.copy_from_slice(adaptive);
                ctrl.set_state(&s).unwrap();
                ctrl.identifier_mut()
                    .set_estimates([0.5 * theta[0]; 5], 0.0);
                assert_eq!(ctrl.fixed_observer().z_hat(), z);
            }
            let want = TRUTH.force(z, xd, v_to) - TRUTH.force(z, xd, v_from);
            let got = ctrl.force_change_with_voltage(xd, 0.0, v_from, v_to);
            let scale = TRUTH.force(zmax, 0.1, VMAX);
            worst = worst.max((got - want).abs() / scale);
        }
    }
    println!("worst |error| {worst:e} of the largest force");
    assert!(worst < 1e-12, "{worst:e}");
}
