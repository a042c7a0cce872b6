"""Tests of the Python bindings: physics values, stepper against whole-run simulation, and
equality with the `hydrostrut simulate` command on the same input."""

import csv
import math
import os
import pathlib
import subprocess
import threading

import numpy as np
import pytest

import hydrostrut

ROOT = pathlib.Path(__file__).resolve().parents[3]


def cli():
    path = os.environ.get("HYDROSTRUT_BIN", str(ROOT / "target" / "release" / "hydrostrut"))
    if not os.path.exists(path):
        pytest.fail(f"the hydrostrut binary is not built at {path} (cargo build --release -p hydrostrut-cli)")
    return path


def sine(n=2001, dt=1e-3, f=1.5, a=0.05):
    t = np.arange(n) * dt
    w = 2 * math.pi * f
    return t, -a * np.sin(w * t), -a * w * np.cos(w * t)


def test_gas_matches_the_reference_values():
    g = hydrostrut.gas(293.15, density_kg_m3=100.0)
    assert abs(g["pressure_pa"] / 8.68087e6 - 1) < 0.006
    assert abs(g["cv_j_kg_k"] / 763.31 - 1) < 0.015
    assert g["dp_dt_pa_k"] > 0
    same = hydrostrut.gas(293.15, specific_volume_m3_kg=0.01)
    assert same["pressure_pa"] == g["pressure_pa"]
    with pytest.raises(hydrostrut.HydrostrutError, match="temperature"):
        hydrostrut.gas(-1.0, density_kg_m3=100.0)


def test_configuration_as_dict_and_errors_as_exceptions():
    cfg = hydrostrut.default_config("full")
    assert cfg["layout"] == "full" and cfg["valve_2"]["normally"] == "closed"
    cfg["accumulator_2"]["charge_volume_m3"] = -1.0
    with pytest.raises(hydrostrut.HydrostrutError, match="accumulator_2.charge_volume_m3"):
        hydrostrut.Strut(cfg)
    bad = hydrostrut.default_config()
    bad["oil"]["viscosity_pa_s"] = 0.04
    with pytest.raises(hydrostrut.HydrostrutError, match="viscosity_pa_s"):
        hydrostrut.Strut(bad)
    s = hydrostrut.Strut()
    with pytest.raises(hydrostrut.HydrostrutError, match="start"):
        s.step(1e-3, 0.0, 0.0)
    s.start()
    with pytest.raises(hydrostrut.HydrostrutError, match="current"):
        s.step(1e-3, 0.0, 0.0, current_1_a=2.0)


def test_finite_inputs_that_overflow_the_model_raise_instead_of_returning_inf():
    t = np.arange(5) * 1e-3
    v = np.array([0.0, -1e308, 0.0, 0.0, 0.0])
    with pytest.raises(hydrostrut.HydrostrutError, match=r"t = 0.001 s: .* is not finite"):
        hydrostrut.Strut().simulate(t, np.zeros(5), 0.0, velocity_m_s=v)


def test_doubtful_data_give_a_warning_and_the_default_none():
    import warnings
    cfg = hydrostrut.default_config()
    cfg["valve_1"]["map_method"] = "thin_plate"
    with pytest.warns(UserWarning, match="less damping at more current"):
        hydrostrut.Strut(cfg)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        hydrostrut.Strut()  # the default map (pchip) is monotone in current


def test_every_configuration_field_is_in_the_parameter_table():
    table = {(p["section"], p["key"]): p for p in hydrostrut.parameter_table()}
    cfg = hydrostrut.default_config("full")
    for section, value in cfg.items():
        if isinstance(value, dict):
            for key in value:
                assert (section, key) in table, f"{section}.{key}"
        else:
            assert ("", section) in table, section
    p = table[("accumulator_1", "charge_pressure_pa")]
    assert p["unit"] == "Pa" and p["min"] == 0.0 and p["kind"] == "real"
    assert table[("flow_split", "paper_max_evaluations")]["kind"] == "integer"


