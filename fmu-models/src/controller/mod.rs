//! The FMU `MRDamperController` (SPEC sections 2-3): a sampled-data controller whose outputs at
//! a communication point are computed from the inputs set there (declared feedthrough), and
//! whose internal states (W1 filter, identifier, observers) advance in doStep with the inputs
//! held. The design (gamma_min, P or the LQR gain) is computed at fmi2ExitInitializationMode from
//! the parameters, so changing the design model or the weights in an importing tool redesigns it.
//!
//! The delayed variant (`MRDamperControllerDelayed.fmu`, marked by [`DELAY_RESOURCE`] in its
//! resources) has no direct feedthrough: doStep(t_k -> t_k+1) computes the law from the inputs set
//! at t_k and its outputs become visible at t_k+1 (a one-sample computation delay, as a digital
//! controller has), so Jacobi and Gauss-Seidel masters give it the same inputs (SPEC 3.5).
//!
//! Joins [`semiactive::controller`] to [`fmi2_export`] through the table of [`variables`].

pub mod docs;
pub mod variables;

use fmi2_export::{Logger, Model, ModelInfo, Start, Step, StepOutcome, Values};
use semiactive::controller::{
    ControllerConfig, ControllerInputs, ControllerOutputs, ForceLaw, MrDamperController,
};
use semiactive::damper::LuGreParams;
use semiactive::hinf::HinfWeights;
use semiactive::identification::IdentifierConfig;
use semiactive::kalman::KalmanNoise;
use semiactive::lqr::LqrWeights;
use semiactive::structure::{ShearBuilding, StructureFile};
use semiactive::voltage::VoltageLawConfig;
use std::path::Path;
use variables::Layout;

pub const MODEL_IDENTIFIER: &str = "MRDamperController";
pub use crate::STRUCTURE_RESOURCE;

/// The resource whose presence makes an instance the delayed variant: the same binary serves both,
/// and the model description (ModelStructure, GUID) is chosen at fmi2Instantiate from resources/.
pub const DELAY_RESOURCE: &str = "computation_delay.txt";
/// What the delayed variant's [`DELAY_RESOURCE`] says to a reader of the archive.
pub const DELAY_RESOURCE_TEXT: &str = "This MRDamperController has a one-sample computation delay: doStep(t_k -> t_k+1) computes the law from the inputs set at t_k, and its outputs become visible at t_k+1 (no direct feedthrough).\n";

/// When the controller's outputs take effect.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Timing {
    /// Outputs at t_k computed from the inputs at t_k (declared feedthrough; SPEC 4 order).
    Feedthrough,
    /// Outputs at t_k+1 computed in doStep from the inputs at t_k (no feedthrough).
    OneSampleDelay,
}

/// The descriptions computed in this process ([`MrDamperControllerFmu::try_with_timing`]): the
/// structure's content, the timing, and what it gives.
type Described = (String, Timing, ModelInfo, MrDamperControllerFmu);
static DESCRIBED: std::sync::Mutex<Vec<Described>> = std::sync::Mutex::new(Vec::new());

/// Frees the description cache when the library is unloaded (dlclose, FreeLibrary): a static is
/// never dropped, so an importer that loads and unloads the library again and again would lose
/// its buffer at every unload (valgrind: "definitely lost"). The `dtor` crate registers it to run
/// at module unload on every platform (`__cxa_atexit` with the library's handle, atexit on
/// Windows). It only takes the lock and drops the vector.
#[dtor::dtor(unsafe, method = unload)]
fn free_descriptions() {
    if let Ok(mut cache) = DESCRIBED.lock() {
        drop(std::mem::take(&mut *cache));
    }
}

#[derive(Clone)]
pub struct MrDamperControllerFmu {
    layout: Layout,
    timing: Timing,
    /// Whether this instance has logged that f_d exceeds the damper's capacity (once per
    /// initialization, [`CAPACITY_WARNING_FACTOR`]).
    capacity_warned: std::cell::Cell<bool>,
    /// The buffer that message is written into, allocated at initialization so that doStep
    /// allocates nothing when it logs.
    message: std::cell::RefCell<Vec<u8>>,
}

/// Room for the capacity warning (it is about 500 bytes).
const MESSAGE_CAPACITY: usize = 2048;

