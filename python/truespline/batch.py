"""Batches of two-pose problems as tables: one row per solution, and one per
problem without a solution (its status and message), for files of any
size (read and written a partition at a time) on this machine or on a Dask
cluster (``truespline batch``, :mod:`truespline.dask`).

Input columns: ``x0, y0, theta0, x1, y1, theta1`` (radians), optionally
``sigma`` (tension) or ``length`` (fixed length) per row. Output columns:
:data:`OUTPUT_COLUMNS`, the solution keys of ``truespline solve --json``
plus ``problem`` (the input row's number), ``status`` and ``message`` of
its problem (``status`` ``"error"`` for a row the core refuses; the
message says why). Needs pandas and pyarrow (``pip install
'.[dask]'`` from a clone).
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from typing import Any, Optional

import numpy as np

from truespline import _core
from truespline.files import output_path

#: The input columns, in order: start and end poses (radians).
INPUT_COLUMNS = ("x0", "y0", "theta0", "x1", "y1", "theta1")

#: Output columns and their Arrow types; solution fields are null on a row
#: of a problem without a solution.
OUTPUT_TYPES = {
    "problem": "int64",
    "status": "string",
    "message": "string",
    "sigma": "float64",
    "kappa0": "float64",
    "dkappa0": "float64",
    "length": "float64",
    "bending_energy": "float64",
    "total_energy": "float64",
    "inflectional": "bool",
    "periods": "float64",
    "end_error": "float64",
    "scale_invariant_energy": "float64",
    "objective": "string",
    "regime": "string",
    "minimizer": "bool",
    "stable": "bool",
}
OUTPUT_COLUMNS = tuple(OUTPUT_TYPES)
_SOLUTION_FLOATS = tuple(k for k, t in OUTPUT_TYPES.items() if t == "float64")


def _imports():
    try:
        import pandas as pd
        import pyarrow as pa
    except ImportError as e:  # pragma: no cover - the test environment has them
        raise ImportError(
            f"truespline batches need pandas and pyarrow ({e.name} is missing): pip install '.[dask]' (from a clone)"
        ) from None
    return pd, pa


def _numbers(frame, names) -> np.ndarray:
    """The columns ``names`` as floats, or ArgumentError naming the column
    that holds something else (a string cell, say)."""
    try:
        return frame[list(names)].to_numpy(dtype=float)
    except (TypeError, ValueError):
        for name in names:  # which one
            try:
                frame[name].to_numpy(dtype=float)
            except (TypeError, ValueError):
                raise _core.ArgumentError(f"column {name!r} must hold numbers only (one per row)") from None
        raise


def _column(frame, name: str) -> Optional[np.ndarray]:
    return np.ascontiguousarray(_numbers(frame, [name])[:, 0]) if name in frame.columns else None


def solve_frame(
    frame,
    model: str,
    sigma: Optional[float] = None,
    length: Optional[float] = None,
    periods: int = 1,
    first_problem: int = 0,
):
    """The output table (a pandas DataFrame with :data:`OUTPUT_COLUMNS`) of
    the problems in ``frame`` (a pandas DataFrame with
    :data:`INPUT_COLUMNS`; ``sigma`` / ``length`` columns override the
    scalars), solved on all cores. ``problem`` numbers the rows from
    ``first_problem``. Deterministic: the same input gives the same table,
    bit for bit, wherever it runs."""
    pd, _ = _imports()
    missing = [c for c in INPUT_COLUMNS if c not in frame.columns]
    if missing:
        raise _core.ArgumentError(
            f"the input lacks the columns {', '.join(missing)} (needs {', '.join(INPUT_COLUMNS)}, radians)"
        )
    n = len(frame)
    poses = _numbers(frame, INPUT_COLUMNS)
    starts, ends = np.ascontiguousarray(poses[:, :3]), np.ascontiguousarray(poses[:, 3:])
    per_row = {}
    for name, value in (("sigma", sigma), ("length", length)):
        col = _column(frame, name)
        if col is None and value is not None:
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
                raise TypeError(f"{name} must be a number, got {value!r}")
            col = np.full(n, float(value))
        per_row[name] = col
    out = _core.solve_many_raw(model, starts, ends, sigma=per_row["sigma"], length=per_row["length"], periods=periods)
    return _table(pd, out, first_problem)


def _table(pd, out: dict[str, Any], first: int):
    """Solution rows and, for problems without one, a status row, in problem order."""
    empty = np.flatnonzero(out["count"] <= 0)
    m, k = len(out["problem"]), len(empty)
    problem = np.concatenate([out["problem"], empty]).astype(np.int64)
    order = np.argsort(problem, kind="stable")

    def stack(solution_rows, status_rows):
        return np.concatenate([solution_rows, status_rows])[order]

    status_row = stack(np.zeros(m, bool), np.ones(k, bool))
    cols: dict[str, Any] = {"problem": problem[order] + first}
    for name in ("status", "message"):
        cols[name] = pd.array(np.asarray(out[name], dtype=object)[problem[order]], dtype="string")
    for name in _SOLUTION_FLOATS:
        cols[name] = stack(out[name], np.full(k, np.nan))
    for name in ("objective", "regime"):
        cols[name] = pd.array(
            stack(np.asarray(out[name], dtype=object), np.full(k, None, dtype=object)), dtype="string"
        )
    for name in ("inflectional", "minimizer"):
        flags = pd.array(stack(out[name], np.zeros(k, bool)), dtype="boolean")
        flags[status_row] = pd.NA
        cols[name] = flags
    stable = stack(out["stable"], np.full(k, -1, np.int8))
    cols["stable"] = pd.array(stable == 1, dtype="boolean")
    cols["stable"][stable == -1] = pd.NA
    return pd.DataFrame(cols, columns=list(OUTPUT_COLUMNS))


def arrow_schema():
    """The Arrow schema of the output table."""
    _, pa = _imports()
    kinds = {"int64": pa.int64(), "string": pa.string(), "float64": pa.float64(), "bool": pa.bool_()}
    return pa.schema([(k, kinds[t]) for k, t in OUTPUT_TYPES.items()])


def read_partitions(path: str, rows: int) -> Iterator[Any]:
    """The input file (Parquet, or CSV by its suffix) as pandas frames of at
    most ``rows`` rows each, streamed: memory stays bounded by ``rows``."""
    _, pa = _imports()
    if path.lower().endswith((".csv", ".csv.gz", ".txt")):
        from pyarrow import csv

        reader = csv.open_csv(path, read_options=csv.ReadOptions(block_size=max(1 << 16, 64 * rows)))
        pending = None
        for batch in reader:
            table = (
                pa.Table.from_batches([batch])
                if pending is None
                else pa.concat_tables([pending, pa.Table.from_batches([batch])])
            )
            while table.num_rows >= rows:
                yield table.slice(0, rows).to_pandas()
                table = table.slice(rows)
            pending = table if table.num_rows else None
        if pending is not None:
            yield pending.to_pandas()
        return
    import pyarrow.parquet as pq

    with pq.ParquetFile(path) as f:
        for batch in f.iter_batches(batch_size=rows):
            yield batch.to_pandas()


class TableWriter:
    """A Parquet file written a partition at a time under a temporary name
    and renamed into place by :meth:`close`: an interrupted run leaves no
    file at ``path`` that looks complete (and removes its partial one)."""

    def __init__(self, path: str, inputs: tuple[str, ...] = ()):
        import pyarrow.parquet as pq

        _, self._pa = _imports()
        # A new name or a regular file, never one of the inputs (see truespline.files).
        self.path = output_path(path, inputs)
        self.partial = f"{self.path}.partial-{os.getpid()}"
        self._schema = arrow_schema()
        self._writer = pq.ParquetWriter(self.partial, self._schema)

    def write(self, frame) -> None:
        self._writer.write_table(self._pa.Table.from_pandas(frame, schema=self._schema, preserve_index=False))

    def close(self) -> None:
        self._writer.close()
        os.replace(self.partial, self.path)

    def abort(self) -> None:
        self._writer.close()
        if os.path.exists(self.partial):
            os.remove(self.partial)


def count_rows(path: str) -> Optional[int]:
    """Rows of a Parquet file from its metadata (None for CSV: unknown until read)."""
    if path.lower().endswith((".csv", ".csv.gz", ".txt")):
        return None
    import pyarrow.parquet as pq

    return pq.ParquetFile(path).metadata.num_rows


class _NoBar:
    """The progress bar's interface, doing nothing (no progress asked)."""

    total: Optional[int] = None

    def update(self, n: int) -> None:
        pass

    def close(self) -> None:
        pass


