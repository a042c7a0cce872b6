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
    todo = list(range(plan.runs)) if indices is None else sorted(set(int(i) for i in indices))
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
        out = str(out)
        if out.endswith(".parquet"):
            df.to_parquet(out, index=False)
        else:
            df.to_csv(out, index=False)
    return df
