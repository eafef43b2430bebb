//! The master running an SSP system of the packaged FMUs: the CRH3 vehicle over the light track, coupled over the
//! vehicle slot (44 kinematics one way, 24 wrench components back). The system run equals a hand-written Jacobi loop
//! over the same FMUs bit for bit; the archive and the directory give the same CSV; Gauss–Seidel orders the vehicle
//! first and agrees with Jacobi to the coupling error; parameter bindings and overrides arrive; failures are
//! named and keep the rows recorded before them.

use master::algorithm::{gauss_seidel::GaussSeidel, jacobi::Jacobi};
use master::slave::{FmiSlave, Slave};
use master::ssp::SystemStructure;
use master::system::{Controls, RunSettings, System, run};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use system_tests::packaged_fmu;

const KINEMATICS: [&str; 11] = ["x", "vx", "y", "z", "roll", "yaw", "vy", "vz", "vroll", "vyaw", "omega"];
const WRENCH: [&str; 6] = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"];
const H: f64 = 1e-4;

fn names(fields: &[&str]) -> Vec<String> {
    (1..=4).flat_map(|k| fields.iter().map(move |f| format!("wheelset{k}.{f}"))).collect()
}

/// The system structure: the slot's connections, a parameter binding on the track, the default experiment.
fn ssd(extra_track_parameters: &str) -> String {
    let mut connections = String::new();
    for n in names(&KINEMATICS) {
        connections += &format!(
            "      <ssd:Connection startElement=\"vehicle\" startConnector=\"{n}\" endElement=\"track\" endConnector=\"{n}\"/>\n"
        );
    }
    for n in names(&WRENCH) {
        connections += &format!(
            "      <ssd:Connection startElement=\"track\" startConnector=\"{n}\" endElement=\"vehicle\" endConnector=\"{n}\"/>\n"
        );
    }
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="light">
  <ssd:System name="vehicle_on_light_track">
    <ssd:Elements>
      <ssd:Component name="vehicle" source="resources/CRH3Vehicle.fmu"/>
      <ssd:Component name="track" source="resources/LightTrack.fmu">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="track">
                <ssv:Parameters>
                  <ssv:Parameter name="rails"><ssv:Integer value="1"/></ssv:Parameter>
                  {extra_track_parameters}
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.02"/>
</ssd:SystemStructureDescription>
"#
    )
}

/// No progress report, no interruption (the closure is zero-sized: leaking its box allocates nothing).
fn quiet(stop: &AtomicBool) -> Controls<'_> {
    Controls { progress: Box::leak(Box::new(|_, _| {})), stop }
}

/// A package directory `name` with its `resources` folder, inside a temporary directory that is removed when the
/// returned guard drops (keep it for the test's length).
fn scratch(name: &str) -> (tempfile::TempDir, PathBuf) {
    let tmp = tempfile::Builder::new().prefix("system-run-").tempdir().unwrap();
    let dir = tmp.path().join(name);
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    (tmp, dir)
}

fn package(dir: &Path, ssd: &str) {
    std::fs::write(dir.join("SystemStructure.ssd"), ssd).unwrap();
    for fmu in ["CRH3Vehicle", "LightTrack"] {
        std::fs::copy(packaged_fmu(fmu), dir.join(format!("resources/{fmu}.fmu"))).unwrap();
    }
}

fn archive(dir: &Path, ssd: &str) -> PathBuf {
    let path = dir.with_extension("ssp");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("SystemStructure.ssd", options).unwrap();
    zip.write_all(ssd.as_bytes()).unwrap();
    for fmu in ["CRH3Vehicle", "LightTrack"] {
        zip.start_file(format!("resources/{fmu}.fmu"), options).unwrap();
        zip.write_all(&std::fs::read(packaged_fmu(fmu)).unwrap()).unwrap();
    }
    zip.finish().unwrap();
    path
}

