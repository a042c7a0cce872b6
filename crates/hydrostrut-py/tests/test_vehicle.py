"""hydrostrut.vehicle: runs from Python as NumPy users call them, equal to the CLI on the same
road, and errors as HydrostrutError."""

import csv
import json
import math
import subprocess

import numpy as np
import pytest

import hydrostrut
import hydrostrut.vehicle as hv

from test_hydrostrut import cli


def test_a_run_returns_arrays_and_metrics_equal_to_the_cli(tmp_path):
    history, m = hv.run(road="iso:C:4", events=["bump:8,0.05,0.5"], speed_kmh=36, duration_s=2)
    names = [c[0] for c in hv.history_table()]
    assert list(history) == names
    assert all(isinstance(a, np.ndarray) and a.dtype == np.float64 and len(a) == 2001 for a in history.values())
    assert abs(m["energy_relative_gap"]) < 1e-3
    assert m["static"]["static_force_n"] == pytest.approx(-570 * 9.80665, rel=1e-9)
    subprocess.run(
        [cli(), "vehicle", "run", "--road", "iso:C:4", "--event", "bump:8,0.05,0.5", "--speed-kmh", "36",
         "--duration", "2", "--out", str(tmp_path), "--plots", "none"],
        check=True, capture_output=True,
    )
    with open(tmp_path / "history.csv") as f:
        rows = list(csv.DictReader(f))
    for name in ["body_acceleration_m_s2", "tyre_force_n", "strut_force_n", "p_gas_2_pa"]:
        cli_col = np.array([float(r[name]) for r in rows])
        assert np.array_equal(cli_col, history[name]), name
    cli_m = json.loads((tmp_path / "metrics.json").read_text())["metrics"]
    assert cli_m["weighted_rms_m_s2"] == m["metrics"]["weighted_rms_m_s2"]


def test_vehicle_and_strut_as_dicts_profiles_and_signals_as_any_array():
    v = hv.default_vehicle()
    v["corner"]["sprung_mass_kg"] = 600.0
    v["controller"]["kind"] = "switch"
    strut = hydrostrut.default_config("full")
    s = np.arange(0, 60.0, 0.1)
    z = 0.01 * np.sin(s)
    # a view with a stride, float32 elevations, a list of times, an int array of values
    history, m = hv.run(v, strut, profile=(s[::1], z.astype(np.float32)), speed_kmh=36, duration_s=2,
                        handling=([0.0, 0.5, 0.6, 2.0], np.array([0, 0, 5, 5])))
    assert m["static"]["load_n"] == pytest.approx(600 * 9.80665)
    assert history["spring_state"][100] == 0 and history["spring_state"][-1] == 1
    # a flat road at rest: the corner stays where it was levelled
    h, _ = hv.run(road="flat", duration_s=0.5)
    assert np.max(np.abs(h["body_m"])) < 1e-6


def test_transmissibility_takes_any_array_of_frequencies():
    t = hv.transmissibility(frequencies_hz=[1.2, 8], amplitude_m=0.01)
    assert t["body_gain"][0] > 1.5 and t["body_gain"][1] < 0.3
    t2 = hv.transmissibility(frequencies_hz=np.array([1.2, 8], dtype=np.float32), amplitude_m=0.01)
    assert np.allclose(t["body_gain"], t2["body_gain"], rtol=1e-6)


def test_errors_name_what_is_wrong():
    with pytest.raises(hydrostrut.HydrostrutError, match="A to H"):
        hv.run(road="iso:Q")
    with pytest.raises(hydrostrut.HydrostrutError, match="magic"):
        hv.run(controller="magic")
    v = hv.default_vehicle()
    v["tyre"]["stiffness_n_m"] = -1.0
    with pytest.raises(hydrostrut.HydrostrutError, match="tyre.stiffness_n_m"):
        hv.run(v)
    v = hv.default_vehicle()
    v["corner"]["motion_ratio"] = True
    with pytest.raises(hydrostrut.HydrostrutError, match="boolean"):
        hv.run(v)
    with pytest.raises(hydrostrut.HydrostrutError, match="frequencies_hz"):
        hv.transmissibility(frequencies_hz="fast")


