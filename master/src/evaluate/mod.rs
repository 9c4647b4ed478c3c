//! `cosim evaluate`: every case on every record of a suite (and, with `--damper-draws`, on an
//! uncertain damper), the benchmark problems' evaluation criteria over the suite.
//!
//! - [`suite`]: the records (the FEMA P695 sets, named records, a folder) and their scaling;
//! - [`criteria`]: the criteria (a response over the uncontrolled one), their suite summaries;
//! - [`draws`]: the uncertain damper's parameter draws.
//!
//! Every run is independent: the runs are planned (records x cases x draws), run on a shared
//! queue of worker threads ([`crate::runner::run_parallel`]), and each finished run is appended to
//! `DIR/per_record.csv` at once, so an interrupted evaluation resumes where it stopped
//! (`--resume` skips the runs the file has) and loses nothing. A failed run (a step the FMU
//! discards, an unstable case) is written with its reason and the others go on; the command then
//! fails naming it. `--shard K/M` runs the plan's runs i with i mod M = K only (the Dask driver
//! `scripts/dask_evaluate.py` gives each task a shard and merges their rows). Then
//! `DIR/criteria.csv` / `criteria.json` and `DIR/criteria.png` (box plots), from per_record.csv.

pub mod criteria;
pub mod draws;
pub mod suite;

