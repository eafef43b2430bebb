"""`master run --fmpy-compatible` from the FMPy comparison tests: the command, and the recorded CSV read back."""

import csv
import subprocess

import numpy as np


def run_fmpy_compatible(master, system, step, stop, columns, output, parameters=()):
    """Run `system` under Jacobi with FMPy's conventions, recording `columns` into `output`, with `-p` overrides
    `parameters` ("component.name=value"); the CSV's columns by name without unit, `time` first."""
    command = [str(master), "run", str(system), "--fmpy-compatible", "--algorithm", "jacobi", "--step", str(step),
               "--stop-time", str(stop), "--output", str(output)]
    for p in parameters:
        command += ["-p", p]
    for c in columns:
        command += ["--record", c]
    run = subprocess.run(command, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    with open(output) as f:
        rows = list(csv.reader(f))
    header = [h.rsplit(" [", 1)[0] for h in rows[0]]
    values = np.array([[float(x) for x in r] for r in rows[1:]])
    return {name: values[:, i] for i, name in enumerate(header)}
