//! `cosim fit` and `--params`: bad records and bad arguments are refused with a message that
//! names what is wrong (exit status 1 for a record, 2 for the arguments); a short fit of a
//! generated record writes every file and says what the record has not shown, and the written
//! sets run in the FMUs through `cosim run --params`; two records with their own columns and
//! units are fitted together and each is left out once. (The fits that take minutes are in
//! `semiactive/tests/characterize.rs`, release only.)

use semiactive::damper::fit::{simulate, DamperRecord};
use semiactive::damper::{BoucWenParams, Damper};
use std::path::{Path, PathBuf};

#[path = "support/cli.rs"]
mod cli_support;
use cli_support::cosim;

fn tmp(name: &str) -> PathBuf {
    cli_support::tmp("fit", name)
}

fn read_json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap();
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}\n{text}", path.display()))
}

fn repo() -> PathBuf {
    project_data::repo_root()
}

/// A record of Spencer's published damper (cm and cm/s, as the NEES record): 0.4 s at 1.5 kHz,
/// a 5 Hz sine of 5 mm, the voltage 0 V then 2 V.
fn generated_csv() -> String {
    generated("time,disp,vel,volt,force", 100.0, |t| {
        if t < 0.2 {
            0.0
        } else {
            2.0
        }
    })
}

/// The same damper and motion in m and m/s under other column names, the voltage rising
/// steadily from 0 to 2 V.
fn generated_si_csv() -> String {
    generated("t_s,x_m,xd_m_per_s,v_V,F_N", 1.0, |t| 5.0 * t)
}

/// The generated record with `header`, lengths times `scale`, voltage `v(t)`.
fn generated(header: &str, scale: f64, v: impl Fn(f64) -> f64) -> String {
    let mut rec = DamperRecord::default();
    for i in 0..600 {
        let t = i as f64 / 1500.0;
        let w = 2.0 * std::f64::consts::PI * 5.0;
        rec.t.push(t);
        rec.x.push(0.005 * (w * t).sin());
        rec.xd.push(0.005 * w * (w * t).cos());
        rec.v.push(v(t));
    }
    let f = simulate(
        &Damper::BoucWen(BoucWenParams::SPENCER_1997),
        &rec,
        2.25,
        1e-8,
        1e-8,
    )
    .unwrap();
    let mut s = format!("{header}\n");
    assert_eq!(f.len(), rec.len());
    for (i, force) in f.iter().enumerate() {
        s.push_str(&format!(
            "{},{},{},{},{}\n",
            rec.t[i],
            rec.x[i] * scale,
            rec.xd[i] * scale,
            rec.v[i],
            force
        ));
    }
    s
}

