//! The light track FMU through the export layer's C-API bodies, in-process, with a test vehicle of independent
//! wheelsets (each a mass under a constant load, integrated by the semi-implicit Euler at the macro step, the
//! FMU's mean vertical force its only input — plain Jacobi coupling):
//!
//! - Winkler rails under a static wheel load: the rail's deflection under the wheel within 0.5% of the beam on
//!   elastic foundation's P·β/(2k) (Hetényi 1946), and the wheel's force its load;
//! - rigid rails with a short dip: the peak wheel force within 1% of a separate single-wheel Hertz integration
//!   (the wheel's mass on the Hertz spring over the same dip, fourth-order Runge–Kutta at 1e-6 s);
//! - declared dependencies true, saved states continuing bitwise (also in a fresh instance), bad input named.

use fmi2_export::testing::{Driver, Value, check_feedthrough};
use light_track::fmu::LightTrackFmu;
use light_track::variables::{interface, value_reference};
use track_solver::light::WinklerRail;
use wheel_rail::hertz::{HertzLaw, Tread};

const H: f64 = 1e-4;
const SPEED: f64 = 83.33;
/// Per wheelset: 1200 kg of wheelset under 140 kN (two 70 kN wheel loads).
const MASS: f64 = 1200.0;
const LOAD: f64 = 140e3;

fn vr(name: &str) -> u32 {
    value_reference(name).unwrap_or_else(|| panic!("no variable {name}"))
}

fn real(d: &Driver<LightTrackFmu>, name: &str) -> f64 {
    match d.get(vr(name)).unwrap() {
        Value::Real(x) => x,
        other => panic!("{name} is {other}"),
    }
}

fn set(d: &Driver<LightTrackFmu>, name: &str, v: f64) {
    d.set(vr(name), &Value::Real(v)).unwrap();
}

/// The test vehicle: wheelset 1 rolling from `x0` with its z and vz, the others lifted 5 cm off the rails.
struct Wheelset {
    x: f64,
    z: f64,
    vz: f64,
}

impl Wheelset {
    fn send(&self, d: &Driver<LightTrackFmu>) {
        set(d, "wheelset1.x", self.x);
        set(d, "wheelset1.z", self.z);
        set(d, "wheelset1.vz", self.vz);
    }

    /// One macro step of `h` [s]: the FMU steps with the kinematics sent; the wheelset then moves under its load and
    /// the step's mean force. Returns the step's peak left force.
    fn step(&mut self, d: &Driver<LightTrackFmu>, t: f64, h: f64) -> f64 {
        self.send(d);
        d.step(t, h).unwrap();
        let fz = real(d, "wheelset1.Fz");
        self.vz += h * (fz - LOAD) / MASS;
        self.z += h * self.vz;
        self.x += SPEED * h;
        real(d, "wheelset1.left.Fz_peak")
    }
}

fn rig(rails: i32, amplitude: f64) -> Driver<LightTrackFmu> {
    let d = Driver::<LightTrackFmu>::instantiate("rig").unwrap();
    d.set(vr("rails"), &Value::Integer(rails)).unwrap();
    set(&d, "geometry.amplitude", amplitude);
    set(&d, "geometry.wavelength", 1.0);
    set(&d, "geometry.crest", 30.0);
    set(&d, "contact.contact_angle", 0.0);
    for k in 2..=4 {
        set(&d, &format!("wheelset{k}.z"), 0.05);
    }
    d.initialise(0.0).unwrap();
    d
}

#[test]
fn no_output_depends_directly_on_an_input() {
    let report = check_feedthrough::<LightTrackFmu>(|_| Ok(()), H).unwrap();
    assert!(report.is_exact(), "{report:#?}");
}

#[test]
fn a_static_wheel_load_deflects_the_winkler_rail_by_p_beta_over_2k() {
    let d = rig(1, 0.0);
    let mut w = Wheelset { x: 20.0, z: 0.0, vz: 0.0 };
    let mut t = 0.0;
    // Held in place (vx is the rolling speed the creepages see; x does not move): settle with the rig's damping.
    for _ in 0..3000 {
        w.send(&d);
        d.step(t, H).unwrap();
        let fz = real(&d, "wheelset1.Fz");
        w.vz += H * (fz - LOAD - 2e5 * w.vz) / MASS;
        w.z += H * w.vz;
        t += H;
    }
    // Wheelset 2 (lifted, at its default 2.5 m away) sees the first wheel's load through the rail.
    let behind = (real(&d, "wheelset1.x") - real(&d, "wheelset2.x")).abs();
    let rail = WinklerRail::default();
    let closed = -0.5 * LOAD * rail.beta() / (2.0 * rail.stiffness);
    for side in ["left", "right"] {
        let (z, fz) = (real(&d, &format!("wheelset1.{side}.rail_z")), real(&d, &format!("wheelset1.{side}.Fz")));
        println!("{side}: rail {z:e} m vs Pβ/2k {closed:e} m; force {fz} N");
        assert!((z - closed).abs() < 5e-3 * closed.abs());
        assert!((fz - 0.5 * LOAD).abs() < 5e-3 * 0.5 * LOAD);
        let next = real(&d, &format!("wheelset2.{side}.rail_z"));
        let expected = -fz * rail.influence(behind);
        println!("{side}: wheelset 2 {behind} m away, rail {next:e} m vs closed form {expected:e} m");
        assert!((next - expected).abs() < 5e-3 * expected.abs());
    }
}

