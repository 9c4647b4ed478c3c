//! The FMU `MRDamperController` (SPEC sections 2-3): a sampled-data controller whose outputs at
//! a communication point are computed from the inputs set there (declared feedthrough), and
//! whose internal states (W1 filter, identifier, observers) advance in doStep with the inputs
//! held. The design (gamma_min, P or the LQR gain) is computed at fmi2ExitInitializationMode from
//! the parameters, so changing the design model or the weights in an importing tool redesigns it.
//!
//! Joins [`semiactive::controller`] to [`fmi2_export`] through the table of [`variables`].

pub mod docs;
pub mod variables;

use fmi2_export::{Logger, Model, ModelInfo, StepOutcome};
use semiactive::choice::Selector;
use semiactive::controller::{
    ControllerConfig, ControllerInputs, ControllerOutputs, ForceLaw, MrDamperController,
};
use semiactive::damper::LuGreParams;
use semiactive::hinf::{HinfWeights, LqrWeights};
use semiactive::identification::IdentifierConfig;
use semiactive::inverse::{VoltageLaw, VoltageLawConfig};
use semiactive::structure::{ShearBuilding, StructureFile};
use std::path::Path;
use variables::Layout;

pub const MODEL_IDENTIFIER: &str = "MRDamperController";
pub const STRUCTURE_RESOURCE: &str = "structure.toml";

#[derive(Clone)]
pub struct MrDamperControllerFmu {
    layout: Layout,
    controller: Option<MrDamperController>,
}

impl MrDamperControllerFmu {
    pub fn for_structure(structure: &StructureFile) -> (ModelInfo, Self) {
        let (info, layout) = variables::describe(structure);
        (
            info,
            MrDamperControllerFmu {
                layout,
                controller: None,
            },
        )
    }

    /// The controller configuration from the parameter values.
    pub fn config(&self, v: &[f64]) -> Result<ControllerConfig, String> {
        let l = &self.layout;
        let get = |vr: u32| v[vr as usize];
        let design_model = ShearBuilding::new(
            l.m.indices().map(|i| v[i]).collect(),
            l.k.indices().map(|i| v[i]).collect(),
            l.c.indices().map(|i| v[i]).collect(),
        )
        .map_err(|e| e.to_string())?;
        let initial = LuGreParams {
            sigma0a: get(l.sigma0a_init),
            sigma0b: get(l.sigma0b_init),
            sigma1: get(l.sigma1),
            sigma2a: get(l.sigma2a_init),
            sigma2b: get(l.sigma2b_init),
            fc: get(l.fc_init),
        };
        let factor = get(l.bound_factor);
        if !(factor > 1.0) {
            return Err(format!(
                "parameter \"boundFactor\" = {factor} is outside its allowed range (1, inf)"
            ));
        }
        let mut identifier = IdentifierConfig::with_initial(initial).with_bound_factor(factor);
        for (i, g) in identifier.gamma.iter_mut().enumerate() {
            *g = v[l.gamma_gain.index(i)];
        }
        identifier.rho_n = get(l.rho_n);
        identifier.l = get(l.l);
        let config = ControllerConfig {
            design_model,
            force_law: ForceLaw::parse(get(l.force_law) as i64)?,
            hinf: HinfWeights {
                rho: get(l.rho),
                m0: get(l.m0),
                wc_hz: get(l.wc),
                gamma_factor: get(l.gamma_factor),
                gamma: get(l.gamma),
                eps_rel: get(l.eps_rel),
            },
            lqr: LqrWeights {
                q_accel: get(l.q_accel),
                q_drift: get(l.q_drift),
                q_vel: get(l.q_vel),
                r_force: get(l.r_force),
            },
            voltage: VoltageLawConfig {
                law: VoltageLaw::parse(get(l.voltage_law) as i64)?,
                v_max: get(l.v_max),
                delta: get(l.delta),
                v_const: get(l.v_const),
            },
            identifier,
            use_measured_voltage: get(l.use_measured_voltage) != 0.0,
        };
        Ok(config)
    }

