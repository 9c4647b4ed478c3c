//! The study of SPEC section 5: ten cases on one ground motion, each configured only through FMU
//! parameters and connections, and the metrics of every case with their ratio to case (b).

use crate::cases::{recorded, Case, CaseSetup};
use crate::cosim::{standard_connections, ClosedLoop, Fmu, Record, RunOutcome, TimeGrid, Value};
use crate::metrics::Metrics;
use crate::report;
use crate::runner::available_threads;
use std::path::{Path, PathBuf};

/// What `cosim study` runs on one ground motion ([`run`]).
#[derive(Clone, Debug)]
pub enum StudyKind {
    /// The cases on the configuration as given ([`write_study`]).
    Plain,
    /// The cases with each feedback side by side, the configuration plus `full`, then plus
    /// `kalman` ([`write_feedback_study`]).
    FeedbackBoth {
        full: Vec<(String, Value)>,
        kalman: Vec<(String, Value)>,
    },
    /// The cases again with the controller's delayed variant, plain and compensated
    /// ([`write_delay_study`]).
    ControllerDelay,
}

/// A study to run: the request `cosim study` turns its arguments into.
#[derive(Clone, Debug)]
pub struct StudyRequest {
    /// The FMUs, parameters, ground motion and grid every case shares.
    pub config: StudyConfig,
    pub cases: Vec<Case>,
    /// The motion's name in the tables and files.
    pub motion_name: String,
    /// The output folder.
    pub out: PathBuf,
    /// Keep every n-th communication point in the trajectory CSVs.
    pub decimation: usize,
    pub kind: StudyKind,
}

/// Run the study `req` asks for and write its tables, files and figures into `req.out`.
pub fn run(req: &StudyRequest) -> Result<(), String> {
    let (cfg, cases, name, out, n) = (
        &req.config,
        &req.cases[..],
        req.motion_name.as_str(),
        req.out.as_path(),
        req.decimation,
    );
    match &req.kind {
        StudyKind::Plain => write_study(cfg, cases, name, out, n).map(|_| ()),
        StudyKind::FeedbackBoth { full, kalman } => {
            write_feedback_study(cfg, full, kalman, cases, name, out, n)
        }
        StudyKind::ControllerDelay => write_delay_study(cfg, cases, name, out, n),
    }
}

/// What every case shares.
#[derive(Clone, Debug)]
pub struct StudyConfig {
    pub plant_fmu: PathBuf,
    pub controller_fmu: PathBuf,
    pub stories: usize,
    /// Ground acceleration at the communication points [m/s2].
    pub ag: Vec<f64>,
    /// Communication step \[s\].
    pub h: f64,
    /// Extra plant parameters for every case (applied before the case's own).
    pub plant_parameters: Vec<(String, Value)>,
    /// Extra controller parameters for every case (design weights, gains, ...).
    pub controller_parameters: Vec<(String, Value)>,
    /// The controller's vMax (passive-on uses it).
    pub v_max: f64,
    /// Where the communication points lie (`cosim study --time-grid`).
    pub time_grid: TimeGrid,
}

/// One case's run: the record (complete, or up to a failure), its metrics, and the failure.
#[derive(Clone, Debug)]
pub struct CaseOutcome {
    pub record: Record,
    pub metrics: Metrics,
    pub error: Option<String>,
    /// What the FMUs warned of during the run (fmi2Warning), each prefixed by the instance.
    pub warnings: Vec<String>,
}

/// The runs of a study or a benchmark, each case's record written to `out/case_<file>.csv` (the
/// rows up to a failure too): the complete runs, the failures (each with `kept`, where its rows
/// are) and what the FMUs warned of, in the order of the runs.
pub struct WrittenRuns<C> {
    pub ok: Vec<(C, CaseOutcome)>,
    pub failed: Vec<String>,
    pub warnings: Vec<String>,
}

