"""The same SSP system in FMPy's `simulate_ssp` and in `master run --fmpy-compatible`: the same numbers.

The system is the packaged coarse Model-C run (`dist/systems/model_c_coarse.ssp`: the CRH3 vehicle over the slab
track, both FMUs inside). FMPy 0.3.32 does not apply the SSD's parameter bindings, so the test reads them from the
SSD and hands them to `simulate_ssp` as its `parameter_set`; everything else is FMPy's own loop. The master follows
FMPy's conventions with `--fmpy-compatible` (docs/fmpy-conventions.md). The wheel forces — the track's outputs, the
result of the whole coupled step — and the vehicle's kinematics must agree to a relative 1e-9 (they agree bit for
bit: the same FMUs see the same inputs in the same order).
"""

import pathlib
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from types import SimpleNamespace

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from master_runs import run_fmpy_compatible

ROOT = pathlib.Path(__file__).resolve().parents[2]
SYSTEM = ROOT / "dist" / "systems" / "model_c_coarse.ssp"
STEP = 1e-4
STOP = 0.005
COLUMNS = [f"track.wheelset{k}.{q}" for k in range(1, 5) for q in ("Fy", "Fz", "Mx")] + [
    "vehicle.wheelset1.z",
    "vehicle.wheelset4.vz",
]
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"


@pytest.fixture(scope="module")
def master():
    assert SYSTEM.exists(), f"{SYSTEM} is missing: run `cargo xtask dist` first"
    subprocess.run(["cargo", "build", "--quiet", "-p", "master"], cwd=ROOT, check=True)
    return ROOT / "target" / "debug" / "master"


def bound_parameters():
    """The SSD's inline parameter values as FMPy's `parameter_set` (objects with `.parameters` of name/value)."""
    with zipfile.ZipFile(SYSTEM) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    parameters = []
    for p in root.iter(f"{SSV}Parameter"):
        (value,) = list(p)
        kind = value.tag.removeprefix(SSV)
        number = int(value.get("value")) if kind == "Integer" else float(value.get("value"))
        parameters.append(SimpleNamespace(name=p.get("name"), value=number))
    assert {"track.variant", "vehicle.speed", "vehicle.x0"} <= {p.name for p in parameters}
    return SimpleNamespace(parameters=parameters)


def test_fmpy_and_the_master_in_fmpy_mode_agree_on_the_wheel_forces(master, tmp_path):
    fmpy = simulate_ssp(str(SYSTEM), stop_time=STOP, step_size=STEP, parameter_set=bound_parameters())
    ours = run_fmpy_compatible(master, SYSTEM, STEP, STOP, COLUMNS, tmp_path / "master.csv")
    assert len(ours["time"]) == len(fmpy) == round(STOP / STEP), (len(ours["time"]), len(fmpy))
    assert np.array_equal(ours["time"], fmpy["time"]), "rows stamped with the same (accumulated) step starts"
    for name in COLUMNS:
        mine, theirs = ours[name], fmpy[name]
        scale = np.maximum(np.maximum(np.abs(mine), np.abs(theirs)), 1e-300)
        worst = np.max(np.abs(mine - theirs) / scale)
        assert worst <= 1e-9, f"{name}: largest relative difference {worst:.3e}"
        assert np.array_equal(mine, theirs), f"{name}: equal to 1e-9 ({worst:.3e}) but not bit for bit"
    # The coupling acted: the first wheelset's vertical force rose from FMPy's zero start to carry the car.
    fz = fmpy["track.wheelset1.Fz"]
    assert fz[0] == 0.0 and fz[-1] > 1e4, fz
