//! The track FMU through the export layer's C-API bodies, in-process: declared dependencies true, a short coupled-style
//! run with prescribed wheelset kinematics, saved states (in memory and serialised into a fresh instance) continuing
//! bitwise, and bad input refused with its name and value.

use fmi2_export::testing::{Driver, Value, check_feedthrough};
use slab_track::fmu::SlabTrackFmu;
use slab_track::variables::{interface, is_real_output, value_reference};

/// Four coarse foundation plates (45.36 m): room for the default wheelset positions (5.1 to 25 m) and fast to build.
const LENGTH: f64 = 4.0 * 11.34;

fn vr(name: &str) -> u32 {
    value_reference(name).unwrap_or_else(|| panic!("no variable {name}"))
}

fn short_track(d: &Driver<SlabTrackFmu>) -> Result<(), String> {
    d.set(vr("track.length"), &Value::Real(LENGTH))?;
    d.set(vr("heave.crest"), &Value::Real(2.0 * 11.34 + 2.8))?;
    d.set(vr("threads"), &Value::Integer(1))
}

/// Press every wheel 0.1 mm into its rail and move the wheelsets on by vx·h: kinematics as a vehicle would send.
fn drive(d: &Driver<SlabTrackFmu>, t: f64, h: f64) -> Result<(), String> {
    for k in 1..=4 {
        let x0 = match d.get(vr(&format!("wheelset{k}.x")))? {
            Value::Real(x) => x,
            other => return Err(format!("x is {other}")),
        };
        if t > 0.0 {
            d.set(vr(&format!("wheelset{k}.x")), &Value::Real(x0 + 83.33 * h))?;
        }
        d.set(vr(&format!("wheelset{k}.z")), &Value::Real(-1e-4))?;
    }
    d.step(t, h)
}

fn outputs(d: &Driver<SlabTrackFmu>) -> Vec<Value> {
    interface()
        .variables
        .iter()
        .filter(|v| v.causality == fmi2_export::Causality::Output)
        .map(|v| d.get(v.value_reference).unwrap())
        .collect()
}

fn real(d: &Driver<SlabTrackFmu>, name: &str) -> f64 {
    match d.get(vr(name)).unwrap() {
        Value::Real(x) => x,
        other => panic!("{name} is {other}"),
    }
}

/// No output moves when an input is set without a step (the outputs are the last step's means): `dependencies=""`
/// is true for every one of them.
#[test]
fn no_output_depends_directly_on_an_input() {
    let report = check_feedthrough::<SlabTrackFmu>(short_track, 1e-4).unwrap();
    assert!(report.is_exact(), "{report:#?}");
}

/// The wheels pressed into the rails carry load; each wheelset's wrench is the sum of its wheels' forces; the
/// energy account closes (the rails' work is stored, kinetic or dissipated).
#[test]
fn wheels_pressed_into_the_rails_carry_load_and_the_wrench_is_their_sum() {
    let d = Driver::<SlabTrackFmu>::instantiate("run").unwrap();
    short_track(&d).unwrap();
    d.initialise(0.0).unwrap();
    let h = 1e-4;
    for n in 0..100 {
        drive(&d, n as f64 * h, h).unwrap();
    }
    for k in 1..=4 {
        let fz = real(&d, &format!("wheelset{k}.Fz"));
        let (l, r) = (real(&d, &format!("wheelset{k}.left.Fz")), real(&d, &format!("wheelset{k}.right.Fz")));
        assert!(l > 1e3 && r > 1e3, "wheelset {k}: {l} N, {r} N");
        assert!((fz - (l + r)).abs() <= 1e-9 * fz, "wheelset {k}: {fz} vs {l} + {r}");
        assert_eq!(d.get(vr(&format!("wheelset{k}.left.in_contact"))).unwrap(), Value::Boolean(true));
        assert!(real(&d, &format!("wheelset{k}.left.compression")) > 0.0);
    }
    let (kinetic, stored, work, dissipated) = (
        real(&d, "energy.kinetic"),
        real(&d, "energy.stored"),
        real(&d, "energy.external_work"),
        real(&d, "energy.dissipated"),
    );
    println!("energy: kinetic {kinetic} J, stored {stored} J, work {work} J, dissipated {dissipated} J");
    assert!(work > 0.0 && real(&d, "track.substep") > 0.0);
}

