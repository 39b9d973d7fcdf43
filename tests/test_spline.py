"""The spline through N knots against facts independent of its solver:
ODE integration of every segment, circles and lines, mirror symmetry,
extensionality, the reduced energy's gradient and Hessian from the
two-pose solver, random knot sets, bad input, pickling and the CLI."""

from __future__ import annotations

import json
import math
import pickle
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import truespline as ts
from sizes import size

ENERGIES = ["tension", "free", "length", "scale_invariant"]


def solve(points, energy="tension", **kw):
    if energy == "length" and "total_length" not in kw:
        pts = np.asarray(points, float)
        closed = kw.get("closed", False)
        chain = np.vstack([pts, pts[:1]]) if closed else pts
        kw["total_length"] = 1.15 * np.sum(np.hypot(*np.diff(chain, axis=0).T))
    return ts.spline(points, energy=energy, **kw)


def integrate(c: ts.Elastica) -> np.ndarray:
    """End state (x, y, theta, kappa) of the segment by a tight RK45
    integration of κ'' + κ³/2 − σκ/2 = 0 with x' = cos θ, y' = sin θ."""
    x0, y0, t0 = c.start

    def f(_s, u):
        x, y, t, k, dk = u
        return [math.cos(t), math.sin(t), k, dk, -0.5 * k**3 + 0.5 * c.sigma * k]

    sol = solve_ivp(f, (0.0, c.length), [x0, y0, t0, c.kappa0, c.dkappa0], method="DOP853", rtol=1e-13, atol=1e-13)
    return sol.y[:4, -1]


def check_by_ode(sp: ts.Spline) -> None:
    """Each segment, integrated from its start data, meets the next knot
    to 1e-10 of the mean chord and has the next segment's angle (1e-10)
    and, at smooth knots, its curvature (jump below 1e-9 per mean chord;
    DOP853 at rtol = atol = 1e-13 is good to ~1e-12 over a segment)."""
    n = len(sp.knots)
    segs = sp.segments
    chord = sp.length / len(segs)
    for i, c in enumerate(segs):
        x, y, t, k = integrate(c)
        q = sp.knots[(i + 1) % n]
        assert math.hypot(x - q[0], y - q[1]) < 1e-10 * chord, f"segment {i} misses knot {i + 1}"
        if i + 1 < len(segs) or sp.closed:
            nxt = segs[(i + 1) % len(segs)]
            assert abs(math.remainder(t - nxt.start[2], 2 * math.pi)) < 1e-10
            assert abs(k - nxt.kappa0) * chord < 1e-9, f"kappa jump at knot {i + 1}"


def random_knots(rng, n, closed):
    """Points on a random smooth closed or open curve (a few Fourier modes)."""
    t = np.linspace(0, 2 * np.pi, n, endpoint=not closed) if closed else np.sort(rng.uniform(0, 4, n))
    if closed:
        r = 1 + 0.25 * np.cos(2 * t + rng.uniform(0, 6)) + 0.1 * np.sin(3 * t + rng.uniform(0, 6))
        return np.c_[r * np.cos(t), r * np.sin(t)]
    return np.c_[t, 0.4 * np.sin(1.3 * t + rng.uniform(0, 6)) + 0.2 * np.cos(2.1 * t)]


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("energy", ENERGIES)
def test_segments_meet_their_knots_by_ode(energy, closed):
    rng = np.random.default_rng(7)
    pts = random_knots(rng, 7, closed)
    sp = solve(pts, energy, closed=closed)
    assert sp.status != "no_solution", sp.message
    check_by_ode(sp)
    assert np.all(np.abs(sp.kappa_jumps) < 1e-9)
    if not closed:
        last = sp.segments[-1]
        assert abs(sp.curvatures[0]) < 1e-9 and abs(last.kappa(last.length)) < 1e-9


def regular_polygon(n, r=2.0, c=(1.0, -0.5)):
    t = 0.2 + 2 * np.pi * np.arange(n) / n
    return np.c_[c[0] + r * np.cos(t), c[1] + r * np.sin(t)]


