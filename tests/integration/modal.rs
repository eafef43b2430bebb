//! Modal check: natural frequencies and damping ratios of car-body bounce, pitch and roll and of bogie bounce and pitch,
//! identified from free-decay runs of the packaged FMU, against an eigen-analysis of the linearised model.
//!
//! Reference system: the vehicle on a stiff linear wheel–rail support, the same in both analyses — per wheelset a
//! vertical and a lateral spring of 2 × 1.52e9 N/m (the linearised Hertz stiffness at the static load of 78.48 kN per
//! wheel, railway-data.md §4), roll and yaw springs of 2 × 1.52e9 · b0² (b0 = 0.7465 m), each with 5% of critical
//! damping on the wheelset mass; spin free. In the free-decay runs the test closes this support through the FMU's
//! wrench inputs at every 1e-4 s communication point, from the outputs at that point.
//!
//! Free decay: initial offsets and rates (the FMU's `initial.*` parameters) from the mode's own initial state
//! ([`Mode::initial_displacement`], [`Mode::initial_rate`]), so one mode decays alone — ringing when it is
//! oscillatory, creeping back as two exponentials when it is overdamped (the bogie modes with Table 1's primary
//! dampers). Identification: least-squares Prony of order 2 on the dominant DOF's signal, whose two roots z give
//! λ = ln(z)/Δt, complex or real, and so ω_n and ζ. Tolerance: 1% on frequency and on damping ratio. Set
//! `UPDATE_DOCS=1` to write the tables to docs/modal-check.md.

use crh3_vehicle::dof::{Axis, Body, Dof};
use crh3_vehicle::equilibrium::static_equilibrium;
use crh3_vehicle::linearise::linearise;
use crh3_vehicle::modal::{Mode, add_ground_support, modes};
use crh3_vehicle::{Vehicle, VehicleParams};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use nalgebra::{Matrix2, Vector2};
use system_tests::{packaged_fmu, root};

const HERTZ: f64 = 1.52e9;
const B0: f64 = 0.7465;
const H: f64 = 1e-4;

/// (DOF, stiffness, damping) of the support on one wheelset.
fn support(w: Body, mass: f64, inertia: f64) -> Vec<(Dof, f64, f64)> {
    let kt = 2.0 * HERTZ;
    let kr = 2.0 * HERTZ * B0 * B0;
    let c = |k: f64, m: f64| 2.0 * 0.05 * (k * m).sqrt();
    vec![
        (Dof { body: w, axis: Axis::Y }, kt, c(kt, mass)),
        (Dof { body: w, axis: Axis::Z }, kt, c(kt, mass)),
        (Dof { body: w, axis: Axis::Roll }, kr, c(kr, inertia)),
        (Dof { body: w, axis: Axis::Yaw }, kr, c(kr, inertia)),
    ]
}

struct Target {
    label: &'static str,
    bodies: &'static [Body],
    axis: Axis,
}

const TARGETS: [Target; 5] = [
    Target { label: "car-body bounce", bodies: &[Body::CarBody], axis: Axis::Z },
    Target { label: "car-body pitch", bodies: &[Body::CarBody], axis: Axis::Pitch },
    Target { label: "car-body roll", bodies: &[Body::CarBody], axis: Axis::Roll },
    Target { label: "bogie bounce", bodies: &[Body::Bogie1, Body::Bogie2], axis: Axis::Z },
    Target { label: "bogie pitch", bodies: &[Body::Bogie1, Body::Bogie2], axis: Axis::Pitch },
];

/// Least-squares Prony of order 2: x[n+2] = a1·x[n+1] + a2·x[n]; returns (f_n [Hz], ζ).
fn prony(x: &[f64], dt: f64) -> (f64, f64) {
    let (mut m, mut r) = (Matrix2::zeros(), Vector2::zeros());
    for n in 0..x.len() - 2 {
        let row = Vector2::new(x[n + 1], x[n]);
        m += row * row.transpose();
        r += row * x[n + 2];
    }
    let a = m.lu().solve(&r).expect("regular Prony system");
    // Roots of z² − a1·z − a2 = 0; s² + 2ζω_n·s + ω_n² has roots λ = ln(z)/Δt.
    let discriminant = a[0] * a[0] + 4.0 * a[1];
    let (sum, product) = if discriminant < 0.0 {
        // Complex pair: |z|² = −a2, Re z = a1/2.
        let modulus = (-a[1]).sqrt();
        let angle = (a[0] / (2.0 * modulus)).clamp(-1.0, 1.0).acos();
        let (re, im) = (modulus.ln() / dt, angle / dt);
        (2.0 * re, re * re + im * im)
    } else {
        let (z1, z2) = (0.5 * (a[0] + discriminant.sqrt()), 0.5 * (a[0] - discriminant.sqrt()));
        assert!(z1 > 0.0 && z2 > 0.0, "Prony roots {z1}, {z2} are not decaying exponentials");
        let (l1, l2) = (z1.ln() / dt, z2.ln() / dt);
        (l1 + l2, l1 * l2)
    };
    let wn = product.sqrt();
    (wn / (2.0 * std::f64::consts::PI), -sum / (2.0 * wn))
}