def _progress_bar(progress: bool) -> Any:
    """A tqdm bar where progress is asked for (tqdm comes with the
    ``[dask]`` extra), else one that does nothing, so that a quiet batch
    does not need tqdm."""
    if not progress:
        return _NoBar()
    try:
        from tqdm import tqdm
    except ImportError:
        raise ImportError("the progress bar needs tqdm: pip install '.[dask]' (or pass --quiet)") from None
    return tqdm(total=None, unit=" rows", file=None, smoothing=0.1)


def run_batch(
    src: str,
    dst: str,
    model: str,
    sigma: Optional[float] = None,
    length: Optional[float] = None,
    periods: int = 1,
    scheduler: Optional[str] = None,
    partition_rows: int = 50_000,
    progress: bool = False,
    client: Any = None,
) -> int:
    """Solve every problem of the file ``src`` into the Parquet file ``dst``
    (see the module doc), ``partition_rows`` rows at a time, here on all
    cores or, given a Dask ``scheduler`` address or ``client``, on that
    cluster with at most two partitions per worker thread in flight (the
    client holds only those). Partitions are written in input order; a
    worker lost mid-run has its tasks rerun by Dask. Returns the number of
    problems. ``dst`` appears only when complete."""
    writer = TableWriter(dst, inputs=(src,))
    bar = _progress_bar(progress)
    first = 0
    try:
        bar.total = count_rows(src)
        if scheduler is None and client is None:
            for part in read_partitions(src, partition_rows):
                writer.write(solve_frame(part, model, sigma, length, periods, first))
                first += len(part)
                bar.update(len(part))
        else:
            first = _run_on_cluster(src, writer, bar, model, sigma, length, periods, scheduler, partition_rows, client)
        writer.close()
    except BaseException:
        writer.abort()
        raise
    finally:
        bar.close()
    return first


def _run_on_cluster(src, writer, bar, model, sigma, length, periods, scheduler, partition_rows, client) -> int:
    from collections import deque

    from distributed import Client

    own = client is None
    client = Client(scheduler) if own else client
    try:
        window = 2 * max(1, sum(client.nthreads().values()))
        pending: deque = deque()

        def write_oldest():
            future, rows = pending.popleft()
            writer.write(future.result())
            bar.update(rows)

        first = 0
        for part in read_partitions(src, partition_rows):
            future = client.submit(solve_frame, part, model, sigma, length, periods, first, retries=3)
            pending.append((future, len(part)))
            first += len(part)
            while len(pending) >= window:
                write_oldest()
        while pending:
            write_oldest()
        return first
    finally:
        if own:
            client.close()