def radial_error(sp, r=2.0, c=(1.0, -0.5)):
    smp = sp.sample(2001)
    return np.max(np.abs(np.hypot(smp.x - c[0], smp.y - c[1]) - r))


def test_closed_scale_invariant_and_tension_kappa_squared_are_the_circle():
    pts = regular_polygon(7)
    si = ts.spline(pts, closed=True, energy="scale_invariant")
    assert radial_error(si) < 1e-12 and abs(si.sigma - 0.25) < 1e-12 and si.stable
    tension = ts.spline(pts, closed=True, sigma=0.25)
    assert radial_error(tension) < 1e-12


def test_mec_through_cocircular_knots_bulges_outward():
    """The MEC does not reproduce the circle (Levien 2009, the property that
    motivates the scale-invariant spline). The sign of the deviation: with
    no tension pulling the strip towards the chords, each arc bulges
    outside the circle between the knots (the tension spline with σ = κ²
    is the circle; less tension, a longer curve)."""
    pts = regular_polygon(6)
    mec = ts.spline(pts, closed=True, energy="free")
    assert mec.status == "ok", mec.message
    check_by_ode(mec)
    mids = np.array([c.point(c.length / 2) for c in mec.segments])
    radii = np.hypot(mids[:, 0] - 1.0, mids[:, 1] + 0.5)
    assert np.all(radii > 2.0 + 1e-3), radii
    assert mec.length > 2 * math.pi * 2.0


@pytest.mark.parametrize("energy", ["tension", "free", "scale_invariant"])
def test_collinear_knots_give_the_line(energy):
    pts = np.c_[[0, 1, 2.5, 4, 4.2], [0, 0.5, 1.25, 2, 2.1]]
    sp = ts.spline(pts, energy=energy)
    assert sp.status == "ok" and sp.bending_energy < 1e-20
    assert np.allclose(sp.tangents, math.atan2(0.5, 1), atol=1e-12)


@pytest.mark.parametrize("energy", ENERGIES)
def test_mirror_symmetric_knots_give_a_mirror_symmetric_spline(energy):
    pts = np.array([[-2.0, 0.0], [-1.0, 1.2], [0.0, 0.8], [1.0, 1.2], [2.0, 0.0]])
    sp = solve(pts, energy)
    assert sp.status != "no_solution", sp.message
    assert np.allclose(sp.curvatures, sp.curvatures[::-1], atol=1e-10)
    assert np.allclose(sp.tangents, -sp.tangents[::-1], atol=1e-10)


@pytest.mark.parametrize("energy", ["tension", "scale_invariant"])
@pytest.mark.parametrize("closed", [False, True])
def test_extensionality_a_knot_inserted_on_the_spline_changes_nothing(energy, closed):
    rng = np.random.default_rng(3)
    pts = random_knots(rng, 6, closed)
    sp = ts.spline(pts, closed=closed, energy=energy)
    c = sp.segments[2]
    extra = c.point(0.37 * c.length)
    more = ts.spline(np.insert(pts, 3, extra, axis=0), closed=closed, energy=energy)
    assert more.status == "ok", more.message
    assert abs(more.length - sp.length) < 1e-9 * sp.length
    assert abs(more.bending_energy - sp.bending_energy) < 1e-9 * sp.bending_energy
    assert abs(more.sigma - sp.sigma) < 1e-9 * max(sp.sigma, 1.0)
    # Up to the shorter of the two lengths (they agree to 1e-9, asserted above).
    s = np.linspace(0, min(sp.length, more.length), 301)
    assert np.max(np.abs(more.point(s) - sp.point(s))) < 1e-9


def reduced_energy(pts, thetas, sigma):
    """E(θ) = Σ min-energy G1 Hermite segments (Brunnett–Wendt's minimiser,
    by the two-pose solver, an independent algorithm) through the knots
    with tangent angles θ: the tension spline's energy as a function of the
    knot angles. Natural ends are free angles too."""
    total = 0.0
    for i in range(len(pts) - 1):
        res = ts.solve_tension((*pts[i], thetas[i]), (*pts[i + 1], thetas[i + 1]), sigma)
        total += res[0].total_energy
    return total


