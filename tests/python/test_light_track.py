"""FMPy-driven validation of the packaged light-track FMU (build it first: `cargo xtask dist`).

The rails run alone with prescribed wheelset kinematics (the four CRH3 wheelsets rolling at 300 km/h, pressed 0.1 mm
into the rails) over the default 5 m / 10 mm heave as rail geometry.
"""

import pathlib

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "dist" / "LightTrack.fmu"
SPEED = 83.33
X0 = [25.0, 22.5, 7.625, 5.125]  # the vehicle FMU's default wheelset positions [m]


@pytest.fixture(scope="module")
def fmu():
    assert FMU.exists(), f"{FMU} is missing: run `cargo xtask dist` first"
    return str(FMU)


def test_fmpy_validate_reports_no_problems(fmu):
    problems = validate_fmu(fmu)
    assert problems == [], "\n".join(problems)


def test_the_interface_is_the_slab_tracks_slot(fmu):
    light = read_model_description(fmu)
    slab = read_model_description(str(ROOT / "dist" / "SlabTrack.fmu"))
    assert light.coSimulation.modelIdentifier == "LightTrack"
    assert light.coSimulation.canGetAndSetFMUstate and light.coSimulation.canSerializeFMUstate
    slot = lambda md: {(v.name, v.causality, v.type, v.unit) for v in md.modelVariables if v.name.startswith("wheelset")
                       and v.causality in ("input", "output") and ".surface_" not in v.name and ".force_" not in v.name
                       and not v.name.endswith("contact_x")}
    assert slot(light) == slot(slab), "a vehicle couples to either track the same way"
    for v in light.modelVariables:
        if v.type == "Real":
            assert v.unit, f"{v.name} has no unit"


def kinematics(stop):
    t = np.linspace(0.0, stop, 201)
    fields = [("time", np.float64)] + [(f"wheelset{k}.{c}", np.float64) for k in range(1, 5) for c in ["x", "z"]]
    signal = np.zeros(len(t), dtype=fields)
    signal["time"] = t
    for k in range(1, 5):
        signal[f"wheelset{k}.x"] = X0[k - 1] + SPEED * t
        signal[f"wheelset{k}.z"] = -1e-4
    return signal


@pytest.mark.parametrize("rails", [0, 1])
def test_the_rails_run_alone_for_0_2_s_with_prescribed_kinematics(fmu, rails):
    outputs = ["wheelset1.Fz", "wheelset1.left.Fz", "wheelset1.right.Fz", "wheelset1.left.rail_z"]
    result = simulate_fmu(fmu, stop_time=0.2, step_size=1e-4, output_interval=1e-3, start_values={"rails": rails},
                          input=kinematics(0.2), output=outputs)
    assert result["time"][-1] == pytest.approx(0.2)
    fz = result["wheelset1.Fz"][1:]
    assert np.all(np.isfinite(fz))
    assert np.allclose(fz, result["wheelset1.left.Fz"][1:] + result["wheelset1.right.Fz"][1:], rtol=1e-9)
    rail = result["wheelset1.left.rail_z"][1:]
    assert np.all(rail == 0) if rails == 0 else np.all(rail < 0), "rigid rails stay put; Winkler rails deflect"


def steps(s, vrs, outputs, first, count, h=1e-4):
    rows = []
    for n in range(first, first + count):
        t = n * h
        s.setReal([vrs[f"wheelset{k}.x"] for k in range(1, 5)], [x + SPEED * t for x in X0])
        s.setReal([vrs[f"wheelset{k}.z"] for k in range(1, 5)], [-1e-4] * 4)
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append(s.getReal(outputs))
    return np.array(rows)


def test_saved_states_continue_bitwise_in_a_fresh_instance(fmu, tmp_path):
    md = read_model_description(fmu)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]

    def slave(name):
        s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu, unzipdir=tmp_path / name), modelIdentifier="LightTrack",
                      instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        return s

    s = slave("first")
    steps(s, vrs, outputs, 0, 50)
    serialized = s.serializeFMUstate(s.getFMUstate())
    first = steps(s, vrs, outputs, 50, 50)
    fresh = slave("fresh")
    fresh.setFMUstate(fresh.deSerializeFMUstate(serialized))
    assert np.array_equal(first, steps(fresh, vrs, outputs, 50, 50))
    for x in (s, fresh):
        x.terminate()
        x.freeInstance()
