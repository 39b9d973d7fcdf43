"""Batches of 10⁶ tension problems: rows per second in process on all cores
and on a LocalCluster of 1 and 2 worker processes (one thread each), the
cluster's overhead per partition, and peak memory (RSS) of the client and
the workers next to the input size, for 10⁵ and 10⁶ problems.

Run: .venv/bin/python bench/bench_batch.py
"""

import os
import resource
import sys
import tempfile
import time

import numpy as np
import pandas as pd

from truespline.batch import run_batch

ROWS = 50_000


def make_input(path, n, seed=1):
    rng = np.random.default_rng(seed)
    phi = rng.uniform(0, 2 * np.pi, n)
    frame = pd.DataFrame(
        {
            "x0": np.zeros(n),
            "y0": np.zeros(n),
            "theta0": np.full(n, np.pi / 2),
            "x1": np.cos(phi),
            "y1": np.sin(phi),
            "theta1": rng.uniform(-np.pi, np.pi, n),
            "sigma": rng.uniform(0, 100, n),
        }
    )
    frame.to_parquet(path, index=False, row_group_size=ROWS)
    return os.path.getsize(path)


def peak_mib():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def timed(src, dst, client=None):
    t = time.perf_counter()
    n = run_batch(src, dst, "tension", partition_rows=ROWS, client=client)
    return n / (time.perf_counter() - t)


def child(mode, src):
    """One measurement in a fresh process (the input made by the parent), so
    that peak RSS is the batch's own."""
    from distributed import Client, LocalCluster

    size = os.path.getsize(src)
    with tempfile.TemporaryDirectory() as d:
        dst = os.path.join(d, "out.parquet")
        if mode == "local":
            rate = timed(src, dst)
            print(f"{mode} - {rate:.1f} {size / 2**20:.1f} {peak_mib():.0f} - -")
            return
        workers = int(mode)
        with (
            LocalCluster(
                n_workers=workers,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                env={"RAYON_NUM_THREADS": "1"},
            ) as c,
            Client(c) as client,
        ):
            rate = timed(src, dst, client)
            # Overhead per partition: a task that returns its (empty) input at once.
            empty = pd.DataFrame({k: [] for k in ("x0",)})
            t = time.perf_counter()
            client.gather([client.submit(len, empty, pure=False) for _ in range(200)])
            overhead = (time.perf_counter() - t) / 200 * 1e3
            wpeak = max(client.run(lambda: resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024).values())
        print(f"{mode} - {rate:.1f} {size / 2**20:.1f} {peak_mib():.0f} {wpeak:.0f} {overhead:.2f}")


def main():
    import subprocess

    print(
        f"{'run':<22} {'problems':>9} {'rows/s':>9} {'input MiB':>10} {'client MiB':>11} {'worker MiB':>11} "
        f"{'ms/partition':>13}"
    )
    rates = {}
    name = {"local": "in process, all cores", "1": "LocalCluster, 1 worker", "2": "LocalCluster, 2 workers"}
    for n in (100_000, 1_000_000):
        with tempfile.TemporaryDirectory() as d:
            src = os.path.join(d, "in.parquet")
            make_input(src, n)
            for mode in ("local", "1", "2"):
                run = [sys.executable, __file__, mode, src]
                line = subprocess.run(run, capture_output=True, text=True, check=True).stdout.split()
                rates[(mode, n)] = float(line[2])
                print(
                    f"{name[mode]:<22} {n:>9} {float(line[2]):>9.0f} {line[3]:>10} {line[4]:>11} {line[5]:>11} "
                    f"{line[6]:>13}"
                )
    n = 1_000_000
    print(
        f"2-worker cluster / in process at 10^6: {rates[('2', n)] / rates[('local', n)]:.3f}; "
        f"2 workers / 1 worker: {rates[('2', n)] / rates[('1', n)]:.2f}"
    )


if __name__ == "__main__":
    if len(sys.argv) == 3:
        child(sys.argv[1], sys.argv[2])
    else:
        main()
