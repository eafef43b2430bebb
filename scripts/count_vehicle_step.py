#!/usr/bin/env python3
"""Instructions per call of the vehicle FMU's step, counted by valgrind's callgrind (not timed, so repeatable whatever
else the machine runs; `docs/vehicle-step.md`).

Builds the `do_step` criterion benchmark of `vehicle-fmu` (release), runs one of its benchmarks under callgrind for a
second with collection switched on only inside the named FMI functions, and prints the instructions per
`fmi2DoStep` call, in all and by function (self cost).

    python3 scripts/count_vehicle_step.py                   # vehicle/fmi2DoStep_1e-4s
    python3 scripts/count_vehicle_step.py --with-outputs    # vehicle/fmi2DoStep_1e-4s_with_outputs
    python3 scripts/count_vehicle_step.py --binary B        # a bench binary built before (to compare two builds)

Needs valgrind (Debian package `valgrind`).
"""

import argparse
import collections
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def bench_binary() -> str:
    out = subprocess.run(
        ["cargo", "bench", "-p", "vehicle-fmu", "--bench", "do_step", "--no-run", "--message-format", "json"],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout
    for line in out.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg["target"]["name"] == "do_step" and msg.get("executable"):
            return msg["executable"]
    sys.exit("the do_step benchmark binary was not built")


def parse(path: Path):
    """Self cost per function name and the number of calls into each function, from a callgrind output file."""
    names, self_cost, calls = {}, collections.Counter(), collections.Counter()
    current, callee, skip = None, None, False
    for line in path.read_text().splitlines():
        m = re.match(r"^(c?)fn=\((\d+)\)(?: (.*))?$", line)
        if m:
            if m.group(3):
                names[m.group(2)] = m.group(3)
            if m.group(1):
                callee = names[m.group(2)]
            else:
                current = names[m.group(2)]
            continue
        m = re.match(r"^calls=(\d+)", line)
        if m:
            calls[callee] += int(m.group(1))
            skip = True  # the next cost line is the call's inclusive cost
            continue
        if line and line[0] in "0123456789+-*":
            if skip:
                skip = False
                continue
            self_cost[current] += int(line.split()[-1])
    return self_cost, calls


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--with-outputs", action="store_true", help="the step with fmi2SetReal and fmi2GetReal")
    ap.add_argument("--binary", help="a do_step bench binary (default: build it)")
    args = ap.parse_args()
    binary = args.binary or bench_binary()
    bench = "fmi2DoStep_1e-4s_with_outputs" if args.with_outputs else "fmi2DoStep_1e-4s"
    functions = ["fmi2DoStep", "fmi2SetReal", "fmi2GetReal"] if args.with_outputs else ["fmi2DoStep"]
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"]
            + [f"--toggle-collect={f}" for f in functions]
            + [binary, "--bench", f"{bench}$", "--profile-time", "1"],
            cwd=tmp, check=True, capture_output=True,
        )
        self_cost, calls = parse(out)
    steps = calls["fmi2DoStep"]
    total = sum(self_cost.values())
    print(f"vehicle/{bench}: {total / steps:.0f} instructions per fmi2DoStep ({steps} calls counted)")
    for name, cost in self_cost.most_common():
        if cost / steps >= 1:
            print(f"  {cost / steps:8.0f}  {name}")


if __name__ == "__main__":
    main()
