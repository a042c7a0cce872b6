"""Tests of the FMI 2.0 co-simulation FMU with FMPy: validation, a simulation, equality with
`hydrostrut simulate` on the same input, independent instances, and errors for bad calls."""

import csv
import math
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description, extract, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[3]


def cli():
    path = os.environ.get("HYDROSTRUT_BIN", str(ROOT / "target" / "release" / "hydrostrut"))
    if not os.path.exists(path):
        pytest.fail(f"the hydrostrut binary is not built at {path}")
    return path


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu")
    path = d / "strut.fmu"
    subprocess.run([cli(), "fmu", "--output", str(path)], check=True)
    return path


def inputs(n=1501, dt=1e-3):
    t = np.arange(n) * dt
    w = 2 * math.pi * 1.5
    x = -0.05 * np.sin(w * t)
    v = -0.05 * w * np.cos(w * t)
    return t, x, v, np.full_like(t, 0.6), np.full_like(t, 0.9)


def cli_run(tmp, t, x, v, i1, i2, layout="full"):
    inp = tmp / "in.csv"
    with open(inp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "displacement_m", "velocity_m_s", "current_1_a", "current_2_a"])
        for row in zip(t, x, v, i1, i2):
            w.writerow([repr(float(c)) for c in row])
    cfg = tmp / f"{layout}.toml"
    cfg.write_text(subprocess.run([cli(), "config", "--layout", layout], check=True, capture_output=True, text=True).stdout)
    out = tmp / "out.csv"
    subprocess.run([cli(), "simulate", "--config", str(cfg), "--input", str(inp), "--output", str(out)], check=True)
    with open(out) as f:
        return list(csv.DictReader(f))


