//! A small FMI 2.0 Co-Simulation importer over the `fmi` crate, built for the host it runs on: on
//! Windows (and under Wine) it loads `binaries/win64/<id>.dll` from the extracted FMU, on Linux
//! `binaries/linux64/<id>.so`. It runs the plant alone and the closed loop (plant + controller,
//! SPEC section 4 order) with a given ground acceleration and records every Real output, so that
//! the same runs of two platforms' binaries can be compared (`tests/wine.rs`).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::schema::fmi2::{Causality, ScalarVariableElement};
use fmi::traits::FmiImport;
use std::path::Path;

/// The communication step of both runs \[s\] (the experiment's 1 kHz).
pub const STEP: f64 = 1e-3;

/// The controller's `feedback` parameter in the closed loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feedback {
    /// The controller's default: the plant's `x[i]`, `xd[i]`.
    FullState,
    /// The Kalman estimate from `a[i]` and `x[1]` (exercises the estimator's design and its
    /// matrix exponential).
    Kalman,
}

impl Feedback {
    /// The value of the controller's `feedback` enumeration.
    fn index(self) -> i32 {
        match self {
            Feedback::FullState => 0,
            Feedback::Kalman => 1,
        }
    }
}

/// A recorded run: one row per communication point, `columns` names each value.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Run {
    /// CSV with a header row; `{:e}` prints the shortest digits that read back to the same f64.
    pub fn to_csv(&self) -> String {
        let mut s = self.columns.join(",");
        s.push('\n');
        for row in &self.rows {
            let cells: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
            s.push_str(&cells.join(","));
            s.push('\n');
        }
        s
    }

    pub fn from_csv(text: &str) -> Result<Run, String> {
        let mut lines = text.lines();
        let header = lines.next().ok_or("empty CSV")?;
        let columns: Vec<String> = header.split(',').map(str::to_string).collect();
        let rows = lines
            .enumerate()
            .map(|(i, line)| {
                let row = line
                    .split(',')
                    .map(|c| c.parse::<f64>())
                    .collect::<Result<Vec<f64>, _>>()
                    .map_err(|e| format!("CSV row {}: {e}", i + 1))?;
                if row.len() == columns.len() {
                    Ok(row)
                } else {
                    Err(format!(
                        "CSV row {}: {} values for {} columns",
                        i + 1,
                        row.len(),
                        columns.len()
                    ))
                }
            })
            .collect::<Result<_, String>>()?;
        Ok(Run { columns, rows })
    }

    /// The values of column `name`.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[j]).collect())
    }
}

/// One instantiated FMU with its variables' value references.
struct Fmu {
    name: String,
    _import: Fmi2Import,
    inst: InstanceCS,
    vars: Vec<(String, u32)>,
    real_outputs: Vec<(String, u32)>,
}

impl Fmu {
    fn load(name: &str, path: &Path) -> Result<Fmu, String> {
        let import: Fmi2Import = fmi::import::from_path(path)
            .map_err(|e| format!("{name}: cannot load {}: {e}", path.display()))?;
        let variables = &import.model_description().model_variables.variables;
        let vars = variables
            .iter()
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        let real_outputs = variables
            .iter()
            .filter(|v| {
                v.causality == Causality::Output
                    && matches!(v.elem, ScalarVariableElement::Real { .. })
            })
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        let inst = import
            .instantiate_cs(name, false, false)
            .map_err(|e| format!("{name}: fmi2Instantiate failed: {e}"))?;
        Ok(Fmu {
            name: name.to_string(),
            _import: import,
            inst,
            vars,
            real_outputs,
        })
    }

    fn vr(&self, var: &str) -> Result<u32, String> {
        self.vars
            .iter()
            .find(|(n, _)| n == var)
            .map(|(_, vr)| *vr)
            .ok_or_else(|| format!("{} has no variable {var}", self.name))
    }

    /// N: how many of x[1], x[2], ... the FMU has.
    fn stories(&self) -> usize {
        (1..)
            .take_while(|i| self.vr(&format!("x[{i}]")).is_ok())
            .count()
    }

    fn fail(&self, what: &str, e: impl std::fmt::Display) -> String {
        format!("{}: {what} failed: {e}", self.name)
    }

    fn initialize(&mut self) -> Result<(), String> {
        self.inst
            .setup_experiment(None, 0.0, None)
            .map_err(|e| self.fail("fmi2SetupExperiment", e))?;
        Common::enter_initialization_mode(&mut self.inst)
            .map_err(|e| self.fail("fmi2EnterInitializationMode", e))?;
        Common::exit_initialization_mode(&mut self.inst)
            .map_err(|e| self.fail("fmi2ExitInitializationMode", e))
            .map(|_| ())
    }

    fn set_integer(&mut self, var: &str, value: i32) -> Result<(), String> {
        let vr = self.vr(var)?;
        self.inst
            .set_integer(&[vr], &[value])
            .map_err(|e| self.fail(&format!("fmi2SetInteger({var})"), e))
            .map(|_| ())
    }

