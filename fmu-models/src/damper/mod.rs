//! The FMU `MRDamper`: an MR damper alone (the modified LuGre model or Spencer's Bouc-Wen
//! model of [`semiactive::damper`]), driven by the piston displacement `x`, velocity `xd` and
//! voltage `v`, so that a damper can be characterized in any FMI tool.
//!
//! Timing. Inputs set at t_k are held over [t_k, t_k + h]: the voltage and the velocity are
//! constant, and the piston moves from the set displacement with the held velocity,
//! x(t_k + s) = x_k + xd_k s (so a Bouc-Wen damper sees a displacement consistent with its
//! velocity; the LuGre model does not use x). doStep integrates the damper's internal state
//! with the adaptive Dormand-Prince 5(4) solver of [`semiactive::integrator`]. Unlike the plant,
//! whose force output is the sensor sample taken with the previous voltage, this FMU's force
//! follows the inputs at the same instant:
//!
//! ```text
//! f(t) = F(state(t), x(t), xd(t), v(t))        (declared direct feedthrough from x, xd, v)
//! ```
//!
//! which is what a characterization needs (force against the displacement and velocity set at
//! each point, with no half-step lag). The internal outputs `z`, `y`, `u` are the state at the
//! communication point and do not depend on the inputs there. At the start the state is
//! LuGre z = 0; Bouc-Wen y = x(t_0) (spring k0 relaxed), z = 0, u = v(t_0) clipped (the voltage
//! filter in steady state), with the inputs set in initialization mode.
//!
//! Joins [`semiactive::damper::DrivenDamper`] (which owns the physics and the timing above) to
//! [`fmi2_export`] through the table of [`variables`].

pub mod docs;
pub mod variables;

use fmi2_export::{Model, ModelInfo, Start, Step, StepOutcome, Values};
use semiactive::damper::driven::DRIVEN_STATE_LEN;
use semiactive::damper::{DamperState, DrivenConfig, DrivenDamper};
use std::path::Path;
use variables::Layout;

pub const MODEL_IDENTIFIER: &str = "MRDamper";

/// The damper once initialized.
pub type Running = DrivenDamper;

#[derive(Clone)]
pub struct MrDamperFmu {
    layout: Layout,
}

impl MrDamperFmu {
    /// Description and model (used by the packaging tool and at instantiation).
    pub fn new() -> (ModelInfo, Self) {
        let (info, layout) = variables::describe();
        (info, MrDamperFmu { layout })
    }

    fn config(&self, v: &Values) -> Result<DrivenConfig, String> {
        let l = &self.layout;
        let model = l.damper_model.read(v)?;
        let config = DrivenConfig {
            damper: l.damper.damper(v, model),
            v_max: v[l.damper.v_max],
            rel_tol: v[l.damper.rel_tol],
            abs_tol: v[l.damper.abs_tol],
        };
        config.validate().map_err(|e| e.to_string())?;
        Ok(config)
    }

    /// (x, xd, v) from the value vector (the damper clips v).
    fn inputs(&self, values: &Values) -> (f64, f64, f64) {
        let l = &self.layout;
        (values[l.x], values[l.xd], values[l.v])
    }

    /// f from the state and the inputs in `values`; z, y, u from the state.
    fn write_outputs(&self, r: &Running, values: &mut Values) {
        let (x, xd, v) = self.inputs(values);
        let l = &self.layout;
        values[l.f] = r.force(x, xd, v);
        let state = r.damper_state();
        values[l.z] = state.z();
        let (y, u) = match state {
            DamperState::BoucWen(b) => (b.y, b.u),
            _ => (0.0, 0.0),
        };
        values[l.y] = y;
        values[l.u] = u;
    }
}

impl Model for MrDamperFmu {
    type Running = Running;

    fn describe(_resources: Option<&Path>) -> Result<(ModelInfo, Self), String> {
        Ok(Self::new())
    }

    fn initialize(&self, values: &mut Values, start: Start) -> Result<Running, String> {
        let config = self.config(values)?;
        let (x, _, v) = self.inputs(values);
        start.log.event(&format!(
            "MRDamper: damper {:?}, vMax {} V",
            config.damper, config.v_max
        ));
        let r = DrivenDamper::new(config, x, v);
        self.write_outputs(&r, values);
        Ok(r)
    }

    fn update_outputs(&self, r: &mut Running, values: &mut Values) {
        self.write_outputs(r, values);
    }

    fn do_step(&self, r: &mut Running, values: &mut Values, step: Step) -> StepOutcome {
        let (x, xd, v) = self.inputs(values);
        if let Err(e) = r.step(x, xd, v, step.h) {
            return StepOutcome::Discard(format!("{e} (inputs x = {x:?}, xd = {xd:?}, v = {v:?})"));
        }
        self.write_outputs(r, values);
        StepOutcome::Done
    }

    /// [integrator step, x, damper states].
    fn save_state(&self, r: &Running, out: &mut Vec<f64>) {
        out.push(r.integrator_step());
        out.extend_from_slice(r.state());
    }

    fn restore_state(
        &self,
        current: Option<&Running>,
        values: &Values,
        data: &[f64],
    ) -> Result<Running, String> {
        if data.len() != 1 + DRIVEN_STATE_LEN {
            return Err(format!(
                "the FMU state's damper part ({} values) is not one this FMU wrote",
                data.len() + 1
            ));
        }
        let config = self.config(values)?;
        let mut r = match current {
            Some(r) if *r.config() == config => r.clone(),
            _ => DrivenDamper::new(config, 0.0, 0.0),
        };
        r.set_state(&data[1..])
            .map_err(|e| format!("the FMU state's damper part: {e}"))?;
        r.set_integrator_step(data[0]);
        Ok(r)
    }
}
