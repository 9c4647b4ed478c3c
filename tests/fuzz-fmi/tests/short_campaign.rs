//! The short fixed-seed campaign of `scripts/fuzz.sh`, without valgrind, so that
//! `cargo test --workspace` runs it against the packed FMUs.

use fuzz_fmi::{campaign, default_fmu_dir, open_fmus, Config, Report, DEFAULT_FMUS};
use std::collections::BTreeMap;

/// The campaign of `sequences` sequences (up to 60 calls each) on the packed default FMUs.
fn run(seed: u64, sequences: u64, extreme: bool) -> Report {
    let fmus = open_fmus(&default_fmu_dir(), DEFAULT_FMUS).unwrap_or_else(|e| panic!("{e}"));
    let cfg = Config {
        seed,
        first: 0,
        sequences,
        calls: 60,
        extreme,
    };
    campaign(&fmus, &cfg)
}

/// Asserts that each of `names` (of `kind`: a state, a fault class) was counted at least once.
#[track_caller]
fn assert_each_counted(counts: &BTreeMap<String, u64>, names: &[&str], kind: &str) {
    for name in names {
        assert!(
            counts.get(*name).copied().unwrap_or(0) > 0,
            "{kind} {name} never reached"
        );
    }
}

#[test]
fn short_fixed_seed_campaign_finds_nothing() {
    let report = run(1, 300, false);
    println!("{}", report.summary());
    assert!(report.ok(), "{}", report.summary());
    // Every state and every fault class is exercised.
    assert_each_counted(
        &report.states,
        &[
            "Instantiated",
            "InitializationMode",
            "StepComplete",
            "StepFailed",
            "Terminated",
        ],
        "state",
    );
    assert_each_counted(
        &report.classes,
        &[
            "legal",
            "wrong_state",
            "null_pointer",
            "unknown_vr",
            "wrong_type_vr",
            "non_finite_value",
            "out_of_range_value",
            "not_settable",
            "bad_step_size",
            "bad_communication_point",
            "past_stop_time",
            "bad_setup_args",
            "corrupt_serialized_state",
            "unsupported_function",
            "unavailable_status_kind",
            "bad_log_category",
            "bad_instantiate",
            "null_component",
        ],
        "fault class",
    );
}

/// Extreme finite step sizes (up to f64::MAX) and controller inputs (+-1e300, +-f64::MAX): the
/// identifier drops a sample that overflows, the inputs have physical ranges, and a step that
/// starts or ends beyond f64's range is refused with fmi2Error and a message (class
/// `time_overflow`), never a panic, a crash or a NaN. `time_overflow` is rare (two accepted
/// extreme steps in a row: about one sequence in 500 to 1500 per FMU), so the seed is one that
/// reaches it: seed 7 three times in 800 sequences with the FMUs of issue 22 (seed 1 reached it
/// once until `bw_kappa`, one more variable of the plant and MRDamper, shifted the random
/// stream; half of the seeds 1-8 reach it). If a new variable shifts the stream again, take
/// another: `fuzz-fmi --extreme --seed S --sequences 800` counts the classes.
#[test]
fn extreme_steps_and_inputs_are_handled() {
    let report = run(7, 800, true);
    assert_each_counted(
        &report.classes,
        &["huge_step", "time_overflow"],
        "fault class",
    );
    assert!(report.ok(), "{}", report.summary());
}

/// The campaigns' start values (`CAMPAIGN_STARTS`) are set in every GroundMotion instance: one
/// call per instantiation and reset (counted against the same campaign without them); with one
/// the model refuses at initialization (a duration of 0 is in the declared range, but the
/// model needs it > 0), the initializations the oracle expects to succeed fail; and a start
/// value that is not a Real parameter's, or out of its range, is refused by name.
#[test]
fn the_campaigns_start_values_are_set_in_every_instance() {
    let mut fmus = open_fmus(&default_fmu_dir(), &["GroundMotion"]).unwrap();
    let cfg = Config {
        seed: 1,
        first: 0,
        sequences: 20,
        calls: 60,
        extreme: false,
    };
    // One setup call per instantiation and per reset: the same sequences without them make
    // that many calls fewer.
    let with = campaign(&fmus, &cfg);
    assert!(with.ok(), "{}", with.summary());
    let setup = std::mem::take(&mut fmus[0].setup);
    let without = campaign(&fmus, &cfg);
    let instances = with.statuses["instance"];
    assert!(
        with.calls - without.calls >= instances,
        "{} calls with the setup, {} without, {instances} instances",
        with.calls,
        without.calls
    );
    fmus[0].setup = setup;
    fmus[0].set_start("duration", 0.0).unwrap();
    let report = campaign(&fmus, &cfg);
    assert!(
        report
            .failures
            .iter()
            .any(|f| f.contains("fmi2ExitInitializationMode") && f.contains("expected Ok")),
        "{}",
        report.summary()
    );
    let g = &mut fmus[0];
    for (name, value, why) in [
        ("nosuch", 1.0, "GroundMotion has no variable nosuch"),
        ("motion", 1.0, "GroundMotion.motion is not a Real parameter"),
        (
            "duration",
            -1.0,
            "GroundMotion.duration = -1 is outside its range",
        ),
    ] {
        assert_eq!(g.set_start(name, value).unwrap_err(), why);
    }
}
