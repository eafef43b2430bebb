//! docs/benchmarks.md from criterion's `target/criterion/<group>/<bench>/new/estimates.json`.

use anyhow::{Context, Result};
use std::fmt::Write;
use std::path::Path;

/// Benchmarks this report knows: (criterion id, what it measures, simulated seconds per iteration if it is a time
/// step, target).
const KNOWN: &[(&str, &str, Option<f64>, &str)] = &[
    (
        "vehicle/fmi2DoStep_1e-4s",
        "one `fmi2DoStep` of the CRH3 vehicle FMU at a 1e-4 s communication step (in-process C API call)",
        Some(1e-4),
        "≥ 1000× faster than real time on one core (≤ 100 ns per step)",
    ),
    (
        "vehicle/fmi2DoStep_1e-4s_with_outputs",
        "one step plus `fmi2SetReal` of the 24 wrench inputs and `fmi2GetReal` of all outputs, as a master does",
        Some(1e-4),
        "(no target; the realistic per-step cost)",
    ),
    (
        "vehicle/internal_accelerations",
        "the physics alone: one evaluation of suspension, gravity and gyroscopic accelerations (one per substep), the linear part in block form (`vehicle-fmu/src/linear_part.rs`), called outside the step and so in baseline instructions",
        None,
        "(no target; the share of the step spent in the model)",
    ),
    (
        "vehicle/internal_accelerations_element_form",
        "the same in the element form the step used before the block form (`Vehicle::generalized_forces` element by element, then M⁻¹), baseline instructions",
        None,
        "(no target; the before of the block form)",
    ),
    (
        "track_fmu/fmi2DoStep_1e-4s_coarse",
        "one `fmi2DoStep` of the slab-track FMU at 1e-4 s on its default coarse track (124.74 m, 2 threads), four wheelsets at 300 km/h in contact (in-process C API call, inputs set as a master does)",
        Some(1e-4),
        "1 s of running at a 1e-4 s step ≤ 30 s on 2 cores (≥ 0.033× real time)",
    ),
    (
        "track_fmu/facade_advance_1e-4s_coarse",
        "the facade's own advance over the same interval with the same contact evaluation (`TrackModel::advance` + `IntervalContact`)",
        Some(1e-4),
        "the FMU's step ≤ 3% more than this",
    ),
    (
        "light_track/fmi2DoStep_1e-4s_winkler",
        "one `fmi2DoStep` of the light track FMU at 1e-4 s on Winkler rails (substeps of 1e-5 s), four wheelsets at 300 km/h in contact (in-process C API call, inputs set as a master does)",
        Some(1e-4),
        "thousands of times faster than the slab-track FMU's step",
    ),
    ("light_track/fmi2DoStep_1e-4s_rigid", "the same on rigid rails", Some(1e-4), "(no target; the rails' share)"),
    (
        "coupled/vehicle_light_track_1s_running",
        "1 s of running of the CRH3 vehicle FMU over the light track FMU (Winkler rails, 5 m / 10 mm heave as rail geometry): both loaded from `dist/` through the `fmi` crate, plain Jacobi at 1e-4 s over the slot's 44 + 24 variables",
        Some(1.0),
        "≥ 1000× faster than real time (1 s in ≤ 1 ms)",
    ),
    (
        "wheel_rail/one_wheel_contact",
        "one wheel's full contact evaluation: linearised geometry, Hertz force and ellipse, Kalker coefficients, creep, saturation",
        None,
        "≤ 1 µs (issue 3)",
    ),
    (
        "wheel_rail/one_wheel_contact_s1002_uic60",
        "the same with the geometry looked up in the S1002/UIC60 contact table (0.1 mm rows)",
        None,
        "≤ 1 µs (issue 3)",
    ),
];