fn recorded() -> Vec<String> {
    vec![
        "track.wheelset1.Fz".into(),
        "track.wheelset1.left.Fz".into(),
        "vehicle.wheelset1.z".into(),
        "vehicle.carbody.az_centre".into(),
    ]
}

fn run_system(path: &Path, settings: &RunSettings, gauss_seidel: bool, output: &Path) -> String {
    let s = SystemStructure::read(path).unwrap();
    let scratch = output.with_extension("fmus");
    let mut system = System::load(&s, settings, &scratch).unwrap();
    let stop = settings.stop_time.or(s.default_experiment.stop_time).unwrap();
    if gauss_seidel {
        let mut gs = GaussSeidel::new(&system);
        assert_eq!(gs.order(), [0, 1], "vehicle first: the loop is broken in the file's order");
        run(&mut system, &mut gs, stop, H, output, quiet(&AtomicBool::new(false))).unwrap();
    } else {
        run(&mut system, &mut Jacobi, stop, H, output, quiet(&AtomicBool::new(false))).unwrap();
    }
    std::fs::read_to_string(output).unwrap()
}

/// The same coupling written out by hand: Jacobi, 200 steps, the recorded values printed as the recorder does.
fn hand_jacobi(steps: u64) -> Vec<[f64; 4]> {
    let mut vehicle = FmiSlave::load(&packaged_fmu("CRH3Vehicle"), "vehicle").unwrap();
    let mut track = FmiSlave::load(&packaged_fmu("LightTrack"), "track").unwrap();
    let vr = |s: &FmiSlave, n: &str| s.description().variable(n).unwrap().value_reference;
    let rails = vr(&track, "rails");
    track.set_integers(&[rails], &[1]).unwrap();
    let (k, w) = (names(&KINEMATICS), names(&WRENCH));
    let kin: (Vec<u32>, Vec<u32>) =
        (k.iter().map(|n| vr(&vehicle, n)).collect(), k.iter().map(|n| vr(&track, n)).collect());
    let wr: (Vec<u32>, Vec<u32>) =
        (w.iter().map(|n| vr(&track, n)).collect(), w.iter().map(|n| vr(&vehicle, n)).collect());
    let rec_t = [vr(&track, "wheelset1.Fz"), vr(&track, "wheelset1.left.Fz")];
    let rec_v = [vr(&vehicle, "wheelset1.z"), vr(&vehicle, "carbody.az_centre")];
    for s in [&mut vehicle, &mut track] {
        s.enter_initialization(0.0, Some(0.02)).unwrap();
        s.exit_initialization().unwrap();
    }
    let (mut a, mut b) = (vec![0.0; 44], vec![0.0; 24]);
    let mut rows = Vec::new();
    let row = |vehicle: &mut FmiSlave, track: &mut FmiSlave| {
        let (mut t2, mut v2) = ([0.0; 2], [0.0; 2]);
        track.get_reals(&rec_t, &mut t2).unwrap();
        vehicle.get_reals(&rec_v, &mut v2).unwrap();
        [t2[0], t2[1], v2[0], v2[1]]
    };
    rows.push(row(&mut vehicle, &mut track));
    for n in 0..steps {
        let t = n as f64 * H;
        vehicle.get_reals(&kin.0, &mut a).unwrap();
        track.get_reals(&wr.0, &mut b).unwrap();
        track.set_reals(&kin.1, &a).unwrap();
        vehicle.set_reals(&wr.1, &b).unwrap();
        let next = if n + 1 == steps { 0.02 } else { (n + 1) as f64 * H };
        vehicle.do_step(t, next - t).unwrap();
        track.do_step(t, next - t).unwrap();
        rows.push(row(&mut vehicle, &mut track));
    }
    rows
}

fn parse(csv: &str) -> Vec<Vec<f64>> {
    csv.lines().skip(1).map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect()
}