def test_tension_spline_is_a_minimum_of_the_reduced_energy():
    """The spline's knot angles are a stationary point of E(θ) (gradient
    by central differences below 1e-6) and a minimum (E grows along random
    directions, quadratically), as the verdict ``stable`` says."""
    pts = np.array([[0.0, 0.0], [1.0, 0.8], [2.2, 0.3], [3.0, 1.1]])
    sigma = 0.7
    sp = ts.spline(pts, sigma=sigma)
    assert sp.stable is True
    th = np.array(sp.tangents)
    e0 = reduced_energy(pts, th, sigma)
    assert abs(e0 - sp.total_energy) < 1e-9 * e0
    h = 1e-4
    for k in range(len(th)):
        d = np.zeros_like(th)
        d[k] = h
        g = (reduced_energy(pts, th + d, sigma) - reduced_energy(pts, th - d, sigma)) / (2 * h)
        assert abs(g) < 1e-6, (k, g)
    rng = np.random.default_rng(1)
    for _ in range(5):
        d = rng.normal(size=len(th))
        d *= 1e-2 / np.linalg.norm(d)
        assert reduced_energy(pts, th + d, sigma) > e0 + 1e-7


@pytest.mark.campaign
def test_random_knot_sets_end_verified_or_with_a_message():
    """1,000 random knot sets (500 in `make test`; 3 to 50, open and
    closed, the energies in turn): every solve
    ends with a verified spline or a status and message; the convergence
    rates are printed (run with -s) and must stay above the floor measured
    when this test was written (tension and scale-invariant converge on
    every set; free and fixed length on at least 90 %: the free spline
    need not exist, and a few sets have chords 1e-5 of the others)."""
    rng = np.random.default_rng(2026)
    counts = {e: [0, 0] for e in ENERGIES}
    for trial in range(size(500, 1000)):
        n = int(rng.integers(3, 51))
        closed = bool(trial % 2)
        pts = random_knots(rng, n, closed)
        energy = ENERGIES[trial % 4]
        sp = solve(pts, energy, closed=closed)
        counts[energy][1] += 1
        if sp.status == "no_solution":
            assert sp.message and not sp.segments
            continue
        counts[energy][0] += 1
        assert np.all(np.abs(sp.kappa_jumps) * sp.length / n < 1e-8)
        ends = np.array([c.end[:2] for c in sp.segments])
        assert np.max(np.hypot(*(ends - np.roll(sp.knots, -1, axis=0)[: len(ends)]).T)) < 1e-9 * max(1, sp.length)
    rates = {e: ok / total for e, (ok, total) in counts.items()}
    print("spline convergence rates:", rates)
    assert rates["tension"] == 1.0 and rates["scale_invariant"] == 1.0, rates
    assert rates["free"] >= 0.9 and rates["length"] >= 0.9, rates


@pytest.mark.parametrize(
    "kw, err",
    [
        (dict(points=[[0, 0]]), ts.OutOfRangeError),
        (dict(points=[[0, 0], [math.nan, 1]]), ts.NonFiniteError),
        (dict(points=[[0, 0], [0, 0], [1, 1]]), ts.ArgumentError),
        (dict(points=[[0, 0], [1, 1], [2, 0]], corners=[7]), ts.OutOfRangeError),
        (dict(points=[[0, 0], [1, 1], [2, 0]], corners=[1], tangents=[math.nan, 0.3, math.nan]), ts.ArgumentError),
        (dict(points=[[0, 0], [1, 1], [2, 0]], total_length=-1.0), ts.OutOfRangeError),
        (dict(points=[[0, 0], [1, 1], [2, 0]], sigma=-1.0), ts.OutOfRangeError),
        (dict(points=[[0, 0], [1, 1], [2, 0]], tangents=[0.0]), ts.ArgumentError),
        (dict(points=[[0, 0, 1], [1, 1, 1]]), ts.ArgumentError),
        (dict(points=[[0, 0], [1, 1], [2, 0]], energy="nope"), ts.ArgumentError),
    ],
)
def test_bad_input_is_a_clear_error(kw, err):
    with pytest.raises(err) as e:
        ts.spline(**kw)
    assert str(e.value)