use crate::benchmark::Benchmark;
use crate::cases::{Case, CaseSetup, CaseSpec};
use crate::cosim::Value;
use crate::fmu_file::parameter_start;
use crate::metrics::{rms, BenchMetrics};
use crate::study::{self, StudyConfig};
use criteria::{Summary, CRITERIA};
use semiactive::excitation::{peak_abs, AccelUnit, G};
use serde_json::{json, Map, Value as Json};
use std::collections::{BTreeMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use suite::{Scale, SuiteRecord};

/// What is evaluated: a benchmark's cases on its FMUs, or the study's lab cases on given FMUs.
#[derive(Clone, Debug)]
pub enum Target {
    Benchmark(&'static Benchmark),
    /// The study's cases on `base` (its FMUs, N, parameters; its `ag` is replaced per record).
    Study {
        base: StudyConfig,
        cases: Vec<Case>,
    },
}

/// `cosim evaluate`'s request.
#[derive(Clone, Debug)]
pub struct EvaluateRequest {
    /// `--records`: a suite name, a list of record names, or a folder.
    pub records: String,
    /// `--unit` of the CSV files of a folder.
    pub unit: Option<AccelUnit>,
    pub scale: Scale,
    /// The records' time axis is multiplied by this.
    pub time_scale: f64,
    pub target: Target,
    /// `--damper-draws`: damper parameter draws beside the nominal damper (draw 0).
    pub draws: usize,
    pub seed: u64,
    pub spread: f64,
    pub threads: usize,
    pub resume: bool,
    /// Run only the plan's runs i with i mod M = K.
    pub shard: Option<(usize, usize)>,
    /// Write each run's trajectory to DIR/trajectories/.
    pub trajectories: bool,
    pub out: PathBuf,
}

/// One case of an evaluation, whichever table it comes from.
#[derive(Clone, Debug)]
pub struct EvalCase {
    /// Its name in per_record.csv (`clipped-optimal`, or the study's letter).
    pub key: String,
    pub label: String,
    pub setup: CaseSetup,
    /// The damper acts (the draws apply to it).
    pub damper: bool,
    /// A semi-active law chooses the voltage (it competes for "best semi-active").
    pub semi_active: bool,
    /// The uncontrolled structure every criterion is divided by.
    pub reference: bool,
}

impl EvalCase {
    /// The case `spec` under the name `key`, set up with the controller's `v_max`.
    fn of(spec: &CaseSpec, key: String, v_max: f64, reference: bool) -> EvalCase {
        EvalCase {
            key,
            label: spec.label.to_string(),
            setup: spec.setup(v_max),
            damper: spec.has_damper(),
            semi_active: spec.is_semi_active(),
            reference,
        }
    }
}

impl Target {
    /// The cases, the reference one among them.
    pub fn cases(&self) -> Vec<EvalCase> {
        match self {
            Target::Benchmark(b) => b
                .cases
                .iter()
                .map(|c| {
                    let reference = c.key == crate::benchmark::UNCONTROLLED;
                    EvalCase::of(c, c.key.to_string(), b.v_max, reference)
                })
                .collect(),
            Target::Study { base, cases } => {
                let mut cases = cases.clone();
                if !cases.contains(&Case::B) {
                    cases.insert(0, Case::B);
                }
                cases
                    .iter()
                    .map(|&c| {
                        EvalCase::of(c.spec(), c.letter().to_string(), base.v_max, c == Case::B)
                    })
                    .collect()
            }
        }
    }

    /// The configuration of the runs (the benchmark's, or the study's base), `ag` empty.
    fn config(&self, repo: &Path, fmu_dir: &Path) -> Result<StudyConfig, String> {
        match self {
            Target::Benchmark(b) => {
                let _ = repo;
                b.config(fmu_dir, vec![])
            }
            Target::Study { base, .. } => Ok(base.clone()),
        }
    }

    fn name(&self) -> String {
        match self {
            Target::Benchmark(b) => format!("benchmark {}", b.name),
            Target::Study { base, .. } => format!(
                "{} with {}",
                base.plant_fmu.display(),
                base.controller_fmu.display()
            ),
        }
    }
}

/// One planned run.
#[derive(Clone, Debug)]
struct Run {
    record: usize,
    case: usize,
    /// 0: the nominal damper; k >= 1: draw k.
    draw: usize,
}

/// The columns of per_record.csv before the figures.
const KEY_COLUMNS: [&str; 11] = [
    "record",
    "set",
    "id",
    "component",
    "case",
    "draw",
    "pga",
    "scale_factor",
    "damper_factors",
    "status",
    "error",
];

/// The figures of one run: SPEC 5's and SPEC 8's (the benchmark's summary.json names), and the RMS
/// figures of the criteria: `rms_x[i]`, `rms_drift[i]`, `rms_base_shear`.
pub fn run_figures(rec: &crate::cosim::Record, n: usize) -> Result<Vec<(String, f64)>, String> {
    let mut f = BenchMetrics::from_record(rec, n)?.figures();
    let col = |name: &str| rec.column(name).ok_or(format!("the record lacks {name}"));
    for (s, key) in [("x", "rms_x"), ("drift", "rms_drift")] {
        for i in 1..=n {
            f.push((
                format!("{key}[{i}]"),
                rms(&col(&format!("plant.{s}[{i}]"))?),
            ));
        }
    }
    f.push(("rms_base_shear".into(), rms(&col("plant.base_shear")?)));
    Ok(f)
}

/// The figure names of an N-story run, in per_record.csv's order.
fn figure_names(n: usize) -> Vec<String> {
    let mut m = BenchMetrics::default();
    m.base.rms_accel = vec![0.0; n];
    m.base.peak_accel = vec![0.0; n];
    m.peak_x = vec![0.0; n];
    m.peak_drift = vec![0.0; n];
    let mut names: Vec<String> = m.figures().into_iter().map(|(k, _)| k).collect();
    for key in ["rms_x", "rms_drift"] {
        names.extend((1..=n).map(|i| format!("{key}[{i}]")));
    }
    names.push("rms_base_shear".into());
    names
}

/// A run's row as read back from per_record.csv.
#[derive(Clone, Debug)]
pub struct RunRow {
    pub record: String,
    pub case: String,
    pub draw: usize,
    pub ok: bool,
    pub error: String,
    pub figures: Vec<(String, f64)>,
}

/// Every row of a per_record.csv.
pub fn read_rows(path: &Path) -> Result<Vec<RunRow>, String> {
    let (mut rd, head) = suite::open_csv(path)?;
    let names = ["record", "case", "draw", "status", "error"];
    let [rec, case, draw, status, error] = suite::columns(path, &head, names)?;
    let first_figure = KEY_COLUMNS.len();
    let mut out = Vec::new();
    for (i, row) in rd.records().enumerate() {
        let row = row.map_err(|e| format!("{}: row {}: {e}", path.display(), i + 2))?;
        let ok = &row[status] == "ok";
        let figures = if ok {
            head.iter()
                .enumerate()
                .skip(first_figure)
                .map(|(j, name)| {
                    row[j]
                        .parse::<f64>()
                        .map(|v| (name.to_string(), v))
                        .map_err(|_| {
                            format!("{}: row {}: {name} = {:?}", path.display(), i + 2, &row[j])
                        })
                })
                .collect::<Result<_, _>>()?
        } else {
            vec![]
        };
        out.push(RunRow {
            record: row[rec].to_string(),
            case: row[case].to_string(),
            draw: row[draw]
                .parse()
                .map_err(|_| format!("{}: row {}: draw {:?}", path.display(), i + 2, &row[draw]))?,
            ok,
            error: row[error].to_string(),
            figures,
        });
    }
    Ok(out)
}

/// What the evaluation did.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Runs made now, runs found done in per_record.csv.
    pub ran: usize,
    pub resumed: usize,
    /// Failed runs (now or before): "record case draw: reason".
    pub failed: Vec<String>,
    /// Per case and criterion, over the records with the nominal damper (draw 0) and over every
    /// record and draw.
    pub criteria: Vec<CaseCriteria>,
    pub elapsed_s: f64,
}

/// One case's criteria over the suite.
#[derive(Clone, Debug)]
pub struct CaseCriteria {
    pub case: String,
    pub label: String,
    /// Per criterion: the summary over the records (nominal damper), and over records x draws.
    pub nominal: Vec<Option<Summary>>,
    pub drawn: Vec<Option<Summary>>,
    /// Per criterion: on how many records (nominal) it is the best semi-active case.
    pub best: Vec<usize>,
    /// Per criterion, with damper draws: how much the damper moves it, the median over the
    /// records of (84th - 16th percentile over the record's draws, the nominal among them) /
    /// the nominal value. None without draws or for a case without a damper.
    pub draw_spread: Vec<Option<f64>>,
    pub semi_active: bool,
}

/// Run the evaluation (or the rest of it, with `resume`), write the files, print the table.
pub fn evaluate(req: &EvaluateRequest, repo: &Path, fmu_dir: &Path) -> Result<Outcome, String> {
    let t0 = std::time::Instant::now();
    let (records, refused) = suite::load(&req.records, req.unit, repo)?;
    for r in &refused {
        eprintln!("cosim evaluate: refused {r}");
    }
    let cases = req.target.cases();
    let base = req.target.config(repo, fmu_dir)?;
    let n = base.stories;
    std::fs::create_dir_all(&req.out)
        .map_err(|e| format!("cannot create {}: {e}", req.out.display()))?;
    // The damper draws: factors on the plant's nominal damper parameters.
    let damper_model = crate::cases::damper_model(&base.plant_fmu, &base.plant_parameters)?;
    let drawn_names = draws::drawn(damper_model);
    draws::check_spread(req.spread)?;
    if req.draws > 0 && drawn_names.is_empty() {
        return Err("--damper-draws: the plant has no damper (damperModel 0) to draw".into());
    }
    let nominal: Vec<f64> = drawn_names
        .iter()
        .map(
            |name| match base.plant_parameters.iter().rev().find(|(k, _)| k == name) {
                Some((_, Value::Real(x))) => Ok(*x),
                Some((_, v)) => Err(format!("plant parameter {name} = {v:?}: a Real")),
                None => parameter_start(&base.plant_fmu, name),
            },
        )
        .collect::<Result<_, _>>()?;
    let factors = draws::factors(drawn_names, req.draws, req.seed, req.spread);
    // The motions at the communication step, scaled.
    let mut motions = Vec::new();
    for r in &records {
        let ag = r
            .motion
            .clone()
            .time_scaled(req.time_scale)
            .resampled(base.h);
        let f = req.scale.factor(r, peak_abs(&ag))?;
        motions.push(ag.iter().map(|a| a * f).collect::<Vec<f64>>());
    }
    let scale_factors: Vec<f64> = records
        .iter()
        .zip(&motions)
        .map(|(r, m)| {
            let raw = peak_abs(
                &r.motion
                    .clone()
                    .time_scaled(req.time_scale)
                    .resampled(base.h),
            );
            if raw > 0.0 {
                peak_abs(m) / raw
            } else {
                1.0
            }
        })
        .collect();
    // The plan: every record x case, and the damper cases for each draw.
    let mut plan = Vec::new();
    for record in 0..records.len() {
        for (case, c) in cases.iter().enumerate() {
            let draws = if c.damper { req.draws } else { 0 };
            for draw in 0..=draws {
                plan.push(Run { record, case, draw });
            }
        }
    }
    let key = |r: &Run| (records[r.record].key(), cases[r.case].key.clone(), r.draw);
    // What per_record.csv has already.
    let path = req.out.join("per_record.csv");
    let names = figure_names(n);
    let mut header: Vec<String> = KEY_COLUMNS.iter().map(|s| s.to_string()).collect();
    header.extend(names.iter().cloned());
    let mut done = HashSet::new();
    if path.is_file() {
        if req.resume {
            drop_partial_last_line(&path)?;
        } else {
            return Err(format!(
                "{} exists: give --resume to go on with it, or another --out",
                path.display()
            ));
        }
        let mut rd =
            csv::Reader::from_path(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let head: Vec<String> = rd
            .headers()
            .map_err(|e| format!("{}: {e}", path.display()))?
            .iter()
            .map(String::from)
            .collect();
        if head != header {
            return Err(format!(
                "--resume: {} has other columns than this evaluation writes (another structure?)",
                path.display()
            ));
        }
        for row in read_rows(&path)? {
            done.insert((row.record, row.case, row.draw));
        }
    }
    // (the run's index in the plan: its FMU instances' names, and its shard; the run)
    let todo: Vec<(usize, Run)> = plan
        .iter()
        .enumerate()
        .filter(|(i, _)| req.shard.is_none_or(|(k, m)| i % m == k))
        .filter(|(_, r)| !done.contains(&key(r)))
        .map(|(i, r)| (i, r.clone()))
        .collect();
    let in_shard = match req.shard {
        Some((k, m)) => (0..plan.len()).filter(|i| i % m == k).count(),
        None => plan.len(),
    };
    let resumed = in_shard - todo.len();
    let file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&path)
        .map_err(|e| format!("cannot open {}: {e}", path.display()))?;
    let new_file = file.metadata().map(|m| m.len() == 0).unwrap_or(true);
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(file);
    if new_file {
        w.write_record(&header)
            .map_err(|e| format!("writing {}: {e}", path.display()))?;
        w.flush()
            .map_err(|e| format!("writing {}: {e}", path.display()))?;
    }
    let writer = Mutex::new(w);
    if req.trajectories {
        std::fs::create_dir_all(req.out.join("trajectories")).map_err(|e| {
            format!(
                "cannot create {}: {e}",
                req.out.join("trajectories").display()
            )
        })?;
    }
    println!(
        "Evaluate {} on {} ({} records, {} cases, {} damper draws): {} runs, {} to run{}",
        req.target.name(),
        req.records,
        records.len(),
        cases.len(),
        req.draws,
        plan.len(),
        todo.len(),
        if resumed > 0 {
            format!(", {resumed} done before")
        } else {
            String::new()
        }
    );
    let pb = indicatif::ProgressBar::new(todo.len() as u64).with_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {per_sec}, {eta} left")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let write_error: Mutex<Option<String>> = Mutex::new(None);
    let run_one = |i: usize, r: &Run| -> Result<(Vec<(String, f64)>, String), String> {
        let c = &cases[r.case];
        let mut cfg = StudyConfig {
            ag: motions[r.record].clone(),
            ..base.clone()
        };
        let mut about = String::new();
        if r.draw > 0 && c.damper {
            let f = &factors[r.draw - 1];
            for ((name, x), k) in drawn_names.iter().zip(&nominal).zip(f) {
                cfg.plant_parameters
                    .push((name.to_string(), Value::Real(x * k)));
                about.push_str(&format!(
                    "{}{name}={k:.4}",
                    if about.is_empty() { "" } else { ";" }
                ));
            }
        }
        let o = study::run_setup_keeping_partial(&cfg, &format!("[{i}:{}]", c.key), &c.setup, &[])?;
        if let Some(e) = o.error {
            return Err(e);
        }
        if req.trajectories {
            let file = format!(
                "{}__{}__{}.csv",
                records[r.record].key().replace('/', "_"),
                c.key,
                r.draw
            );
            crate::report::write_record_csv(
                &req.out.join("trajectories").join(file),
                &o.record,
                1,
            )?;
        }
        Ok((run_figures(&o.record, n)?, about))
    };
    let results = crate::runner::run_parallel(
        &todo,
        req.threads,
        |(i, r)| run_one(*i, r),
        |j, res| {
            let r = &todo[j].1;
            let (rec, case, draw) = key(r);
            let sr: &SuiteRecord = &records[r.record];
            let pga = peak_abs(&motions[r.record]);
            let mut row = vec![
                rec,
                sr.set.clone(),
                sr.id.clone(),
                sr.component.clone(),
                case,
                draw.to_string(),
                format!("{pga}"),
                format!("{}", scale_factors[r.record]),
            ];
            match res {
                Ok(Ok((figs, about))) => {
                    row.extend([about.clone(), "ok".into(), String::new()]);
                    row.extend(figs.iter().map(|(_, v)| format!("{v}")));
                }
                Ok(Err(e)) | Err(e) => {
                    row.extend([String::new(), "failed".into(), e.replace('\n', " | ")]);
                    row.extend(names.iter().map(|_| String::new()));
                }
            }
            let mut w = writer.lock().unwrap_or_else(|p| p.into_inner());
            if let Err(e) = w
                .write_record(&row)
                .and_then(|_| w.flush().map_err(csv::Error::from))
            {
                *write_error.lock().unwrap_or_else(|p| p.into_inner()) =
                    Some(format!("writing {}: {e}", path.display()));
            }
            pb.inc(1);
        },
    );
    pb.finish_and_clear();
    if let Some(e) = write_error.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    drop(writer);
    let ran = results.len();
    // Everything from the file (this run's rows and the ones before).
    let rows = read_rows(&path)?;
    let failed: Vec<String> = refused
        .iter()
        .map(|r| format!("refused {r}"))
        .chain(
            rows.iter()
                .filter(|r| !r.ok)
                .map(|r| format!("{} {} draw {}: {}", r.record, r.case, r.draw, r.error)),
        )
        .collect();
    let elapsed_s = t0.elapsed().as_secs_f64();
    if req.shard.is_some() {
        println!(
            "shard done: {ran} runs in {elapsed_s:.1} s into {}",
            path.display()
        );
        return Ok(Outcome {
            ran,
            resumed,
            failed,
            criteria: vec![],
            elapsed_s,
        });
    }
    let weight = base_weight(&base)?;
    let summary = summarize(&rows, &cases, weight);
    write_criteria(&req.out, &summary, req.draws > 0)?;
    print_criteria(&summary, req.draws > 0);
    let png = write_box_plots(&req.out, &rows, &cases, weight, &req.records)?;
    println!(
        "{ran} runs in {elapsed_s:.1} s ({:.1} runs/s on {} threads); per run in {}, criteria in {}/criteria.csv and criteria.json, box plots {}",
        ran as f64 / elapsed_s.max(1e-9),
        req.threads,
        path.display(),
        req.out.display(),
        png.display()
    );
    Ok(Outcome {
        ran,
        resumed,
        failed,
        criteria: summary,
        elapsed_s,
    })
}

/// A run killed while writing its row leaves a line without its end: cut it (the run is made
/// again), so that the file reads whole.
fn drop_partial_last_line(path: &Path) -> Result<(), String> {
    let text = std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    if text.is_empty() || text.ends_with(b"\n") {
        return Ok(());
    }
    let keep = text.iter().rposition(|b| *b == b'\n').map_or(0, |i| i + 1);
    let f = std::fs::OpenOptions::new()
        .write(true)
        .open(path)
        .map_err(|e| format!("cannot open {}: {e}", path.display()))?;
    f.set_len(keep as u64)
        .map_err(|e| format!("cannot cut the unfinished row of {}: {e}", path.display()))?;
    eprintln!(
        "cosim evaluate: {}: the last row was unfinished (the run was interrupted); it runs again",
        path.display()
    );
    Ok(())
}

/// The building's weight [N]: the sum of the plant's floor masses times g.
fn base_weight(cfg: &StudyConfig) -> Result<f64, String> {
    let mut w = 0.0;
    for i in 1..=cfg.stories {
        let name = format!("m[{i}]");
        let m = match cfg.plant_parameters.iter().rev().find(|(k, _)| *k == name) {
            Some((_, Value::Real(x))) => *x,
            _ => parameter_start::<f64>(&cfg.plant_fmu, &name)?,
        };
        w += m * G;
    }
    Ok(w)
}

/// The criteria of every run (draw included) against its record's reference run.
fn criteria_values(
    rows: &[RunRow],
    cases: &[EvalCase],
    weight: f64,
) -> BTreeMap<(String, String, usize), Vec<Option<f64>>> {
    let reference = cases
        .iter()
        .find(|c| c.reference)
        .map(|c| c.key.clone())
        .unwrap_or_default();
    let refs: BTreeMap<&str, &RunRow> = rows
        .iter()
        .filter(|r| r.ok && r.case == reference && r.draw == 0)
        .map(|r| (r.record.as_str(), r))
        .collect();
    let mut out = BTreeMap::new();
    for r in rows.iter().filter(|r| r.ok) {
        let Some(base) = refs.get(r.record.as_str()) else {
            continue;
        };
        let v = CRITERIA
            .iter()
            .map(|c| criteria::value(c, &r.figures, &base.figures, weight))
            .collect();
        out.insert((r.record.clone(), r.case.clone(), r.draw), v);
    }
    out
}

/// Per case: the summaries of each criterion (nominal, and over the draws) and the best counts.
pub fn summarize(rows: &[RunRow], cases: &[EvalCase], weight: f64) -> Vec<CaseCriteria> {
    let values = criteria_values(rows, cases, weight);
    let records: Vec<String> = {
        let mut v: Vec<String> = rows.iter().map(|r| r.record.clone()).collect();
        v.sort();
        v.dedup();
        v
    };
    let mut best = vec![vec![0usize; CRITERIA.len()]; cases.len()];
    for rec in &records {
        for (k, _) in CRITERIA.iter().enumerate() {
            let winner = cases
                .iter()
                .enumerate()
                .filter(|(_, c)| c.semi_active)
                .filter_map(|(i, c)| {
                    values
                        .get(&(rec.clone(), c.key.clone(), 0))
                        .and_then(|v| v[k])
                        .map(|x| (i, x))
                })
                .min_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((i, _)) = winner {
                best[i][k] += 1;
            }
        }
    }
    cases
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let pick = |nominal_only: bool, k: usize| -> Vec<f64> {
                values
                    .iter()
                    .filter(|((_, case, draw), _)| *case == c.key && (!nominal_only || *draw == 0))
                    .filter_map(|(_, v)| v[k])
                    .collect()
            };
            let draw_spread = (0..CRITERIA.len())
                .map(|k| {
                    let per_record: Vec<f64> = records
                        .iter()
                        .filter_map(|rec| {
                            let nominal = (*values.get(&(rec.clone(), c.key.clone(), 0))?)[k]?;
                            let drawn: Vec<f64> = values
                                .iter()
                                .filter(|((r, case, _), _)| r == rec && *case == c.key)
                                .filter_map(|(_, v)| v[k])
                                .collect();
                            if drawn.len() < 2 || nominal <= 0.0 {
                                return None;
                            }
                            let s = Summary::of(&drawn)?;
                            Some((s.p84 - s.p16) / nominal)
                        })
                        .collect();
                    Summary::of(&per_record).map(|s| s.median)
                })
                .collect();
            CaseCriteria {
                draw_spread,
                case: c.key.clone(),
                label: c.label.clone(),
                nominal: (0..CRITERIA.len())
                    .map(|k| Summary::of(&pick(true, k)))
                    .collect(),
                drawn: (0..CRITERIA.len())
                    .map(|k| Summary::of(&pick(false, k)))
                    .collect(),
                best: best[i].clone(),
                semi_active: c.semi_active,
            }
        })
        .collect()
}

