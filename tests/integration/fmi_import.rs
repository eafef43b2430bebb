//! The packaged vehicle FMU imported and run through the `fmi` crate (rust-fmi), as any FMI master would.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use system_tests::packaged_fmu;

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|_| panic!("no variable {name}"))
        .value_reference
}

/// Static wheel loads through the real importer: 2 s at 1e-4 s, every body at rest within 1e-6 m/s².
#[test]
fn the_fmi_crate_runs_the_vehicle_fmu_in_static_equilibrium() {
    let import: Fmi2Import = fmi::import::from_path(packaged_fmu("CRH3Vehicle")).expect("import");
    let mut inst = import.instantiate_cs("vehicle", false, true).expect("instantiate (GUID checked)");
    Common::setup_experiment(&mut inst, None, 0.0, Some(2.0)).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    let fz: Vec<u32> = (1..=4).map(|k| vr(&import, &format!("wheelset{k}.Fz"))).collect();
    Common::set_real(&mut inst, &fz, &[156_960.0; 4]).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let names = [
        "carbody.az_centre",
        "carbody.az_front",
        "carbody.az_rear",
        "carbody.ay_centre",
        "bogie1.az",
        "bogie2.az",
        "bogie1.ay",
        "wheelset1.az",
        "wheelset4.az",
        "wheelset2.ay",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| vr(&import, n)).collect();
    let mut a = vec![0.0; vrs.len()];
    let h = 1e-4;
    let mut worst: f64 = 0.0;
    for n in 0..20_000 {
        inst.do_step(n as f64 * h, h, true).unwrap();
        if n % 10 == 9 {
            Common::get_real(&mut inst, &vrs, &mut a).unwrap();
            worst = a.iter().fold(worst, |w, x| w.max(x.abs()));
        }
    }
    assert!(worst < 1e-6, "largest acceleration {worst} m/s²");
    let mut x = [0.0];
    Common::get_real(&mut inst, &[vr(&import, "wheelset1.x")], &mut x).unwrap();
    assert!((x[0] - (25.0 + 2.0 * 83.33)).abs() < 1e-6, "wheelset1.x = {}", x[0]);
    Common::terminate(&mut inst).unwrap();
}

/// Save, serialize, restore through the importer: the continued run is bit-identical.
#[test]
fn state_round_trip_through_the_importer_is_bit_identical() {
    let import: Fmi2Import = fmi::import::from_path(packaged_fmu("CRH3Vehicle")).expect("import");
    let mut inst = import.instantiate_cs("vehicle", false, true).unwrap();
    Common::setup_experiment(&mut inst, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::set_real(&mut inst, &[vr(&import, "initial.carbody.z")], &[0.01]).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let out = [vr(&import, "carbody.z"), vr(&import, "bogie1.pitch"), vr(&import, "wheelset1.z")];
    let input = vr(&import, "wheelset1.Fz");
    let h = 1e-3;
    let run = |inst: &mut fmi::fmi2::instance::InstanceCS, from: usize, to: usize| {
        let mut y = Vec::new();
        for n in from..to {
            let t = n as f64 * h;
            Common::set_real(inst, &[input], &[156_960.0 + 1e4 * (30.0 * t).sin()]).unwrap();
            inst.do_step(t, h, true).unwrap();
            let mut v = [0.0; 3];
            Common::get_real(inst, &out, &mut v).unwrap();
            y.extend(v);
        }
        y
    };
    run(&mut inst, 0, 100);
    let state = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    let reference = run(&mut inst, 100, 300);
    let restored = inst.deserialize_fmu_state(&bytes).unwrap();
    let _: Result<_, _> = inst.set_fmu_state(&restored).into();
    let again = run(&mut inst, 100, 300);
    assert_eq!(reference, again);
}

/// The master's own loop on the packaged FMU: the embedded default case writes a CSV whose header carries units.
#[test]
fn the_master_runs_the_default_case_and_writes_units() {
    let mut config = master::case::SingleCaseConfig::parse(master::case::DEFAULT_CASE, "default".as_ref()).unwrap();
    config.fmu = packaged_fmu("CRH3Vehicle");
    config.stop_time = 0.1;
    config.output = std::env::temp_dir().join(format!("vehicle_static_{}.csv", std::process::id()));
    let case = config.validate().unwrap();
    let mut slave = master::slave::FmiSlave::load(&case.fmu, "case").unwrap();
    let report = master::single::run_single(&mut slave, &case).unwrap();
    assert_eq!(report.rows, 101);
    let text = std::fs::read_to_string(&case.output).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("time [s],wheelset1.x [m]"), "{header}");
    assert!(header.contains("carbody.az_centre [m/s2]"));
    let _ = std::fs::remove_file(&case.output);
}

/// A failing run says where and why, and what it wrote.
#[test]
fn a_failed_run_reports_the_call_time_and_what_was_written() {
    let mut config = master::case::SingleCaseConfig::parse(master::case::DEFAULT_CASE, "default".as_ref()).unwrap();
    config.fmu = packaged_fmu("CRH3Vehicle");
    config.set.insert("geometry.secondary_top_height".into(), 0.5);
    config.output = std::env::temp_dir().join(format!("vehicle_fail_{}.csv", std::process::id()));
    let case = config.validate().unwrap();
    let mut slave = master::slave::FmiSlave::load(&case.fmu, "case").unwrap();
    let e = master::single::run_single(&mut slave, &case).unwrap_err().to_string();
    assert!(e.contains("fmi2ExitInitializationMode") && e.contains("t = 0") && e.contains("wrote 0 rows"), "{e}");
    let _ = std::fs::remove_file(&case.output);
}
