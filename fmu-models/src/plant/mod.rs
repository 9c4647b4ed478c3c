//! The FMU `IsolatedStructure` (SPEC section 3): the N-story base-isolated shear building with
//! an MR damper, as an FMI 2.0 Co-Simulation slave.
//!
//! This module only joins [`semiactive::plant`] to [`fmi2_export`] through one variable table
//! ([`variables::describe`]): the table generates modelDescription.xml and gives the value
//! references the model reads and writes.

pub mod docs;
pub mod variables;

use fmi2_export::{Model, ModelInfo, Start, Step, StepOutcome, Values};
use semiactive::plant::{IsolatedPlant, PlantConfig, PlantInputs, PlantOutputs};
use semiactive::structure::{ShearBuilding, StructureFile};
use std::path::Path;
use variables::Layout;

pub const MODEL_IDENTIFIER: &str = "IsolatedStructure";
pub use crate::STRUCTURE_RESOURCE;

#[derive(Clone)]
pub struct IsolatedStructureFmu {
    layout: Layout,
}

/// The plant once initialized.
#[derive(Clone)]
pub struct Running {
    plant: IsolatedPlant,
    outputs: PlantOutputs,
    scratch: Vec<f64>,
}

impl Running {
    fn new(config: PlantConfig) -> Result<Running, String> {
        let n = config.building.stories();
        let plant = IsolatedPlant::new(config).map_err(|e| e.to_string())?;
        Ok(Running {
            outputs: PlantOutputs::zeros(n),
            scratch: vec![0.0; plant.dim()],
            plant,
        })
    }
}

impl IsolatedStructureFmu {
    /// Description and model for a structure (used by the packaging tool and at instantiation).
    pub fn new(structure: &StructureFile) -> (ModelInfo, Self) {
        let (info, layout) = variables::describe(structure);
        (info, IsolatedStructureFmu { layout })
    }

    fn config(&self, v: &Values) -> Result<PlantConfig, String> {
        let l = &self.layout;
        let building = ShearBuilding::new(v[l.m].to_vec(), v[l.k].to_vec(), v[l.c].to_vec())
            .map_err(|e| e.to_string())?;
        let model = l.damper_model.read(v)?;
        let config = PlantConfig {
            building,
            damper: l.damper.damper(v, model),
            isolation_locked: v[l.isolation_locked] != 0.0,
            v_max: v[l.damper.v_max],
            rel_tol: v[l.damper.rel_tol],
            abs_tol: v[l.damper.abs_tol],
        };
        config.validate().map_err(|e| e.to_string())?;
        Ok(config)
    }

    fn inputs(&self, v: &Values) -> PlantInputs {
        let l = &self.layout;
        PlantInputs {
            ag: v[l.ag],
            v: v[l.v],
            f_act: v[l.f_act],
        }
    }

    fn write_outputs(&self, r: &mut Running, values: &mut Values) {
        let inputs = self.inputs(values);
        let l = &self.layout;
        r.plant.outputs(&inputs, &mut r.outputs, &mut r.scratch);
        let o = &r.outputs;
        values[l.x].copy_from_slice(&o.x);
        values[l.xd].copy_from_slice(&o.xd);
        values[l.a].copy_from_slice(&o.a);
        values[l.drift].copy_from_slice(&o.drift);
        values[l.f] = o.f;
        values[l.z] = o.z;
        values[l.base_shear] = o.base_shear;
        values[l.f_total] = o.f + inputs.f_act;
    }
}

impl Model for IsolatedStructureFmu {
    type Running = Running;

    fn describe(resources: Option<&Path>) -> Result<(ModelInfo, Self), String> {
        let structure = crate::structure_from_resources(resources)?;
        Ok(Self::new(&structure))
    }

    fn initialize(&self, values: &mut Values, start: Start) -> Result<Running, String> {
        let mut r = Running::new(self.config(values)?)?;
        let config = &r.plant.config;
        start.log.event(&format!(
            "IsolatedStructure: {} stories, damper {:?}, isolation {}, modal frequencies {:?} Hz",
            config.building.stories(),
            config.damper,
            if config.isolation_locked {
                "locked"
            } else {
                "free"
            },
            config
                .building
                .modal_frequencies_hz()
                .iter()
                .map(|f| (f * 1000.0).round() / 1000.0)
                .collect::<Vec<_>>()
        ));
        self.write_outputs(&mut r, values);
        Ok(r)
    }

    fn do_step(&self, r: &mut Running, values: &mut Values, step: Step) -> StepOutcome {
        let inputs = self.inputs(values);
        if let Err(e) = r.plant.step(&inputs, step.h) {
            return StepOutcome::Discard(format!(
                "{e} (inputs ag = {:?}, v = {:?}, f_act = {:?})",
                inputs.ag, inputs.v, inputs.f_act
            ));
        }
        self.write_outputs(r, values);
        StepOutcome::Done
    }

    /// [integrator step, plant state].
    fn save_state(&self, r: &Running, out: &mut Vec<f64>) {
        out.push(r.plant.integrator_step());
        out.extend_from_slice(r.plant.state());
    }

    fn restore_state(
        &self,
        current: Option<&Running>,
        values: &Values,
        data: &[f64],
    ) -> Result<Running, String> {
        // Rebuild the plant from the saved parameters unless the current one already matches.
        let config = self.config(values)?;
        let mut r = match current {
            Some(r) if r.plant.config == config => r.clone(),
            _ => Running::new(config)?,
        };
        if data.len() != 1 + r.plant.dim() {
            return Err(format!(
                "the FMU state's plant part has {} values, this plant needs {}",
                data.len() + 1,
                2 + r.plant.dim()
            ));
        }
        r.plant.set_state(&data[1..])?;
        r.plant.set_integrator_step(data[0]);
        Ok(r)
    }
}
