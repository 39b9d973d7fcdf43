"""Batches as tables, here and on a Dask cluster: the cluster's answer is the
in-process one bit for bit (bad rows included), a worker killed mid-run
loses nothing, an interrupted CLI run leaves no complete-looking file."""

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest

import truespline as ts
from truespline.batch import INPUT_COLUMNS, OUTPUT_COLUMNS, read_partitions, run_batch, solve_frame

dd = pytest.importorskip("dask.dataframe")
distributed = pytest.importorskip("distributed")
import truespline.dask as tsd  # noqa: E402


def problems(n, seed=3, bad_every=97):
    """Random unit-chord problems; every ``bad_every``-th row is bad (NaN or coincident points)."""
    rng = np.random.default_rng(seed)
    phi = rng.uniform(0, 2 * np.pi, n)
    d = rng.uniform(0.2, 3.0, n)
    frame = pd.DataFrame(
        {
            "x0": rng.uniform(-5, 5, n),
            "y0": rng.uniform(-5, 5, n),
            "theta0": rng.uniform(-np.pi, np.pi, n),
        }
    )
    frame["x1"] = frame.x0 + d * np.cos(phi)
    frame["y1"] = frame.y0 + d * np.sin(phi)
    frame["theta1"] = rng.uniform(-np.pi, np.pi, n)
    frame["sigma"] = rng.uniform(0, 50, n)
    bad = np.arange(0, n, bad_every)
    frame.loc[bad[::2], "theta0"] = np.nan
    frame.loc[bad[1::2], ["x1", "y1"]] = frame.loc[bad[1::2], ["x0", "y0"]].to_numpy()
    return frame


