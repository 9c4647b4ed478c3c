//! Importer-side helpers for in-process tests of an FMU's C entry points (feature `testing`).
//!
//! The logger is fmi-sys's C `callback_logger_handler` (a real variadic C function, which stable
//! Rust cannot define), which formats the message and hands it to the `log` crate; [`Collector`]
//! records every message by instance name so a test can assert what the FMU said.

use crate::types::*;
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