#[test]
fn the_system_run_is_a_hand_written_jacobi_loop_bit_for_bit_from_a_directory_or_an_archive() {
    let (_tmp, dir) = scratch("jacobi");
    let text = ssd("");
    package(&dir, &text);
    let settings = RunSettings { step_size: H, record: recorded(), ..Default::default() };
    let from_dir = run_system(&dir, &settings, false, &dir.join("dir.csv"));
    let from_zip = run_system(&archive(&dir, &text), &settings, false, &dir.join("zip.csv"));
    assert_eq!(from_dir, from_zip);
    let header = from_dir.lines().next().unwrap();
    assert_eq!(
        header,
        "time [s],track.wheelset1.Fz [N],track.wheelset1.left.Fz [N],vehicle.wheelset1.z [m],vehicle.carbody.az_centre [m/s2]"
    );
    let rows = parse(&from_dir);
    let hand = hand_jacobi(200);
    assert_eq!(rows.len(), 201);
    for (n, (r, h)) in rows.iter().zip(&hand).enumerate() {
        assert_eq!(r[0].to_bits(), (if n == 200 { 0.02 } else { n as f64 * H }).to_bits(), "time of row {n}");
        for i in 0..4 {
            assert_eq!(r[1 + i].to_bits(), h[i].to_bits(), "row {n} column {i}: {} vs {}", r[1 + i], h[i]);
        }
    }
    // The wheelsets start at their nominal height on undeflected rails and drop onto them: the first wheelset's
    // vertical force rises from 0 through its static share (156.96 kN) to a peak below twice it.
    let peak = rows.iter().map(|r| r[1]).fold(0.0, f64::max);
    assert_eq!(rows[0][1], 0.0);
    assert!(peak > 156_960.0 && peak < 2.0 * 156_960.0, "{peak} N");
}

#[test]
fn gauss_seidel_steps_the_vehicle_first_and_agrees_with_jacobi_to_the_coupling_error() {
    let (_tmp, dir) = scratch("gs");
    package(&dir, &ssd(""));
    let settings = RunSettings { step_size: H, record: recorded(), ..Default::default() };
    let jacobi = parse(&run_system(&dir, &settings, false, &dir.join("j.csv")));
    let gs = parse(&run_system(&dir, &settings, true, &dir.join("gs.csv")));
    assert_ne!(jacobi[200][1].to_bits(), gs[200][1].to_bits(), "the two algorithms exchange different values");
    // The drop's peak force: the same instant, within 2% (1.4% on the reference machine).
    let peak =
        |rows: &[Vec<f64>]| rows.iter().map(|r| (r[1], r[0])).fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
    let ((j, tj), (g, tg)) = (peak(&jacobi), peak(&gs));
    assert!((tj - tg).abs() < 5e-4, "peak at {tj} s and {tg} s");
    assert!((j - g).abs() < 0.02 * j, "Jacobi {j} N, Gauss–Seidel {g} N");
}

