//! `cosim ssp write` and `cosim ssp run` ([`crate::ssp`]).

use super::common::*;
use super::{create_parent, repo, usage, Failure};
use crate::cases::Case;
use crate::cosim::Value;
use crate::fmu_file::ControllerVariant;
use clap::{Args, Subcommand};
use std::path::{Path, PathBuf};

#[derive(Subcommand)]
pub enum SspCmd {
    /// Write an .ssp: both FMUs as resources, the SPEC 4 connections, one parameter set per study case
    Write(SspWriteArgs),
    /// Run an .ssp with this master (the system as bound, a study case, a parameter set or an SSD),
    /// the ground motion from its GroundMotion element (--motion M drives the plant in its place)
    Run(SspRunArgs),
}

#[derive(Args)]
pub struct SspWriteArgs {
    /// Write a benchmark's parameter sets (one per case), its FMUs and its ground motion
    /// (resources/ground_motion.csv): dyke1996
    #[arg(long, value_name = "NAME", conflicts_with_all = benchmark_owns(), conflicts_with = "stop_time")]
    pub benchmark: Option<String>,
    #[command(flatten)]
    pub fmus: FmuArgs,
    /// The GroundMotion element's motion (a record goes into its resources, time scale and PGA
    /// as parameters); --step is its sampleStep
    #[command(flatten)]
    pub motion: MotionArgs,
    /// Stop time of the DefaultExperiment [s] [default: the motion's duration as run (a
    /// built-in excitation's: 60 s on its own time axis); a benchmark's: its motion's]
    #[arg(long)]
    pub stop_time: Option<f64>,
    /// The controller variant packed: delayed (<stem>Delayed.fmu beside it: a one-sample
    /// computation delay, no feedthrough, the same results in every engine; a benchmark's too,
    /// MRDamperController_dyke_1996Delayed.fmu), compensated (the delayed one with
    /// delayCompensation = true in every case) or feedthrough (the FMU as given, SPEC 4 order,
    /// which Jacobi engines cannot follow) [default: delayed]
    #[arg(long, value_enum, value_name = "VARIANT")]
    pub controller_variant: Option<ControllerVariant>,
    /// Old spelling of --controller-variant feedthrough (hidden, one release)
    #[arg(long, hide = true, conflicts_with = "controller_variant")]
    pub feedthrough: bool,
    /// Old spelling of --controller-variant compensated (hidden, one release)
    #[arg(
        long,
        hide = true,
        conflicts_with_all = ["controller_variant", "feedthrough"]
    )]
    pub delay_compensation: bool,
    /// Output file
    #[arg(long, default_value = "target/ssp/IsolatedBuilding.ssp")]
    pub out: PathBuf,
}

#[derive(Args)]
pub struct SspRunArgs {
    /// The .ssp file
    pub ssp: PathBuf,
    /// The study case to run (its parameter set and connections): one, by its letter a-j or its
    /// word (passive-off)
    #[arg(long = "cases", alias = "case", value_name = "CASE", conflicts_with_all = ["set", "ssd"])]
    pub case: Option<String>,
    /// Parameter set inside the archive, e.g. resources/case_c.ssv
    #[arg(long = "parameter-set", alias = "set", conflicts_with = "ssd")]
    pub set: Option<String>,
    /// System structure inside the archive, e.g. IdealActive.ssd
    #[arg(long)]
    pub ssd: Option<String>,
    #[command(flatten)]
    pub motion: MotionArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    /// Output CSV
    #[arg(long, default_value = "out/ssp/result.csv")]
    pub out: PathBuf,
}

