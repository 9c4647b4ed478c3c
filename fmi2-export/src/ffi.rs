//! The C side: one generic function per FMI 2.0 entry point, which the
//! [`export_fmi2_cs!`](crate::export_fmi2_cs) macro (in `export.rs`) exports for a concrete model
//! from a cdylib.
//!
//! Every function checks its pointers before use, runs the call inside `catch_unwind` so that a
//! panic never crosses the C boundary (it becomes fmi2Error with a logged message, and the
//! instance goes to the error state), and never writes to stdout or stderr.

use crate::instance::{allowed, Instance, MachineState, TypeGroup, INSTANCE_TAG};
use crate::logger::Logger;
use crate::state::{self, Snapshot, SNAPSHOT_TAG};
use crate::types::*;
use crate::Model;
use std::cell::{Cell, RefCell};
use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::Once;

thread_local! {
    static IN_FMI_CALL: Cell<bool> = const { Cell::new(false) };
    static LAST_PANIC: RefCell<String> = const { RefCell::new(String::new()) };
}

/// A panic hook that keeps panics inside FMI calls off stderr (their message is logged through
/// the importer's callback instead) and leaves every other panic to the previous hook. It and the
/// list of live FMU-state addresses (`state.rs`) are the library's only process-wide state; neither
/// holds instance data.
fn install_panic_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_FMI_CALL.with(|c| c.get()) {
                let msg = info
                    .payload()
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| info.payload().downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "unknown panic".into());
                let location = info
                    .location()
                    .map(|l| format!(" at {}:{}", l.file(), l.line()))
                    .unwrap_or_default();
                LAST_PANIC.with(|p| *p.borrow_mut() = format!("{msg}{location}"));
            } else {
                previous(info);
            }
        }));
    });
}

/// Run `f`, turning a panic into `Err(message)`.
fn guarded<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    install_panic_hook();
    let was = IN_FMI_CALL.with(|c| c.replace(true));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_FMI_CALL.with(|c| c.set(was));
    r.map_err(|_| LAST_PANIC.with(|p| std::mem::take(&mut *p.borrow_mut())))
}

/// Resolve `c` to an instance and run `f` on it, guarded.
///
/// # Safety
/// `c` must be null or a pointer returned by this library's fmi2Instantiate and not yet freed.
unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error; // no instance, so no logger to say why
    }
    let inst = &mut *(c as *mut Instance<M>);
    if inst.tag != INSTANCE_TAG {
        return fmi2Error;
    }
    let ptr = inst as *mut Instance<M>;
    match guarded(|| f(&mut *ptr)) {
        Ok(s) => s,
        Err(panic) => {
            let inst = &mut *ptr;
            inst.state = MachineState::Error;
            inst.log.error(&format!("{function}: internal error (panic: {panic}); the instance is now in the error state, call fmi2Reset or fmi2FreeInstance"));
            fmi2Error
        }
    }
}

/// The `Ok` value, or return the `Err` status from the enclosing function (closure).
macro_rules! or_return {
    ($result:expr) => {
        match $result {
            Ok(v) => v,
            Err(status) => return status,
        }
    };
}

/// A slice from a C array, refusing a null pointer with a non-zero length.
unsafe fn slice<'a, T>(
    inst_log: &Logger,
    function: &str,
    what: &str,
    ptr: *const T,
    n: usize,
) -> Result<&'a [T], fmi2Status> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        inst_log.error(&format!(
            "{function}: {what} is a null pointer but its length is {n}"
        ));
        Err(fmi2Error)
    } else {
        Ok(std::slice::from_raw_parts(ptr, n))
    }
}

unsafe fn slice_mut<'a, T>(
    inst_log: &Logger,
    function: &str,
    what: &str,
    ptr: *mut T,
    n: usize,
) -> Result<&'a mut [T], fmi2Status> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        inst_log.error(&format!(
            "{function}: {what} is a null pointer but its length is {n}"
        ));
        Err(fmi2Error)
    } else {
        Ok(std::slice::from_raw_parts_mut(ptr, n))
    }
}

unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

