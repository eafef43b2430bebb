//! Modal check: every vibration mode of the vehicle below 20 Hz, from an eigen-analysis of the linearised model, against
//! free-decay runs of the packaged FMU.
//!
//! Reference system: the vehicle on a stiff linear wheel–rail support, the same in both analyses — per wheelset a
//! vertical and a lateral spring of 2 × 1.52e9 N/m (the linearised Hertz stiffness at the static load of 78.48 kN per
//! wheel, railway-data.md §4), roll and yaw springs of 2 × 1.52e9 · b0² (b0 = 0.7465 m), each with 5% of critical
//! damping on the wheelset mass; spin free. In the free-decay runs the test closes this support through the FMU's
//! wrench inputs at every 1e-4 s communication point, from the outputs at that point.
//!
//! Two free decays per mode:
//! - from the mode's own initial state ([`Mode::initial_displacement`], [`Mode::initial_rate`], through the FMU's
//!   `initial.*` parameters), so the mode decays alone — ringing when it is oscillatory, creeping back as two
//!   exponentials when it is overdamped. Identification: least-squares Prony of order 2 on the dominant DOF's signal,
//!   whose two roots z give λ = ln(z)/Δt, complex or real, and so ω_n and ζ. Tolerance: 1% on both.
//! - from a pure 1 mm (or 1 mrad) offset of the mode's dominant DOF alone, which excites every mode that DOF takes
//!   part in. Its signal is compared, sample by sample, with the modal superposition of the eigen-analysis
//!   ([`ModalBasis::free_response`]); tolerance 1% of the offset. An order-2 fit of that signal is reported beside it:
//!   it is what reading such a decay as one mode gives.
//!
//! Set `UPDATE_DOCS=1` to write the tables to docs/modal-check.md.

use crh3_vehicle::dof::{Axis, Body, Dof};
use crh3_vehicle::equilibrium::static_equilibrium;
use crh3_vehicle::linearise::linearise;
use crh3_vehicle::modal::{ModalBasis, Mode, add_ground_support, modes};
use crh3_vehicle::{Vehicle, VehicleParams};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use nalgebra::{Matrix2, Vector2};
use system_tests::{packaged_fmu, root};

const HERTZ: f64 = 1.52e9;
const B0: f64 = 0.7465;
/// Communication step of the free decays [s]; modes of the wheelsets, which the stiff support closed one step late
/// would detune, use [`H_WHEELSET`].
const H: f64 = 1e-4;
/// Communication step for modes dominated by a wheelset DOF [s]: the support's own modes (≈ 190 Hz) then see
/// ω·h ≈ 0.002 instead of 0.1.
const H_WHEELSET: f64 = 2e-6;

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

/// Upper end of the frequency band the check covers [Hz].
const BAND: f64 = 20.0;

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

/// How to sample and how long to run a free decay dominated by eigenvalues `eigenvalues`: (sample interval in
/// communication steps, number of steps) — 40 samples per period, or 0.3/|λ| for the fast root of an overdamped mode;
/// three time constants of the slowest root, at most six periods.
fn sampling(eigenvalues: &[(f64, f64); 2], h: f64) -> (usize, usize) {
    let rates: Vec<f64> = eigenvalues.iter().map(|(re, _)| -re).collect();
    let (fast, slow) = (rates[0].max(rates[1]), rates[0].min(rates[1]));
    let period =
        if eigenvalues[0].1 != 0.0 { 2.0 * std::f64::consts::PI / eigenvalues[0].1.abs() } else { f64::INFINITY };
    let sample_dt = (period / 40.0).min(0.3 / fast);
    let sample_every = (sample_dt / h).round().max(1.0) as usize;
    let duration = (3.0 / slow).min(6.0 * period).max(1.5 * period.min(3.0 / slow));
    (sample_every, (duration / h).round() as usize)
}

