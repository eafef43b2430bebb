//! The `log` crate's records forwarded to the master's logger, so that model and library code log one way and the
//! messages reach the FMI tool: while the layer runs a call of an instance ([`crate::instance::enter`]), a record
//! logged on that thread goes to that instance's logger — errors and warnings as `fmi2Warning` in
//! `logStatusWarning` (a model's own error becomes the call's error through its result, not through a log line),
//! info, debug and trace as `fmi2OK` in `logInfo` — each only when its category is enabled. Records logged outside a
//! call, or on other threads (a model's worker pool), are dropped. The bridge is installed as the process's logger
//! by the first `fmi2Instantiate` unless the host already has one (then the host's logger receives them).

use crate::instance::{Category, LOG_CATEGORIES, send_log_named};
use crate::types::*;
use std::cell::Cell;
use std::ffi::c_char;

/// Where the current call's records go: plain data, copied in and out of the thread's slot without reference counts
/// (this runs on every call of every instance).
#[derive(Clone, Copy)]
pub(crate) struct Target {
    pub(crate) callbacks: fmi2CallbackFunctions,
    /// The instance's name, owned by the instance, which outlives the call the target is routed for.
    pub(crate) name: *const c_char,
    pub(crate) categories: [bool; LOG_CATEGORIES.len()],
}

thread_local! {
    /// The target of the call running on this thread; taken out while a record is delivered, so that a logger that
    /// logs (re-entrantly) finds none and its record is dropped.
    static CURRENT: Cell<Option<Target>> = const { Cell::new(None) };
}

/// Records go to `target` until the guard is dropped (also on unwinding).
pub(crate) struct Guard(Option<Target>);

impl Drop for Guard {
    fn drop(&mut self) {
        let previous = self.0.take();
        CURRENT.with(|c| c.set(previous));
    }
}

/// Route this thread's records to `target` for the lifetime of the returned guard, which must not outlive the
/// instance `target` names (it lives inside the call, [`crate::instance::enter`]).
pub(crate) fn route(target: Target) -> Guard {
    Guard(CURRENT.with(|c| c.replace(Some(target))))
}

struct Bridge;

impl log::Log for Bridge {
    fn enabled(&self, metadata: &log::Metadata<'_>) -> bool {
        metadata.level() <= log::Level::Info
    }

    fn log(&self, record: &log::Record<'_>) {
        if !self.enabled(record.metadata()) {
            return;
        }
        let (status, category) = match record.level() {
            log::Level::Error | log::Level::Warn => (FMI2_WARNING, Category::Warning),
            _ => (FMI2_OK, Category::Info),
        };
        let _ = CURRENT.try_with(|c| {
            if let Some(t) = c.take() {
                if t.categories[category as usize] {
                    let message = format!("{} ({})", record.args(), record.target());
                    // SAFETY: a routed target's name belongs to the instance whose call is running on this thread
                    // (`route`), so it is valid until the call returns.
                    unsafe {
                        send_log_named(&t.callbacks, t.name, status, LOG_CATEGORIES[category as usize].0, &message)
                    };
                }
                c.set(Some(t));
            }
        });
    }

    fn flush(&self) {}
}

static BRIDGE: Bridge = Bridge;

/// Install the bridge as the process's logger, once; a host's own logger stays if it was there first.
pub(crate) fn install() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if log::set_logger(&BRIDGE).is_ok() {
            log::set_max_level(log::LevelFilter::Info);
        }
    });
}
