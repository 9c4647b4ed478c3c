//! One FMU instance: the FMI 2.0 Co-Simulation state machine, argument checks and the
//! value-reference dispatch, in safe Rust (the C marshalling is in [`crate::ffi`]).
//!
//! A refused call (wrong state, unknown value reference, bad value) returns fmi2Error, logs why,
//! and changes nothing, so an importer loses nothing by a mistake. A failed initialization stays
//! in initialization mode so the parameters can be corrected.

use crate::description::{content_guid, ModelInfo};
use crate::logger::Logger;
use crate::state::{Snapshot, SNAPSHOT_TAG};
use crate::types::*;
use crate::variables::{Causality, Initial, Values, VarType, Variability, Variable, Vr};
use crate::{Model, StepOutcome};

/// The FMI 2.0 Co-Simulation states this FMU can be in (no asynchronous steps, so no
/// stepInProgress or stepCanceled).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum MachineState {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
}

impl MachineState {
    pub fn from_u8(v: u8) -> Option<Self> {
        allowed::ANY.iter().copied().find(|s| *s as u8 == v)
    }
    pub fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "instantiated",
            MachineState::InitializationMode => "initialization mode",
            MachineState::StepComplete => "step complete",
            MachineState::StepFailed => "step failed",
            MachineState::Terminated => "terminated",
            MachineState::Error => "error",
        }
    }
}

use MachineState as S;

/// States in which each group of functions may be called (FMI 2.0 section 4.2.4).
pub mod allowed {
    use super::MachineState as S;
    pub const ANY: &[S] = &[
        S::Instantiated,
        S::InitializationMode,
        S::StepComplete,
        S::StepFailed,
        S::Terminated,
        S::Error,
    ];
    pub const SETUP: &[S] = &[S::Instantiated];
    pub const EXIT_INIT: &[S] = &[S::InitializationMode];
    pub const TERMINATE: &[S] = &[S::StepComplete, S::StepFailed];
    pub const GET: &[S] = &[
        S::InitializationMode,
        S::StepComplete,
        S::StepFailed,
        S::Terminated,
        S::Error,
    ];
    pub const SET: &[S] = &[S::Instantiated, S::InitializationMode, S::StepComplete];
    pub const DO_STEP: &[S] = &[S::StepComplete];
    pub const STATUS: &[S] = &[S::StepComplete, S::StepFailed, S::Terminated];
}

/// What fmi2Get/Set need to know of a variable, packed for the per-step fast path (the full
/// [`Variable`] is consulted only to word an error).
#[derive(Clone, Copy, Debug)]
struct Access {
    group: TypeGroup,
    /// May be set in step mode (an input or a tunable parameter).
    set_in_step: bool,
    is_input: bool,
    integral: bool,
    lo: f64,
    hi: f64,
}

impl Access {
    fn of(v: &Variable) -> Access {
        Access {
            group: TypeGroup::of(&v.var_type),
            set_in_step: settable(v, MachineState::StepComplete).is_ok(),
            is_input: v.causality == Causality::Input,
            integral: matches!(v.var_type, VarType::Integer | VarType::Enumeration { .. }),
            lo: v.min.unwrap_or(f64::NEG_INFINITY),
            hi: v.max.unwrap_or(f64::INFINITY),
        }
    }

    /// The same verdict as [`Variable::accepts`], without touching the variable.
    #[inline]
    fn accepts(&self, x: f64) -> bool {
        x.is_finite() && x >= self.lo && x <= self.hi && (!self.integral || x.fract() == 0.0)
    }
}

/// Tells a live instance from a stray pointer handed back by an importer.
pub const INSTANCE_TAG: u64 = 0x4d52_464d_5549_4e53; // "MRFMUINS"

pub struct Instance<M: Model> {
    pub tag: u64,
    pub info: ModelInfo,
    pub guid: String,
    pub log: Logger,
    pub state: MachineState,
    pub values: Values,
    access: Vec<Access>,
    pub model: M,
    /// Set up at fmi2ExitInitializationMode; `None` before it and after fmi2Reset.
    pub running: Option<M::Running>,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Inputs were set since the outputs were computed.
    pub outputs_stale: bool,
}

/// The tolerance within which a master's currentCommunicationPoint must match the FMU's time.
fn time_matches(expected: f64, given: f64) -> bool {
    (expected - given).abs() <= 1e-9 * expected.abs().max(1.0)
}

/// The first value of the model part of a snapshot: whether the model was initialized (its
/// [`Model::save_state`] follows) or not (nothing follows).
const NOT_INITIALIZED: f64 = 0.0;
const INITIALIZED: f64 = 1.0;

