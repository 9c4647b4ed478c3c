//! Importer-side helpers for in-process tests of an FMU's C entry points (feature `testing`):
//! [`TestInstance`], the harness every FMU crate's tests drive their model with.
//!
//! The logger is fmi-sys's C `callback_logger_handler` (a real variadic C function, which stable
//! Rust cannot define), which formats the message and hands it to the `log` crate; `Collector`
//! records every message by instance name so a test can assert what the FMU said.

use crate::types::*;
use crate::{content_guid, ffi, Causality, Model, ModelInfo};
use std::collections::{BTreeMap, BTreeSet};
use std::ffi::CString;
use std::marker::PhantomData;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, Once};

/// The official FMI 2.0 types (bindgen output of the standard's headers).
pub use fmi_sys::fmi2 as sys;

#[derive(Clone, Debug)]
pub struct Message {
    pub instance: String,
    pub level: log::Level,
    pub text: String,
}

static MESSAGES: Mutex<Vec<Message>> = Mutex::new(Vec::new());

struct Collector;

impl log::Log for Collector {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        MESSAGES.lock().unwrap().push(Message {
            instance: record.target().to_string(),
            level: record.level(),
            text: record.args().to_string(),
        });
    }
    fn flush(&self) {}
}

/// Route log messages to the collector (idempotent).
pub fn init() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        log::set_boxed_logger(Box::new(Collector)).expect("no other logger in FMU tests");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Callbacks with the fmi-sys C logger (and no memory functions: the FMU declares
/// canNotUseMemoryManagementFunctions).
pub fn callbacks() -> fmi2CallbackFunctions {
    init();
    // fmi-sys's C handler has exactly the fmi2CallbackLogger type (the aliases resolve to the same
    // function-pointer type), which the compiler checks here.
    let logger: fmi2CallbackLogger = Some(fmi_sys::fmi2::logger::callback_logger_handler);
    fmi2CallbackFunctions {
        logger,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Every message logged so far by `instance`.
pub fn messages(instance: &str) -> Vec<Message> {
    MESSAGES
        .lock()
        .unwrap()
        .iter()
        .filter(|m| m.instance == instance)
        .cloned()
        .collect()
}

/// Remove and return `instance`'s messages.
pub fn take_messages(instance: &str) -> Vec<Message> {
    let mut all = MESSAGES.lock().unwrap();
    let (mine, rest): (Vec<_>, Vec<_>) = all.drain(..).partition(|m| m.instance == instance);
    *all = rest;
    mine
}

/// The last error message of `instance`, if any.
pub fn last_error(instance: &str) -> Option<String> {
    messages(instance)
        .into_iter()
        .rev()
        .find(|m| m.level == log::Level::Error)
        .map(|m| m.text)
}

/// An instance of model `M` driven in process through the generic FMI functions of
/// [`crate::ffi`], which the entry points of `export_fmi2_cs!(M)` are one-line calls to, as an
/// importer would drive it: the one test harness of every FMU crate. Freed when dropped.
pub struct TestInstance<M: Model> {
    /// The component, for calling the crate's exported `fmi2*` functions directly.
    pub c: fmi2Component,
    pub name: String,
    /// The description of this instance (the one for its resources).
    pub info: ModelInfo,
    model: PhantomData<M>,
}

impl<M: Model> Drop for TestInstance<M> {
    fn drop(&mut self) {
        unsafe { ffi::free_instance::<M>(self.c) }
    }
}

impl<M: Model> TestInstance<M> {
    /// The GUID of the FMU for `resources` (`None`: the built-in default configuration).
    pub fn guid(resources: Option<&Path>) -> String {
        content_guid(&M::describe(resources).expect("model description").0)
    }

    /// Instantiate the built-in default configuration with its GUID; panics if refused.
    pub fn instantiate(name: &str) -> Self {
        Self::try_instantiate(name, None, &Self::guid(None))
            .unwrap_or_else(|| panic!("fmi2Instantiate refused: {:?}", last_error(name)))
    }

    /// Instantiate with `resources` (a resources folder) or the built-in default; `None` if
    /// fmi2Instantiate returns null (its reason is in [`last_error`]).
    pub fn try_instantiate(name: &str, resources: Option<&Path>, guid: &str) -> Option<Self> {
        let cb = callbacks();
        let n = CString::new(name).unwrap();
        let g = CString::new(guid).unwrap();
        let uri = resources.map(|p| CString::new(format!("file://{}", p.display())).unwrap());
        let c = unsafe {
            ffi::instantiate::<M>(
                n.as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr()),
                &cb,
                0,
                0,
            )
        };
        if c.is_null() {
            return None;
        }
        let info = M::describe(resources).ok()?.0;
        Some(Self {
            c,
            name: name.into(),
            info,
            model: PhantomData,
        })
    }

    /// The value reference of variable `name`; panics if there is none.
    pub fn vr(&self, name: &str) -> fmi2ValueReference {
        self.info
            .table
            .find(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .0
    }

    pub fn set(&self, name: &str, v: f64) -> fmi2Status {
        let vr = self.vr(name);
        unsafe { ffi::set_real::<M>(self.c, &vr, 1, &v) }
    }

    pub fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        let vr = self.vr(name);
        unsafe { ffi::set_integer::<M>(self.c, &vr, 1, &v) }
    }

    pub fn set_bool(&self, name: &str, v: bool) -> fmi2Status {
        let vr = self.vr(name);
        let b = v as fmi2Boolean;
        unsafe { ffi::set_boolean::<M>(self.c, &vr, 1, &b) }
    }

    /// The Real variable `name`; panics (with the FMU's error) unless fmi2GetReal returns OK.
    pub fn get(&self, name: &str) -> f64 {
        let vr = self.vr(name);
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { ffi::get_real::<M>(self.c, &vr, 1, &mut v) },
            fmi2OK,
            "{:?}",
            last_error(&self.name)
        );
        v
    }

    /// Every Real output, in value-reference order.
    pub fn outputs(&self) -> Vec<f64> {
        let vrs: Vec<fmi2ValueReference> = self
            .info
            .table
            .vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| i as fmi2ValueReference)
            .collect();
        let mut out = vec![f64::NAN; vrs.len()];
        assert_eq!(
            unsafe { ffi::get_real::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            fmi2OK
        );
        out
    }

    /// fmi2SetupExperiment (start 0, no tolerance or stop time), then
    /// fmi2EnterInitializationMode.
    pub fn enter_init(&self) -> fmi2Status {
        unsafe {
            assert_eq!(
                ffi::setup_experiment::<M>(self.c, 0, 0.0, 0.0, 0, 0.0),
                fmi2OK
            );
            ffi::enter_initialization_mode::<M>(self.c)
        }
    }

    pub fn exit_init(&self) -> fmi2Status {
        unsafe { ffi::exit_initialization_mode::<M>(self.c) }
    }

    /// Enter initialization mode (asserted) and return what fmi2ExitInitializationMode says.
    pub fn try_init(&self) -> fmi2Status {
        assert_eq!(self.enter_init(), fmi2OK);
        self.exit_init()
    }

    /// Initialize; panics (with the FMU's error) unless both calls return OK.
    pub fn init(&self) {
        assert_eq!(self.try_init(), fmi2OK, "{:?}", last_error(&self.name));
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { ffi::do_step::<M>(self.c, t, h, 1) }
    }

    /// fmi2GetFMUstate into a new FMU state (asserted OK); free it with the crate's
    /// fmi2FreeFMUstate.
    pub fn get_fmu_state(&self) -> fmi2FMUstate {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe { ffi::get_fmu_state::<M>(self.c, &mut state) },
            fmi2OK,
            "{:?}",
            last_error(&self.name)
        );
        state
    }

    /// `state` serialized: fmi2SerializedFMUstateSize, then fmi2SerializeFMUstate (both asserted
    /// OK).
    // A test harness over an opaque handle from `get_fmu_state`, like fmi2FreeFMUstate's callers.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, state: fmi2FMUstate) -> Vec<fmi2Byte> {
        let mut size = 0;
        assert_eq!(
            unsafe { ffi::serialized_fmu_state_size::<M>(self.c, state, &mut size) },
            fmi2OK
        );
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(
            unsafe { ffi::serialize_fmu_state::<M>(self.c, state, bytes.as_mut_ptr(), size) },
            fmi2OK
        );
        bytes
    }

    /// `bytes` deserialized into a new FMU state that is then set on this instance (both calls
    /// asserted OK); returns the state, for fmi2FreeFMUstate.
    pub fn restore(&self, bytes: &[fmi2Byte]) -> fmi2FMUstate {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe {
                ffi::deserialize_fmu_state::<M>(self.c, bytes.as_ptr(), bytes.len(), &mut state)
            },
            fmi2OK,
            "{}",
            self.last_error()
        );
        assert_eq!(
            unsafe { ffi::set_fmu_state::<M>(self.c, state) },
            fmi2OK,
            "{}",
            self.last_error()
        );
        state
    }

    /// The instance's last error message ("" if none).
    pub fn last_error(&self) -> String {
        last_error(&self.name).unwrap_or_default()
    }

    /// Assert that a call on this instance returned fmi2Error with an error message that
    /// contains `needle` (what was wrong, in the FMU's words).
    #[track_caller]
    pub fn assert_refused(&self, status: fmi2Status, needle: &str) {
        assert_eq!(
            status, fmi2Error,
            "accepted; expected an error with {needle:?}"
        );
        let error = self.last_error();
        assert!(error.contains(needle), "{error}");
    }

    /// With parameter `name` set to a value its declared range allows but the model does not:
    /// entering initialization mode is accepted, leaving it is refused with `needle`, and once
    /// `name` is set to `corrected` (still in initialization mode) leaving is accepted.
    #[track_caller]
    pub fn assert_refused_at_exit_init(&self, name: &str, needle: &str, corrected: f64) {
        assert_eq!(self.enter_init(), fmi2OK);
        self.assert_refused(self.exit_init(), needle);
        assert_eq!(self.set(name, corrected), fmi2OK);
        assert_eq!(self.exit_init(), fmi2OK, "{}", self.last_error());
    }
}