#[test]
fn parameter_bindings_and_overrides_arrive_and_bad_ones_are_named() {
    let (_tmp, dir) = scratch("params");
    // Rigid rails from the system file, then an override of the heave to zero from the command line.
    package(
        &dir,
        &ssd(r#"<ssv:Parameter name="geometry.amplitude"><ssv:Real value="0.002" unit="m"/></ssv:Parameter>"#),
    );
    let s = SystemStructure::read(&dir).unwrap();
    assert_eq!(s.parameters_of("track").len(), 2);
    let settings = RunSettings {
        step_size: H,
        record: vec!["track.wheelset1.left.rail_z".into()],
        parameters: vec![("track.rails".into(), "0".into())],
        ..Default::default()
    };
    let rows = parse(&run_system(&dir, &settings, false, &dir.join("p.csv")));
    assert_eq!(rows[200][1], 0.0, "rigid rails do not deflect");

    let bad = [
        (vec![("track.rails".into(), "rigid".into())], "the value must be an integer"),
        (vec![("track.no_such".into(), "1".into())], "has no variable \"no_such\""),
        (vec![("train.rails".into(), "1".into())], "no component \"train\""),
        (vec![("track.geometry.amplitude".into(), "5".into())], "geometry.amplitude"),
    ];
    for (parameters, expected) in bad {
        let settings = RunSettings { step_size: H, parameters, ..Default::default() };
        let scratch_dir = dir.join("bad.fmus");
        let e = match System::load(&s, &settings, &scratch_dir) {
            Ok(mut system) => {
                run(&mut system, &mut Jacobi, 0.001, H, &dir.join("bad.csv"), quiet(&AtomicBool::new(false)))
                    .unwrap_err()
                    .to_string()
            }
            Err(e) => e.to_string(),
        };
        assert!(e.contains(expected), "{e}");
    }
}

#[test]
fn a_failing_component_is_named_with_the_time_and_the_rows_before_it_are_kept() {
    let (_tmp, dir) = scratch("fail");
    package(&dir, &ssd(""));
    // A wheelset 1 placed past the end of the light track's rails: the first step fails in the track.
    let s = SystemStructure::read(&dir).unwrap();
    let settings = RunSettings {
        step_size: H,
        record: recorded(),
        parameters: vec![("vehicle.x0".into(), "1e6".into())],
        ..Default::default()
    };
    let output = dir.join("fail.csv");
    let mut system = System::load(&s, &settings, &dir.join("fmus")).unwrap();
    let e = run(&mut system, &mut Jacobi, 0.02, H, &output, quiet(&AtomicBool::new(false))).unwrap_err().to_string();
    assert!(e.contains("fmi2DoStep") && e.contains("track") && e.contains("t = 0 s"), "{e}");
    assert!(e.contains("wrote 1 rows") && e.contains("incomplete"), "{e}");
    let kept = std::fs::read_to_string(&output).unwrap();
    assert_eq!(kept.lines().count(), 2, "the header and the row at t = 0");
    let why = std::fs::read_to_string(output.with_extension("csv.incomplete")).unwrap();
    assert!(why.contains("track: fmi2DoStep failed at t = 0 s"), "{why}");
}

#[test]
fn a_connection_to_a_missing_variable_or_of_the_wrong_direction_is_refused() {
    let (_tmp, dir) = scratch("conn");
    let text = ssd("").replace(
        r#"startConnector="wheelset1.x" endElement="track" endConnector="wheelset1.x""#,
        r#"startConnector="wheelset1.xx" endElement="track" endConnector="wheelset1.x""#,
    );
    package(&dir, &text);
    let s = SystemStructure::read(&dir).unwrap();
    let settings = RunSettings { step_size: H, ..Default::default() };
    let e = System::load(&s, &settings, &dir.join("fmus")).err().unwrap().to_string();
    assert!(e.contains("component vehicle (CRH3Vehicle) has no variable \"wheelset1.xx\""), "{e}");
    let reversed = ssd("").replace(
        r#"startElement="vehicle" startConnector="wheelset1.x" endElement="track""#,
        r#"startElement="track" startConnector="wheelset1.x" endElement="vehicle""#,
    );
    package(&dir, &reversed);
    let s = SystemStructure::read(&dir).unwrap();
    let e = System::load(&s, &settings, &dir.join("fmus")).err().unwrap().to_string();
    assert!(e.contains("not output"), "{e}");
}

#[test]
fn inspect_shows_an_fmus_identity_capabilities_and_variables_with_units() {
    let d = master::description::Description::from_fmu(&packaged_fmu("CRH3Vehicle")).unwrap();
    let text = master::inspect::fmu(&d);
    assert!(text.starts_with("CRH3Vehicle (FMI 2.0, guid {"), "{text}");
    assert!(text.contains("  canGetAndSetFMUstate = true"), "{text}");
    let line = text.lines().find(|l| l.trim_start().starts_with("wheelset1.Fz ")).unwrap();
    let fields: Vec<&str> = line.split_whitespace().collect();
    assert_eq!(fields[..5], ["wheelset1.Fz", "input", "continuous", "Real", "N"], "{line}");
}

#[test]
fn check_resolves_without_running_and_lists_the_inputs_left_at_their_start_values() {
    let (_tmp, dir) = scratch("check");
    let full = ssd("");
    package(&dir, &full);
    let archive = archive(&dir, &full);
    let settings = RunSettings::default();
    for path in [&dir, &archive] {
        let report = master::system::check(&SystemStructure::read(path).unwrap(), &settings).unwrap();
        assert!(report.contains("2 components, 68 connections, 1 parameter values"), "{report}");
        assert!(!report.contains("keep their start values"), "{report}");
    }
    let partial = full.replace(
        r#"      <ssd:Connection startElement="track" startConnector="wheelset3.Fz" endElement="vehicle" endConnector="wheelset3.Fz"/>
"#,
        "",
    );
    assert_ne!(partial, full);
    package(&dir, &partial);
    let report = master::system::check(&SystemStructure::read(&dir).unwrap(), &settings).unwrap();
    assert!(
        report.contains("1 inputs are neither connected nor given a value")
            && report.contains("  vehicle.wheelset3.Fz"),
        "{report}"
    );
    let bad = RunSettings { parameters: vec![("vehicle.levelling".into(), "maybe".into())], ..Default::default() };
    let e = master::system::check(&SystemStructure::read(&dir).unwrap(), &bad).unwrap_err().to_string();
    assert!(e.contains("levelling is Boolean, so the value must be true or false"), "{e}");
}

#[test]
fn an_interrupted_run_stops_after_the_current_step_keeps_its_rows_and_reports_progress() {
    let (_tmp, dir) = scratch("interrupt");
    package(&dir, &ssd(""));
    let s = SystemStructure::read(&dir).unwrap();
    let settings = RunSettings { step_size: H, record: recorded(), ..Default::default() };
    let mut system = System::load(&s, &settings, &dir.join("fmus")).unwrap();
    let stop = AtomicBool::new(false);
    let mut reports = Vec::new();
    let mut progress = |done: u64, all: u64| {
        reports.push((done, all));
        if done == 5 {
            stop.store(true, std::sync::atomic::Ordering::Relaxed);
        }
    };
    let output = dir.join("interrupted.csv");
    let e = run(&mut system, &mut Jacobi, 0.02, H, &output, Controls { progress: &mut progress, stop: &stop })
        .unwrap_err()
        .to_string();
    assert!(e.contains("interrupted at t = 0.0005 s") && e.contains("wrote 6 rows"), "{e}");
    assert_eq!(reports, (1..=5).map(|n| (n, 200)).collect::<Vec<_>>());
    assert_eq!(std::fs::read_to_string(&output).unwrap().lines().count(), 7);
    let why = std::fs::read_to_string(output.with_extension("csv.incomplete")).unwrap();
    assert_eq!(why, "interrupted at t = 0.0005 s\n");
}

#[test]
fn the_run_summary_names_the_time_of_each_component() {
    let (_tmp, dir) = scratch("summary");
    package(&dir, &ssd(""));
    let s = SystemStructure::read(&dir).unwrap();
    let settings = RunSettings { step_size: H, record: recorded(), ..Default::default() };
    let mut system = System::load(&s, &settings, &dir.join("fmus")).unwrap();
    let summary = run(&mut system, &mut Jacobi, 0.01, H, &dir.join("s.csv"), quiet(&AtomicBool::new(false))).unwrap();
    assert_eq!(summary.steps, 100);
    let names: Vec<&str> = summary.per_component.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["vehicle", "track"]);
    assert!(summary.per_component.iter().all(|(_, t)| *t > 0.0 && *t < summary.wall));
    let text = summary.to_string();
    assert!(
        text.starts_with("100 steps, 0.01 s simulated in ")
            && text.contains(", vehicle steps ")
            && text.contains(", track steps "),
        "{text}"
    );
    assert!(summary.initialisation > 0.0 && summary.initialisation < summary.wall);
}