/// The arguments that read `csv` with the columns of [`generated_csv`].
fn fit_args<'a>(csv: &'a str, out: &'a str) -> Vec<&'a str> {
    vec![
        "fit",
        "--measured",
        csv,
        "--t-column",
        "time",
        "--x-column",
        "disp",
        "--x-unit",
        "cm",
        "--xd-column",
        "vel",
        "--xd-unit",
        "cm/s",
        "--v-column",
        "volt",
        "--f-column",
        "force",
        "--out",
        out,
    ]
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

/// `generated_csv` with line `line` (1 = header) passed through `edit`.
fn edited(line: usize, edit: impl Fn(&str) -> String) -> String {
    generated_csv()
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == line {
                edit(l)
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn bad_records_are_refused_with_what_is_wrong() {
    let d = tmp("bad");
    let out = d.join("out");
    let out = out.to_str().unwrap();
    let constant_force: String = generated_csv()
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == 0 {
                l.to_string()
            } else {
                let mut c: Vec<&str> = l.split(',').collect();
                c[4] = "12.5";
                c.join(",")
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        (
            "missing column",
            generated_csv().replacen("force", "load", 1),
            vec!["no column \"force\"", "the force [N]", "load"],
        ),
        (
            "non-numeric cell",
            edited(7, |l| l.replacen(',', ",abc", 1)),
            vec!["line 7", "column \"disp\"", "is not a finite number"],
        ),
        (
            "time not increasing",
            edited(11, |l| {
                let mut c: Vec<String> = l.split(',').map(String::from).collect();
                c[0] = "0.001".into();
                c.join(",")
            }),
            vec!["does not increase at line 11", "\"time\""],
        ),
        (
            "voltage out of range",
            edited(20, |l| {
                let mut c: Vec<String> = l.split(',').map(String::from).collect();
                c[3] = "24".into();
                c.join(",")
            }),
            vec!["voltage column \"volt\"", "24 V", "outside [0, 10] V"],
        ),
        (
            "constant force",
            constant_force,
            vec!["force column \"force\" is constant", "12.5 N"],
        ),
    ];
    for (what, text, expected) in cases {
        let csv = write(&d, "bad.csv", &text);
        let (code, _, err) = cosim(&fit_args(&csv, out));
        assert_eq!(code, 1, "{what}: {err}");
        for e in expected {
            assert!(err.contains(e), "{what}: no \"{e}\" in: {err}");
        }
        assert!(err.contains("bad.csv"), "{what}: the file is named: {err}");
        assert!(!err.contains("panicked"), "{what}: {err}");
    }
}

#[test]
fn a_short_fit_writes_every_file_and_its_sets_run_in_the_fmus() {
    let d = tmp("short");
    let csv = write(&d, "rec.csv", &generated_csv());
    let out = d.join("out");
    let mut args = fit_args(&csv, out.to_str().unwrap());
    args.extend([
        "--starts",
        "1",
        "--search-iters",
        "30",
        "--polish-iters",
        "2",
        "--threads",
        "1",
    ]);
    let (code, stdout, err) = cosim(&args);
    assert_eq!(code, 0, "{stdout}\n{err}");
    for f in [
        "bouc_wen.ssv",
        "bouc_wen_linear.ssv",
        "bouc_wen_saturating.ssv",
        "lugre.ssv",
        "identifier.ssv",
        "report.json",
        "fit.png",
    ] {
        assert!(out.join(f).is_file(), "{f} missing: {stdout}");
    }
    // A fit of a few iterations has not converged, and says so.
    assert!(err.contains("did not converge"), "{err}");
    // The record holds two voltages, 0 and 2 V: the coverage is printed, and the warning says
    // which voltages and strokes the sets have not seen.
    assert!(
        stdout.contains("levels (within 0.1 V): 0.00 V (50.0 %), 2.00 V (50.0 %)"),
        "{stdout}"
    );
    for part in [
        "takes only 2 level(s)",
        "have not seen the voltage held within 0.20-1.80 V",
        "piston displacements only from -0.50 cm to 0.50 cm",
    ] {
        assert!(err.contains(part), "{part}: {err}");
    }
    let report = read_json(&out.join("report.json"));
    // Both models with their errors on the held-out part, the parameters with their units.
    for model in ["bouc_wen", "bouc_wen_saturating", "lugre"] {
        let nrmse = report[model]["test"]["nrmse"].as_f64();
        assert!(nrmse.is_some_and(|e| e > 0.0), "{model}: {report}");
    }
    let bw = &report["bouc_wen"]["parameters"];
    assert_eq!(bw["bw_eta"]["unit"], "1/s", "{bw}");
    assert_eq!(bw["bw_kappa"]["unit"], "1/V", "{bw}");
    assert_eq!(bw["bw_A"], serde_json::json!({"value": 301.0, "unit": "1"}));
    let coverage = &report["coverage"];
    assert_eq!(coverage["few_levels"], true, "{coverage}");
    assert_eq!(
        coverage["unseen_held_voltages_V"],
        serde_json::json!([[0.2, 1.8]])
    );
    assert!(report["selected_form"].is_string(), "{report}");
    let bw = std::fs::read_to_string(out.join("bouc_wen.ssv")).unwrap();
    for name in [
        "damperModel",
        "bw_c0a",
        "bw_x0",
        "bw_eta",
        "bw_kappa",
        "vMax",
    ] {
        assert!(bw.contains(&format!("name=\"{name}\"")), "{name}: {bw}");
    }

    // The sets run in the closed loop: damperModel 2 reaches the plant (Spencer's damper is
    // about 100 times as strong as the lab model's default LuGre damper).
    project_data::packed_fmu("IsolatedStructure");
    let peak_force = |params: &[&Path]| -> f64 {
        let run_csv = d.join("run.csv");
        let mut args = vec!["run", "--duration", "0.3"];
        for p in params {
            args.extend(["--parameter-file", p.to_str().unwrap()]);
        }
        args.extend([
            "--record",
            "plant.f,ctrl.v",
            "--out",
            run_csv.to_str().unwrap(),
        ]);
        let (code, stdout, err) = cosim(&args);
        assert_eq!(code, 0, "{args:?}: {stdout}\n{err}");
        let text = std::fs::read_to_string(&run_csv).unwrap();
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let k = header.iter().position(|h| *h == "plant.f").unwrap();
        lines
            .map(|l| l.split(',').nth(k).unwrap().parse::<f64>().unwrap().abs())
            .fold(0.0, f64::max)
    };
    let fitted = peak_force(&[&out.join("bouc_wen.ssv"), &out.join("identifier.ssv")]);
    let lugre = peak_force(&[&out.join("lugre.ssv")]);
    let default = peak_force(&[]);
    assert!(fitted > 20.0 * default, "{fitted} N vs {default} N");
    assert!(
        (lugre / default - 1.0).abs() > 0.01,
        "{lugre} N vs {default} N"
    );
}

/// Two records of one damper, each with its own columns and units, fitted together: the report
/// has both, each left out once, and a missing column is named with its file.
#[test]
fn two_records_with_their_own_columns_are_fitted_together() {
    let d = tmp("two");
    let a = write(&d, "a.csv", &generated_csv());
    let b = write(&d, "b.csv", &generated_si_csv());
    let out = d.join("out");
    let out = out.to_str().unwrap();
    let mut args = vec!["fit", "--measured", &a, "--measured", &b];
    for (option, first, second) in [
        ("--t-column", "time", "t_s"),
        ("--x-column", "disp", "x_m"),
        ("--x-unit", "cm", "m"),
        ("--xd-column", "vel", "xd_m_per_s"),
        ("--xd-unit", "cm/s", "m/s"),
        ("--v-column", "volt", "v_V"),
        ("--f-column", "force", "F_N"),
    ] {
        args.extend([option, first, option, second]);
    }
    let quick = [
        "--starts",
        "1",
        "--search-iters",
        "20",
        "--polish-iters",
        "1",
        "--threads",
        "1",
        "--voltage-form",
        "linear",
        "--out",
        out,
    ];
    let (code, stdout, err) = cosim(&[&args[..], &quick].concat());
    assert_eq!(code, 0, "{stdout}\n{err}");
    assert!(
        stdout.contains("record 2: ") && stdout.contains("b.csv"),
        "{stdout}"
    );
    assert!(stdout.contains("NRMSE left out"), "{stdout}");
    let report = read_json(&Path::new(out).join("report.json"));
    // bouc_wen (the linear form) and lugre, each record left out once.
    for model in ["bouc_wen", "lugre"] {
        let per_record = report[model]["per_record"].as_array().unwrap();
        assert_eq!(per_record.len(), 2, "{report}");
        for r in per_record {
            assert!(r["left_out"]["nrmse"].as_f64().is_some(), "{report}");
        }
    }
    // The steadily rising voltage of the second record is held everywhere in [0, 2] V.
    assert!(!err.contains("have not seen the voltage held"), "{err}");

    // The second record's columns, read with the first's names: its file is named.
    let k = args.iter().position(|x| *x == "F_N").unwrap();
    args[k] = "force";
    let (code, _, err) = cosim(&[&args[..], &quick].concat());
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("b.csv") && err.contains("no column \"force\""),
        "{err}"
    );
}

#[test]
fn an_unknown_name_in_a_parameter_file_is_named() {
    let d = tmp("params");
    // A parameter set file of Real values, named NAME.ssv in the test's folder.
    let set = |name: &str, values: &[(&str, f64)]| {
        let list: Vec<_> = values
            .iter()
            .map(|(n, v)| (n.to_string(), master::cosim::Value::Real(*v)))
            .collect();
        let text = master::ssv::ssv_text(name, "", &list).unwrap();
        write(&d, &format!("{name}.ssv"), &text)
    };
    let ssv = set("bad", &[("vMax", 2.0), ("bw_c0z", 1.0)]);
    let (code, _, err) = cosim(&["run", "--duration", "0.1", "--parameter-file", &ssv]);
    assert_ne!(code, 0, "{err}");
    assert!(err.contains("unknown parameter \"bw_c0z\""), "{err}");
    assert!(err.contains("bad.ssv"), "{err}");

    let plant = project_data::packed_fmu("IsolatedStructure");
    let ctrl = project_data::packed_fmu("MRDamperController");
    let ok = set(
        "ok",
        &[
            ("vMax", 2.0),
            ("bw_k1", 10.0),
            ("ctrl.rho", 0.2),
            ("sigma0a_init", 3.0e4),
        ],
    );
    let (p, c) =
        master::params::route_parameter_files(&[PathBuf::from(ok)], &plant, Some(&ctrl)).unwrap();
    let names = |l: &[(String, master::cosim::Value)]| -> Vec<String> {
        l.iter().map(|(n, _)| n.clone()).collect()
    };
    assert_eq!(names(&p), ["vMax", "bw_k1"]);
    assert_eq!(names(&c), ["vMax", "rho", "sigma0a_init"]);
}

#[test]
fn the_written_sets_name_parameters_of_the_mrdamper_and_the_controller() {
    use semiactive::damper::characterize::LuGreModelFit;
    use semiactive::damper::LuGreParams;
    let description = |name: &str| {
        std::fs::read_to_string(repo().join(format!("modelDescription/{name}.xml"))).unwrap()
    };
    let lugre = LuGreModelFit {
        params: LuGreParams::TABLE_I_CONVERGED,
        rms_residual: 0.0,
        valid: true,
    };
    let damper = description("MRDamper");
    let plant = description("IsolatedStructure");
    let sets = [
        master::fit::bouc_wen_set(&BoucWenParams::SPENCER_1997, 2.25),
        master::fit::lugre_set(&lugre, 2.25),
    ];
    for (name, _) in sets.iter().flatten() {
        for (what, xml) in [("MRDamper", &damper), ("IsolatedStructure", &plant)] {
            assert!(
                xml.contains(&format!("name=\"{name}\"")),
                "{what} has no variable {name}"
            );
        }
    }
    let ctrl = description("MRDamperController");
    for (name, _) in master::fit::identifier_set(&lugre) {
        assert!(
            ctrl.contains(&format!("name=\"{name}\"")),
            "the controller has no {name}"
        );
    }
}