def assert_same_table(path, frame):
    """The Parquet file at ``path`` holds ``frame``, bit for bit (both read back through Arrow)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from truespline.batch import arrow_schema

    plain = lambda t: t.replace_schema_metadata(None).to_pandas()
    want = plain(pa.Table.from_pandas(frame, schema=arrow_schema(), preserve_index=False))
    got = plain(pq.read_table(path))
    assert got.shape == want.shape
    pd.testing.assert_frame_equal(got, want, check_exact=True)


def test_table_agrees_with_single_solves():
    frame = problems(300)
    out = solve_frame(frame, "tension")
    assert list(out.columns) == list(OUTPUT_COLUMNS)
    assert sorted(set(out.problem)) == list(range(300))
    for i in range(0, 300, 7):
        rows = out[out.problem == i]
        row = frame.iloc[i]
        try:
            res = ts.solve_tension(
                row[list(INPUT_COLUMNS[:3])].to_numpy(), row[list(INPUT_COLUMNS[3:])].to_numpy(), row.sigma
            )
        except ts.TruesplineError as e:
            assert len(rows) == 1 and rows.status.iloc[0] == "error" and rows.message.iloc[0] == str(e)
            assert rows.kappa0.isna().all() and rows.minimizer.isna().all()
            continue
        assert (rows.status == res.status).all() and (rows.message == res.message).all()
        if not len(res):
            assert len(rows) == 1 and rows.kappa0.isna().all()
            continue
        js = res.to_json()["solutions"]
        assert len(rows) == len(js)
        for (_, r), want in zip(rows.iterrows(), js):
            for k in (
                "sigma",
                "kappa0",
                "dkappa0",
                "length",
                "total_energy",
                "end_error",
                "scale_invariant_energy",
                "objective",
                "regime",
                "minimizer",
                "inflectional",
            ):
                assert r[k] == want[k], k
            assert pd.isna(r.stable)


def test_free_and_length_carry_stability_and_bad_rows_do_not_stop_the_batch():
    frame = problems(60, seed=5, bad_every=11).drop(columns="sigma")
    free = solve_frame(frame, "free")
    assert set(free.stable.dropna()) <= {True, False} and free.stable.notna().any()
    assert (free[free.status == "error"].message.str.len() > 0).all() and (free.status == "error").sum() == 6
    length = solve_frame(frame.assign(length=np.hypot(frame.x1 - frame.x0, frame.y1 - frame.y0) * 1.5), "length")
    assert (length.status == "ok").sum() > 0
    with pytest.raises(ts.ArgumentError, match="needs sigma"):
        solve_frame(frame, "tension")
    with pytest.raises(ts.ArgumentError, match="lacks the columns theta1"):
        solve_frame(frame.drop(columns="theta1"), "free")


def test_streamed_csv_and_parquet_give_the_in_memory_table(tmp_path):
    frame = problems(2_000)
    csv, pq = tmp_path / "in.csv", tmp_path / "in.parquet"
    frame.to_csv(csv, index=False)
    frame.to_parquet(pq, index=False, row_group_size=300)
    assert [len(p) for p in read_partitions(str(pq), 700)] == [700, 700, 600]
    assert sum(len(p) for p in read_partitions(str(csv), 700)) == 2_000
    want = solve_frame(frame, "tension")
    for src in (csv, pq):
        out = tmp_path / f"out-{src.suffix[1:]}.parquet"
        assert run_batch(str(src), str(out), "tension", partition_rows=700) == 2_000
        assert_same_table(out, want)
    assert not [p for p in os.listdir(tmp_path) if "partial" in p]


@pytest.fixture(scope="module")
def cluster():
    from distributed import Client, LocalCluster

    with (
        LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None, env={"RAYON_NUM_THREADS": "1"}
        ) as c,
        Client(c) as client,
    ):
        yield client


def test_cluster_equals_in_process_bit_for_bit(cluster, tmp_path):
    frame = problems(10_000)
    local = tsd.solve(frame, model="tension")
    lazy = tsd.solve(dd.from_pandas(frame, npartitions=8), model="tension")
    remote = cluster.compute(lazy).result().reset_index(drop=True)
    pd.testing.assert_frame_equal(remote, local, check_exact=True)
    assert (local.status == "error").sum() == len(range(0, 10_000, 97)) and local.problem.nunique() == 10_000
    # The CLI path (client-side streaming, futures) gives the same table.
    src, out = tmp_path / "in.parquet", tmp_path / "out.parquet"
    frame.to_parquet(src, index=False)
    run_batch(str(src), str(out), "tension", partition_rows=1_000, client=cluster)
    assert_same_table(out, local)


def test_dask_arrays_give_the_minimisers(cluster):
    import dask.array as da

    frame = problems(2_000, seed=9)
    arr = frame[list(INPUT_COLUMNS)].to_numpy()
    out = tsd.solve(da.from_array(arr, chunks=(300, 6)), model="tension", sigma=3.0).compute()
    here = tsd.solve(arr, model="tension", sigma=3.0)
    np.testing.assert_array_equal(out, here)
    for i in range(0, 2_000, 37):
        try:
            res = ts.solve_tension(arr[i, :3], arr[i, 3:], 3.0)
        except ts.TruesplineError:
            assert out[i, 0] == -1 and np.isnan(out[i, 1:]).all()
            continue
        assert out[i, 0] == len(res)
        if res.minimizer is not None:
            assert list(out[i, 1:]) == [
                res.minimizer.kappa0,
                res.minimizer.dkappa0,
                res.minimizer.length,
                res.minimizer.sigma,
                res.minimizer.total_energy,
                res.minimizer.bending_energy,
            ]


def test_a_worker_killed_mid_run_loses_nothing(cluster, tmp_path, monkeypatch):
    import truespline.batch as tb

    frame = problems(12_000, seed=11).drop(columns="sigma")
    src, out = tmp_path / "in.parquet", tmp_path / "out.parquet"
    frame.to_parquet(src, index=False)
    victim = next(iter(cluster.run(os.getpid).values()))
    written = []
    write = tb.TableWriter.write

    def write_then_kill(self, part):
        # After the fifth of forty partitions, kill a worker with its tasks in flight.
        write(self, part)
        written.append(len(part))
        if len(written) == 5:
            os.kill(victim, signal.SIGKILL)

    monkeypatch.setattr(tb.TableWriter, "write", write_then_kill)
    assert run_batch(str(src), str(out), "free", partition_rows=300, client=cluster) == 12_000
    assert len(written) == 40 and victim not in cluster.run(os.getpid).values()
    got = pd.read_parquet(out)
    want = solve_frame(frame, "free")
    assert got.problem.nunique() == 12_000 and len(got) == len(want)
    assert_same_table(out, want)


def test_interrupted_cli_leaves_no_complete_looking_output(tmp_path):
    frame = problems(60_000, seed=13).drop(columns="sigma")
    src, out = tmp_path / "in.parquet", tmp_path / "out.parquet"
    frame.to_parquet(src, index=False)
    # A run started in the background by a shell without job control has
    # SIGINT ignored, and a child inherits that: the child is started with
    # a handler in place here, so that it gets the default disposition.
    inherited = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "truespline",
                "batch",
                "--in",
                str(src),
                "--out",
                str(out),
                "--model",
                "free",
                "--partition-rows",
                "500",
            ],
            stderr=subprocess.PIPE,
            text=True,
        )
    finally:
        signal.signal(signal.SIGINT, inherited)
    deadline = time.monotonic() + 60
    while not [p for p in os.listdir(tmp_path) if "partial" in p] and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "interrupted" in err
    assert not out.exists() and os.listdir(tmp_path) == ["in.parquet"]


def test_cli_batch_runs_and_reports(tmp_path):
    frame = problems(500, seed=17)
    src, out = tmp_path / "in.csv", tmp_path / "out.parquet"
    frame.to_csv(src, index=False)
    run = subprocess.run(
        [sys.executable, "-m", "truespline", "batch", "--in", str(src), "--out", str(out), "--model", "tension"],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0 and "500 problems" in run.stderr
    assert_same_table(out, solve_frame(frame, "tension"))
    bad = subprocess.run(
        [
            sys.executable,
            "-m",
            "truespline",
            "batch",
            "--in",
            str(tmp_path / "missing.csv"),
            "--out",
            str(out),
            "--model",
            "free",
        ],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1
