//! `pack`: build the FMU libraries and write the .fmu archives (default: target/fmu/).

use clap::Parser;
use packer::{build_libraries, shipped_fmus, CONTROLLER, PLANT};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(about = "Build the FMU shared libraries and pack them into .fmu archives")]
struct Args {
    /// Output folder for the .fmu files [default: <repo>/target/fmu]
    #[arg(long)]
    out: Option<PathBuf>,
    /// Cargo profile to build the libraries with
    #[arg(long, default_value = "release")]
    profile: String,
    /// Also pack a plant and a controller FMU for this structure file (TOML with name, description, m, k, c)
    #[arg(long, value_name = "FILE")]
    structure: Vec<PathBuf>,
    /// Rewrite the committed copies in modelDescription/ instead of checking them
    #[arg(long)]
    update_descriptions: bool,
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("pack: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: Args) -> Result<(), String> {
    let out = args.out.unwrap_or_else(project_data::fmu_dir);
    let mut specs = shipped_fmus();
    for file in &args.structure {
        let text = std::fs::read_to_string(file)
            .map_err(|e| format!("cannot read {}: {e}", file.display()))?;
        let stem = file
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("structure");
        let err = |e: String| format!("{}: {e}", file.display());
        for model in [&PLANT, &CONTROLLER] {
            specs.push(model.spec(&format!("_{stem}"), Some(&text)).map_err(err)?);
        }
    }
    for spec in specs.iter().take(shipped_fmus().len()) {
        let path = spec.committed_description_path();
        let fresh = spec.model_description();
        if args.update_descriptions {
            std::fs::write(&path, &fresh)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        } else if std::fs::read_to_string(&path).ok().as_deref() != Some(fresh.as_str()) {
            eprintln!("pack: warning: {} is stale; run `cargo run -p packer -- --update-descriptions` and commit it", path.display());
        }
    }
    let lib_dir = build_libraries(&args.profile, &specs)?;
    for spec in &specs {
        let so = lib_dir.join(format!("lib{}.so", spec.model.lib_name()?));
        let path = spec.pack(&so, &out)?;
        println!("packed {}", path.display());
    }
    Ok(())
}
