//! One FMU instance: the model, its place in the state machine, the master's callbacks and the logger; and the single
//! prologue through which every exported function enters ([`enter`]).

use crate::{
    error::CallError,
    model::{CoSimulation, Experiment},
    state::{Call, State, allowed_states, describe, is_allowed},
    types::*,
    variable::{BaseType, Variable},
};
use std::cell::Cell;
use std::ffi::{CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::rc::Rc;

/// Log categories of every FMU built on this layer (`<LogCategories>` in modelDescription.xml).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Messages with status fmi2Warning"),
    ("logStatusDiscard", "Messages with status fmi2Discard"),
    ("logStatusError", "Messages with status fmi2Error (always logged)"),
    ("logStatusFatal", "Messages with status fmi2Fatal (always logged)"),
    ("logCalls", "Every FMI function call from the master"),
    ("logInfo", "Informational messages of the model (e.g. the computed static equilibrium)"),
];

/// Index of a category in [`LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(usize)]
pub enum Category {
    /// `logStatusWarning`.
    Warning = 0,
    /// `logStatusDiscard`.
    Discard = 1,
    /// `logStatusError`.
    Error = 2,
    /// `logStatusFatal`.
    Fatal = 3,
    /// `logCalls`.
    Calls = 4,
    /// `logInfo`.
    Info = 5,
}

/// Why a call failed: rejected before it had any effect, or failed inside the model.
#[derive(Debug)]
pub enum Failure {
    /// Bad argument or value: `fmi2Error`, logged, the instance keeps its state.
    Rejected(String),
    /// The model failed: the instance moves to the error (or fatal) state, or to StepFailed for a discard.
    Model(CallError),
}

impl From<CallError> for Failure {
    fn from(e: CallError) -> Self {
        Failure::Model(e)
    }
}

/// Shorthand for a rejection.
pub fn reject<T>(message: impl Into<String>) -> Result<T, Failure> {
    Err(Failure::Rejected(message.into()))
}

/// Where an instance's messages go: the master's callbacks, the instance name and the enabled categories. Shared
/// (not owned through the instance's unique borrow), so that [`crate::log_bridge`] can reach it by pointer while a
/// call of the instance runs.
pub(crate) struct LogSink {
    pub(crate) callbacks: fmi2CallbackFunctions,
    /// The instance name as a C string.
    pub(crate) name: CString,
    pub(crate) categories: [Cell<bool>; LOG_CATEGORIES.len()],
}

impl LogSink {
    /// Whether messages of `category` reach the master.
    pub(crate) fn logs(&self, category: Category) -> bool {
        self.categories[category as usize].get()
    }

    /// Send `message` to the master's logger if its category is enabled.
    pub(crate) fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if self.logs(category) {
            send_log(&self.callbacks, &self.name, status, LOG_CATEGORIES[category as usize].0, message);
        }
    }
}

/// The heap object behind an `fmi2Component`.
pub struct Instance<M: CoSimulation> {
    sink: Rc<LogSink>,
    pub(crate) state: State,
    pub(crate) experiment: Experiment,
    pub(crate) time: f64,
    pub(crate) terminated: bool,
    pub(crate) guid: String,
    pub(crate) context: crate::model::InstanceContext,
    pub(crate) model: M,
}

impl<M: CoSimulation> Instance<M> {
    pub(crate) fn new(
        context: crate::model::InstanceContext,
        callbacks: fmi2CallbackFunctions,
        logging_on: bool,
        guid: String,
        model: M,
    ) -> Self {
        let categories = std::array::from_fn(|i| {
            Cell::new(logging_on || i == Category::Error as usize || i == Category::Fatal as usize)
        });
        Self {
            sink: Rc::new(LogSink { callbacks, name: c_string(&context.instance_name), categories }),
            state: State::Instantiated,
            experiment: Experiment::default(),
            time: 0.0,
            terminated: false,
            guid,
            context,
            model,
        }
    }

    /// Whether messages of `category` reach the master.
    pub fn logs(&self, category: Category) -> bool {
        self.sink.logs(category)
    }

    pub(crate) fn set_category(&mut self, index: usize, on: bool) {
        // Errors are always logged: a master must be able to see why a call failed.
        if index != Category::Error as usize && index != Category::Fatal as usize {
            self.sink.categories[index].set(on);
        }
    }