/// The systems `cargo xtask dist` writes for the paper's runs: every name resolves; the only inputs left at their start
/// values are the rail-state coupling's; a few steps of the coarse Model-C system run (the preload in initialisation)
/// with the slab raised over the heave and the wheels carrying the car.
#[test]
fn the_packaged_paper_systems_resolve_and_the_coarse_model_c_system_runs() {
    let systems = packaged_fmu("CRH3Vehicle").parent().unwrap().join("systems");
    for name in ["no_frost", "model_a", "model_b", "model_c"] {
        for mesh in ["coarse", "paper"] {
            let path = systems.join(format!("{name}_{mesh}.ssp"));
            let s = SystemStructure::read(&path).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(s.default_experiment.stop_time, Some(1.4));
            let report = master::system::check(&s, &RunSettings::default()).unwrap();
            assert!(report.contains("2 components, 68 connections, 7 parameter values"), "{report}");
            for line in report.lines().filter(|l| l.starts_with("  ")) {
                let input = line.trim();
                assert!(
                    input.starts_with("track.wheelset") && (input.contains(".force_") || input.ends_with(".contact_x")),
                    "{input} should be connected"
                );
            }
        }
    }
    let s = SystemStructure::read(&systems.join("model_c_coarse.ssp")).unwrap();
    let (_tmp, dir) = scratch("model_c");
    let settings = RunSettings {
        step_size: H,
        record: vec!["track.wheelset1.Fz".into(), "track.positionA.z".into()],
        ..Default::default()
    };
    let mut system = System::load(&s, &settings, &dir.join("fmus")).unwrap();
    let summary = run(&mut system, &mut Jacobi, 0.01, H, &dir.join("c.csv"), quiet(&AtomicBool::new(false))).unwrap();
    assert_eq!(summary.steps, 100);
    let rows = parse(&std::fs::read_to_string(dir.join("c.csv")).unwrap());
    // The wheelsets start on undeflected rails and drop onto them: the force rises through the static share.
    let peak = rows.iter().map(|r| r[1]).fold(0.0, f64::max);
    let position_a = rows[100][2];
    assert!(peak > 156_960.0 && peak < 2.0 * 156_960.0, "wheelset 1 carries its share: peak {peak} N");
    assert!(
        position_a > 1e-3 && position_a < 0.01,
        "the Model-C preload lifts the slab end over the 10 mm heave: {position_a} m"
    );
}

