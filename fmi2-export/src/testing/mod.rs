//! Support for tests that drive an FMU's C API in-process: a logger that records every message ([`callbacks`]), a
//! driver of one instance through the layer's C-API bodies ([`driver::Driver`]), and checks every FMU built on the
//! layer should pass ([`feedthrough::check_feedthrough`]: the declared output dependencies are true).
//!
//! A Rust function cannot be defined variadic on stable Rust, so [`callbacks`] installs a six-argument
//! `extern "C" fn` as the variadic logger. That is sound on the x86-64 System V and AArch64 (Linux) calling conventions,
//! where the first variadic argument travels exactly like a sixth fixed argument, and this layer always calls the logger
//! with the format `"%s"` and one string argument. It is test support only: real masters provide C loggers.

pub mod driver;
pub mod feedthrough;

pub use driver::{Driver, SavedState, Value};
pub use feedthrough::{FeedthroughReport, check_feedthrough};

use crate::types::*;
use std::ffi::{CStr, c_char, c_void};
use std::sync::Mutex;

/// One logged message.
#[derive(Debug, Clone, PartialEq)]
pub struct LogEntry {
    /// Instance name.
    pub instance: String,
    /// `fmi2Status` of the message.
    pub status: fmi2Status,
    /// Log category.
    pub category: String,
    /// The message.
    pub message: String,
}

/// The messages of one test; its address is the component environment.
#[derive(Debug, Default)]
pub struct LogBook {
    entries: Mutex<Vec<LogEntry>>,
}

impl LogBook {
    /// Every message so far.
    pub fn entries(&self) -> Vec<LogEntry> {
        self.entries.lock().map(|e| e.clone()).unwrap_or_default()
    }
    /// Forget the messages so far.
    pub fn clear(&self) {
        if let Ok(mut e) = self.entries.lock() {
            e.clear();
        }
    }
    /// The messages with status fmi2Error.
    pub fn errors(&self) -> Vec<String> {
        self.entries().into_iter().filter(|e| e.status == FMI2_ERROR).map(|e| e.message).collect()
    }
}

unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the export layer passes NUL-terminated strings that live for the duration of the call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // The layer always uses "%s"; anything else would mean the sixth argument is not a string.
    let message = if text(format) == "%s" { text(message) } else { text(format) };
    if env.is_null() {
        return;
    }
    // SAFETY: `env` is the LogBook given to `callbacks`, which the test keeps alive while the instance lives.
    let book = unsafe { &*(env as *const LogBook) };
    if let Ok(mut e) = book.entries.lock() {
        e.push(LogEntry { instance: text(instance), status, category: text(category), message });
    }
}

/// Callbacks whose logger records into `book`.
pub fn callbacks(book: &LogBook) -> fmi2CallbackFunctions {
    type Six =
        unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);
    let six: Six = record;
    // SAFETY: see the module documentation: on the supported targets a call through the variadic type with one
    // variadic pointer argument passes it where this six-argument function reads its last parameter.
    let logger = unsafe {
        std::mem::transmute::<
            Six,
            unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
        >(six)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: book as *const LogBook as *mut c_void,
    }
}
