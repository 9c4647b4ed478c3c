//! Importer-side helpers for in-process tests of an FMU's C entry points (feature `testing`).
//!
//! The logger is fmi-sys's C `callback_logger_handler` (a real variadic C function, which stable
//! Rust cannot define), which formats the message and hands it to the `log` crate; [`Collector`]
//! records every message by instance name so a test can assert what the FMU said.

use crate::types::*;
use std::sync::{Mutex, Once};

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
    // SAFETY: fmi-sys's handler has exactly the fmi2CallbackLogger signature; the two type
    // aliases differ only by crate.
    let logger: fmi2CallbackLogger = unsafe {
        std::mem::transmute(Some(
            fmi_sys::fmi2::logger::callback_logger_handler
                as unsafe extern "C" fn(_, _, _, _, _, ...),
        ))
    };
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
