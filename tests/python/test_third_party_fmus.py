"""The master with FMUs it did not build: FMI 2.0 co-simulation FMUs written in Python and packaged by `pythonfmu`
(from the Python package registry) at test time.

- A clock, a gain and an integrator against closed forms under Jacobi and Gauss–Seidel.
- FMUs that return fmi2Discard (not terminated) and fmi2Fatal at a set time, and one that crashes the process in
  fmi2DoStep: the master names the component, the call and the time for the first two and keeps the rows before
  each, the crash's included. (pythonfmu turns a Python exception into fmi2Fatal and has no way to return
  fmi2Error; the master handles both alike, and its mock-slave tests cover Error.)
- A vehicle written in Python that fills the vehicle slot (`modelDescription/README.md`: 44 kinematics out, 24 wrench
  components in) — a car body on four wheelsets, vertical only — runs over our light track with only the SSP changed:
  the packaged `dist/systems/light_track.ssp` with the Python vehicle in place of `resources/CRH3Vehicle.fmu`. Its
  wheels carry its weight.

A pythonfmu FMU's library leaves the Python C API to its host: outside Python the master runs with
`LD_PRELOAD=<libpython>` and `PYTHONPATH` holding pythonfmu (`../shared/reference/fmi-notes.md`); without them it
says so (checked).
"""

import csv
import os
import pathlib
import shutil
import subprocess
import zipfile

import pytest

import pythonfmu_host

ROOT = pathlib.Path(__file__).resolve().parents[2]
LIGHT_SYSTEM = ROOT / "dist" / "systems" / "light_track.ssp"
H = 1e-3

CLOCK = '''
from pythonfmu import Fmi2Slave, Fmi2Causality, Real

class Clock(Fmi2Slave):
    """y = t at the end of each step."""
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.y = 0.0
        self.register_variable(Real("y", causality=Fmi2Causality.output))
    def do_step(self, current_time, step_size):
        self.y = current_time + step_size
        return True
'''

GAIN = '''
from pythonfmu import Fmi2Slave, Fmi2Causality, Fmi2Variability, Real

class Gain(Fmi2Slave):
    """y = k·u, computed in the step."""
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.k, self.u, self.y = 2.0, 0.0, 0.0
        self.register_variable(Real("k", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output))
    def do_step(self, current_time, step_size):
        self.y = self.k * self.u
        return True
'''

INTEGRATOR = '''
from pythonfmu import Fmi2Slave, Fmi2Causality, Real

class Integrator(Fmi2Slave):
    """x' = u with u held over the step (explicit Euler)."""
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u, self.x = 0.0, 0.0
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("x", causality=Fmi2Causality.output))
    def do_step(self, current_time, step_size):
        self.x += step_size * self.u
        return True
'''

FAULTY = '''
from pythonfmu import Fmi2Slave, Fmi2Causality, Fmi2Variability, Integer, Real

class Faulty(Fmi2Slave):
    """y = t; from fail_at on, mode 0 returns Discard, 1 raises (fmi2Fatal in pythonfmu), 2 crashes the process."""
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.y, self.fail_at, self.mode = 0.0, 0.0105, 0
        self.register_variable(Real("y", causality=Fmi2Causality.output))
        self.register_variable(Real("fail_at", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.tunable))
        self.register_variable(Integer("mode", causality=Fmi2Causality.parameter,
                                       variability=Fmi2Variability.tunable))
    def do_step(self, current_time, step_size):
        if current_time + step_size > self.fail_at:
            if self.mode == 0:
                return False
            if self.mode == 1:
                raise RuntimeError("the model gave up")
            import ctypes
            ctypes.string_at(0)
        self.y = current_time + step_size
        return True
'''



@pytest.fixture(scope="module")
def master():
    subprocess.run(["cargo", "build", "--quiet", "-p", "master"], cwd=ROOT, check=True)
    return ROOT / "target" / "debug" / "master"


@pytest.fixture(scope="module")
def host_env():
    return pythonfmu_host.host_env()


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    out = tmp_path_factory.mktemp("fmus")
    built = {}
    for name, source in [("Clock", CLOCK), ("Gain", GAIN), ("Integrator", INTEGRATOR), ("Faulty", FAULTY),
                         ("SlotVehicle", pythonfmu_host.SLOT_VEHICLE)]:
        built[name] = pythonfmu_host.build(name, source, out)
    return built


