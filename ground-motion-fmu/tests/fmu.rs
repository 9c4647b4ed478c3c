//! GroundMotion through its C entry points: the record interpolated and scaled as a closed form
//! says, the built-in excitation's RMS, refusals that name the parameter, the FMU state, no
//! allocation in doStep.

use fmi2_export::testing::{resources_dir, TestInstance};
use fmi2_export::types::*;
use ground_motion::*;

#[global_allocator]
static GLOBAL: fmi2_export::testing::CountingAllocator = fmi2_export::testing::CountingAllocator;

type Fmu = TestInstance<GroundMotionFmu>;

/// A resources folder holding `csv` as ground_motion.csv.
fn resources(name: &str, csv: &str) -> std::path::PathBuf {
    resources_dir(&format!("ground-motion-{name}"), &[(RECORD_RESOURCE, csv)])
}

fn with_record(name: &str, csv: &str) -> Fmu {
    let dir = resources(name, csv);
    let p = Fmu::try_instantiate(name, Some(&dir), &Fmu::guid(Some(&dir))).expect("instantiate");
    assert_eq!(p.set_int("motion", 2), fmi2OK);
    p
}

#[test]
fn entry_points_have_the_official_signatures() {
    fmi2_export::check_official_signatures!();
}

#[test]
fn a_record_is_interpolated_time_scaled_and_scaled_to_its_pga() {
    // ag = t^2 sampled at 10 ms over 1 s; time axis x2 (2 s), run at 4 ms: between samples the
    // linear interpolation of (t/2)^2 on the record's grid; peak 1 scaled to 3.
    let mut csv = String::from("time,ag\n");
    for k in 0..=100 {
        let t = k as f64 * 0.01;
        csv.push_str(&format!("{t},{}\n", t * t));
    }
    let p = with_record("record", &csv);
    assert_eq!(p.set("timeScale", 2.0), fmi2OK);
    assert_eq!(p.set("sampleStep", 4e-3), fmi2OK);
    assert_eq!(p.set("pga", 3.0), fmi2OK);
    p.init();
    assert_eq!(p.get("peakAg"), 3.0);
    assert!((p.get("motionDuration") - 2.0).abs() < 1e-12);
    let h = 4e-3;
    let mut t = 0.0;
    for k in 0..=500 {
        let tau = k as f64 * h / 2.0; // on the record's own axis
        let i = (tau / 0.01 + 1e-9).floor();
        let (t0, t1) = (i * 0.01, (i + 1.0) * 0.01);
        let lin = t0 * t0 + (t1 * t1 - t0 * t0) * (tau - t0) / 0.01;
        assert!(
            (p.get("ag") - 3.0 * lin).abs() < 1e-9,
            "k {k}: {} vs {}",
            p.get("ag"),
            3.0 * lin
        );
        assert_eq!(p.step(t, h), fmi2OK);
        t += h;
    }
    // After the end the ground is still.
    for _ in 0..200 {
        assert_eq!(p.step(t, 0.01), fmi2OK);
        t += 0.01;
    }
    assert_eq!(p.get("ag"), 0.0);
}

#[test]
fn the_built_in_random_excitation_has_its_rms_and_changes_with_the_seed() {
    let run = |seed: i32| {
        let p = Fmu::instantiate(&format!("random-{seed}"));
        assert_eq!(p.set("duration", 4.0), fmi2OK);
        assert_eq!(p.set("rms", 0.7), fmi2OK);
        assert_eq!(p.set_int("seed", seed), fmi2OK);
        p.init();
        let mut x = vec![p.get("ag")];
        for k in 0..4000 {
            assert_eq!(p.step(k as f64 * 1e-3, 1e-3), fmi2OK);
            x.push(p.get("ag"));
        }
        x
    };
    let (a, b) = (run(1), run(2));
    let rms = (a.iter().map(|v| v * v).sum::<f64>() / a.len() as f64).sqrt();
    // Exact over whole periods of the cosines; the 4001 samples hold one extra point.
    assert!((rms - 0.7).abs() < 1e-4, "rms {rms}");
    assert!(a.iter().zip(&b).any(|(x, y)| x != y));
}

