//! `cosim study`: the cases of the study on one motion, or a benchmark ([`crate::study`],
//! [`crate::benchmark`]).

use super::common::*;
use super::{repo, usage, Failure};
use crate::cases::parse_cases;
use crate::cosim::Value;
use crate::study::{StudyConfig, StudyKind, StudyRequest};
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct StudyArgs {
    /// Run a benchmark with all its settings (FMUs, damper, record, time scale, feedback per
    /// case; master::benchmark): dyke1996, the three-story building of Dyke et al. (1996), SPEC
    /// section 8. It takes only --out and --decimation
    #[arg(long, value_name = "NAME", conflicts_with_all = benchmark_owns(), conflicts_with = "cases")]
    pub benchmark: Option<String>,
    #[command(flatten)]
    pub motion: MotionArgs,
    #[command(flatten)]
    pub fmus: FmuArgs,
    /// Cases to run: letters (cd) or words, comma-separated (passive-off,proposed), default all
    #[arg(long, default_value = "abcdefghij")]
    pub cases: String,
    /// Output folder
    #[arg(long, default_value = "out/study")]
    pub out: PathBuf,
    /// Keep every n-th communication point in the trajectory CSVs
    #[arg(long, default_value_t = 1)]
    pub decimation: usize,
    /// Run the cases with each controller variant (the words of `ssp write --controller-variant`):
    /// feedthrough (the FMU as given) into OUT, delayed (<stem>Delayed.fmu beside it: a
    /// one-sample computation delay, no feedthrough) into OUT/delayed, compensated
    /// (delayCompensation = true) into OUT/compensated; write what the delay costs each case
    /// (OUT/delay_comparison.csv) and what the compensation recovers (OUT/delay_compensation.csv)
    #[arg(long, conflicts_with = "benchmark")]
    pub controller_delay: bool,
    #[command(flatten)]
    pub grid: GridArgs,
}

pub fn study(a: StudyArgs) -> Result<(), Failure> {
    check_decimation(a.decimation).map_err(usage)?;
    if let Some(name) = &a.benchmark {
        let bench = crate::benchmark::by_name(name).map_err(usage)?;
        let repo = repo();
        let fmu_dir = crate::benchmark::default_fmu_dir(&repo);
        a.grid.check(bench.h).map_err(usage)?;
        return crate::benchmark::write_benchmark(
            bench,
            &repo,
            &fmu_dir,
            &a.out,
            a.decimation,
            a.grid.time_grid,
        )
        .map(|_| ())
        .map_err(Failure::from);
    }
    a.motion.check().map_err(usage)?;
    a.grid.check(a.motion.step).map_err(usage)?;
    a.fmus.check(true).map_err(usage)?;
    let cases = parse_cases(&a.cases).map_err(usage)?;
    let plant_parameters = a.fmus.check_owned(&cases)?;
    let m = a.motion.load_checked(None)?;
    println!("{}", m.info.header());
    // Every case of every run on the grid of --time-grid.
    let config = |fmus: &FmuArgs| -> Result<StudyConfig, String> {
        Ok(StudyConfig {
            time_grid: a.grid.time_grid,
            ..fmus.study_config(m.ag.clone(), a.motion.step)?
        })
    };
    if cases.iter().any(|c| c.has_damper()) {
        println!(
            "Damper of the cases with one: {}",
            crate::cases::damper_model_name(crate::cases::damper_model(
                &a.fmus.plant,
                &plant_parameters
            )?)
        );
    }
    let (fmus, kind) = if a.controller_delay {
        if a.fmus.feedback.as_deref() == Some("both") {
            return Err(usage(
                "--controller-delay with --feedback both: run one feedback at a time".to_string(),
            ));
        }
        (a.fmus.clone(), StudyKind::ControllerDelay)
    } else if a.fmus.feedback.as_deref() == Some("both") {
        let fmus = FmuArgs {
            feedback: None,
            ..a.fmus.clone()
        };
        let feedback = |name: &str| -> Result<Vec<(String, Value)>, String> {
            Ok(vec![(
                "feedback".to_string(),
                Value::Integer(feedback_index(name)?),
            )])
        };
        let (full, kalman) = (feedback("fullState")?, feedback("kalman")?);
        (fmus, StudyKind::FeedbackBoth { full, kalman })
    } else {
        (a.fmus.clone(), StudyKind::Plain)
    };
    let req = StudyRequest {
        config: config(&fmus)?,
        cases,
        motion_name: m.name.clone(),
        out: a.out.clone(),
        decimation: a.decimation,
        kind,
    };
    crate::study::run(&req)?;
    Ok(())
}