def package(directory, components, connections, parameters=""):
    """An unpacked SSP system in `directory`: components (name, FMU path), connections (a.x, b.u)."""
    (directory / "resources").mkdir(parents=True, exist_ok=True)
    elements = ""
    for name, fmu in components:
        shutil.copy(fmu, directory / "resources" / fmu.name)
        elements += f'      <ssd:Component name="{name}" source="resources/{fmu.name}"/>\n'
    links = ""
    for start, end in connections:
        (a, x), (b, u) = start.split(".", 1), end.split(".", 1)
        links += (f'      <ssd:Connection startElement="{a}" startConnector="{x}" endElement="{b}" '
                  f'endConnector="{u}"/>\n')
    (directory / "SystemStructure.ssd").write_text(f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="t">
  <ssd:System name="s">
    {parameters}
    <ssd:Elements>
{elements}    </ssd:Elements>
    <ssd:Connections>
{links}    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
""")
    return directory


def run(master, env, system, *args):
    return subprocess.run([str(master), "run", str(system), *args], capture_output=True, text=True, env=env)


def rows(path):
    with open(path) as f:
        r = list(csv.reader(f))
    return r[0], [[float(x) for x in row] for row in r[1:]]


@pytest.mark.parametrize("algorithm", ["jacobi", "gauss-seidel"])
def test_a_clock_a_gain_and_an_integrator_match_their_closed_forms(master, host_env, fmus, tmp_path, algorithm):
    # The integrator listed first: Gauss–Seidel must order clock, gain, integrator from the connections.
    system = package(tmp_path / "chain", [("integrator", fmus["Integrator"]), ("gain", fmus["Gain"]),
                                          ("clock", fmus["Clock"])],
                     [("clock.y", "gain.u"), ("gain.y", "integrator.u")])
    out = tmp_path / "chain.csv"
    r = run(master, host_env, system, "--algorithm", algorithm, "--step", str(H), "--stop-time", "0.1",
            "--record", "integrator.x", "--output", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    header, values = rows(out)
    assert header == ["time [s]", "integrator.x [1]"]
    n = 100
    assert len(values) == n + 1 and values[-1][0] == 0.1
    # Jacobi: the gain sees the clock's output of the previous point, the integrator the gain's: x_N = h²(N-1)(N-2).
    # Gauss–Seidel: each sees this step's output: u_n = 2 t_(n+1), x_N = h² N(N+1).
    expected = H * H * ((n - 1) * (n - 2) if algorithm == "jacobi" else n * (n + 1))
    assert abs(values[-1][1] - expected) <= 1e-12 * expected, (values[-1][1], expected)


@pytest.mark.parametrize("mode, status", [(0, "Discard"), (1, "Fatal")])
def test_a_discard_or_a_fatal_names_the_component_and_the_time_and_keeps_the_rows(master, host_env, fmus, tmp_path,
                                                                                   mode, status):
    system = package(tmp_path / f"faulty{mode}", [("faulty", fmus["Faulty"])], [])
    out = tmp_path / f"faulty{mode}.csv"
    r = run(master, host_env, system, "--step", str(H), "--stop-time", "0.05", "-p", f"faulty.mode={mode}",
            "--output", str(out))
    assert r.returncode != 0
    assert "fmi2DoStep failed at t = 0.01 s" in r.stderr and f"faulty: {status}" in r.stderr, r.stderr
    if status == "Fatal":
        assert "the model gave up" in r.stderr, "the FMU's own log is shown"
    _, values = rows(out)
    assert len(values) == 11 and values[-1] == [0.01, 0.01], values[-3:]
    assert out.with_suffix(".csv.incomplete").exists()


def test_an_fmu_that_crashes_the_process_leaves_the_rows_before_it(master, host_env, fmus, tmp_path):
    system = package(tmp_path / "crash", [("faulty", fmus["Faulty"])], [])
    out = tmp_path / "crash.csv"
    # A killed process cannot remove the FMUs it unpacked: let it unpack them under this test's directory.
    env = {**host_env, "TMPDIR": str(tmp_path)}
    r = run(master, env, system, "--step", str(H), "--stop-time", "0.05", "-p", "faulty.mode=2",
            "--output", str(out))
    assert r.returncode < 0 or r.returncode > 128, "killed by a signal"
    _, values = rows(out)
    assert len(values) == 11 and values[-1] == [0.01, 0.01], values[-3:]


def test_without_the_python_runtime_the_master_says_what_it_needs(master, fmus, tmp_path):
    system = package(tmp_path / "nopython", [("clock", fmus["Clock"])], [])
    env = {k: v for k, v in os.environ.items() if k not in ("LD_PRELOAD", "PYTHONPATH")}
    r = run(master, env, system, "--stop-time", "0.01", "--output", str(tmp_path / "n.csv"))
    assert r.returncode != 0 and "LD_PRELOAD" in r.stderr and "libpython" in r.stderr, r.stderr


def test_a_python_vehicle_fills_the_vehicle_slot_over_our_track_with_only_the_ssp_changed(master, host_env, fmus,
                                                                                          tmp_path):
    assert LIGHT_SYSTEM.exists(), f"{LIGHT_SYSTEM} is missing: run `cargo xtask dist` first"
    system = tmp_path / "py_vehicle_light_track.ssp"
    with zipfile.ZipFile(LIGHT_SYSTEM) as src, zipfile.ZipFile(system, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "resources/CRH3Vehicle.fmu":
                data = fmus["SlotVehicle"].read_bytes()
            dst.writestr(item, data)
    out = tmp_path / "py_vehicle.csv"
    record = [f"track.wheelset{k}.Fz" for k in range(1, 5)] + ["vehicle.wheelset1.z", "vehicle.wheelset1.x"]
    args = ["--step", "1e-4", "--stop-time", "0.3", "--output", str(out)]
    for name in record:
        args += ["--record", name]
    r = run(master, host_env, system, *args)
    assert r.returncode == 0, r.stdout + r.stderr
    header, values = rows(out)
    # pythonfmu declares no units: the vehicle's columns are dimensionless in the file, the track's in N.
    assert header[1:] == [f"{n} [{'N' if n.startswith('track') else '1'}]" for n in record], header
    last = [row for row in values if row[0] >= 0.2]
    weight = (40000.0 + 4 * 2000.0) * 9.81
    carried = sum(sum(row[1:5]) for row in last) / len(last)
    assert abs(carried - weight) <= 0.01 * weight, f"the wheels carry {carried:.1f} N of {weight:.1f} N"
    # The Python vehicle's positions reached the track: wheelset 1 moved at 83.33 m/s from 25 m.
    assert abs(values[-1][6] - (25.0 + 83.33 * 0.3)) < 1e-9
