//! The `cosim` command line on bad input: every failure names what is wrong, exits non-zero, and
//! keeps the partial results; every command has --help.

use std::path::PathBuf;
use std::process::Command;

fn cosim(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .current_dir(repo())
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cosim-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn every_command_has_help() {
    for cmd in [
        vec!["--help"],
        vec!["plant", "--help"],
        vec!["study", "--help"],
        vec!["run", "--help"],
        vec!["tune", "--help"],
    ] {
        let (code, out, _) = cosim(&cmd);
        assert_eq!(code, 0, "{cmd:?}");
        assert!(out.contains("Usage"), "{cmd:?}: {out}");
    }
    let (code, _, err) = cosim(&["frobnicate"]);
    assert_eq!(code, 2, "a usage error exits with 2: {err}");
}

#[test]
fn a_wrong_connection_name_is_named() {
    let d = tmp("conn");
    let out = d.join("run.csv");
    let (code, _, err) = cosim(&[
        "run",
        "--duration",
        "1",
        "--connect",
        "plant.f=ctrl.f_mea",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("no variable named \"f_mea\""), "{err}");
    let (code, _, err) = cosim(&[
        "run",
        "--duration",
        "1",
        "--connect",
        "plant.f=ctrl.v",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("\"v\" has causality"),
        "connecting to an output is refused: {err}"
    );
    let (code, _, err) = cosim(&[
        "run",
        "--duration",
        "1",
        "--ctrl",
        "rho=-1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("rho") && err.contains("-1"), "{err}");
}

#[test]
fn a_missing_file_is_named() {
    let (code, _, err) = cosim(&[
        "study",
        "--plant",
        "/no/such/plant.fmu",
        "--cases",
        "b",
        "--out",
        tmp("missing").to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("/no/such/plant.fmu") && err.contains("does not exist"),
        "{err}"
    );
    let (code, _, err) = cosim(&[
        "study",
        "--motion",
        "/no/such/record.AT2",
        "--cases",
        "b",
        "--out",
        tmp("missing2").to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("/no/such/record.AT2"), "{err}");
}

#[test]
fn a_malformed_at2_file_names_the_line() {
    let d = tmp("at2");
    let f = d.join("bad.AT2");
    std::fs::write(&f, "PEER\nrecord\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS=    4, DT=   .0100 SEC\n .1E-02 .2E-02\n .3E-02 x.4\n").unwrap();
    let (code, _, err) = cosim(&[
        "study",
        "--motion",
        f.to_str().unwrap(),
        "--cases",
        "b",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("line 6") && err.contains("x.4"), "{err}");
}

#[test]
fn an_fmu_error_mid_run_stops_with_the_fmus_message_and_keeps_the_rows_before_it() {
    let d = tmp("midrun");
    let f = d.join("spike.csv");
    let mut text = String::from("time,acc\n");
    for k in 0..=3000 {
        text.push_str(&format!(
            "{},{}\n",
            k as f64 * 1e-3,
            if k == 1000 { 1e300 } else { 0.5 }
        ));
    }
    std::fs::write(&f, text).unwrap();
    let (code, _, err) = cosim(&[
        "study",
        "--motion",
        f.to_str().unwrap(),
        "--cases",
        "d",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("fmi2DoStep failed at t = 1"),
        "the time of the failure: {err}"
    );
    assert!(
        err.contains("the FMU said") && err.contains("NaN or infinite"),
        "the FMU's own message: {err}"
    );
    let kept = std::fs::read_to_string(d.join("case_d.csv")).unwrap();
    assert_eq!(
        kept.lines().count(),
        1 + 1001,
        "header + the rows up to t = 1 s"
    );
}

#[test]
fn the_number_of_stories_comes_from_the_fmus_and_a_wrong_one_is_refused() {
    let d = tmp("stories");
    let out = d.join("run10.csv");
    let ten = project_data::packed_fmu("IsolatedStructure10");
    let ten_ctrl = project_data::packed_fmu("MRDamperController10");
    let (ten, ten_ctrl, out_s) = (
        ten.to_str().unwrap(),
        ten_ctrl.to_str().unwrap(),
        out.to_str().unwrap(),
    );
    let run = |extra: &[&str]| {
        let args = ["run", "--duration", "0.2", "--plant", ten, "--out", out_s];
        cosim(&[&args[..], extra].concat())
    };
    let (code, _, err) = run(&["--controller", ten_ctrl]);
    assert_eq!(code, 0, "{err}");
    let header = std::fs::read_to_string(&out).unwrap();
    let header = header.lines().next().unwrap();
    assert!(
        header.contains("plant.x[10]") && !header.contains("plant.x[11]"),
        "the default record covers the ten floors: {header}"
    );
    let (code, _, err) = run(&["--controller", ten_ctrl, "--stories", "4"]);
    assert_eq!(code, 1);
    assert!(
        err.contains("--stories 4") && err.contains("10 stories"),
        "{err}"
    );
    let (code, _, err) = run(&[]);
    assert_eq!(code, 1);
    assert!(
        err.contains("10 stories") && err.contains("MRDamperController.fmu 4"),
        "a plant and a controller of different N are refused: {err}"
    );
}

#[test]
fn the_plant_alone_is_loaded_like_every_fmu() {
    let d = tmp("plant");
    let not_fmu = d.join("plant.fmu");
    std::fs::write(&not_fmu, "not a zip archive").unwrap();
    let out = d.join("plant.csv");
    let (code, _, err) = cosim(&[
        "plant",
        "--fmu",
        not_fmu.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("not a readable zip archive"),
        "the archive pre-check runs: {err}"
    );
    let (code, out_text, err) =
        cosim(&["plant", "--duration", "0.5", "--out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out_text.contains("plant: 501 rows"), "{out_text}");
    let csv = std::fs::read_to_string(&out).unwrap();
    assert!(csv.starts_with("time,ag,v,x[1],"), "{}", &csv[..80]);
    assert_eq!(csv.lines().count(), 1 + 501);
}