/// Explicit-solver benchmarks, reported per element-cycle: (criterion id, what, target). Each writes `units.txt`
/// (element-cycles per iteration) and `memory.txt` (bytes per element) beside its results.
const PER_ELEMENT: &[(&str, &str, &str)] = &[
    (
        "track/hex8_element_cycle_block_1e5",
        "10 explicit steps of a 1e5-element concrete block (assumed-strain hex8 boxes), node update included, 1 thread",
        "≤ 20 ns per element-cycle on one core; ≤ 300 B per element",
    ),
    (
        "track/hex8_forces_block_1e5",
        "the element loop of the same block alone (forces of a strained field, no node update), 1 thread",
        "(no target; the element kernel's share)",
    ),
    (
        "track/hex8_element_cycle_block_1e5_avx2",
        "the block's explicit steps with the batches in AVX2 and its 16 vector registers (`Kernel::Avx2`) instead of `Kernel::Native` (AVX-512VL's 32 where the CPU has them)",
        "(no target; what the extra registers gain)",
    ),
    (
        "track/hex8_element_cycle_block_1e5_scalar",
        "the block's explicit steps with the one-element-at-a-time kernel (`Kernel::Scalar`, baseline instructions) instead of the batches",
        "(no target; what the batching gains)",
    ),
    (
        "track/paper_class_step_1_threads",
        "10 explicit steps of the paper-class slab track (≈ 0.1 m, 124.7 m): concrete, rails, fasteners, grooves, contacts, friction, dampers; one call with the step's set-up computed once (gravity its steady load, the concrete's node table) and the loads on the rails, as the track model runs it",
        "(per element-cycle, all of the track's work included)",
    ),
    (
        "track/paper_class_step_2_threads",
        "the same on 2 threads (the plate units' contacts, then their slab and plate blocks, largest first, claimed by both threads, which spin while they wait; bitwise identical to 1 thread)",
        "two-core speed-up ≥ 1.7× on ≥ 1e5 elements",
    ),
];

fn read_number(path: &Path) -> Option<f64> {
    std::fs::read_to_string(path).ok()?.trim().parse().ok()
}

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

