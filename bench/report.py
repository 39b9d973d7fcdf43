"""Regenerate docs/benchmarks.md: run every benchmark and write its output
under a description of what it measures, the command that makes it and the
machine it ran on.

Run: make bench   (or .venv/bin/python bench/report.py)
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
OUT = os.path.join(ROOT, "docs", "benchmarks.md")
PY = ".venv/bin/python"

#: (title, command, what it measures and against what; the goal)
SECTIONS = [
    (
        "Closed-form evaluation",
        "cargo bench -p truespline-core --bench eval",
        "One thread, 10⁶ arc-length samples of a segment of length 10. `state(s)` is the closed form at an "
        "arbitrary `s` (Landen descent for sn/cn/dn, ∫sn² from the Landen sums, the addition theorem with the "
        "start values); `sample(n)` steps the Jacobi values by the addition theorem and re-anchors every 32 "
        "points (agreement with `state(s)` to 1e-13 is tested). Goal: ≥ 10⁷ points/s per core.",
    ),
    (
        "Closed-form evaluation through Python",
        f"{PY} bench/bench_eval.py",
        "10⁶ points on all cores, next to SciPy's `ellipj` on as many arguments (the Jacobi functions alone, "
        "before any curve is built from them; an elastica on SciPy also needs `ellipeinc` per point).",
    ),
    (
        "Tension solver (Brunnett–Wendt, every solution of at most one period)",
        f"{PY} bench/bench_tension.py",
        "10,000 random problems (unit chord, every end direction and position, σ uniform in [0, 100]). The "
        "one-core figure is one Python call per problem. The SciPy baseline is Newton (`scipy.optimize.root`, "
        "hybr) on (κ0, κ0', L) with DOP853 inside, from 12 random starts, on 5 of the same problems; it finds "
        "some solutions, with no completeness. Goal: 20,000 problems/s per core (not met: one closed-form "
        "evaluation costs about 0.55 µs, nearly all of it the three incomplete elliptic integrals any closed "
        "form of the end point needs, and the complete search takes about 320 of them per problem).",
    ),
    (
        "Free-length curves (Horn)",
        f"{PY} bench/bench_free.py",
        "10,000 random problems (unit chord, end angles uniform in [−π/2, π/2]): every stationary σ = 0 "
        "elastica of at most one period with its stability verdict. The SciPy baseline is `solve_bvp` on the "
        "free-length BVP (κ'' = −κ³/2, the length a free parameter) from the straight start: one solution, no "
        "stability. Goal: 10,000 problems/s per core (not met: the complete σ = 0 search alone takes about "
        "180 µs per problem).",
    ),
    (
        "Fixed-length curves (Kallay)",
        f"{PY} bench/bench_length.py",
        "Random problems (unit chord, end angles in [−1.2, 1.2], length 1.1–3 chords): every stationary curve "
        "with its stability verdict, each branch through 20–26 seed tension solves traced both ways by "
        "pseudo-arclength continuation. The SciPy baseline is `solve_bvp` with σ a free parameter from the "
        "linear-angle start: one solution. Goal: 10,000 problems/s per core (not met: the seed solves alone "
        "take about 5 ms per problem, and completeness needs every branch traced).",
    ),
    (
        "Scale-invariant curves (Bruckstein–Netravali 2.8–2.12)",
        f"{PY} bench/bench_scale_invariant.py",
        "10,000 random problems (unit chord, both end angles uniform in (−π, π]): every stationary curve of at "
        "most one period. Baselines on the same problems: SciPy `solve_bvp` on the paper's TPBVP (2.10) with "
        "the constraint (2.9) at L = 1 from the linear Ψ, and SLSQP on (2.8) discretised with 100 links.",
    ),
    (
        "Discrete trajectories (Bruckstein–Netravali, sections 3–4)",
        f"{PY} bench/bench_trajectory.py",
        "Random end directions in [−1.2, 1.2] rad, scale-invariant cost. 'all' returns every stationary "
        "trajectory (KKT Newton from 7 starts plus the paper's shooting sweep up to 201 links); 'fast' is "
        "`trajectory(..., fast=True)`, one local minimum from the linear start, the kind of answer SciPy's "
        "SLSQP gives; 'batch' is `trajectory_many` on all cores. Goal: N = 100 under 50 µs per solve.",
    ),
    (
        "Batches: in process and on a Dask LocalCluster",
        f"{PY} bench/bench_batch.py",
        "`truespline batch` on Parquet input of 10⁵ and 10⁶ tension problems (σ uniform in [0, 100]), 50,000 "
        "rows per partition: in process on all cores, and on a LocalCluster of 1 and 2 worker processes with "
        "one core each (RAYON_NUM_THREADS=1), each measurement in a fresh process. Peak RSS of the client and "
        "of the largest worker; the overhead per partition is the round trip of an empty task. Goal: the "
        "2-worker cluster within 15 % of the in-process rate, peak memory independent of the input size.",
    ),
    (
        "Editor round trip (`truespline serve`)",
        f"{PY} bench/bench_server.py",
        "`POST /api/solve` on a live uvicorn server, 400 requests along a simulated drag of the end point, 200 "
        "samples per solution, each request after the previous answer as the page does. Goal: < 30 ms. The "
        "Bézier fit of an export (`bezier_tol`) costs about 0.5 ms per piece, so the page asks for it only when "
        "exporting. Then a load of 8 clients × 200 solves at once (the test's load, tests/test_server_load.py) "
        "on the default workers (one process per core): p50 and p99 latency.",
    ),
    (
        "The spline through N knots",
        "cargo bench -p truespline-solvers --bench spline",
        "One thread, tension σ = 0.5, 10 to 10,000 knots on a wave (open) or a three-lobed loop (closed): from "
        "scratch, and warm (one knot moved, `solve_spline_from`), next to libspiro on the same knots with G2 "
        "points and `{` `}` open ends: the C library (Debian's libspiro1, `run_spiro`, loaded at run time) and "
        "its Rust translation (the `spiro` crate, `setup_path` + `solve_spiro`). `cold/C` and `warm/C` are the "
        "times over the C library's. Goal: cold/C ≤ 1.0 (aim 0.5) at every size, open and closed; warm/C ≤ 0.3 "
        "at 100 knots.",
    ),
    (
        "Worst cases",
        f"{PY} bench/bench_worst.py",
        "The slowest case of each public call that the robustness campaigns found (DXF polylines of extreme "
        "curves, overlapping curves' intersections, splines through 10⁴–3·10⁴ random-walk knots and a 10³-knot walk at 1.5 times its length, the longest "
        "trajectories, 64-period fixed-length and tension solves, huge offsets): one run each, the time to the "
        "answer or the refusal and what it was. Goal: every refusal within 2 s, every answer within seconds.",
    ),
    (
        "The spline's energy next to Spiro",
        f"{PY} bench/spline_vs_spiro.py",
        "∫κ² of the MEC and L·∫κ² of the scale-invariant spline next to libspiro's curve (Debian's libspiro1, G2 "
        "points) through the same random knots. Goal: never above Spiro.",
    ),
    (
        "Geometry queries",
        f"{PY} bench/bench_geometry.py",
        "Nearest point per query and intersections per pair on elastic segments of length 2, next to the same "
        "queries on pyclothoids' clothoid (`ClosestPoint`, `IntersectionArcLengths`) through the same end poses, "
        "one Python call per query on one core, same run. Ours are global with a certificate. Repeated queries "
        "on the same curve objects (both keep per-curve state: ours the subdivision's states, Clothoids its "
        "bounding-box tree), and the first query on fresh curves, construction included. Goal: within 2× of "
        "pyclothoids per query.",
    ),
    (
        "Geometry queries in Rust, next to a kurbo cubic",
        "cargo bench -p truespline-output --bench geometry",
        "One thread, the curves and points of the section above; kurbo's `ParamCurveNearest::nearest` and "
        "`PathSeg::intersect_line` on the Hermite cubic through the same end poses (control arms L/3), what a "
        "Rust user would otherwise hold. kurbo solves a polynomial (the cubic's nearest point is a quintic's "
        "roots, its line crossings a cubic's); the elastica has no polynomial form, so ours subdivide with "
        "certified bounds. kurbo has no cubic–cubic intersection. The `StateCache` rows keep each curve's "
        "subdivision states across queries, as the Python objects do.",
    ),
    (
        "Fitting glyphs (docs/fit.md)",
        f"{PY} bench/bench_fit.py",
        "Every contour of a–z, A–Z of DejaVu Sans at tol = 1/1000 em: elastic splines (G2 and G1, "
        "scale-invariant energy, `truespline.fit_all`) next to Schneider's cubic fit (Graphics Gems 1990, "
        "bench/schneider.py) of the same contours flattened within tol/100 and cut at the same corners; piece "
        "counts and the time of the set on one core. Goals: G1 pieces ≤ Schneider's (not met: 1.09×), G2 ≤ "
        "1.5× (met), the set in ≤ 2 s (not met).",
    ),
]


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    try:
        with open("/proc/meminfo", encoding="utf-8") as f:
            mem = int(next(line.split()[1] for line in f if line.startswith("MemTotal"))) / 2**20
    except (OSError, StopIteration):
        mem = float("nan")
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, cwd=ROOT).stdout
    return (
        f"{cpu}, {os.cpu_count()} cores, {mem:.0f} GiB; {platform.system()} {platform.release()}; "
        f"Python {platform.python_version()}, {rustc}; commit {commit.strip() or 'unknown'}; "
        f"{time.strftime('%Y-%m-%d')}"
    )


def main() -> int:
    """Run every section, or (``--only TITLE``, repeatable) those named,
    replacing them in the existing file."""
    only = [sys.argv[i + 1] for i, a in enumerate(sys.argv[:-1]) if a == "--only"]
    if only:
        return update(only)
    parts = [
        "# Benchmarks",
        "",
        "Every table below is the output of the command above it, written by `make bench` "
        "(`bench/report.py`), which regenerates this file. Baselines run in the same process on the same "
        "problems. This machine's cores are shared: figures vary by about ±15 % between runs.",
        "",
        f"Machine: {machine()}.",
    ]
    for section in SECTIONS:
        body = run_section(*section)
        if body is None:
            return 1
        parts += ["", *body]
    with open(OUT, "w", encoding="utf-8") as f:
        f.write("\n".join(parts) + "\n")
    print(f"wrote {OUT}", file=sys.stderr)
    return 0


def run_section(title: str, cmd: str, text: str) -> list[str] | None:
    """The section's lines (heading, command, text, output), or None if
    the command failed."""
    print(f"running: {cmd}", file=sys.stderr)
    run = subprocess.run(cmd, shell=True, cwd=ROOT, capture_output=True, text=True)
    if run.returncode != 0:
        print(run.stdout + run.stderr, file=sys.stderr)
        print(
            f"bench/report.py: '{cmd}' failed (exit {run.returncode}); docs/benchmarks.md not written", file=sys.stderr
        )
        return None
    lines = [ln for ln in run.stdout.splitlines() if ln.strip()]
    return [f"## {title}", "", f"`{cmd}`", "", text, "", "```", *lines, "```"]


def update(titles: list[str]) -> int:
    """Re-run the sections called ``titles`` and replace them in
    docs/benchmarks.md, with the machine line of this run."""
    known = {t for t, _, _ in SECTIONS}
    if unknown := [t for t in titles if t not in known]:
        print(f"bench/report.py: no section {unknown}; sections: {sorted(known)}", file=sys.stderr)
        return 2
    with open(OUT, encoding="utf-8") as f:
        doc = f.read()
    for k, (title, cmd, text) in enumerate(SECTIONS):
        if title not in titles:
            continue
        body = run_section(title, cmd, text)
        if body is None:
            return 1
        head = f"## {title}\n"
        start = doc.find(head)
        if start < 0:
            # A new section: before the next one the file has, else at the end.
            heads = (f"## {t}\n" for t, _, _ in SECTIONS[k + 1 :])
            start = stop = next((doc.index(h) for h in heads if h in doc), len(doc))
        else:
            stop = doc.find("\n## ", start + len(head))
            stop = len(doc) if stop < 0 else stop + 1
        doc = doc[:start] + "\n".join(body) + "\n" + ("\n" if stop < len(doc) else "") + doc[stop:]
    lines = doc.split("\n")
    # Sections re-run since the last full run accumulate in the machine line.
    mark, tail = " (re-run: ", ". The others as before.)"
    for i, ln in enumerate(lines):
        if ln.startswith("Machine: "):
            before = ln.split(mark, 1)[1].split(tail, 1)[0].split("; ") if mark in ln else []
            rerun = [t for t, _, _ in SECTIONS if t in titles or t in before]
            lines[i] = f"Machine: {machine()}{mark}{'; '.join(rerun)}{tail}"
    with open(OUT, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    print(f"updated {OUT}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
