//! The vehicle FMU's C API, called in-process: calling sequence, bad arguments, parameter validation, independent
//! instances, FMU state round trips and the static equilibrium.

mod support;

use crh3_vehicle as fmu;
use fmi2_export::types::*;
use std::ffi::CString;
use support::{Inst, vr};

/// Calls the FMI 2.0 calling sequence (§4.2.4) forbids in each state, transcribed from the standard independently of
/// the layer's table; each must return fmi2Error and log a reason naming the function.
#[test]
fn every_forbidden_call_in_each_state_is_an_error_with_a_logged_reason() {
    type Probe = (&'static str, fn(&Inst) -> fmi2Status);
    let r = vr("carbody.mass");
    let probes: Vec<Probe> = vec![
        ("fmi2SetupExperiment", |i| i.setup()),
        ("fmi2EnterInitializationMode", |i| unsafe { fmu::fmi2EnterInitializationMode(i.c) }),
        ("fmi2ExitInitializationMode", |i| unsafe { fmu::fmi2ExitInitializationMode(i.c) }),
        ("fmi2DoStep", |i| i.step(0.0, 1e-3)),
        ("fmi2Terminate", |i| unsafe { fmu::fmi2Terminate(i.c) }),
        ("fmi2CancelStep", |i| unsafe { fmu::fmi2CancelStep(i.c) }),
        ("fmi2GetReal", |i| {
            let (r, mut x) = (vr("carbody.z"), 0.0);
            unsafe { fmu::fmi2GetReal(i.c, &r, 1, &mut x) }
        }),
        ("fmi2SetReal", |i| i.set("wheelset1.Fz", 1.0)),
        ("fmi2GetRealStatus", |i| {
            let mut x = 0.0;
            unsafe { fmu::fmi2GetRealStatus(i.c, FMI2_LAST_SUCCESSFUL_TIME, &mut x) }
        }),
        ("fmi2GetBooleanStatus", |i| {
            let mut x = 0;
            unsafe { fmu::fmi2GetBooleanStatus(i.c, FMI2_TERMINATED, &mut x) }
        }),
        ("fmi2GetStatus", |i| {
            let mut x = 0;
            unsafe { fmu::fmi2GetStatus(i.c, FMI2_DO_STEP_STATUS, &mut x) }
        }),
        ("fmi2GetIntegerStatus", |i| {
            let mut x = 0;
            unsafe { fmu::fmi2GetIntegerStatus(i.c, FMI2_DO_STEP_STATUS, &mut x) }
        }),
        ("fmi2GetStringStatus", |i| {
            let mut x = std::ptr::null();
            unsafe { fmu::fmi2GetStringStatus(i.c, FMI2_PENDING_STATUS, &mut x) }
        }),
        ("fmi2GetInteger", |i| {
            let (r, mut x) = (vr("secondary.yaw_damper_curve"), 0);
            unsafe { fmu::fmi2GetInteger(i.c, &r, 1, &mut x) }
        }),
        ("fmi2SetInteger", |i| {
            let r = vr("secondary.yaw_damper_curve");
            unsafe { fmu::fmi2SetInteger(i.c, &r, 1, &1) }
        }),
        ("fmi2GetBoolean", |i| {
            let mut x = 0;
            unsafe { fmu::fmi2GetBoolean(i.c, std::ptr::null(), 0, &mut x) }
        }),
        ("fmi2SetBoolean", |i| unsafe { fmu::fmi2SetBoolean(i.c, std::ptr::null(), 0, std::ptr::null()) }),
        ("fmi2GetString", |i| {
            let mut x = std::ptr::null();
            unsafe { fmu::fmi2GetString(i.c, std::ptr::null(), 0, &mut x) }
        }),
        ("fmi2SetString", |i| unsafe { fmu::fmi2SetString(i.c, std::ptr::null(), 0, std::ptr::null()) }),
        ("fmi2GetDirectionalDerivative", |i| unsafe {
            fmu::fmi2GetDirectionalDerivative(
                i.c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut(),
            )
        }),
        ("fmi2SetRealInputDerivatives", |i| unsafe {
            fmu::fmi2SetRealInputDerivatives(i.c, std::ptr::null(), 0, std::ptr::null(), std::ptr::null())
        }),
        ("fmi2GetRealOutputDerivatives", |i| unsafe {
            fmu::fmi2GetRealOutputDerivatives(i.c, std::ptr::null(), 0, std::ptr::null(), std::ptr::null_mut())
        }),
    ];
    let _ = r;
    // (state name, how to reach it, calls forbidden there)
    type Reach = fn() -> Inst;
    let states: Vec<(&str, Reach, Vec<&str>)> = vec![
        (
            "Instantiated",
            || Inst::new("a"),
            vec![
                "fmi2ExitInitializationMode",
                "fmi2DoStep",
                "fmi2Terminate",
                "fmi2CancelStep",
                "fmi2GetReal",
                "fmi2GetInteger",
                "fmi2GetBoolean",
                "fmi2GetString",
                "fmi2GetDirectionalDerivative",
                "fmi2GetRealOutputDerivatives",
                "fmi2GetStatus",
                "fmi2GetRealStatus",
                "fmi2GetIntegerStatus",
                "fmi2GetBooleanStatus",
                "fmi2GetStringStatus",
            ],
        ),
        (
            "InitializationMode",
            || {
                let i = Inst::new("b");
                assert_eq!(i.setup(), FMI2_OK);
                assert_eq!(unsafe { fmu::fmi2EnterInitializationMode(i.c) }, FMI2_OK);
                i
            },
            vec![
                "fmi2SetupExperiment",
                "fmi2EnterInitializationMode",
                "fmi2DoStep",
                "fmi2Terminate",
                "fmi2CancelStep",
                "fmi2GetRealOutputDerivatives",
                "fmi2GetStatus",
                "fmi2GetRealStatus",
                "fmi2GetIntegerStatus",
                "fmi2GetBooleanStatus",
                "fmi2GetStringStatus",
            ],
        ),
        (
            "StepComplete",
            || Inst::stepping("c"),
            vec!["fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2CancelStep"],
        ),
        (
            "Terminated",
            || {
                let i = Inst::stepping("d");
                assert_eq!(unsafe { fmu::fmi2Terminate(i.c) }, FMI2_OK);
                i
            },
            vec![
                "fmi2SetupExperiment",
                "fmi2EnterInitializationMode",
                "fmi2ExitInitializationMode",
                "fmi2DoStep",
                "fmi2Terminate",
                "fmi2CancelStep",
                "fmi2SetReal",
                "fmi2SetInteger",
                "fmi2SetBoolean",
                "fmi2SetString",
                "fmi2SetRealInputDerivatives",
            ],
        ),
        (
            "Error",
            || {
                // Jointly inconsistent parameters make initialisation fail: the instance is in the error state.
                let i = Inst::new("e");
                assert_eq!(i.set("geometry.secondary_top_height", 0.5), FMI2_OK);
                assert_eq!(i.setup(), FMI2_OK);
                assert_eq!(unsafe { fmu::fmi2EnterInitializationMode(i.c) }, FMI2_OK);
                assert_eq!(unsafe { fmu::fmi2ExitInitializationMode(i.c) }, FMI2_ERROR);
                i
            },
            vec![
                "fmi2SetupExperiment",
                "fmi2EnterInitializationMode",
                "fmi2ExitInitializationMode",
                "fmi2DoStep",
                "fmi2Terminate",
                "fmi2CancelStep",
                "fmi2SetReal",
                "fmi2SetInteger",
                "fmi2SetBoolean",
                "fmi2SetString",
                "fmi2SetRealInputDerivatives",
                "fmi2GetStatus",
                "fmi2GetRealStatus",
                "fmi2GetIntegerStatus",
                "fmi2GetBooleanStatus",
                "fmi2GetStringStatus",
            ],
        ),
    ];
    let mut checked = 0;
    for (state, reach, forbidden) in states {
        for (name, call) in &probes {
            if !forbidden.contains(name) {
                continue;
            }
            let inst = reach();
            inst.book.clear();
            assert_eq!(call(&inst), FMI2_ERROR, "{name} in {state} must be fmi2Error");
            let why = inst.last_error();
            assert!(why.contains(name) && why.contains(state), "{name} in {state}: logged {why:?}");
            checked += 1;
        }
    }
    assert_eq!(checked, 15 + 11 + 4 + 11 + 16);
}

#[test]
fn null_pointers_and_unknown_value_references_are_errors() {
    let i = Inst::stepping("nulls");
    let mut x = 0.0;
    // SAFETY: deliberately bad arguments; the layer must reject them before dereferencing.
    unsafe {
        assert_eq!(fmu::fmi2GetReal(i.c, std::ptr::null(), 1, &mut x), FMI2_ERROR);
        assert!(i.last_error().contains("vr is NULL"), "{}", i.last_error());
        let r = vr("carbody.z");
        assert_eq!(fmu::fmi2GetReal(i.c, &r, 1, std::ptr::null_mut()), FMI2_ERROR);
        let bad = 99_999;
        assert_eq!(fmu::fmi2GetReal(i.c, &bad, 1, &mut x), FMI2_ERROR);
        assert!(i.last_error().contains("unknown value reference 99999"), "{}", i.last_error());
        let int_vr = vr("secondary.yaw_damper_curve");
        assert_eq!(fmu::fmi2GetReal(i.c, &int_vr, 1, &mut x), FMI2_ERROR);
        assert!(i.last_error().contains("Integer"), "{}", i.last_error());
        let fixed = vr("carbody.mass");
        assert_eq!(fmu::fmi2SetReal(i.c, &fixed, 1, &50_000.0), FMI2_ERROR);
        let why = i.last_error();
        assert!(why.contains("carbody.mass") && why.contains("cannot be set in state StepComplete"), "{why}");
        assert_eq!(fmu::fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, FMI2_TRUE), FMI2_ERROR);
        assert_eq!(fmu::fmi2GetFMUstate(i.c, std::ptr::null_mut()), FMI2_ERROR);
        assert_eq!(fmu::fmi2SetFMUstate(i.c, std::ptr::null_mut()), FMI2_ERROR);
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmu::fmi2FreeFMUstate(i.c, &mut state), FMI2_OK, "freeing a NULL state is a no-op");
        let cats = [std::ptr::null::<std::ffi::c_char>()];
        assert_eq!(fmu::fmi2SetDebugLogging(i.c, FMI2_TRUE, 1, cats.as_ptr()), FMI2_ERROR);
        // A rejected call leaves the instance usable.
        assert_eq!(i.step(0.0, 1e-3), FMI2_OK);
    }
}

