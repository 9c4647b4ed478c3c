//! MRDamperController with output feedback (SPEC 7) through its C entry points: the selector and
//! its default, refused noise intensities, no feedthrough before the first step and the
//! correction with each point's measurements after it, the estimate of the plant's state, FMU
//! state round trip and allocation-free steps.

use fmi2_export::types::*;
use mr_damper_controller::*;
use semiactive::damper::Damper;
use semiactive::excitation::BandLimitedRandom;
use semiactive::plant::{IsolatedPlant, PlantConfig, PlantInputs};
use semiactive::structure::StructureFile;

#[global_allocator]
static GLOBAL: fmi2_export::testing::CountingAllocator = fmi2_export::testing::CountingAllocator;

mod support;
use support::{assert_a_restored_run_repeats, input_vrs, sample, set_all, Ctrl};

fn kalman(name: &str, force_law: i32) -> Ctrl {
    let c = Ctrl::instantiate(name);
    assert_eq!(c.set_int("feedback", 1), fmi2OK);
    assert_eq!(c.set_int("forceLaw", force_law), fmi2OK);
    assert_eq!(c.set("rho", 0.1), fmi2OK);
    c
}

#[test]
fn full_state_is_the_default_and_passes_the_inputs_through_as_the_estimate() {
    let c = Ctrl::instantiate("full-state");
    let feedback = c.info.table.get(c.vr("feedback")).unwrap();
    assert_eq!(feedback.start, Some(0.0));
    c.init();
    assert_eq!(c.get("kalman_residual"), 0.0);
    set_all(&c, &input_vrs(&c), &sample(100));
    for i in 1..=4 {
        assert_eq!(c.get(&format!("x_hat[{i}]")), c.get(&format!("x[{i}]")));
        assert_eq!(c.get(&format!("xd_hat[{i}]")), c.get(&format!("xd[{i}]")));
    }
    assert!(c.get("f_d") != 0.0, "f_d follows x, xd at once");
}

#[test]
fn bad_noise_intensities_are_refused_naming_the_parameter() {
    for name in ["kfQ", "kfRa", "kfRx"] {
        let c = kalman(&format!("bad-{name}"), 1);
        assert_eq!(c.set(name, 0.0), fmi2OK);
        c.assert_refused(
            c.try_init(),
            &format!("\"{name}\" = 0 is outside its allowed range (0, inf)"),
        );
        // Negative or NaN: refused when set, by name.
        let c = kalman(&format!("bad-set-{name}"), 1);
        for value in [-1.0, f64::NAN] {
            c.assert_refused(c.set(name, value), &format!("\"{name}\""));
        }
    }
    let c = Ctrl::instantiate("bad-feedback");
    assert_eq!(c.set_int("feedback", 2), fmi2Error);
}

#[test]
fn with_kalman_the_measurements_set_at_a_point_enter_at_the_next_step() {
    let c = kalman("no-feedthrough", 2);
    c.init();
    assert!(c.get("kalman_residual") < 1e-12);
    let vrs = input_vrs(&c);
    let before = (c.get("f_d"), c.get("x_hat[1]"), c.get("xd_hat[1]"));
    assert_eq!(
        before,
        (0.0, 0.0, 0.0),
        "x_hat(0) = 0: the structure at rest"
    );
    set_all(&c, &vrs, &sample(100));
    assert_eq!(
        (c.get("f_d"), c.get("x_hat[1]"), c.get("xd_hat[1]")),
        before,
        "no output feeds through from a or x"
    );
    assert_eq!(c.step(0.0, 1e-3), fmi2OK);
    assert!(c.get("x_hat[1]") != 0.0 && c.get("f_d") != 0.0);
    // The full-state inputs other than x[1] are not used.
    let f_d = c.get("f_d");
    assert_eq!(c.set("xd[1]", 0.0), fmi2OK);
    assert_eq!(c.set("x[3]", 0.05), fmi2OK);
    assert_eq!(c.get("f_d"), f_d);
    // A changed noise intensity redesigns the filter.
    let other = kalman("redesigned", 2);
    assert_eq!(other.set("kfRx", 1e-9), fmi2OK);
    other.init();
    set_all(&other, &vrs, &sample(100));
    assert_eq!(other.step(0.0, 1e-3), fmi2OK);
    assert!(other.get("x_hat[1]") != c.get("x_hat[1]"));
}

