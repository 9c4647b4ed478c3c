//! The benchmark of SPEC section 8 (master::benchmark): its SSP parameter sets run exactly as the
//! benchmark's own cases (what its command line refuses is in tests/refusals.rs). The physics
//! of the cases is checked against SciPy in tests/python/test_benchmark.py.

use master::benchmark::{self, DYKE_1996};
use master::cosim::Value;
use std::path::PathBuf;

#[path = "support/cli.rs"]
mod cli_support;
use cli_support::{args, cosim};

fn tmp(name: &str) -> PathBuf {
    cli_support::tmp("bench", name)
}

#[test]
fn every_case_has_the_benchmark_damper_and_its_own_laws() {
    let sets = DYKE_1996.parameter_sets();
    assert_eq!(sets.len(), DYKE_1996.cases.len());
    let get = |l: &[(String, Value)], k: &str| l.iter().find(|(n, _)| n == k).map(|(_, v)| *v);
    for s in &sets {
        let damper = get(&s.plant, "damperModel");
        let no_damper = matches!(s.case.key, "uncontrolled" | "ideal-active");
        assert_eq!(
            damper,
            Some(Value::Integer(if no_damper { 0 } else { 2 })),
            "{}",
            s.case.key
        );
        assert_eq!(get(&s.plant, "bw_x0"), Some(Value::Real(0.0)));
        assert_eq!(get(&s.plant, "vMax"), Some(Value::Real(2.25)));
        assert_eq!(get(&s.controller, "vMax"), Some(Value::Real(2.25)));
        let kalman = matches!(
            s.case.key,
            "clipped-optimal" | "proposed-kalman" | "lqg-adaptive"
        );
        assert_eq!(
            get(&s.controller, "feedback"),
            Some(Value::Integer(kalman as i32)),
            "{}",
            s.case.key
        );
    }
    let on = sets.iter().find(|s| s.case.key == "passive-on").unwrap();
    assert_eq!(get(&on.controller, "vConst"), Some(Value::Real(2.25)));
    assert_eq!(
        sets.iter()
            .find(|s| s.case.key == "ideal-active")
            .unwrap()
            .ideal_output,
        Some("f_d")
    );
}

/// The SSP archive's parameter set of a case, run by the SSP runner, gives the record of the
/// benchmark's own run of that case, bit for bit (over the first 0.3 s of the motion), with the
/// benchmark's feedthrough controller (`--controller-variant feedthrough`; by default the archive holds its delayed
/// variant, as the study's archive does).
#[test]
fn the_ssp_parameter_sets_run_as_the_benchmark() {
    let ssp = tmp("ssp").join("dyke1996.ssp");
    let delayed = tmp("ssp").join("dyke1996-delayed.ssp");
    for (out, feedthrough) in [(&ssp, true), (&delayed, false)] {
        let mut args = vec!["ssp", "write", "--benchmark", "dyke1996"];
        if feedthrough {
            args.extend(["--controller-variant", "feedthrough"]);
        }
        let (code, _, err) = cosim(&[&args[..], &["--out", out.to_str().unwrap()]].concat());
        assert_eq!(code, 0, "{err}");
        // The controller the archive holds carries resources/computation_delay.txt or not.
        let mut archive = zip::ZipArchive::new(std::fs::File::open(out).unwrap()).unwrap();
        let mut fmu = Vec::new();
        std::io::Read::read_to_end(
            &mut archive.by_name(master::ssp::CONTROLLER_SOURCE).unwrap(),
            &mut fmu,
        )
        .unwrap();
        let fmu = zip::ZipArchive::new(std::io::Cursor::new(fmu)).unwrap();
        assert_eq!(
            fmu.index_for_name(master::fmu_file::DELAY_RESOURCE_ENTRY)
                .is_some(),
            !feedthrough,
            "{args:?}"
        );
    }
    let motion = DYKE_1996.motion(&project_data::repo_root()).unwrap();
    let ag: Vec<f64> = motion.ag[..300].to_vec();
    let cfg = DYKE_1996
        .config(&project_data::fmu_dir(), ag.clone())
        .unwrap();
    for key in ["passive-on", "clipped-optimal", "ideal-active"] {
        let case = DYKE_1996.case(key).unwrap();
        let own = benchmark::run_case(&cfg, case).unwrap().record;
        // The case's parameter set; for ideal-active the ideal-actuator connections
        // (IdealActive.ssd, bound to that set already).
        let sel = if case.setup(DYKE_1996.v_max).ideal_output.is_some() {
            master::ssp::SSD_IDEAL_ACTIVE.to_string()
        } else {
            master::ssp::benchmark_ssv(key)
        };
        let rec = master::ssp::run_ssp(&ssp, &sel, &ag, DYKE_1996.h).unwrap();
        for name in [
            "plant.x[3]",
            "plant.a[3]",
            "plant.f",
            "plant.f_act",
            "ctrl.v",
        ] {
            assert_eq!(rec.column(name), own.column(name), "{key}: {name}");
        }
    }
}