#[test]
fn instantiate_checks_guid_type_and_logger() {
    let book = fmi2_export::testing::LogBook::default();
    let callbacks = fmi2_export::testing::callbacks(&book);
    let name = CString::new("x").unwrap();
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    // SAFETY: valid strings and callbacks.
    unsafe {
        let c =
            fmu::fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, wrong.as_ptr(), std::ptr::null(), &callbacks, 0, 0);
        assert!(c.is_null());
        assert!(book.errors().last().unwrap().contains("does not match"));
        let c = fmu::fmi2Instantiate(
            name.as_ptr(),
            FMI2_MODEL_EXCHANGE,
            support::guid().as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(c.is_null());
        assert!(book.errors().last().unwrap().contains("co-simulation FMU only"));
        let mut no_logger = callbacks;
        no_logger.logger = None;
        let c = fmu::fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            support::guid().as_ptr(),
            std::ptr::null(),
            &no_logger,
            0,
            0,
        );
        assert!(c.is_null());
        let uri = CString::new("file:/tmp/some%20dir/resources").unwrap();
        let c = fmu::fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            support::guid().as_ptr(),
            uri.as_ptr(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        fmu::fmi2FreeInstance(c);
    }
    assert_eq!(
        fmi2_export::api::resource_dir_from_uri("file:///tmp/some%20dir/resources").unwrap(),
        std::path::PathBuf::from("/tmp/some dir/resources")
    );
    assert_eq!(fmi2_export::api::resource_dir_from_uri("file:/tmp/r").unwrap(), std::path::PathBuf::from("/tmp/r"));
    assert!(fmi2_export::api::resource_dir_from_uri("http://example.org/r").is_err());
}