/// Free decay through the packaged FMU from initial offsets `q0` and rates `v0` (in the order of `dofs`, added to
/// the static equilibrium): `signal`'s displacement from its equilibrium, every `sample_every` steps for `steps`
/// communication steps of `h`.
fn free_decay(
    import: &Fmi2Import,
    vehicle: &Vehicle,
    dofs: &[Dof],
    q0: &[f64],
    v0: &[f64],
    signal: Dof,
    (sample_every, steps, h): (usize, usize, f64),
) -> Vec<f64> {
    let md = import.model_description();
    let vr = |n: &str| md.model_variable_by_name(n).unwrap_or_else(|_| panic!("no {n}")).value_reference;
    let mut inst = import.instantiate_cs("decay", false, true).unwrap();
    Common::setup_experiment(&mut inst, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    for (k, d) in dofs.iter().enumerate() {
        let name = d.name();
        Common::set_real(
            &mut inst,
            &[vr(&format!("initial.{name}")), vr(&format!("initial.{name}_rate"))],
            &[q0[k], v0[k]],
        )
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
        inst.do_step(n as f64 * h, h, true).unwrap();
    }
    samples
}

/// The shares of at least 5%, as "bogie1.pitch 50%, bogie2.pitch 50%".
fn shares(mode: &Mode) -> String {
    let listed: Vec<String> = mode
        .shares
        .iter()
        .filter(|(_, s)| *s >= 0.05)
        .map(|(d, s)| format!("{} {:.0}%", d.name(), 100.0 * s))
        .collect();
    listed.join(", ")
}

#[test]
fn every_mode_below_20_hz_matches_the_fmu_free_decay() {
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
    let listed: Vec<&Mode> = all.iter().filter(|m| m.frequency < BAND).collect();
    let basis = ModalBasis::new(&lin).expect("eigendecomposition");
    let import: Fmi2Import = fmi::import::from_path(packaged_fmu("CRH3Vehicle")).expect("import");
    let mut eigen_table = String::from(
        "| # | mode | natural frequency [Hz] | damping ratio [1] | eigenvalues [1/s] | DOF shares of modal kinetic energy (≥ 5%) |\n|---|---|---|---|---|---|\n",
    );
    let mut decay_table =
        String::from("| # | mode | free-decay f [Hz] | Δf | free-decay ζ | Δζ |\n|---|---|---|---|---|---|\n");
    let mut offset_table = String::from(
        "| pure offset of | largest deviation from the modal superposition [% of the offset] | order-2 fit of that decay: f [Hz], ζ |\n|---|---|---|\n",
    );
    let mut failures = Vec::new();
    let mut offsets_done: Vec<Dof> = Vec::new();
    let scale = 1e-3;
    for (number, mode) in listed.iter().enumerate() {
        let number = number + 1;
        let (re, im) = (mode.eigenvalues[0], mode.eigenvalues[1]);
        let eigenvalues = if re.1 == 0.0 {
            format!("{:.2}, {:.2} (overdamped)", re.0, im.0)
        } else {
            format!("{:.2} ± {:.2}i", re.0, re.1.abs())
        };
        eigen_table += &format!(
            "| {number} | {} | {:.4} | {:.4} | {eigenvalues} | {} |\n",
            mode.name,
            mode.frequency,
            mode.damping_ratio,
            shares(mode)
        );
        let h = if mode.dominant.body.is_wheelset() { H_WHEELSET } else { H };
        let (every, steps) = sampling(&mode.eigenvalues, h);
        let q0: Vec<f64> = mode.initial_displacement.iter().map(|x| scale * x).collect();
        let v0: Vec<f64> = mode.initial_rate.iter().map(|x| scale * x).collect();
        let samples = free_decay(&import, &vehicle, &lin.dofs, &q0, &v0, mode.dominant, (every, steps, h));
        let (f, z) = prony(&samples, every as f64 * h);
        let (df, dz) = ((f - mode.frequency) / mode.frequency, (z - mode.damping_ratio) / mode.damping_ratio);
        decay_table +=
            &format!("| {number} | {} | {f:.4} | {:+.3}% | {z:.4} | {:+.3}% |\n", mode.name, 100.0 * df, 100.0 * dz);
        if df.abs() > 0.01 || dz.abs() > 0.01 {
            failures.push(format!(
                "mode {number} {}: f {f} vs {}, ζ {z} vs {}",
                mode.name, mode.frequency, mode.damping_ratio
            ));
        }
        // A pure offset of the dominant DOF, once per DOF.
        if offsets_done.contains(&mode.dominant) {
            continue;
        }
        offsets_done.push(mode.dominant);
        let i = lin.dofs.iter().position(|d| *d == mode.dominant).unwrap();
        let mut q0 = vec![0.0; lin.dofs.len()];
        q0[i] = scale;
        let v0 = vec![0.0; lin.dofs.len()];
        let samples = free_decay(&import, &vehicle, &lin.dofs, &q0, &v0, mode.dominant, (every, steps, h));
        let times: Vec<f64> = (0..samples.len()).map(|k| (k * every) as f64 * h).collect();
        let reference = basis.free_response(&q0, &v0, i, &times);
        let worst = samples.iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / scale;
        let (fit_f, fit_z) = prony(&samples, every as f64 * h);
        offset_table +=
            &format!("| {} | {:.3}% | {fit_f:.3} Hz, ζ = {fit_z:.3} |\n", mode.dominant.name(), 100.0 * worst);
        if worst > 0.01 {
            failures.push(format!(
                "pure {} offset: {:.3}% off the modal superposition",
                mode.dominant.name(),
                100.0 * worst
            ));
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
    // The two bogie-pitch modes with and without the yaw dampers (secondary.cx = 0): the dampers, mounted 0.2 m above
    // the bogie's centre of gravity, tie its pitch to its own and the car body's longitudinal motion.
    let pitch_modes = |params: VehicleParams| {
        let v = Vehicle::new(params).unwrap();
        let (eq, _) = static_equilibrium(&v).unwrap();
        let mut l = linearise(&v, &eq);
        for w in Body::WHEELSETS {
            for (d, k, c) in support(w, p.wheelset_mass, p.wheelset_ixx) {
                add_ground_support(&mut l, d, k, c);
            }
        }
        modes(&l)
            .into_iter()
            .filter(|m| m.name.starts_with("bogie pitch"))
            .map(|m| format!("{}: {:.3} Hz, ζ = {:.3}", m.name, m.frequency, m.damping_ratio))
            .collect::<Vec<_>>()
            .join("; ")
    };
    let single_pitch =
        (4.0 * p.primary_kz * (p.axle_distance / 2.0).powi(2) / p.bogie_iyy).sqrt() / (2.0 * std::f64::consts::PI);
    let lever = p.secondary_bottom_height - p.bogie_cg_height;
    let yaw_damper_table = format!(
        "| yaw dampers | bogie-pitch modes |\n|---|---|\n| on (secondary.cx = {:.0} kN·s/m, Table 1) | {} |\n| off (secondary.cx = 0) | {} |\n",
        p.secondary_cx * 1e-3,
        pitch_modes(VehicleParams::default()),
        pitch_modes(VehicleParams { secondary_cx: 0.0, ..Default::default() })
    );
    let report = format!(
        "# Modal check of the CRH3 vehicle FMU\n\nWritten by `UPDATE_DOCS=1 cargo test -p system-tests --test integration modal` \
(tests/integration/modal.rs), default parameters (levelled), vehicle on the stiff linear wheel–rail support described there \
(2 × 1.52e9 N/m vertical and lateral per wheelset, roll and yaw 2 × 1.52e9 · 0.7465² N·m/rad, 5% damping). Every mode \
below {BAND} Hz; tolerance 1%.\n\n\
## Eigen-analysis of the linearised model (faer, first-order form)\n\nNamed by the largest motion summed over bodies of \
one kind, its phase between the two bodies, and the second motion where it holds at least 20% \
(`vehicle-fmu/src/modal.rs`).\n\n{eigen_table}\n\
## Free decay of the packaged FMU from each mode's own shape (1e-4 s communication step, 2e-6 s for modes dominated by a wheelset DOF; support closed through the inputs)\n\n{decay_table}\n\
## Free decay from a pure offset of one DOF\n\n1 mm or 1 mrad on the DOF alone, all else at rest: it excites every mode \
the DOF takes part in, so the signal is compared with the modal superposition of the eigen-analysis; the order-2 fit \
is what reading the decay as a single mode gives.\n\n{offset_table}\n\
## Bogie pitch and the yaw dampers\n\nA bogie frame alone on its eight primary springs and dampers pitches at \
√(4·kz·(a/2)²/Iyy)/2π = {single_pitch:.2} Hz. In the vehicle the yaw dampers (longitudinal, {lever:.2} m above the bogie's centre of \
gravity) tie the pitch of each bogie to its own and the car body's longitudinal motion, and the two bogies' pitch splits \
into an in-phase and an anti-phase mode; a pure offset of one bogie's pitch excites both, and a single-mode fit of \
that decay lands between them (table above).\n\n{yaw_damper_table}\n\
## Car-body inertia as printed in Table 1\n\nEigen-analysis only; the effect on car-body acceleration under track excitation \
needs the coupled run.\n\n{inertia_table}"
    );
    println!("{report}");
    if std::env::var_os("UPDATE_DOCS").is_some() {
        std::fs::write(root().join("docs").join("modal-check.md"), &report).unwrap();
    }
    assert!(failures.is_empty(), "{failures:#?}\n{report}");
}
