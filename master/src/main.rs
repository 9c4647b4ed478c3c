//! `cosim`: the project's co-simulation command line.

use clap::{Parser, Subcommand};
use semiactive::excitation::BandLimitedRandom;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(about = "Co-simulation of the base-isolated building FMUs", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate the plant FMU alone under the built-in band-limited random excitation (0-20 Hz)
    Plant {
        /// The plant FMU
        #[arg(long, default_value = "target/fmu/IsolatedStructure.fmu")]
        fmu: PathBuf,
        /// Duration [s]
        #[arg(long, default_value_t = 60.0)]
        duration: f64,
        /// Communication step [s]
        #[arg(long, default_value_t = 1e-3)]
        step: f64,
        /// RMS of the ground acceleration [m/s2]
        #[arg(long, default_value_t = 0.5)]
        rms: f64,
        /// Seed of the random excitation
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Constant damper voltage [V]
        #[arg(long, default_value_t = 0.0)]
        voltage: f64,
        /// Output CSV
        #[arg(long, default_value = "out/plant_random.csv")]
        out: PathBuf,
    },
}

fn main() -> ExitCode {
    match Cli::parse().command {
        Command::Plant {
            fmu,
            duration,
            step,
            rms,
            seed,
            voltage,
            out,
        } => {
            if !(duration > 0.0 && step > 0.0 && step <= duration) {
                eprintln!("cosim: error: need 0 < --step <= --duration (got step {step}, duration {duration})");
                return ExitCode::from(2);
            }
            let ag = BandLimitedRandom {
                seed,
                rms,
                duration,
                dt: step,
                ..Default::default()
            }
            .samples();
            let run = master::PlantRun {
                fmu: &fmu,
                ag: &ag,
                step,
                voltage,
                parameters: vec![],
            };
            match master::run_plant(&run, &out) {
                Ok(rows) => {
                    println!("plant: {rows} rows ({duration} s at {step} s, random 0-20 Hz, {rms} m/s2 RMS, seed {seed}) written to {}", out.display());
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("cosim: error: {e}");
                    ExitCode::FAILURE
                }
            }
        }
    }
}