    fn set(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        self.inst
            .set_real(vrs, values)
            .map_err(|e| self.fail("fmi2SetReal", e))
            .map(|_| ())
    }

    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        self.inst
            .get_real(vrs, out)
            .map_err(|e| self.fail("fmi2GetReal", e))
            .map(|_| ())
    }

    fn step(&mut self, t: f64) -> Result<(), String> {
        self.inst
            .do_step(t, STEP, true)
            .map_err(|e| self.fail(&format!("fmi2DoStep at t = {t}"), e))
            .map(|_| ())
    }

    fn output_names(&self, prefix: &str) -> impl Iterator<Item = String> + '_ {
        let prefix = prefix.to_string();
        self.real_outputs
            .iter()
            .map(move |(n, _)| format!("{prefix}{n}"))
    }

    fn output_vrs(&self) -> Vec<u32> {
        self.real_outputs.iter().map(|(_, vr)| *vr).collect()
    }
}

/// The plant FMU alone with its default parameters and inputs, driven by `ag` (one value per
/// communication point, held over each step): row k holds t_(k+1), ag(t_k) and every Real output
/// after the step.
pub fn plant_alone(plant_fmu: &Path, ag: &[f64]) -> Result<Run, String> {
    let mut plant = Fmu::load("plant", plant_fmu)?;
    let ag_vr = plant.vr("ag")?;
    let outs = plant.output_vrs();
    let mut columns = vec!["t".to_string(), "ag".to_string()];
    columns.extend(plant.output_names(""));
    plant.initialize()?;
    let mut rows = Vec::with_capacity(ag.len());
    let mut values = vec![0.0; outs.len()];
    for (k, &a) in ag.iter().enumerate() {
        let t = k as f64 * STEP;
        plant.set(&[ag_vr], &[a])?;
        plant.step(t)?;
        plant.get(&outs, &mut values)?;
        let mut row = vec![t + STEP, a];
        row.extend_from_slice(&values);
        rows.push(row);
    }
    Common::terminate(&mut plant.inst).map_err(|e| plant.fail("fmi2Terminate", e))?;
    Ok(Run { columns, rows })
}

/// The closed loop with both FMUs' defaults but the controller's `feedback`, in the order of SPEC
/// section 4: at t_k set ag on the plant, set the controller's `x[i]`, `xd[i]`, `a[i]`, f_meas
/// from the plant's outputs, set the plant's v from the controller's, record (t_k, ag, every Real
/// output of both), then doStep the plant and the controller.
pub fn closed_loop(
    plant_fmu: &Path,
    controller_fmu: &Path,
    ag: &[f64],
    feedback: Feedback,
) -> Result<Run, String> {
    let mut plant = Fmu::load("plant", plant_fmu)?;
    let mut ctrl = Fmu::load("controller", controller_fmu)?;
    ctrl.set_integer("feedback", feedback.index())?;
    let n = plant.stories();
    if ctrl.stories() != n {
        return Err(format!(
            "the plant has {n} stories, the controller {}",
            ctrl.stories()
        ));
    }
    let mut from_plant = Vec::new();
    let mut to_ctrl = Vec::new();
    for i in 1..=n {
        for s in ["x", "xd", "a"] {
            from_plant.push(plant.vr(&format!("{s}[{i}]"))?);
            to_ctrl.push(ctrl.vr(&format!("{s}[{i}]"))?);
        }
    }
    from_plant.push(plant.vr("f")?);
    to_ctrl.push(ctrl.vr("f_meas")?);
    let (ag_vr, v_plant, v_ctrl) = (plant.vr("ag")?, plant.vr("v")?, ctrl.vr("v")?);
    let (plant_outs, ctrl_outs) = (plant.output_vrs(), ctrl.output_vrs());
    let mut columns = vec!["t".to_string(), "ag".to_string()];
    columns.extend(plant.output_names("plant."));
    columns.extend(ctrl.output_names("controller."));

    plant.initialize()?;
    ctrl.initialize()?;
    let mut measured = vec![0.0; from_plant.len()];
    let mut v = [0.0];
    let mut plant_values = vec![0.0; plant_outs.len()];
    let mut ctrl_values = vec![0.0; ctrl_outs.len()];
    let mut rows = Vec::with_capacity(ag.len());
    for (k, &a) in ag.iter().enumerate() {
        let t = k as f64 * STEP;
        plant.set(&[ag_vr], &[a])?;
        plant.get(&from_plant, &mut measured)?;
        ctrl.set(&to_ctrl, &measured)?;
        ctrl.get(&[v_ctrl], &mut v)?;
        plant.set(&[v_plant], &v)?;
        plant.get(&plant_outs, &mut plant_values)?;
        ctrl.get(&ctrl_outs, &mut ctrl_values)?;
        let mut row = vec![t, a];
        row.extend_from_slice(&plant_values);
        row.extend_from_slice(&ctrl_values);
        rows.push(row);
        plant.step(t)?;
        ctrl.step(t)?;
    }
    Common::terminate(&mut plant.inst).map_err(|e| plant.fail("fmi2Terminate", e))?;
    Common::terminate(&mut ctrl.inst).map_err(|e| ctrl.fail("fmi2Terminate", e))?;
    Ok(Run { columns, rows })
}

/// Ground acceleration samples, one per line (as `{:e}`, read back exactly).
pub fn read_samples(text: &str) -> Result<Vec<f64>, String> {
    text.lines()
        .enumerate()
        .map(|(i, l)| {
            l.trim()
                .parse::<f64>()
                .map_err(|e| format!("line {}: {e}", i + 1))
        })
        .collect()
}