/// The controller logs a warning (once per instance, fmi2Warning, category logStatusWarning) when
/// |f_d| exceeds this many times the largest force the damper gives at the present velocity: the
/// steady-sliding force at vMax of its initial LuGre model (eq. 8),
/// `Fc_init (1 + sigma0b_init / sigma0a_init vMax) + (sigma2a_init + sigma2b_init vMax) |xd[1]|`.
/// The law's force level (rho, rForce) is then set for a weaker motion than the one running.
pub const CAPACITY_WARNING_FACTOR: f64 = 2.0;

impl MrDamperControllerFmu {
    /// Description and model for a structure (used by the packaging tool and at instantiation).
    /// Errors: the structure's damper has no LuGre equivalent (SPEC 2.4).
    pub fn try_new(structure: &StructureFile) -> Result<(ModelInfo, Self), String> {
        Self::try_with_timing(structure, Timing::Feedthrough)
    }

    /// [`MrDamperControllerFmu::try_new`] with the given output timing. Computed once per
    /// process for each structure and timing and kept (the table's derived defaults, SPEC 2.4, fit
    /// a LuGre equivalent to a Bouc-Wen damper: some 20 ms that every fmi2Instantiate of an
    /// evaluation's thousands of runs would repeat); a failure is not kept.
    pub fn try_with_timing(
        structure: &StructureFile,
        timing: Timing,
    ) -> Result<(ModelInfo, Self), String> {
        // The structure's Debug form holds every field it was read with: its content.
        let key = format!("{structure:?}");
        let hit = |cache: &[Described]| {
            cache
                .iter()
                .find(|(k, t, _, _)| *k == key && *t == timing)
                .map(|(_, _, info, fmu)| (info.clone(), fmu.clone()))
        };
        if let Some(found) = hit(&DESCRIBED.lock().unwrap_or_else(|p| p.into_inner())) {
            return Ok(found);
        }
        let (info, layout) = variables::describe(structure, timing)?;
        let fmu = MrDamperControllerFmu {
            layout,
            timing,
            capacity_warned: std::cell::Cell::new(false),
            message: std::cell::RefCell::new(Vec::new()),
        };
        let mut cache = DESCRIBED.lock().unwrap_or_else(|p| p.into_inner());
        if hit(&cache).is_none() {
            cache.push((key, timing, info.clone(), fmu.clone()));
        }
        Ok((info, fmu))
    }

    /// The delayed variant for a structure known to be good (the shipped ones, tests).
    pub fn delayed(structure: &StructureFile) -> (ModelInfo, Self) {
        Self::try_with_timing(structure, Timing::OneSampleDelay).unwrap_or_else(|e| panic!("{e}"))
    }

    /// [`MrDamperControllerFmu::try_new`] for a structure known to be good (the shipped ones,
    /// tests); panics with the reason otherwise.
    pub fn new(structure: &StructureFile) -> (ModelInfo, Self) {
        Self::try_new(structure).unwrap_or_else(|e| panic!("{e}"))
    }

    /// The controller configuration from the parameter values.
    pub fn config(&self, v: &Values) -> Result<ControllerConfig, String> {
        let l = &self.layout;
        let design_model = ShearBuilding::new(v[l.m].to_vec(), v[l.k].to_vec(), v[l.c].to_vec())
            .map_err(|e| e.to_string())?;
        let initial = LuGreParams {
            sigma0a: v[l.sigma0a_init],
            sigma0b: v[l.sigma0b_init],
            sigma1: v[l.sigma1],
            sigma2a: v[l.sigma2a_init],
            sigma2b: v[l.sigma2b_init],
            fc: v[l.fc_init],
        };
        let factor = v[l.bound_factor];
        if factor.is_nan() || factor <= 1.0 {
            return Err(format!(
                "parameter \"boundFactor\" = {factor} is outside its allowed range (1, inf)"
            ));
        }
        let mut identifier = IdentifierConfig::with_initial(initial).with_bound_factor(factor);
        identifier
            .adaptation_gain
            .copy_from_slice(&v[l.adaptation_gain]);
        identifier.rho_n = v[l.rho_n];
        identifier.l = v[l.observer_gain];
        let config = ControllerConfig {
            design_model,
            force_law: l.force_law.read(v)?,
            hinf: HinfWeights {
                rho: v[l.rho],
                m0: v[l.m0],
                wc_hz: v[l.wc_hz],
                gamma_factor: v[l.gamma_factor],
                gamma: v[l.gamma],
                eps_rel: v[l.eps_rel],
            },
            lqr: LqrWeights {
                q_accel: v[l.q_accel].to_vec(),
                q_drift: v[l.q_drift].to_vec(),
                q_vel: v[l.q_vel].to_vec(),
                r_force: v[l.r_force],
            },
            voltage: VoltageLawConfig {
                law: l.voltage_law.read(v)?,
                v_max: v[l.v_max],
                delta: v[l.delta],
                v_const: v[l.v_const],
            },
            identifier,
            use_measured_voltage: v[l.use_measured_voltage] != 0.0,
            feedback: l.feedback.read(v)?,
            kalman: KalmanNoise {
                q: v[l.kf_q],
                r_accel: v[l.kf_ra],
                r_disp: v[l.kf_rx],
                q_force: v[l.kf_qf],
            },
            // No delay to compensate with direct feedthrough.
            delay_compensation: self.timing == Timing::OneSampleDelay
                && v[l.delay_compensation] != 0.0,
            prediction_force: l.prediction_force.read(v)?,
        };
        Ok(config)
    }

