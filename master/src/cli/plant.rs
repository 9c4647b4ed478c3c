//! `cosim plant`: the plant FMU alone at a constant voltage ([`crate::plant`]).

use super::common::*;
use super::{usage, Failure};
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct PlantArgs {
    /// Plant FMU
    #[arg(
        long = "plant",
        alias = "fmu",
        default_value = "target/fmu/IsolatedStructure.fmu"
    )]
    pub fmu: PathBuf,
    #[command(flatten)]
    pub motion: MotionArgs,
    /// Plant parameter NAME=VALUE (repeatable), e.g. --plant-parameter Fc=8
    #[arg(long = "plant-parameter", alias = "param", value_name = "NAME=VALUE")]
    pub param: Vec<String>,
    /// Parameter set file (.ssv, e.g. bouc_wen.ssv from `cosim fit`), repeatable, applied before
    /// --plant-parameter: every NAME (or plant.NAME) must be the plant's
    #[arg(long = "parameter-file", alias = "params", value_name = "FILE")]
    pub params: Vec<PathBuf>,
    /// Constant damper voltage [V]
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub voltage: f64,
    /// Output CSV
    #[arg(long, default_value = "out/plant_random.csv")]
    pub out: PathBuf,
}

pub fn plant(a: PlantArgs) -> Result<(), Failure> {
    a.motion.check().map_err(usage)?;
    if !(a.voltage.is_finite() && a.voltage >= 0.0) {
        return Err(usage(format!(
            "--voltage {}: must be a finite number >= 0 (the damper clips to [0, vMax])",
            a.voltage
        )));
    }
    let assigned = parse_assignments(&a.param).map_err(usage)?;
    // Names, types and ranges from the model description (a missing FMU is the run's failure).
    if a.fmu.is_file() {
        crate::params::check_assignments("plant", "--plant-parameter", &a.fmu, &assigned)
            .map_err(usage)?;
    }
    // Reading a file is a run's step (its errors exit with 1), as in the other commands.
    let mut parameters = crate::params::route_parameter_files(&a.params, &a.fmu, None)?.0;
    parameters.extend(assigned);
    let m = a.motion.load_checked(None)?;
    println!("{}", m.info.header());
    let run = crate::plant::PlantRun {
        fmu: &a.fmu,
        ag: &m.ag,
        step: a.motion.step,
        voltage: a.voltage,
        parameters,
    };
    let rows = crate::plant::run_plant(&run, &a.out)?;
    let (motion, step) = (a.motion.motion(), a.motion.step);
    let what = if motion == "random" && a.motion.pga.is_none() && a.motion.time_scale == 1.0 {
        let rms = a.motion.rms.unwrap_or(0.5);
        let seed = a.motion.seed.unwrap_or(1);
        let duration = a.motion.duration();
        format!("{duration} s at {step} s, random 0-20 Hz, {rms} m/s2 RMS, seed {seed}")
    } else {
        format!("{}, at {step} s", m.name)
    };
    println!("plant: {rows} rows ({what}) written to {}", a.out.display());
    Ok(())
}
