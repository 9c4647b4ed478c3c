//! Every refusal of the `cosim` command line, in-process and in one table: the arguments are
//! parsed by clap and checked by the library ([`master::cli::run_args`]) as the binary does, and
//! each must be a usage error (exit status 2) whose message names what is wrong. The FMU paths
//! of the table do not exist: a command that got as far as loading an FMU would fail as a run
//! (exit status 1, "does not exist"), so a usage error shows the refusal came first.

use master::cli::{run_args, Failure};

/// FMU arguments that do not exist.
const NO_FMUS: [&str; 4] = [
    "--plant",
    "/no/such/plant.fmu",
    "--controller",
    "/no/such/ctrl.fmu",
];

/// (arguments, what the message must name), run with [`NO_FMUS`] and `--out`. In the other
/// tables, "A && B": the message names both.
#[rustfmt::skip]
const REFUSED: &[(&[&str], &str)] = &[
    // nonsense values
    (&["run", "--step", "0"], "--step 0"),
    (&["run", "--step", "-0.001"], "--step -0.001"),
    (&["run", "--step", "nan"], "--step NaN"),
    (&["run", "--pga", "nan"], "--pga NaN"),
    (&["run", "--pga", "0"], "--pga 0"),
    (&["run", "--pga", "-2"], "--pga -2"),
    (&["run", "--duration", "0"], "--duration 0"),
    (&["run", "--duration", "inf"], "--duration inf"),
    (&["run", "--rms", "-1"], "--rms -1"),
    (&["run", "--time-scale", "0"], "--time-scale 0"),
    (&["run", "--time-scale", "nan"], "--time-scale NaN"),
    (&["run", "--decimation", "0"], "--decimation 0"),
    (&["study", "--decimation", "0"], "--decimation 0"),
    (&["sweep", "--threads", "0"], "'0' for '--threads && give at least 1"),
    (&["evaluate", "--records", "el-centro-1940", "--threads", "0"], "'0' for '--threads && give at least 1"),
    (&["study", "--cases", ""], "--cases is empty"),
    (&["sweep", "--cases", ""], "--cases is empty"),
    (&["study", "--cases", "dd"], "case (d) twice"),
    (&["study", "--cases", "dk"], "unknown case \"k\""),
    (&["run", "--controller-parameter", "rho=nan"], "(for rho) is not a finite number"),
    (&["run", "--plant-parameter", "Fc=inf"], "(for Fc) is not a finite number"),
    (&["run", "--plant-parameter", "=3"], "\"=3\" is not NAME=VALUE"),
    (&["sweep", "--sweep-controller-parameter", "rho=0.1,nan"], "\"nan\" is not a finite number"),
    (&["sweep", "--pgas", "1,0"], "--pgas 0"),
    (&["run", "--feedback", "bogus"], "--feedback bogus"),
    (&["run", "--feedback", "both"], "--feedback both is for `cosim study` only"),
    // a step that does not fit the motion
    (&["run", "--step", "0.3", "--duration", "1"], "--step 0.3 does not divide"),
    (&["run", "--step", "2", "--duration", "1"], "--step 2 is longer than the motion"),
    // options that would be ignored
    (&["run", "--unit", "g"], "--unit is for a CSV file only"),
    (&["sweep", "--seed", "2"], "--seed: a sweep takes its seeds from --seeds"),
    (&["sweep", "--pga", "1", "--pgas", "1,2"], "--pga and --pgas"),
    (&["study", "--controller-parameter", "feedback=1", "--feedback", "kalman"], "--controller-parameter feedback=... and --feedback kalman"),
    // parameters the cases own
    (&["study", "--controller-parameter", "voltageLaw=2"], "--controller-parameter voltageLaw: every case of the study sets it itself"),
    (&["study", "--controller-parameter", "forceLaw=1"], "--controller-parameter forceLaw: every case"),
    (&["study", "--controller-parameter", "vConst=1"], "--controller-parameter vConst: the cases (c), (e) set it themselves"),
    (&["study", "--cases", "dj", "--controller-parameter", "predictionForce=0"], "--controller-parameter predictionForce: the cases (j) set it themselves"),
    (&["study", "--plant-parameter", "isolationLocked=true"], "--plant-parameter isolationLocked: every case"),
    (&["study", "--cases", "abij", "--plant-parameter", "damperModel=2"], "--plant-parameter damperModel: the cases (a), (b), (i), (j) run without a damper"),
    (&["study", "--plant-parameter", "damperModel=0"], "--plant-parameter damperModel=0 would leave the damper cases (c), (d), (e), (f), (g), (h) without a damper"),
    (&["study", "--feedback", "both", "--controller-parameter", "feedback=1"], "--controller-parameter feedback=... and --feedback both"),
    (&["sweep", "--controller-parameter", "voltageLaw=1"], "--controller-parameter voltageLaw"),
    (&["sweep", "--sweep-controller-parameter", "forceLaw=1,2"], "--sweep-controller-parameter forceLaw: every case"),
    (&["sweep", "--sweep-plant-parameter", "isolationLocked=0,1"], "--sweep-plant-parameter isolationLocked"),
    (&["sweep", "--sweep-plant-parameter", "damperModel=1,2"], "--sweep-plant-parameter damperModel"),
    (&["ssp", "write", "--controller-parameter", "vConst=1"], "--controller-parameter vConst: the cases (c), (e)"),
    (&["ssp", "write", "--stop-time", "0"], "--stop-time 0"),
    (&["ssp", "write", "--controller-variant", "direct"], "'direct' for '--controller-variant <VARIANT>' && feedthrough, delayed, compensated"),
    (&["ssp", "write", "--feedthrough", "--controller-variant", "delayed"], "'--feedthrough' cannot be used with '--controller-variant <VARIANT>'"),
    (
        &["study", "--time-grid", "nanoseconds", "--step", "1.0000000005e-3"],
        "--time-grid nanoseconds --step 0.0010000000005: the step 0.0010000000005 s is not a whole number of nanoseconds",
    ),
    (&["tune", "--controller-parameter", "rho=0.1"], "--controller-parameter rho: tune sets it from its grid"),
    (&["tune", "--controller-parameter", "voltageLaw=1"], "--controller-parameter voltageLaw"),
    (&["tune", "--rho", "0,0.1"], "--rho 0"),
    (&["tune", "--m0", "-1"], "--m0 -1"),
    (&["tune", "--duration", "0"], "--duration 0"),
];

