//! Write and run the SSP 1.0 archive of the coupled system (docs/ssp.md):
//!
//! ```text
//! cargo run --release -p master --example ssp -- write [--out target/ssp/IsolatedBuilding.ssp]
//!     [--plant target/fmu/IsolatedStructure.fmu] [--controller target/fmu/MRDamperController.fmu]
//!     [--param NAME=VALUE]... [--ctrl NAME=VALUE]... [--stop-time 60]
//! cargo run --release -p master --example ssp -- run FILE.ssp [--case d | --set resources/x.ssv | --ssd X.ssd]
//!     [--motion random|kanai-tajimi|el-centro|FILE.csv|FILE.AT2] [--unit m/s2] [--duration 5]
//!     [--step 0.001] [--out result.csv]
//! ```
//!
//! `run` writes one row per communication point: time, ag and the recorded plant and controller
//! variables (`plant.NAME`, `ctrl.NAME`).

use clap::{Parser, Subcommand};
use master::cosim::Value;
use master::motion::{self, MotionRequest};
use master::ssp::{run_ssp, write_ssp, WriteOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(about = "Write or run the SSP archive of the plant and controller FMUs")]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Build the .ssp from the packed FMUs, with a parameter set per study case.
    Write {
        #[arg(long, default_value = "target/ssp/IsolatedBuilding.ssp")]
        out: PathBuf,
        #[arg(long, default_value = "target/fmu/IsolatedStructure.fmu")]
        plant: PathBuf,
        #[arg(long, default_value = "target/fmu/MRDamperController.fmu")]
        controller: PathBuf,
        /// A plant parameter for every case's set, NAME=VALUE (repeatable).
        #[arg(long)]
        param: Vec<String>,
        /// A controller parameter for every case's set, NAME=VALUE (repeatable).
        #[arg(long)]
        ctrl: Vec<String>,
        /// DefaultExperiment stopTime [s].
        #[arg(long, default_value_t = 60.0)]
        stop_time: f64,
    },
    /// Run a .ssp with the Rust master (SPEC 4 order) and write the trajectories as CSV.
    Run {
        ssp: PathBuf,
        /// Study case a-j: its connection variant and resources/case_X.ssv.
        #[arg(long, conflicts_with_all = ["set", "ssd"])]
        case: Option<char>,
        /// A parameter set in the archive, used with SystemStructure.ssd.
        #[arg(long, conflicts_with = "ssd")]
        set: Option<String>,
        /// An SSD of the archive, with its own parameter bindings.
        #[arg(long)]
        ssd: Option<String>,
        #[arg(long, default_value = "random")]
        motion: String,
        #[arg(long, default_value = "m/s2")]
        unit: String,
        #[arg(long)]
        pga: Option<f64>,
        #[arg(long, default_value_t = 5.0)]
        duration: f64,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        #[arg(long, default_value_t = 0.5)]
        rms: f64,
        #[arg(long, default_value_t = 1e-3)]
        step: f64,
        #[arg(long, default_value = "out/ssp/result.csv")]
        out: PathBuf,
    },
}

fn parse_assignments(list: &[String]) -> Result<Vec<(String, Value)>, String> {
    list.iter()
        .map(|s| {
            let (k, v) = s
                .split_once('=')
                .ok_or_else(|| format!("\"{s}\" is not NAME=VALUE"))?;
            let (k, v) = (k.trim().to_string(), v.trim());
            let value = match v {
                "true" => Value::Boolean(true),
                "false" => Value::Boolean(false),
                v if !v.contains(['.', 'e', 'E']) && v.parse::<i32>().is_ok() => {
                    Value::Integer(v.parse().unwrap())
                }
                v => Value::Real(
                    v.parse()
                        .map_err(|_| format!("\"{v}\" (for {k}) is not a number"))?,
                ),
            };
            Ok((k, value))
        })
        .collect()
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn main_() -> Result<(), String> {
    match Cli::parse().cmd {
        Cmd::Write {
            out,
            plant,
            controller,
            param,
            ctrl,
            stop_time,
        } => {
            let opts = WriteOptions {
                plant_fmu: plant,
                controller_fmu: controller,
                plant_parameters: parse_assignments(&param)?,
                controller_parameters: parse_assignments(&ctrl)?,
                stop_time,
            };
            let w = write_ssp(&out, &opts)?;
            println!(
                "wrote {} ({} stories, vMax {}): {}",
                out.display(),
                w.stories,
                w.v_max,
                w.entries.join(", ")
            );
        }
        Cmd::Run {
            ssp,
            case,
            set,
            ssd,
            motion: m,
            unit,
            pga,
            duration,
            seed,
            rms,
            step,
            out,
        } => {
            let selection = case.map(String::from).or(set).or(ssd).unwrap_or_default();
            let req = MotionRequest {
                motion: &m,
                unit: motion::parse_unit(&unit)?,
                pga,
                duration,
                seed,
                rms,
                h: step,
            };
            let mut ag = motion::load(&req, &repo())?.ag;
            let n = ((duration / step) + 1e-9).floor() as usize + 1;
            ag.truncate(n);
            let rec = run_ssp(&ssp, &selection, &ag, step)?;
            if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir)
                    .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
            }
            let io = |e: std::io::Error| format!("writing {}: {e}", out.display());
            let mut w = std::io::BufWriter::new(std::fs::File::create(&out).map_err(io)?);
            writeln!(w, "{}", rec.columns.join(",")).map_err(io)?;
            for r in &rec.rows {
                let line: Vec<String> = r.iter().map(|x| format!("{x:e}")).collect();
                writeln!(w, "{}", line.join(",")).map_err(io)?;
            }
            w.flush().map_err(io)?;
            println!(
                "ran {} ({}): {} rows -> {}",
                ssp.display(),
                if selection.is_empty() {
                    "default"
                } else {
                    &selection
                },
                rec.rows.len(),
                out.display()
            );
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    match main_() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
