"""Editor round trip: POST /api/solve on a live `truespline serve` (uvicorn,
solves in worker processes), for the tension model at σ = 2 with 200
samples per solution, over a simulated drag of the end point (each request
waits for the previous answer, as the editor does). Prints the median and
95th percentile; then the load of tests/test_server_load.py (8 clients ×
200 solves at once, loopback) with its p50 and p99 latency.

Run: .venv/bin/python bench/bench_server.py
"""

import json
import math
import os
import socket
import statistics
import sys
import threading
import time
import urllib.request

import uvicorn

from truespline.server.app import create_app

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))
from test_server_load import load  # noqa: E402


def main():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    srv = uvicorn.Server(uvicorn.Config(create_app(), host="127.0.0.1", port=port, log_level="warning"))
    threading.Thread(target=srv.run, daemon=True).start()
    while not srv.started:
        time.sleep(0.05)
    for model in ("tension", "scale_invariant"):
        times = []
        for i in range(400):
            a = 2 * math.pi * i / 400
            req = {
                "start": {"x": -1, "y": 0, "theta": 1.0},
                "end": {"x": 1 + 0.5 * math.cos(a), "y": 0.5 * math.sin(a), "theta": -0.8 + a},
                "model": model,
                "sigma": 2.0,
                "samples": 200,
            }
            t = time.perf_counter()
            with urllib.request.urlopen(
                urllib.request.Request(f"http://127.0.0.1:{port}/api/solve", data=json.dumps(req).encode())
            ) as r:
                json.load(r)
            times.append(1e3 * (time.perf_counter() - t))
        times.sort()
        print(
            f"{model:16s} round trip: median {statistics.median(times):6.2f} ms, 95th percentile {times[int(0.95 * len(times))]:6.2f} ms"
        )
    latencies, codes, _ = load(f"http://127.0.0.1:{port}")
    q = statistics.quantiles(latencies, n=100)
    print(f"load 8 clients x 200 solves: p50 {q[49] * 1e3:6.2f} ms, p99 {q[98] * 1e3:6.2f} ms, statuses {codes}")
    srv.should_exit = True


if __name__ == "__main__":
    main()
