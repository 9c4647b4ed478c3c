//! The FMU `IsolatedStructure` (SPEC section 3): the N-story base-isolated shear building with
//! an MR damper, as an FMI 2.0 Co-Simulation slave.
//!
//! This crate only joins [`semiactive::plant`] to [`fmi2_export`] through one variable table
//! ([`variables::describe`]): the table generates modelDescription.xml and gives the value
//! references the model reads and writes.

pub mod docs;
pub mod variables;

use fmi2_export::{Logger, Model, ModelInfo, StepOutcome};
use semiactive::plant::{IsolatedPlant, PlantConfig, PlantInputs, PlantOutputs};
use semiactive::structure::{ShearBuilding, StructureFile};
use std::path::Path;
use variables::Layout;

pub const MODEL_IDENTIFIER: &str = "IsolatedStructure";
/// The structure description inside the FMU's resources folder.
pub const STRUCTURE_RESOURCE: &str = "structure.toml";

#[derive(Clone)]
pub struct IsolatedStructure {
    layout: Layout,
    /// Set up at fmi2ExitInitializationMode.
    running: Option<Running>,
}

#[derive(Clone)]
struct Running {
    plant: IsolatedPlant,
    outputs: PlantOutputs,
    scratch: Vec<f64>,
}

impl IsolatedStructure {
    /// Description and model for a structure (used by the packaging tool and at instantiation).
    pub fn for_structure(structure: &StructureFile) -> (ModelInfo, Self) {
        let (info, layout) = variables::describe(structure);
        (
            info,
            IsolatedStructure {
                layout,
                running: None,
            },
        )
    }

    fn config(&self, v: &[f64]) -> Result<PlantConfig, String> {
        let l = &self.layout;
        let get = |vr: u32| v[vr as usize];
        let building = ShearBuilding::new(
            l.m.indices().map(|i| v[i]).collect(),
            l.k.indices().map(|i| v[i]).collect(),
            l.c.indices().map(|i| v[i]).collect(),
        )
        .map_err(|e| e.to_string())?;
        let damper = l.damper.damper(
            v,
            get(l.damper_model) as i64,
            "[0, 2] (0 none, 1 LuGre, 2 Bouc-Wen)",
        )?;
        let config = PlantConfig {
            building,
            damper,
            isolation_locked: get(l.isolation_locked) != 0.0,
            v_max: get(l.damper.v_max),
            rel_tol: get(l.damper.rel_tol),
            abs_tol: get(l.damper.abs_tol),
        };
        config.validate().map_err(|e| e.to_string())?;
        Ok(config)
    }

    fn inputs(&self, v: &[f64]) -> PlantInputs {
        let l = &self.layout;
        PlantInputs {
            ag: v[l.ag as usize],
            v: v[l.v as usize],
            f_act: v[l.f_act as usize],
        }
    }

    fn write_outputs(&mut self, values: &mut [f64]) {
        let inputs = self.inputs(values);
        let l = &self.layout;
        let Some(r) = self.running.as_mut() else {
            return;
        };
        r.plant.outputs(&inputs, &mut r.outputs, &mut r.scratch);
        let o = &r.outputs;
        for i in 0..o.x.len() {
            values[l.x.index(i)] = o.x[i];
            values[l.xd.index(i)] = o.xd[i];
            values[l.a.index(i)] = o.a[i];
            values[l.drift.index(i)] = o.drift[i];
        }
        values[l.f as usize] = o.f;
        values[l.z as usize] = o.z;
        values[l.base_shear as usize] = o.base_shear;
    }
}

impl Model for IsolatedStructure {
    fn describe(resources: Option<&Path>) -> Result<(ModelInfo, Self), String> {
        let structure = crate::structure_from_resources(resources, STRUCTURE_RESOURCE)?;
        Ok(Self::for_structure(&structure))
    }

    fn initialize(
        &mut self,
        values: &mut [f64],
        _start_time: f64,
        log: &Logger,
    ) -> Result<(), String> {
        let config = self.config(values)?;
        let n = config.building.stories();
        let plant = IsolatedPlant::new(config).map_err(|e| e.to_string())?;
        log.event(&format!(
            "IsolatedStructure: {n} stories, damper {:?}, isolation {}, modal frequencies {:?} Hz",
            plant.config.damper,
            if plant.config.isolation_locked {
                "locked"
            } else {
                "free"
            },
            plant
                .config
                .building
                .modal_frequencies_hz()
                .iter()
                .map(|f| (f * 1000.0).round() / 1000.0)
                .collect::<Vec<_>>()
        ));
        let dim = plant.dim();
        self.running = Some(Running {
            plant,
            outputs: PlantOutputs::zeros(n),
            scratch: vec![0.0; dim],
        });
        self.write_outputs(values);
        Ok(())
    }

    fn do_step(&mut self, values: &mut [f64], _t: f64, h: f64, _log: &Logger) -> StepOutcome {
        let inputs = self.inputs(values);
        let Some(r) = self.running.as_mut() else {
            return StepOutcome::Discard("the plant is not initialized".into());
        };
        if let Err(e) = r.plant.step(&inputs, h) {
            return StepOutcome::Discard(format!(
                "{e} (inputs ag = {:?}, v = {:?}, f_act = {:?})",
                inputs.ag, inputs.v, inputs.f_act
            ));
        }
        self.write_outputs(values);
        StepOutcome::Done
    }

    fn save_state(&self, out: &mut Vec<f64>) {
        match &self.running {
            None => out.push(0.0),
            Some(r) => {
                out.push(1.0);
                out.push(r.plant.integrator_step());
                out.extend_from_slice(r.plant.state());
            }
        }
    }

    fn restore_state(&mut self, values: &[f64], data: &[f64]) -> Result<(), String> {
        match data.first().copied() {
            Some(0.0) if data.len() == 1 => {
                self.running = None;
                Ok(())
            }
            Some(1.0) if data.len() >= 2 => {
                // Rebuild the plant from the saved parameters unless this one already matches.
                let config = self.config(values)?;
                if self
                    .running
                    .as_ref()
                    .is_none_or(|r| r.plant.config != config)
                {
                    let n = config.building.stories();
                    let plant = IsolatedPlant::new(config).map_err(|e| e.to_string())?;
                    let dim = plant.dim();
                    self.running = Some(Running {
                        plant,
                        outputs: PlantOutputs::zeros(n),
                        scratch: vec![0.0; dim],
                    });
                }
                let r = self.running.as_mut().expect("set above");
                if data.len() != 2 + r.plant.dim() {
                    return Err(format!(
                        "the FMU state's plant part has {} values, this plant needs {}",
                        data.len(),
                        2 + r.plant.dim()
                    ));
                }
                r.plant.set_state(&data[2..])?;
                r.plant.set_integrator_step(data[1]);
                Ok(())
            }
            _ => Err(format!(
                "the FMU state's plant part ({} values) is not one this FMU wrote",
                data.len()
            )),
        }
    }
}