/// Run the packaged coarse Model-C system to `stop` at macro step `h` with `threads` track threads, recording the
/// first wheelset's vertical force; the CSV text.
fn model_c_coarse(stop: f64, h: f64, threads: &str, name: &str) -> String {
    model_c_coarse_with(stop, h, threads, name, "jacobi")
}

/// [`model_c_coarse`] under the algorithm `algorithm` (`jacobi`, `gauss-seidel`, `jacobi+extrapolation`: Jacobi
/// with the vehicle's wrench inputs, the track's means over the last step, extrapolated one step ahead).
fn model_c_coarse_with(stop: f64, h: f64, threads: &str, name: &str, algorithm: &str) -> String {
    let (algorithm, extrapolate) = match algorithm {
        "jacobi+extrapolation" => ("jacobi", vec![("vehicle".to_string(), 1.0)]),
        other => (other, vec![]),
    };
    let systems = packaged_fmu("CRH3Vehicle").parent().unwrap().join("systems");
    let s = SystemStructure::read(&systems.join("model_c_coarse.ssp")).unwrap();
    let (_tmp, dir) = scratch(name);
    let settings = RunSettings {
        step_size: h,
        record: vec!["track.wheelset1.Fz".into(), "track.wheelset1.left.Fz_peak".into(), "track.positionA.z".into()],
        parameters: vec![("track.threads".into(), threads.into())],
        extrapolate,
        ..Default::default()
    };
    let mut system = System::load(&s, &settings, &dir.join("fmus")).unwrap();
    let output = dir.join("run.csv");
    let mut algorithm = master::algorithm::by_name(algorithm, &system, h, 1e-3).unwrap();
    let summary = run(&mut system, algorithm.as_mut(), stop, h, &output, quiet(&AtomicBool::new(false))).unwrap();
    println!("{name}: {summary}");
    std::fs::read_to_string(output).unwrap()
}