#[test]
fn after_the_first_step_the_measurements_of_a_point_correct_its_estimate_at_once() {
    // The current form of the sampled filter: x(k|k) = x(k|k-1) + M (y_k - C x(k|k-1) - d f_k)
    // with the gain of the step just taken (none before the first step, see above).
    let c = kalman("feedthrough", 2);
    assert_eq!(c.set("kfQf", 0.0), fmi2OK);
    c.init();
    let vrs = input_vrs(&c);
    set_all(&c, &vrs, &sample(100));
    assert_eq!(c.step(0.0, 1e-3), fmi2OK);
    let read = |c: &Ctrl| (c.get("x_hat[1]"), c.get("xd_hat[1]"), c.get("f_d"));
    set_all(&c, &vrs, &sample(101));
    let first = read(&c);
    let mut other = sample(101);
    other[8] += 0.5; // a[1]
    set_all(&c, &vrs, &other);
    let moved = read(&c);
    assert!(
        moved.0 != first.0 && moved.1 != first.1 && moved.2 != first.2,
        "x_hat, xd_hat and f_d follow a[1] of this point: {first:?} -> {moved:?}"
    );
    set_all(&c, &vrs, &sample(101));
    assert_eq!(
        read(&c),
        first,
        "the correction is a function of this point's inputs"
    );
    // kfQf is a design parameter: a changed value redesigns the filter.
    let other = kalman("kfQf", 2);
    assert_eq!(other.set("kfQf", 1.0), fmi2OK);
    other.init();
    set_all(&other, &vrs, &sample(100));
    assert_eq!(other.step(0.0, 1e-3), fmi2OK);
    set_all(&other, &vrs, &sample(101));
    assert!(read(&other).1 != first.1);
    let bad = kalman("bad kfQf", 2);
    assert_eq!(bad.set("kfQf", -1.0), fmi2Error, "kfQf >= 0");
}

#[test]
fn the_estimate_follows_the_four_story_plant_without_a_damper() {
    // The plant (semiactive, the FMU's design model, no damper) under the random motion; the
    // FMU sees a[i], x[1] and f = 0 at each 1 ms point. Its x_hat[1], xd_hat[1] against the
    // plant's x[1], xd[1] after 1 s: 0.6 % and 2.4 % on this 3 s record (0.5 % and 1.9 % on the
    // 4 s one of semiactive/tests/kalman.rs; the floor h RMS(ag) / RMS(xd[1]) is about 1.2 %).
    let building = StructureFile::four_story_lab().building().unwrap();
    let mut plant = IsolatedPlant::new(PlantConfig {
        rel_tol: 1e-8,
        abs_tol: 1e-12,
        ..PlantConfig::new(building, Damper::None, 0.0)
    })
    .unwrap();
    let c = kalman("follows", 0);
    c.init();
    let vrs = input_vrs(&c);
    let ag = BandLimitedRandom::lasting(3.0).samples();
    let (mut out, mut scratch) = plant.output_buffers();
    let (mut err, mut sig) = ([0.0; 2], [0.0; 2]);
    for (k, &g) in ag.iter().enumerate() {
        let u = PlantInputs {
            ag: g,
            v: 0.0,
            f_act: 0.0,
        };
        plant.outputs(&u, &mut out, &mut scratch);
        let mut vals = [0.0; 13];
        vals[..4].copy_from_slice(&out.x);
        vals[4..8].copy_from_slice(&out.xd);
        vals[8..12].copy_from_slice(&out.a);
        set_all(&c, &vrs, &vals);
        if k >= 1000 {
            for (j, (truth, hat)) in [(out.x[0], "x_hat[1]"), (out.xd[0], "xd_hat[1]")]
                .into_iter()
                .enumerate()
            {
                err[j] += (truth - c.get(hat)).powi(2);
                sig[j] += truth * truth;
            }
        }
        assert_eq!(c.step(k as f64 * 1e-3, 1e-3), fmi2OK);
        plant.step(&u, 1e-3).unwrap();
    }
    let ratio = [(err[0] / sig[0]).sqrt(), (err[1] / sig[1]).sqrt()];
    assert!(ratio[0] < 0.01 && ratio[1] < 0.03, "{ratio:?}");
}

#[test]
fn a_restored_kalman_state_repeats_the_run_bit_for_bit_and_steps_do_not_allocate() {
    for (law, name) in [(1, "hinf"), (2, "lqr")] {
        let c = kalman(&format!("restore-{name}"), law);
        c.init();
        let names = ["v", "f_d", "x_hat[1]", "xd_hat[2]", "xd_hat[4]", "theta[3]"];
        let vrs: Vec<u32> = names.iter().map(|n| c.vr(n)).collect();
        let inputs = input_vrs(&c);
        let (mut s, first) = assert_a_restored_run_repeats(&c, &vrs, 600);
        let bytes = c.serialize(s);
        // The serialized state carries the estimate too (a fresh instance repeats the run).
        let fresh = kalman(&format!("fresh-{name}"), law);
        fresh.init();
        let mut t = fresh.restore(&bytes);
        let mut out = vec![0.0; vrs.len()];
        set_all(&fresh, &inputs, &sample(300));
        unsafe {
            assert_eq!(
                fmi2GetReal(fresh.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                fmi2OK
            );
            fmi2FreeFMUstate(fresh.c, &mut t);
            fmi2FreeFMUstate(c.c, &mut s);
        }
        assert_eq!(out, first[..vrs.len()]);
    }
}