    fn inputs<'a>(&self, v: &'a Values) -> ControllerInputs<'a> {
        let l = &self.layout;
        ControllerInputs {
            x: &v[l.x],
            xd: &v[l.xd],
            a: &v[l.a],
            f_meas: v[l.f_meas],
            v_meas: v[l.v_meas],
        }
    }

    fn write_outputs(&self, c: &MrDamperController, values: &mut Values) {
        let mut o = ControllerOutputs::default();
        c.outputs(&self.inputs(values), &mut o);
        self.store(&o, values);
        let l = &self.layout;
        match c.estimate() {
            Some(e) => {
                let (x, xd) = e.split_at(l.x_hat.len());
                values[l.x_hat].copy_from_slice(x);
                values[l.xd_hat].copy_from_slice(xd);
            }
            None => {
                for i in 0..l.x_hat.len() {
                    values[l.x_hat.vr(i)] = values[l.x.vr(i)];
                    values[l.xd_hat.vr(i)] = values[l.xd.vr(i)];
                }
            }
        }
    }

    /// The delay compensation's outputs after `advance` from t_k: the laws on the states
    /// predicted at t_k+1 (x_hat, xd_hat), with f_meas and v_meas of t_k. Nothing without it.
    fn write_predicted_outputs(&self, c: &MrDamperController, values: &mut Values) {
        let Some((x, xd)) = c.predicted_states() else {
            return;
        };
        let mut o = ControllerOutputs::default();
        c.outputs_at(x, xd, &self.inputs(values), &mut o);
        self.store(&o, values);
        values[self.layout.x_hat].copy_from_slice(x);
        values[self.layout.xd_hat].copy_from_slice(xd);
    }

    /// Log once per initialization when the published f_d exceeds [`CAPACITY_WARNING_FACTOR`]
    /// times the damper's largest force at the velocity the laws act on (without allocating: the
    /// message is written into the buffer of initialization).
    fn check_capacity(&self, c: &MrDamperController, values: &Values, t: f64, log: &Logger) {
        if self.capacity_warned.get() {
            return;
        }
        let l = &self.layout;
        let (f_d, xd1, v_max) = (values[l.f_d], values[l.xd_hat.vr(0)], values[l.v_max]);
        let capacity = values[l.fc_init]
            * (1.0 + values[l.sigma0b_init] / values[l.sigma0a_init] * v_max)
            + (values[l.sigma2a_init] + values[l.sigma2b_init] * v_max) * xd1.abs();
        let beyond = f_d.abs().partial_cmp(&(CAPACITY_WARNING_FACTOR * capacity));
        if beyond != Some(std::cmp::Ordering::Greater) {
            return;
        }
        self.capacity_warned.set(true);
        let level = match c.config().force_law {
            ForceLaw::Lqr => "its weights (rForce)",
            _ => "rho",
        };
        let Ok(mut buf) = self.message.try_borrow_mut() else {
            return;
        };
        buf.clear();
        use std::io::Write as _;
        let written = write!(
            buf,
            "f_d = {f_d:.4e} N at t = {t} s is {:.1} times the largest force the damper gives at xd[1] = {xd1:.4e} m/s ({capacity:.4e} N at vMax = {v_max} V, by the initial estimates sigma*_init, Fc_init): the force law's level, {level}, is set for a weaker motion than this one, and a damper cannot follow it (a semi-active law then acts as on-off). Name the design level in the structure file ([design] groundRms, SPEC 2.4) or set {level} for this motion. (Logged once per instance.)\0",
            f_d.abs() / capacity
        );
        if written.is_ok() {
            if let Ok(message) = std::ffi::CStr::from_bytes_with_nul(&buf) {
                log.warning_preformatted(message);
            }
        }
    }

    /// The outputs but x_hat, xd_hat.
    fn store(&self, o: &ControllerOutputs, values: &mut Values) {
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
            values[vr] = x;
        }
        values[l.theta].copy_from_slice(&o.theta);
    }
}

