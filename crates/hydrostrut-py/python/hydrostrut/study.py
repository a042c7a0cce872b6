"""hydrostrut.study: design studies of the quarter car on any executor (`hydrostrut.sweep`).

The runs of a sweep spec (the TOML of `hydrostrut sweep`) are computed from their indices alone,
so they can go anywhere: `sweep(spec)` hands batches of them to a local process pool, or to any
`concurrent.futures.Executor` given, such as a Dask distributed client's
(`client.get_executor()`), so that the same study runs on a cluster. Results come back as a
pandas DataFrame in run order (or, without pandas, as a dict of columns), equal to the command
line's, and can be written as Parquet (pyarrow).

The spec and the files it names must be readable at the same path on every worker (a shared
file system), and hydrostrut installed there.

    >>> import hydrostrut
    >>> df = hydrostrut.sweep("examples/accumulator_volume_study.toml")   # doctest: +SKIP
"""

import math
import os
from concurrent.futures import Executor, ProcessPoolExecutor

from ._hydrostrut import HydrostrutError, SweepPlan

__all__ = ["SweepPlan", "run_batch", "sweep"]

_PLANS = {}


def _plan(spec):
    """The sweep of `spec`, loaded once per process."""
    key = os.path.abspath(spec)
    try:
        stamp = os.stat(key).st_mtime_ns
    except OSError as e:
        raise HydrostrutError(f"sweep spec {spec}: {e.strerror}") from None
    cached = _PLANS.get(key)
    if cached is None or cached[0] != stamp:
        cached = (stamp, SweepPlan(key))
        _PLANS[key] = cached
    return cached[1]


def run_batch(spec, indices):
    """The rows of runs `indices` of the sweep of `spec` (what an executor's worker runs)."""
    return _plan(spec).run_batch(list(indices))


def sweep(spec, executor=None, batch=None, out=None, indices=None, progress=None):
    """Runs the sweep of `spec` (a path) and returns its rows in run order.

    executor: any `concurrent.futures.Executor` (default: a local process pool on every core);
    batch: runs per task (default: enough for about 8 tasks per worker, at least 1);
    out: a `.parquet` or `.csv` file to write the table to;
    indices: a subset of the runs (default: all);
    progress: called as progress(batches_done, batches) as results come in.
    """
    plan = _plan(spec)
    spec = os.path.abspath(spec)
    todo = list(range(plan.runs)) if indices is None else _indices(indices, plan.runs)
    if batch is not None:
        batch = _batch(batch)
    own = executor is None
    if own:
        executor = ProcessPoolExecutor()
    if not isinstance(executor, Executor) and not hasattr(executor, "submit"):
        raise TypeError("executor must be a concurrent.futures.Executor (or offer submit)")
    workers = getattr(executor, "_max_workers", None) or os.cpu_count() or 1
    if batch is None:
        batch = max(1, math.ceil(len(todo) / (8 * workers)))
    try:
        futures = [
            executor.submit(run_batch, spec, todo[k:k + batch]) for k in range(0, len(todo), batch)
        ]
        rows = []
        for k, f in enumerate(futures):
            rows.extend(f.result())
            if progress is not None:
                progress(k + 1, len(futures))
    finally:
        if own:
            executor.shutdown()
    rows.sort(key=lambda r: r[0])
    columns = plan.columns
    try:
        import pandas as pd
    except ImportError:
        table = {c: [r[k] for r in rows] for k, c in enumerate(columns)}
        if out is not None:
            raise RuntimeError("writing the results needs pandas (and pyarrow for Parquet)")
        return table
    df = pd.DataFrame(rows, columns=columns)
    if out is not None:
        _write(df, str(out), plan)
    return df


def _whole(value, what):
    """`value` as a Python int when it is a whole number (an int, a NumPy integer, 3.0)."""
    if isinstance(value, bool):
        raise HydrostrutError(f"{what}: {value!r} is not a whole number")
    try:
        whole = int(value)
    except (TypeError, ValueError, OverflowError):
        raise HydrostrutError(f"{what}: {value!r} is not a whole number") from None
    if whole != value:
        raise HydrostrutError(f"{what}: {value!r} is not a whole number")
    return whole


def _indices(indices, runs):
    """The sorted distinct runs of `indices`, each checked to be a run of the sweep."""
    if isinstance(indices, (str, bytes)):
        raise HydrostrutError("indices: a sequence of run indices, not text")
    try:
        items = list(indices)
    except TypeError:
        items = [indices]
    todo = set()
    for i in items:
        k = _whole(i, "indices")
        if not 0 <= k < runs:
            raise HydrostrutError(f"indices: run {k} is not a run of this sweep (0 to {runs - 1})")
        todo.add(k)
    return sorted(todo)


def _batch(batch):
    k = _whole(batch, "batch")
    if k < 1:
        raise HydrostrutError(f"batch = {k}: runs per task, at least 1")
    return k


_TEXT = ("road", "manoeuvre", "controller", "status", "error")
_INTEGER = ("run", "design", "seed")


def _write(df, out, plan):
    """The table as the command line writes it, so that `hydrostrut sweep merge` and `pareto`
    take it: Parquet with the sweep's identity in its metadata, integers, texts and nullable
    float64 (a failed run's values null); CSV after the identity's comment line, empty cells
    where a run has no value. Written beside and renamed into place."""
    comment = f"# hydrostrut sweep {plan.id}: {plan.runs} runs, shard 0/1"
    folder = os.path.dirname(os.path.abspath(out))
    temp = os.path.join(folder, f".tmp-{os.getpid()}-{os.path.basename(out)}")
    try:
        if out.endswith(".parquet"):
            import pyarrow as pa
            import pyarrow.parquet as pq

            fields, arrays = [], []
            for c in df.columns:
                values = df[c].tolist()
                if c in _TEXT:
                    t = pa.string()
                elif c in _INTEGER:
                    t = pa.int64()
                else:
                    t = pa.float64()
                    values = [None if v is None or v != v else float(v) for v in values]
                fields.append(pa.field(c, t, nullable=c not in _INTEGER))
                arrays.append(pa.array(values, type=t))
            meta = {
                "hydrostrut.sweep": plan.id,
                "hydrostrut.runs": str(plan.runs),
                "hydrostrut.shard": "0/1",
            }
            table = pa.Table.from_arrays(arrays, schema=pa.schema(fields, metadata=meta))
            pq.write_table(table, temp, compression="NONE")
        else:
            import csv

            with open(temp, "w", newline="") as f:
                f.write(comment + "\n")
                w = csv.writer(f, lineterminator="\n")
                w.writerow(df.columns)
                for row in df.itertuples(index=False):
                    w.writerow(_cell(c, v) for c, v in zip(df.columns, row))
        os.replace(temp, out)
    finally:
        if os.path.exists(temp):
            os.remove(temp)


def _cell(column, v):
    if column in _TEXT:
        return "" if v is None else str(v)
    if column in _INTEGER:
        return str(int(v))
    if v is None or v != v:
        return ""
    f = float(v)
    return str(int(f)) if f.is_integer() and abs(f) < 1e15 else repr(f)