#[test]
fn invalid_parameters_are_rejected_with_their_name() {
    for (name, value) in [
        ("carbody.mass", -48_000.0),
        ("carbody.mass", 0.0),
        ("wheelset.mass", f64::NAN),
        ("bogie.Iyy", -1.0),
        ("carbody.Ixx", f64::INFINITY),
        ("primary.kz", -1.0e6),
        ("secondary.kz", 0.0),
        ("speed", -83.33),
        ("speed", f64::NAN),
    ] {
        let i = Inst::new("params");
        assert_eq!(i.set(name, value), FMI2_ERROR, "{name} = {value}");
        let why = i.last_error();
        assert!(why.contains(name), "{name} = {value}: {why}");
    }
    // Individually valid, jointly inconsistent: caught when initialisation ends.
    let i = Inst::new("inconsistent");
    assert_eq!(i.set("geometry.secondary_top_height", 0.5), FMI2_OK);
    assert_eq!(i.setup(), FMI2_OK);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmu::fmi2EnterInitializationMode(i.c), FMI2_OK);
        assert_eq!(fmu::fmi2ExitInitializationMode(i.c), FMI2_ERROR);
    }
    assert!(i.last_error().contains("geometry.secondary_top_height"), "{}", i.last_error());
}

#[test]
fn do_step_checks_time_step_and_stop_time() {
    let i = Inst::new("time");
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmu::fmi2SetupExperiment(i.c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 0.01), FMI2_OK);
        assert_eq!(fmu::fmi2EnterInitializationMode(i.c), FMI2_OK);
        assert_eq!(fmu::fmi2ExitInitializationMode(i.c), FMI2_OK);
    }
    assert_eq!(i.step(0.0, 0.0), FMI2_ERROR);
    assert!(i.last_error().contains("must be finite and > 0"));
    assert_eq!(i.step(0.0, -1e-3), FMI2_ERROR);
    assert_eq!(i.step(0.5, 1e-3), FMI2_ERROR);
    assert!(i.last_error().contains("differs from the end of the previous step"));
    assert_eq!(i.step(0.0, 0.02), FMI2_ERROR);
    assert!(i.last_error().contains("stopTime"));
    assert_eq!(i.step(0.0, 0.005), FMI2_OK);
    assert_eq!(i.step(0.005, 0.005), FMI2_OK);
    let mut t = 0.0;
    // SAFETY: live instance.
    assert_eq!(unsafe { fmu::fmi2GetRealStatus(i.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) }, FMI2_OK);
    assert_eq!(t, 0.01);
}