#[test]
fn the_coupled_run_is_bit_identical_on_one_and_two_track_threads() {
    let one = model_c_coarse(0.005, H, "1", "threads1");
    let two = model_c_coarse(0.005, H, "2", "threads2");
    assert_eq!(one.lines().count(), 52);
    assert!(one == two, "the CSVs differ");
}

/// The coupling's macro step over the heave (paper timeline, coarse Model-C, 5 m / 10 mm): the largest wheel force
/// of wheelset 1's left wheel (its substep peak) while the car crosses the heave, at 1e-4 s and at 2.5e-5 s. A
/// paper-class check, about four minutes: `cargo test --release -p system-tests --test integration -- --ignored
/// coupling_accuracy --nocapture` (figures in docs/coupled-runs.md).
/// Under Jacobi the vehicle sees the track's wrench one step late; the coupling study's bound for it is 2%
/// (`../shared/reference/coupling-study.md`), measured 1.4% (docs/coupled-runs.md).
#[test]
#[ignore]
fn coupling_accuracy_under_jacobi_the_peak_wheel_force_at_1e_4_s_is_within_2_percent_of_2_5e_5_s() {
    coupling_accuracy("jacobi", 0.02);
}

/// The same under Gauss–Seidel (the vehicle first, then the track on the vehicle's new kinematics), the paper
/// systems' algorithm, within 1%: `cargo test --release -p system-tests --test integration -- --ignored
/// coupling_accuracy --nocapture` runs both.
#[test]
#[ignore]
fn coupling_accuracy_under_gauss_seidel_the_peak_wheel_force_at_1e_4_s_is_within_1_percent_of_2_5e_5_s() {
    coupling_accuracy("gauss-seidel", 0.01);
}

/// Jacobi with the vehicle's inputs extrapolated (`--extrapolate vehicle=1`), within 1%.
#[test]
#[ignore]
fn coupling_accuracy_under_jacobi_with_extrapolated_wrenches_the_peak_wheel_force_at_1e_4_s_is_within_1_percent() {
    coupling_accuracy("jacobi+extrapolation", 0.01);
}

fn coupling_accuracy(algorithm: &str, bound: f64) {
    let peak = |csv: &str| {
        parse(csv)
            .iter()
            .filter(|r| r[0] > 0.35 && r[0] < 0.75)
            .map(|r| (r[2], r[0]))
            .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
    };
    let (coarse, at_coarse) =
        peak(&model_c_coarse_with(0.75, 1e-4, "2", &format!("accuracy_{algorithm}_1e-4"), algorithm));
    let (fine, at_fine) =
        peak(&model_c_coarse_with(0.75, 2.5e-5, "2", &format!("accuracy_{algorithm}_2.5e-5"), algorithm));
    let error = (coarse - fine).abs() / fine;
    println!(
        "{algorithm}: peak left-wheel force of wheelset 1 over the heave: {coarse:.1} N at {at_coarse} s (h = 1e-4 s), \
{fine:.1} N at {at_fine} s (h = 2.5e-5 s), difference {:.3}%",
        100.0 * error
    );
    assert!(error < bound, "{algorithm}: {coarse} N vs {fine} N");
}
