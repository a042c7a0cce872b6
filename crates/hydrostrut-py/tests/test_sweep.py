"""hydrostrut.sweep: the same rows as `hydrostrut sweep` on a local process pool and on a real
Dask LocalCluster of two worker processes, also when a worker is killed mid-sweep."""

import os
import signal
import subprocess

import numpy as np
import pandas as pd
import pytest

import hydrostrut

from test_hydrostrut import cli

SPEC = """
metrics = ["weighted_rms_m_s2", "dynamic_tyre_load_ratio", "travel_m.rms"]
[run]
duration_s = {duration}
roads = ["iso:C", "iso:D"]
speeds_kmh = [36.0]
seeds = {seeds}
controllers = ["passive", "skyhook"]
[[factor]]
name = "accumulators.total_volume_m3"
values = [0.05e-3, 0.27e-3, 0.4e-3]
"""


def write_spec(tmp_path, duration=1.0, seeds=(1, 2)):
    path = tmp_path / "s.toml"
    path.write_text(SPEC.format(duration=duration, seeds=list(seeds)))
    return path


def cli_table(tmp_path, spec):
    out = tmp_path / "cli.csv"
    subprocess.run([cli(), "sweep", "--spec", str(spec), "--out", str(out), "--no-pareto"],
                   check=True, capture_output=True)
    df = pd.read_csv(out, comment="#", keep_default_na=False)
    # an empty cell is a value a failed run does not have (the texts keep theirs)
    for c in df.columns:
        if c not in ("road", "manoeuvre", "controller", "status", "error"):
            df[c] = pd.to_numeric(df[c].replace("", np.nan))
    return df


def assert_same(df, ref):
    assert list(df.columns) == list(ref.columns)
    assert len(df) == len(ref)
    for c in df.columns:
        a, b = df[c].to_numpy(), ref[c].to_numpy()
        if df[c].dtype.kind == "f":
            assert np.array_equal(a, b.astype(float), equal_nan=True), c
        else:
            assert [str(x) for x in a] == [str(x) for x in b], c


def test_a_local_pool_gives_the_command_lines_rows(tmp_path):
    spec = write_spec(tmp_path)
    ref = cli_table(tmp_path, spec)
    df = hydrostrut.sweep(spec, out=tmp_path / "r.parquet")
    assert_same(df, ref)
    assert (df["status"] == "failed").sum() == 8, "50 ml cannot carry the corner"
    assert_same(pd.read_parquet(tmp_path / "r.parquet"), ref)
    # a subset of the runs, in one process
    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(2) as ex:
        part = hydrostrut.sweep(spec, executor=ex, indices=[5, 1, 3], batch=2)
    assert list(part["run"]) == [1, 3, 5]


FULL_SPEC = """
model = "full"
metrics = ["driver.weighted_rms_m_s2", "roll_rad.max", "handling.load_transfer_ratio_max.0",
           "manoeuvre.lane_change.cones_hit"]
[run]
duration_s = 4.0
roads = ["iso:C"]
speeds_kmh = [60.0]
manoeuvres = ["none", "dlc"]
controllers = ["passive", "modal_skyhook"]
"""


def test_a_full_vehicle_study_gives_the_command_lines_rows(tmp_path):
    spec = tmp_path / "full.toml"
    spec.write_text(FULL_SPEC)
    ref = cli_table(tmp_path, spec)
    df = hydrostrut.sweep(spec)
    assert_same(df, ref)
    assert list(df["manoeuvre"]) == ["none", "none", "dlc", "dlc"]
    assert (df["status"] == "ok").all()
    # a straight run has no lane change; the lane change rolls the body further
    assert df["manoeuvre.lane_change.cones_hit"].isna().tolist() == [True, True, False, False]
    assert (df["roll_rad.max"][2:].to_numpy() > df["roll_rad.max"][:2].to_numpy()).all()


def test_the_command_line_takes_pythons_tables_and_bad_items_are_named(tmp_path):
    spec = write_spec(tmp_path, duration=0.5, seeds=(1,))
    cli_csv = tmp_path / "cli.csv"
    subprocess.run([cli(), "sweep", "--spec", str(spec), "--out", str(cli_csv), "--no-pareto"],
                   check=True, capture_output=True)
    df = hydrostrut.sweep(spec, out=tmp_path / "py.parquet")
    hydrostrut.sweep(spec, out=tmp_path / "py.csv")
    # failed runs' values are nulls, so that a mean skips them
    import pyarrow.parquet as pq
    col = pq.read_table(tmp_path / "py.parquet").column("weighted_rms_m_s2")
    assert col.null_count == (df["status"] == "failed").sum() > 0
    # before: refused by merge and pareto; now merged back into the command line's file
    for name in ("py.parquet", "py.csv"):
        back = tmp_path / f"back-{name}.csv"
        subprocess.run([cli(), "sweep", "merge", "--out", str(back), str(tmp_path / name)],
                       check=True, capture_output=True)
        assert back.read_bytes() == cli_csv.read_bytes(), name
        r = subprocess.run([cli(), "sweep", "pareto", "--results", str(tmp_path / name),
                            "--out", str(tmp_path / f"front-{name}")], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    # before: an empty table for batch=-1, raw ValueError and OverflowError for 0 and [-1]
    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(1) as ex:
        for bad in (-1, 0, 1.5, "2", True):
            with pytest.raises(hydrostrut.HydrostrutError, match="batch"):
                hydrostrut.sweep(spec, executor=ex, batch=bad)
        for bad in ([-1], [len(df)], [0.5], ["x"], [2**70]):
            with pytest.raises(hydrostrut.HydrostrutError, match="indices"):
                hydrostrut.sweep(spec, executor=ex, indices=bad)
        part = hydrostrut.sweep(spec, executor=ex, indices=np.array([2, 0], dtype=np.int16),
                                batch=np.int64(1))
    assert list(part["run"]) == [0, 2]


def test_a_dask_cluster_gives_the_same_rows_even_when_a_worker_dies(tmp_path):
    distributed = pytest.importorskip("distributed")
    spec = write_spec(tmp_path, duration=8.0, seeds=range(1, 6))
    ref = cli_table(tmp_path, spec)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        df = hydrostrut.sweep(spec, executor=client.get_executor(), batch=2)
        assert_same(df, ref)
        # kill one worker's process while its batches are in flight: they are redone
        pids = client.run(os.getpid)
        killed = []

        def kill(done, total):
            if done == 2 and not killed:
                victim = sorted(pids)[0]
                os.kill(pids[victim], signal.SIGKILL)
                killed.append((victim, total))

        df = hydrostrut.sweep(spec, executor=client.get_executor(), batch=2, progress=kill)
        assert killed and killed[0][1] > 4, "a worker was killed with batches to go"
        assert_same(df, ref)