/// Free decay of `mode` through the packaged FMU; returns the identified (frequency, damping ratio) from `signal`.
fn free_decay(import: &Fmi2Import, vehicle: &Vehicle, mode: &Mode, dofs: &[Dof], signal: Dof) -> (f64, f64) {
    let md = import.model_description();
    let vr = |n: &str| md.model_variable_by_name(n).unwrap_or_else(|_| panic!("no {n}")).value_reference;
    let mut inst = import.instantiate_cs("decay", false, true).unwrap();
    Common::setup_experiment(&mut inst, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    // Scale: 1 mm (or 1 mrad) on the dominant DOF.
    let scale = 1e-3;
    for (k, d) in dofs.iter().enumerate() {
        let (q0, v0) = (scale * mode.initial_displacement[k], scale * mode.initial_rate[k]);
        let name = d.name();
        Common::set_real(&mut inst, &[vr(&format!("initial.{name}")), vr(&format!("initial.{name}_rate"))], &[q0, v0])
            .unwrap();
    }
    Common::exit_initialization_mode(&mut inst).unwrap();
    // Support through the inputs.
    let p = &vehicle.params;
    let load = p.static_wheelset_load();
    let mut loop_vrs = Vec::new();
    let mut springs = Vec::new();
    for w in Body::WHEELSETS {
        let n = w.name();
        for (d, k, c) in support(w, p.wheelset_mass, p.wheelset_ixx) {
            let s = d.axis.name_on(w);
            let input = match d.axis {
                Axis::Y => "Fy",
                Axis::Z => "Fz",
                Axis::Roll => "Mx",
                _ => "Mz",
            };
            loop_vrs.push((vr(&format!("{n}.{s}")), vr(&format!("{n}.v{s}")), vr(&format!("{n}.{input}"))));
            springs.push((k, c, if d.axis == Axis::Z { load } else { 0.0 }));
        }
    }
    let outs: Vec<u32> = loop_vrs.iter().flat_map(|(q, v, _)| [*q, *v]).collect();
    let ins: Vec<u32> = loop_vrs.iter().map(|l| l.2).collect();
    let signal_vr = vr(&signal.name());
    let (equilibrium, _) = static_equilibrium(vehicle).unwrap();
    let offset = equilibrium[signal.body.index()][signal.axis as usize];
    // Sampling: 40 samples per period, or 0.3/|λ| for the fast root of an overdamped mode; duration: three time
    // constants of the slowest root, at most six periods.
    let rates: Vec<f64> = mode.eigenvalues.iter().map(|(re, _)| -re).collect();
    let (fast, slow) = (rates[0].max(rates[1]), rates[0].min(rates[1]));
    let period = if mode.eigenvalues[0].1 != 0.0 {
        2.0 * std::f64::consts::PI / mode.eigenvalues[0].1.abs()
    } else {
        f64::INFINITY
    };
    let sample_dt = (period / 40.0).min(0.3 / fast);
    let sample_every = (sample_dt / H).round().max(1.0) as usize;
    let duration = (3.0 / slow).min(6.0 * period).max(1.5 * period.min(3.0 / slow));
    let steps = (duration / H).round() as usize;
    let (mut y, mut u) = (vec![0.0; outs.len()], vec![0.0; ins.len()]);
    let mut samples = Vec::new();
    let mut s = [0.0];
    for n in 0..steps {
        Common::get_real(&mut inst, &outs, &mut y).unwrap();
        for (i, (k, c, f0)) in springs.iter().enumerate() {
            u[i] = f0 - k * y[2 * i] - c * y[2 * i + 1];
        }
        Common::set_real(&mut inst, &ins, &u).unwrap();
        if n % sample_every == 0 {
            Common::get_real(&mut inst, &[signal_vr], &mut s).unwrap();
            samples.push(s[0] - offset);
        }
        inst.do_step(n as f64 * H, H, true).unwrap();
    }
    prony(&samples, sample_every as f64 * H)
}

#[test]
fn free_decay_of_the_fmu_matches_the_eigen_analysis_within_one_percent() {
    let vehicle = Vehicle::new(VehicleParams::default()).unwrap();
    let (equilibrium, _) = static_equilibrium(&vehicle).unwrap();
    let mut lin = linearise(&vehicle, &equilibrium);
    let p = &vehicle.params;
    for w in Body::WHEELSETS {
        for (d, k, c) in support(w, p.wheelset_mass, p.wheelset_ixx) {
            add_ground_support(&mut lin, d, k, c);
        }
    }
    let all = modes(&lin);
    let import: Fmi2Import = fmi::import::from_path(packaged_fmu("CRH3Vehicle")).expect("import");
    let mut eigen_table = String::from(
        "| mode | natural frequency [Hz] | damping ratio [1] | dominant DOF (share of kinetic energy) | eigenvalues, real parts [1/s] |\n|---|---|---|---|---|\n",
    );
    let mut decay_table = String::from(
        "| mode | eigen f [Hz] | free-decay f [Hz] | Δf | eigen ζ | free-decay ζ | Δζ |\n|---|---|---|---|---|---|---|\n",
    );
    let mut failures = Vec::new();
    for t in &TARGETS {
        let mode = all
            .iter()
            .find(|m| t.bodies.contains(&m.dominant.body) && m.dominant.axis == t.axis)
            .unwrap_or_else(|| panic!("no {} mode among {} modes", t.label, all.len()));
        let kind = if mode.eigenvalues[0].1 == 0.0 { "overdamped: two real eigenvalues" } else { "complex pair" };
        eigen_table += &format!(
            "| {} | {:.4} | {:.4} | {} ({:.0}%) | {kind} {:.4e}, {:.4e} |\n",
            t.label,
            mode.frequency,
            mode.damping_ratio,
            mode.dominant.name(),
            100.0 * mode.dominance,
            mode.eigenvalues[0].0,
            mode.eigenvalues[1].0
        );
        let (f, z) = free_decay(&import, &vehicle, mode, &lin.dofs, mode.dominant);
        let (df, dz) = ((f - mode.frequency) / mode.frequency, (z - mode.damping_ratio) / mode.damping_ratio);
        decay_table += &format!(
            "| {} | {:.4} | {:.4} | {:+.3}% | {:.4} | {:.4} | {:+.3}% |\n",
            t.label,
            mode.frequency,
            f,
            100.0 * df,
            mode.damping_ratio,
            z,
            100.0 * dz
        );
        if df.abs() > 0.01 || dz.abs() > 0.01 {
            failures.push(format!("{}: f {f} vs {}, ζ {z} vs {}", t.label, mode.frequency, mode.damping_ratio));
        }
    }
    // Table 1 prints the car-body pitch and yaw inertia as 2.70e5 kg·m²; railway-data.md §2 asks what that reading does.
    let printed = VehicleParams { carbody_iyy: 2.70e5, carbody_izz: 2.70e5, ..Default::default() };
    let printed_vehicle = Vehicle::new(printed).unwrap();
    let (printed_eq, _) = static_equilibrium(&printed_vehicle).unwrap();
    let mut printed_lin = linearise(&printed_vehicle, &printed_eq);
    for w in Body::WHEELSETS {
        for (d, k, c) in support(w, p.wheelset_mass, p.wheelset_ixx) {
            add_ground_support(&mut printed_lin, d, k, c);
        }
    }
    let printed_modes = modes(&printed_lin);
    let mut inertia_table =
        String::from("| mode | Iyy = Izz = 2.70e6 kg·m² (default) | 2.70e5 kg·m² (as printed) |\n|---|---|---|\n");
    for axis in [Axis::Pitch, Axis::Yaw] {
        let find = |m: &[Mode]| {
            m.iter().find(|m| m.dominant == Dof { body: Body::CarBody, axis }).map(|m| (m.frequency, m.damping_ratio))
        };
        if let (Some(a), Some(b)) = (find(&all), find(&printed_modes)) {
            inertia_table += &format!(
                "| car-body {} | {:.3} Hz, ζ = {:.3} | {:.3} Hz, ζ = {:.3} |\n",
                axis.name_on(Body::CarBody),
                a.0,
                a.1,
                b.0,
                b.1
            );
        }
    }
    let report = format!(
        "# Modal check of the CRH3 vehicle FMU\n\nWritten by `UPDATE_DOCS=1 cargo test -p system-tests --test integration modal` \
(tests/integration/modal.rs), default parameters, vehicle on the stiff linear wheel–rail support described there \
(2 × 1.52e9 N/m vertical and lateral per wheelset, roll and yaw 2 × 1.52e9 · 0.7465² N·m/rad, 5% damping). Tolerance 1%.\n\n\
## Eigen-analysis of the linearised model (faer, first-order form)\n\n{eigen_table}\n\
## Free decay of the packaged FMU (1e-4 s communication step, support closed through the inputs)\n\n{decay_table}\n\
## Car-body inertia as printed in Table 1\n\nEigen-analysis only; the effect on car-body acceleration under track excitation \
needs the coupled run.\n\n{inertia_table}"
    );
    println!("{report}");
    if std::env::var_os("UPDATE_DOCS").is_some() {
        std::fs::write(root().join("docs").join("modal-check.md"), &report).unwrap();
    }
    assert!(failures.is_empty(), "{failures:#?}\n{report}");
}