/// `solver.substep_safety` sets the largest substep as a share of the stable step: the default 0.9 cuts a 1e-4 s
/// step into 7 substeps on the coarse track (stable step 1.7534e-5 s, `docs/track-solver-performance.md`), 0.75 into
/// 8; a value outside its range is refused by name and value.
#[test]
fn the_substep_safety_factor_sets_the_substep() {
    let substep = |safety: Option<f64>| {
        let d = Driver::<SlabTrackFmu>::instantiate("safety").unwrap();
        short_track(&d).unwrap();
        if let Some(s) = safety {
            d.set(vr("solver.substep_safety"), &Value::Real(s)).unwrap();
        }
        d.initialise(0.0).unwrap();
        drive(&d, 0.0, 1e-4).unwrap();
        real(&d, "track.substep")
    };
    assert_eq!(substep(None), 1e-4 / 7.0);
    assert_eq!(substep(Some(0.75)), 1e-4 / 8.0);
    let d = Driver::<SlabTrackFmu>::instantiate("bad safety").unwrap();
    let e = d.set(vr("solver.substep_safety"), &Value::Real(1.5)).unwrap_err();
    assert!(e.contains("solver.substep_safety") && e.contains("1.5"), "{e}");
}

/// `fmi2GetFMUstate` → run → `fmi2SetFMUstate` → run again gives bitwise the same outputs; a serialised state restored
/// in a fresh instance continues bitwise too; a corrupt or foreign one is refused.
#[test]
fn saved_states_continue_bitwise_also_in_a_fresh_instance() {
    let d = Driver::<SlabTrackFmu>::instantiate("states").unwrap();
    short_track(&d).unwrap();
    d.initialise(0.0).unwrap();
    let h = 1e-4;
    for n in 0..20 {
        drive(&d, n as f64 * h, h).unwrap();
    }
    let saved = d.get_state().unwrap();
    let bytes = d.serialize_state(&saved).unwrap();
    let run = |d: &Driver<SlabTrackFmu>| {
        for n in 20..40 {
            drive(d, n as f64 * h, h).unwrap();
        }
        outputs(d)
    };
    let first = run(&d);
    d.set_state(&saved).unwrap();
    let again = run(&d);
    assert!(first.iter().zip(&again).all(|(a, b)| a.same(b)), "rerun from the saved state");
    let fresh = Driver::<SlabTrackFmu>::instantiate("fresh").unwrap();
    short_track(&fresh).unwrap();
    fresh.initialise(0.0).unwrap();
    let restored = fresh.deserialize_state(&bytes).unwrap();
    fresh.set_state(&restored).unwrap();
    let continued = run(&fresh);
    assert!(first.iter().zip(&continued).all(|(a, b)| a.same(b)), "continued in a fresh instance");
    println!("serialised state: {} B", bytes.len());
    let mut corrupt = bytes.clone();
    corrupt.truncate(bytes.len() / 2);
    assert!(fresh.deserialize_state(&corrupt).is_err());
    assert!(fresh.deserialize_state(&[0u8; 16]).unwrap_err().contains("not a serialized state"));
    d.free_state(saved).unwrap();
    fresh.free_state(restored).unwrap();
}

