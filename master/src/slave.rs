//! An FMU as the master sees it: the [`Slave`] trait, and [`FmiSlave`], its implementation on the `fmi` crate. Every
//! FMI status becomes a `Result` here and nowhere else; the gaps of the importer's XML parser are handled in
//! [`crate::import`].

use crate::description::Description;
use crate::error::MasterError;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiStatus;
use std::path::Path;
use std::rc::Rc;

/// What went wrong in one FMI call: the function and the status.
#[derive(Debug, Clone, PartialEq)]
pub struct CallFailure {
    /// The FMI function.
    pub call: &'static str,
    /// Status or reason.
    pub status: String,
    /// Whether the status was `fmi2Discard` (the FMU may have ended itself: ask [`Slave::terminated`]).
    pub discard: bool,
}

impl CallFailure {
    /// A failure that is not a Discard.
    pub fn new(call: &'static str, status: impl Into<String>) -> Self {
        Self { call, status: status.into(), discard: false }
    }
}

/// A co-simulation slave.
pub trait Slave {
    /// The model description facts.
    fn description(&self) -> &Description;
    /// `fmi2SetupExperiment`, `fmi2EnterInitializationMode`.
    fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Result<(), CallFailure>;
    /// `fmi2ExitInitializationMode`.
    fn exit_initialization(&mut self) -> Result<(), CallFailure>;
    /// `fmi2SetReal`.
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), CallFailure>;
    /// `fmi2GetReal`.
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), CallFailure>;
    /// `fmi2SetInteger` (a slave without Integer variables need not give it).
    fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), CallFailure> {
        let _ = (vrs, values);
        Err(CallFailure::new("fmi2SetInteger", "this slave has no Integer variables"))
    }
    /// `fmi2GetInteger`.
    fn get_integers(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), CallFailure> {
        let _ = (vrs, values);
        Err(CallFailure::new("fmi2GetInteger", "this slave has no Integer variables"))
    }
    /// `fmi2SetBoolean`.
    fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), CallFailure> {
        let _ = (vrs, values);
        Err(CallFailure::new("fmi2SetBoolean", "this slave has no Boolean variables"))
    }
    /// `fmi2GetBoolean`.
    fn get_booleans(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), CallFailure> {
        let _ = (vrs, values);
        Err(CallFailure::new("fmi2GetBoolean", "this slave has no Boolean variables"))
    }
    /// `fmi2SetString`.
    fn set_strings(&mut self, vrs: &[u32], values: &[String]) -> Result<(), CallFailure> {
        let _ = (vrs, values);
        Err(CallFailure::new("fmi2SetString", "this slave has no String variables"))
    }
    /// `fmi2GetString`.
    fn get_strings(&mut self, vrs: &[u32], values: &mut [String]) -> Result<(), CallFailure> {
        let _ = (vrs, values);
        Err(CallFailure::new("fmi2GetString", "this slave has no String variables"))
    }
    /// `fmi2DoStep`.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallFailure>;
    /// `fmi2Terminate`.
    fn terminate(&mut self) -> Result<(), CallFailure>;
    /// `fmi2GetBooleanStatus(fmi2Terminated)`: after a Discard, whether the FMU ended the simulation itself.
    fn terminated(&mut self) -> Result<bool, CallFailure>;
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)` [s].
    fn last_successful_time(&mut self) -> Result<f64, CallFailure>;

    /// Whether the FMU can save and restore its state (`canGetAndSetFMUstate` in its description).
    fn can_save_state(&self) -> bool {
        self.description().capability("canGetAndSetFMUstate")
    }

    /// `fmi2GetFMUstate` into the slave's one saved state, overwriting it.
    fn save_state(&mut self) -> Result<(), CallFailure> {
        Err(CallFailure::new("fmi2GetFMUstate", "this slave cannot save its state"))
    }

    /// `fmi2SetFMUstate` from the state [`Self::save_state`] saved last.
    fn restore_state(&mut self) -> Result<(), CallFailure> {
        Err(CallFailure::new("fmi2SetFMUstate", "this slave cannot restore a state"))
    }
}

/// An FMU unpacked and its library loaded once, for any number of instances: a system that uses one FMU for
/// several components loads one copy of its library, as FMI 2.0 allows unless the FMU declares
/// `canBeInstantiatedOnlyOncePerProcess` ([`Self::shareable`]).
#[derive(Clone)]
pub struct LoadedFmu {
    import: Rc<Fmi2Import>,
    description: Description,
    path: std::path::PathBuf,
}

impl LoadedFmu {
    /// Unpack `path` and read its model description.
    pub fn open(path: &Path) -> Result<Self, MasterError> {
        let fail = |why: String| MasterError::Fmu { path: path.to_path_buf(), why };
        let description = Description::from_fmu(path)?;
        let import = Rc::new(crate::import::import(path).map_err(fail)?);
        Ok(Self { import, description, path: path.to_path_buf() })
    }

    /// Whether a second instance may share this one's library (the FMU does not declare
    /// `canBeInstantiatedOnlyOncePerProcess="true"`; an FMU that does gets a copy of its own per component).
    pub fn shareable(&self) -> bool {
        use fmi::traits::FmiImport;
        let once = self
            .import
            .model_description()
            .co_simulation
            .as_ref()
            .and_then(|cs| cs.can_be_instantiated_only_once_per_process);
        once != Some(true)
    }

    /// Instantiate it as `instance_name` (with logging on; the non-status categories are switched off unless Info
    /// is logged, [`quiet_ok_messages`]).
    pub fn instantiate(&self, instance_name: &str) -> Result<FmiSlave, MasterError> {
        let fail = |why: String| MasterError::Fmu { path: self.path.clone(), why };
        let mut instance = self.import.instantiate_cs(instance_name, false, true).map_err(|e| {
            let e = e.to_string();
            // A pythonfmu FMU leaves the Python C API to its host (fmi-notes.md).
            let hint = if e.contains("undefined symbol: Py") || e.contains("undefined symbol: _Py") {
                "; the FMU's library needs the Python runtime in the host process (pythonfmu FMUs): run the \
                     master with LD_PRELOAD=<path of libpython3.x.so> and PYTHONPATH holding the FMU's Python \
                     packages"
            } else {
                " (the FMU's log above says why)"
            };
            fail(format!("fmi2Instantiate failed: {e}{hint}"))
        })?;
        quiet_ok_messages(&self.import, &mut instance, instance_name);
        Ok(FmiSlave { instance, saved: None, _import: self.import.clone(), description: self.description.clone() })
    }
}

/// An FMI 2.0 co-simulation FMU instance through the `fmi` crate.
pub struct FmiSlave {
    // Field order matters: the instance must be dropped before the import that owns the unpacked files.
    instance: InstanceCS,
    /// The one saved FMU state, reused (`fmi2GetFMUstate` overwrites it), freed with the instance.
    saved: Option<fmi::fmi2::instance::FmuState>,
    _import: Rc<Fmi2Import>,
    description: Description,
}

fn failure(call: &'static str) -> impl Fn(fmi::fmi2::Fmi2Error) -> CallFailure {
    move |e| CallFailure { call, status: format!("{e:?}"), discard: matches!(e, fmi::fmi2::Fmi2Error::Discard) }
}

impl FmiSlave {
    /// Unpack, load and instantiate `path` as `instance_name` (a library of its own: [`LoadedFmu`] shares one).
    pub fn load(path: &Path, instance_name: &str) -> Result<Self, MasterError> {
        LoadedFmu::open(path)?.instantiate(instance_name)
    }
}

/// The master logs an FMU's messages by status, those with `fmi2OK` at Info. When Info is off (the binary's default
/// filter is Warn), the FMU's declared categories are switched off except the status ones (`logStatusWarning`,
/// `logStatusError`, … as FMI 2.0 §2.2.4 recommends) and `logAll` (which some FMUs, pythonfmu's among them, read as
/// the switch of every category), so that it does not format a message per call — an FMU that logs its calls would
/// otherwise spend microseconds per call on messages the master drops. Warnings and errors still arrive.
fn quiet_ok_messages(import: &Fmi2Import, instance: &mut InstanceCS, instance_name: &str) {
    use fmi::traits::FmiImport;
    if log::log_enabled!(log::Level::Info) {
        return;
    }
    let declared = import.model_description().log_categories.iter().flat_map(|c| &c.categories);
    let chatty: Vec<&str> =
        declared.map(|c| c.name.as_str()).filter(|name| !name.starts_with("logStatus") && *name != "logAll").collect();
    if chatty.is_empty() {
        return;
    }
    if let Err(e) = instance.set_debug_logging(false, &chatty) {
        log::warn!(
            "{instance_name}: fmi2SetDebugLogging(off) for the categories {chatty:?} failed ({e:?}); they stay on"
        );
    }
}

impl Slave for FmiSlave {
    fn description(&self) -> &Description {
        &self.description
    }

    fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Result<(), CallFailure> {
        Common::setup_experiment(&mut self.instance, None, start, stop).map_err(failure("fmi2SetupExperiment"))?;
        Common::enter_initialization_mode(&mut self.instance).map_err(failure("fmi2EnterInitializationMode"))?;
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), CallFailure> {
        Common::exit_initialization_mode(&mut self.instance).map_err(failure("fmi2ExitInitializationMode")).map(|_| ())
    }

    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), CallFailure> {
        Common::set_real(&mut self.instance, vrs, values).map_err(failure("fmi2SetReal")).map(|_| ())
    }

    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), CallFailure> {
        Common::get_real(&mut self.instance, vrs, values).map_err(failure("fmi2GetReal")).map(|_| ())
    }

    fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), CallFailure> {
        Common::set_integer(&mut self.instance, vrs, values).map_err(failure("fmi2SetInteger")).map(|_| ())
    }

    fn get_integers(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), CallFailure> {
        Common::get_integer(&mut self.instance, vrs, values).map_err(failure("fmi2GetInteger")).map(|_| ())
    }

    fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), CallFailure> {
        let raw: Vec<i32> = values.iter().map(|&b| i32::from(b)).collect();
        Common::set_boolean(&mut self.instance, vrs, &raw).map_err(failure("fmi2SetBoolean")).map(|_| ())
    }

    fn get_booleans(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), CallFailure> {
        let mut raw = vec![0; values.len()];
        Common::get_boolean(&mut self.instance, vrs, &mut raw).map_err(failure("fmi2GetBoolean"))?;
        for (b, r) in values.iter_mut().zip(raw) {
            *b = r != 0;
        }
        Ok(())
    }

    fn set_strings(&mut self, vrs: &[u32], values: &[String]) -> Result<(), CallFailure> {
        let raw = values
            .iter()
            .map(|s| std::ffi::CString::new(s.as_str()))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| CallFailure::new("fmi2SetString", format!("a value holds a NUL byte: {e}")))?;
        Common::set_string(&mut self.instance, vrs, &raw).map_err(failure("fmi2SetString"))
    }

    fn get_strings(&mut self, vrs: &[u32], values: &mut [String]) -> Result<(), CallFailure> {
        let mut raw = vec![std::ffi::CString::default(); values.len()];
        Common::get_string(&mut self.instance, vrs, &mut raw).map_err(failure("fmi2GetString"))?;
        for (v, r) in values.iter_mut().zip(raw) {
            *v = r.to_string_lossy().into_owned();
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallFailure> {
        self.instance.do_step(t, h, true).map_err(failure("fmi2DoStep")).map(|_| ())
    }

    fn save_state(&mut self) -> Result<(), CallFailure> {
        match &self.saved {
            Some(state) => self.instance.update_fmu_state(state).ok().map_err(failure("fmi2GetFMUstate")).map(|_| ()),
            None => {
                self.saved = Some(self.instance.get_fmu_state().map_err(failure("fmi2GetFMUstate"))?);
                Ok(())
            }
        }
    }

    fn restore_state(&mut self) -> Result<(), CallFailure> {
        let state = self.saved.as_ref().ok_or_else(|| CallFailure::new("fmi2SetFMUstate", "no state was saved"))?;
        self.instance.set_fmu_state(state).ok().map_err(failure("fmi2SetFMUstate")).map(|_| ())
    }

    fn terminate(&mut self) -> Result<(), CallFailure> {
        Common::terminate(&mut self.instance).map_err(failure("fmi2Terminate")).map(|_| ())
    }

    fn terminated(&mut self) -> Result<bool, CallFailure> {
        self.instance.terminated().map_err(failure("fmi2GetBooleanStatus(fmi2Terminated)"))
    }

    fn last_successful_time(&mut self) -> Result<f64, CallFailure> {
        self.instance.last_successful_time().map_err(failure("fmi2GetRealStatus(fmi2LastSuccessfulTime)"))
    }
}
