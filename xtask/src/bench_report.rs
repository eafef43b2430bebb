//! docs/benchmarks.md from criterion's `target/criterion/<group>/<bench>/new/estimates.json`.

use anyhow::{Context, Result};
use std::fmt::Write;
use std::path::Path;

/// Benchmarks this report knows: (criterion id, what it measures, simulated seconds per iteration if it is a time
/// step, target).
const KNOWN: &[(&str, &str, Option<f64>, &str)] = &[(
    "vehicle/fmi2DoStep_1e-4s",
    "one `fmi2DoStep` of the CRH3 vehicle FMU at a 1e-4 s communication step (in-process C API call)",
    Some(1e-4),
    "≥ 1000× faster than real time on one core (≤ 100 ns per step)",
), (
    "vehicle/fmi2DoStep_1e-4s_with_outputs",
    "one step plus `fmi2SetReal` of the 24 wrench inputs and `fmi2GetReal` of all outputs, as a master does",
    Some(1e-4),
    "(no target; the realistic per-step cost)",
), (
    "vehicle/internal_accelerations",
    "the physics alone: one evaluation of suspension, gravity and gyroscopic accelerations (one per substep)",
    None,
    "(no target; the share of the step spent in the model)",
), (
    "wheel_rail/one_wheel_contact",
    "one wheel's full contact evaluation: linearised geometry, Hertz force and ellipse, Kalker coefficients, creep, saturation",
    None,
    "≤ 1 µs (issue 3)",
), (
    "wheel_rail/one_wheel_contact_s1002_uic60",
    "the same with the geometry looked up in the S1002/UIC60 contact table (0.1 mm rows)",
    None,
    "≤ 1 µs (issue 3)",
)];

/// Median [ns] and the width of its 95% confidence interval [ns] from criterion's estimates.json.
fn read_estimate(dir: &Path) -> Result<(f64, f64)> {
    let path = dir.join("new").join("estimates.json");
    let text = std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let v: serde_json::Value = serde_json::from_str(&text)?;
    let median = &v["median"];
    let get = |x: &serde_json::Value| x.as_f64().unwrap_or(f64::NAN);
    let width = get(&median["confidence_interval"]["upper_bound"]) - get(&median["confidence_interval"]["lower_bound"]);
    Ok((get(&median["point_estimate"]), width))
}

/// Write the report.
pub fn write() -> Result<()> {
    let root = crate::package::root();
    let criterion = root.join("target").join("criterion");
    let mut out = String::from(
        "# Benchmarks\n\nWritten by `cargo xtask bench-report` from the criterion results of `cargo bench`; \
machine: 2 cores, as every machine of this project. Figures are medians with the width of criterion's 95% interval.\n\n\
| benchmark | what | median | 95% CI width | × real time | target |\n|---|---|---|---|---|---|\n",
    );
    let mut found = 0;
    for (id, what, simulated, target) in KNOWN {
        let Ok((median_ns, width)) = read_estimate(&criterion.join(id)) else { continue };
        found += 1;
        let speed = simulated.map(|s| format!("{:.0}×", s / (median_ns * 1e-9))).unwrap_or_else(|| "–".into());
        let _ = writeln!(out, "| `{id}` | {what} | {median_ns:.1} ns | {width:.1} ns | {speed} | {target} |");
    }
    if found == 0 {
        anyhow::bail!("no criterion results under {}; run `cargo bench` first", criterion.display());
    }
    out.push_str("\nReproduce: `cargo bench -p vehicle-fmu --bench do_step && cargo bench -p wheel-rail --bench contact && cargo xtask bench-report`.\n");
    let path = root.join("docs").join("benchmarks.md");
    std::fs::write(&path, out)?;
    println!("wrote {}", path.display());
    Ok(())
}
