//! The trivial integrator FMU (`dist/Integrator.fmu`, y' = k·u) in systems whose answers are known in closed form:
//! fed back onto itself, y' = k·y, Jacobi gives explicit Euler, y_n = y0·(1 + k·h)^n; two in a ring, x' = −y and
//! y' = x, Jacobi gives explicit Euler, whose amplitude grows as x_n² + y_n² = (1 + h²)^n·(x0² + y0²), and
//! Gauss–Seidel (the first integrator steps on the second's old output, the second on the first's new one) gives
//! symplectic Euler, which keeps x² + y² − h·x·y exactly. These are the systems the master's overhead is measured
//! on (`scripts/bench_master_overhead.py`).

use master::algorithm::{Algorithm, gauss_seidel::GaussSeidel, jacobi::Jacobi};
use master::ssp::SystemStructure;
use master::system::{Controls, RunSettings, System, run};
use std::path::Path;
use std::sync::atomic::AtomicBool;
use system_tests::packaged_fmu;

const H: f64 = 1e-3;

/// A directory system of integrators `names`, connections (from, to) of `y` to `u`, stop time `stop`, in a
/// temporary directory that is removed when it drops.
fn system(tag: &str, names: &[&str], links: &[(&str, &str)], stop: f64) -> tempfile::TempDir {
    let tmp = tempfile::Builder::new().prefix(&format!("integrator-ring-{tag}-")).tempdir().unwrap();
    let dir = tmp.path();
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    std::fs::copy(packaged_fmu("Integrator"), dir.join("resources/Integrator.fmu")).unwrap();
    let components: String = names
        .iter()
        .map(|n| format!("      <ssd:Component name=\"{n}\" source=\"resources/Integrator.fmu\"/>\n"))
        .collect();
    let connections: String = links
        .iter()
        .map(|(a, b)| {
            format!(
                "      <ssd:Connection startElement=\"{a}\" startConnector=\"y\" endElement=\"{b}\" endConnector=\"u\"/>\n"
            )
        })
        .collect();
    let ssd = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="{tag}">
  <ssd:System name="integrators">
    <ssd:Elements>
{components}    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{stop}"/>
</ssd:SystemStructureDescription>
"#
    );
    std::fs::write(dir.join("SystemStructure.ssd"), ssd).unwrap();
    tmp
}

/// Run the system under `algorithm` with parameter overrides; the recorded rows (time first).
fn rows(dir: &Path, parameters: &[(&str, &str)], algorithm: &str) -> Vec<Vec<f64>> {
    let s = SystemStructure::read(dir).unwrap();
    let settings = RunSettings {
        step_size: H,
        parameters: parameters.iter().map(|(n, v)| (n.to_string(), v.to_string())).collect(),
        ..Default::default()
    };
    let mut system = System::load(&s, &settings, &dir.join("fmus")).unwrap();
    let mut algorithm: Box<dyn Algorithm> =
        if algorithm == "jacobi" { Box::new(Jacobi) } else { Box::new(GaussSeidel::new(&system)) };
    let output = dir.join("run.csv");
    let stop = AtomicBool::new(false);
    let controls = Controls { progress: &mut |_, _| {}, stop: &stop };
    run(&mut system, algorithm.as_mut(), s.default_experiment.stop_time.unwrap(), H, &output, controls).unwrap();
    let text = std::fs::read_to_string(&output).unwrap();
    text.lines().skip(1).map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect()
}

#[test]
fn an_integrator_fed_back_onto_itself_is_explicit_euler_of_exponential_decay() {
    let tmp = system("self", &["a"], &[("a", "a")], 0.5);
    let dir = tmp.path();
    let k = -2.0;
    let rows = rows(dir, &[("a.gain", "-2"), ("a.y0", "1")], "jacobi");
    assert_eq!(rows.len(), 501, "the initial row and 500 steps");
    let mut y = 1.0f64;
    for (n, row) in rows.iter().enumerate() {
        assert_eq!(row[0], n as f64 * H, "t_n = n·h");
        assert_eq!(row[1].to_bits(), y.to_bits(), "step {n}: the FMU's own recurrence, bit for bit");
        let closed = (1.0 + k * H).powi(n as i32);
        assert!((row[1] - closed).abs() <= 1e-12 * closed, "step {n}: {} against (1 + k·h)^n = {closed}", row[1]);
        // The master hands each step the difference of its two communication points, t_{n+1} − t_n (the last one
        // ending at the stop time), which differs from h in the last bits.
        let next = if n + 1 == 500 { 0.5 } else { (n + 1) as f64 * H };
        y += k * y * (next - n as f64 * H);
    }
}