/// Write each run's record (see [`WrittenRuns`]); `Err` only for a file that cannot be written.
pub fn write_records<C>(
    runs: Vec<(C, Result<CaseOutcome, String>)>,
    out: &Path,
    decimation: usize,
    file: impl Fn(&C) -> String,
    kept: impl Fn(&Record, &Path) -> String,
) -> Result<WrittenRuns<C>, String> {
    let mut w = WrittenRuns {
        ok: Vec::new(),
        failed: Vec::new(),
        warnings: Vec::new(),
    };
    for (case, r) in runs {
        match r {
            Ok(o) => {
                w.warnings.extend(o.warnings.iter().cloned());
                let path = out.join(format!("case_{}.csv", file(&case)));
                report::write_record_csv(&path, &o.record, decimation)?;
                match &o.error {
                    None => w.ok.push((case, o)),
                    Some(e) => w
                        .failed
                        .push(format!("{e}\n  ({})", kept(&o.record, &path))),
                }
            }
            Err(e) => w.failed.push(e),
        }
    }
    Ok(w)
}

/// A case's full record and its metrics, or why it failed.
pub type CaseRun = Result<(Record, Metrics), String>;

/// Run one case; returns the full record and its metrics.
pub fn run_case(cfg: &StudyConfig, case: Case) -> CaseRun {
    let o = run_case_keeping_partial(cfg, case)?;
    match o.error {
        None => Ok((o.record, o.metrics)),
        Some(e) => Err(e),
    }
}

/// Run one case, keeping what was recorded before a failure during the run.
pub fn run_case_keeping_partial(cfg: &StudyConfig, case: Case) -> Result<CaseOutcome, String> {
    let name = format!("({})", case.letter());
    run_setup_keeping_partial(cfg, &name, &case.setup(cfg.v_max), &[])
}

/// Run the case `setup` (named `name` in messages, e.g. "(d)"), recording what every case records
/// and the controller variables `extra_ctrl`; keeps what was recorded before a failure.
pub fn run_setup_keeping_partial(
    cfg: &StudyConfig,
    name: &str,
    setup: &CaseSetup,
    extra_ctrl: &[String],
) -> Result<CaseOutcome, String> {
    let mut plant = Fmu::load(&format!("plant{name}"), &cfg.plant_fmu)?;
    let mut ctrl = Fmu::load(&format!("controller{name}"), &cfg.controller_fmu)?;
    plant.set_parameters(&cfg.plant_parameters)?;
    plant.set_parameters(&setup.plant)?;
    ctrl.set_parameters(&cfg.controller_parameters)?;
    ctrl.set_parameters(&setup.controller)?;
    let (to_ctrl, to_plant) = standard_connections(cfg.stories, setup.ideal_output);
    let mut lp = ClosedLoop::new(plant, ctrl, &to_ctrl, &to_plant)?;
    lp.time_grid = cfg.time_grid;
    let (p, mut c) = recorded(cfg.stories);
    c.extend_from_slice(extra_ctrl);
    let run = lp.run(&cfg.ag, cfg.h, &p, &c, 1);
    let warnings = [format!("plant{name}"), format!("controller{name}")]
        .iter()
        .flat_map(|i| {
            crate::fmulog::take_warnings(i)
                .into_iter()
                .map(move |w| format!("{i}: {w}"))
        })
        .collect();
    let RunOutcome { record, failure } = run.map_err(|e| format!("case {name}: {e}"))?;
    let metrics = Metrics::from_record(&record, cfg.stories);
    Ok(CaseOutcome {
        record,
        metrics,
        error: failure.map(|e| format!("case {name}: {e}")),
        warnings,
    })
}

/// Run `cases` on up to `threads` threads (each case loads its own FMU instances).
pub fn run_cases(cfg: &StudyConfig, cases: &[Case], threads: usize) -> Vec<(Case, CaseRun)> {
    run_cases_with(cfg, cases, threads, run_case)
}

/// Run `cases` on up to `threads` threads with `run` (e.g. [`run_case_keeping_partial`]), on
/// [`crate::runner::run_parallel`]; results in the order of `cases`.
pub fn run_cases_with<T: Send>(
    cfg: &StudyConfig,
    cases: &[Case],
    threads: usize,
    run: fn(&StudyConfig, Case) -> Result<T, String>,
) -> Vec<(Case, Result<T, String>)> {
    let results = crate::runner::run_parallel(cases, threads, |&c| run(cfg, c), |_, _| {});
    cases
        .iter()
        .zip(results)
        .map(|(&c, r)| {
            let r = r
                .map_err(|e| format!("case ({}): {e}", c.letter()))
                .and_then(|x| x);
            (c, r)
        })
        .collect()
}