#[test]
fn bad_parameters_are_refused_naming_what_is_wrong() {
    let p = Fmu::instantiate("bad-motion");
    p.assert_refused(p.set_int("motion", 3), "\"motion\" = 3");
    p.assert_refused(p.set("sampleStep", 0.0), "\"sampleStep\" = 0");
    let p = Fmu::instantiate("no-record");
    assert_eq!(p.set_int("motion", 2), fmi2OK);
    assert_eq!(p.enter_init(), fmi2OK);
    p.assert_refused(p.exit_init(), "resources folder");
    let p = Fmu::instantiate("zero-duration");
    assert_eq!(p.set("duration", 0.0), fmi2OK);
    assert_eq!(p.enter_init(), fmi2OK);
    p.assert_refused(p.exit_init(), "\"duration\" = 0 must be > 0");
    let p = with_record("bad-record", "time,ag\n0,1\n0.01,x\n");
    assert_eq!(p.enter_init(), fmi2OK);
    p.assert_refused(p.exit_init(), "line 3");
}

#[test]
fn a_restored_state_continues_the_same_motion() {
    let p = Fmu::instantiate("state");
    assert_eq!(p.set("duration", 1.0), fmi2OK);
    p.init();
    for k in 0..100 {
        assert_eq!(p.step(k as f64 * 1e-3, 1e-3), fmi2OK);
    }
    let mut s = p.get_fmu_state();
    let bytes = p.serialize(s);
    let q = Fmu::instantiate("state-2");
    assert_eq!(q.set("duration", 1.0), fmi2OK);
    q.init();
    let mut r = q.restore(&bytes);
    assert_eq!(p.step(0.1, 1e-3), fmi2OK);
    assert_eq!(q.step(0.1, 1e-3), fmi2OK);
    assert_eq!(p.get("ag"), q.get("ag"));
    unsafe {
        fmi2FreeFMUstate(p.c, &mut s);
        fmi2FreeFMUstate(q.c, &mut r);
    }
}

#[test]
fn do_step_does_not_allocate() {
    let p = Fmu::instantiate("alloc");
    assert_eq!(p.set("duration", 3.0), fmi2OK);
    p.init();
    let ag = p.vr("ag");
    let mut a = 0.0;
    let before = fmi2_export::testing::allocations();
    for k in 0..2000 {
        unsafe {
            assert_eq!(fmi2DoStep(p.c, k as f64 * 1e-3, 1e-3, 1), 0);
            fmi2GetReal(p.c, &ag, 1, &mut a);
        }
    }
    assert_eq!(fmi2_export::testing::allocations() - before, 0);
}

#[test]
fn start_values_in_its_resources_describe_the_fmu_and_are_its_parameters() {
    // The record 1, 2, 0 at 0.5 s; the start values choose it, its time axis x2, PGA 4, at 0.5 s:
    // 1, 1.5, 2, 1, 0 (linear), times 4 / 2.
    let dir = resources("starts", "time,ag\n0,1\n0.5,2\n1,0\n");
    let starts =
        "# written\nstopTime = 2.0\nmotion = 2\nsampleStep = 0.5\ntimeScale = 2.0\npga = 4.0\n";
    std::fs::write(dir.join(variables::START_RESOURCE), starts).unwrap();
    // What a writer packs (described_with) is the description the binary builds from the file.
    let (xml, _) = described_with(starts).unwrap();
    let guid = Fmu::guid(Some(&dir));
    assert!(xml.contains(&format!("guid=\"{guid}\"")), "{xml}");
    assert!(
        xml.contains(r#"<Real min="0" max="1000" start="2"/>"#),
        "{xml}"
    );
    // stopTime: the DefaultExperiment's (the record's 1 s x2), the shipped FMU's 10 s otherwise
    assert!(xml.contains(r#"stopTime="2""#), "{xml}");
    assert_ne!(guid, Fmu::guid(None));
    assert!(Fmu::try_instantiate("starts-shipped-guid", Some(&dir), &Fmu::guid(None)).is_none());
    let p = Fmu::try_instantiate("starts", Some(&dir), &guid).expect("instantiate");
    p.init(); // no parameter set
    let want = [2.0, 3.0, 4.0, 2.0, 0.0];
    assert_eq!(p.get("ag"), want[0]);
    for (k, w) in want.iter().enumerate().skip(1) {
        assert_eq!(p.step((k - 1) as f64 * 0.5, 0.5), fmi2OK);
        assert_eq!(p.get("ag"), *w, "k {k}");
    }
    // A file that names no parameter of the FMU: fmi2Instantiate refuses it, naming the line.
    std::fs::write(dir.join(variables::START_RESOURCE), "gain = 1\n").unwrap();
    assert!(Fmu::try_instantiate("starts-bad", Some(&dir), &guid).is_none());
    let e = fmi2_export::testing::last_error("starts-bad").unwrap_or_default();
    assert!(
        e.contains("start_values.txt line 1: \"gain = 1\": not a parameter of GroundMotion"),
        "{e}"
    );
}