impl<M: Model> Instance<M> {
    /// fmi2Instantiate after the C arguments are checked. `Err` carries the message to log.
    pub fn new(
        log: Logger,
        guid: &str,
        resources: Option<&std::path::Path>,
    ) -> Result<Self, (Logger, String)> {
        let (info, model) = match M::describe(resources) {
            Ok(x) => x,
            Err(e) => {
                return Err((
                    log,
                    format!("fmi2Instantiate: cannot set up the model: {e}"),
                ))
            }
        };
        let own = content_guid(&info);
        if guid != own {
            return Err((
                log,
                format!(
                    "fmi2Instantiate: GUID {guid} does not match this FMU's GUID {own} (modelDescription.xml and binary or resources are from different builds)"
                ),
            ));
        }
        log.event(&format!(
            "fmi2Instantiate: {} with {} variables",
            info.model_identifier,
            info.table.len()
        ));
        Ok(Instance {
            tag: INSTANCE_TAG,
            values: info.table.start_values(),
            access: info.table.vars.iter().map(Access::of).collect(),
            info,
            guid: own,
            log,
            state: S::Instantiated,
            model,
            running: None,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            outputs_stale: false,
        })
    }

    /// Refuse `function` outside `states`, logging why.
    pub fn check_state(&self, function: &str, states: &[MachineState]) -> Result<(), fmi2Status> {
        if states.contains(&self.state) {
            Ok(())
        } else {
            self.log.error(&format!(
                "{function} may not be called in state \"{}\" (allowed in: {})",
                self.state.name(),
                states
                    .iter()
                    .map(|s| s.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
            Err(fmi2Error)
        }
    }

    fn fail(&self, message: String) -> fmi2Status {
        self.log.error(&message);
        fmi2Error
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> fmi2Status {
        if let Err(s) = self.check_state("fmi2SetupExperiment", allowed::SETUP) {
            return s;
        }
        if !start.is_finite() {
            return self.fail(format!(
                "fmi2SetupExperiment: startTime {start} is not finite"
            ));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return self.fail(format!(
                    "fmi2SetupExperiment: stopTime {stop} must be finite and >= startTime {start}"
                ));
            }
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return self.fail(format!("fmi2SetupExperiment: tolerance {t} must be > 0"));
            }
            self.log.event(&format!(
                "fmi2SetupExperiment: tolerance {t} noted; the integrator follows its own relTol/absTol parameters"
            ));
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        fmi2OK
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        if let Err(s) = self.check_state("fmi2EnterInitializationMode", allowed::SETUP) {
            return s;
        }
        self.state = S::InitializationMode;
        self.log.event("entered initialization mode");
        fmi2OK
    }

    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        if let Err(s) = self.check_state("fmi2ExitInitializationMode", allowed::EXIT_INIT) {
            return s;
        }
        for (i, var) in self.info.table.vars.iter().enumerate() {
            let v = self.values[Vr(i as u32)];
            if matches!(var.causality, Causality::Parameter | Causality::Input) && !var.accepts(v) {
                return self.fail(format!(
                    "fmi2ExitInitializationMode: {} \"{}\" = {v} is outside its allowed range {}",
                    kind_name(var),
                    var.name,
                    var.range_text()
                ));
            }
        }
        let start = crate::Start {
            t: self.start_time,
            log: &self.log,
        };
        match self.model.initialize(&mut self.values, start) {
            Ok(running) => self.running = Some(running),
            Err(e) => return self.fail(format!("fmi2ExitInitializationMode: {e}")),
        }
        self.time = self.start_time;
        self.outputs_stale = false;
        self.state = S::StepComplete;
        self.log.event("initialization done, ready to step");
        fmi2OK
    }

    pub fn terminate(&mut self) -> fmi2Status {
        if let Err(s) = self.check_state("fmi2Terminate", allowed::TERMINATE) {
            return s;
        }
        self.state = S::Terminated;
        self.log.event("terminated");
        fmi2OK
    }

    pub fn reset(&mut self) -> fmi2Status {
        self.running = None;
        self.values = self.info.table.start_values();
        self.state = S::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.outputs_stale = false;
        self.log.event("reset to the instantiated state");
        fmi2OK
    }

    fn variable(&self, function: &str, vr: fmi2ValueReference) -> Result<&Variable, fmi2Status> {
        self.info.table.get(vr).ok_or_else(|| {
            self.fail(format!(
                "{function}: unknown value reference {vr} (this FMU has value references 0..{})",
                self.info.table.len().saturating_sub(1)
            ))
        })
    }

    /// Check that `vr` exists and has a type `function` may address.
    fn typed_variable(
        &self,
        function: &str,
        vr: fmi2ValueReference,
        want: TypeGroup,
    ) -> Result<&Variable, fmi2Status> {
        let var = self.variable(function, vr)?;
        if TypeGroup::of(&var.var_type) != want {
            return Err(self.fail(format!(
                "{function}: variable \"{}\" (value reference {vr}) is of type {}, use {}",
                var.name,
                var.var_type.name(),
                TypeGroup::of(&var.var_type).getter(function.contains("Set"))
            )));
        }
        Ok(var)
    }

    fn refresh_outputs(&mut self) {
        if self.outputs_stale && matches!(self.state, S::StepComplete | S::InitializationMode) {
            if let (S::StepComplete, Some(running)) = (self.state, self.running.as_mut()) {
                self.model.update_outputs(running, &mut self.values);
            }
            self.outputs_stale = false;
        }
    }

    /// fmi2GetReal/Integer/Boolean: fill `out` with the values of `vrs` (as f64).
    pub fn get(
        &mut self,
        function: &str,
        group: TypeGroup,
        vrs: &[fmi2ValueReference],
        mut out: impl FnMut(usize, f64),
    ) -> fmi2Status {
        if let Err(s) = self.check_state(function, allowed::GET) {
            return s;
        }
        // Fast check; the slow path words the error.
        if !vrs.iter().all(|&vr| {
            self.access
                .get(vr as usize)
                .is_some_and(|a| a.group == group)
        }) {
            for &vr in vrs {
                if let Err(s) = self.typed_variable(function, vr, group) {
                    return s;
                }
            }
        }
        self.refresh_outputs();
        for (i, &vr) in vrs.iter().enumerate() {
            out(i, self.values[Vr(vr)]);
        }
        fmi2OK
    }

    /// fmi2SetReal/Integer/Boolean: every value is checked before any is stored, so a refused
    /// call changes nothing.
    pub fn set(
        &mut self,
        function: &str,
        group: TypeGroup,
        vrs: &[fmi2ValueReference],
        value: impl Fn(usize) -> f64,
    ) -> fmi2Status {
        if let Err(s) = self.check_state(function, allowed::SET) {
            return s;
        }
        // Fast path of a master's step: every value settable and acceptable, checked on the
        // packed table; anything else goes through the full checks below, which word the error.
        if self.state == S::StepComplete {
            let mut inputs_changed = false;
            let ok = vrs.iter().enumerate().all(|(i, &vr)| {
                self.access.get(vr as usize).is_some_and(|a| {
                    inputs_changed |= a.is_input;
                    a.group == group && a.set_in_step && a.accepts(value(i))
                })
            });
            if ok {
                for (i, &vr) in vrs.iter().enumerate() {
                    self.values[Vr(vr)] = value(i);
                }
                self.outputs_stale |= inputs_changed;
                return fmi2OK;
            }
        }
        let mut inputs_changed = false;
        for (i, &vr) in vrs.iter().enumerate() {
            let value = value(i);
            let var = match self.typed_variable(function, vr, group) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(why) = settable(var, self.state) {
                return self.fail(format!(
                    "{function}: \"{}\" cannot be set now: {why}",
                    var.name
                ));
            }
            if !var.accepts(value) {
                let what = if value.is_finite() {
                    format!("is outside its allowed range {}", var.range_text())
                } else {
                    "is not a finite number".into()
                };
                return self.fail(format!(
                    "{function}: {} \"{}\" = {value} {what}; the value is not taken",
                    kind_name(var),
                    var.name
                ));
            }
            inputs_changed |= var.causality == Causality::Input;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            self.values[Vr(vr)] = value(i);
        }
        self.outputs_stale |= inputs_changed;
        fmi2OK
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        if let Err(s) = self.check_state("fmi2DoStep", allowed::DO_STEP) {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.fail(format!(
                "fmi2DoStep: communicationStepSize {h} must be a finite number > 0"
            ));
        }
        if !t.is_finite() || !time_matches(self.time, t) {
            return self.fail(format!(
                "fmi2DoStep: currentCommunicationPoint {t} does not match the FMU's time {} (steps must follow each other)",
                self.time
            ));
        }
        if !(t + h).is_finite() {
            return self.fail(format!(
                "fmi2DoStep: a step of {h} from {t} overflows the time"
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return self.fail(format!("fmi2DoStep: step to {} goes past the stopTime {stop} set in fmi2SetupExperiment", t + h));
            }
        }
        self.refresh_outputs();
        let Some(running) = self.running.as_mut() else {
            self.state = S::StepFailed;
            self.log.discard(&format!(
                "fmi2DoStep: {} is not initialized (an FMU state from before initialization was set)",
                self.info.model_identifier
            ));
            return fmi2Discard;
        };
        let step = crate::Step {
            t,
            h,
            log: &self.log,
        };
        match self.model.do_step(running, &mut self.values, step) {
            StepOutcome::Done => {
                self.time = t + h;
                // A feedthrough model's outputs at t + h depend on the inputs the master sets
                // next: compute them when they are read (at most once per step).
                self.outputs_stale |= M::OUTPUTS_DEPEND_ON_INPUTS;
                fmi2OK
            }
            StepOutcome::Discard(why) => {
                self.state = S::StepFailed;
                self.log.discard(&format!(
                    "fmi2DoStep from t = {t} with h = {h}: {why}; the FMU stays at t = {t}"
                ));
                fmi2Discard
            }
        }
    }

    pub fn snapshot(&self) -> Snapshot {
        let mut model = Vec::new();
        match &self.running {
            None => model.push(NOT_INITIALIZED),
            Some(running) => {
                model.push(INITIALIZED);
                self.model.save_state(running, &mut model);
            }
        }
        Snapshot {
            tag: SNAPSHOT_TAG,
            machine: self.state as u8,
            outputs_stale: self.outputs_stale,
            time: self.time,
            values: self.values.as_slice().to_vec(),
            model,
        }
    }

    /// The value vector and model state `snap` holds, checked against this instance.
    pub fn restored(&self, snap: &Snapshot) -> Result<(Values, Option<M::Running>), String> {
        if snap.values.len() != self.values.len() {
            return Err(format!(
                "the FMU state holds {} values, this instance has {} variables",
                snap.values.len(),
                self.values.len()
            ));
        }
        let values = Values::from(snap.values.clone());
        let running = match snap.model.split_first() {
            Some((&NOT_INITIALIZED, [])) => None,
            Some((&INITIALIZED, data)) => Some(self.model.restore_state(
                self.running.as_ref(),
                &values,
                data,
            )?),
            _ => {
                return Err(format!(
                    "the FMU state's model part ({} values) is not one this FMU wrote",
                    snap.model.len()
                ))
            }
        };
        Ok((values, running))
    }

    pub fn restore(&mut self, function: &str, snap: &Snapshot) -> fmi2Status {
        let Some(machine) = MachineState::from_u8(snap.machine) else {
            return self.fail(format!(
                "{function}: the FMU state holds an unknown state machine state {}",
                snap.machine
            ));
        };
        match self.restored(snap) {
            Ok((values, running)) => {
                self.values = values;
                self.running = running;
            }
            Err(e) => return self.fail(format!("{function}: {e}")),
        }
        self.state = machine;
        self.time = snap.time;
        self.outputs_stale = snap.outputs_stale;
        fmi2OK
    }
}

/// The fmi2Get/Set function family a variable belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TypeGroup {
    Real,
    Integer,
    Boolean,
    String,
}

impl TypeGroup {
    pub fn of(t: &VarType) -> TypeGroup {
        match t {
            VarType::Real { .. } => TypeGroup::Real,
            VarType::Integer | VarType::Enumeration { .. } => TypeGroup::Integer,
            VarType::Boolean => TypeGroup::Boolean,
        }
    }
    fn getter(self, set: bool) -> String {
        let verb = if set { "fmi2Set" } else { "fmi2Get" };
        let ty = match self {
            TypeGroup::Real => "Real",
            TypeGroup::Integer => "Integer",
            TypeGroup::Boolean => "Boolean",
            TypeGroup::String => "String",
        };
        format!("{verb}{ty}")
    }
}

fn kind_name(var: &Variable) -> &'static str {
    match var.causality {
        Causality::Input => "input",
        _ => "parameter",
    }
}

/// FMI 2.0 rules for which variables fmi2Set* may change in which state.
fn settable(var: &Variable, state: MachineState) -> Result<(), &'static str> {
    match var.causality {
        Causality::Output => return Err("it is an output"),
        Causality::CalculatedParameter => return Err("it is a calculated parameter"),
        Causality::Local => return Err("it is a local variable"),
        _ => {}
    }
    if var.variability == Variability::Constant {
        return Err("it is a constant");
    }
    let initial_settable = var.causality == Causality::Input
        || matches!(var.initial, Some(Initial::Exact) | Some(Initial::Approx));
    match state {
        S::Instantiated | S::InitializationMode if initial_settable => Ok(()),
        S::StepComplete
            if var.causality == Causality::Input || var.variability == Variability::Tunable =>
        {
            Ok(())
        }
        S::StepComplete => {
            Err("it is a fixed parameter, which can only be set before fmi2ExitInitializationMode")
        }
        _ => Err("not in this state"),
    }
}