/// `cosim tune --benchmark`: the sweep's design at the controller's own settings (the derived
/// rho, m0 = 0, gammaFactor = 1.2, wc = 20 Hz) gives the benchmark study's own `proposed` figures,
/// and its reference cases the study's, to the last digit written (so the grid's parameters reach
/// the FMU and nothing else changes); a second rho moves them. What it sets itself is refused.
#[test]
fn tune_benchmark_sweeps_the_proposed_law_against_the_benchmarks_own_cases() {
    let out = tmp("tune");
    let study = tmp("tune-study");
    let (code, _, err) = cosim(&args(
        "study --benchmark dyke1996 --out {}",
        &[study.to_str().unwrap()],
    ));
    assert_eq!(code, 0, "{err}");
    let rho: f64 = master::fmu_file::parameter_start(
        &project_data::fmu_dir().join(DYKE_1996.controller_fmu),
        "rho",
    )
    .unwrap();
    let line = "tune --benchmark dyke1996 --rho {} --m0 0 --gamma-factor 1.2 --wc 20 \
                --cases proposed --out {}";
    let rhos = format!("{rho},{}", 4.0 * rho);
    let (code, stdout, err) = cosim(&args(line, &[&rhos, out.to_str().unwrap()]));
    assert_eq!(code, 0, "{err}");
    assert!(stdout.contains("front of proposed"), "{stdout}");
    let designs = std::fs::read_to_string(out.join("designs.csv")).unwrap();
    let mut lines = designs.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // the six reference cases, then the two designs
    assert_eq!(rows.len(), 8, "{designs}");
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(study.join("summary.json")).unwrap())
            .unwrap();
    let study_value = |case: &str, name: &str| -> f64 {
        summary["cases"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["case"] == case)
            .unwrap_or_else(|| panic!("{case} in summary.json"))["metrics"][name]
            .as_f64()
            .unwrap()
    };
    let value = |r: &[&str], name: &str| -> f64 { r[col(name)].parse().unwrap() };
    for name in [
        "peak_x[3]",
        "peak_a[3]",
        "peak_force",
        "rms_a3",
        "tracking_error",
    ] {
        for (row, case) in [(&rows[2], "clipped-optimal"), (&rows[6], "proposed")] {
            let (a, b) = (value(row, name), study_value(case, name));
            assert!(
                (a - b).abs() <= 1e-12 * b.abs(),
                "{case} {name}: {a} vs {b}"
            );
        }
    }
    assert_eq!(rows[6][0], "proposed");
    assert!((value(&rows[6], "rho") - rho).abs() <= 1e-15 * rho);
    assert_ne!(value(&rows[7], "peak_a[3]"), value(&rows[6], "peak_a[3]"));
    assert!(out.join("front.png").is_file());
    // refusals, before anything runs
    for (args, needle) in [
        (
            vec!["--controller-parameter", "rho=1"],
            "--controller-parameter",
        ),
        (vec!["--cases", "clipped-optimal"], "bilinear H-infinity"),
        (vec!["--cases", "nope"], "not a case of dyke1996"),
        (vec!["--wc", "0"], "--wc"),
        (vec!["--rms", "1"], "--rms"),
    ] {
        let (code, _, err) = cosim(&[&["tune", "--benchmark", "dyke1996"], &args[..]].concat());
        assert!(code != 0, "{args:?} accepted");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    let (code, _, err) = cosim(&["tune", "--wc", "5"]);
    assert_eq!(code, 2, "--wc without --benchmark: {err}");
}