/// `cosim study`: run `cases` on all cores and write into `out` each case's trajectories
/// (`case_X.csv`, also the rows before a failure), `metrics.csv`, `summary.json` and the figures;
/// print the tables (absolute and as ratios to case (b)); return the metrics of every case. An
/// error names every failed case.
pub fn write_study(
    cfg: &StudyConfig,
    cases: &[Case],
    motion_name: &str,
    out: &Path,
    decimation: usize,
) -> Result<Vec<(Case, Metrics)>, String> {
    let (ok, failed) = write_study_keeping_failures(cfg, cases, motion_name, out, decimation)?;
    if failed.is_empty() {
        Ok(ok)
    } else {
        Err(failed.join("\n"))
    }
}

/// The metrics of the cases of a study that ran through, and the error of each that failed.
pub type StudyRun = (Vec<(Case, Metrics)>, Vec<String>);

/// [`write_study`], returning the metrics of the cases that ran through and, separately, the
/// error of each case that failed (its rows before the failure written too); `Err` only for what
/// stops the whole study (an output that cannot be written).
pub fn write_study_keeping_failures(
    cfg: &StudyConfig,
    cases: &[Case],
    motion_name: &str,
    out: &Path,
    decimation: usize,
) -> Result<StudyRun, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let t0 = std::time::Instant::now();
    let results = run_cases_with(cfg, cases, available_threads(), run_case_keeping_partial);
    let elapsed = t0.elapsed().as_secs_f64();
    let written = write_records(
        results,
        out,
        decimation,
        |c| c.letter().to_string(),
        |rec, path| {
            format!(
                "the {} rows recorded before the failure are in {}",
                rec.rows.len(),
                path.display()
            )
        },
    )?;
    let (failed, warnings) = (written.failed, written.warnings);
    let (ok, records): (Vec<_>, Vec<_>) = written
        .ok
        .into_iter()
        .map(|(case, o)| ((case, o.metrics), o.record))
        .unzip();
    println!("Ground motion: {motion_name}");
    println!("{}", report::table(&ok, false));
    println!("Ratio to case (b):");
    println!("{}", report::table(&ok, true));
    if !warnings.is_empty() {
        println!("Warnings of the FMUs:");
        for w in &warnings {
            println!("  {w}");
        }
        println!();
    }
    report::write_metrics_csv(&out.join("metrics.csv"), &ok)?;
    report::write_summary_json(
        &out.join("summary.json"),
        motion_name,
        serde_json::Map::from_iter([("elapsed_s".to_string(), serde_json::json!(elapsed))]),
        &ok,
    )?;
    let for_plots: Vec<_> = ok
        .iter()
        .zip(&records)
        .map(|((c, m), r)| crate::plots::CaseSeries::of_study(*c, r, m))
        .collect();
    let plots = crate::plots::write_study_plots(out, motion_name, cfg.stories, &for_plots)?;
    crate::plots::print_written(&plots);
    println!("{} cases in {elapsed:.2} s; metrics in {1}/metrics.csv and {1}/summary.json, trajectories in {1}/case_*.csv", ok.len(), out.display());
    Ok((ok, failed))
}

