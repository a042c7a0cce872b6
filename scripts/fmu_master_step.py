"""The FMU's force error against the master's communication step, with and without input
derivatives: the README's table. A standard master's call order (inputs at t_k, then
doStep(t_k, h)) on a 1.5 Hz, 50 mm sine with 0.6 A / 0.9 A, against `hydrostrut simulate` of the
same sine on a 0.1 ms grid; the error is the largest |F - F_ref| over the run relative to the
force's range.

    .venv/bin/python scripts/fmu_master_step.py [target/release/hydrostrut]

Needs FMPy (the test venv has it: bash scripts/test.sh makes it).
"""
import csv
import math
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[1]
BIN = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "target" / "release" / "hydrostrut")
W = 2 * math.pi * 1.5
A = 0.05
DURATION = 1.0


def x_of(t):
    return -A * np.sin(W * t)


def v_of(t):
    return -A * W * np.cos(W * t)


def a_of(t):
    return A * W * W * np.sin(W * t)


def j_of(t):
    return A * W**3 * np.cos(W * t)


def reference(tmp):
    """hydrostrut simulate on a 0.1 ms grid: time and force."""
    t = np.arange(0, round(DURATION / 1e-4) + 1) * 1e-4
    inp = tmp / "ref_in.csv"
    with open(inp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "displacement_m", "velocity_m_s", "current_1_a", "current_2_a"])
        for row in zip(t, x_of(t), v_of(t), np.full_like(t, 0.6), np.full_like(t, 0.9)):
            w.writerow([repr(float(c)) for c in row])
    cfg = tmp / "full.toml"
    cfg.write_text(subprocess.run([BIN, "config", "--layout", "full"], check=True, capture_output=True, text=True).stdout)
    out = tmp / "ref_out.csv"
    subprocess.run([BIN, "simulate", "--config", str(cfg), "--input", str(inp), "--output", str(out)], check=True, capture_output=True)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    return np.array([float(r["time_s"]) for r in rows]), np.array([float(r["force_n"]) for r in rows])


def master(fmu, unzip, h, derivatives):
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="m")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    ins = [vr["displacement_m"], vr["velocity_m_s"], vr["current_1_a"], vr["current_2_a"]]
    s.setReal(ins, [float(x_of(0.0)), float(v_of(0.0)), 0.6, 0.9])
    s.exitInitializationMode()
    n = round(DURATION / h)
    t_out, f_out = [0.0], [s.getReal([vr["force_n"]])[0]]
    for k in range(n):
        t = k * h
        s.setReal(ins, [float(x_of(t)), float(v_of(t)), 0.6, 0.9])
        if derivatives:
            xv = [vr["displacement_m"], vr["displacement_m"], vr["velocity_m_s"], vr["velocity_m_s"]]
            s.setRealInputDerivatives(xv, [1, 2, 1, 2], [float(v_of(t)), float(a_of(t)), float(a_of(t)), float(j_of(t))])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t_out.append((k + 1) * h)
        f_out.append(s.getReal([vr["force_n"]])[0])
    s.terminate()
    s.freeInstance()
    return np.array(t_out), np.array(f_out)


def main():
    with tempfile.TemporaryDirectory() as d:
        tmp = pathlib.Path(d)
        fmu = tmp / "strut.fmu"
        subprocess.run([BIN, "fmu", "--output", str(fmu)], check=True, capture_output=True)
        unzip = extract(str(fmu))
        t_ref, f_ref = reference(tmp)
        span = np.ptp(f_ref)
        print("| master step | force error without derivatives | with derivatives (orders 1 and 2) |")
        print("|---|---|---|")
        for h in (1e-3, 2e-3, 5e-3, 1e-2):
            errs = []
            for der in (False, True):
                t, f = master(fmu, unzip, h, der)
                ref = np.interp(t, t_ref, f_ref)
                errs.append(float(np.max(np.abs(f - ref)) / span))
            print(f"| {h * 1e3:g} ms | {errs[0]:.1e} | {errs[1]:.1e} |")


if __name__ == "__main__":
    main()
