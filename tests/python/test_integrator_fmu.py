"""FMPy-driven validation of the packaged trivial integrator FMU (build it first: `cargo xtask dist`): it passes
FMPy's validation and integrates a constant input in closed form, y(t) = y0 + k·u·t."""

import pathlib

import numpy as np
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

FMU = pathlib.Path(__file__).resolve().parents[2] / "dist" / "Integrator.fmu"


def test_fmpy_validate_reports_no_problems():
    assert FMU.exists(), f"{FMU} is missing: run `cargo xtask dist` first"
    problems = validate_fmu(str(FMU))
    assert problems == [], "\n".join(problems)


def test_a_constant_input_is_integrated_in_closed_form():
    signal = np.array([(0.0, 0.5), (1.0, 0.5)], dtype=[("time", np.float64), ("u", np.float64)])
    result = simulate_fmu(str(FMU), stop_time=1.0, step_size=1e-3, output_interval=1e-3, input=signal,
                          start_values={"gain": -2.0, "y0": 3.0}, output=["y"])
    expected = 3.0 - 2.0 * 0.5 * result["time"]
    assert np.max(np.abs(result["y"] - expected)) < 1e-12, np.max(np.abs(result["y"] - expected))
    assert abs(result["y"][-1] - 2.0) < 1e-12, result["y"][-1]