/// The same for the commands without --plant/--controller (`plant`, `ssp run`) and for those
/// whose defaults are the point (`ssp write`'s stop time): their FMU or archive does not exist
/// either, or the refusal comes before it is read.
#[rustfmt::skip]
const REFUSED_OTHERS: &[(&[&str], &str)] = &[
    (&["plant", "--plant-parameter", "Fcc=1"], "--plant-parameter Fcc=1: the plant FMU"),
    (&["plant", "--plant-parameter", "Fc=inf"], "(for Fc) is not a finite number"),
    (&["tune", "--benchmark", "dyke1996", "--threads", "0"], "'0' for '--threads && give at least 1"),
    (&["plant", "--plant", "/no/such.fmu", "--step", "0"], "--step 0"),
    (&["plant", "--plant", "/no/such.fmu", "--voltage", "-1"], "--voltage -1"),
    (&["plant", "--plant", "/no/such.fmu", "--voltage", "nan"], "--voltage NaN"),
    (&["plant", "--plant", "/no/such.fmu", "--time-scale", "-0.2"], "--time-scale -0.2"),
    (&["ssp", "run", "/no/such.ssp", "--cases", "k"], "--cases k: not a study case"),
    (&["ssp", "run", "/no/such.ssp", "--pga", "nan"], "--pga NaN"),
    // the archive's GroundMotion element carries the motion: scaling it is for --motion M
    (&["ssp", "run", "/no/such.ssp", "--pga", "3"], "--pga is for --motion M"),
    (&["ssp", "run", "/no/such.ssp", "--time-scale", "0.5"], "--time-scale is for --motion M"),
    (&["ssp", "run", "/no/such.ssp", "--time-grid", "nanoseconds", "--step", "1.0000000005e-3"], "--step 0.0010000000005: the step 0.0010000000005 s is not a whole number of nanoseconds"),
];

/// The old spellings, hidden aliases for one release (docs/cli.md): each is still taken, and
/// the refusal names the option by its new word.
#[rustfmt::skip]
const OLD_SPELLINGS: &[(&[&str], &str)] = &[
    (&["run", "--params", "/no/such.ssv", "--step", "0"], "--step 0"),
    (&["study", "--ctrl", "voltageLaw=2"], "--controller-parameter voltageLaw"),
    (&["study", "--param", "isolationLocked=true"], "--plant-parameter isolationLocked"),
    (&["sweep", "--sweep-ctrl", "forceLaw=1,2"], "--sweep-controller-parameter forceLaw"),
    (&["sweep", "--sweep-param", "damperModel=1,2"], "--sweep-plant-parameter damperModel"),
];

