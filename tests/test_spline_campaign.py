"""The spline is the least-energy minimum: random knot sets (3–30 knots, open
and closed, gentle to zigzag, random spacing, every energy) against an
independent discretised minimisation (tests/discrete_spline.py: polylines
of M = 400 links per segment, knot angles free, L-BFGS-B from 8 starts —
the first the spline's own curve, so that a minimum with a loop is
reached too —, the
least minimum refined at 800 and 1600 links and extrapolated, Richardson
on a/M + b/M²).

Where the discretisation finds a minimum, the spline must be stable and its
energy within 1e-6 (relative) of that minimum or below it. The
discretisation's error after extrapolation is below 1e-8 relative on the
cases checked by hand (the six knots of issue 24: 1.5e-10 under tension,
6e-10 at a total length), so 1e-6 leaves the margin for the L-BFGS-B stop.

`make test` runs three sets, `make test-full` 16; the whole campaign:

    .venv/bin/python tests/test_spline_campaign.py --sets 2000 --out build/spline_campaign.jsonl
"""

from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np
import pytest

import truespline as ts
from discrete_spline import InnerFailure, Problem, minimise
from sizes import FULL
from truespline.report import spiro

MODELS = ("tension", "length", "scale_invariant", "free")
# Links per segment of the discretisation and its two refinements.
LINKS = (400, 800, 1600)
STARTS = 8
# Relative margin of the energy comparison (see the module doc).
REL = 1e-6


def knot_set(seed: int):
    """Knots and energy of campaign case `seed`: n in 3–30, open or closed,
    turn between chords of standard deviation 0.1–2 rad (gentle to
    zigzag), chords of random length (ratio up to about 5), the model
    cycling through MODELS; σ from 0.1 to 10 per squared mean chord, a
    total length 1.05–1.6 times the polygon's."""
    rng = np.random.default_rng([20261224, seed])
    model = MODELS[seed % len(MODELS)]
    closed = bool(rng.integers(2))
    n = int(rng.integers(3, 31))
    zig = 10 ** rng.uniform(-1, math.log10(2))
    if closed:
        # A star-shaped loop: angles with random gaps, radii alternating by zig.
        gaps = rng.uniform(0.4, 1.6, n)
        t = np.cumsum(gaps) / gaps.sum() * 2 * math.pi
        r = 1 + 0.15 * np.tanh(zig) * rng.choice([-1, 1]) * (-1) ** np.arange(n) + rng.normal(0, 0.05, n)
        pts = np.c_[r * np.cos(t), r * np.sin(t)]
    else:
        step = np.exp(rng.uniform(-0.8, 0.8, n - 1))
        heading = np.cumsum(np.r_[0.0, rng.normal(0, zig, n - 2)])
        pts = np.r_[[[0.0, 0.0]], np.cumsum(np.c_[step * np.cos(heading), step * np.sin(heading)], axis=0)]
    chords = np.hypot(*np.diff(np.r_[pts, pts[:1]] if closed else pts, axis=0).T)
    kw = {}
    if model == "tension":
        kw["sigma"] = float(10 ** rng.uniform(-1, 1) / np.mean(chords) ** 2)
    elif model == "length":
        kw["total_length"] = float(chords.sum() * rng.uniform(1.05, 1.6))
    return pts, closed, model, kw


def own_start(sp, problem, m):
    """The spline's own state as a start of the discretisation: its knot
    angles, each segment's end angles from its chord as the segment has
    them (a loop kept), σ (scale-invariant) or the segment lengths (total
    length, as softmax weights), and as first polylines the segments' own
    angles at the links' midpoints."""
    segs = sp.segments
    rel = (np.array([s.start[2] for s in segs]) - problem.phi, np.array([s.end[2] for s in segs]) - problem.phi)
    lengths = np.array([s.length for s in segs])
    mid = (np.arange(m) + 0.5) / m
    psi = np.array([s.theta(mid * s.length) - s.start[2] for s in segs]) + rel[0][:, None]
    extra = None
    if problem.model == "scale_invariant":
        extra = math.log(sp.sigma)
    elif problem.model == "length":
        extra = np.log(np.maximum(lengths - problem.d, 1e-12))
    return np.asarray(sp.tangents, float), rel, extra, (psi, m / lengths)