/// Compile-time check that the `fmi2*` entry points in scope have exactly the types of the
/// official FMI 2.0 headers, as bindgen-translated by fmi-sys: a wrong argument type fails to
/// build. Invoke inside a test function of a crate that ran `export_fmi2_cs!` (or imports its
/// entry points).
#[macro_export]
macro_rules! check_official_signatures {
    () => {{
        use $crate::testing::sys;
        use $crate::types::fmi2CallbackFunctions;
        let _: sys::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
        let _: sys::fmi2GetVersionTYPE = Some(fmi2GetVersion);
        let _: sys::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
        // fmi2Instantiate takes our fmi2CallbackFunctions, a distinct Rust type: check every other
        // argument against the official types, and the struct field by field and by layout.
        let _: unsafe extern "C" fn(
            sys::fmi2String,
            sys::fmi2Type,
            sys::fmi2String,
            sys::fmi2String,
            *const fmi2CallbackFunctions,
            sys::fmi2Boolean,
            sys::fmi2Boolean,
        ) -> sys::fmi2Component = fmi2Instantiate;
        let ours = $crate::testing::callbacks();
        let _official = sys::fmi2CallbackFunctions {
            logger: ours.logger,
            allocateMemory: ours.allocateMemory,
            freeMemory: ours.freeMemory,
            stepFinished: ours.stepFinished,
            componentEnvironment: ours.componentEnvironment,
        };
        const _: () = assert!(
            std::mem::size_of::<fmi2CallbackFunctions>()
                == std::mem::size_of::<sys::fmi2CallbackFunctions>()
        );
        const _: () = assert!(
            std::mem::align_of::<fmi2CallbackFunctions>()
                == std::mem::align_of::<sys::fmi2CallbackFunctions>()
        );
        let _: sys::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
        let _: sys::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
        let _: sys::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
        let _: sys::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
        let _: sys::fmi2TerminateTYPE = Some(fmi2Terminate);
        let _: sys::fmi2ResetTYPE = Some(fmi2Reset);
        let _: sys::fmi2GetRealTYPE = Some(fmi2GetReal);
        let _: sys::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
        let _: sys::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
        let _: sys::fmi2GetStringTYPE = Some(fmi2GetString);
        let _: sys::fmi2SetRealTYPE = Some(fmi2SetReal);
        let _: sys::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
        let _: sys::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
        let _: sys::fmi2SetStringTYPE = Some(fmi2SetString);
        let _: sys::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
        let _: sys::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
        let _: sys::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
        let _: sys::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
        let _: sys::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
        let _: sys::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
        let _: sys::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
        let _: sys::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
        let _: sys::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
        let _: sys::fmi2DoStepTYPE = Some(fmi2DoStep);
        let _: sys::fmi2CancelStepTYPE = Some(fmi2CancelStep);
        let _: sys::fmi2GetStatusTYPE = Some(fmi2GetStatus);
        let _: sys::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
        let _: sys::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
        let _: sys::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
        let _: sys::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
    }};
}