pub fn ssp_write(a: SspWriteArgs) -> Result<(), Failure> {
    if let Some(t) = a.stop_time {
        positive("--stop-time", t).map_err(usage)?;
    }
    a.fmus.check(false).map_err(usage)?;
    // Issue 14: the delayed controller by default, so that every engine gives the same answer.
    let variant = match (a.controller_variant, a.feedthrough, a.delay_compensation) {
        (Some(v), ..) => v,
        (None, true, _) => ControllerVariant::Feedthrough,
        (None, _, true) => ControllerVariant::Compensated,
        (None, false, false) => ControllerVariant::Delayed,
    };
    let controller = |fmu: &Path| -> Result<PathBuf, Failure> { variant.fmu(fmu).map_err(usage) };
    let mut opts = match &a.benchmark {
        None => {
            let plant_parameters = a.fmus.check_owned(&crate::cases::ALL_CASES)?;
            a.fmus.stories()?;
            a.motion.check().map_err(usage)?;
            let motion = a.motion.for_archive(a.stop_time);
            motion.check().map_err(usage)?;
            // What the GroundMotion element gives: these samples (the step checked as for a run).
            let m = motion.load_checked(None)?;
            // The whole motion as run, without a floating-point tail (the element's
            // motionDuration).
            let stop_time = a.stop_time.unwrap_or(m.info.duration_as_run());
            crate::ssp::WriteOptions {
                plant_fmu: a.fmus.plant.clone(),
                controller_fmu: controller(&a.fmus.controller)?,
                plant_parameters,
                controller_parameters: a.fmus.controller_parameters()?,
                stop_time,
                motion: Some(crate::motion::fmu_motion(&motion.request(None)?, &repo())?),
                benchmark: None,
            }
        }
        Some(name) => {
            let bench = crate::benchmark::by_name(name).map_err(usage)?;
            let m = bench.motion(&repo())?;
            let fmu_dir = crate::benchmark::default_fmu_dir(&repo());
            crate::ssp::WriteOptions {
                plant_fmu: fmu_dir.join(bench.plant_fmu),
                controller_fmu: controller(&fmu_dir.join(bench.controller_fmu))?,
                stop_time: (m.ag.len().max(1) - 1) as f64 * bench.h,
                benchmark: Some(crate::ssp::BenchmarkSets {
                    benchmark: bench,
                    ag: m.ag,
                    h: bench.h,
                }),
                ..Default::default()
            }
        }
    };
    opts.controller_parameters.extend(variant.parameters());
    crate::ssp::write_ssp(&a.out, &opts)?;
    println!("wrote {}", a.out.display());
    Ok(())
}

/// The motion options `ssp run` takes only with `--motion` (the archive's element carries its
/// own motion otherwise), by clap id.
pub const SSP_RUN_MOTION_OPTIONS: [&str; 6] =
    ["unit", "pga", "duration", "rms", "seed", "time_scale"];

/// `given`: the clap ids of the options given on the command line (not by default).
pub fn ssp_run(a: SspRunArgs, given: &[String]) -> Result<(), Failure> {
    use crate::ssp::Ground;
    a.motion.check().map_err(usage)?;
    let case = match a.case.as_deref() {
        None => None,
        Some(name) => Some(Case::named(name).ok_or_else(|| {
            usage(format!(
                "--cases {name}: not a study case (one of a-j or {}); ssp run runs one",
                crate::cases::study_keys()
            ))
        })?),
    };
    let step_given = given.iter().any(|g| g == "step");
    if a.motion.motion_given.is_some() || step_given {
        a.grid.check(a.motion.step).map_err(usage)?;
    }
    let sel = case
        .map(|c| c.letter().to_string())
        .or(a.set)
        .or(a.ssd)
        .unwrap_or_default();
    let motion = match &a.motion.motion_given {
        Some(_) => {
            let m = a.motion.load_checked(None)?;
            println!("{}", m.info.header());
            Some(m)
        }
        None => {
            if let Some(id) = SSP_RUN_MOTION_OPTIONS
                .iter()
                .find(|id| given.iter().any(|g| g == *id))
            {
                return Err(usage(format!(
                    "--{} is for --motion M, which drives the plant in place of the archive's \
                     GroundMotion element; without it the element gives the motion as bound in the archive",
                    id.replace('_', "-")
                )));
            }
            None
        }
    };
    let ground = match &motion {
        Some(m) => Ground::Samples {
            ag: &m.ag,
            h: a.motion.step,
        },
        None => Ground::Element {
            h: step_given.then_some(a.motion.step),
        },
    };
    let run = crate::ssp::run_archive(&a.ssp, &sel, ground, a.grid.time_grid)?;
    let source = match (&motion, &run.element) {
        (Some(m), None) => m.name.clone(),
        (Some(m), Some(e)) => {
            println!("--motion given: the archive's ground-motion element \"{e}\" is left out");
            m.name.clone()
        }
        (None, e) => {
            let bound: Vec<String> = run
                .element_parameters
                .iter()
                .map(|(n, v)| format!("{n} = {}", value_text(v)))
                .collect();
            let e = e.as_deref().unwrap_or("ground");
            println!(
                "Ground motion: the archive's element \"{e}\" as bound ({}), at the communication step {} s",
                bound.join(", "),
                run.h
            );
            format!("element \"{e}\"")
        }
    };
    let rec = run.record;
    create_parent(&a.out)?;
    crate::report::write_record_csv(&a.out, &rec, 1)?;
    println!(
        "{} rows ({source}) written to {}",
        rec.rows.len(),
        a.out.display()
    );
    Ok(())
}

/// A parameter value as a user writes it.
pub fn value_text(v: &Value) -> String {
    match v {
        Value::Real(x) => x.to_string(),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}