    fn inputs<'a>(&self, v: &'a [f64]) -> ControllerInputs<'a> {
        let l = &self.layout;
        ControllerInputs {
            x: &v[l.x.indices()],
            xd: &v[l.xd.indices()],
            f_meas: v[l.f_meas as usize],
            v_meas: v[l.v_meas as usize],
        }
    }

    fn compute_outputs(&mut self, values: &mut [f64]) {
        let Some(c) = self.controller.as_ref() else {
            return;
        };
        let mut o = ControllerOutputs::default();
        c.outputs(&self.inputs(values), &mut o);
        let l = &self.layout;
        for (vr, x) in [
            (l.v, o.v),
            (l.f_d, o.f_d),
            (l.c_d, o.c_d),
            (l.f_sa, o.f_sa),
            (l.f_hat, o.f_hat),
            (l.z_hat, o.z_hat),
            (l.eps, o.eps),
            (l.sigma0a_hat, o.sigma0a_hat),
            (l.sigma0b_hat, o.sigma0b_hat),
            (l.sigma2a_hat, o.sigma2a_hat),
            (l.sigma2b_hat, o.sigma2b_hat),
            (l.fc_hat, o.fc_hat),
        ] {
            values[vr as usize] = x;
        }
        for i in 0..5 {
            values[l.theta.index(i)] = o.theta[i];
        }
    }
}

impl Model for MrDamperControllerFmu {
    const OUTPUTS_DEPEND_ON_INPUTS: bool = true;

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
        let controller = MrDamperController::new(config).map_err(|e| e.to_string())?;
        let s = controller.summary();
        values[self.layout.gamma_min as usize] = s.gamma_min;
        values[self.layout.gamma_used as usize] = s.gamma_used;
        values[self.layout.riccati_residual as usize] = s.riccati_residual;
        log.event(&format!(
            "MRDamperController: forceLaw {:?}, voltageLaw {:?}, gamma_min {}, gamma {}, Riccati residual {:e}",
            controller.config().force_law,
            controller.voltage_law(),
            s.gamma_min,
            s.gamma_used,
            s.riccati_residual
        ));
        self.controller = Some(controller);
        self.compute_outputs(values);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut [f64]) {
        self.compute_outputs(values);
    }

    fn do_step(&mut self, values: &mut [f64], _t: f64, h: f64, _log: &Logger) -> StepOutcome {
        // The export layer has refreshed the outputs at t from the inputs held over the step, so
        // v is what the master read; the outputs at t + h are computed when next read
        // (OUTPUTS_DEPEND_ON_INPUTS), from the inputs the master sets there.
        let v = values[self.layout.v as usize];
        let inputs = self.inputs(values);
        let Some(c) = self.controller.as_mut() else {
            return StepOutcome::Discard("the controller is not initialized".into());
        };
        c.advance(&inputs, v, h);
        StepOutcome::Done
    }

    fn save_state(&self, out: &mut Vec<f64>) {
        match &self.controller {
            None => out.push(0.0),
            Some(c) => {
                out.push(1.0);
                c.state(out);
            }
        }
    }

    fn restore_state(&mut self, values: &[f64], data: &[f64]) -> Result<(), String> {
        match data.first().copied() {
            Some(0.0) if data.len() == 1 => {
                self.controller = None;
                Ok(())
            }
            Some(1.0) => {
                let config = self.config(values)?;
                if self
                    .controller
                    .as_ref()
                    .is_none_or(|c| c.config() != &config)
                {
                    self.controller =
                        Some(MrDamperController::new(config).map_err(|e| e.to_string())?);
                }
                self.controller
                    .as_mut()
                    .expect("set above")
                    .set_state(&data[1..])
            }
            _ => Err(format!(
                "the FMU state's controller part ({} values) is not one this FMU wrote",
                data.len()
            )),
        }
    }
}