/// The resources folder from fmuResourceLocation (a `file:` URI, or a plain path).
fn resource_path(location: &str) -> Option<PathBuf> {
    if location.starts_with("file:") {
        if let Ok(u) = url::Url::parse(location) {
            if let Ok(p) = u.to_file_path() {
                return Some(p);
            }
        }
        // "file:/path" without authority, as some importers write it
        return Some(PathBuf::from(location.trim_start_matches("file:")));
    }
    Some(PathBuf::from(location))
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// The arguments must follow the FMI 2.0 contract of fmi2Instantiate (strings NUL-terminated or
/// null, `functions` null or pointing to a valid callback struct).
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    let functions = *functions;
    if functions.logger.is_none() {
        return std::ptr::null_mut(); // FMI 2.0 requires a logger; there is nowhere to say why
    }
    let name = c_str(instance_name).unwrap_or("");
    let log = Logger::new(
        functions.logger,
        functions.componentEnvironment,
        if name.is_empty() { "(unnamed)" } else { name },
        logging_on != 0,
    );
    let r = guarded(|| -> Result<Box<Instance<M>>, (Option<Logger>, String)> {
        if instance_name.is_null() || name.is_empty() {
            return Err((
                Some(log),
                "fmi2Instantiate: instanceName must be a non-empty string".into(),
            ));
        }
        if fmu_type != fmi2CoSimulation {
            let what = if fmu_type == fmi2ModelExchange {
                "Model Exchange".to_string()
            } else {
                format!("fmuType {fmu_type}")
            };
            return Err((Some(log), format!("fmi2Instantiate: this FMU supports Co-Simulation only, but {what} was requested")));
        }
        let Some(guid) = c_str(guid) else {
            return Err((
                Some(log),
                "fmi2Instantiate: fmuGUID is a null pointer".into(),
            ));
        };
        let resources = c_str(resource_location).and_then(resource_path);
        Instance::<M>::new(log, guid, resources.as_deref())
            .map(Box::new)
            .map_err(|(l, m)| (Some(l), m))
    });
    match r {
        Ok(Ok(inst)) => Box::into_raw(inst) as fmi2Component,
        Ok(Err((log, msg))) => {
            if let Some(log) = log {
                log.error(&msg);
            }
            std::ptr::null_mut()
        }
        Err(panic) => {
            Logger::new(functions.logger, functions.componentEnvironment, name, true)
                .error(&format!("fmi2Instantiate: internal error (panic: {panic})"));
            std::ptr::null_mut()
        }
    }
}

/// # Safety
/// `c` must be null or a live instance of this library.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() || (*(c as *mut Instance<M>)).tag != INSTANCE_TAG {
        return;
    }
    let _ = guarded(|| {
        let mut inst = Box::from_raw(c as *mut Instance<M>);
        inst.log.event("fmi2FreeInstance");
        inst.tag = 0; // a second free of the same pointer is then refused, if the memory survives
        drop(inst);
    });
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
        let cats = or_return!(slice(
            &inst.log,
            "fmi2SetDebugLogging",
            "categories",
            categories,
            n,
        ));
        if cats.is_empty() {
            inst.log.set_all(on != 0);
            return fmi2OK;
        }
        // Check all names before switching any, so a refused call changes nothing.
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            match c_str(p) {
                Some(s) => names.push(s),
                None => {
                    inst.log.error(
                        "fmi2SetDebugLogging: a category name is a null pointer or not UTF-8",
                    );
                    return fmi2Error;
                }
            }
        }
        let mut trial = Logger::new(None, std::ptr::null_mut(), "", false);
        for name in &names {
            if let Err(e) = trial.set_category(name, true) {
                inst.log.error(&format!("fmi2SetDebugLogging: {e}"));
                return fmi2Error;
            }
        }
        for name in names {
            let _ = inst.log.set_category(name, on != 0);
        }
        fmi2OK
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tol_defined: fmi2Boolean,
    tol: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetupExperiment", |inst| {
        inst.log.call(|| format!("fmi2SetupExperiment(toleranceDefined={tol_defined}, tolerance={tol}, startTime={start}, stopTimeDefined={stop_defined}, stopTime={stop})"));
        inst.setup_experiment(
            (tol_defined != 0).then_some(tol),
            start,
            (stop_defined != 0).then_some(stop),
        )
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2EnterInitializationMode", |inst| {
        inst.enter_initialization_mode()
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2ExitInitializationMode", |inst| {
        inst.exit_initialization_mode()
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2Terminate", |inst| inst.terminate())
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2Reset", |inst| inst.reset())
}