/// Static equilibrium: with each wheelset's vertical input equal to its share of the weight (64,000 kg · g / 4 =
/// 156.96 kN upward), every body's acceleration stays below 1e-6 m/s² (and rad/s²) over 2 s; returns the instance
/// at 2 s.
fn hold_still_for_two_seconds(levelling: bool) -> Inst {
    let i = Inst::new("static");
    assert_eq!(i.set_bool("levelling", levelling), FMI2_OK);
    assert_eq!(i.setup(), FMI2_OK);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmu::fmi2EnterInitializationMode(i.c), FMI2_OK);
        assert_eq!(fmu::fmi2ExitInitializationMode(i.c), FMI2_OK, "{:?}", i.book.errors());
    }
    i.static_loads();
    let accelerations: Vec<String> = ["wheelset1", "wheelset2", "wheelset3", "wheelset4"]
        .iter()
        .flat_map(|w| [format!("{w}.ay"), format!("{w}.az")])
        .chain(["centre", "front", "rear"].iter().flat_map(|p| [format!("carbody.az_{p}"), format!("carbody.ay_{p}")]))
        .chain(
            ["bogie1", "bogie2"]
                .iter()
                .flat_map(|b| ["ay", "az", "aroll", "apitch", "ayaw"].map(|a| format!("{b}.{a}"))),
        )
        .collect();
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for n in 0..2000 {
        assert_eq!(i.step(n as f64 * h, h), FMI2_OK);
        for a in &accelerations {
            worst = worst.max(i.get(a).abs());
        }
    }
    assert!(worst < 1e-6, "levelling {levelling}: largest acceleration {worst} m/s²");
    assert!((i.get("wheelset1.x") - (25.0 + 83.33 * 2.0)).abs() < 1e-9);
    assert!((i.get("wheelset4.x") - (25.0 - 19.875 + 83.33 * 2.0)).abs() < 1e-9);
    assert!((i.get("wheelset1.omega") - 83.33 / 0.46).abs() < 1e-9);
    i
}

