"""FMPy-driven validation of the packaged slab-track FMU (build it first: `cargo xtask dist`).

The track runs alone with prescribed wheelset kinematics (the four CRH3 wheelsets rolling at 300 km/h, pressed 0.1 mm
into the rails), on four coarse foundation plates so that a run takes seconds.
"""

import pathlib

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "dist" / "SlabTrack.fmu"
SPEED = 83.33
X0 = [25.0, 22.5, 7.625, 5.125]  # the vehicle FMU's default wheelset positions [m]
SHORT = {"track.length": 4 * 11.34, "heave.crest": 2 * 11.34 + 2.8, "threads": 1}


@pytest.fixture(scope="module")
def fmu():
    assert FMU.exists(), f"{FMU} is missing: run `cargo xtask dist` first"
    return str(FMU)


def test_fmpy_validate_reports_no_problems(fmu):
    problems = validate_fmu(fmu)
    assert problems == [], "\n".join(problems)


def test_the_interface_is_the_vehicle_slot_seen_from_the_track(fmu):
    md = read_model_description(fmu)
    assert md.coSimulation.modelIdentifier == "SlabTrack"
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    names = {v.name: v for v in md.modelVariables}
    for k in range(1, 5):
        for c in ["x", "vx", "y", "z", "roll", "yaw", "vy", "vz", "vroll", "vyaw", "omega"]:
            assert names[f"wheelset{k}.{c}"].causality == "input"
        for c in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]:
            assert names[f"wheelset{k}.{c}"].causality == "output"
        for side in ["left", "right"]:
            assert names[f"wheelset{k}.{side}.in_contact"].type == "Boolean"
    for v in md.modelVariables:
        if v.type == "Real":
            assert v.unit, f"{v.name} has no unit"


def kinematics(stop):
    """The wheelsets' x(t) = x0 + V·t and z = −0.1 mm as an FMPy input signal."""
    t = np.linspace(0.0, stop, 201)
    fields = [("time", np.float64)] + [(f"wheelset{k}.{c}", np.float64) for k in range(1, 5) for c in ["x", "z"]]
    signal = np.zeros(len(t), dtype=fields)
    signal["time"] = t
    for k in range(1, 5):
        signal[f"wheelset{k}.x"] = X0[k - 1] + SPEED * t
        signal[f"wheelset{k}.z"] = -1e-4
    return signal


def test_the_track_runs_alone_for_0_2_s_with_prescribed_kinematics(fmu):
    outputs = ["wheelset1.Fz", "wheelset1.left.Fz", "wheelset1.right.Fz", "wheelset4.Fz", "energy.external_work"]
    result = simulate_fmu(fmu, stop_time=0.2, step_size=1e-4, output_interval=1e-3, start_values=SHORT,
                          input=kinematics(0.2), output=outputs)
    assert result["time"][-1] == pytest.approx(0.2)
    fz = result["wheelset1.Fz"][1:]
    assert np.all(np.isfinite(fz)) and np.all(fz > 0), "the wheels pressed into the rails carry load throughout"
    assert np.allclose(fz, result["wheelset1.left.Fz"][1:] + result["wheelset1.right.Fz"][1:], rtol=1e-9)
    assert result["energy.external_work"][-1] > 0


def slave(fmu, name, unzipdir):
    """An initialised instance `name` of the short track, its FMU unpacked under `unzipdir`/`name`."""
    md = read_model_description(fmu)
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu, unzipdir=unzipdir / name), modelIdentifier="SlabTrack",
                  instanceName=name)
    s.instantiate()
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    s.setReal([vrs[n] for n in ["track.length", "heave.crest"]], [SHORT["track.length"], SHORT["heave.crest"]])
    s.setInteger([vrs["threads"]], [1])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    return s, vrs, outputs


def steps(s, vrs, outputs, first, count, h=1e-4):
    rows = []
    for n in range(first, first + count):
        t = n * h
        s.setReal([vrs[f"wheelset{k}.x"] for k in range(1, 5)], [x + SPEED * t for x in X0])
        s.setReal([vrs[f"wheelset{k}.z"] for k in range(1, 5)], [-1e-4] * 4)
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append(s.getReal(outputs))
    return np.array(rows)


def test_saved_states_continue_bitwise_in_the_same_and_in_a_fresh_instance(fmu, tmp_path):
    s, vrs, outputs = slave(fmu, "first", tmp_path)
    steps(s, vrs, outputs, 0, 10)
    state = s.getFMUstate()
    serialized = s.serializeFMUstate(state)
    first = steps(s, vrs, outputs, 10, 10)
    s.setFMUstate(state)
    again = steps(s, vrs, outputs, 10, 10)
    assert np.array_equal(first, again)
    fresh, _, _ = slave(fmu, "fresh", tmp_path)
    fresh.setFMUstate(fresh.deSerializeFMUstate(serialized))
    continued = steps(fresh, vrs, outputs, 10, 10)
    assert np.array_equal(first, continued)
    for x in (s, fresh):
        x.terminate()
        x.freeInstance()


def test_a_preload_cache_hit_gives_the_cold_start_run_bitwise(fmu, tmp_path):
    """Model-C with a preload cache: the second run reads the start state the first one wrote, and is the same run."""
    start = dict(SHORT, **{"variant": 3, "preload.cache": str(tmp_path)})
    outputs = ["wheelset1.Fz", "wheelset2.left.Fz_peak", "wheelset4.right.rail_z", "energy.stored"]
    runs = [simulate_fmu(fmu, stop_time=0.01, step_size=1e-4, output_interval=1e-4, start_values=start,
                         input=kinematics(0.01), output=outputs) for _ in range(2)]
    assert len(list(tmp_path.iterdir())) == 1, "the first run wrote one cache file"
    for name in outputs:
        assert np.array_equal(runs[0][name], runs[1][name]), name