/// `cosim study --controller-delay`: the study with the controller as configured into `out`,
/// then with its delayed variant (one-sample computation delay, no feedthrough: the FMU
/// `<stem>Delayed.fmu` beside it) into `out/delayed`, then the delayed variant with
/// `delayCompensation` (the one-step state prediction) into `out/compensated`, each as
/// [`write_study`] writes it; then what the delay costs each law (printed, and
/// `out/delay_comparison.csv`: ratio delayed / feedthrough) and what the compensation recovers
/// (printed, and `out/delay_compensation.csv`, [`report::write_compensation_csv`]).
pub fn write_delay_study(
    cfg: &StudyConfig,
    cases: &[Case],
    motion_name: &str,
    out: &Path,
    decimation: usize,
) -> Result<(), String> {
    let delayed = StudyConfig {
        controller_fmu: crate::fmu_file::delayed_controller(&cfg.controller_fmu)?,
        ..cfg.clone()
    };
    // A case that fails in one run (a law the delay destabilizes: its input leaves the
    // controller's range) is a finding, not the end: every run goes on, the comparisons hold the
    // cases that ran (delay_compensation.csv every case with a feedthrough run), the failures are
    // listed at the end (and make the command fail).
    let mut failures = Vec::new();
    let mut keep = |run: &str, (ok, failed): StudyRun| {
        failures.extend(failed.into_iter().map(|e| format!("{run}: {e}")));
        ok
    };
    println!("== Controller with direct feedthrough (SPEC 4)");
    let now = keep(
        "feedthrough",
        write_study_keeping_failures(cfg, cases, motion_name, out, decimation)?,
    );
    println!(
        "\n== Controller with a one-sample computation delay ({})",
        delayed.controller_fmu.display()
    );
    let late = keep(
        "delayed",
        write_study_keeping_failures(
            &delayed,
            cases,
            motion_name,
            &out.join("delayed"),
            decimation,
        )?,
    );
    let mut compensated = delayed.clone();
    compensated
        .controller_parameters
        .push(("delayCompensation".into(), Value::Boolean(true)));
    println!(
        "\n== The delayed controller with delayCompensation = true (one-step state prediction)"
    );
    let predicted = keep(
        "compensated",
        write_study_keeping_failures(
            &compensated,
            cases,
            motion_name,
            &out.join("compensated"),
            decimation,
        )?,
    );
    println!("\nFeedthrough against the delayed controller (ratio delayed / feedthrough):");
    println!("{}", report::comparison_table(&now, &late, "dly/ft"));
    println!(
        "Feedthrough against the compensated delayed controller (ratio compensated / feedthrough):"
    );
    println!("{}", report::comparison_table(&now, &predicted, "cmp/ft"));
    report::write_comparison_csv(
        &out.join("delay_comparison.csv"),
        &now,
        &late,
        ("feedthrough", "delayed"),
    )?;
    report::write_compensation_csv(&out.join("delay_compensation.csv"), &now, &late, &predicted)?;
    if failures.is_empty() {
        Ok(())
    } else {
        println!("\nCases that failed (left out of the tables above and of delay_comparison.csv; in delay_compensation.csv the failed run's columns are empty; the rows before the failure are in the case CSVs):");
        for f in &failures {
            println!("  {}", f.lines().next().unwrap_or(f));
        }
        Err(failures.join("\n"))
    }
}

/// `cosim study --feedback both`: the study with the controller parameters `full` (full-state
/// feedback) into `out`, then with `kalman` (the Kalman estimate) into `out/kalman`, each as
/// [`write_study`] writes it; then the two side by side (printed, and `out/feedback_comparison.csv`).
pub fn write_feedback_study(
    cfg: &StudyConfig,
    full: &[(String, Value)],
    kalman: &[(String, Value)],
    cases: &[Case],
    motion_name: &str,
    out: &Path,
    decimation: usize,
) -> Result<(), String> {
    let with = |extra: &[(String, Value)]| {
        let mut c = cfg.clone();
        c.controller_parameters.extend_from_slice(extra);
        c
    };
    println!("== Full-state feedback");
    let by_full = write_study(&with(full), cases, motion_name, out, decimation)?;
    // Every case, the ideal ones too: there f_meas is the plant's total force f_total (damper
    // plus actuator, standard_connections), the estimator's known input.
    println!("\n== Kalman-filter feedback (estimate from a[i], x[1] and f_meas)");
    let by_kalman = write_study(
        &with(kalman),
        cases,
        motion_name,
        &out.join("kalman"),
        decimation,
    )?;
    println!("\nFull state against Kalman feedback:");
    println!("{}", report::feedback_table(&by_full, &by_kalman));
    report::write_feedback_csv(&out.join("feedback_comparison.csv"), &by_full, &by_kalman)
}