/// With levelling (the default) the car body and both bogie frames rest at their design pose: every displacement
/// within 1 mm (and 1 mrad) of it.
#[test]
fn a_levelled_vehicle_holds_its_design_heights_under_static_wheel_loads() {
    let i = hold_still_for_two_seconds(true);
    for body in ["carbody", "bogie1", "bogie2"] {
        for slot in ["x", "y", "z", "roll", "pitch", "yaw"] {
            let x = i.get(&format!("{body}.{slot}"));
            assert!(x.abs() < 1e-3, "{body}.{slot} = {x}");
        }
    }
}

/// Without levelling the sag is the computed one (0.358 m): the car body's 48 t on four 0.40 MN/m air springs plus
/// the bogie sag, (24 t + 3.2 t) on four 1.04 MN/m axle boxes.
#[test]
fn without_levelling_the_bodies_sag_by_the_hand_calculation() {
    let i = hold_still_for_two_seconds(false);
    let bogie_sag = (24_000.0 + 3_200.0) * 9.81 / (4.0 * 1.04e6);
    let car_sag = 48_000.0 * 9.81 / 1.6e6 + bogie_sag;
    assert!((i.get("bogie1.z") + bogie_sag).abs() < 1e-9);
    assert!((i.get("carbody.z") + car_sag).abs() < 1e-9);
    assert!((car_sag - 0.358).abs() < 5e-4, "{car_sag}");
}

fn run(i: &Inst, from: usize, to: usize, h: f64) -> Vec<f64> {
    let names = ["carbody.z", "carbody.pitch", "bogie1.z", "wheelset1.z", "wheelset2.yaw", "bogie2.roll"];
    let mut out = Vec::new();
    for n in from..to {
        // A varying wrench so that every DOF moves.
        let t = n as f64 * h;
        assert_eq!(i.set("wheelset1.Fz", 156_960.0 + 2e4 * (40.0 * t).sin()), FMI2_OK);
        assert_eq!(i.set("wheelset2.Mz", 3e3 * (25.0 * t).cos()), FMI2_OK);
        assert_eq!(i.set("wheelset3.Fy", 1e4 * (7.0 * t).sin()), FMI2_OK);
        assert_eq!(i.step(t, h), FMI2_OK);
        out.extend(names.iter().map(|n| i.get(n)));
    }
    out
}

#[test]
fn two_instances_in_one_process_are_identical_and_independent() {
    let (a, b) = (Inst::stepping("a"), Inst::stepping("b"));
    a.static_loads();
    b.static_loads();
    let ra = run(&a, 0, 500, 1e-3);
    // Disturb b's parameters-free inputs differently for a while, on a third instance in between: no cross-talk.
    let c = Inst::stepping("c");
    assert_eq!(c.set("wheelset1.Fz", 1e6), FMI2_OK);
    assert_eq!(c.step(0.0, 1e-3), FMI2_OK);
    let rb = run(&b, 0, 500, 1e-3);
    assert_eq!(ra, rb, "bit-identical results");
    assert!(ra.iter().any(|x| *x != ra[0]), "the run must move");
}

