"""The server under heavy and concurrent requests (loopback only): the time
limit stops the work, the admission cap answers 503 with Retry-After, and a
load of 8 clients × 200 solves gets no 5xx while health answers throughout
and memory and threads return to their baseline."""

import concurrent.futures
import json
import os
import statistics
import threading
import time

import httpx
from starlette.testclient import TestClient

from truespline.server.app import create_app

GOOD = {"start": {"x": -1.0, "y": 0.0, "theta": 0.5}, "end": {"x": 1.0, "y": 0.0, "theta": -0.5}, "model": "tension"}
GOOD["sigma"] = 2.0
# About 5 s of solving on one core (374 fixed-length solutions, 64 periods).
HEAVY = {
    "start": {"x": 0.0, "y": 0.0, "theta": 1.0},
    "end": {"x": 1.0, "y": 0.0, "theta": 1e6},
    "model": "length",
    "length": 30.0,
    "periods": 64,
}


def _stat(pid):
    """(parent pid, CPU seconds, resident bytes) of a process from /proc."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    tick, page = os.sysconf("SC_CLK_TCK"), os.sysconf("SC_PAGE_SIZE")
    return int(fields[1]), (int(fields[11]) + int(fields[12])) / tick, int(fields[21]) * page


def _tree():
    """CPU seconds and resident bytes of this process and all its descendants."""
    procs = {}
    for name in os.listdir("/proc"):
        if name.isdigit():
            try:
                procs[int(name)] = _stat(name)
            except (OSError, IndexError):
                pass
    mine, frontier = {os.getpid()}, [os.getpid()]
    while frontier:
        parent = frontier.pop()
        for pid, (ppid, _, _) in procs.items():
            if ppid == parent and pid not in mine:
                mine.add(pid)
                frontier.append(pid)
    return sum(procs[p][1] for p in mine if p in procs), sum(procs[p][2] for p in mine if p in procs)


def _threads():
    return len(os.listdir("/proc/self/task"))


def _settled_cpu(window=1.0):
    """CPU seconds the process tree uses over ``window`` seconds of idling."""
    before, _ = _tree()
    time.sleep(window)
    return _tree()[0] - before


def _round_trip(c):
    """Median seconds of 10 light solves, one after another."""
    times = []
    for _ in range(10):
        t = time.perf_counter()
        assert c.post("/api/solve", json=GOOD).status_code == 200
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def test_time_limit_stops_the_work():
    with TestClient(create_app(time_limit=0.5, processes=2), raise_server_exceptions=False) as c:
        assert c.post("/api/solve", json=GOOD).status_code == 200  # workers started
        time.sleep(0.5)
        threads, (_, rss), idle = _threads(), _tree(), _round_trip(c)
        clock = time.perf_counter()
        with concurrent.futures.ThreadPoolExecutor(4) as ex:
            answers = list(ex.map(lambda _: c.post("/api/solve", json=HEAVY), range(4)))
        waited = time.perf_counter() - clock
        assert all(a.status_code == 503 and "stopped" in a.json()["error"] for a in answers)
        # Two rounds of two ended solves (2 × 0.5 s and the restarts), not
        # 20 s of solving.
        assert waited < 8.0, waited
        time.sleep(1.5)  # the pool replaces the ended processes
        assert _settled_cpu() < 0.3, "ended solves still use CPU"
        assert _threads() <= threads + 2
        assert _tree()[1] < rss + 100e6
        # No slower than before, with a wide margin: on a loaded machine
        # (CI beside other jobs) a light solve's round trip varies by tens of ms.
        assert _round_trip(c) < 4 * idle + 0.05


def test_beyond_capacity_is_503_with_retry_after():
    with TestClient(create_app(time_limit=3.0, processes=1, queue=0), raise_server_exceptions=False) as c:
        assert c.post("/api/solve", json=GOOD).status_code == 200
        with concurrent.futures.ThreadPoolExecutor(1) as ex:
            heavy = ex.submit(c.post, "/api/solve", json=HEAVY)
            time.sleep(0.5)
            r = c.post("/api/solve", json=GOOD)
            assert r.status_code == 503 and r.headers["Retry-After"] == "1" and "busy" in r.json()["error"]
            assert c.get("/api/health").status_code == 200
            assert heavy.result().status_code == 503
        assert c.post("/api/solve", json=GOOD).status_code == 200


def test_answers_are_bounded_in_size():
    with TestClient(create_app(), raise_server_exceptions=False) as c:
        # About 380 solutions × 2000 samples: 76 MB of JSON unbounded.
        big = dict(GOOD, start={"x": 0.0, "y": 0.0, "theta": 1.0}, end={"x": 1.0, "y": 0.0, "theta": -2.0})
        r = c.post("/api/solve", json=dict(big, sigma=5.0, periods=64, samples=2000))
        assert r.status_code == 400 and "fewer samples" in r.json()["error"]


def load(url, clients=8, solves=200):
    """Latencies (s) of ``clients × solves`` solves and the status codes seen,
    with a health poll alongside; used by bench/bench_server.py too."""
    codes, latencies, health = {}, [], []
    stop = threading.Event()

    def poll():
        with httpx.Client(base_url=url, timeout=10.0) as h:
            while not stop.is_set():
                t = time.perf_counter()
                health.append((h.get("/api/health").status_code, time.perf_counter() - t))
                time.sleep(0.05)

    def client(i):
        body = json.dumps(dict(GOOD, sigma=1.0 + i)).encode()
        with httpx.Client(base_url=url, timeout=30.0, headers={"Content-Type": "application/json"}) as h:
            for _ in range(solves):
                t = time.perf_counter()
                r = h.post("/api/solve", content=body)
                latencies.append(time.perf_counter() - t)
                codes[r.status_code] = codes.get(r.status_code, 0) + 1

    poller = threading.Thread(target=poll)
    poller.start()
    with concurrent.futures.ThreadPoolExecutor(clients) as ex:
        list(ex.map(client, range(clients)))
    stop.set()
    poller.join()
    return latencies, codes, health


def test_load_8_clients_200_solves(server):
    with httpx.Client(base_url=server) as h:
        assert h.post("/api/solve", json=GOOD).status_code == 200
    time.sleep(0.5)
    threads, (_, rss) = _threads(), _tree()
    latencies, codes, health = load(server)
    assert codes == {200: 1600}, codes
    assert health and all(code == 200 for code, _ in health)
    time.sleep(1.0)
    assert _tree()[1] < rss + 100e6 and _threads() <= threads + 2
    q = statistics.quantiles(latencies, n=100)
    print(f"p50 {q[49] * 1e3:.1f} ms, p99 {q[98] * 1e3:.1f} ms")
