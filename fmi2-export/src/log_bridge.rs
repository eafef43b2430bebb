//! The `log` crate's records forwarded to the master's logger, so that model and library code log one way and the
//! messages reach the FMI tool: while the layer runs a call of an instance ([`crate::instance::enter`]), a record
//! logged on that thread goes to that instance's logger — errors and warnings as `fmi2Warning` in
//! `logStatusWarning` (a model's own error becomes the call's error through its result, not through a log line),
//! info, debug and trace as `fmi2OK` in `logInfo` — each only when its category is enabled. Records logged outside a
//! call, or on other threads (a model's worker pool), are dropped. The bridge is installed as the process's logger
//! by the first `fmi2Instantiate` unless the host already has one (then the host's logger receives them).

use crate::instance::{Category, LogSink};
use crate::types::*;
use std::cell::Cell;
use std::rc::Rc;

thread_local! {
    /// The sink of the instance whose call is running on this thread, or NULL; set to NULL while a record is
    /// delivered, so that a logger that logs (re-entrantly) finds none and its record is dropped. A pointer, not a
    /// copy of the sink: routing runs on every call of every instance.
    static CURRENT: Cell<*const LogSink> = const { Cell::new(std::ptr::null()) };
}

/// Records go to the routed sink until the guard is dropped (also on unwinding); then to the one before.
pub(crate) struct Guard(*const LogSink);

impl Drop for Guard {
    fn drop(&mut self) {
        CURRENT.with(|c| c.set(self.0));
    }
}

/// Route this thread's records to `sink` for the lifetime of the returned guard, which must not outlive the
/// instance that owns `sink` (it lives inside the call, [`crate::instance::enter`]).
pub(crate) fn route(sink: &Rc<LogSink>) -> Guard {
    Guard(CURRENT.with(|c| c.replace(Rc::as_ptr(sink))))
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
            let routed = c.replace(std::ptr::null());
            // SAFETY: a non-NULL routed pointer is the sink of the instance whose call is running on this thread
            // (`route`); the instance holds the sink and outlives the call, and the sink is only ever reached through
            // shared references.
            if let Some(sink) = unsafe { routed.as_ref() }
                && sink.logs(category)
            {
                sink.log(status, category, &format!("{} ({})", record.args(), record.target()));
            }
            c.set(routed);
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
