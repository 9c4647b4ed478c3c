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
//! Joins [`semiactive::damper::Damper`] to [`fmi2_export`] through the table of [`variables`].

pub mod docs;
pub mod variables;

use fmi2_export::{Logger, Model, ModelInfo, StepOutcome};
use semiactive::damper::{Damper, MAX_DAMPER_STATES};
use semiactive::integrator::Dopri5;
use semiactive::params::within;
use std::path::Path;
use variables::Layout;

pub const MODEL_IDENTIFIER: &str = "MRDamper";

/// Length of the integrated state: the piston displacement, then the damper's states.
const DIM: usize = 1 + MAX_DAMPER_STATES;

#[derive(Clone, PartialEq, Debug)]
struct Config {
    damper: Damper,
    v_max: f64,
    rel_tol: f64,
    abs_tol: f64,
}

#[derive(Clone)]
struct Running {
    config: Config,
    solver: Dopri5,
    /// [x, damper states]; only the first 1 + state_len entries are used.
    s: [f64; DIM],
}

#[derive(Clone)]
pub struct MrDamperFmu {
    layout: Layout,
    /// Set up at fmi2ExitInitializationMode.
    running: Option<Running>,
}

impl MrDamperFmu {
    /// Description and model (used by the packaging tool and at instantiation).
    pub fn new() -> (ModelInfo, Self) {
        let (info, layout) = variables::describe();
        (
            info,
            MrDamperFmu {
                layout,
                running: None,
            },
        )
    }

    fn config(&self, v: &[f64]) -> Result<Config, String> {
        let l = &self.layout;
        let get = |vr: u32| v[vr as usize];
        let damper = l.damper.damper(
            v,
            get(l.damper_model) as i64,
            "[1, 2] (1 LuGre, 2 Bouc-Wen)",
        )?;
        damper.validate().map_err(|e| e.to_string())?;
        let config = Config {
            damper,
            v_max: get(l.damper.v_max),
            rel_tol: get(l.damper.rel_tol),
            abs_tol: get(l.damper.abs_tol),
        };
        within("vMax", config.v_max, 0.0, f64::INFINITY).map_err(|e| e.to_string())?;
        within("relTol", config.rel_tol, 1e-14, 0.1).map_err(|e| e.to_string())?;
        within("absTol", config.abs_tol, 1e-16, 1.0).map_err(|e| e.to_string())?;
        Ok(config)
    }

    fn solver(config: &Config) -> Dopri5 {
        let m = config.damper.state_len();
        let mut scale = vec![1e-2];
        scale.extend_from_slice(&config.damper.state_scales()[..m]);
        Dopri5::new(scale, config.rel_tol, config.abs_tol)
    }

    /// (x, xd, clipped v) from the value vector.
    fn inputs(&self, values: &[f64], v_max: f64) -> (f64, f64, f64) {
        let l = &self.layout;
        (
            values[l.x as usize],
            values[l.xd as usize],
            values[l.v as usize].clamp(0.0, v_max),
        )
    }

    /// f from the state and the inputs in `values`; z, y, u from the state.
    fn write_outputs(&self, values: &mut [f64]) {
        let Some(r) = self.running.as_ref() else {
            return;
        };
        let (x, xd, v) = self.inputs(values, r.config.v_max);
        let mut ds = [0.0; MAX_DAMPER_STATES];
        let d = &r.config.damper;
        let s = &r.s[1..1 + d.state_len()];
        let f = d.evaluate(x, xd, s, v, &mut ds);
        let l = &self.layout;
        values[l.f as usize] = f;
        values[l.z as usize] = d.internal_variable(s);
        let (y, u) = match d {
            Damper::BoucWen(_) => (s[0], s[2]),
            _ => (0.0, 0.0),
        };
        values[l.y as usize] = y;
        values[l.u as usize] = u;
    }
}

impl Model for MrDamperFmu {
    fn describe(_resources: Option<&Path>) -> Result<(ModelInfo, Self), String> {
        Ok(Self::new())
    }

    fn initialize(
        &mut self,
        values: &mut [f64],
        _start_time: f64,
        log: &Logger,
    ) -> Result<(), String> {
        let config = self.config(values)?;
        let (x, _, v) = self.inputs(values, config.v_max);
        let mut s = [0.0; DIM];
        s[0] = x;
        if let Damper::BoucWen(_) = config.damper {
            s[1] = x;
            s[3] = v;
        }
        log.event(&format!(
            "MRDamper: damper {:?}, vMax {} V",
            config.damper, config.v_max
        ));
        self.running = Some(Running {
            solver: Self::solver(&config),
            config,
            s,
        });
        self.write_outputs(values);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut [f64]) {
        self.write_outputs(values);
    }

    fn do_step(&mut self, values: &mut [f64], _t: f64, h: f64, _log: &Logger) -> StepOutcome {
        let Some(v_max) = self.running.as_ref().map(|r| r.config.v_max) else {
            return StepOutcome::Discard("the damper is not initialized".into());
        };
        let (x, xd, v) = self.inputs(values, v_max);
        let r = self.running.as_mut().expect("checked above");
        let dim = 1 + r.config.damper.state_len();
        let backup = r.s;
        let h_before = r.solver.h_next();
        r.s[0] = x;
        let d = &r.config.damper;
        let result = r.solver.integrate(&mut r.s[..dim], h, &mut |y, dy| {
            dy[0] = xd;
            d.evaluate(y[0], xd, &y[1..], v, &mut dy[1..]);
        });
        if let Err(e) = result {
            r.s = backup;
            r.solver.set_h_next(h_before);
            return StepOutcome::Discard(format!("{e} (inputs x = {x:?}, xd = {xd:?}, v = {v:?})"));
        }
        self.write_outputs(values);
        StepOutcome::Done
    }

    fn save_state(&self, out: &mut Vec<f64>) {
        match &self.running {
            None => out.push(0.0),
            Some(r) => {
                out.push(1.0);
                out.push(r.solver.h_next());
                out.extend_from_slice(&r.s);
            }
        }
    }

    fn restore_state(&mut self, values: &[f64], data: &[f64]) -> Result<(), String> {
        match data.first().copied() {
            Some(0.0) if data.len() == 1 => {
                self.running = None;
                Ok(())
            }
            Some(1.0) if data.len() == 2 + DIM => {
                let config = self.config(values)?;
                if self.running.as_ref().is_none_or(|r| r.config != config) {
                    self.running = Some(Running {
                        solver: Self::solver(&config),
                        config,
                        s: [0.0; DIM],
                    });
                }
                if data[2..].iter().any(|v| !v.is_finite()) {
                    return Err("the FMU state's damper part holds a NaN or infinite value".into());
                }
                let r = self.running.as_mut().expect("set above");
                r.s.copy_from_slice(&data[2..]);
                r.solver.restart();
                r.solver.set_h_next(data[1]);
                Ok(())
            }
            _ => Err(format!(
                "the FMU state's damper part ({} values) is not one this FMU wrote",
                data.len()
            )),
        }
    }
}
