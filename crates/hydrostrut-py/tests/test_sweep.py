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
    return pd.read_csv(out, comment="#", keep_default_na=False, na_values=["NaN"])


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