    /// Send `message` to the master's logger if its category is enabled.
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        self.sink.log(status, category, message);
    }

    /// Log an error message (always delivered).
    pub fn log_error(&self, message: &str) {
        self.log(FMI2_ERROR, Category::Error, message);
    }

    /// The table entry for `vr`, checked to exist and to have type `ty`. Inlined into every get and set call's loop
    /// over its values; the refusal is out of line.
    #[inline]
    pub(crate) fn variable(&self, vr: fmi2ValueReference, ty: BaseType) -> Result<&'static Variable, Failure> {
        match M::variables().get(vr as usize) {
            Some(v) if v.kind.base_type() == ty => Ok(v),
            found => Self::refuse_variable(vr, ty, found),
        }
    }

    /// Why [`Self::variable`] refuses `vr`: unknown, or `found` of another type than `ty`.
    #[cold]
    #[inline(never)]
    fn refuse_variable(
        vr: fmi2ValueReference,
        ty: BaseType,
        found: Option<&'static Variable>,
    ) -> Result<&'static Variable, Failure> {
        match found {
            Some(v) => {
                reject(format!("value reference {vr} ({}) is of type {:?}, not {ty:?}", v.name, v.kind.base_type()))
            }
            None => reject(format!("unknown value reference {vr} (the model has {} variables)", M::variables().len())),
        }
    }
}

/// Deliver one message through the master's logger with the format "%s".
pub(crate) fn send_log(
    callbacks: &fmi2CallbackFunctions,
    name: &CString,
    status: fmi2Status,
    category: &str,
    message: &str,
) {
    let Some(logger) = callbacks.logger else { return };
    let category = c_string(category);
    let message = c_string(message);
    let format: &[u8] = b"%s\0";
    // SAFETY: the logger was supplied by the master in fmi2Instantiate for exactly this use; every pointer passed is a
    // valid NUL-terminated string that lives until the call returns, and the format "%s" consumes exactly the one
    // variadic argument given.
    unsafe {
        logger(
            callbacks.component_environment,
            name.as_ptr(),
            status,
            category.as_ptr(),
            format.as_ptr() as *const c_char,
            message.as_ptr(),
        );
    }
}

/// A C string from any Rust string (interior NULs replaced).
pub(crate) fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

/// The prologue of every function that takes an instance: NULL check, panic guard, state-machine check, call logging,
/// status mapping and the state transition that an error implies.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` of this FMU and not yet freed.
pub unsafe fn enter<M: CoSimulation>(
    c: fmi2Component,
    call: Call,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status, Failure>,
) -> fmi2Status {
    if c.is_null() {
        // No instance, hence no logger to report through.
        return FMI2_ERROR;
    }
    let instance = c as *mut Instance<M>;
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller guarantees `c` came from fmi2Instantiate and is live; the master calls one function of an
        // instance at a time (FMI 2.0 §2.1.3), so this is the only reference.
        let inst = unsafe { &mut *instance };
        if !is_allowed(call, inst.state) {
            inst.log_error(&format!(
                "{} is not allowed in state {:?}; the FMI 2.0 calling sequence allows it in: {}",
                call.c_name(),
                inst.state,
                describe(allowed_states(call))
            ));
            return FMI2_ERROR;
        }
        if inst.logs(Category::Calls) {
            inst.log(
                FMI2_OK,
                Category::Calls,
                &format!("{} (state {:?}, t = {} s)", call.c_name(), inst.state, inst.time),
            );
        }
        let _routed = crate::log_bridge::route(&inst.sink);
        match body(inst) {
            Ok(status) => status,
            Err(Failure::Rejected(why)) => {
                inst.log_error(&format!("{}: {why}", call.c_name()));
                FMI2_ERROR
            }
            Err(Failure::Model(e)) => {
                let status = e.status();
                let (category, next) = match &e {
                    CallError::Discard(_) => (Category::Discard, State::StepFailed),
                    CallError::Error(_) => (Category::Error, State::Error),
                    CallError::Fatal(_) => (Category::Fatal, State::Fatal),
                };
                inst.log(status, category, &format!("{}: {e}", call.c_name()));
                inst.state = next;
                status
            }
        }
    }));
    match outcome {
        Ok(status) => status,
        Err(payload) => {
            let what = panic_message(payload.as_ref());
            // SAFETY: as above; the panicking borrow ended with the unwind, and the fields written here are plain data.
            let inst = unsafe { &mut *instance };
            inst.state = State::Fatal;
            let message = format!("{}: internal panic ({what}); the instance is unusable", call.c_name());
            let _ = catch_unwind(AssertUnwindSafe(|| inst.log(FMI2_FATAL, Category::Fatal, &message)));
            FMI2_FATAL
        }
    }
}

/// The text of a panic payload.
pub(crate) fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "non-string panic payload".to_string()
    }
}