def test_moved_pickling_and_whole_curve_queries():
    pts = random_knots(np.random.default_rng(5), 8, False)
    sp = ts.spline(pts, sigma=0.3)
    assert pickle.loads(pickle.dumps(sp)) == sp
    moved = sp.moved(3, pts[3][0] + 0.05, pts[3][1] - 0.02)
    pts2 = pts.copy()
    pts2[3] += [0.05, -0.02]
    cold = ts.spline(pts2, sigma=0.3)
    assert moved.status == "ok"
    assert abs(moved.total_energy - cold.total_energy) < 1e-10 * cold.total_energy
    # The whole-curve arc length runs through the segments in order.
    s = np.cumsum([0] + [c.length for c in sp.segments])
    assert np.allclose(sp.point(s), np.asarray(sp.knots), atol=1e-10)
    smp = sp.sample(1001)
    assert abs(smp.energy[-1] - sp.bending_energy) < 1e-10 * sp.bending_energy
    bez = sp.to_bezier(1e-6)
    assert bez.shape[1:] == (4, 2) and np.allclose(bez[0, 0], pts[0]) and np.allclose(bez[-1, 3], pts[-1])
    assert ts.spline(regular_polygon(5), closed=True).to_svg_path(1e-4).endswith("Z")


def cli(*args):
    return subprocess.run([sys.executable, "-m", "truespline", *args], capture_output=True, text=True, timeout=120)


