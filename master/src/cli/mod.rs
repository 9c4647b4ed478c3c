//! The `cosim` command line as a library: the clap definitions of every command ([`Cli`]) and
//! every check of their arguments, one file per command, each turning its arguments into the
//! library's request and calling the library with it. The binary (`src/main.rs`) only calls
//! [`main`]; the refusals (exit status 2) are tested in-process through [`run_args`]
//! (`tests/refusals.rs`); docs/cli.md has the words.
//!
//! | command | file | the request | the library call |
//! |---|---|---|---|
//! | `plant` | [`plant`] | [`crate::plant::PlantRun`] | [`crate::plant::run_plant`] |
//! | `study` | [`study`] | [`crate::study::StudyRequest`], or a [`crate::benchmark::Benchmark`] | [`crate::study::run`], [`crate::benchmark::write_benchmark`] |
//! | `run` | [`run`] | [`crate::run::RunOptions`] and the motion | [`crate::run::run`] |
//! | `sweep` | [`sweep`] | a `StudyConfig`, the motions, the [`crate::sweep::Axis`] list | [`crate::sweep::write_sweep`] |
//! | `ssp write`, `ssp run` | [`ssp`] | [`crate::ssp::WriteOptions`]; the archive, a selection and a [`crate::ssp::Ground`] | [`crate::ssp::write_ssp`], [`crate::ssp::run_archive`] |
//! | `tune` | [`tune`] | [`crate::tune::TuneGrid`] or [`crate::tune::BenchmarkGrid`] | [`crate::tune::tune`], [`crate::tune::tune_benchmark`] |
//! | `fit` | [`fit`] | [`crate::fit::FitRequest`] | [`crate::fit::fit`] |
//! | `ground-motion` | [`ground_motion`] | a [`crate::motion::MotionRequest`] | [`crate::ground_fmu::write_ground_motion_fmu`] |
//! | `evaluate` | [`evaluate`] | [`crate::evaluate::EvaluateRequest`] | [`crate::evaluate::evaluate`] |
//!
//! [`common`] holds what several commands share: the motion, time-grid and FMU options and the
//! checks of numbers, lists, assignments and thread counts.

// The doc comments here are clap's help text, printed verbatim: escaping `[s]` or `<stem>` for
// rustdoc would put the backslashes into `cosim --help`.
#![allow(rustdoc::broken_intra_doc_links, rustdoc::invalid_html_tags)]

pub mod common;
pub mod evaluate;
pub mod fit;
pub mod ground_motion;
pub mod plant;
pub mod run;
pub mod ssp;
pub mod study;
pub mod sweep;
pub mod tune;

use clap::{Parser, Subcommand};
use evaluate::EvaluateArgs;
use fit::FitArgs;
use ground_motion::GroundMotionArgs;
use plant::PlantArgs;
use run::RunArgs;
use ssp::SspCmd;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use study::StudyArgs;
use sweep::SweepArgs;
use tune::TuneArgs;

#[derive(Parser)]
#[command(
    about = "Co-simulation of the base-isolated building and MR damper controller FMUs",
    version
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Simulate the plant FMU alone under a ground motion (default: the built-in band-limited
    /// random excitation, 0-20 Hz) at a constant voltage
    Plant(PlantArgs),
    /// Run the cases (a)-(j) of the study on one ground motion: table, CSV, JSON, trajectories
    Study(StudyArgs),
    /// One closed-loop run of a plant and a controller FMU with chosen connections and recorded
    /// variables: CSV (header row) and a JSON summary
    Run(RunArgs),
    /// Run the study over many ground motions (seeds, PGA scaling) and parameter sets, in parallel
    /// on all cores: one CSV row per (motion, parameter set, case)
    Sweep(SweepArgs),
    /// SSP 1.0 system file of the coupled FMUs: write one, or run one with this master
    Ssp {
        #[command(subcommand)]
        cmd: SspCmd,
    },
    /// Tuning study of the controller defaults: case (d) over a grid of rho, m0 and gammaFactor,
    /// against (b), (c) and (e), on the random excitation and El Centro
    Tune(TuneArgs),
    /// Characterize a damper from measured records (CSV: time, displacement, velocity, voltage,
    /// force; one or several tests of the same damper): fit Spencer's Bouc-Wen (linear and
    /// saturating voltage dependence) and the modified LuGre model to all of them on the first
    /// part of each, judge them on the rest (and, with several records, on each record left out
    /// of the fit), say what the records span, write parameter sets (.ssv) for --parameter-file,
    /// report.json and fit.png
    Fit(FitArgs),
    /// Write a GroundMotion FMU that gives one motion by itself, for Modelica, Simulink or any
    /// FMI tool: the record in its resources, its parameters' start values set
    GroundMotion(GroundMotionArgs),
    /// Every case on every record of a suite (the FEMA P695 sets, named records, a folder), with
    /// the nominal damper and optionally drawn ones: per_record.csv, the benchmark problems'
    /// criteria over the suite (criteria.csv / .json, box plots); resumable
    Evaluate(EvaluateArgs),
}