macro_rules! getter {
    ($fname:ident, $cname:literal, $ty:ty, $group:expr, $conv:expr) => {
        /// # Safety
        /// FMI 2.0 contract.
        pub unsafe fn $fname<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            value: *mut $ty,
        ) -> fmi2Status {
            with_instance::<M>(c, $cname, |inst| {
                let vrs = or_return!(slice(&inst.log, $cname, "vr", vr, n));
                let out = or_return!(slice_mut(&inst.log, $cname, "value", value, n));
                let conv: fn(f64) -> $ty = $conv;
                inst.get($cname, $group, vrs, |i, v| out[i] = conv(v))
            })
        }
    };
}

getter!(get_real, "fmi2GetReal", fmi2Real, TypeGroup::Real, |v| v);
getter!(
    get_integer,
    "fmi2GetInteger",
    fmi2Integer,
    TypeGroup::Integer,
    |v| v as fmi2Integer
);
getter!(
    get_boolean,
    "fmi2GetBoolean",
    fmi2Boolean,
    TypeGroup::Boolean,
    |v| if v != 0.0 { fmi2True } else { fmi2False }
);

macro_rules! setter {
    ($fname:ident, $cname:literal, $ty:ty, $group:expr, $conv:expr) => {
        /// # Safety
        /// FMI 2.0 contract.
        pub unsafe fn $fname<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            value: *const $ty,
        ) -> fmi2Status {
            with_instance::<M>(c, $cname, |inst| {
                let vrs = or_return!(slice(&inst.log, $cname, "vr", vr, n));
                let vals = or_return!(slice(&inst.log, $cname, "value", value, n));
                let conv: fn($ty) -> f64 = $conv;
                inst.set($cname, $group, vrs, |i| conv(vals[i]))
            })
        }
    };
}

setter!(set_real, "fmi2SetReal", fmi2Real, TypeGroup::Real, |v| v);
setter!(
    set_integer,
    "fmi2SetInteger",
    fmi2Integer,
    TypeGroup::Integer,
    |v| v as f64
);
setter!(
    set_boolean,
    "fmi2SetBoolean",
    fmi2Boolean,
    TypeGroup::Boolean,
    |v| if v != 0 { 1.0 } else { 0.0 }
);

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetString", |inst| {
        let vrs = or_return!(slice(&inst.log, "fmi2GetString", "vr", vr, n));
        if slice_mut(&inst.log, "fmi2GetString", "value", value, n).is_err() {
            return fmi2Error;
        }
        // This FMU has no String variables: any value reference is refused with its reason.
        inst.get("fmi2GetString", TypeGroup::String, vrs, |_, _| {})
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetString", |inst| {
        let vrs = or_return!(slice(&inst.log, "fmi2SetString", "vr", vr, n));
        if slice(&inst.log, "fmi2SetString", "value", value, n).is_err() {
            return fmi2Error;
        }
        inst.set("fmi2SetString", TypeGroup::String, vrs, |_| 0.0)
    })
}

/// `p` as one of this library's live states; `None` (without following `p`) for anything else.
unsafe fn snapshot_ref<'a>(p: fmi2FMUstate) -> Option<&'a mut Snapshot> {
    if !state::is_live(p) {
        return None;
    }
    let s = &mut *(p as *mut Snapshot);
    (s.tag == SNAPSHOT_TAG).then_some(s)
}

/// An `fmi2FMUstate*` argument that is itself one of this library's states: the caller passed the
/// state where the standard asks for its address (fmusim 0.0.39 does in fmi2FreeFMUstate). Logged.
fn state_given_for_its_address<M: Model>(
    inst: &Instance<M>,
    function: &str,
    state: *mut fmi2FMUstate,
) -> bool {
    let given = state::is_live(state as fmi2FMUstate);
    if given {
        inst.log.error(&format!("{function}: FMUstate is a state, not its address: this argument is an fmi2FMUstate* (pass &state)"));
    }
    given
}