def test_stepper_equals_whole_run_simulation():
    t, x, v = sine()
    i1 = np.full_like(t, 0.6)
    i2 = np.full_like(t, 0.9)
    s = hydrostrut.Strut(layout="full")
    run = s.simulate(t, x, i1, velocity_m_s=v, current_2_a=i2)
    first = s.start(x[0], v[0], i1[0], i2[0], t[0])
    forces = [first["force_n"]]
    for k in range(1, len(t)):
        forces.append(s.step(t[k] - t[k - 1], x[k], v[k], i1[k], i2[k])["force_n"])
    assert np.array_equal(np.array(forces), run["force_n"])
    assert run["equilibrium_error_pa"].max() <= 0.1
    assert set(s.columns) == set(run)


def test_simulation_releases_the_gil_and_threads_agree():
    t, x, v = sine(n=20001)
    s = hydrostrut.Strut(layout="full")
    expected = s.simulate(t, x, np.full_like(t, 0.3), velocity_m_s=v, current_2_a=np.full_like(t, 1.2))["force_n"]
    results = [None] * 4

    def work(k):
        results[k] = s.simulate(t, x, np.full_like(t, 0.3), velocity_m_s=v, current_2_a=np.full_like(t, 1.2))["force_n"]

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for r in results:
        assert np.array_equal(r, expected)


@pytest.mark.parametrize("layout", ["single", "full"])
def test_results_equal_the_cli(tmp_path, layout):
    t, x, v = sine()
    i1 = np.full_like(t, 0.6)
    i2 = np.full_like(t, 0.9)
    inp = tmp_path / "in.csv"
    with open(inp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "displacement_m", "velocity_m_s", "current_1_a", "current_2_a"])
        for row in zip(t, x, v, i1, i2):
            w.writerow([repr(float(c)) for c in row])
    cfg = tmp_path / "c.toml"
    cfg.write_text(subprocess.run([cli(), "config", "--layout", layout], check=True, capture_output=True, text=True).stdout)
    out = tmp_path / "out.csv"
    subprocess.run([cli(), "simulate", "--config", str(cfg), "--input", str(inp), "--output", str(out)], check=True, capture_output=True)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    py = hydrostrut.Strut(cfg).simulate(t, x, i1, velocity_m_s=v, current_2_a=i2 if layout == "full" else None)
    assert list(rows[0].keys()) == hydrostrut.Strut(cfg).columns
    for name, values in py.items():
        cli_values = np.array([float(r[name]) for r in rows])
        scale = np.maximum(np.abs(cli_values), 1e-300)
        assert np.all(np.abs(values - cli_values) <= 1e-9 * scale + 1e-300), name


def test_a_described_circuit_of_three_branches_from_a_dict_writes_its_third_branch():
    cfg = hydrostrut.default_config("circuit")  # the 4S4, element by element
    assert [b["name"] for b in cfg["branch"]] == ["stiff", "soft"]
    cfg["accumulator_3"] = dict(cfg["accumulator_1"], charge_volume_m3=1e-4)
    cfg["branch"].append({"name": "third", "path": [
        {"kind": "orifice", "area_m2": 1e-5, "discharge_coefficient": 0.7, "laminar_pa_s_m3": 2e8},
        {"kind": "seal", "breakaway_pa": 2e4, "smoothing_m3_s": 5e-6},
    ]})
    s = hydrostrut.Strut(cfg)
    assert s.accumulators == 3
    assert "p_gas_3_pa" in s.columns and "oil_received_3_m3" in s.columns
    assert "p_gas_4_pa" not in s.columns
    t = np.arange(2001) * 5e-4
    x = -0.03 * np.sin(2 * np.pi * 1.5 * t)
    out = s.simulate(t, x, 0.0)
    oil = (out["oil_received_1_m3"] + out["oil_received_2_m3"] + out["oil_received_3_m3"]
           + out["oil_stored_m3"] - out["cavity_m3"] - out["oil_displaced_m3"])
    assert np.max(np.abs(oil)) < 1e-12
    assert np.max(np.abs(out["oil_received_3_m3"])) > 1e-6
    # a field of the wrong type is named
    cfg["branch"][2]["path"][0]["area_m2"] = "large"
    with pytest.raises(hydrostrut.HydrostrutError, match=r"orifice.area_m2 must be a number"):
        hydrostrut.Strut(cfg)
