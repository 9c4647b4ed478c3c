//! An FMI 2.0 Co-Simulation export layer that knows nothing of buildings.
//!
//! A model implements [`Model`] (its physics behind a variable table); the [`export_fmi2_cs!`]
//! macro, invoked once in a thin cdylib crate, generates the 34 C entry points of an FMI 2.0
//! Co-Simulation FMU. Those call the generic functions of [`ffi`], which check their arguments
//! and the state machine in [`instance`], catch panics, and hand the model plain Rust slices.
//!
//! Why not the `fmi-export` crate: it targets FMI 3.0 only; FMPy, OpenModelica and the tools this
//! project is for import FMI 2.0, so the 2.0 plumbing is written here.

pub mod description;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod state;
#[cfg(feature = "testing")]
pub mod testing;
pub mod types;
pub mod variables;

pub use description::{
    content_guid, model_description_xml, DefaultExperiment, ModelInfo, LOG_CATEGORIES,
};
pub use logger::Logger;
pub use variables::{
    Causality, EnumerationType, Initial, Unit, VarType, Variability, Variable, VariableTable,
    VrRange,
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

/// A model behind an FMU. All variable values live in the instance's value vector (indexed by
/// value reference, laid out by the model's [`VariableTable`]); the model reads its parameters and
/// inputs from it and writes its outputs and calculated parameters into it.
pub trait Model: Sized + Send + 'static {
    /// Whether outputs depend directly on inputs (declared feedthrough). Such a model's outputs
    /// are recomputed lazily by [`Model::update_outputs`] when read after a step or after inputs
    /// changed, so its doStep need not compute them.
    const OUTPUTS_DEPEND_ON_INPUTS: bool = false;

    /// Build the description and a model for the FMU's resources folder (`None`: the built-in
    /// default configuration). Called at fmi2Instantiate and by the packaging tool.
    fn describe(resources: Option<&Path>) -> Result<(ModelInfo, Self), String>;

    /// fmi2ExitInitializationMode: check every parameter (an `Err` names the parameter, its value
    /// and its allowed range), set up the internal state, and write the outputs and calculated
    /// parameters at the start time into `values`.
    fn initialize(
        &mut self,
        values: &mut [f64],
        start_time: f64,
        log: &Logger,
    ) -> Result<(), String>;

    /// fmi2DoStep from `t` to `t + h` with the inputs in `values` held; write the outputs at
    /// `t + h`. Must not allocate.
    fn do_step(&mut self, values: &mut [f64], t: f64, h: f64, log: &Logger) -> StepOutcome;

    /// Recompute the outputs that feed through from inputs changed since the last step (only for
    /// models that declare output dependencies on inputs). Must not allocate.
    fn update_outputs(&mut self, _values: &mut [f64]) {}

    /// Append the internal state (everything not in the value vector) to `out`.
    fn save_state(&self, out: &mut Vec<f64>);

    /// Restore what [`Model::save_state`] wrote. `values` is the value vector saved with it
    /// (parameters included), so a model that was not initialized, or was initialized with other
    /// parameters, can rebuild itself first. `Err` if `data` does not fit.
    fn restore_state(&mut self, values: &[f64], data: &[f64]) -> Result<(), String>;
}