/// `state` as one of this library's live states; else logged (`function` named) and `None`.
unsafe fn given_snapshot<'a, M: Model>(
    inst: &Instance<M>,
    function: &str,
    state: fmi2FMUstate,
) -> Option<&'a mut Snapshot> {
    let snap = snapshot_ref(state);
    if snap.is_none() {
        inst.log.error(&format!(
            "{function}: FMUstate is NULL or not a state made by this FMU"
        ));
    }
    snap
}

/// Whether the `fmi2FMUstate*` a state is to be written to is refused (null, or a state
/// itself); logged.
fn state_destination_refused<M: Model>(
    inst: &Instance<M>,
    function: &str,
    state: *mut fmi2FMUstate,
) -> bool {
    if state.is_null() {
        inst.log
            .error(&format!("{function}: FMUstate is a null pointer"));
        return true;
    }
    state_given_for_its_address(inst, function, state)
}

/// Write `snap` to `*state`: a new state where `*state` is NULL, else over the live state there.
///
/// # Safety
/// `state` is a valid, non-null `fmi2FMUstate*`.
unsafe fn store_snapshot<M: Model>(
    inst: &Instance<M>,
    function: &str,
    state: *mut fmi2FMUstate,
    snap: Snapshot,
) -> fmi2Status {
    if (*state).is_null() {
        let new = Box::into_raw(Box::new(snap));
        state::register(new);
        *state = new as fmi2FMUstate;
    } else if let Some(existing) = snapshot_ref(*state) {
        *existing = snap;
    } else {
        inst.log.error(&format!(
            "{function}: *FMUstate is neither NULL nor a state made by this FMU"
        ));
        return fmi2Error;
    }
    fmi2OK
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetFMUstate", |inst| {
        if let Err(s) = inst.check_state("fmi2GetFMUstate", allowed::ANY) {
            return s;
        }
        if state_destination_refused(inst, "fmi2GetFMUstate", state) {
            return fmi2Error;
        }
        store_snapshot(inst, "fmi2GetFMUstate", state, inst.snapshot())
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetFMUstate", |inst| {
        if let Err(s) = inst.check_state("fmi2SetFMUstate", allowed::ANY) {
            return s;
        }
        match given_snapshot(inst, "fmi2SetFMUstate", state) {
            Some(snap) => inst.restore("fmi2SetFMUstate", snap),
            None => fmi2Error,
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2FreeFMUstate", |inst| {
        if state.is_null() {
            return fmi2OK; // nothing to free
        }
        if state_given_for_its_address(inst, "fmi2FreeFMUstate", state) {
            return fmi2Error;
        }
        if (*state).is_null() {
            return fmi2OK; // nothing to free
        }
        match snapshot_ref(*state) {
            Some(snap) => {
                state::unregister(*state);
                snap.tag = 0;
                drop(Box::from_raw(snap as *mut Snapshot));
                *state = std::ptr::null_mut();
                fmi2OK
            }
            None => {
                inst.log
                    .error("fmi2FreeFMUstate: FMUstate is not a state made by this FMU");
                fmi2Error
            }
        }
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
        let Some(snap) = given_snapshot(inst, "fmi2SerializedFMUstateSize", state) else {
            return fmi2Error;
        };
        if size.is_null() {
            inst.log
                .error("fmi2SerializedFMUstateSize: size is a null pointer");
            return fmi2Error;
        }
        *size = snap.serialize(inst.info.model_identifier, &inst.guid).len();
        fmi2OK
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SerializeFMUstate", |inst| {
        let Some(snap) = given_snapshot(inst, "fmi2SerializeFMUstate", state) else {
            return fmi2Error;
        };
        let bytes = snap.serialize(inst.info.model_identifier, &inst.guid);
        if size < bytes.len() {
            inst.log.error(&format!(
                "fmi2SerializeFMUstate: the buffer holds {size} bytes, the state needs {}",
                bytes.len()
            ));
            return fmi2Error;
        }
        let dst = or_return!(slice_mut(
            &inst.log,
            "fmi2SerializeFMUstate",
            "serializedState",
            out as *mut u8,
            bytes.len(),
        ));
        dst.copy_from_slice(&bytes);
        fmi2OK
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    data: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
        let bytes = or_return!(slice(
            &inst.log,
            "fmi2DeSerializeFMUstate",
            "serializedState",
            data as *const u8,
            size,
        ));
        if state_destination_refused(inst, "fmi2DeSerializeFMUstate", state) {
            return fmi2Error;
        }
        let snap = match Snapshot::deserialize(bytes, inst.info.model_identifier, &inst.guid) {
            Ok(s) => s,
            Err(e) => {
                inst.log.error(&format!("fmi2DeSerializeFMUstate: {e}"));
                return fmi2Error;
            }
        };
        if snap.values.len() != inst.values.len() || MachineState::from_u8(snap.machine).is_none() {
            inst.log.error("fmi2DeSerializeFMUstate: the serialized state does not fit this instance's variables");
            return fmi2Error;
        }
        // Check the model part now, so a bad state is refused here rather than at fmi2SetFMUstate.
        if let Err(e) = inst.restored(&snap) {
            inst.log.error(&format!("fmi2DeSerializeFMUstate: {e}"));
            return fmi2Error;
        }
        store_snapshot(inst, "fmi2DeSerializeFMUstate", state, snap)
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_directional_derivative<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetDirectionalDerivative", |inst| {
        inst.log.error("fmi2GetDirectionalDerivative is not supported (providesDirectionalDerivative=\"false\")");
        fmi2Error
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_real_input_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetRealInputDerivatives", |inst| {
        inst.log.error("fmi2SetRealInputDerivatives is not supported (canInterpolateInputs=\"false\"): inputs are held constant over a step");
        fmi2Error
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_real_output_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetRealOutputDerivatives", |inst| {
        inst.log.error(
            "fmi2GetRealOutputDerivatives is not supported (maxOutputDerivativeOrder=\"0\")",
        );
        fmi2Error
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2DoStep", |inst| {
        inst.log.call(|| {
            format!("fmi2DoStep(currentCommunicationPoint={t}, communicationStepSize={h})")
        });
        inst.do_step(t, h)
    })
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2CancelStep", |inst| {
        inst.log.error("fmi2CancelStep: this FMU never runs a step asynchronously (canRunAsynchronuously=\"false\"), so there is no step to cancel");
        fmi2Error
    })
}

