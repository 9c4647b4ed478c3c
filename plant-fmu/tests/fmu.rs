//! IsolatedStructure through its C entry points: signatures, parameter checks, bad inputs,
//! FMU state, other structures, threads.

mod common;
use common::*;
use fmi2_export::testing::resources_dir;
use fmi2_export::types::*;
use isolated_structure::*;
use semiactive::structure::StructureFile;
use std::ptr::null_mut;

#[test]
fn entry_points_have_the_official_signatures() {
    fmi2_export::check_official_signatures!();
}

#[test]
fn bad_parameters_are_refused_naming_the_parameter_and_its_range() {
    // Refused when set: outside the declared min/max.
    let p = Plant::instantiate("bad-params-set");
    p.assert_refused(
        p.set("c[1]", -0.1),
        "parameter \"c[1]\" = -0.1 is outside its allowed range [0, inf]",
    );
    p.assert_refused(p.set("vMax", -1.0), "\"vMax\" = -1");
    p.assert_refused(
        p.set_int("damperModel", 7),
        "\"damperModel\" = 7 is outside its allowed range [0, 2]",
    );
    p.assert_refused(p.set("m[2]", f64::NAN), "not a finite number");
    // Refused at initialization: allowed by min = 0 but the model needs > 0.
    for (name, value, needle) in [
        (
            "m[1]",
            0.0,
            "parameter \"m[1]\" = 0 is outside its allowed range (0, inf)",
        ),
        (
            "k[2]",
            0.0,
            "parameter \"k[2]\" = 0 is outside its allowed range (0, inf)",
        ),
        (
            "Fc",
            0.0,
            "parameter \"Fc\" = 0 is outside its allowed range (0, inf)",
        ),
    ] {
        let p = Plant::instantiate(&format!("bad-init-{name}"));
        assert_eq!(p.set(name, value), fmi2OK);
        p.assert_refused_at_exit_init(name, needle, 1.0);
    }
}

#[test]
fn structures_with_n_out_of_range_are_refused_at_instantiation() {
    for (n, needle) in [(0, "N (number of stories)"), (51, "[1, 50]")] {
        let arr = vec!["1.0"; n].join(", ");
        let toml = format!("name = \"bad\"\nm = [{arr}]\nk = [{arr}]\nc = [{arr}]\n");
        let dir = resources_dir("plant-bad-structure", &[(STRUCTURE_RESOURCE, &toml)]);
        let name = format!("bad-n-{n}");
        assert!(Plant::try_instantiate(&name, Some(&dir), "{x}").is_none());
        let e = fmi2_export::testing::last_error(&name).unwrap();
        assert!(e.contains(needle), "{e}");
        std::fs::remove_dir_all(&dir).ok();
    }
}

#[test]
fn nan_and_infinite_inputs_are_refused_and_outputs_stay_finite() {
    let p = Plant::instantiate("nan-input");
    p.init();
    run(&p, 0, 100);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for input in ["ag", "v", "f_act"] {
            p.assert_refused(p.set(input, bad), "not a finite number");
        }
    }
    let after = run(&p, 100, 10);
    assert!(after.iter().flatten().all(|v| v.is_finite()));
}

#[test]
fn a_restored_state_repeats_the_run_bit_for_bit() {
    let p = Plant::instantiate("restore");
    p.init();
    run(&p, 0, 500);
    let mut s = p.get_fmu_state();
    let first = run(&p, 500, 700);
    assert_eq!(unsafe { fmi2SetFMUstate(p.c, s) }, fmi2OK);
    let again = run(&p, 500, 700);
    assert!(same_bits(&first, &again));

    // Serialized, then loaded into a fresh instance that was never initialized.
    let bytes = p.serialize(s);
    let size = bytes.len();
    let q = Plant::instantiate("restore-fresh");
    let mut s2 = q.restore(&bytes);
    let third = run(&q, 500, 700);
    assert!(same_bits(&first, &third));

    // Another structure's state is refused.
    let (ten, dir) = ten_story_resources("plant-ten");
    let t = Plant::try_instantiate("restore-ten", Some(&dir), &guid_for(&ten))
        .expect("ten-story instance");
    let mut s3: fmi2FMUstate = null_mut();
    t.assert_refused(
        unsafe { fmi2DeSerializeFMUstate(t.c, bytes.as_ptr(), size, &mut s3) },
        "GUID",
    );
    unsafe {
        fmi2FreeFMUstate(p.c, &mut s);
        fmi2FreeFMUstate(q.c, &mut s2);
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_ten_story_structure_builds_a_ten_story_plant() {
    let (ten, dir) = ten_story_resources("plant-ten-story");
    let p = Plant::try_instantiate("ten-story", Some(&dir), &guid_for(&ten)).expect("instantiate");
    // The default structure's GUID does not fit these resources.
    assert!(Plant::try_instantiate(
        "ten-story-wrong-guid",
        Some(&dir),
        &guid_for(&StructureFile::four_story_lab())
    )
    .is_none());
    p.init();
    let out = run(&p, 0, 2000);
    assert!(out.iter().flatten().all(|v| v.is_finite()));
    assert!(p.get("x[10]").abs() > 1e-6, "top floor moves");
    assert_eq!(p.get("m[10]"), 1.2);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn locked_isolation_and_no_damper_through_the_interface() {
    let p = Plant::instantiate("locked");
    assert_eq!(p.set_bool("isolationLocked", true), fmi2OK);
    p.init();
    run(&p, 0, 1000);
    assert_eq!(p.get("x[1]"), 0.0);
    assert!(p.get("x[4]").abs() > 0.0);
    let q = Plant::instantiate("none");
    assert_eq!(q.set_int("damperModel", 0), fmi2OK);
    q.init();
    for o in run(&q, 0, 1000) {
        let _ = o;
        assert_eq!(q.get("f"), 0.0);
    }
}

#[test]
fn eight_instances_in_eight_threads_match_sequential_runs() {
    let go = |name: String, damper: i32| {
        let p = Plant::instantiate(&name);
        assert_eq!(p.set_int("damperModel", damper), fmi2OK);
        p.init();
        run(&p, 0, 1000)
    };
    let seq: Vec<_> = (0..8).map(|i| go(format!("seq-{i}"), i % 3)).collect();
    let handles: Vec<_> = (0..8)
        .map(|i| std::thread::spawn(move || go(format!("par-{i}"), i % 3)))
        .collect();
    let par: Vec<_> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    assert_eq!(seq, par);
}
