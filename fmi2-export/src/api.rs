//! The bodies of the FMI 2.0 functions, generic over the model. [`crate::export_fmi2!`] wraps each in an
//! `extern "C"` symbol; every body runs inside [`enter`] (or, for the functions without an instance, inside its own
//! panic guard).

use crate::{
    fmu_state,
    instance::{Category, Failure, Instance, enter, reject, send_log},
    model::{CoSimulation, Experiment, InstanceContext},
    state::{Call, State},
    types::*,
    variable::{BaseType, Kind, Variable},
};
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

static TYPES_PLATFORM: &[u8] = b"default\0";
static VERSION: &[u8] = b"2.0\0";

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> fmi2String {
    TYPES_PLATFORM.as_ptr() as fmi2String
}

/// `fmi2GetVersion`.
pub fn get_version() -> fmi2String {
    VERSION.as_ptr() as fmi2String
}

/// A Rust string from a C string; `None` for NULL.
///
/// # Safety
/// `p` must be NULL or a valid NUL-terminated string.
unsafe fn string_arg(p: fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL and NUL-terminated by the caller's contract.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// The resource directory from an FMI resource URI (`file:///abs/path`, `file:/abs/path`, percent-encoded).
pub fn resource_dir_from_uri(uri: &str) -> Result<std::path::PathBuf, String> {
    let url = url::Url::parse(uri).map_err(|e| format!("fmuResourceLocation {uri:?} is not a URI: {e}"))?;
    if url.scheme() != "file" {
        return Err(format!("fmuResourceLocation {uri:?} is not a file URI"));
    }
    url.to_file_path().map_err(|_| format!("fmuResourceLocation {uri:?} does not name a local path"))
}

/// The GUID of model `M`: a name-based UUID of its rendered model description, so any change of the interface
/// changes the GUID.
///
/// Computed once per model type and process (rendering the description and hashing it is the bulk of
/// `fmi2Instantiate`'s cost otherwise).
pub fn guid<M: CoSimulation>() -> String {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    static CACHE: OnceLock<Mutex<HashMap<std::any::TypeId, String>>> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let key = std::any::TypeId::of::<M>();
    if let Some(g) = cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
        return g;
    }
    let body = crate::model_description::render_body::<M>();
    let g = format!("{{{}}}", uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_OID, body.as_bytes()));
    if let Ok(mut c) = cache.lock() {
        c.insert(key, g.clone());
    }
    g
}