impl Model for MrDamperControllerFmu {
    // true for both timings; the delayed one's update_outputs leaves the outputs as doStep wrote them
    const OUTPUTS_DEPEND_ON_INPUTS: bool = true;
    type Running = MrDamperController;

    fn describe(resources: Option<&Path>) -> Result<(ModelInfo, Self), String> {
        let structure = crate::structure_from_resources(resources)?;
        let timing = match resources.map(|r| r.join(DELAY_RESOURCE)) {
            Some(marker) if marker.exists() => Timing::OneSampleDelay,
            _ => Timing::Feedthrough,
        };
        Self::try_with_timing(&structure, timing)
    }

    fn initialize(&self, values: &mut Values, start: Start) -> Result<MrDamperController, String> {
        let config = self.config(values)?;
        let mut controller = MrDamperController::new(config).map_err(|e| e.to_string())?;
        self.capacity_warned.set(false);
        *self.message.borrow_mut() = Vec::with_capacity(MESSAGE_CAPACITY);
        controller.measure(&self.inputs(values));
        let s = controller.summary();
        values[self.layout.gamma_min] = s.gamma_min;
        values[self.layout.gamma_used] = s.gamma_used;
        values[self.layout.riccati_residual] = s.riccati_residual;
        values[self.layout.kalman_residual] = s.kalman_residual;
        start.log.event(&format!(
            "MRDamperController: forceLaw {:?}, voltageLaw {:?}, feedback {:?}, gamma_min {}, gamma {}, Riccati residual {:e}, Kalman residual {:e}",
            controller.config().force_law,
            controller.voltage_law(),
            controller.config().feedback,
            s.gamma_min,
            s.gamma_used,
            s.riccati_residual,
            s.kalman_residual
        ));
        self.write_outputs(&controller, values);
        Ok(controller)
    }

    fn update_outputs(&self, c: &mut MrDamperController, values: &mut Values) {
        if self.timing == Timing::Feedthrough {
            c.measure(&self.inputs(values));
            self.write_outputs(c, values);
        }
    }

    fn do_step(&self, c: &mut MrDamperController, values: &mut Values, step: Step) -> StepOutcome {
        let Step { t, h, log } = step;
        // Feedthrough: the export layer has refreshed the outputs at t from the inputs held over
        // the step, so v is what the master read; the outputs at t + h are computed when next
        // read (OUTPUTS_DEPEND_ON_INPUTS), from the inputs the master sets there.
        // Delayed: v is the command computed in the previous step, the one acting over this step
        // (so the identifier sees the voltage applied); the law at t from the inputs held is
        // written now and read at t + h; with delayCompensation, after the advance, on the
        // states predicted at t + h. A step it cannot take leaves the outputs of t (Discard).
        let v = values[self.layout.v];
        // The f_d published at t (feedthrough: from the inputs at t; delayed: from those at t - h).
        self.check_capacity(c, values, t, log);
        if self.timing == Timing::OneSampleDelay {
            c.measure(&self.inputs(values));
            if let Err(why) = c.prepare(h) {
                return StepOutcome::Discard(why);
            }
            if !c.config().delay_compensation {
                self.write_outputs(c, values);
            }
        }
        // The prediction holds the force acting over this step (predictionForce): the published
        // f_d / f_sa are the outputs of the previous doStep, which the plant now applies.
        let u = self.inputs(values);
        let l = &self.layout;
        let f_step = c.force_over_step(&u, v, values[l.f_d], values[l.f_sa]);
        if let Err(why) = c.advance_holding(&u, v, f_step, h) {
            return StepOutcome::Discard(why);
        }
        self.write_predicted_outputs(c, values);
        StepOutcome::Done
    }

    fn save_state(&self, c: &MrDamperController, out: &mut Vec<f64>) {
        c.state(out);
    }

    fn restore_state(
        &self,
        current: Option<&MrDamperController>,
        values: &Values,
        data: &[f64],
    ) -> Result<MrDamperController, String> {
        // Redesign only if the saved parameters differ from the current controller's.
        let config = self.config(values)?;
        let mut c = match current {
            Some(c) if c.config() == &config => c.clone(),
            _ => MrDamperController::new(config).map_err(|e| e.to_string())?,
        };
        c.set_state(data)?;
        Ok(c)
    }
}