/// The reference: one wheel (half the wheelset's mass and load) on the Hertz spring over the cosine dip of depth
/// `depth` and length `length` centred at `crest`, RK4 at 1e-6 s from the static compression; the peak force.
fn single_wheel_peak(depth: f64, length: f64, crest: f64, x0: f64, x1: f64) -> f64 {
    let hertz = HertzLaw::new(Tread::Worn, 0.46).unwrap();
    let (m, p) = (0.5 * MASS, 0.5 * LOAD);
    let rail = |x: f64| {
        let s = x - (crest - 0.5 * length);
        if (0.0..=length).contains(&s) {
            -depth * (0.5 - 0.5 * (2.0 * std::f64::consts::PI * s / length).cos())
        } else {
            0.0
        }
    };
    let accel = |t: f64, z: f64| (hertz.evaluate(rail(x0 + SPEED * t) - z, 0.0).force() - p) / m;
    let dt = 1e-6;
    let (mut z, mut v, mut peak) = (-hertz.compression_at(p), 0.0, 0.0f64);
    let steps = ((x1 - x0) / SPEED / dt) as usize;
    for n in 0..steps {
        let t = n as f64 * dt;
        let (k1z, k1v) = (v, accel(t, z));
        let (k2z, k2v) = (v + 0.5 * dt * k1v, accel(t + 0.5 * dt, z + 0.5 * dt * k1z));
        let (k3z, k3v) = (v + 0.5 * dt * k2v, accel(t + 0.5 * dt, z + 0.5 * dt * k2z));
        let (k4z, k4v) = (v + dt * k3v, accel(t + dt, z + dt * k3z));
        z += dt / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        peak = peak.max(hertz.evaluate(rail(x0 + SPEED * (t + dt)) - z, 0.0).force());
    }
    peak
}

/// The test vehicle's wheelset over a 0.5 mm deep, 1 m long dip on rigid rails at macro step `h`: the peak force.
fn dip_peak(h: f64) -> f64 {
    let d = rig(0, -0.5e-3);
    let hertz = HertzLaw::new(Tread::Worn, 0.46).unwrap();
    let mut w = Wheelset { x: 27.0, z: -hertz.compression_at(0.5 * LOAD), vz: 0.0 };
    let (mut peak, mut n) = (0.0f64, 0u32);
    while w.x < 33.0 {
        peak = peak.max(w.step(&d, f64::from(n) * h, h));
        n += 1;
    }
    peak
}

/// Rigid rails leave the Hertz spring the stiffest part of the loop, so the macro step matters most here: the
/// plain-Jacobi error falls with h (7.5% at 1e-4 s, 1.6% at 2.5e-5 s on the machine of docs/light-track.md) and is
/// within 1% at 1e-5 s.
#[test]
fn the_peak_force_over_a_short_dip_matches_a_single_wheel_hertz_integration() {
    let reference = single_wheel_peak(0.5e-3, 1.0, 30.0, 27.0, 33.0);
    assert!(reference > 1.2 * 0.5 * LOAD, "the dip must load the wheel: {reference} N");
    let errors: Vec<f64> = [1e-4, 2.5e-5, 1e-5]
        .iter()
        .map(|&h| {
            let peak = dip_peak(h);
            let error = (peak - reference).abs() / reference;
            println!("peak wheel force over the dip: macro step {h:e} s {peak:.1} N, single wheel at 1e-6 s {reference:.1} N ({:.3}%)", 100.0 * error);
            error
        })
        .collect();
    assert!(errors[0] > errors[1] && errors[1] > errors[2], "{errors:?}");
    assert!(errors[2] < 0.01, "{errors:?}");
}

fn outputs(d: &Driver<LightTrackFmu>) -> Vec<Value> {
    interface()
        .variables
        .iter()
        .filter(|v| v.causality == fmi2_export::Causality::Output)
        .map(|v| d.get(v.value_reference).unwrap())
        .collect()
}

