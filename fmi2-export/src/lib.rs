//! An FMI 2.0 Co-Simulation export layer that knows nothing of buildings.
//!
//! A model declares its variables in one [`layout!`] list (a [`VariableTable`] and the typed
//! [`Vr`] value references it reads and writes through [`Values`]) and implements [`Model`] (its
//! physics); the [`export_fmi2_cs!`] macro, invoked once in a thin cdylib crate, generates the 34
//! C entry points of an FMI 2.0 Co-Simulation FMU. Those call the generic functions of [`ffi`],
//! which check their arguments and the state machine in [`instance`], catch panics, and hand the
//! model its value vector. `examples/gain_integrator.rs` is the smallest complete model.
//!
//! Why not the `fmi-export` crate: it targets FMI 3.0 only; FMPy, OpenModelica and the tools this
//! project is for import FMI 2.0, so the 2.0 plumbing is written here.

pub mod description;
mod export;
pub mod ffi;
pub mod instance;
mod layout;
pub mod logger;
pub mod state;
#[cfg(feature = "testing")]
pub mod testing;
pub mod types;
pub mod variables;

pub use description::{
    content_guid, model_description_xml, DefaultExperiment, ModelInfo, DEFAULT_EXPERIMENT,
    LOG_CATEGORIES,
};
pub use logger::Logger;
pub use variables::{
    Causality, EnumerationType, Initial, Range, Unit, Values, VarType, Variability, Variable,
    VariableTable, Vr, VrRange, NON_NEGATIVE, UNBOUNDED,
};

use std::path::Path;

/// What a model's doStep reports.
#[derive(Debug, PartialEq)]
pub enum StepOutcome {
    /// The step was taken; outputs are up to date.
    Done,
    /// The step could not be taken (for example the integrator failed); the model's state is as
    /// it was before the step, so a master may retry with a smaller step or restore a state.
    Discard(String),
}

/// fmi2ExitInitializationMode's moment: the instance's start time and its logger.
#[derive(Clone, Copy)]
pub struct Start<'a> {
    pub t: f64,
    pub log: &'a Logger,
}

/// One fmi2DoStep: from `t` to `t + h`, and the instance's logger.
#[derive(Clone, Copy)]
pub struct Step<'a> {
    pub t: f64,
    pub h: f64,
    pub log: &'a Logger,
}

/// A model behind an FMU: its variable table and its physics. The model value itself is the
/// fixed part (typically the value references of its variables); what initialization sets up is
/// its [`Model::Running`] state, which the export layer keeps (none before
/// fmi2ExitInitializationMode and after fmi2Reset), saves and restores with the FMU state.
///
/// All variable values live in the instance's [`Values`] (indexed by value reference, laid out by
/// the model's [`VariableTable`]); the model reads its parameters and inputs from them and writes
/// its outputs and calculated parameters into them.
pub trait Model: Clone + Send + 'static {
    /// Whether outputs depend directly on inputs (declared feedthrough). Such a model's outputs
    /// are recomputed lazily by [`Model::update_outputs`] when read after a step or after inputs
    /// changed, so its doStep need not compute them.
    const OUTPUTS_DEPEND_ON_INPUTS: bool = false;

    /// The internal state set up by [`Model::initialize`] (everything not in the value vector).
    type Running: Clone + Send + 'static;

    /// Build the description and a model for the FMU's resources folder (`None`: the built-in
    /// default configuration). Called at fmi2Instantiate and by the packaging tool.
    fn describe(resources: Option<&Path>) -> Result<(ModelInfo, Self), String>;

    /// fmi2ExitInitializationMode: check every parameter (an `Err` names the parameter, its value
    /// and its allowed range), set up the internal state, and write the outputs and calculated
    /// parameters at the start time into `values`.
    fn initialize(&self, values: &mut Values, start: Start) -> Result<Self::Running, String>;

    /// fmi2DoStep from `step.t` to `step.t + step.h` with the inputs in `values` held; write the
    /// outputs at the end of the step. Must not allocate.
    fn do_step(&self, running: &mut Self::Running, values: &mut Values, step: Step) -> StepOutcome;

    /// Recompute the outputs that feed through from inputs changed since the last step (only for
    /// models that declare output dependencies on inputs). Must not allocate.
    fn update_outputs(&self, _running: &mut Self::Running, _values: &mut Values) {}

    /// Append the internal state to `out`.
    fn save_state(&self, running: &Self::Running, out: &mut Vec<f64>);

    /// Rebuild the internal state [`Model::save_state`] wrote into `data`. `values` is the value
    /// vector saved with it (parameters included), so the model can set itself up for those
    /// parameters; `current` is the instance's present state, which it may reuse when the
    /// parameters are the same. `Err` if `data` does not fit.
    fn restore_state(
        &self,
        current: Option<&Self::Running>,
        values: &Values,
        data: &[f64],
    ) -> Result<Self::Running, String>;
}
