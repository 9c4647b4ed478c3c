//! `cosim plant`: the plant FMU alone, every output written to CSV.

use crate::cosim::{Fmu, Value};
use fmi::schema::fmi2::Causality;
use std::io::Write;
use std::path::Path;

/// A plant run: ground motion samples at a fixed step, a constant voltage.
pub struct PlantRun<'a> {
    pub fmu: &'a Path,
    pub ag: &'a [f64],
    pub step: f64,
    pub voltage: f64,
    /// (parameter name, value) set before initialization.
    pub parameters: Vec<(String, Value)>,
}

/// Run the plant FMU and write `time, ag, v` and every Real output to `csv`. Returns the number
/// of rows written.
pub fn run_plant(run: &PlantRun, csv: &Path) -> Result<usize, String> {
    let mut plant = Fmu::load("plant", run.fmu)?;
    let result = write_run(&mut plant, run, csv);
    plant.terminate();
    result
}

fn write_run(plant: &mut Fmu, run: &PlantRun, csv: &Path) -> Result<usize, String> {
    let input = [Causality::Input];
    let (ag_vr, v_vr) = (plant.real_vr("ag", &input)?, plant.real_vr("v", &input)?);
    let outputs = plant.real_outputs().to_vec();
    let vrs: Vec<u32> = outputs
        .iter()
        .map(|n| plant.real_vr(n, &[Causality::Output]))
        .collect::<Result<_, _>>()?;
    plant.set_parameters(&run.parameters)?;
    plant.initialize_with_inputs(0.0, &[ag_vr, v_vr], &[run.ag[0], run.voltage])?;

    if let Some(dir) = csv.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let file =
        std::fs::File::create(csv).map_err(|e| format!("cannot create {}: {e}", csv.display()))?;
    let mut w = std::io::BufWriter::new(file);
    let header: Vec<&str> = ["time", "ag", "v"]
        .into_iter()
        .chain(outputs.iter().map(String::as_str))
        .collect();
    let io = |e: std::io::Error| format!("writing {}: {e}", csv.display());
    writeln!(w, "{}", header.join(",")).map_err(io)?;
    let mut values = vec![0.0; vrs.len()];
    let mut write_row = |t: f64, ag: f64, values: &[f64]| -> Result<(), String> {
        write!(w, "{t},{ag},{}", run.voltage).map_err(io)?;
        for v in values {
            write!(w, ",{v}").map_err(io)?;
        }
        writeln!(w).map_err(io)
    };
    plant.get_reals(&vrs, &mut values, 0.0)?;
    write_row(0.0, run.ag[0], &values)?;
    for k in 0..run.ag.len() - 1 {
        let t = k as f64 * run.step;
        plant.set_reals(&[ag_vr], &[run.ag[k]], t)?;
        plant.do_step(t, run.step)?;
        let t_next = (k + 1) as f64 * run.step;
        plant.get_reals(&vrs, &mut values, t_next)?;
        // The row at t_(k+1) shows the outputs there and the input held over the step before.
        write_row(t_next, run.ag[k], &values)?;
    }
    w.flush().map_err(io)?;
    Ok(run.ag.len())
}