def test_cli_json_contract_and_errors(tmp_path):
    r = cli("spline", "--points", "-1,0 0,1 1,0 2,0.5", "--tangent", "0:45", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    for key in ("problem", "status", "message", "sigma", "length", "bending_energy", "total_energy", "stable"):
        assert key in d
    assert set(d["knots"][0]) == {"x", "y", "theta", "kappa", "kappa_jump"}
    assert set(d["segments"][0]) == {"start", "sigma", "kappa0", "dkappa0", "length", "bending_energy", "inflectional"}
    assert abs(d["knots"][0]["theta"] - math.pi / 4) < 1e-12
    f = tmp_path / "k.csv"
    f.write_text("x,y\n0,0\n1,1\n2,0\n3,1\n")
    r = cli("spline", "--points-file", str(f), "--scale-invariant", "--svg", str(tmp_path / "s.svg"))
    assert r.returncode == 0 and (tmp_path / "s.svg").exists(), r.stderr
    for bad in (
        ["--points", "0,0"],
        ["--points", "0,0 1"],
        ["--points", "0,0 1,1", "--corner", "9"],
        ["--points", "0,0 1,1 2,0", "--total-length", "1"],
    ):
        r = cli("spline", *bad)
        assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr, bad


# The minimum, not a stationary point (the Rust suite checks it against
# Brunnett–Wendt's reduced energy, crates/solvers/tests/spline_minimum.rs).
SIX = [(0, 0), (1, 1), (2, 0.5), (3, 1.5), (4, 0), (5, 1)]


def test_six_plain_knots_give_a_stable_spline_below_spiro():
    sp = ts.spline(SIX)
    assert sp.status == "ok" and sp.stable is True, sp.message
    # libspiro's curve through the same knots has ∫κ² = 15.3 (issue 24's figure).
    assert sp.bending_energy < 15.3
    si = ts.spline(SIX, energy="scale_invariant")
    assert si.status == "ok" and si.stable is True, si.message


def test_free_length_without_a_minimum_returns_the_named_alternative():
    free = ts.spline(SIX, energy="free")
    si = ts.spline(SIX, energy="scale_invariant")
    assert free.status == "no_stable_minimizer" and free.alternative == "scale_invariant"
    assert "scale_invariant spline" in free.message
    assert abs(free.bending_energy - si.bending_energy) < 1e-9 * si.bending_energy
    # The curve still meets every knot (the final check of the solver).
    ends = np.array([seg.point(seg.length) for seg in free.segments])
    assert np.max(np.abs(ends - np.array(SIX[1:]))) < 1e-9
    # Pickling keeps the alternative.
    back = pickle.loads(pickle.dumps(free))
    assert back.alternative == "scale_invariant" and back.status == free.status


def test_a_drag_follows_the_minimum_continuously():
    pts = np.array(SIX, dtype=float)
    sp = ts.spline(pts)
    for step in range(30):
        pts[3, 1] += 0.01
        nxt = sp.moved(3, pts[3, 0], pts[3, 1])
        assert nxt.stable is True, nxt.message
        # On the same minimum the energy moves by O(move): |ΔE| ≤ C·0.01.
        if not nxt.switched:
            assert abs(nxt.total_energy - sp.total_energy) < 2.0, (step, nxt.total_energy, sp.total_energy)
        sp = nxt


def test_a_spline_not_found_equals_itself_and_its_pickle():
    # σ is NaN when no spline is found; equality still holds (it once did not).
    pts = [[0.04, -0.292], [-0.742, -0.55], [-0.734, -0.825], [0.56, 0.181]]
    pts += [[-2.151, -1.708], [-2.326, -2.13], [-2.112, -1.912], [0.006, -3.024]]
    sp = ts.spline(pts, closed=True, sigma=40.0)
    assert sp.status == "no_solution" and math.isnan(sp.sigma)
    assert sp == sp and pickle.loads(pickle.dumps(sp)) == sp


def test_evaluation_locates_segments_by_arc_length():
    # Many segments: each sample is its segment's state at the local arc
    # length (segments found by binary search over cumulative lengths), and
    # the energy adds up the segments before it.
    x = np.arange(2001, dtype=float)
    sp = ts.spline(np.c_[x, 0.3 * np.sin(x)])
    assert sp.status == "ok"
    segs = sp.segments
    ends = np.concatenate([[0.0], np.cumsum([c.length for c in segs])])
    energy = np.concatenate([[0.0], np.cumsum([c.bending_energy for c in segs])])
    rng = np.random.default_rng(3)
    s = np.concatenate([rng.uniform(0, ends[-1], 500), ends[:-1], [ends[-1]]])
    got = sp.evaluate(s)
    for j, v in enumerate(s):
        i = min(np.searchsorted(ends, v, side="left") - 1, len(segs) - 1)
        i = max(i, 0)
        want = segs[i].evaluate([v - ends[i]])[0]
        # (Rounding of v − ends[i], a few ulp of the knot's arc length.)
        assert np.allclose(got[j, :5], want[:5], rtol=0, atol=1e-12), (v, i)
        assert got[j, 5] == pytest.approx(energy[i] + want[5], rel=1e-14, abs=1e-14)
    assert sp.length == ends[-1]


@pytest.mark.campaign
def test_the_largest_splines_are_found():
    # LIMITS["max_knots"] knots under make test-full (10⁵ in make test): an
    # open wave and a closed circle of knots (10⁶ once ended no_solution).
    n = size(100_000, int(ts.LIMITS["max_knots"]))
    x = np.arange(n, dtype=float)
    th = 2 * np.pi * np.arange(n) / n
    for pts, closed in ((np.c_[x, 0.3 * np.sin(x)], False), (np.c_[np.cos(th), np.sin(th)] * n / 6.28, True)):
        sp = ts.spline(pts, closed=closed)
        assert sp.status == "ok" and sp.stable and sp.residual < 1e-12, sp.message
        ends = np.array([s.end[:2] for s in sp.segments[:: n // 100]])
        want = pts[(np.arange(0, n, n // 100) + 1) % n]
        # Each segment ends on its knot (to the rounding of coordinates of size n).
        assert np.max(np.abs(ends - want)) <= 1e-10 + 64 * np.finfo(float).eps * n


def test_corners_split_the_spline_into_independent_pieces():
    # Under tension the pieces between corners share nothing: the spline is
    # each piece's own open spline (natural ends at the corners), and every
    # piece is a strict local minimum, so the whole is one.
    rng = np.random.default_rng(12)
    pts = np.cumsum(rng.normal(0, 1, (40, 2)), axis=0)
    corners = [9, 17, 30]
    sp = ts.spline(pts, corners=corners, sigma=0.5)
    assert sp.status == "ok" and sp.stable
    bounds = [0, *corners, len(pts) - 1]
    segs = sp.segments
    for a, b in zip(bounds, bounds[1:]):
        piece = ts.spline(pts[a : b + 1], sigma=0.5)
        assert piece.status == "ok"
        for got, want in zip(segs[a:b], piece.segments):
            assert got == want
        last = segs[b - 1]
        assert abs(segs[a].kappa0) < 1e-9 and abs(last.kappa(last.length)) < 1e-9  # natural at the corners
    assert sp.bending_energy == pytest.approx(sum(s.bending_energy for s in segs), rel=1e-14)
    # A closed spline with one corner is the open spline around the loop from it.
    loop = ts.spline(pts[:12], closed=True, corners=[5], sigma=0.5)
    around = ts.spline(np.r_[pts[5:12], pts[:6]], sigma=0.5)
    assert loop.status == around.status == "ok"
    assert [s.start for s in loop.segments[5:] + loop.segments[:5]] == [s.start for s in around.segments]


def test_high_tension_failure_names_the_tension_and_a_tension_that_works():
    """Knots 36 apart at σ = 1 (σh² = 1300): the segments would be lines
    with layers of width sqrt(2) at the knots, beyond the search; the
    message says so and names σ = 60/h², at which the same knots solve."""
    pts = np.array([[15, 55], [35, 25], [55, 55], [75, 25], [95, 55]], float)
    sp = ts.spline(pts, sigma=1.0)
    assert sp.status == "no_solution" and "sigma*h^2 = 1300.0" in sp.message
    h = np.hypot(*np.diff(pts, axis=0).T).mean()
    assert f"sigma below {60 / h**2:.6f}" in sp.message
    ok = ts.spline(pts, sigma=0.9 * 60 / h**2)
    assert ok.status == "ok" and ok.stable is True


def random_walk(n, seed):
    a = np.random.default_rng(seed).uniform(0, 2 * np.pi, n)
    return np.cumsum(np.c_[np.cos(a), np.sin(a)], axis=0)


@pytest.mark.campaign
def test_the_search_stops_at_its_work_budget():
    # A 30,000-knot random walk: the direct Newton finds no minimum and the
    # descents would take minutes (170 s); the search stops once iterations
    # × segments reach LIMITS["spline_work"] (a descent finishes its step,
    # the direct Newton of at most 2 × 60 iterations always runs) and says so.
    budget = ts.LIMITS["spline_work"]
    pts = random_walk(size(1_000, 30_000), 3)
    sp = ts.spline(pts)
    segments = len(pts) - 1
    if size(0, 1):
        assert "LIMITS['spline_work'] = %d" % budget in sp.message, sp.message
        assert budget <= sp.iterations * segments <= budget + 2 * 60 * segments, sp.iterations
    # Under the budget: the search ran to its end, and the message has no word of it.
    if sp.iterations * segments < budget:
        assert "spline_work" not in sp.message


def test_a_spent_budget_survives_pickling_and_is_named():
    sp = ts.spline(SIX)
    state = sp.__reduce__()[1]
    spent = ts._core._spline_from_state(*state[:-1], True)
    assert "LIMITS['spline_work']" in spent.message and "lower energy may exist" in spent.message
    assert "spline_work" in pickle.loads(pickle.dumps(spent)).message
    assert "spline_work" not in sp.message