/// Why a command failed: a usage error (exit status 2, found before any FMU is loaded) or a
/// failure of the run (exit status 1: a missing file, an FMU's refusal, a failed step).
pub enum Failure {
    Usage(String),
    Run(String),
}

impl From<String> for Failure {
    fn from(e: String) -> Failure {
        Failure::Run(e)
    }
}

/// A usage error.
pub fn usage(e: String) -> Failure {
    Failure::Usage(e)
}

pub(crate) fn repo() -> PathBuf {
    project_data::repo_root()
}

pub(crate) fn create_parent(file: &Path) -> Result<(), String> {
    match file.parent() {
        Some(dir) => std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display())),
        None => Ok(()),
    }
}

/// The clap ids of the options given on the command line of the subcommand at `path` of
/// `matches` (not those set by default), for the commands whose defaults mean something else.
pub(crate) fn given_options(matches: &clap::ArgMatches, path: &[&str]) -> Vec<String> {
    let mut m = matches;
    for name in path {
        match m.subcommand_matches(name) {
            Some(sub) => m = sub,
            None => return vec![],
        }
    }
    m.ids()
        .filter(|id| m.value_source(id.as_str()) == Some(clap::parser::ValueSource::CommandLine))
        .map(|id| id.as_str().to_string())
        .collect()
}

/// Run the command of parsed arguments (`matches`: clap's, for the options whose default means
/// something else when given).
pub fn execute(matches: &clap::ArgMatches) -> Result<(), Failure> {
    let cli = <Cli as clap::FromArgMatches>::from_arg_matches(matches)
        .map_err(|e| Failure::Usage(e.to_string()))?;
    match cli.command {
        Command::Plant(a) => plant::plant(a),
        Command::Study(a) => study::study(a),
        Command::Run(a) => run::run(a),
        Command::Sweep(a) => sweep::sweep(a),
        Command::Ssp {
            cmd: SspCmd::Write(a),
        } => ssp::ssp_write(a),
        Command::Ssp {
            cmd: SspCmd::Run(a),
        } => ssp::ssp_run(a, &given_options(matches, &["ssp", "run"])),
        Command::Tune(a) => tune::tune(a),
        Command::Fit(a) => fit::fit(a),
        Command::GroundMotion(a) => ground_motion::ground_motion(a),
        Command::Evaluate(a) => evaluate::evaluate(a),
    }
}

/// Parse `args` (the program name first) and run the command; a clap refusal is a usage error
/// with clap's message (so is `--help`, with the help as the message: this is for tests, the
/// binary goes through [`main`]).
pub fn run_args<I, T>(args: I) -> Result<(), Failure>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let matches = <Cli as clap::CommandFactory>::command()
        .try_get_matches_from(args)
        .map_err(|e| Failure::Usage(e.to_string()))?;
    execute(&matches)
}

/// The `cosim` binary: parse the process's arguments (clap prints help, version and its own
/// refusals), run, and print a failure; exit status 0, 1 (the run failed) or 2 (a usage error).
pub fn main() -> ExitCode {
    let matches = <Cli as clap::CommandFactory>::command().get_matches();
    let result = execute(&matches);
    crate::cosim::release_imports();
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Usage(e)) => {
            eprintln!("cosim: error: {e}");
            ExitCode::from(2)
        }
        Err(Failure::Run(e)) => {
            eprintln!("cosim: error: {e}");
            ExitCode::FAILURE
        }
    }
}
