//! The C types of the FMI 2.0 API (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`), declared by hand.
//!
//! Declaring them here keeps libclang out of every FMU build. C enums are `c_int`; the logger is a variadic C function
//! pointer that Rust can call (it is always called with the format `"%s"` and one pre-formatted message, never with user
//! text as a format). `layout_tests` checks sizes and alignments against the header definitions on this platform.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the opaque instance pointer handed to the master.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's opaque pointer, passed back to its logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque saved state.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference` (`unsigned int`).
pub type fmi2ValueReference = c_uint;
/// `fmi2Real` (`double`).
pub type fmi2Real = f64;
/// `fmi2Integer` (`int`).
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (`int`, 0 or 1).
pub type fmi2Boolean = c_int;
/// `fmi2Char` (`char`).
pub type fmi2Char = c_char;
/// `fmi2String` (`const char*`).
pub type fmi2String = *const c_char;
/// `fmi2Byte` (`char`).
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// `fmi2Status` (a C enum).
pub type fmi2Status = c_int;
/// `fmi2OK`.
pub const FMI2_OK: fmi2Status = 0;
/// `fmi2Warning`.
pub const FMI2_WARNING: fmi2Status = 1;
/// `fmi2Discard`.
pub const FMI2_DISCARD: fmi2Status = 2;
/// `fmi2Error`.
pub const FMI2_ERROR: fmi2Status = 3;
/// `fmi2Fatal`.
pub const FMI2_FATAL: fmi2Status = 4;
/// `fmi2Pending`.
pub const FMI2_PENDING: fmi2Status = 5;

/// `fmi2Type` (a C enum).
pub type fmi2Type = c_int;
/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: fmi2Type = 1;

/// `fmi2StatusKind` (a C enum).
pub type fmi2StatusKind = c_int;
/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: `void (*)(env, instanceName, status, category, message, ...)`.
pub type fmi2CallbackLogger =
    Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>;
/// `fmi2CallbackAllocateMemory`.
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`.
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// `fmi2CallbackFunctions`, copied by `fmi2Instantiate` (the master may free its own copy afterwards).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger; required by this layer.
    pub logger: fmi2CallbackLogger,
    /// Allocator; unused (`canNotUseMemoryManagementFunctions="true"`).
    pub allocate_memory: fmi2CallbackAllocateMemory,
    /// Deallocator; unused.
    pub free_memory: fmi2CallbackFreeMemory,
    /// Asynchronous step callback; unused (no asynchronous `fmi2DoStep`).
    pub step_finished: fmi2StepFinished,
    /// The master's environment pointer, passed back to the logger.
    pub component_environment: fmi2ComponentEnvironment,
}

#[cfg(test)]
mod layout_tests {
    use super::*;
    use std::mem::{align_of, size_of};

    /// The FMI 2.0 headers define these as `int`, `unsigned int`, `double`, `char`, pointers and a struct of five
    /// pointers; a mismatch here would corrupt every call.
    #[test]
    fn c_types_match_the_fmi2_headers() {
        assert_eq!(size_of::<fmi2Integer>(), size_of::<c_int>());
        assert_eq!(size_of::<fmi2Boolean>(), size_of::<c_int>());
        assert_eq!(size_of::<fmi2ValueReference>(), size_of::<c_uint>());
        assert_eq!(size_of::<fmi2Real>(), 8);
        assert_eq!(size_of::<fmi2Char>(), 1);
        assert_eq!(size_of::<fmi2Status>(), size_of::<c_int>());
        assert_eq!(size_of::<fmi2Type>(), size_of::<c_int>());
        assert_eq!(size_of::<fmi2StatusKind>(), size_of::<c_int>());
        let ptr = size_of::<*const c_void>();
        assert_eq!(size_of::<fmi2CallbackLogger>(), ptr);
        assert_eq!(size_of::<fmi2StepFinished>(), ptr);
        assert_eq!(size_of::<fmi2CallbackFunctions>(), 5 * ptr);
        assert_eq!(align_of::<fmi2CallbackFunctions>(), align_of::<*const c_void>());
        assert_eq!((FMI2_OK, FMI2_WARNING, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL, FMI2_PENDING), (0, 1, 2, 3, 4, 5));
        assert_eq!((FMI2_MODEL_EXCHANGE, FMI2_CO_SIMULATION), (0, 1));
        assert_eq!(
            (FMI2_DO_STEP_STATUS, FMI2_PENDING_STATUS, FMI2_LAST_SUCCESSFUL_TIME, FMI2_TERMINATED),
            (0, 1, 2, 3)
        );
    }
}