#[test]
fn two_integrators_in_a_ring_are_explicit_euler_under_jacobi_and_symplectic_euler_under_gauss_seidel() {
    let tmp = system("ring", &["a", "b"], &[("b", "a"), ("a", "b")], 2.0);
    let dir = tmp.path();
    let parameters = [("a.gain", "-1"), ("a.y0", "1"), ("b.gain", "1"), ("b.y0", "0")];
    let jacobi = rows(dir, &parameters, "jacobi");
    let gauss_seidel = rows(dir, &parameters, "gauss-seidel");
    assert_eq!(jacobi.len(), 2001);
    for (n, (j, g)) in jacobi.iter().zip(&gauss_seidel).enumerate() {
        let (x, y) = (j[1], j[2]);
        let growth = (1.0 + H * H).powi(n as i32);
        assert!(
            ((x * x + y * y) - growth).abs() <= 1e-12,
            "Jacobi, step {n}: x² + y² = {} against {growth}",
            x * x + y * y
        );
        let (x, y) = (g[1], g[2]);
        let kept = x * x + y * y - H * x * y;
        assert!((kept - 1.0).abs() <= 1e-12, "Gauss–Seidel, step {n}: x² + y² − h·x·y = {kept}");
    }
    // After a quarter period and more the two have parted: x² + y² grew by (1 + h²)^2000 ≈ 1.002 under Jacobi only.
    let last = |r: &[Vec<f64>]| r[2000][1].powi(2) + r[2000][2].powi(2);
    assert!(
        last(&jacobi) > 1.0019 && (last(&gauss_seidel) - 1.0).abs() < 1.1e-3,
        "{} {}",
        last(&jacobi),
        last(&gauss_seidel)
    );
}

/// `dist/Integrator.fmu` rewritten to declare `canBeInstantiatedOnlyOncePerProcess="true"`, at `path`.
fn once_per_process_variant(path: &Path) {
    use std::io::{Read, Write};
    let mut source = zip::ZipArchive::new(std::fs::File::open(packaged_fmu("Integrator")).unwrap()).unwrap();
    let mut target = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for i in 0..source.len() {
        let mut entry = source.by_index(i).unwrap();
        let name = entry.name().to_string();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            let text = String::from_utf8(bytes).unwrap();
            let from = "canBeInstantiatedOnlyOncePerProcess=\"false\"";
            assert!(text.contains(from), "the packaged description declares the flag");
            bytes = text.replace(from, "canBeInstantiatedOnlyOncePerProcess=\"true\"").into_bytes();
        }
        target.start_file(name, zip::write::SimpleFileOptions::default()).unwrap();
        target.write_all(&bytes).unwrap();
    }
    target.finish().unwrap();
}

/// Components of one FMU file share its library unless the FMU declares that it can be instantiated only once per
/// process; then each component gets a copy of its own, and the ring gives the same numbers bit for bit.
#[test]
fn an_fmu_instantiated_once_per_process_gets_a_library_per_component() {
    use master::slave::LoadedFmu;
    assert!(LoadedFmu::open(&packaged_fmu("Integrator")).unwrap().shareable());
    let tmp = system("once", &["a", "b"], &[("b", "a"), ("a", "b")], 0.2);
    let dir = tmp.path();
    let parameters = [("a.gain", "-1"), ("a.y0", "1"), ("b.gain", "1"), ("b.y0", "0")];
    let shared = rows(dir, &parameters, "gauss-seidel");
    once_per_process_variant(&dir.join("resources/Integrator.fmu"));
    assert!(!LoadedFmu::open(&dir.join("resources/Integrator.fmu")).unwrap().shareable());
    let copies = rows(dir, &parameters, "gauss-seidel");
    assert_eq!(shared.len(), 201);
    assert!(shared.iter().flatten().zip(copies.iter().flatten()).all(|(a, b)| a.to_bits() == b.to_bits()));
}