/// The fastest sample's time per iteration [ns] from criterion's sample.json: on a machine shared with others, the
/// figure least disturbed by them (the median is the one the targets are judged by).
fn read_fastest(dir: &Path) -> Option<f64> {
    let text = std::fs::read_to_string(dir.join("new").join("sample.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    let (iters, times) = (v["iters"].as_array()?, v["times"].as_array()?);
    iters.iter().zip(times).filter_map(|(n, t)| Some(t.as_f64()? / n.as_f64()?)).reduce(f64::min)
}

/// The machine section: GB/s of the stream benchmark with one and two threads and their ratio, and the two-thread
/// throughput ratio of pure arithmetic.
fn machine_section(criterion: &Path) -> Option<String> {
    let mut lines = Vec::new();
    let mut rates = Vec::new();
    for threads in [1, 2] {
        let dir = criterion.join("machine").join(format!("stream_{threads}_threads"));
        let (median_ns, _) = read_estimate(&dir).ok()?;
        let bytes = read_number(&dir.join("bytes.txt"))?;
        let fastest = read_fastest(&dir).unwrap_or(median_ns);
        rates.push(bytes / median_ns);
        lines.push(format!(
            "- `machine/stream_{threads}_threads`: {:.1} GB/s (median), {:.1} GB/s (fastest sample)",
            bytes / median_ns,
            bytes / fastest
        ));
    }
    // Arithmetic alone: two threads do twice one thread's work, so the throughput ratio is 2·t₁/t₂.
    let compute = |threads: usize| {
        read_estimate(&criterion.join("machine").join(format!("compute_{threads}_threads"))).ok().map(|(m, _)| m)
    };
    let arithmetic = match (compute(1), compute(2)) {
        (Some(one), Some(two)) => format!(
            "\nArithmetic alone (`machine/compute_1_threads`, `machine/compute_2_threads`: each thread its own copy of a \
register-resident recurrence): two threads do twice the work in {:.2}× one thread's time, a throughput ratio of {:.2}×.\n",
            two / one,
            2.0 * one / two
        ),
        _ => String::new(),
    };
    let wake = read_estimate(&criterion.join("machine").join("join_after_idle")).ok().map_or(String::new(), |(median, _)| {
        format!(
            "\nWaking an idle worker (`machine/join_after_idle`: a two-way join of 2 × 500 µs of arithmetic right after the \
second worker idled 1 ms): {:.0} µs, {:.0} µs more than the 500 µs of a join whose workers are awake — paid by every \
short parallel region of a step that follows a serial stretch.\n",
            median * 1e-3,
            median * 1e-3 - 500.0
        )
    });
    Some(format!(
        "\n## Machine: what the second core gives\n\nb ← b + 1.5·a over two 64 MB vectors (24 B per entry), as the explicit step streams its vectors:\n\n{}\n\n\
Two-thread bandwidth ratio: {:.2}× (medians).\n{arithmetic}{wake}\nA step cannot speed up on two cores by more than the machine gives \
its mix of memory traffic and arithmetic; on a machine shared with other tenants both ratios vary from run to run.\n",
        lines.join("\n"),
        rates[1] / rates[0]
    ))
}

/// The vector instruction sets the element loop can use on this machine (the bench-report runs where the benches ran).
fn cpu_features() -> String {
    #[cfg(target_arch = "x86_64")]
    {
        let yes = |b: bool| if b { "yes" } else { "no" };
        let avx512 = std::is_x86_feature_detected!("avx512f") && std::is_x86_feature_detected!("avx512vl");
        let model = std::fs::read_to_string("/proc/cpuinfo")
            .ok()
            .and_then(|t| {
                t.lines()
                    .find(|l| l.starts_with("model name"))
                    .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
            })
            .unwrap_or_else(|| "CPU model unknown".to_string());
        format!(
            "{model}; AVX2: {}, FMA: {}, AVX-512VL: {}",
            yes(std::is_x86_feature_detected!("avx2")),
            yes(std::is_x86_feature_detected!("fma")),
            yes(avx512)
        )
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        "not x86-64: the portable kernels".to_string()
    }
}

/// The speed-up of the interleaved pairs (`pairs.txt`: seconds on 1 and on 2 threads per line): the median and the
/// quartiles of the pairs' ratios.
fn pairs_line(path: &Path) -> Option<String> {
    let text = std::fs::read_to_string(path).ok()?;
    let mut ratios: Vec<f64> = text
        .lines()
        .filter_map(|l| {
            let mut w = l.split_whitespace().map(|x| x.parse::<f64>().ok());
            let (one, two) = (w.next()??, w.next()??);
            (one > 0.0 && two > 0.0).then_some(one / two)
        })
        .collect();
    if ratios.len() < 4 {
        return None;
    }
    ratios.sort_by(f64::total_cmp);
    let at = |q: f64| ratios[((ratios.len() - 1) as f64 * q).round() as usize];
    Some(format!(
        "In {} interleaved pairs (`track/paper_class_step_pairs`: 10 steps on 1 thread and 10 on 2 \
back to back, alternating which goes first, so both see the machine in the same state): speed-up {:.2}× (median \
of the pairs' ratios; quartiles {:.2}–{:.2}×).\n",
        ratios.len(),
        at(0.5),
        at(0.25),
        at(0.75)
    ))
}

/// The track FMU's overhead over the facade from the interleaved pairs (`pairs.txt`: FMU seconds and facade seconds
/// per line): the median and quartiles of the pairs' ratios, and the 1 s run the FMU's median step extrapolates to.
fn overhead_line(path: &Path) -> Option<String> {
    let text = std::fs::read_to_string(path).ok()?;
    let pairs: Vec<(f64, f64)> = text
        .lines()
        .filter_map(|l| {
            let mut w = l.split_whitespace().map(|x| x.parse::<f64>().ok());
            Some((w.next()??, w.next()??))
        })
        .filter(|(a, b)| *a > 0.0 && *b > 0.0)
        .collect();
    if pairs.len() < 4 {
        return None;
    }
    let mut ratios: Vec<f64> = pairs.iter().map(|(a, b)| a / b).collect();
    ratios.sort_by(f64::total_cmp);
    let at = |q: f64| ratios[((ratios.len() - 1) as f64 * q).round() as usize];
    let mut fmu: Vec<f64> = pairs.iter().map(|p| p.0).collect();
    fmu.sort_by(f64::total_cmp);
    let median_step = fmu[fmu.len() / 2];
    Some(format!(
        "\nTrack FMU against the facade in {} interleaved pairs (`track_fmu/pairs`: one `fmi2DoStep` and one facade advance \
of 1e-4 s back to back, alternating which goes first): the FMU's step takes {:+.1}% (median of the pairs' ratios; \
quartiles {:+.1}% to {:+.1}%; target ≤ +3%). At the pairs' median FMU step ({:.2} ms) 1 s of running at 1e-4 s takes \
{:.0} s (target ≤ 30 s on 2 cores).\n",
        ratios.len(),
        (at(0.5) - 1.0) * 100.0,
        (at(0.25) - 1.0) * 100.0,
        (at(0.75) - 1.0) * 100.0,
        median_step * 1e3,
        median_step * 1e4
    ))
}

/// The preload cache and the state size (`cache.txt`: cold and warm initialisation seconds on the paper-class mesh,
/// then per mesh "mesh bytes dofs").
fn cache_line(path: &Path) -> Option<String> {
    let text = std::fs::read_to_string(path).ok()?;
    let mut lines = text.lines();
    let mut first = lines.next()?.split_whitespace().map(|x| x.parse::<f64>().ok());
    let (cold, warm) = (first.next()??, first.next()??);
    let sizes: Vec<String> = lines
        .filter_map(|l| {
            let v: Vec<f64> = l.split_whitespace().filter_map(|x| x.parse().ok()).collect();
            let name = if v.first()? == &0.0 { "coarse" } else { "paper-class" };
            Some(format!(
                "{name} {:.1} MB for {:.0} degrees of freedom, {:.1} B each",
                v.get(1)? / 1e6,
                v.get(2)?,
                v.get(1)? / v.get(2)?
            ))
        })
        .collect();
    Some(format!(
        "\nTrack FMU preload cache, paper-class mesh, Model-C 5 m / 10 mm (`track_fmu/cache`): initialisation {cold:.1} s cold \
(preload and write), {warm:.2} s from the cache, {:.0}× faster. Serialised FMU state: {}.\n",
        cold / warm,
        sizes.join("; ")
    ))
}

/// A duration given in ns, in the unit that reads best (ns below 10 µs, µs below 1 ms, then ms).
fn duration(ns: f64) -> String {
    if ns < 1e4 {
        format!("{ns:.1} ns")
    } else if ns < 1e6 {
        format!("{:.1} µs", ns * 1e-3)
    } else {
        format!("{:.2} ms", ns * 1e-6)
    }
}

/// A real-time factor: whole numbers from 10 on, two decimals from 1, three below.
fn factor(x: f64) -> String {
    if x >= 10.0 {
        format!("{x:.0}×")
    } else if x >= 1.0 {
        format!("{x:.2}×")
    } else {
        format!("{x:.3}×")
    }
}

/// Write the report.
pub fn write() -> Result<()> {
    let root = crate::package::root();
    let criterion = root.join("target").join("criterion");
    let mut out = format!(
        "# Benchmarks\n\nWritten by `cargo xtask bench-report` from the criterion results of `cargo bench`; \
machine: 2 cores, as every machine of this project ({}). Figures are medians with the width of criterion's 95% \
interval; the per-element table also gives the fastest of criterion's samples, the figure least disturbed by the \
machine's other tenants (targets are judged by the median).\n\n\
| benchmark | what | median | 95% CI width | × real time | target |\n|---|---|---|---|---|---|\n",
        cpu_features()
    );
    let mut found = 0;
    for (id, what, simulated, target) in KNOWN {
        let Ok((median_ns, width)) = read_estimate(&criterion.join(id)) else { continue };
        found += 1;
        let speed = simulated.map(|s| factor(s / (median_ns * 1e-9))).unwrap_or_else(|| "–".into());
        let _ =
            writeln!(out, "| `{id}` | {what} | {} | {} | {speed} | {target} |", duration(median_ns), duration(width));
    }
    let mut per_element = String::from(
        "\n## Explicit solver, per element-cycle\n\n| benchmark | what | median per element-cycle | 95% CI width | fastest sample | bytes per element | target |\n|---|---|---|---|---|---|---|\n",
    );
    let mut single = None;
    let mut runs = Vec::new();
    for (id, what, target) in PER_ELEMENT {
        let dir = criterion.join(id);
        let Ok((median_ns, width)) = read_estimate(&dir) else { continue };
        let Some(units) = read_number(&dir.join("units.txt")) else { continue };
        found += 1;
        let bytes = read_number(&dir.join("memory.txt")).map_or("–".into(), |b| format!("{b:.0} B"));
        let fastest = read_fastest(&dir).map_or("–".into(), |t| format!("{:.1} ns", t / units));
        let _ = writeln!(
            per_element,
            "| `{id}` | {what} | {:.1} ns | {:.1} ns | {fastest} | {bytes} | {target} |",
            median_ns / units,
            width / units
        );
        if id.ends_with("1_threads") {
            single = Some(median_ns);
        }
        if id.starts_with("track/paper_class")
            && let Some(simulated) = read_number(&dir.join("step.txt"))
        {
            let minutes = 1.4 / simulated * median_ns * 1e-9 / 60.0;
            runs.push(format!(
                "- `{id}`: {:.3e} s simulated per iteration → the paper-class 1.4 s run (settling and running) at this \
rate ≈ {minutes:.1} min (target ≤ 10 min on 2 cores; extrapolated from the measured step, contacts as in the bench)",
                simulated
            ));
        }
        if let (true, Some(one)) = (id.ends_with("2_threads"), single) {
            let fastest = read_fastest(&criterion.join("track/paper_class_step_1_threads"))
                .zip(read_fastest(&dir))
                .map(|(a, b)| a / b);
            let _ = writeln!(
                per_element,
                "\nTwo-thread speed-up on the paper-class track: {:.2}× (medians){}.",
                one / median_ns,
                fastest.map_or(String::new(), |r| format!(", {r:.2}× (fastest samples)"))
            );
        }
    }
    if let Some(overhead) = overhead_line(&criterion.join("track_fmu/pairs/pairs.txt")) {
        out.push_str(&overhead);
    }
    if let Some(cache) = cache_line(&criterion.join("track_fmu/cache/cache.txt")) {
        out.push_str(&cache);
    }
    if let Some(pairs) = pairs_line(&criterion.join("track/paper_class_step_pairs/pairs.txt")) {
        per_element.push_str(&pairs);
    }
    out.push_str(&per_element);
    if !runs.is_empty() {
        out.push('\n');
        out.push_str(&runs.join("\n"));
        out.push('\n');
    }
    if let Some(machine) = machine_section(&criterion) {
        found += 1;
        out.push_str(&machine);
    }
    if found == 0 {
        anyhow::bail!("no criterion results under {}; run `cargo bench` first", criterion.display());
    }
    out.push_str(
        "\nReproduce: `cargo xtask dist && cargo bench -p vehicle-fmu --bench do_step && cargo bench -p track-fmu --bench do_step && \
cargo bench -p light-track-fmu --bench do_step && cargo bench -p master --bench coupled_light && \
cargo bench -p wheel-rail --bench contact && cargo bench -p track-solver --bench explicit && cargo xtask bench-report`.\n\n\
The master's own cost per macro step and FMU, on rings of trivial FMUs: `docs/master-overhead.md` \
(`scripts/bench_master_overhead.py`); the master against FMPy on the same system: `docs/master-vs-fmpy.md` \
(`scripts/bench_fmpy_ratio.py`).\n",
    );
    let path = root.join("docs").join("benchmarks.md");
    std::fs::write(&path, out)?;
    println!("wrote {}", path.display());
    Ok(())
}
