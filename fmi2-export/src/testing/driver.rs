//! [`Driver`]: one instance of a model driven through the layer's C-API bodies ([`crate::api`]), in-process, exactly as
//! a master calls the exported symbols (state checks, range checks and the logger included), generic over the model so
//! that checks written once apply to every FMU built on the layer.

use super::{LogBook, callbacks};
use crate::{CoSimulation, api, types::*};
use std::ffi::CString;
use std::marker::PhantomData;

/// A live instance of model `M` and the log it writes.
pub struct Driver<M: CoSimulation> {
    c: fmi2Component,
    book: Box<LogBook>,
    model: PhantomData<M>,
}

/// A scalar value of any of the four FMI base types.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// `fmi2Real`.
    Real(f64),
    /// `fmi2Integer`.
    Integer(i32),
    /// `fmi2Boolean`.
    Boolean(bool),
}

impl Value {
    /// Whether two values are the same to the bit (a NaN equals itself).
    pub fn same(&self, other: &Value) -> bool {
        match (self, other) {
            (Value::Real(a), Value::Real(b)) => a.to_bits() == b.to_bits(),
            _ => self == other,
        }
    }
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
        }
    }
}

impl<M: CoSimulation> Driver<M> {
    /// `fmi2Instantiate` as a co-simulation instance with the model's own GUID and no resource location.
    pub fn instantiate(name: &str) -> Result<Self, String> {
        let book = Box::new(LogBook::default());
        let functions = callbacks(&book);
        let name = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(api::guid::<M>()).map_err(|e| e.to_string())?;
        // SAFETY: valid NUL-terminated strings and callbacks; the callbacks struct is copied by the layer and the book
        // it points to is owned by the driver, which outlives the instance (freed in `drop` before the book).
        let c = unsafe {
            api::instantiate::<M>(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &functions,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        if c.is_null() {
            return Err(format!("fmi2Instantiate failed: {:?}", book.errors()));
        }
        Ok(Self { c, book, model: PhantomData })
    }

    /// The instance's log.
    pub fn log(&self) -> &LogBook {
        &self.book
    }

    fn check(&self, call: &str, status: fmi2Status) -> Result<(), String> {
        if status == FMI2_OK {
            Ok(())
        } else {
            Err(format!("{call} returned status {status}: {:?}", self.book.errors()))
        }
    }

    /// `fmi2SetupExperiment` (start time, no stop time), `fmi2EnterInitializationMode`, `fmi2ExitInitializationMode`.
    pub fn initialise(&self, start_time: f64) -> Result<(), String> {
        // SAFETY: `c` is the live instance this driver owns.
        unsafe {
            self.check(
                "fmi2SetupExperiment",
                api::setup_experiment::<M>(self.c, FMI2_FALSE, 0.0, start_time, FMI2_FALSE, 0.0),
            )?;
            self.check("fmi2EnterInitializationMode", api::enter_initialization_mode::<M>(self.c))?;
            self.check("fmi2ExitInitializationMode", api::exit_initialization_mode::<M>(self.c))
        }
    }

    /// `fmi2SetDebugLogging(on, categories)` (no categories: all of them).
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Result<(), String> {
        let owned: Vec<CString> =
            categories.iter().map(|c| CString::new(*c)).collect::<Result<_, _>>().map_err(|e| e.to_string())?;
        let pointers: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        let flag = if on { FMI2_TRUE } else { FMI2_FALSE };
        // SAFETY: `pointers` holds `len` valid strings (owned above) for the duration of the call.
        self.check("fmi2SetDebugLogging", unsafe {
            api::set_debug_logging::<M>(self.c, flag, pointers.len(), pointers.as_ptr())
        })
    }

    /// `fmi2DoStep(t, h)`.
    pub fn step(&self, t: f64, h: f64) -> Result<(), String> {
        // SAFETY: as above.
        self.check("fmi2DoStep", unsafe { api::do_step::<M>(self.c, t, h, FMI2_TRUE) })
    }

    /// The value of variable `vr` (Real, Integer or Boolean, by the table's type).
    pub fn get(&self, vr: u32) -> Result<Value, String> {
        let kind = &M::variables().get(vr as usize).ok_or_else(|| format!("no variable {vr}"))?.kind;
        // SAFETY: one value reference and one value slot of the variable's type.
        unsafe {
            match kind {
                crate::Kind::Real { .. } => {
                    let mut x = 0.0;
                    self.check("fmi2GetReal", api::get_real::<M>(self.c, &vr, 1, &mut x))?;
                    Ok(Value::Real(x))
                }
                crate::Kind::Integer { .. } => {
                    let mut x = 0;
                    self.check("fmi2GetInteger", api::get_integer::<M>(self.c, &vr, 1, &mut x))?;
                    Ok(Value::Integer(x))
                }
                crate::Kind::Boolean { .. } => {
                    let mut x = FMI2_FALSE;
                    self.check("fmi2GetBoolean", api::get_boolean::<M>(self.c, &vr, 1, &mut x))?;
                    Ok(Value::Boolean(x != FMI2_FALSE))
                }
                crate::Kind::String { .. } => Err(format!("variable {vr} is a String")),
            }
        }
    }

    /// Set variable `vr` to `value`.
    pub fn set(&self, vr: u32, value: &Value) -> Result<(), String> {
        // SAFETY: one value reference and one value.
        unsafe {
            match value {
                Value::Real(x) => self.check("fmi2SetReal", api::set_real::<M>(self.c, &vr, 1, x)),
                Value::Integer(x) => self.check("fmi2SetInteger", api::set_integer::<M>(self.c, &vr, 1, x)),
                Value::Boolean(b) => {
                    let x = if *b { FMI2_TRUE } else { FMI2_FALSE };
                    self.check("fmi2SetBoolean", api::set_boolean::<M>(self.c, &vr, 1, &x))
                }
            }
        }
    }

    /// Set the String variable `vr` to `value`.
    pub fn set_string(&self, vr: u32, value: &str) -> Result<(), String> {
        let value = CString::new(value).map_err(|e| e.to_string())?;
        let pointer: fmi2String = value.as_ptr();
        // SAFETY: one value reference and one valid string that outlives the call.
        self.check("fmi2SetString", unsafe { api::set_string::<M>(self.c, &vr, 1, &pointer) })
    }

    /// Set the variable called `name`.
    pub fn set_by_name(&self, name: &str, value: &Value) -> Result<(), String> {
        let v = M::variables().iter().find(|v| v.name == name).ok_or_else(|| format!("no variable {name}"))?;
        self.set(v.value_reference, value)
    }
}

/// A saved FMU state of a [`Driver`]'s instance, freed with it by [`Driver::free_state`].
#[derive(Debug)]
pub struct SavedState(fmi2FMUstate);

impl<M: CoSimulation> Driver<M> {
    /// `fmi2GetFMUstate` into a new state.
    pub fn get_state(&self) -> Result<SavedState, String> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: `c` is live; `s` is a valid slot for one pointer.
        self.check("fmi2GetFMUstate", unsafe { crate::fmu_state::get_fmu_state::<M>(self.c, &mut s) })?;
        Ok(SavedState(s))
    }

    /// `fmi2SetFMUstate`.
    pub fn set_state(&self, s: &SavedState) -> Result<(), String> {
        // SAFETY: `s` is a live state of this FMU (only this driver's methods make them).
        self.check("fmi2SetFMUstate", unsafe { crate::fmu_state::set_fmu_state::<M>(self.c, s.0) })
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_state(&self, mut s: SavedState) -> Result<(), String> {
        // SAFETY: as above; the pointer is not used again.
        self.check("fmi2FreeFMUstate", unsafe { crate::fmu_state::free_fmu_state::<M>(self.c, &mut s.0) })
    }

    /// `fmi2SerializedFMUstateSize` and `fmi2SerializeFMUstate`: the bytes of `s`.
    pub fn serialize_state(&self, s: &SavedState) -> Result<Vec<u8>, String> {
        let mut size = 0;
        // SAFETY: as above; `size` is valid for writing and the buffer holds `size` bytes.
        unsafe {
            self.check(
                "fmi2SerializedFMUstateSize",
                crate::fmu_state::serialized_fmu_state_size::<M>(self.c, s.0, &mut size),
            )?;
            let mut bytes = vec![0u8; size];
            self.check(
                "fmi2SerializeFMUstate",
                crate::fmu_state::serialize_fmu_state::<M>(self.c, s.0, bytes.as_mut_ptr() as *mut fmi2Byte, size),
            )?;
            Ok(bytes)
        }
    }

    /// `fmi2DeSerializeFMUstate` into a new state.
    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<SavedState, String> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: `bytes` is valid for `len` bytes; `s` a valid slot.
        self.check("fmi2DeSerializeFMUstate", unsafe {
            crate::fmu_state::deserialize_fmu_state::<M>(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s)
        })?;
        Ok(SavedState(s))
    }
}

impl<M: CoSimulation> Drop for Driver<M> {
    fn drop(&mut self) {
        // SAFETY: the instance is freed once, here; the book is dropped after it.
        unsafe { api::free_instance::<M>(self.c) };
    }
}