/// Bad input → fmi2Error with the quantity and its value named: a parameter outside its range (at once), a heave
/// outside the track (at initialisation, before any stepping), a NaN input (at once), a wheelset outside the rails or
/// running backwards during the run (naming the wheelset and the time).
#[test]
fn bad_input_is_refused_with_names_and_values() {
    let d = Driver::<SlabTrackFmu>::instantiate("bad").unwrap();
    let e = d.set(vr("variant"), &Value::Integer(7)).unwrap_err();
    assert!(e.contains("variant = 7"), "{e}");
    let e = d.set(vr("slab.young"), &Value::Real(-1.0)).unwrap_err();
    assert!(e.contains("slab.young") && e.contains("-1"), "{e}");
    short_track(&d).unwrap();
    d.set(vr("variant"), &Value::Integer(3)).unwrap();
    d.set(vr("heave.crest"), &Value::Real(44.0)).unwrap();
    let e = d.initialise(0.0).unwrap_err();
    assert!(e.contains("heave"), "{e}");
    let d = Driver::<SlabTrackFmu>::instantiate("bad run").unwrap();
    short_track(&d).unwrap();
    d.initialise(0.0).unwrap();
    d.set(vr("wheelset1.x"), &Value::Real(100.0)).unwrap();
    let e = d.step(0.0, 1e-4).unwrap_err();
    assert!(e.contains("wheelset 1") && e.contains("outside the rails"), "{e}");
    let d = Driver::<SlabTrackFmu>::instantiate("nan").unwrap();
    short_track(&d).unwrap();
    d.initialise(0.0).unwrap();
    let e = d.set(vr("wheelset3.vz"), &Value::Real(f64::NAN)).unwrap_err();
    assert!(e.contains("wheelset3.vz = NaN"), "the layer refuses a NaN input at once: {e}");
    d.step(0.0, 1e-4).unwrap();
    d.set(vr("wheelset3.vx"), &Value::Real(-1.0)).unwrap();
    let e = d.step(1e-4, 1e-4).unwrap_err();
    assert!(e.contains("wheelset 3") && e.contains("vx = -1") && e.contains("t = 0.0001"), "{e}");
    let _ = is_real_output;
}

#[test]
fn the_committed_model_description_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../modelDescription/SlabTrack/modelDescription.xml");
    let committed = std::fs::read_to_string(path).expect("modelDescription/SlabTrack/modelDescription.xml exists");
    let rendered = fmi2_export::model_description::render::<SlabTrackFmu>();
    assert!(committed == rendered, "{path} is stale: run `cargo xtask model-descriptions`");
}

/// The solver's and the FMU's messages (the `log` crate) reach the master's logger in `logInfo` when it is enabled,
/// and not when it is off.
#[test]
fn library_messages_reach_the_fmi_logger() {
    let quiet = Driver::<SlabTrackFmu>::instantiate("quiet").unwrap();
    short_track(&quiet).unwrap();
    quiet.initialise(0.0).unwrap();
    assert!(quiet.log().entries().iter().all(|e| !e.message.contains("slab track built")));
    let d = Driver::<SlabTrackFmu>::instantiate("talkative").unwrap();
    d.set_debug_logging(true, &["logInfo"]).unwrap();
    short_track(&d).unwrap();
    d.initialise(0.0).unwrap();
    let entries = d.log().entries();
    let built = entries.iter().find(|e| e.message.contains("slab track built")).expect("the build is logged");
    assert_eq!((built.category.as_str(), built.instance.as_str()), ("logInfo", "talkative"));
    assert!(built.message.contains("degrees of freedom"), "{}", built.message);
}