def test_the_signature_and_errors_read_as_the_user_wrote_them(tmp_path):
    import inspect

    assert "Ellipsis" not in str(inspect.signature(hv.run))
    assert "events=()" in str(inspect.signature(hv.run))
    with pytest.raises(hydrostrut.HydrostrutError) as e:
        hv.run(road="iso:Q", duration_s=0.1)
    assert "NaN" not in str(e.value) and "iso:Q" in str(e.value), str(e.value)
    with pytest.raises(hydrostrut.HydrostrutError) as e:
        hv.run(road="flat", events=["bump:1,2"], duration_s=0.1)
    assert "NaN" not in str(e.value) and "bump:1,2" in str(e.value), str(e.value)
    with pytest.raises(hydrostrut.HydrostrutError) as e:
        hv.run(road="flat", speed_kmh=5000, duration_s=0.1)
    assert "5000 km/h" in str(e.value), str(e.value)
    with pytest.raises(hydrostrut.HydrostrutError, match="frequencies_hz"):
        hv.transmissibility(frequencies_hz=[])
    with pytest.raises(hydrostrut.HydrostrutError, match="no_such_spec.toml"):
        hydrostrut.sweep(str(tmp_path / "no_such_spec.toml"))


def test_a_profile_file_is_a_road_string_as_on_the_command_line(tmp_path):
    import os
    sample = os.path.join(os.path.dirname(__file__), "..", "..", "..", "examples", "roads",
                          "class_c_with_bump.csv")
    rows = [l for l in open(sample) if not l.startswith("#")][1:]
    s = np.array([float(l.split(",")[0]) for l in rows])
    z = np.array([float(l.split(",")[1]) for l in rows])
    _, by_file = hv.run(road=f"profile:{sample}", speed_kmh=36, duration_s=2)
    _, by_arrays = hv.run(profile=(s, z), speed_kmh=36, duration_s=2)
    assert by_file["metrics"]["weighted_rms_m_s2"] == by_arrays["metrics"]["weighted_rms_m_s2"]
    with pytest.raises(hydrostrut.HydrostrutError, match="no_such.csv"):
        hv.run(road="profile:no_such.csv", duration_s=1)


def test_the_full_vehicle_runs_equal_to_the_cli_and_reports_its_modes(tmp_path):
    history, m = hv.full_run(road="iso:C:2", events=["bump:10,0.05,0.5"], speed_kmh=40, duration_s=2,
                             controller="skyhook")
    assert len(history["time_s"]) == 2001 and history["rear_right_tyre_force_n"].dtype == np.float64
    assert abs(m["energy_relative_gap"]) < 1e-3
    assert len(m["metrics"]["corners"]) == 4 and len(m["static"]) == 4
    subprocess.run(
        [cli(), "vehicle", "run", "--model", "full", "--road", "iso:C:2", "--event", "bump:10,0.05,0.5",
         "--speed-kmh", "40", "--duration", "2", "--controller", "skyhook", "--out", str(tmp_path), "--plots", "none"],
        check=True, capture_output=True,
    )
    with open(tmp_path / "history.csv") as f:
        rows = list(csv.DictReader(f))
    for name in ["body_roll_rad", "front_left_travel_m", "rear_right_tyre_force_n"]:
        assert np.array_equal(np.array([float(r[name]) for r in rows]), history[name]), name
    cli_m = json.loads((tmp_path / "metrics.json").read_text())["metrics"]
    assert cli_m["driver"]["weighted_rms_m_s2"] == m["metrics"]["driver"]["weighted_rms_m_s2"]
    # a dict vehicle with a stiffer rear bar: the modes move, seven with seven names
    v = hv.default_full_vehicle()
    v["rear_axle"]["anti_roll_n_m_rad"] = 4e4
    modes = hv.full_modes(v)["modes"]
    assert len({x["name"] for x in modes}) == 7
    base = {x["name"]: x["frequency_hz"] for x in hv.full_modes()["modes"]}
    stiff = {x["name"]: x["frequency_hz"] for x in modes}
    assert stiff["body roll"] > base["body roll"] * 1.05
    assert stiff["body heave"] == pytest.approx(base["body heave"], rel=1e-3)
    v["body"]["cg_to_front_axle_m"] = 9.0
    with pytest.raises(hydrostrut.HydrostrutError, match="wheelbase"):
        hv.full_run(v, duration_s=0.1)


