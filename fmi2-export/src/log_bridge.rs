//! The `log` crate's records forwarded to the master's logger, so that model and library code log one way and the
//! messages reach the FMI tool: while the layer runs a call of an instance ([`crate::instance::enter`]), a record
//! logged on that thread goes to that instance's logger — errors and warnings as `fmi2Warning` in
//! `logStatusWarning` (a model's own error becomes the call's error through its result, not through a log line),
//! info, debug and trace as `fmi2OK` in `logInfo` — each only when its category is enabled. Records logged outside a
//! call, or on other threads (a model's worker pool), are dropped. The bridge is installed as the process's logger
//! by the first `fmi2Instantiate` unless the host already has one (then the host's logger receives them).

use crate::instance::{Category, LOG_CATEGORIES, send_log};
use crate::types::*;
use std::cell::RefCell;
use std::ffi::CString;
use std::sync::Arc;

/// Where the current call's records go.
#[derive(Clone)]
pub(crate) struct Target {
    pub(crate) callbacks: fmi2CallbackFunctions,
    pub(crate) name: Arc<CString>,
    pub(crate) categories: [bool; LOG_CATEGORIES.len()],
}

thread_local! {
    static CURRENT: RefCell<Option<Target>> = const { RefCell::new(None) };
}

/// Records go to `target` until the guard is dropped (also on unwinding).
pub(crate) struct Guard(Option<Target>);

impl Drop for Guard {
    fn drop(&mut self) {
        let previous = self.0.take();
        CURRENT.with(|c| *c.borrow_mut() = previous);
    }
}

/// Route this thread's records to `target` for the lifetime of the returned guard.
pub(crate) fn route(target: Target) -> Guard {
    Guard(CURRENT.with(|c| c.borrow_mut().replace(target)))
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
        // A logger that logs (re-entrantly) finds the cell borrowed and drops the record instead of panicking.
        let _ = CURRENT.try_with(|c| {
            if let Ok(current) = c.try_borrow()
                && let Some(t) = current.as_ref()
                && t.categories[category as usize]
            {
                let message = format!("{} ({})", record.args(), record.target());
                send_log(&t.callbacks, &t.name, status, LOG_CATEGORIES[category as usize].0, &message);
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