#[test]
fn saved_states_continue_bitwise_also_in_a_fresh_instance() {
    let d = rig(1, -0.5e-3);
    let mut w = Wheelset { x: 29.0, z: 0.0, vz: 0.0 };
    for n in 0..50 {
        w.step(&d, n as f64 * H, H);
    }
    let saved = d.get_state().unwrap();
    let bytes = d.serialize_state(&saved).unwrap();
    let start = (w.x, w.z, w.vz);
    let run = |d: &Driver<LightTrackFmu>| {
        let mut w = Wheelset { x: start.0, z: start.1, vz: start.2 };
        for n in 50..150 {
            w.step(d, n as f64 * H, H);
        }
        outputs(d)
    };
    let first = run(&d);
    d.set_state(&saved).unwrap();
    assert!(first.iter().zip(&run(&d)).all(|(a, b)| a.same(b)), "rerun from the saved state");
    let fresh = rig(1, -0.5e-3);
    let restored = fresh.deserialize_state(&bytes).unwrap();
    fresh.set_state(&restored).unwrap();
    assert!(first.iter().zip(&run(&fresh)).all(|(a, b)| a.same(b)), "continued in a fresh instance");
    println!("serialised state: {} B", bytes.len());
    assert!(fresh.deserialize_state(&bytes[..bytes.len() / 2]).is_err());
}

#[test]
fn bad_input_is_refused_with_names_and_values() {
    let d = Driver::<LightTrackFmu>::instantiate("bad").unwrap();
    let e = d.set(vr("foundation.stiffness"), &Value::Real(-1.0)).unwrap_err();
    assert!(e.contains("foundation.stiffness") && e.contains("-1"), "{e}");
    let e = d.set(vr("rails"), &Value::Integer(2)).unwrap_err();
    assert!(e.contains("rails = 2"), "{e}");
    d.set(vr("geometry.crest"), &Value::Real(999.5)).unwrap();
    let e = d.initialise(0.0).unwrap_err();
    assert!(e.contains("geometry.crest = 999.5"), "{e}");
    let d = rig(1, 0.0);
    set(&d, "wheelset3.x", -1.0);
    let e = d.step(0.0, H).unwrap_err();
    assert!(e.contains("wheelset 3") && e.contains("outside the rails"), "{e}");
    let d = rig(1, 0.0);
    let e = d.set(vr("wheelset2.vz"), &Value::Real(f64::NAN)).unwrap_err();
    assert!(e.contains("wheelset2.vz = NaN"), "{e}");
}

#[test]
fn the_committed_model_description_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../modelDescription/LightTrack/modelDescription.xml");
    let committed = std::fs::read_to_string(path).expect("modelDescription/LightTrack/modelDescription.xml exists");
    let rendered = fmi2_export::model_description::render::<LightTrackFmu>();
    assert!(committed == rendered, "{path} is stale: run `cargo xtask model-descriptions`");
}

/// `contact.geometry = 1`: the wheels roll on the S1002/UIC60 profiles. A wheelset displaced 3 mm to the left in
/// pure rolling at r0 has the longitudinal creepage −(r_s − r0)/r0 of the profiles' rolling radius r_s at that
/// displacement (from the contact table built from the profile files), and the linearised geometry's −(±λ·y)/r0.
/// (The creepage is kinematic: it does not need the wheelset's roll and height to rest on both rails.)
#[test]
fn real_profiles_give_the_rolling_radius_difference_of_their_contact_table() {
    use wheel_rail::contact_table::{ProfilePair, contact_table};
    use wheel_rail::creepage::Side;
    use wheel_rail::geometry::{ContactGeometry, TabulatedGeometry};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../wheel-rail/data/profiles");
    let table =
        TabulatedGeometry::new(contact_table(&ProfilePair::manchester_benchmark(&dir).unwrap(), 0.015, 1e-4).unwrap())
            .unwrap();
    let y = 0.003;
    for geometry in [0, 1] {
        let d = Driver::<LightTrackFmu>::instantiate("profiles").unwrap();
        d.set(vr("rails"), &Value::Integer(0)).unwrap();
        d.set(vr("contact.geometry"), &Value::Integer(geometry)).unwrap();
        set(&d, "geometry.amplitude", 0.0);
        d.initialise(0.0).unwrap();
        set(&d, "wheelset1.y", y);
        set(&d, "wheelset1.z", -1e-4);
        // Pure rolling on the centred wheelset's rolling radius (the profiles' is 0.4599 m, not the datum's 0.46 m).
        let r0 = if geometry == 1 { table.wheel(Side::Left, 0.0).point.rolling_radius } else { 0.46 };
        set(&d, "wheelset1.omega", SPEED / r0);
        d.step(0.0, H).unwrap();
        for (side, s) in [("left", Side::Left), ("right", Side::Right)] {
            let creep = real(&d, &format!("wheelset1.{side}.creep_x"));
            let expected = if geometry == 1 {
                let r0 = table.wheel(s, 0.0).point.rolling_radius;
                -(table.wheel(s, y).point.rolling_radius - r0) / r0
            } else {
                -(s.sign() * 0.15 * y) / 0.46
            };
            println!("geometry {geometry}, {side}: creepage {creep:e} vs {expected:e}");
            assert!(expected.abs() > 1e-4);
            assert!((creep - expected).abs() < 1e-6 * expected.abs(), "{creep} vs {expected}");
        }
    }
}