/// `fmi2Instantiate`.
///
/// # Safety
/// Pointer arguments must be NULL or valid as the FMI 2.0 standard describes them.
pub unsafe fn instantiate<M: CoSimulation>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL, points to the master's callbacks struct; copied because the master may free it.
        let callbacks = unsafe { *functions };
        if callbacks.logger.is_none() {
            return std::ptr::null_mut();
        }
        // SAFETY: the standard requires valid C strings or NULL.
        let name = unsafe { string_arg(instance_name) }.unwrap_or_default();
        let name_c = CString::new(name.clone()).unwrap_or_default();
        let fail = |why: String| {
            send_log(&callbacks, &name_c, FMI2_ERROR, "logStatusError", &format!("fmi2Instantiate: {why}"));
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return fail("instanceName is NULL or empty".into());
        }
        if fmu_type != FMI2_CO_SIMULATION {
            return fail(format!(
                "fmuType {fmu_type} requested, but {} is a co-simulation FMU only (fmi2CoSimulation = 1)",
                M::info().model_identifier
            ));
        }
        let expected = guid::<M>();
        // SAFETY: as above.
        match unsafe { string_arg(fmu_guid) } {
            Some(g) if g == expected => {}
            Some(g) => return fail(format!("GUID {g} does not match this binary's GUID {expected}")),
            None => return fail("fmuGUID is NULL".into()),
        }
        // SAFETY: as above.
        let resource_dir = match unsafe { string_arg(resource_location) } {
            None => None,
            Some(uri) if uri.is_empty() => None,
            Some(uri) => match resource_dir_from_uri(&uri) {
                Ok(dir) => Some(dir),
                Err(why) => return fail(why),
            },
        };
        let context = InstanceContext { instance_name: name.clone(), resource_dir };
        crate::log_bridge::install();
        let model = match M::instantiate(&context) {
            Ok(m) => m,
            Err(e) => return fail(e.to_string()),
        };
        let instance = Instance::new(context, callbacks, logging_on != FMI2_FALSE, expected, model);
        Box::into_raw(Box::new(instance)) as fmi2Component
    }));
    outcome.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` must be NULL or a live instance of this FMU; it is invalid afterwards.
pub unsafe fn free_instance<M: CoSimulation>(c: fmi2Component) {
    // SAFETY: forwarded contract.
    let status = unsafe { enter::<M>(c, Call::FreeInstance, |_| Ok(FMI2_OK)) };
    if status == FMI2_OK {
        // SAFETY: `c` came from Box::into_raw in instantiate and the prologue accepted it; nothing uses it afterwards.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance<M>) }));
    }
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `categories` must point to `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: CoSimulation>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::SetDebugLogging, |inst| {
            let on = logging_on != FMI2_FALSE;
            if n == 0 {
                for i in 0..crate::instance::LOG_CATEGORIES.len() {
                    inst.set_category(i, on);
                }
                return Ok(FMI2_OK);
            }
            if categories.is_null() {
                return reject(format!("nCategories = {n} but categories is NULL"));
            }
            let mut indices = Vec::with_capacity(n);
            for k in 0..n {
                let Some(name) = string_arg(*categories.add(k)) else {
                    return reject(format!("categories[{k}] is NULL"));
                };
                match crate::instance::LOG_CATEGORIES.iter().position(|(c, _)| *c == name) {
                    Some(i) => indices.push(i),
                    None => {
                        let known: Vec<&str> = crate::instance::LOG_CATEGORIES.iter().map(|(c, _)| *c).collect();
                        return reject(format!("unknown log category {name:?}; known: {}", known.join(", ")));
                    }
                }
            }
            for i in indices {
                inst.set_category(i, on);
            }
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn setup_experiment<M: CoSimulation>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::SetupExperiment, |inst| {
            if !start_time.is_finite() {
                return reject(format!("startTime = {start_time} is not finite"));
            }
            let stop = if stop_time_defined != FMI2_FALSE {
                if !stop_time.is_finite() || stop_time < start_time {
                    return reject(format!("stopTime = {stop_time} must be finite and ≥ startTime = {start_time}"));
                }
                Some(stop_time)
            } else {
                None
            };
            let tol = if tolerance_defined != FMI2_FALSE {
                if !(tolerance.is_finite() && tolerance > 0.0) {
                    return reject(format!("tolerance = {tolerance} must be finite and > 0"));
                }
                Some(tolerance)
            } else {
                None
            };
            inst.experiment = Experiment { start_time, stop_time: stop, tolerance: tol };
            inst.time = start_time;
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn enter_initialization_mode<M: CoSimulation>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::EnterInitializationMode, |inst| {
            let exp = inst.experiment;
            inst.model.enter_initialization(&exp)?;
            inst.state = State::InitializationMode;
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn exit_initialization_mode<M: CoSimulation>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::ExitInitializationMode, |inst| {
            let exp = inst.experiment;
            inst.model.exit_initialization(&exp)?;
            inst.time = exp.start_time;
            inst.state = State::StepComplete;
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn terminate<M: CoSimulation>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::Terminate, |inst| {
            inst.state = State::Terminated;
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2Reset`: back to the instantiated state with every variable at its start value.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn reset<M: CoSimulation>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::Reset, |inst| {
            inst.model = M::instantiate(&inst.context)?;
            inst.experiment = Experiment::default();
            inst.time = 0.0;
            inst.terminated = false;
            inst.state = State::Instantiated;
            Ok(FMI2_OK)
        })
    }
}

/// Check the `vr`/value array pair of a get or set call.
fn check_arrays<T>(vr: *const fmi2ValueReference, nvr: usize, values: *const T) -> Result<(), Failure> {
    if nvr > 0 && vr.is_null() {
        return reject(format!("nvr = {nvr} but vr is NULL"));
    }
    if nvr > 0 && values.is_null() {
        return reject(format!("nvr = {nvr} but the value array is NULL"));
    }
    Ok(())
}

/// Whether `v` may be set in `state`, with the reason when not (inlined into the set calls' loops; the refusal is
/// out of line).
#[inline]
fn check_settable(v: &Variable, state: State) -> Result<(), Failure> {
    let ok = match state {
        State::Instantiated => v.settable_when_instantiated(),
        State::InitializationMode => v.settable_in_initialization(),
        State::StepComplete => v.settable_between_steps(),
        _ => false,
    };
    if ok { Ok(()) } else { refuse_setting(v, state) }
}

/// Why [`check_settable`] refuses to set `v` in `state`.
#[cold]
#[inline(never)]
fn refuse_setting(v: &Variable, state: State) -> Result<(), Failure> {
    reject(format!(
        "{} (causality {}, variability {}) cannot be set in state {state:?}",
        v.name,
        v.causality.as_str(),
        v.variability.as_str()
    ))
}

/// `fmi2GetReal`.
///
/// # Safety
/// `vr` and `value` must point to `nvr` elements.
pub unsafe fn get_real<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetReal, |inst| {
            check_arrays(vr, nvr, value)?;
            for k in 0..nvr {
                let r = *vr.add(k);
                inst.variable(r, BaseType::Real)?;
                *value.add(k) = inst.model.get_real(r).map_err(|e| Failure::Rejected(e.to_string()))?;
            }
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2SetReal`: all values are checked (existence, permission, finiteness, range) before any is applied.
///
/// # Safety
/// `vr` and `value` must point to `nvr` elements.
pub unsafe fn set_real<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::SetReal, |inst| {
            check_arrays(vr, nvr, value)?;
            for k in 0..nvr {
                let (r, x) = (*vr.add(k), *value.add(k));
                let v = inst.variable(r, BaseType::Real)?;
                check_settable(v, inst.state)?;
                if let Kind::Real { unit, min, max, .. } = &v.kind {
                    if !x.is_finite() {
                        return reject(format!("{} = {x} [{unit}] is not a finite number", v.name));
                    }
                    let lo = min.unwrap_or(f64::NEG_INFINITY);
                    let hi = max.unwrap_or(f64::INFINITY);
                    if x < lo || x > hi {
                        return reject(format!("{} = {x} [{unit}] is outside the accepted range [{lo}, {hi}]", v.name));
                    }
                }
            }
            for k in 0..nvr {
                inst.model.set_real(*vr.add(k), *value.add(k)).map_err(|e| Failure::Rejected(e.to_string()))?;
            }
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// `vr` and `value` must point to `nvr` elements.
pub unsafe fn get_integer<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetInteger, |inst| {
            check_arrays(vr, nvr, value)?;
            for k in 0..nvr {
                let r = *vr.add(k);
                inst.variable(r, BaseType::Integer)?;
                *value.add(k) = inst.model.get_integer(r).map_err(|e| Failure::Rejected(e.to_string()))?;
            }
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// `vr` and `value` must point to `nvr` elements.
pub unsafe fn set_integer<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::SetInteger, |inst| {
            check_arrays(vr, nvr, value)?;
            for k in 0..nvr {
                let (r, x) = (*vr.add(k), *value.add(k));
                let v = inst.variable(r, BaseType::Integer)?;
                check_settable(v, inst.state)?;
                if let Kind::Integer { min, max, .. } = &v.kind {
                    let lo = min.unwrap_or(i32::MIN);
                    let hi = max.unwrap_or(i32::MAX);
                    if x < lo || x > hi {
                        return reject(format!("{} = {x} is outside the accepted range [{lo}, {hi}]", v.name));
                    }
                }
            }
            for k in 0..nvr {
                inst.model.set_integer(*vr.add(k), *value.add(k)).map_err(|e| Failure::Rejected(e.to_string()))?;
            }
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// `vr` and `value` must point to `nvr` elements.
pub unsafe fn get_boolean<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetBoolean, |inst| {
            check_arrays(vr, nvr, value)?;
            for k in 0..nvr {
                let r = *vr.add(k);
                inst.variable(r, BaseType::Boolean)?;
                let b = inst.model.get_boolean(r).map_err(|e| Failure::Rejected(e.to_string()))?;
                *value.add(k) = if b { FMI2_TRUE } else { FMI2_FALSE };
            }
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// `vr` and `value` must point to `nvr` elements.
pub unsafe fn set_boolean<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::SetBoolean, |inst| {
            check_arrays(vr, nvr, value)?;
            for k in 0..nvr {
                check_settable(inst.variable(*vr.add(k), BaseType::Boolean)?, inst.state)?;
            }
            for k in 0..nvr {
                inst.model
                    .set_boolean(*vr.add(k), *value.add(k) != FMI2_FALSE)
                    .map_err(|e| Failure::Rejected(e.to_string()))?;
            }
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2GetString`: the returned strings stay valid until the next call into this instance.
///
/// # Safety
/// `vr` and `value` must point to `nvr` elements.
pub unsafe fn get_string<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetString, |inst| {
            check_arrays(vr, nvr, value)?;
            let mut out = Vec::with_capacity(nvr);
            for k in 0..nvr {
                let r = *vr.add(k);
                inst.variable(r, BaseType::String)?;
                out.push(crate::instance::c_string(
                    &inst.model.get_string(r).map_err(|e| Failure::Rejected(e.to_string()))?,
                ));
            }
            STRING_BUFFER.with(|b| {
                let mut b = b.borrow_mut();
                *b = out;
                for (k, s) in b.iter().enumerate() {
                    *value.add(k) = s.as_ptr() as *const c_char;
                }
            });
            Ok(FMI2_OK)
        })
    }
}

thread_local! {
    /// Keeps the strings returned by `fmi2GetString` alive until the next call.
    static STRING_BUFFER: std::cell::RefCell<Vec<CString>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// `fmi2SetString`.
///
/// # Safety
/// `vr` and `value` must point to `nvr` elements, each a C string.
pub unsafe fn set_string<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::SetString, |inst| {
            check_arrays(vr, nvr, value)?;
            let mut strings = Vec::with_capacity(nvr);
            for k in 0..nvr {
                check_settable(inst.variable(*vr.add(k), BaseType::String)?, inst.state)?;
                match string_arg(*value.add(k)) {
                    Some(s) => strings.push(s),
                    None => return reject(format!("value[{k}] is NULL")),
                }
            }
            for (k, s) in strings.iter().enumerate() {
                inst.model.set_string(*vr.add(k), s).map_err(|e| Failure::Rejected(e.to_string()))?;
            }
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2GetDirectionalDerivative`: not provided (`providesDirectionalDerivative="false"`).
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn get_directional_derivative<M: CoSimulation>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetDirectionalDerivative, |_| {
            reject("directional derivatives are not provided (providesDirectionalDerivative=\"false\")")
        })
    }
}

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs="false"`).
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn set_real_input_derivatives<M: CoSimulation>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::SetRealInputDerivatives, |_| {
            reject("input derivatives are not supported (canInterpolateInputs=\"false\")")
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: not supported (`maxOutputDerivativeOrder="0"`).
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn get_real_output_derivatives<M: CoSimulation>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetRealOutputDerivatives, |_| {
            reject("output derivatives are not provided (maxOutputDerivativeOrder=\"0\")")
        })
    }
}

/// Relative tolerance for matching a communication point with the FMU's own time.
const TIME_TOLERANCE: f64 = 1e-9;

/// `fmi2DoStep`: checks the communication point, `h > 0` and the stop time, then advances the model to `t + h`.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn do_step<M: CoSimulation>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::DoStep, |inst| {
            if !(h.is_finite() && h > 0.0) {
                return reject(format!("communicationStepSize = {h} s must be finite and > 0"));
            }
            let tol = TIME_TOLERANCE * t.abs().max(1.0);
            if !t.is_finite() || (t - inst.time).abs() > tol {
                return reject(format!(
                    "currentCommunicationPoint = {t} s differs from the end of the previous step, {} s",
                    inst.time
                ));
            }
            if let Some(stop) = inst.experiment.stop_time
                && t + h > stop + TIME_TOLERANCE * stop.abs().max(1.0)
            {
                return reject(format!("the step to {} s would pass stopTime = {stop} s", t + h));
            }
            inst.model.do_step(t, h)?;
            inst.time = t + h;
            Ok(FMI2_OK)
        })
    }
}

/// `fmi2CancelStep` (only meaningful for asynchronous steps, which this layer never starts).
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn cancel_step<M: CoSimulation>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { enter::<M>(c, Call::CancelStep, |_| reject("no asynchronous step is in progress")) }
}

/// `fmi2GetStatus`: no asynchronous step exists, so no status kind is available.
///
/// # Safety
/// `status` must be valid for writing.
pub unsafe fn get_status<M: CoSimulation>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    status: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetStatus, |inst| {
            if status.is_null() {
                return reject("value is NULL");
            }
            inst.log(FMI2_DISCARD, Category::Discard, &format!("fmi2GetStatus: status kind {kind} is not available"));
            Ok(FMI2_DISCARD)
        })
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the end of the last completed step.
///
/// # Safety
/// `value` must be valid for writing.
pub unsafe fn get_real_status<M: CoSimulation>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetRealStatus, |inst| {
            if value.is_null() {
                return reject("value is NULL");
            }
            if kind == FMI2_LAST_SUCCESSFUL_TIME {
                *value = inst.time;
                Ok(FMI2_OK)
            } else {
                inst.log(
                    FMI2_DISCARD,
                    Category::Discard,
                    &format!("fmi2GetRealStatus: status kind {kind} is not a real status"),
                );
                Ok(FMI2_DISCARD)
            }
        })
    }
}

/// `fmi2GetIntegerStatus`: the standard defines no integer status kind.
///
/// # Safety
/// `value` must be valid for writing.
pub unsafe fn get_integer_status<M: CoSimulation>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetIntegerStatus, |inst| {
            if value.is_null() {
                return reject("value is NULL");
            }
            inst.log(
                FMI2_DISCARD,
                Category::Discard,
                &format!("fmi2GetIntegerStatus: status kind {kind} is not available"),
            );
            Ok(FMI2_DISCARD)
        })
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` says whether the model asked to end the simulation.
///
/// # Safety
/// `value` must be valid for writing.
pub unsafe fn get_boolean_status<M: CoSimulation>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetBooleanStatus, |inst| {
            if value.is_null() {
                return reject("value is NULL");
            }
            if kind == FMI2_TERMINATED {
                *value = if inst.terminated { FMI2_TRUE } else { FMI2_FALSE };
                Ok(FMI2_OK)
            } else {
                inst.log(
                    FMI2_DISCARD,
                    Category::Discard,
                    &format!("fmi2GetBooleanStatus: status kind {kind} is not a boolean status"),
                );
                Ok(FMI2_DISCARD)
            }
        })
    }
}

/// `fmi2GetStringStatus`: `fmi2PendingStatus` has no meaning without asynchronous steps.
///
/// # Safety
/// `value` must be valid for writing.
pub unsafe fn get_string_status<M: CoSimulation>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        enter::<M>(c, Call::GetStringStatus, |inst| {
            if value.is_null() {
                return reject("value is NULL");
            }
            inst.log(
                FMI2_DISCARD,
                Category::Discard,
                &format!("fmi2GetStringStatus: status kind {kind} is not available"),
            );
            Ok(FMI2_DISCARD)
        })
    }
}

pub use fmu_state::{
    deserialize_fmu_state, free_fmu_state, get_fmu_state, serialize_fmu_state, serialized_fmu_state_size, set_fmu_state,
};
