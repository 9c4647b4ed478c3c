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
