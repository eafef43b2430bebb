"""A nested SSP system in FMPy's `simulate_ssp` and in the master: the same numbers as the flat system.

The test writes a nested version of the packaged light-track system (`dist/systems/light_track.ssp`): the vehicle
moves into a subsystem `train` whose connectors mirror the vehicle's, so every signal between the vehicle and the
track passes through a system connector on its way, and the parameter bindings name the vehicle by its path
(`train.vehicle.x0`, here 40 m instead of the flat system's 25 m, which the flat run is given by `-p`). The rails are
the system's Winkler rails: under FMPy's first step every wheelset stands at x = 0, where the four wheelsets ride on
one rail point (docs/fmpy-conventions.md). FMPy validates the file against the SSP 1.0 schema, traces each connection back through the
subsystem's connectors and names results by connector path; the master flattens the tree the same way
(`master/src/ssp/flatten.rs`). With `--fmpy-compatible` both must give FMPy's numbers bit for bit, and the nested
system must give what the flat one gives.
"""

import copy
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
FLAT = ROOT / "dist" / "systems" / "light_track.ssp"
STEP = 1e-4
STOP = 0.02
X0 = 40.0  # the nested system's binding of the vehicle's start position [m] (the FMU's default and the flat system's: 25)
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
SSD = "{%s}" % NS["ssd"]
COLUMNS = ["track.wheelset1.Fz", "track.wheelset4.Fy", "track.wheelset2.Mx", "vehicle.wheelset1.x", "vehicle.wheelset1.z",
           "vehicle.wheelset4.vz", "vehicle.wheelset2.roll"]

for prefix, uri in NS.items():
    ET.register_namespace(prefix, uri)


@pytest.fixture(scope="module")
def master():
    assert FLAT.exists(), f"{FLAT} is missing: run `cargo xtask dist` first"
    subprocess.run(["cargo", "build", "--quiet", "-p", "master"], cwd=ROOT, check=True)
    return ROOT / "target" / "debug" / "master"


def nest(ssd: bytes) -> bytes:
    """The flat SSD with the vehicle moved into subsystem `train` behind mirror connectors."""
    root = ET.fromstring(ssd)
    system = root.find("ssd:System", NS)
    elements = system.find("ssd:Elements", NS)
    vehicle = next(c for c in elements if c.get("name") == "vehicle")
    elements.remove(vehicle)
    train = ET.Element(f"{SSD}System", name="train")
    train.append(copy.deepcopy(vehicle.find("ssd:Connectors", NS)))
    ET.SubElement(train, f"{SSD}Elements").append(vehicle)
    inner = ET.SubElement(train, f"{SSD}Connections")
    for c in vehicle.find("ssd:Connectors", NS):
        name = c.get("name")
        if c.get("kind") == "output":
            ET.SubElement(inner, f"{SSD}Connection", startElement="vehicle", startConnector=name, endConnector=name)
        else:
            ET.SubElement(inner, f"{SSD}Connection", startConnector=name, endElement="vehicle", endConnector=name)
    elements.insert(0, train)
    for c in system.find("ssd:Connections", NS):
        for end in ("startElement", "endElement"):
            if c.get(end) == "vehicle":
                c.set(end, "train")
    for p in system.iter("{%s}Parameter" % NS["ssv"]):
        if p.get("name").startswith("vehicle."):
            p.set("name", "train." + p.get("name"))
        if p.get("name") == "train.vehicle.x0":
            (value,) = list(p)
            value.set("value", str(X0))
    return ET.tostring(root, xml_declaration=True, encoding="UTF-8")


@pytest.fixture(scope="module")
def nested(tmp_path_factory):
    path = tmp_path_factory.mktemp("nested") / "light_track_nested.ssp"
    with zipfile.ZipFile(FLAT) as source, zipfile.ZipFile(path, "w") as target:
        for item in source.infolist():
            data = source.read(item)
            target.writestr(item, nest(data) if item.filename == "SystemStructure.ssd" else data)
    return path


def bound_parameters(system):
    """The SSD's inline parameter values as FMPy's `parameter_set` (FMPy 0.3.32 does not apply bindings itself)."""
    with zipfile.ZipFile(system) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    parameters = []
    for p in root.iter("{%s}Parameter" % NS["ssv"]):
        (value,) = list(p)
        text = value.get("value")
        parameters.append(SimpleNamespace(name=p.get("name"), value=int(text) if value.tag.endswith("Integer")
                                          else float(text)))
    return SimpleNamespace(parameters=parameters)


def run_master(master, system, columns, output, *parameters):
    return run_fmpy_compatible(master, system, STEP, STOP, columns, output, parameters)


def in_train(name):
    return "train." + name if name.startswith("vehicle.") else name


def test_the_nested_system_passes_fmpys_schema_check_and_the_masters(master, nested):
    check = subprocess.run([str(master), "check", str(nested)], capture_output=True, text=True)
    assert check.returncode == 0, check.stdout + check.stderr
    inspect = subprocess.run([str(master), "inspect", str(nested)], capture_output=True, text=True)
    assert inspect.returncode == 0, inspect.stdout + inspect.stderr
    assert "train" in inspect.stdout and "train.vehicle" in inspect.stdout, inspect.stdout


def test_fmpy_and_the_master_agree_on_the_nested_system_and_it_equals_the_flat_one(master, nested, tmp_path):
    parameters = bound_parameters(nested)
    assert {"train.vehicle.speed", "train.vehicle.x0", "track.rails"} <= {p.name for p in parameters.parameters}
    assert next(p.value for p in parameters.parameters if p.name == "track.rails") == 1, "Winkler rails"
    fmpy = simulate_ssp(str(nested), stop_time=STOP, step_size=STEP, parameter_set=parameters)
    ours = run_master(master, nested, [in_train(c) for c in COLUMNS], tmp_path / "nested.csv")
    flat = run_master(master, FLAT, COLUMNS, tmp_path / "flat.csv", f"vehicle.x0={X0}")
    # FMPy accumulates the time (`while time < stop_time`): 0.02 s of 1e-4 s steps is 201 steps there, and so here.
    assert len(ours["time"]) == len(fmpy) == len(flat["time"]) >= round(STOP / STEP)
    assert np.array_equal(ours["time"], fmpy["time"])
    for name in COLUMNS:
        nested_name = in_train(name)
        assert np.array_equal(ours[nested_name], fmpy[nested_name]), f"{nested_name}: the master differs from FMPy"
        assert np.array_equal(ours[nested_name], flat[name]), f"{nested_name}: the nested run differs from the flat one"
    # The coupling acted through the subsystem's connectors: from FMPy's zero start (the wheelsets on one rail point)
    # the wheel meets the Winkler rail and the force rises to tens of kilonewtons.
    fz = fmpy["track.wheelset1.Fz"]
    assert fz[0] == 0.0 and fz.max() > 1e4 and np.all(np.isfinite(fz)), fz
    # The bindings reached the vehicle through its path: from the second step on it is at the bound position.
    x = ours["train.vehicle.wheelset1.x"]
    assert X0 < x[1] < X0 + 0.1, x[:3]