class Driver:
    """Steps an FMU instance in a standard master's call order: the inputs at t_k, then
    doStep(t_k, h)."""

    def __init__(self, fmu_path, unzipdir, name):
        md = read_model_description(str(fmu_path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.outputs = [v.name for v in md.modelVariables if v.causality == "output"]
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate()

    def set_inputs(self, x, v, i1, i2):
        names = ["displacement_m", "velocity_m_s", "current_1_a", "current_2_a"]
        # a single-layout FMU has no valve 2 input
        pairs = [(self.vr[n], float(value)) for n, value in zip(names, (x, v, i1, i2)) if n in self.vr]
        self.slave.setReal([p[0] for p in pairs], [p[1] for p in pairs])

    def get(self):
        return dict(zip(self.outputs, self.slave.getReal([self.vr[n] for n in self.outputs])))

    def run(self, t, x, v, i1, i2):
        s = self.slave
        s.setupExperiment(startTime=float(t[0]))
        s.enterInitializationMode()
        self.set_inputs(x[0], v[0], i1[0], i2[0])
        s.exitInitializationMode()
        rows = [self.get()]
        for k in range(1, len(t)):
            self.set_inputs(x[k - 1], v[k - 1], i1[k - 1], i2[k - 1])
            s.doStep(currentCommunicationPoint=float(t[k - 1]), communicationStepSize=float(t[k] - t[k - 1]))
            rows.append(self.get())
        return rows


@pytest.fixture(scope="module")
def fmus(tmp_path_factory, fmu):
    """The FMU of each layout."""
    d = tmp_path_factory.mktemp("single")
    cfg = d / "single.toml"
    cfg.write_text(subprocess.run([cli(), "config", "--layout", "single"], check=True, capture_output=True, text=True).stdout)
    single = d / "single.fmu"
    subprocess.run([cli(), "fmu", "--config", str(cfg), "--output", str(single)], check=True)
    return {"single": single, "full": fmu}


def force_deviation(got, expected):
    """Largest |force - expected| relative to the expected force range."""
    want = np.array([float(r["force_n"]) for r in expected])
    got = np.asarray(got, dtype=float)
    assert len(got) == len(want)
    return float(np.max(np.abs(got - want)) / np.ptp(want))


def test_the_fmu_validates(fmu):
    assert validate_fmu(str(fmu)) == []
    import zipfile
    names = zipfile.ZipFile(fmu).namelist()
    for f in ["modelDescription.xml", "binaries/linux64/hydrostrut_fmu.so", "resources/config.toml", "resources/valve_1_map.csv", "resources/valve_2_map.csv", "resources/friction.csv"]:
        assert f in names, f
    md = read_model_description(str(fmu))
    units = {v.name: v.unit for v in md.modelVariables}
    assert units["force_n"] == "N" and units["accumulator_1.charge_pressure_pa"] == "Pa"
    assert len(md.outputs) == len([v for v in md.modelVariables if v.causality == "output"])
    # bounds where the FMU enforces them, base units, and the metadata
    by_name = {v.name: v for v in md.modelVariables}
    assert by_name["current_1_a"].min == "0.0" or float(by_name["current_1_a"].min) == 0.0
    # the currents' upper bound is the parameter valve_N.max_current_a, which an importer may
    # change: no stale static max, the description names it
    assert by_name["current_2_a"].max is None
    assert "valve_2.max_current_a" in by_name["current_2_a"].description
    k = [u for u in md.unitDefinitions if u.name == "m3/(s Pa)"][0]
    assert (k.baseUnit.kg, k.baseUnit.m, k.baseUnit.s) == (-1, 4, 1)
    assert float(by_name["accumulator_1.ambient_temperature_k"].min) == 200.0
    assert md.coSimulation.canInterpolateInputs
    assert md.version and md.license and md.author and md.generationDateAndTime
    pa = [u for u in md.unitDefinitions if u.name == "Pa"][0]
    assert (pa.baseUnit.kg, pa.baseUnit.m, pa.baseUnit.s) == (1, -1, -2)
    # whole numbers are Integer variables, with the table's bound
    n = by_name["flow_split.paper_max_evaluations"]
    assert n.type == "Integer" and n.start == "500" and int(n.min) == 1, (n.type, n.start, n.min)
    assert all(v.type == "Real" for v in md.modelVariables if v.name != n.name)


def test_an_integer_parameter_is_set_as_one(fmu, tmp_path):
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(str(fmu), str(tmp_path / "x"))
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="int")
    s.instantiate()
    n = vr["flow_split.paper_max_evaluations"]
    assert s.getInteger([n]) == [500]
    s.setInteger([n], [40])
    assert s.getInteger([n]) == [40]
    with pytest.raises(FMICallException):
        s.getReal([n])
    s.setInteger([n], [0])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.exitInitializationMode()  # 0 evaluations is outside the bound (at least 1)
    s.freeInstance()
    # and simulate_fmu passes it as an Integer start value
    t, x, v, i1, i2 = inputs(n=101)
    signals = np.array(list(zip(t, x, v, i1, i2)), dtype=[("time", float), ("displacement_m", float), ("velocity_m_s", float), ("current_1_a", float), ("current_2_a", float)])
    r = simulate_fmu(str(fmu), start_time=0.0, stop_time=0.1, step_size=1e-3, input=signals, start_values={"flow_split.paper_max_evaluations": 40}, output=["force_n"])
    assert np.all(np.isfinite(r["force_n"]))


def test_a_single_layout_fmu_has_no_valve_2(fmus):
    md = read_model_description(str(fmus["single"]))
    names = {v.name for v in md.modelVariables}
    assert "current_1_a" in names and "current_2_a" not in names
    assert not any(n.startswith("flow_split.") or n.startswith("accumulator_2.") for n in names)
    assert validate_fmu(str(fmus["single"])) == []


def test_fmpy_simulates_it(fmu):
    t, x, v, i1, i2 = inputs(n=501)
    signals = np.array(list(zip(t, x, v, i1, i2)), dtype=[("time", float), ("displacement_m", float), ("velocity_m_s", float), ("current_1_a", float), ("current_2_a", float)])
    r = simulate_fmu(str(fmu), start_time=0.0, stop_time=0.5, step_size=1e-3, input=signals, output=["force_n", "p_strut_pa", "equilibrium_error_pa"])
    assert len(r) > 400
    assert np.all(np.isfinite(r["force_n"])) and np.all(r["force_n"] < 0)
    assert r["equilibrium_error_pa"].max() <= 0.1


@pytest.mark.parametrize("layout", ["single", "full"])
def test_a_standard_master_gets_the_force_of_hydrostrut_simulate(fmus, tmp_path, layout):
    # FMU2Slave driven in the standard order: inputs at t_k, then doStep(t_k, h)
    t, x, v, i1, i2 = inputs()
    if layout == "single":
        i2 = np.zeros_like(t)
    expected = cli_run(tmp_path, t, x, v, i1, i2, layout)
    unzipdir = extract(str(fmus[layout]))
    try:
        d = Driver(fmus[layout], unzipdir, "a")
        rows = d.run(t, x, v, i1, i2)
        d.slave.terminate()
        d.slave.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    deviation = force_deviation([r["force_n"] for r in rows], expected)
    assert deviation <= 1e-3, deviation


@pytest.mark.parametrize("layout", ["single", "full"])
def test_simulate_fmu_gets_the_force_of_hydrostrut_simulate(fmus, tmp_path, layout):
    # exactly as the README shows: FMPy's simulate_fmu with its default input handling
    t, x, v, i1, i2 = inputs()
    if layout == "single":
        i2 = np.zeros_like(t)
    expected = cli_run(tmp_path, t, x, v, i1, i2, layout)
    columns = [t, x, v, i1] + ([i2] if layout == "full" else [])
    names = ["time", "displacement_m", "velocity_m_s", "current_1_a", "current_2_a"][: len(columns)]
    signals = np.array(list(zip(*columns)), dtype=[(n, float) for n in names])
    r = simulate_fmu(str(fmus[layout]), start_time=0.0, stop_time=float(t[-1]), step_size=1e-3, output_interval=1e-3, input=signals, output=["force_n"])
    assert np.allclose(r["time"], t, atol=1e-9), (len(r["time"]), len(t))
    deviation = force_deviation(r["force_n"], expected)
    assert deviation <= 1e-3, deviation


def test_instances_are_independent(fmu, tmp_path):
    t, x, v, i1, i2 = inputs(n=301)
    unzipdir = extract(str(fmu))
    try:
        a = Driver(fmu, unzipdir, "a")
        b = Driver(fmu, unzipdir, "b")
        for d in (a, b):
            d.slave.setupExperiment(startTime=0.0)
            d.slave.enterInitializationMode()
        a.set_inputs(x[0], v[0], i1[0], i2[0])
        b.set_inputs(0.0, 0.0, 0.0, 1.5)
        a.slave.exitInitializationMode()
        b.slave.exitInitializationMode()
        fa, fb = [], []
        for k in range(1, len(t)):
            h = float(t[k] - t[k - 1])
            a.set_inputs(x[k - 1], v[k - 1], i1[k - 1], i2[k - 1])
            a.slave.doStep(float(t[k - 1]), h)
            fa.append(a.get()["force_n"])
            b.slave.doStep(float(t[k - 1]), h)
            fb.append(b.get()["force_n"])
        # b stands still: its force stays constant (up to heat exchange); a oscillates
        assert np.ptp(fb) < 1.0 < np.ptp(fa)
        # a alone gives the same forces as a beside b
        c = Driver(fmu, unzipdir, "c")
        alone = [r["force_n"] for r in c.run(t, x, v, i1, i2)][1:]
        assert alone == fa
        for d in (a, b, c):
            d.slave.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


def test_bad_calls_return_errors(fmu):
    unzipdir = extract(str(fmu))
    try:
        d = Driver(fmu, unzipdir, "bad")
        with pytest.raises(FMICallException):
            d.slave.doStep(0.0, 1e-3)  # before initialisation
        d.slave.setupExperiment(startTime=0.0)
        d.slave.enterInitializationMode()
        d.slave.exitInitializationMode()
        with pytest.raises(FMICallException):
            d.slave.doStep(0.0, -1e-3)  # negative step
        with pytest.raises(FMICallException):
            d.slave.setReal([d.vr["accumulator_1.charge_volume_m3"]], [1e-4])  # parameter after init
        with pytest.raises(FMICallException):
            d.slave.setReal([d.vr["force_n"]], [0.0])  # an output
        with pytest.raises(FMICallException):
            d.slave.getReal([999999])  # unknown value reference
        d.slave.freeInstance()
        # a parameter set before initialisation takes effect
        e = Driver(fmu, unzipdir, "param")
        e.slave.setupExperiment(startTime=0.0)
        e.slave.enterInitializationMode()
        e.slave.setReal([e.vr["accumulator_1.charge_pressure_pa"], e.vr["accumulator_2.charge_pressure_pa"]], [5e6, 5e6])
        e.slave.exitInitializationMode()
        assert e.get()["p_gas_1_pa"] > 4.9e6
        e.slave.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