#[test]
fn get_serialize_deserialize_set_state_continues_bit_identically() {
    let reference = Inst::stepping("ref");
    reference.static_loads();
    let mut expected = run(&reference, 0, 300, 1e-3);
    expected.drain(..200 * 6);
    let i = Inst::stepping("restored");
    i.static_loads();
    run(&i, 0, 200, 1e-3);
    // SAFETY: the state pointers are only used with this instance and freed once.
    unsafe {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmu::fmi2GetFMUstate(i.c, &mut s), FMI2_OK);
        let mut size = 0usize;
        assert_eq!(fmu::fmi2SerializedFMUstateSize(i.c, s, &mut size), FMI2_OK);
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(fmu::fmi2SerializeFMUstate(i.c, s, bytes.as_mut_ptr(), size), FMI2_OK);
        assert_eq!(fmu::fmi2FreeFMUstate(i.c, &mut s), FMI2_OK);
        assert!(s.is_null());
        // Run on, then go back through the serialized bytes.
        run(&i, 200, 260, 1e-3);
        let mut restored: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmu::fmi2DeSerializeFMUstate(i.c, bytes.as_ptr(), size, &mut restored), FMI2_OK);
        assert_eq!(fmu::fmi2SetFMUstate(i.c, restored), FMI2_OK);
        // Overwrite in place works too.
        assert_eq!(fmu::fmi2GetFMUstate(i.c, &mut restored), FMI2_OK);
        assert_eq!(fmu::fmi2FreeFMUstate(i.c, &mut restored), FMI2_OK);
        bytes[0] ^= 0x5a;
        let mut bad: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmu::fmi2DeSerializeFMUstate(i.c, bytes.as_ptr(), size, &mut bad), FMI2_ERROR);
    }
    let continued = run(&i, 200, 300, 1e-3);
    assert_eq!(continued, expected, "bit-identical continuation");
}

#[test]
fn reset_returns_to_start_values() {
    let i = Inst::stepping("reset");
    i.static_loads();
    assert_eq!(i.step(0.0, 0.1), FMI2_OK);
    // SAFETY: live instance.
    assert_eq!(unsafe { fmu::fmi2Reset(i.c) }, FMI2_OK);
    assert_eq!(i.setup(), FMI2_OK);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmu::fmi2EnterInitializationMode(i.c), FMI2_OK);
        assert_eq!(fmu::fmi2ExitInitializationMode(i.c), FMI2_OK);
    }
    assert_eq!(i.get("wheelset1.Fz"), 0.0);
    assert_eq!(i.get("wheelset1.x"), 25.0);
}

#[test]
fn the_committed_model_description_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../modelDescription/CRH3Vehicle/modelDescription.xml");
    let committed = std::fs::read_to_string(path).expect("modelDescription/CRH3Vehicle/modelDescription.xml exists");
    let rendered = fmi2_export::model_description::render::<crh3_vehicle::fmu::VehicleFmu>();
    assert!(committed == rendered, "{path} is stale: run `cargo xtask model-descriptions`");
}

#[test]
fn debug_logging_categories_switch_call_logging_on_and_off() {
    let i = Inst::stepping("logging");
    let calls = CString::new("logCalls").unwrap();
    let unknown = CString::new("logEverything").unwrap();
    let logged_calls = |i: &Inst| i.book.entries().iter().filter(|e| e.category == "logCalls").count();
    assert_eq!(i.step(0.0, 1e-3), FMI2_OK);
    assert_eq!(logged_calls(&i), 0, "instantiated with loggingOn = false");
    // SAFETY: one valid category string.
    unsafe {
        assert_eq!(fmu::fmi2SetDebugLogging(i.c, FMI2_TRUE, 1, &calls.as_ptr()), FMI2_OK);
        assert_eq!(i.step(1e-3, 1e-3), FMI2_OK);
        assert!(i.book.entries().iter().any(|e| e.category == "logCalls" && e.message.contains("fmi2DoStep")));
        let n = logged_calls(&i);
        assert_eq!(fmu::fmi2SetDebugLogging(i.c, FMI2_FALSE, 1, &calls.as_ptr()), FMI2_OK);
        assert_eq!(i.step(2e-3, 1e-3), FMI2_OK);
        assert_eq!(logged_calls(&i), n + 1, "only the switching call itself was logged");
        assert_eq!(fmu::fmi2SetDebugLogging(i.c, FMI2_TRUE, 1, &unknown.as_ptr()), FMI2_ERROR);
        assert!(i.last_error().contains("unknown log category \"logEverything\""), "{}", i.last_error());
        // Errors reach the logger even with every category off.
        assert_eq!(fmu::fmi2SetDebugLogging(i.c, FMI2_FALSE, 0, std::ptr::null()), FMI2_OK);
        i.book.clear();
        assert_eq!(i.step(0.0, 1e-3), FMI2_ERROR);
        assert_eq!(i.book.errors().len(), 1);
    }
}