fn write_criteria(out: &Path, summary: &[CaseCriteria], with_draws: bool) -> Result<(), String> {
    let path = out.join("criteria.csv");
    let mut w = csv::Writer::from_path(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let io = |e: csv::Error| format!("writing {}: {e}", path.display());
    w.write_record([
        "case",
        "criterion",
        "damper",
        "max",
        "median",
        "p16",
        "p84",
        "records",
        "best_semi_active",
    ])
    .map_err(io)?;
    let criteria: Vec<Json> = CRITERIA
        .iter()
        .map(|c| json!({"name": c.name, "description": c.description()}))
        .collect();
    let mut cases = Vec::new();
    for c in summary {
        let mut case = Map::new();
        case.insert("case".into(), json!(c.case));
        case.insert("label".into(), json!(c.label));
        for (k, cr) in CRITERIA.iter().enumerate() {
            for (label, s) in [("nominal", c.nominal[k]), ("drawn", c.drawn[k])] {
                if label == "drawn" && !with_draws {
                    continue;
                }
                let Some(s) = s else { continue };
                w.write_record([
                    c.case.clone(),
                    cr.name.to_string(),
                    label.to_string(),
                    format!("{}", s.max),
                    format!("{}", s.median),
                    format!("{}", s.p16),
                    format!("{}", s.p84),
                    s.n.to_string(),
                    if c.semi_active {
                        c.best[k].to_string()
                    } else {
                        String::new()
                    },
                ])
                .map_err(io)?;
                let mut figures = json!({
                    "max": s.max, "median": s.median, "p16": s.p16, "p84": s.p84, "records": s.n,
                });
                match (label, c.semi_active, c.draw_spread[k]) {
                    ("nominal", true, _) => figures["best_semi_active"] = json!(c.best[k]),
                    ("drawn", _, Some(x)) => figures["draw_spread"] = json!(x),
                    _ => {}
                }
                let key = if label == "drawn" {
                    format!("{}_drawn", cr.name)
                } else {
                    cr.name.to_string()
                };
                case.insert(key, figures);
            }
        }
        cases.push(Json::Object(case));
    }
    w.flush()
        .map_err(|e| format!("writing {}: {e}", path.display()))?;
    crate::report::write_json(
        &out.join("criteria.json"),
        &json!({"criteria": criteria, "cases": cases}),
    )
}

fn print_criteria(summary: &[CaseCriteria], with_draws: bool) {
    println!(
        "\nCriteria over the suite: each record's response over the uncontrolled structure's (peak_force: over the weight)"
    );
    let names: Vec<&str> = CRITERIA.iter().map(|c| c.name).collect();
    let head = |w: usize| {
        let mut h = format!("{:<46}", "case");
        for n in &names {
            h.push_str(&format!("{n:>w$}"));
        }
        h
    };
    let table = |title: &str, w: usize, cell: &dyn Fn(&CaseCriteria, usize) -> Option<String>| {
        println!("\n{title}\n{}", head(w));
        for c in summary {
            let mut line = format!("{:<46}", c.label.chars().take(45).collect::<String>());
            let mut any = false;
            for k in 0..names.len() {
                match cell(c, k) {
                    Some(s) => {
                        any = true;
                        line.push_str(&format!("{s:>w$}"));
                    }
                    None => line.push_str(&format!("{:>w$}", "-")),
                }
            }
            if any {
                println!("{line}");
            }
        }
    };
    table("J: the largest over the records", 16, &|c, k| {
        c.nominal[k].map(|s| format!("{:.3}", s.max))
    });
    table(
        "median [16th-84th percentile] over the records",
        18,
        &|c, k| c.nominal[k].map(|s| format!("{:.2} [{:.2}-{:.2}]", s.median, s.p16, s.p84)),
    );
    table(
        "records on which the case is the best semi-active one",
        16,
        &|c, k| {
            (c.semi_active && c.nominal[k].is_some())
                .then(|| format!("{}/{}", c.best[k], c.nominal[k].map_or(0, |s| s.n)))
        },
    );
    if with_draws {
        table(
            "drawn dampers: J and median over records x draws",
            16,
            &|c, k| c.drawn[k].map(|s| format!("{:.3} {:.2}", s.max, s.median)),
        );
        table(
            "drawn dampers: the damper's spread, median over the records of (84th - 16th percentile over the draws) / nominal",
            16,
            &|c, k| c.draw_spread[k].map(|x| format!("{x:.3}")),
        );
    }
}

/// A case's name short enough for an axis under seven boxes.
fn short_label(key: &str) -> String {
    match key {
        "passive-off" => "off",
        "passive-on" => "on",
        "clipped-optimal" => "CO",
        "proposed" => "prop",
        "proposed-kalman" => "prop-K",
        "proposed-fixed-inverse" => "prop-FI",
        "lqg-adaptive" => "LQG+AI",
        "ideal-active" => "active",
        k if k.len() == 1 => return format!("({k})"),
        k => k,
    }
    .to_string()
}

fn write_box_plots(
    out: &Path,
    rows: &[RunRow],
    cases: &[EvalCase],
    weight: f64,
    records: &str,
) -> Result<PathBuf, String> {
    let values = criteria_values(rows, cases, weight);
    let panels: Vec<crate::plots::boxes::BoxPanel> = CRITERIA
        .iter()
        .enumerate()
        .map(|(k, cr)| crate::plots::boxes::BoxPanel {
            title: cr.name.to_string(),
            boxes: cases
                .iter()
                .filter(|c| !c.reference)
                .map(|c| {
                    let v = |draws: bool| -> Vec<f64> {
                        values
                            .iter()
                            .filter(|((_, case, d), _)| *case == c.key && (draws || *d == 0))
                            .filter_map(|(_, v)| v[k])
                            .collect()
                    };
                    crate::plots::boxes::Box {
                        label: short_label(&c.key),
                        values: v(false),
                        drawn: v(true),
                    }
                })
                .collect(),
        })
        .collect();
    crate::plots::boxes::write_box_plots(
        &out.join("criteria.png"),
        "Evaluation criteria over the suite (ratio to the uncontrolled structure; force / weight)",
        records,
        &panels,
    )
}
