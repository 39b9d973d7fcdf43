"""Batches beyond one machine on Dask (``pip install '.[dask]'``).

:func:`solve` takes a ``dask.dataframe.DataFrame`` with the columns of
:data:`truespline.batch.INPUT_COLUMNS` (one problem per row, radians) and
returns a lazy DataFrame of the output table of :mod:`truespline.batch`
(``map_partitions`` with ``meta``; ``problem`` is the input row's index
label), or a dask array of shape (n, 6) and returns a lazy (n,
``len(ARRAY_COLUMNS)``) array, one row per problem: the solution count and
the minimiser (``map_blocks``). pandas frames and numpy arrays are solved in
process, with the same results. Dask does the scheduling, retries and
spilling; each partition is solved on all the cores of its worker.
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

from truespline import _core
from truespline.batch import INPUT_COLUMNS, OUTPUT_COLUMNS, solve_frame

#: Columns of the per-problem array result: the solution count (−1 for a
#: problem the core refuses) and the minimiser's data (NaN without one).
ARRAY_COLUMNS = ("count", "kappa0", "dkappa0", "length", "sigma", "total_energy", "bending_energy")


def _dask():
    try:
        import dask.array as da
        import dask.dataframe as dd
    except ImportError as e:  # pragma: no cover - the test environment has it
        raise ImportError(
            f"truespline.dask needs Dask ({e.name} is missing): pip install '.[dask]' (from a clone)"
        ) from None
    return da, dd


def _solve_labelled(frame, model, sigma, length, periods):
    """:func:`truespline.batch.solve_frame` with ``problem`` the frame's index labels."""
    out = solve_frame(frame.reset_index(drop=True), model, sigma, length, periods)
    out["problem"] = np.asarray(frame.index, dtype=np.int64)[out["problem"].to_numpy()]
    return out


def _meta():
    import pandas as pd

    from truespline.batch import OUTPUT_TYPES

    pandas_types = {"int64": "int64", "string": "string", "float64": "float64", "bool": "boolean"}
    return pd.DataFrame({k: pd.Series(dtype=pandas_types[t]) for k, t in OUTPUT_TYPES.items()})[list(OUTPUT_COLUMNS)]


def _minimizers(block: np.ndarray, model, sigma, length, periods) -> np.ndarray:
    """Per problem of an (n, 6) block: count and the minimiser's data."""
    block = np.asarray(block, dtype=float)
    if block.ndim != 2 or block.shape[1] != len(INPUT_COLUMNS):
        raise _core.ArgumentError(
            f"the array must have shape (n, 6) (x0, y0, theta0, x1, y1, theta1); got {block.shape}"
        )
    n = len(block)
    # The core ignores a parameter the model does not take.
    arrays = {k: None if v is None else np.full(n, float(v)) for k, v in (("sigma", sigma), ("length", length))}
    out = _core.solve_many_raw(
        model,
        np.ascontiguousarray(block[:, :3]),
        np.ascontiguousarray(block[:, 3:]),
        sigma=arrays["sigma"],
        length=arrays["length"],
        periods=periods,
    )
    res = np.full((n, len(ARRAY_COLUMNS)), np.nan)
    res[:, 0] = out["count"]
    rows = np.flatnonzero(out["minimizer"])
    for j, name in enumerate(ARRAY_COLUMNS[1:], start=1):
        res[out["problem"][rows], j] = out[name][rows]
    return res


def solve(
    data, model: str = "tension", sigma: Optional[float] = None, length: Optional[float] = None, periods: int = 1
) -> Any:
    """Every solution of every problem in ``data`` under ``model`` (one of
    ``truespline.MODELS``; ``sigma`` for tension and ``length`` for fixed
    length, or per-row ``sigma`` / ``length`` columns of a frame).

    - dask DataFrame → lazy dask DataFrame of the output table;
    - pandas DataFrame → pandas DataFrame (solved now);
    - dask array (n, 6) → lazy (n, 7) dask array of :data:`ARRAY_COLUMNS`;
    - numpy array (n, 6) → numpy array (n, 7).

    A row the core refuses gets ``status`` ``"error"`` (count −1 in the
    array form); the batch goes on.
    """
    if isinstance(data, np.ndarray):
        return _minimizers(data, model, sigma, length, periods)
    try:
        import pandas as pd
    except ImportError:  # pragma: no cover
        pd = None
    if pd is not None and isinstance(data, pd.DataFrame):
        return _solve_labelled(data, model, sigma, length, periods)
    da, dd = _dask()
    if isinstance(data, dd.DataFrame):
        return data.map_partitions(_solve_labelled, model, sigma, length, periods, meta=_meta())
    if isinstance(data, da.Array):
        if data.ndim != 2 or data.shape[1] != len(INPUT_COLUMNS):
            raise _core.ArgumentError(f"the array must have shape (n, 6); got {data.shape}")
        data = data.rechunk({1: len(INPUT_COLUMNS)})
        return data.map_blocks(
            _minimizers, model, sigma, length, periods, dtype=float, chunks=(data.chunks[0], (len(ARRAY_COLUMNS),))
        )
    raise TypeError(f"data must be a dask or pandas DataFrame or a dask or numpy array, got {type(data).__name__}")
