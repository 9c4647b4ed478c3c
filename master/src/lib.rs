//! The co-simulation master (grows with the study issue): [`cosim`] runs a plant and a controller
//! FMU in closed loop; [`run_plant`] drives the plant alone and writes every output to CSV.

pub mod archive;
pub mod cosim;
pub mod fmulog;
pub mod motion;
pub mod plots;
pub mod report;
pub mod ssp;
pub mod study;
pub mod sweep;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use std::io::Write;
use std::path::Path;

/// A plant run: ground motion samples at a fixed step, a constant voltage.
pub struct PlantRun<'a> {
    pub fmu: &'a Path,
    pub ag: &'a [f64],
    pub step: f64,
    pub voltage: f64,
    /// (parameter name, value) set before initialization.
    pub parameters: Vec<(String, f64)>,
}

/// Run the plant FMU and write `time, ag, v` and every output to `csv`. Returns the number of
/// rows written.
pub fn run_plant(run: &PlantRun, csv: &Path) -> Result<usize, String> {
    let import: Fmi2Import = fmi::import::from_path(run.fmu)
        .map_err(|e| format!("cannot load {}: {e}", run.fmu.display()))?;
    let md = import.model_description();
    let vars = &md.model_variables.variables;
    let find = |name: &str| {
        vars.iter()
            .find(|v| v.name == name)
            .map(|v| v.value_reference)
            .ok_or_else(|| format!("{} has no variable \"{name}\"", run.fmu.display()))
    };
    let outputs: Vec<(String, u32)> = vars
        .iter()
        .filter(|v| v.causality == fmi::schema::fmi2::Causality::Output)
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    let (ag_vr, v_vr) = (find("ag")?, find("v")?);
    let mut inst = import
        .instantiate_cs("plant", false, false)
        .map_err(|e| format!("fmi2Instantiate failed: {e}"))?;
    let fail = |what: &str, e: fmi::fmi2::Fmi2Error| format!("{what} failed: {e}");
    for (name, value) in &run.parameters {
        let vr = find(name)?;
        inst.set_real(&[vr], &[*value])
            .map_err(|e| fail(&format!("setting {name} = {value}"), e))?;
    }
    inst.setup_experiment(None, 0.0, None)
        .map_err(|e| fail("fmi2SetupExperiment", e))?;
    Common::enter_initialization_mode(&mut inst)
        .map_err(|e| fail("fmi2EnterInitializationMode", e))?;
    inst.set_real(&[ag_vr, v_vr], &[run.ag[0], run.voltage])
        .map_err(|e| fail("setting the inputs", e))?;
    Common::exit_initialization_mode(&mut inst)
        .map_err(|e| fail("fmi2ExitInitializationMode", e))?;

    if let Some(dir) = csv.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let file =
        std::fs::File::create(csv).map_err(|e| format!("cannot create {}: {e}", csv.display()))?;
    let mut w = std::io::BufWriter::new(file);
    let header: Vec<&str> = ["time", "ag", "v"]
        .into_iter()
        .chain(outputs.iter().map(|o| o.0.as_str()))
        .collect();
    let io = |e: std::io::Error| format!("writing {}: {e}", csv.display());
    writeln!(w, "{}", header.join(",")).map_err(io)?;
    let vrs: Vec<u32> = outputs.iter().map(|o| o.1).collect();
    let mut values = vec![0.0; vrs.len()];
    let write_row = |w: &mut std::io::BufWriter<std::fs::File>,
                     t: f64,
                     ag: f64,
                     values: &[f64]|
     -> Result<(), String> {
        write!(w, "{t},{ag},{}", run.voltage).map_err(io)?;
        for v in values {
            write!(w, ",{v}").map_err(io)?;
        }
        writeln!(w).map_err(io)
    };
    inst.get_real(&vrs, &mut values)
        .map_err(|e| fail("fmi2GetReal", e))?;
    write_row(&mut w, 0.0, run.ag[0], &values)?;
    for k in 0..run.ag.len() - 1 {
        let t = k as f64 * run.step;
        inst.set_real(&[ag_vr], &[run.ag[k]])
            .map_err(|e| fail("setting ag", e))?;
        inst.do_step(t, run.step, true)
            .map_err(|e| fail(&format!("fmi2DoStep at t = {t}"), e))?;
        inst.get_real(&vrs, &mut values)
            .map_err(|e| fail("fmi2GetReal", e))?;
        // The row at t_(k+1) shows the outputs there and the input held over the step before.
        write_row(&mut w, (k + 1) as f64 * run.step, run.ag[k], &values)?;
    }
    w.flush().map_err(io)?;
    Common::terminate(&mut inst).map_err(|e| fail("fmi2Terminate", e))?;
    Ok(run.ag.len())
}