def test_the_full_vehicle_drives_a_lane_change_and_a_recorded_steer_as_the_cli_does(tmp_path):
    _, m = hv.full_run(road="flat", manoeuvre="dlc", speed_kmh=60, duration_s=9)
    lc = m["metrics"]["manoeuvre"]["lane_change"]
    assert lc["completed"] and lc["cones_hit"] == 0
    subprocess.run(
        [cli(), "vehicle", "run", "--model", "full", "--road", "flat", "--manoeuvre", "dlc", "--speed-kmh", "60",
         "--duration", "9", "--out", str(tmp_path), "--plots", "none"],
        check=True, capture_output=True,
    )
    cli_m = json.loads((tmp_path / "metrics.json").read_text())["metrics"]
    assert cli_m["roll_rad"] == m["metrics"]["roll_rad"]
    assert cli_m["manoeuvre"] == m["metrics"]["manoeuvre"]
    # what NumPy users pass: float32 arrays, int lists, views
    t = np.arange(0, 4.0, 0.5, dtype=np.float32)
    angle = (np.where(t >= 1.0, 0.3, 0.0)).astype(np.float32)
    h1, _ = hv.full_run(road="flat", manoeuvre="steer-file", steer=(t, angle), speed_kmh=40, duration_s=2)
    h2, _ = hv.full_run(road="flat", manoeuvre="steer-file", steer=(list(t.astype(float)), [float(a) for a in angle]),
                        speed_kmh=40, duration_s=2)
    assert np.array_equal(h1["yaw_rate_rad_s"], h2["yaw_rate_rad_s"]) and h1["yaw_rate_rad_s"][-1] > 0.01
    big = np.zeros((8, 2))
    big[:, 0] = np.arange(8) * 0.5
    big[:, 1] = angle.astype(float)
    h3, _ = hv.full_run(road="flat", manoeuvre="steer-file", steer=(big[:, 0], big[:, 1]), speed_kmh=40,
                        duration_s=2)
    assert np.array_equal(h1["steer_rad"], h3["steer_rad"])
    for bad, match in [
        (dict(manoeuvre="steer-file", steer=([0, 1, 0.5], [0, 0, 0])), "row 3"),
        (dict(manoeuvre="steer-file", steer=([0, 1], [0])), "2 times and 1 angles"),
        (dict(manoeuvre="circle", steer_rate_deg_s=0), "steer_rate_deg_s"),
        (dict(manoeuvre="wobble"), "wobble"),
        (dict(tir=str(tmp_path / "none.tir")), "none.tir"),
    ]:
        with pytest.raises(hydrostrut.HydrostrutError, match=match):
            hv.full_run(road="flat", duration_s=0.1, **bad)


def test_a_driven_full_vehicle_follows_a_speed_series_as_the_cli_does(tmp_path):
    # what NumPy users pass: int arrays, float lists, a strided view
    t = np.array([0, 1, 2, 3], dtype=np.int64)
    u = [15.0, 15.0, 11.0, 11.0]
    h, m = hv.full_run(road="flat", speed=(t, u), speed_kmh=54, duration_s=3)
    assert abs(h["speed_m_s"][-1] - 11.0) < 0.3
    assert min(h["longitudinal_acceleration_m_s2"]) < -3.0
    assert min(h["front_left_longitudinal_force_n"]) < -1000.0  # the front brakes take 60 %
    both = np.zeros((4, 2))
    both[:, 0], both[:, 1] = t, u
    h2, _ = hv.full_run(road="flat", speed=(both[:, 0], both[:, 1]), speed_kmh=54, duration_s=3)
    assert np.array_equal(h["speed_m_s"], h2["speed_m_s"])
    (tmp_path / "u.csv").write_text("time_s,speed_m_s\n0,15\n1,15\n2,11\n3,11\n")
    subprocess.run(
        [cli(), "vehicle", "run", "--model", "full", "--road", "flat", "--speed-file", str(tmp_path / "u.csv"),
         "--speed-kmh", "54", "--duration", "3", "--out", str(tmp_path / "o"), "--plots", "none"],
        check=True, capture_output=True,
    )
    cli_m = json.loads((tmp_path / "o" / "metrics.json").read_text())["metrics"]
    assert cli_m["pitch_rad"] == m["metrics"]["pitch_rad"]
    # held at the course's speed unless driven; driven at it, the same ride
    held, _ = hv.full_run(road="flat", speed_kmh=54, duration_s=1)
    driven, _ = hv.full_run(road="flat", speed_kmh=54, duration_s=1, driven=True)
    assert np.all(held["speed_m_s"] == 15.0) and abs(driven["speed_m_s"][-1] - 15.0) < 1e-6
    for bad, match in [
        (dict(speed=([0, 1], [10])), "2 times and 1 speeds"),
        (dict(speed=([0, 1], [10, -1])), "row 2"),
        (dict(speed=([0, 0], [10, 10])), "row 2"),
        (dict(speed=([], []), driven=True), "0 rows"),
        (dict(manoeuvre="circle-radius", radius_m=1.0), "radius_m"),
        (dict(manoeuvre="circle-radius", speed_ramp_m_s2=0.0), "speed_ramp_m_s2"),
    ]:
        with pytest.raises(hydrostrut.HydrostrutError, match=match):
            hv.full_run(road="flat", duration_s=0.1, **bad)
