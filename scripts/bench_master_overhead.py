#!/usr/bin/env python3
"""The master's own cost per macro step and FMU, measured on trivial FMUs: systems of N integrators
(`dist/Integrator.fmu`, y' = k·u, a few nanoseconds per step) in a ring — each one's `y` feeds the next one's `u` —
run by `master run` under Jacobi and Gauss–Seidel for 1e5 macro steps of 1e-4 s, every output recorded (the
default) and, for comparison, one. From the run summary: the stepping wall time (the run's wall minus the
initialisation) and the master's share (minus the time inside the FMUs' `fmi2DoStep`), each divided by the
macro steps and the FMUs. Each case runs three times; the fastest counts. Writes docs/master-overhead.md.

Usage (after `cargo xtask dist` and `cargo build --release -p master`):
.venv/bin/python scripts/bench_master_overhead.py [--baseline OTHER_MASTER "what it is"]
(the `.venv` of the tests, for the machine line it shares with scripts/bench_fmpy_ratio.py). With `--baseline`,
every case also runs on another master binary (an earlier build, say), the two alternating run by run, so that
before and after are measured on the same machine in one run.
"""

import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from bench_fmpy_ratio import cpu  # noqa: E402
from dist_profile import require_optimised  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = ROOT / "dist" / "Integrator.fmu"
MASTER = ROOT / "target" / "release" / "master"
STEP, STOP = 1e-4, 10.0
SIZES = [1, 2, 10, 50]


def write_system(directory: pathlib.Path, n: int) -> None:
    (directory / "resources").mkdir(parents=True)
    shutil.copy(FMU, directory / "resources" / "Integrator.fmu")
    names = [f"i{k}" for k in range(n)]
    components = "".join(f'      <ssd:Component name="{c}" source="resources/Integrator.fmu"/>\n' for c in names)
    connections = "".join(
        f'      <ssd:Connection startElement="{names[k - 1]}" startConnector="y" endElement="{names[k]}" '
        f'endConnector="u"/>\n' for k in range(n))
    (directory / "SystemStructure.ssd").write_text(f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0"
    name="ring_{n}">
  <ssd:System name="ring">
    <ssd:Elements>
{components}    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{STOP}"/>
</ssd:SystemStructureDescription>
""")


def fmus(n: int) -> str:
    return "1 FMU" if n == 1 else f"{n} FMUs"


def seconds(value: str, unit: str) -> float:
    return float(value) * (1e-3 if unit == "ms" else 1.0)


def run(directory: pathlib.Path, algorithm: str, record_one: bool, master=MASTER):
    command = [str(master), "run", str(directory), "--algorithm", algorithm, "--step", str(STEP), "--stop-time",
               str(STOP), "--output", str(directory / "run.csv"), "-p", "i0.y0=1"]
    if record_one:
        command += ["--record", "i0.y"]
    done = subprocess.run(command, check=True, capture_output=True, text=True)
    summary = done.stdout + done.stderr
    wall = re.search(r"simulated in ([0-9.]+) (ms|s) wall", summary)
    init = re.search(r"initialisation ([0-9.]+) (ms|s)", summary)
    master = re.search(r"master and data exchange ([0-9.]+) (ms|s)", summary)
    assert wall and init and master, summary
    return seconds(*wall.groups()) - seconds(*init.groups()), seconds(*master.groups())


def main(baseline=None, baseline_name=""):
    assert FMU.exists() and MASTER.exists(), "run `cargo xtask dist` and `cargo build --release -p master` first"
    require_optimised(ROOT / "dist")
    steps = round(STOP / STEP)
    lines, worst = [], []
    per_step = lambda total, n: total / (steps * n) * 1e6  # noqa: E731
    with tempfile.TemporaryDirectory() as tmp:
        for n in SIZES:
            directory = pathlib.Path(tmp) / f"ring_{n}"
            write_system(directory, n)
            for algorithm in ["jacobi", "gauss-seidel"]:
                for record_one in [False, True]:
                    runs, before = [], []
                    for _ in range(3):
                        runs.append(run(directory, algorithm, record_one))
                        if baseline:
                            before.append(run(directory, algorithm, record_one, baseline))
                    stepping = per_step(min(r[0] for r in runs), n)
                    own = per_step(min(r[1] for r in runs), n)
                    recorded = "`i0.y`" if record_one else f"all {n}"
                    line = f"| {n} | {algorithm} | {recorded} | {stepping:.2f} µs | {own:.2f} µs |"
                    if baseline:
                        line += f" {per_step(min(r[1] for r in before), n):.2f} µs |"
                    lines.append(line)
                    worst.append((own, stepping, n, algorithm, recorded))
                    print(lines[-1], flush=True)
    table = "\n".join(lines)
    header = "| FMUs | algorithm | recorded | stepping per step and FMU | master per step and FMU |"
    rule = "|---|---|---|---|---|"
    compared = ""
    if baseline:
        header += " master per step and FMU, baseline |"
        rule += "---|"
        compared = (f"\n\nThe last column is the master's share with the baseline binary, {baseline_name}, run"
                    " alternately with this one in the same run.")
    own, stepping, n, algorithm, recorded = max(worst)
    verdict = "met" if own <= 2.0 else "missed"
    heaviest = max(worst, key=lambda w: w[1])
    text = f"""# The master's overhead per macro step and FMU

Written by `scripts/bench_master_overhead.py` (its docstring says what it runs). Machine: {cpu()}.

Rings of N trivial FMUs (`dist/Integrator.fmu`: y' = k·u, each one's `y` the next one's `u`), {steps} macro steps of
{STEP} s, `master run` from the release build; fastest of three runs per row. *Stepping* is the run's wall time after
initialisation (the FMUs' `fmi2DoStep` included, which for this model is a few nanoseconds) and *master* the same
without the time inside `fmi2DoStep`: the master's own share — setting inputs and reading outputs through the FMI
calls, the algorithm, timing each step, formatting and writing the CSV rows — both per macro step and FMU.
Target: ≤ 2 µs per macro step and FMU.{compared}

{header}
{rule}
{table}

The master's largest share: {own:.2f} µs per macro step and FMU ({fmus(n)}, {algorithm}, recorded {recorded}): the
target is {verdict}. The largest stepping time: {heaviest[1]:.2f} µs ({fmus(heaviest[2])}, {heaviest[3]}, recorded
{heaviest[4]}). On a machine shared with other tenants the rows vary by a few tenths of a microsecond from run to
run. With one FMU the costs of a macro step that do not depend on the FMUs (the loop, the CSV row and its write,
the progress callback) fall on that one. The components of a ring share one copy of the FMU's library (the master
loads one per FMU file unless the FMU declares `canBeInstantiatedOnlyOncePerProcess`).
"""
    (ROOT / "docs" / "master-overhead.md").write_text(text)
    print(text)


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--baseline":
        main(pathlib.Path(sys.argv[2]), sys.argv[3])
    elif len(sys.argv) == 1:
        main()
    else:
        sys.exit(__doc__)