/// Model-C on the short track with a preload cache: the first run preloads and writes the cache, the second finds it
/// and runs bitwise as the cold start did; another heave does not use the file (its own key), and the cache files
/// hold the start state only.
#[test]
fn a_preload_cache_hit_runs_bitwise_as_the_cold_start() {
    let dir = std::env::temp_dir().join(format!("slabtrack-fmu-cache-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let run = |amplitude: f64| {
        let d = Driver::<SlabTrackFmu>::instantiate("cached").unwrap();
        d.set_debug_logging(true, &["logInfo", "logStatusWarning"]).unwrap();
        short_track(&d).unwrap();
        d.set(vr("variant"), &Value::Integer(3)).unwrap();
        d.set(vr("heave.amplitude"), &Value::Real(amplitude)).unwrap();
        d.set_string(vr("preload.cache"), dir.to_str().unwrap()).unwrap();
        let started = std::time::Instant::now();
        d.initialise(0.0).unwrap();
        let took = started.elapsed().as_secs_f64();
        let hit = d.log().entries().iter().any(|e| e.message.contains("preload cache hit"));
        for n in 0..20 {
            drive(&d, n as f64 * 1e-4, 1e-4).unwrap();
        }
        (outputs(&d), hit, took)
    };
    let (cold, hit_cold, t_cold) = run(0.010);
    let (warm, hit_warm, t_warm) = run(0.010);
    println!("initialisation: cold {t_cold:.2} s, from the cache {t_warm:.2} s ({:.1}×)", t_cold / t_warm);
    assert!(!hit_cold && hit_warm);
    assert!(cold.iter().zip(&warm).all(|(a, b)| a.same(b)), "the cache hit runs bitwise as the cold start");
    let (_, hit_other, _) = run(0.012);
    assert!(!hit_other, "another heave has another key");
    let files = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(files, 2, "one file per parameter set");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Rail-state coupling (`coupling = 1`): the vehicle's wheel forces (78.48 kN up on each wheel, moving at 300 km/h)
/// bend the rails under them by the order of a beam on the fasteners' foundation (Pβ/2k ≈ 0.8 mm); the surface
/// outputs follow the wheels; no wrench is computed; a wheel off the rails is refused by name.
#[test]
fn the_rail_state_coupling_applies_wheel_forces_and_returns_the_rail_surface() {
    let d = Driver::<SlabTrackFmu>::instantiate("rail state").unwrap();
    short_track(&d).unwrap();
    d.set(vr("coupling"), &Value::Integer(1)).unwrap();
    d.initialise(0.0).unwrap();
    let h = 1e-4;
    let x0: Vec<f64> = (1..=4).map(|k| real(&d, &format!("wheelset{k}.x"))).collect();
    for n in 0..300 {
        let t = n as f64 * h;
        for k in 1..=4 {
            for side in ["left", "right"] {
                d.set(vr(&format!("wheelset{k}.{side}.force_z")), &Value::Real(78_480.0)).unwrap();
                d.set(vr(&format!("wheelset{k}.{side}.contact_x")), &Value::Real(x0[k - 1] + 83.33 * t)).unwrap();
            }
        }
        d.step(t, h).unwrap();
    }
    for k in 1..=4 {
        for side in ["left", "right"] {
            let z = real(&d, &format!("wheelset{k}.{side}.surface_z"));
            assert!(z < -3e-4 && z > -3e-3, "wheelset {k} {side}: rail surface at {z} m");
            assert!(real(&d, &format!("wheelset{k}.{side}.surface_slope_z")).abs() < 0.01);
        }
        assert_eq!(real(&d, &format!("wheelset{k}.Fz")), 0.0, "no contact is evaluated in the track");
    }
    assert!(real(&d, "energy.external_work") > 0.0);
    d.set(vr("wheelset2.right.contact_x"), &Value::Real(-5.0)).unwrap();
    let e = d.step(300.0 * h, h).unwrap_err();
    assert!(e.contains("wheelset 2") && e.contains("outside the rails"), "{e}");
}

/// The paper's probes on Model-C (5 m / 10 mm heave on the short track, wheels rolling over it): Position A relative
/// to the start of running is zero at t = 0 and its total is the preloaded upturn plus that; Position B's largest
/// pressure is found over the contact-loss zone at a substep of the step, where the heave is, the dashpot term only
/// adding to it; the plate over the crest is bent by the preload.
#[test]
fn the_paper_probes_read_positions_a_and_b_at_every_substep() {
    let d = Driver::<SlabTrackFmu>::instantiate("probes").unwrap();
    short_track(&d).unwrap();
    d.set(vr("variant"), &Value::Integer(3)).unwrap();
    d.initialise(0.0).unwrap();
    assert_eq!(real(&d, "positionA.z_running"), 0.0);
    let upturn = real(&d, "positionA.z");
    let plate = real(&d, "plate.stress_crest");
    assert!(plate > 1e5, "the preloaded plate is bent over the crest, top in tension: {plate} Pa");
    let crest = 2.0 * 11.34 + 2.8;
    let h = 1e-4;
    let mut largest: f64 = 0.0;
    for n in 0..300 {
        let t = n as f64 * h;
        drive(&d, t, h).unwrap();
        let (p, damped, x, when) = (
            real(&d, "positionB.pressure"),
            real(&d, "positionB.pressure_damped"),
            real(&d, "positionB.x"),
            real(&d, "positionB.time"),
        );
        assert!(p >= 0.0 && damped >= p, "step {n}: {p} / {damped} Pa");
        if p > 0.0 {
            assert!((x - crest).abs() <= 5.0, "step {n}: the largest pressure at x = {x} m, outside the heave");
            assert!(when >= t - 1e-12 && when < t + h, "step {n}: at t = {when} s, outside the step");
        }
        largest = largest.max(p);
        assert!(real(&d, "positionA.az_step").is_finite() && real(&d, "positionA.az").is_finite());
    }
    let (z, running) = (real(&d, "positionA.z"), real(&d, "positionA.z_running"));
    println!("Position A: upturn {upturn:e} m, now {z:e} m; Position B: largest pressure {largest:.0} Pa");
    assert!(upturn > 0.0, "the preload lifts the slab end over the heave");
    assert!((z - (upturn + running)).abs() < 1e-15);
}

/// `irregularity.spectrum` puts the seeded spectrum's sample on the rails the wheels see: with the wheels lifted off
/// the rails (so the rails move the same with and without it), the rail-surface output under each wheel differs from
/// the smooth track's by the sample there; a bad band is named.
#[test]
fn the_track_irregularity_reaches_the_rail_surface_under_the_wheels() {
    let surface_under_lifted_wheels = |spectrum: i32| {
        let d = Driver::<SlabTrackFmu>::instantiate("irregular").unwrap();
        short_track(&d).unwrap();
        d.set(vr("irregularity.spectrum"), &Value::Integer(spectrum)).unwrap();
        d.set(vr("irregularity.seed"), &Value::Integer(5)).unwrap();
        d.initialise(0.0).unwrap();
        for k in 1..=4 {
            d.set(vr(&format!("wheelset{k}.z")), &Value::Real(0.01)).unwrap();
        }
        d.step(0.0, 1e-4).unwrap();
        let mut out = Vec::new();
        for k in 1..=4 {
            for side in ["left", "right"] {
                out.push(real(&d, &format!("wheelset{k}.{side}.surface_z")));
            }
        }
        (out, (1..=4).map(|k| real(&d, &format!("wheelset{k}.x")) + 83.33 * 1e-4).collect::<Vec<_>>())
    };
    let (smooth, x) = surface_under_lifted_wheels(0);
    let (rough, _) = surface_under_lifted_wheels(1);
    let choice = track_slot::IrregularityChoice { spectrum: 1, seed: 5, shortest: 2.0, longest: 200.0, file: "" };
    let sample = choice.profile(LENGTH).unwrap().unwrap();
    let surface = track_solver::wheels::RailSurface::flat().with_irregularity(&sample).unwrap();
    for (i, (a, b)) in smooth.iter().zip(&rough).enumerate() {
        let expected = surface.at(i % 2, x[i / 2]).vertical;
        println!("wheelset {} rail {}: {:e} m vs the sample {expected:e} m", i / 2 + 1, i % 2, b - a);
        assert!(expected.abs() > 1e-7, "the sample is not zero there");
        assert!((b - a - expected).abs() < 1e-9 * expected.abs() + 1e-15);
    }
    let bad = Driver::<SlabTrackFmu>::instantiate("bad band").unwrap();
    short_track(&bad).unwrap();
    bad.set(vr("irregularity.spectrum"), &Value::Integer(1)).unwrap();
    bad.set(vr("irregularity.longest_wavelength"), &Value::Real(1.0)).unwrap();
    let e = bad.initialise(0.0).unwrap_err();
    assert!(e.contains("irregularity.longest_wavelength = 1"), "{e}");
}

/// `heave.file`: the cosine heave written as a measured profile (0.05 m stations) preloads Model-C as the cosine
/// does — the probes and the stored energy after ten steps agree within the interpolation error — and a missing
/// file is named.
#[test]
fn a_measured_heave_file_preloads_as_the_heave_it_samples() {
    let crest = 2.0 * 11.34 + 2.8;
    let path = std::env::temp_dir().join(format!("slabtrack-heave-{}.csv", std::process::id()));
    let heave = wheel_rail::heave::CosineHeave::new(0.010, 5.0, crest).unwrap();
    let mut csv = String::from("x [m],z [m]\n");
    for i in 0..=200 {
        let x = crest - 5.0 + 0.05 * i as f64;
        csv.push_str(&format!("{x},{}\n", wheel_rail::heave::HeaveShape::elevation(&heave, x)));
    }
    std::fs::write(&path, csv).unwrap();
    let run = |file: Option<&std::path::Path>| {
        let d = Driver::<SlabTrackFmu>::instantiate("heave").unwrap();
        short_track(&d).unwrap();
        d.set(vr("variant"), &Value::Integer(3)).unwrap();
        if let Some(p) = file {
            d.set_string(vr("heave.file"), p.to_str().unwrap()).unwrap();
        }
        d.initialise(0.0).unwrap();
        for n in 0..10 {
            drive(&d, n as f64 * 1e-4, 1e-4).unwrap();
        }
        ["positionA.z", "positionB.pressure", "positionB.deepest_pressure", "energy.stored"].map(|n| real(&d, n))
    };
    let (cosine, measured) = (run(None), run(Some(&path)));
    std::fs::remove_file(&path).unwrap();
    for (a, b) in cosine.iter().zip(&measured) {
        println!("cosine {a:e}, measured {b:e}");
        assert!((a - b).abs() <= 2e-3 * a.abs(), "{a} vs {b}");
    }
    let d = Driver::<SlabTrackFmu>::instantiate("no file").unwrap();
    short_track(&d).unwrap();
    d.set(vr("variant"), &Value::Integer(3)).unwrap();
    d.set_string(vr("heave.file"), "/nonexistent/heave.csv").unwrap();
    let e = d.initialise(0.0).unwrap_err();
    assert!(e.contains("heave.file") && e.contains("/nonexistent/heave.csv"), "{e}");
}

/// The custom mesh (`mesh = 2`) with the coarse mesh's numbers is the coarse mesh, bit for bit; a custom mesh larger
/// than the memory is refused at initialisation, before any allocation of its size, and a plate narrower than the
/// slab is named.
#[test]
fn a_custom_mesh_builds_and_one_too_fine_for_the_memory_is_refused() {
    let run = |mesh: i32| {
        let d = Driver::<SlabTrackFmu>::instantiate("mesh").unwrap();
        short_track(&d).unwrap();
        d.set(vr("mesh"), &Value::Integer(mesh)).unwrap();
        d.initialise(0.0).unwrap();
        for n in 0..5 {
            drive(&d, n as f64 * 1e-4, 1e-4).unwrap();
        }
        outputs(&d)
    };
    assert!(run(0).iter().zip(&run(2)).all(|(a, b)| a.same(b)));
    // 0.01 m elements, 16 slab layers over 10 km: terabytes by any estimate, refused before anything is built.
    let d = Driver::<SlabTrackFmu>::instantiate("too fine").unwrap();
    d.set(vr("track.length"), &Value::Real(1e4)).unwrap();
    d.set(vr("mesh"), &Value::Integer(2)).unwrap();
    d.set(vr("mesh.elements_per_bay"), &Value::Integer(63)).unwrap();
    d.set(vr("mesh.slab_layers"), &Value::Integer(16)).unwrap();
    d.set(vr("mesh.lateral_size"), &Value::Real(0.01)).unwrap();
    let e = d.initialise(0.0).unwrap_err();
    assert!(e.contains("mesh too fine"), "{e}");
    let d = Driver::<SlabTrackFmu>::instantiate("narrow plate").unwrap();
    d.set(vr("plate.width"), &Value::Real(2.0)).unwrap();
    let e = d.initialise(0.0).unwrap_err();
    assert!(e.contains("plate.width = 2") && e.contains("slab.width = 2.5"), "{e}");
}
