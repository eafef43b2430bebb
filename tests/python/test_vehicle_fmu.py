"""FMPy-driven validation of the packaged CRH3 vehicle FMU (build it first: `cargo xtask dist`).

FMPy is a second, independent FMI master: `fmpy.validate_fmu` checks the model description against the standard,
`fmpy.simulate_fmu` loads the binary and runs it.
"""

import pathlib

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "dist" / "CRH3Vehicle.fmu"
STATIC_LOAD = 64_000 * 9.81 / 4  # N per wheelset, Table 1 masses


@pytest.fixture(scope="module")
def fmu():
    assert FMU.exists(), f"{FMU} is missing: run `cargo xtask dist` first"
    return str(FMU)


def test_fmpy_validate_reports_no_problems(fmu):
    problems = validate_fmu(fmu)
    assert problems == [], "\n".join(problems)


def test_model_description_has_units_and_the_vehicle_slot_interface(fmu):
    md = read_model_description(fmu)
    assert md.coSimulation.modelIdentifier == "CRH3Vehicle"
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    names = {v.name: v for v in md.modelVariables}
    for k in range(1, 5):
        for c in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]:
            assert names[f"wheelset{k}.{c}"].causality == "input"
        for o in ["x", "vx", "y", "z", "roll", "yaw", "vy", "vz", "vroll", "vyaw", "omega"]:
            assert names[f"wheelset{k}.{o}"].causality == "output"
    for o in ["carbody.az_centre", "carbody.az_front", "carbody.az_rear", "carbody.ay_centre", "bogie1.az", "bogie2.ay"]:
        assert names[o].causality == "output"
    for v in md.modelVariables:
        if v.type == "Real":
            assert v.unit, f"{v.name} has no unit"


@pytest.mark.parametrize("levelling", [True, False])
def test_two_seconds_with_constant_static_wheel_loads_stay_in_equilibrium(fmu, levelling):
    start = {f"wheelset{k}.Fz": STATIC_LOAD for k in range(1, 5)}
    start["levelling"] = levelling
    outputs = ["wheelset1.x", "carbody.z", "bogie1.z", "carbody.az_centre", "carbody.az_front", "carbody.az_rear",
               "carbody.ay_centre", "bogie1.az", "bogie2.az", "wheelset1.az", "wheelset4.az"]
    result = simulate_fmu(fmu, stop_time=2.0, step_size=1e-4, output_interval=1e-3, start_values=start, output=outputs)
    assert result["time"][-1] == pytest.approx(2.0)
    for name in outputs[3:]:
        assert np.max(np.abs(result[name])) < 1e-6, name
    assert result["wheelset1.x"][-1] == pytest.approx(25.0 + 83.33 * 2.0, abs=1e-9)
    if levelling:
        # car body and bogie frames at their design heights
        assert abs(result["carbody.z"][-1]) < 1e-3 and abs(result["bogie1.z"][-1]) < 1e-3
    else:
        # the car body sags by its weight over four 0.40 MN/m air springs plus the bogie sag
        sag = 48_000 * 9.81 / 1.6e6 + 27_200 * 9.81 / 4.16e6
        assert result["carbody.z"][-1] == pytest.approx(-sag, rel=1e-9)


def test_a_vertical_force_step_excites_the_car_body(fmu):
    """A constant extra 10 kN up on wheelset 1 lifts the car body: it moves, and it settles towards a new rest."""
    start = {f"wheelset{k}.Fz": STATIC_LOAD for k in range(1, 5)}
    start["wheelset1.Fz"] += 10e3
    result = simulate_fmu(fmu, stop_time=2.0, step_size=1e-4, output_interval=1e-3, start_values=start,
                          output=["carbody.az_front", "carbody.z", "wheelset1.z"])
    assert np.max(np.abs(result["carbody.az_front"])) > 1e-3
    assert np.all(np.isfinite(result["carbody.z"]))
    assert result["wheelset1.z"][-1] > 0  # lifted, free of any rail in this stand-alone run


def test_the_feedthrough_fmpy_sees_is_the_declared_one(fmu, tmp_path):
    """Raising wheelset1.Fz by 1e4 N without a step moves wheelset1.az by 1e4 N / 2400 kg, and <Outputs> says so."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    declared = {u.variable.name: {d.name for d in u.dependencies} for u in md.outputs}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu, unzipdir=tmp_path / "unzipped"),
                      modelIdentifier="CRH3Vehicle", instanceName="probe")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    loads = [vr[f"wheelset{k}.Fz"] for k in range(1, 5)]
    slave.setReal(loads, [STATIC_LOAD] * 4)
    slave.doStep(0.0, 1e-4)
    probes = [vr["wheelset1.az"], vr["carbody.az_centre"], vr["wheelset1.z"]]
    before = slave.getReal(probes)
    slave.setReal([vr["wheelset1.Fz"]], [STATIC_LOAD + 1e4])
    after = slave.getReal(probes)
    slave.terminate()
    slave.freeInstance()
    assert after[0] - before[0] == pytest.approx(1e4 / 2400, rel=1e-12)
    assert after[1:] == before[1:]
    assert declared["wheelset1.az"] == {"wheelset1.Fz"}
    assert declared["carbody.az_centre"] == set() and declared["wheelset1.z"] == set()