/// The same for the old spellings of the commands without --plant/--controller.
#[rustfmt::skip]
const OLD_SPELLINGS_OTHERS: &[(&[&str], &str)] = &[
    (&["fit", "--record", "/no/such.csv", "--x-unit", "m", "--xd-unit", "m/s", "--seed", "2", "--starts", "0"], "--starts"),
    (&["plant", "--fmu", "/no/such.fmu", "--step", "0"], "--step 0"),
    (&["ssp", "run", "/no/such.ssp", "--case", "k"], "--cases k: not a study case"),
    (&["ssp", "run", "/no/such.ssp", "--set", "a", "--ssd", "b"], "--ssd"),
    (&["ground-motion", "--fmu", "/no/such.fmu", "--step", "0"], "--step 0"),
    (&["evaluate", "--records", "el-centro-1940", "--seed", "1", "--threads", "0"], "'0' for '--threads && give at least 1"),
];

/// Options of the built-in excitations and of CSV files beside a record, and motions too short
/// for the Kanai-Tajimi excitation: (arguments, what the message must name), run with `--out`.
fn motion_refusals(dir: &std::path::Path) -> Vec<(Vec<String>, String)> {
    let csv = dir.join("record.csv");
    std::fs::write(&csv, "time [s],acc [m/s2]\n0,0\n0.01,1\n0.02,0\n").unwrap();
    let at2 = dir.join("record.AT2");
    std::fs::write(
        &at2,
        "PEER\nrecord\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS=    3, DT=   .0100 SEC\n 0 .1 0\n",
    )
    .unwrap();
    let (csv, at2) = (csv.to_str().unwrap(), at2.to_str().unwrap());
    let row = |args: &[&str], named: &str| -> (Vec<String>, String) {
        (
            args.iter().map(|a| a.to_string()).collect(),
            named.to_string(),
        )
    };
    let mut rows = vec![];
    for motion in [
        csv,
        at2,
        "el-centro",
        "el-centro-chopra",
        "northridge-sylmar",
    ] {
        for (opt, value) in [("--duration", "10"), ("--rms", "1"), ("--seed", "3")] {
            rows.push(row(
                &["run", "--motion", motion, opt, value],
                &format!("{opt} is for the built-in excitations"),
            ));
        }
        rows.push(row(
            &["sweep", "--motion", motion, "--seeds", "1,2"],
            "--seeds is for the built-in excitations",
        ));
    }
    for motion in [at2, "random", "kanai-tajimi", "el-centro"] {
        rows.push(row(
            &["run", "--motion", motion, "--unit", "g"],
            "--unit is for a CSV file only",
        ));
    }
    // The record's own step: 0.01 s; 0.015 s is coarser and not a whole number of it.
    rows.push(row(
        &["run", "--motion", csv, "--step", "0.015"],
        "--step 0.015 is coarser than the record's sample step 0.01 s",
    ));
    rows.push(row(
        &["run", "--motion", csv, "--unit", "furlong"],
        "--unit furlong",
    ));
    // A Kanai-Tajimi excitation of 4 s or less has no strong part (2 s ramps): it would be all
    // zeros. Refused, with the GroundMotion FMU's words (semiactive's one check).
    for command in ["run", "study", "sweep"] {
        rows.push(row(
            &[command, "--motion", "kanai-tajimi", "--duration", "4"],
            "--motion kanai-tajimi --duration 4: the Kanai-Tajimi excitation needs duration > 4 s (2 s ramps in and out), got 4 s",
        ));
    }
    // The archive's default excitation lasts the stop time; the GroundMotion FMU written for it
    // likewise.
    for args in [
        &["ssp", "write", "--stop-time", "4"][..],
        &[
            "ground-motion",
            "--motion",
            "kanai-tajimi",
            "--duration",
            "4",
        ],
    ] {
        rows.push(row(
            args,
            "--duration 4: the Kanai-Tajimi excitation needs duration > 4 s",
        ));
    }
    rows
}