def discrete_minimum(pts, closed, model, kw, sp, seed, starts=STARTS):
    """The least discrete minimum from `starts` starts (the first the
    spline's own state where it has one), extrapolated; with the count of
    starts that reached a minimum."""
    problem = Problem(pts, closed, model, **kw)
    rng = np.random.default_rng(seed)
    runs = [(t, None, None, None) for t in problem.starts(rng, starts)]
    if len(sp.segments) == len(problem.d):
        runs = [own_start(sp, problem, LINKS[0])] + runs[: starts - 1]
    best = None
    reached = 0
    for theta0, rel, extra0, polylines in runs:
        try:
            e, x, segs, is_min = minimise(problem, theta0, LINKS[0], extra0, rel=rel, polylines=polylines)
        except InnerFailure:
            continue
        if is_min:
            reached += 1
            if best is None or e < best[0]:
                best = (e, x, segs)
    if best is None:
        return None, 0
    n = len(pts)
    energies = [best[0]]
    x, segs = best[1], best[2]
    for m in LINKS[1:]:
        extra = x[n] if model == "scale_invariant" else (x[n:] if model == "length" else None)
        # From the coarser minimum: its link angles interpolated at the
        # finer links' midpoints (the knot angles at the ends), the
        # multipliers scaled as 1/M (as w·∂Q/∂ψ is), so that Newton starts
        # next to the refined minimum rather than finding another.
        finer = (refined(segs, m), segs.w * (m / segs.m), segs.lam * (segs.m / m))
        e, x, segs, is_min = minimise(problem, x[:n], m, extra, rel=(segs.a, segs.b), polylines=finer)
        assert is_min, f"the refinement at M = {m} left the minimum"
        energies.append(e)
    e1, e2, e4 = energies
    return (8 * e4 - 6 * e2 + e1) / 3, reached


def refined(segs, m):
    """The link angles of `segs` at m links per segment: piecewise linear
    through the knot angles at the ends and the link angles at the links'
    midpoints."""
    coarse = np.r_[0.0, (np.arange(segs.m) + 0.5) / segs.m, 1.0]
    fine = (np.arange(m) + 0.5) / m
    return np.array([np.interp(fine, coarse, np.r_[a, p, b]) for a, p, b in zip(segs.a, segs.psi, segs.b)])


def spiro_energy(pts, closed, model):
    """libspiro's curve through the knots (Debian's libspiro1): its energy in
    the scale-invariant (L·∫κ²) or free-length (∫κ²) sense, None where
    libspiro does not converge or the model is another."""
    if model not in ("scale_invariant", "free"):
        return None
    try:
        bend, length = spiro.energy(pts, closed)
    except RuntimeError:
        return None
    return bend * length if model == "scale_invariant" else bend


def check(seed: int, starts: int = STARTS) -> dict:
    """One campaign case: the spline's answer against the discrete minimum
    and, for the scale-invariant and free energies, against libspiro's
    curve (a curve through the same knots: the least energy is not above
    it)."""
    pts, closed, model, kw = knot_set(seed)
    t = time.perf_counter()
    sp = ts.spline(pts, closed=closed, energy=model, **kw)
    own = sp.objective if sp.status == "ok" and sp.stable else None
    by_spiro = spiro_energy(pts, closed, model)
    e_inf, reached = discrete_minimum(pts, closed, model, kw, sp, seed, starts)
    return {
        "seed": seed,
        "knots": len(pts),
        "closed": closed,
        "model": model,
        **kw,
        "status": sp.status,
        "stable": sp.stable,
        "alternative": sp.alternative,
        "spline": own,
        "discrete": None if e_inf is None else float(e_inf),
        "starts_at_minimum": reached,
        "spiro": by_spiro,
        "ok": bool(e_inf is None or (own is not None and own <= e_inf * (1 + REL))),
        # Not above libspiro's curve, where both exist (a local minimum of
        # the free length may be above it: only the least one need not be).
        "below_spiro": bool(by_spiro is None or own is None or model == "free" or own <= by_spiro * (1 + 1e-12)),
        "seconds": round(time.perf_counter() - t, 2),
    }


# make test: one fast case of tension, scale-invariant and free length
# (the length cases take 10–500 s); make test-full: the first 16.
SEEDS = range(16) if FULL else (0, 2, 7)


@pytest.mark.campaign
@pytest.mark.parametrize("seed", SEEDS)
def test_spline_is_the_least_minimum_the_discretisation_finds(seed):
    r = check(seed)
    assert r["ok"] and r["below_spiro"], r
    if r["model"] != "free":
        # Tension, a total length and the scale-invariant energy have
        # minimisers through knots in general position.
        assert r["discrete"] is not None and r["spline"] is not None, r


def test_a_segment_on_another_branch_reaches_the_least_fixed_length_minimum():
    """Campaign case 1013: 27 open knots, a total length. Every start of
    the search along σ ends at ∫κ² = 50.9675 (σ = 0.675); the
    discretisation reaches 50.9008 (σ = 1.665, extrapolated 50.9010) from
    five of its eight starts, with the third segment at 1.99 times its
    chord (1.42 in the other). The spline reaches it from the first
    minimum with that segment on its longer two-pose curve, by the descent
    at the fixed length. The discretisation runs in `make test-full`
    (165 s)."""
    pts, closed, model, kw = knot_set(1013)
    sp = ts.spline(pts, closed=closed, energy=model, **kw)
    assert sp.status == "ok" and sp.stable is True, sp.message
    assert abs(sp.length - kw["total_length"]) < 1e-10 * kw["total_length"]
    chords = np.hypot(*np.diff(pts, axis=0).T)
    assert abs(sp.segments[2].length / chords[2] - 1.989) < 0.01
    if FULL:
        r = check(1013)
        assert r["ok"] and abs(r["spline"] - r["discrete"]) < REL * r["discrete"], r