thread_local! {
    static ALLOCATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// A global allocator that counts allocations and reallocations per thread (so tests running in
/// parallel do not disturb each other). Install it in a test crate with
/// `#[global_allocator] static A: CountingAllocator = CountingAllocator;` and read [`allocations`].
pub struct CountingAllocator;

unsafe impl std::alloc::GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, l: std::alloc::Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        std::alloc::System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: std::alloc::Layout) {
        std::alloc::System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: std::alloc::Layout, n: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        std::alloc::System.realloc(p, l, n)
    }
}

/// Allocations made on this thread so far (with [`CountingAllocator`] installed).
pub fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

/// The direct dependencies that `modelDescription.xml` declares: for each output (value
/// reference), the inputs listed in its `<ModelStructure><Outputs>` entry, read back from the
/// XML text (1-based indices there).
pub fn declared_output_dependencies(xml: &str) -> BTreeMap<u32, BTreeSet<u32>> {
    let start = xml
        .find("<Outputs>")
        .map_or(xml.len(), |i| i + "<Outputs>".len());
    let end = xml[start..].find("</Outputs>").map_or(start, |i| start + i);
    let attribute = |line: &str, name: &str| -> Option<String> {
        let key = format!(r#"{name}=""#);
        let from = line.find(&key)? + key.len();
        Some(line[from..from + line[from..].find('"')?].to_string())
    };
    let mut declared = BTreeMap::new();
    for line in xml[start..end].lines().filter(|l| l.contains("<Unknown")) {
        let index: u32 = attribute(line, "index").unwrap().parse().unwrap();
        let inputs = attribute(line, "dependencies")
            .unwrap_or_default()
            .split_whitespace()
            .map(|i| i.parse::<u32>().unwrap() - 1)
            .collect();
        declared.insert(index - 1, inputs);
    }
    declared
}

/// A resources folder of its own in the temporary directory (`name` and the process id, so that
/// test binaries running at once keep apart), holding each (file name, contents) of `files`.
pub fn resources_dir(name: &str, files: &[(&str, &str)]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (file, contents) in files {
        std::fs::write(dir.join(file), contents).unwrap();
    }
    dir
}

/// The settings of the named Integer (every value from min to max) and Boolean (false, true)
/// parameters of `info`: their full product, each as (name, value) pairs.
pub fn settings(info: &ModelInfo, names: &[&str]) -> Vec<Vec<(String, f64)>> {
    let mut all = vec![vec![]];
    for name in names {
        let var = info.table.vars[info.table.find(name).expect(name).index()].clone();
        let values: Vec<f64> = match var.var_type {
            crate::VarType::Boolean => vec![0.0, 1.0],
            _ => {
                let (lo, hi) = (var.min.expect(name) as i32, var.max.expect(name) as i32);
                (lo..=hi).map(f64::from).collect()
            }
        };
        all = all
            .into_iter()
            .flat_map(|s: Vec<(String, f64)>| {
                values.iter().map(move |&x| {
                    let mut s = s.clone();
                    s.push((name.to_string(), x));
                    s
                })
            })
            .collect();
    }
    all
}

/// What one probe of [`probe_direct_dependencies`] saw.
#[derive(Debug, Default)]
pub struct Probed {
    /// (output, input) pairs: the output moved when only that input changed.
    pub moved: BTreeSet<(u32, u32)>,
    /// The settings the model refused at initialization, with its reason.
    pub refused: Vec<(Vec<(String, f64)>, String)>,
}

/// Probe which outputs of model `M` feed through from which inputs, for every setting in
/// `settings`: initialize with the inputs `input(name, 0)`, take `steps` doSteps of `h` with the
/// inputs `input(name, k)` set before step k (so the state is not a trivial one), save the FMU
/// state and read the outputs; then, for each input in turn, restore that state, change only
/// that input (to `input(name, steps) + change(name)`) and read the outputs again, without a
/// step. An output that differs (in any bit) depends directly on the input: FMI 2.0's
/// ModelStructure must list it.
pub fn probe_direct_dependencies<M: Model>(
    resources: Option<&Path>,
    settings: &[Vec<(String, f64)>],
    input: &dyn Fn(&str, usize) -> f64,
    change: &dyn Fn(&str) -> f64,
    steps: usize,
    h: f64,
) -> Probed {
    let mut probed = Probed::default();
    let guid = TestInstance::<M>::guid(resources);
    static PROBES: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    for setting in settings {
        // A name of its own (tests probing in parallel keep their messages apart).
        let n = PROBES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let name = format!("probe-{}-{n}", std::process::id());
        let fmu = TestInstance::<M>::try_instantiate(&name, resources, &guid)
            .unwrap_or_else(|| panic!("instantiate: {:?}", last_error(&name)));
        let vars = &fmu.info.table.vars;
        let inputs: Vec<u32> = (0..vars.len() as u32)
            .filter(|&i| vars[i as usize].causality == Causality::Input)
            .collect();
        let outputs: Vec<u32> = (0..vars.len() as u32)
            .filter(|&i| vars[i as usize].causality == Causality::Output)
            .collect();
        for (p, x) in setting {
            let status = match fmu.info.table.vars[fmu.vr(p) as usize].var_type {
                crate::VarType::Real { .. } => fmu.set(p, *x),
                crate::VarType::Boolean => fmu.set_bool(p, *x != 0.0),
                _ => fmu.set_int(p, *x as i32),
            };
            assert_eq!(status, fmi2OK, "{p} = {x}: {}", fmu.last_error());
        }
        let set_inputs = |k: usize| {
            for &i in &inputs {
                let value = input(&vars[i as usize].name, k);
                let status = unsafe { ffi::set_real::<M>(fmu.c, &i, 1, &value) };
                assert_eq!(status, fmi2OK, "{}", fmu.last_error());
            }
        };
        assert_eq!(fmu.enter_init(), fmi2OK);
        set_inputs(0);
        if fmu.exit_init() != fmi2OK {
            probed.refused.push((setting.clone(), fmu.last_error()));
            continue;
        }
        for k in 0..steps {
            set_inputs(k);
            assert_eq!(fmu.step(k as f64 * h, h), fmi2OK, "{}", fmu.last_error());
        }
        set_inputs(steps);
        let mut state = fmu.get_fmu_state();
        let read = || {
            let mut y = vec![f64::NAN; outputs.len()];
            let status =
                unsafe { ffi::get_real::<M>(fmu.c, outputs.as_ptr(), y.len(), y.as_mut_ptr()) };
            assert_eq!(status, fmi2OK, "{}", fmu.last_error());
            y
        };
        let before = read();
        for &i in &inputs {
            assert_eq!(unsafe { ffi::set_fmu_state::<M>(fmu.c, state) }, fmi2OK);
            let name = &vars[i as usize].name;
            let value = input(name, steps) + change(name);
            assert_eq!(unsafe { ffi::set_real::<M>(fmu.c, &i, 1, &value) }, fmi2OK);
            for (o, (a, b)) in outputs.iter().zip(before.iter().zip(read())) {
                if a.to_bits() != b.to_bits() {
                    probed.moved.insert((*o, i));
                }
            }
        }
        unsafe { ffi::free_fmu_state::<M>(fmu.c, &mut state) };
    }
    probed
}

/// Probe `M` ([`probe_direct_dependencies`]) at each of `scales` (the inputs and their changes
/// times it: a law that saturates at one amplitude moves at another) and compare with what its model description
/// declares: every output that moved with an input must list it (else a master that orders
/// its calls or finds algebraic loops by the declared dependencies is misled); and, with
/// `declared_can_move`, every declared dependency must have moved in some setting (nothing
/// listed that the model never reads). Returns the probe.
#[track_caller]
pub fn assert_declared_dependencies<M: Model>(
    resources: Option<&Path>,
    settings: &[Vec<(String, f64)>],
    input: &dyn Fn(&str, usize) -> f64,
    change: &dyn Fn(&str) -> f64,
    scales: &[f64],
    declared_can_move: bool,
) -> Probed {
    let info = M::describe(resources).expect("describe").0;
    let declared = declared_output_dependencies(&crate::model_description_xml(&info));
    let mut probed = Probed::default();
    for &scale in scales {
        let p = probe_direct_dependencies::<M>(
            resources,
            settings,
            &|name, k| scale * input(name, k),
            &|name| scale * change(name),
            3,
            1e-3,
        );
        probed.moved.extend(p.moved);
        probed.refused.extend(p.refused);
    }
    let name = |vr: u32| info.table.vars[vr as usize].name.clone();
    let undeclared: Vec<(String, String)> = probed
        .moved
        .iter()
        .filter(|(o, i)| !declared.get(o).is_some_and(|d| d.contains(i)))
        .map(|&(o, i)| (name(o), name(i)))
        .collect();
    assert!(
        undeclared.is_empty(),
        "{}: outputs that move with an input they do not declare (output, input): {undeclared:?}",
        info.model_identifier
    );
    if declared_can_move {
        let never: Vec<(String, String)> = declared
            .iter()
            .flat_map(|(&o, d)| d.iter().map(move |&i| (o, i)))
            .filter(|pair| !probed.moved.contains(pair))
            .map(|(o, i)| (name(o), name(i)))
            .collect();
        assert!(
            never.is_empty(),
            "{}: declared dependencies that no setting moved (output, input): {never:?}",
            info.model_identifier
        );
    }
    probed
}