unsafe fn status_common<M: Model, T>(
    c: fmi2Component,
    function: &str,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    with_instance::<M>(c, function, |inst| {
        if let Err(s) = inst.check_state(function, allowed::STATUS) {
            return s;
        }
        if value.is_null() {
            inst.log
                .error(&format!("{function}: value is a null pointer"));
            return fmi2Error;
        }
        match answer(inst, kind) {
            Some(v) => {
                *value = v;
                fmi2OK
            }
            None => {
                inst.log.discard(&format!("{function}: status kind {kind} is not available from this FMU (it never returns fmi2Pending)"));
                fmi2Discard
            }
        }
    })
}

/// fmi2Get*Status for one type: `answer` gives the value of a status kind, `None` for one this
/// FMU does not provide.
macro_rules! status_getter {
    ($fname:ident, $cname:literal, $ty:ty, $answer:expr) => {
        /// # Safety
        /// FMI 2.0 contract.
        pub unsafe fn $fname<M: Model>(
            c: fmi2Component,
            kind: fmi2StatusKind,
            value: *mut $ty,
        ) -> fmi2Status {
            status_common::<M, _>(c, $cname, kind, value, $answer)
        }
    };
}

status_getter!(get_status, "fmi2GetStatus", fmi2Status, |_, _| None);
status_getter!(get_real_status, "fmi2GetRealStatus", fmi2Real, |inst, k| (k
    == fmi2LastSuccessfulTime)
    .then_some(inst.time));
status_getter!(
    get_integer_status,
    "fmi2GetIntegerStatus",
    fmi2Integer,
    |_, _| None
);
status_getter!(
    get_boolean_status,
    "fmi2GetBooleanStatus",
    fmi2Boolean,
    |_, k| (k == fmi2Terminated).then_some(fmi2False)
);
status_getter!(
    get_string_status,
    "fmi2GetStringStatus",
    fmi2String,
    |_, _| None
);