def test_a_taut_start_reaches_the_least_closed_minimum():
    """Campaign case 1006: 25 closed knots, scale-invariant. The starts at
    the circles' σ follow the tension minima to L·∫κ² = 3482.34, above
    libspiro's curve (3311.43); the start from a taut strip (σ = 64 per
    squared mean chord) follows its minimum down to 3303.43, the
    discretisation's."""
    r = check(1006, starts=2)
    assert r["ok"] and r["below_spiro"] and r["discrete"] is not None, r
    assert abs(r["spline"] - r["discrete"]) < REL * r["discrete"], r


def test_a_total_length_beyond_the_buckling_puts_the_slack_in_one_segment():
    """Campaign case 1001: 19 open knots, a total length 1.5 times the
    polygon's. The tension minima buckle (σ < −5.2 at unit mean chord)
    before they are long enough, and their continuation along the length
    ends at a saddle ("no_stable_minimizer" once); the minimum puts the
    slack into one segment, 20 times its chord. Checked against the
    discretisation from the spline's own curve in `make test-full` (35 s;
    measured agreement 1e-11)."""
    pts, closed, model, kw = knot_set(1001)
    sp = ts.spline(pts, closed=closed, energy=model, **kw)
    assert sp.status == "ok" and sp.stable is True, sp.message
    assert abs(sp.length - kw["total_length"]) < 1e-10 * kw["total_length"]
    chords = np.hypot(*np.diff(pts, axis=0).T)
    assert max(s.length for s in sp.segments) / chords[12] > 19
    if FULL:
        r = check(1001, starts=1)
        assert r["ok"] and abs(r["spline"] - r["discrete"]) < REL * r["discrete"], r


def test_a_long_total_length_is_a_compressed_minimum():
    """Campaign case 9: four open knots, a total length 1.29 times the
    polygon's. The minimum is a compressed strip (σ = −2.99, the
    discretisation's dE/dℓ = 2.99 on every segment); the search once ended
    at the stationary point the continuation along the length reached,
    ∫κ² = 30.98, a saddle ("no_stable_minimizer"). The discretisation
    from the spline's own tangents reaches the same minimum (that from
    Catmull–Rom's tangents does not converge to one here)."""
    r = check(9, starts=2)
    assert r["ok"] and r["spline"] is not None and r["discrete"] is not None, r
    assert abs(r["spline"] - r["discrete"]) < REL * r["discrete"], r
    pts, closed, model, kw = knot_set(9)
    assert ts.spline(pts, closed=closed, energy=model, **kw).sigma < -2.9


def drag(seed: int, moves: int = 20) -> list[tuple[float, bool, bool]]:
    """Campaign case `seed` (free length skipped: it may have no minimum)
    with one random knot dragged in a random direction by 10⁻³ of the mean
    chord a move: per move the energy, stable, switched."""
    pts, closed, model, kw = knot_set(seed)
    if model == "free":
        model, kw = "scale_invariant", {}
    rng = np.random.default_rng([seed, 7])
    k = int(rng.integers(len(pts)))
    step = (
        1e-3
        * np.mean(np.hypot(*np.diff(pts, axis=0).T))
        * np.array([math.cos(a := rng.uniform(0, 2 * math.pi)), math.sin(a)])
    )
    sp = ts.spline(pts, closed=closed, energy=model, **kw)
    out = [(sp.objective, sp.stable is True, False)]
    p = pts[k].copy()
    for _ in range(moves):
        p += step
        sp = sp.moved(k, p[0], p[1])
        assert sp.status == "ok", sp.message
        assert sp.switched == ("ceased to be one" in sp.message), sp.message
        out.append((sp.objective, sp.stable is True, sp.switched))
    return out


@pytest.mark.campaign
@pytest.mark.parametrize("seed", range(50) if FULL else range(3))
def test_a_drag_stays_on_its_minimum_unless_it_says_it_switched(seed):
    """1,000 moves on 50 splines (make test-full; 60 on 3 in make test):
    every answer a minimum; on the same minimum the energy is a smooth
    function of the knot's position, so its second difference along the
    drag is O(move²) — below a tenth of the first differences (move/chord =
    10⁻³) plus the energy's rounding — where a jump to another minimum
    would make it of the order of the energy gap."""
    path = drag(seed)
    assert all(stable for _, stable, _ in path), path
    e = np.array([v for v, _, _ in path])
    switched = np.array([s for _, _, s in path])
    d1 = np.diff(e)
    d2 = np.diff(e, 2)
    for j in range(len(d2)):
        if switched[j + 1] or switched[j + 2]:
            continue
        bound = 0.1 * max(abs(d1[j]), abs(d1[j + 1])) + 1e-10 * abs(e[j + 1])
        assert abs(d2[j]) <= bound, (j, e[j : j + 3], d2[j], bound)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", type=int, default=2000)
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.out, "a") as f:
        for seed in range(a.first, a.first + a.sets):
            r = check(seed)
            f.write(json.dumps(r) + "\n")
            f.flush()
            print(json.dumps(r), flush=True)


if __name__ == "__main__":
    main()