/// `cosim fit`'s refusals, on a record that does not exist (each comes before it is read).
fn fit_refusals() -> Vec<(Vec<String>, String)> {
    let base = [
        "fit",
        "--measured",
        "/no/such.csv",
        "--x-unit",
        "cm",
        "--xd-unit",
        "cm/s",
    ];
    let without = |opt: &str| -> Vec<&str> {
        let k = base.iter().position(|a| *a == opt).unwrap();
        [&base[..k], &base[k + 2..]].concat()
    };
    let with = |extra: &[&'static str]| -> Vec<&str> { [&base[..], extra].concat() };
    [
        (without("--x-unit"), "--x-unit"),
        (
            [&without("--xd-unit")[..], &["--xd-unit", "mm/s"]].concat(),
            "use m/s or cm/s",
        ),
        (with(&["--fit-fraction", "1"]), "strictly between 0 and 1"),
        (with(&["--starts", "0"]), "--starts"),
        (with(&["--v-max=-1"]), "--v-max"),
        (
            with(&["--x-unit", "m"]),
            "--x-unit is given 2 times for 1 records",
        ),
        (
            with(&[
                "--measured",
                "/no/such2.csv",
                "--t-column",
                "a",
                "--t-column",
                "b",
                "--t-column",
                "c",
            ]),
            "--t-column is given 3 times for 2 records",
        ),
        (
            with(&["--voltage-form", "cubic"]),
            "use both, linear or saturating",
        ),
        (with(&["--use-stroke=-0.1"]), "--use-stroke"),
        (
            with(&["--threads", "0"]),
            "'0' for '--threads && give at least 1",
        ),
    ]
    .into_iter()
    .map(|(args, named)| {
        (
            args.iter().map(|a| a.to_string()).collect(),
            named.to_string(),
        )
    })
    .collect()
}

/// What a benchmark sets itself, refused beside `--benchmark` by `study` and `ssp write`.
fn benchmark_refusals() -> Vec<(Vec<String>, String)> {
    let mut rows = vec![];
    for (option, value) in [
        ("--motion", "random"),
        ("--pga", "3"),
        ("--time-scale", "1"),
        ("--step", "0.002"),
        ("--controller-parameter", "rho=1"),
        ("--plant-parameter", "Fc=8"),
        ("--feedback", "kalman"),
        ("--cases", "bc"),
        ("--plant", "target/fmu/IsolatedStructure.fmu"),
    ] {
        let named = format!("{option} && --benchmark");
        rows.push((
            vec!["study", "--benchmark", "dyke1996", option, value],
            named.clone(),
        ));
        if option != "--cases" {
            // ssp write has no --cases
            rows.push((
                vec!["ssp", "write", "--benchmark", "dyke1996", option, value],
                named,
            ));
        }
    }
    rows.push((vec!["study", "--benchmark", "dyke"], "dyke1996".to_string()));
    rows.into_iter()
        .map(|(args, named)| (args.iter().map(|a| a.to_string()).collect(), named))
        .collect()
}

/// `cosim ARGS` in this process: the usage error's message, or why it was not one.
fn refusal(args: &[String]) -> Result<String, String> {
    let argv = std::iter::once("cosim".to_string()).chain(args.iter().cloned());
    match run_args(argv) {
        Err(Failure::Usage(e)) => Ok(e),
        Err(Failure::Run(e)) => Err(format!(
            "a run's failure (exit status 1), not a usage error: {e}"
        )),
        Ok(()) => Err("accepted".into()),
    }
}

#[test]
fn every_refused_argument_is_a_usage_error_naming_what_is_wrong() {
    // As the binary runs: from the repository root (the default FMU paths).
    std::env::set_current_dir(project_data::repo_root()).unwrap();
    let dir = std::env::temp_dir().join(format!("cosim-refusals-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("x.csv");
    let out = out.to_str().unwrap();
    let strings = |args: &[&str]| -> Vec<String> { args.iter().map(|a| a.to_string()).collect() };
    let mut table: Vec<(Vec<String>, String)> = vec![];
    for (args, named) in REFUSED {
        let full = [args, &NO_FMUS[..], &["--out", out]].concat();
        table.push((strings(&full), named.to_string()));
    }
    for (args, named) in OLD_SPELLINGS {
        let full = [args, &NO_FMUS[..], &["--out", out]].concat();
        table.push((strings(&full), named.to_string()));
    }
    for (args, named) in REFUSED_OTHERS.iter().chain(OLD_SPELLINGS_OTHERS) {
        table.push((strings(args), named.to_string()));
    }
    for (args, named) in motion_refusals(&dir) {
        table.push(([args, strings(&["--out", out])].concat(), named));
    }
    for (args, named) in benchmark_refusals() {
        table.push(([args, strings(&["--out", out])].concat(), named));
    }
    for (args, named) in fit_refusals() {
        table.push(([args, strings(&["--out", out])].concat(), named));
    }
    let mut wrong = vec![];
    for (args, named) in &table {
        match refusal(args) {
            Ok(e) if named.split(" && ").all(|part| e.contains(part)) => {}
            Ok(e) => wrong.push(format!("{args:?}: expected \"{named}\" in: {e}")),
            Err(e) => wrong.push(format!("{args:?}: {e}")),
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {} rows:\n{}",
        wrong.len(),
        table.len(),
        wrong.join("\n")
    );
}
