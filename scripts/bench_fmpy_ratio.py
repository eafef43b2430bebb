#!/usr/bin/env python3
"""The master's wall time against FMPy's `simulate_ssp` on the same system, in one run: the CRH3 vehicle over the
light track (`dist/systems/light_track.ssp`), rigid rails (FMPy's zero first step puts every wheelset at x = 0,
which the Winkler rails refuse: docs/fmpy-conventions.md), 1 s at a 1e-4 s macro step, both with FMPy's
conventions (`master run --fmpy-compatible`) so that they do the same work. Each is run three times, alternating,
and the fastest of each is compared. Writes docs/master-vs-fmpy.md.

Usage (after `cargo xtask dist` and `cargo build --release -p master`): .venv/bin/python scripts/bench_fmpy_ratio.py
"""

import os
import pathlib
import platform
import re
import subprocess
import tempfile
import time
from types import SimpleNamespace

from dist_profile import require_optimised
from fmpy.ssp.simulation import simulate_ssp

ROOT = pathlib.Path(__file__).resolve().parents[1]
SYSTEM = ROOT / "dist" / "systems" / "light_track.ssp"
MASTER = ROOT / "target" / "release" / "master"
STOP, STEP = 1.0, 1e-4
PARAMETERS = [("track.rails", 0), ("vehicle.x0", 25.0), ("vehicle.speed", 83.33)]


def cpu():
    name = platform.processor() or "unknown CPU"
    flags = ""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                name = line.split(":", 1)[1].strip()
            if line.startswith("flags"):
                flags = line.split(":", 1)[1].split()
                break
    except OSError:
        pass
    units = ", ".join(f"{u}: {'yes' if u.lower() in flags else 'no'}" for u in ("AVX2", "FMA", "AVX512F"))
    return f"{name}, {os.cpu_count()} cores ({units})"


def run_fmpy():
    parameters = SimpleNamespace(parameters=[SimpleNamespace(name=n, value=v) for n, v in PARAMETERS])
    started = time.perf_counter()
    result = simulate_ssp(str(SYSTEM), stop_time=STOP, step_size=STEP, parameter_set=parameters)
    return time.perf_counter() - started, len(result)


def run_master(out):
    command = [str(MASTER), "run", str(SYSTEM), "--fmpy-compatible", "--step", str(STEP), "--stop-time", str(STOP),
               "--record", "track.wheelset1.Fz", "--output", str(out)]
    for n, v in PARAMETERS:
        command += ["-p", f"{n}={v}"]
    started = time.perf_counter()
    done = subprocess.run(command, check=True, capture_output=True, text=True)
    wall = time.perf_counter() - started
    # "…, master and data exchange 3.2 ms; …" from the run summary.
    exchange = re.search(r"master and data exchange ([0-9.]+) (ms|s)", done.stdout)
    seconds = float(exchange.group(1)) * (1e-3 if exchange.group(2) == "ms" else 1.0)
    return wall, seconds


def main():
    assert SYSTEM.exists() and MASTER.exists(), "run `cargo xtask dist` and `cargo build --release -p master` first"
    require_optimised(ROOT / "dist")
    fmpy, master = [], []
    with tempfile.TemporaryDirectory() as tmp:
        exchange = []
        for i in range(3):
            wall, seconds = run_master(pathlib.Path(tmp) / f"m{i}.csv")
            master.append(wall)
            exchange.append(seconds)
            wall, rows = run_fmpy()
            fmpy.append(wall)
    steps = round(STOP / STEP)
    text = f"""# The master against FMPy on the same system

Written by `scripts/bench_fmpy_ratio.py` (its docstring says what it runs). Machine: {cpu()}.

The CRH3 vehicle over the light track, rigid rails, {STOP} s at {STEP} s ({steps} macro steps, 68 coupled variables),
both with FMPy's conventions; wall time of the whole run (loading, initialisation, stepping), fastest of three each:

| master | wall |
|---|---|
| `master run --fmpy-compatible` | {min(master):.3f} s (runs: {", ".join(f"{m:.3f}" for m in master)}) |
| FMPy 0.3.32 `simulate_ssp` | {min(fmpy):.3f} s (runs: {", ".join(f"{f:.3f}" for f in fmpy)}) |

The master is {min(fmpy) / min(master):.1f}× faster (target ≥ 20×).

The master's own share (its run summary's "master and data exchange": setting the 68 inputs and reading the outputs
through the FMI calls, recording, the loop), fastest of three: {min(exchange) * 1e3:.1f} ms, i.e.
{min(exchange) / (steps * 2) * 1e6:.2f} µs per macro step and FMU (target ≤ 2 µs, meant for trivial FMUs; here the
FMUs' own get and set calls are counted in it).
"""
    (ROOT / "docs" / "master-vs-fmpy.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
