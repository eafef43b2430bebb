//! Driving the vehicle FMU's C API in-process, with a recording logger.

#![allow(dead_code)]

use crh3_vehicle as fmu;
use crh3_vehicle::fmu::{VehicleFmu, variables};
use fmi2_export::{testing::LogBook, types::*};
use std::ffi::CString;

/// One instance and its log.
pub struct Inst {
    pub c: fmi2Component,
    pub book: Box<LogBook>,
}

pub fn vr(name: &str) -> u32 {
    variables::value_reference(name).unwrap_or_else(|| panic!("no variable {name}"))
}

pub fn guid() -> CString {
    CString::new(fmi2_export::api::guid::<VehicleFmu>()).unwrap()
}

impl Inst {
    /// A freshly instantiated instance (state Instantiated).
    pub fn new(name: &str) -> Self {
        let book = Box::new(LogBook::default());
        let callbacks = fmi2_export::testing::callbacks(&book);
        let name = CString::new(name).unwrap();
        // SAFETY: valid strings; the callbacks are copied and the book outlives the instance.
        let c = unsafe {
            fmu::fmi2Instantiate(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid().as_ptr(),
                std::ptr::null(),
                &callbacks,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        assert!(!c.is_null(), "instantiate failed: {:?}", book.entries());
        Self { c, book }
    }

    /// Instantiated, experiment set up, initialised: state StepComplete at t = 0.
    pub fn stepping(name: &str) -> Self {
        let i = Self::new(name);
        assert_eq!(i.setup(), FMI2_OK);
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmu::fmi2EnterInitializationMode(i.c), FMI2_OK);
            assert_eq!(fmu::fmi2ExitInitializationMode(i.c), FMI2_OK, "{:?}", i.book.errors());
        }
        i
    }

    pub fn setup(&self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { fmu::fmi2SetupExperiment(self.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0) }
    }

    pub fn set(&self, name: &str, value: f64) -> fmi2Status {
        let r = vr(name);
        // SAFETY: one value reference, one value.
        unsafe { fmu::fmi2SetReal(self.c, &r, 1, &value) }
    }

    pub fn set_bool(&self, name: &str, value: bool) -> fmi2Status {
        let r = vr(name);
        let x = if value { FMI2_TRUE } else { FMI2_FALSE };
        // SAFETY: one value reference, one value.
        unsafe { fmu::fmi2SetBoolean(self.c, &r, 1, &x) }
    }

    pub fn get(&self, name: &str) -> f64 {
        let r = vr(name);
        let mut x = f64::NAN;
        // SAFETY: as above.
        let s = unsafe { fmu::fmi2GetReal(self.c, &r, 1, &mut x) };
        assert_eq!(s, FMI2_OK, "get {name}: {:?}", self.book.errors());
        x
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { fmu::fmi2DoStep(self.c, t, h, FMI2_TRUE) }
    }

    pub fn static_loads(&self) {
        for k in 1..=4 {
            assert_eq!(self.set(&format!("wheelset{k}.Fz"), 156_960.0), FMI2_OK);
        }
    }

    pub fn last_error(&self) -> String {
        self.book.errors().last().cloned().unwrap_or_default()
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: freed once; the test does not use `c` afterwards.
        unsafe { fmu::fmi2FreeInstance(self.c) };
    }
}
