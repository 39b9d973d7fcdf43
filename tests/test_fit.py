"""Fitting curves by elastic splines, checked independently of the fit's
own certificate: the deviation by dense sampling of both curves (the
input's points against the spline by its certified nearest-point query;
the spline's points against the input polyline by a k-d tree over dense
input samples), the pieces against the true spline's, κ continuity at
smooth knots, every input kind, the CLI and bad input."""

from __future__ import annotations

import json
import math
import pickle
import subprocess
import sys

import numpy as np
import pytest
from scipy.spatial import cKDTree

import truespline as ts
from sizes import size
from test_spline import random_knots

FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"


def dense_cubics(cubics: np.ndarray, n: int = 400) -> np.ndarray:
    u = np.linspace(0, 1, n)[:, None]
    v = 1 - u
    return np.vstack([v**3 * c[0] + 3 * u * v * v * c[1] + 3 * u * u * v * c[2] + u**3 * c[3] for c in cubics])


def hausdorff(sp: ts.Spline, input_pts: np.ndarray) -> float:
    """Both ways on dense samples: input points to the spline (its certified
    nearest point), spline samples to the input points (a k-d tree; the
    input is sampled densely enough that its spacing is negligible)."""
    to_spline = sp.distance(input_pts).max()
    smp = sp.sample(20 * len(sp.segments) * 50).points
    to_input = cKDTree(input_pts).query(smp)[0].max()
    return max(to_spline, to_input)


def spacing(pts: np.ndarray) -> float:
    return float(np.hypot(*np.diff(pts, axis=0).T).max())


def true_splines():
    rng = np.random.default_rng(2)
    cases = []
    for case in range(size(8, 40)):
        closed = case % 2 == 1
        energy = ["scale_invariant", "tension", "free"][case % 3]
        truth = ts.spline(random_knots(rng, int(rng.integers(3, 9)), closed), closed=closed, energy=energy)
        if truth.status == "ok" and truth.alternative is None:
            cases.append(truth)
    return cases


@pytest.mark.parametrize("truth", true_splines(), ids=lambda s: f"{s.model}-{len(s.segments)}")
def test_a_sampled_true_spline_is_fitted_within_tol(truth):
    x0, y0, x1, y1 = truth.bounding_box()
    tol = 1e-3 * max(x1 - x0, y1 - y0)
    pts = truth.sample(tol=1e-6 * tol).points
    fitted = ts.fit(pts, tol, energy=truth.model, sigma=truth.sigma if truth.model == "tension" else None)
    assert fitted.closed == truth.closed and fitted.status == "ok" and fitted.stable
    # The certificate holds, and bounds the sampled deviation (sampling
    # misses at most the spacing of the dense points).
    measured = hausdorff(fitted, pts)
    assert measured <= fitted.fit_error + spacing(pts) and fitted.fit_error <= tol
    # κ continuous at every smooth knot (the spline's residual is 1e-12 in
    # the unit-chord frame; 1e-9 relative to the largest curvature).
    kmax = np.abs(fitted.sample(2001).kappa).max()
    assert np.abs(fitted.kappa_jumps).max() <= 1e-9 * kmax
    # The fit is itself the spline of its knots.
    again = ts.spline(
        fitted.knots,
        closed=fitted.closed,
        tangents=fitted.given_tangents,
        energy=fitted.model,
        sigma=fitted.sigma if fitted.model == "tension" else None,
    )
    assert abs(again.bending_energy - fitted.bending_energy) <= 1e-9 * fitted.bending_energy
    # Pieces: recorded against the truth's (the search is not proven minimal).
    assert len(fitted.segments) <= 3 * len(truth.segments) + 2


@pytest.mark.parametrize("letter", ["o", "S", "g", "R"])
@pytest.mark.parametrize("continuity", ["G2", "G1"])
def test_glyph_contours_within_a_thousandth_of_the_em(letter, continuity):
    from fontTools.ttLib import TTFont

    font = TTFont(FONT)
    glyphs = font.getGlyphSet()
    tol = font["head"].unitsPerEm / 1000
    pen = ts.FitPen(glyphs)
    glyphs[font.getBestCmap()[ord(letter)]].draw(pen)
    fits = ts.fit_all(pen, tol, continuity=continuity)
    assert len(fits) == len(pen.contours)
    for sp, (cubics, closed) in zip(fits, pen.contours):
        assert sp.closed == closed and sp.fit_error <= tol
        outline = dense_cubics(cubics)
        if np.hypot(*(outline[-1] - outline[0])) > 1e-9:  # the implied closing line
            outline = np.vstack([outline, np.linspace(outline[-1], outline[0], 400)])
        assert hausdorff(sp, outline) <= sp.fit_error + spacing(outline)
        report = sp.fit_report
        assert report["pieces"] == len(sp.segments) and len(report["piece_errors"]) == len(sp.segments)
        assert max(e["distance"] for e in report["piece_errors"]) <= sp.fit_error
        smooth = np.setdiff1d(np.arange(len(sp.knots)), sp.corners)
        if continuity == "G1":
            # Every smooth knot takes the input's tangent there.
            assert np.all(np.isfinite(sp.given_tangents[smooth]))
        else:
            kmax = np.abs(sp.sample(4001).kappa).max()
            assert np.abs(sp.kappa_jumps[smooth]).max() <= 1e-9 * kmax


def test_every_input_kind():
    tol = 1e-3
    arc = ts.Elastica(0.5, 0.8, -0.6, 3.0)
    for data in (arc, arc.to_bezier(1e-9), arc.to_bezier(1e-9).tolist()):
        sp = ts.fit(data, tol)
        assert sp.fit_error <= tol and not sp.closed
        assert hausdorff(sp, arc.to_polyline(4000)) <= tol + 1e-3 * tol + spacing(arc.to_polyline(4000))
    circle = ts.spline([(1, 0), (0, 1), (-1, 0), (0, -1)], closed=True, energy="scale_invariant")
    sp = ts.fit(circle, tol)
    assert sp.closed and len(sp.segments) == 3  # the circle needs no more than the three first knots
    # SVG path data: lines, a quadratic, an arc; one subpath each.
    d = "M 0 0 L 10 0 Q 15 0 15 5 A 5 5 0 0 1 10 10 L 0 10 Z"
    sp = ts.fit(d, 0.01)
    assert sp.closed and sp.fit_error <= 0.01 and len(sp.corners) >= 2
    svgpathtools = pytest.importorskip("svgpathtools")
    path = svgpathtools.parse_path(d)
    pts = np.array([[z.real, z.imag] for seg in path for z in (seg.point(t) for t in np.linspace(0, 1, 500))])
    assert hausdorff(sp, pts) <= sp.fit_error + spacing(pts)
    assert len(ts.fit_all("M 0 0 L 1 1 M 5 5 C 6 6 7 5 8 5", 0.01)) == 2
    # A fitted spline pickles with its report.
    back = pickle.loads(pickle.dumps(sp))
    assert back == sp and back.fit_report == sp.fit_report


@pytest.mark.parametrize(
    "data, kw, err",
    [
        ([[0.0, 0.0]], {}, ts.OutOfRangeError),
        ([[0.0, 0.0], [float("nan"), 1.0]], {}, ts.NonFiniteError),
        ([[0.0, 0.0], [1.0, 1.0]], {"tol": 0.0}, ts.OutOfRangeError),
        ([[0.0, 0.0], [1.0, 1.0]], {"tol": -1.0}, ts.OutOfRangeError),
        ([[0.0, 0.0], [1e6, 1.0]], {"tol": 1e-9}, ts.OutOfRangeError),
        ([[0.0, 0.0], [1.0, 1.0]], {"continuity": "G3"}, ts.ArgumentError),
        ([[0.0, 0.0], [1.0, 1.0]], {"energy": "length"}, ts.ArgumentError),
        ([[0.0, 0.0], [1.0, 1.0]], {"corners": "all"}, ts.ArgumentError),
        ([[0.0, 0.0, 0.0]], {}, ts.ArgumentError),
        ("M 0 0 L", {}, ts.ArgumentError),
        ("M 0 0 L 1 1 M 5 5 L 6 6", {}, ts.ArgumentError),
        ("not a path at all", {}, ts.ArgumentError),
        (object(), {}, TypeError),
        ([[0.0, 0.0], [1.0, 1.0]], {"tol": "1"}, TypeError),
    ],
)
def test_bad_input_is_a_clear_error(data, kw, err):
    kw = {"tol": 1e-3, **kw}
    with pytest.raises(err) as e:
        ts.fit(data, **kw)
    assert len(str(e.value)) > 10


def test_large_and_noisy_traces_answer_in_bounded_time():
    # 10⁶ + 1 points: refused at once; 10⁵ points of a noisy circle: a
    # bounded answer within tol of the trace (noise 1e-4 below tol 1e-2).
    n = int(ts.LIMITS["max_fit_points"]) + 1
    with pytest.raises(ts.OutOfRangeError, match="track points"):
        ts.fit(np.c_[np.arange(n), np.zeros(n)], 1.0)
    rng = np.random.default_rng(4)
    t = np.linspace(0, 2 * math.pi, 100_000, endpoint=False)
    pts = np.c_[np.cos(t), np.sin(t)] + rng.normal(0, 1e-4, (len(t), 2))
    sp = ts.fit(pts, 1e-2)
    assert sp.closed and sp.fit_error <= 1e-2 and len(sp.segments) <= 4


def test_cli_fit(tmp_path):
    svg = tmp_path / "in.svg"
    svg.write_text(
        '<svg xmlns="http://www.w3.org/2000/svg"><g transform="translate(10,0)">'
        '<path id="w" d="M 10 80 C 40 10, 65 10, 95 80 S 150 150, 180 80"/>'
        '<path id="c" d="M 100 50 A 30 30 0 1 1 99.9 50 Z"/></g></svg>'
    )
    out = tmp_path / "out.svg"

    def run(*a):
        return subprocess.run(
            [sys.executable, "-m", "truespline", "fit", *a], capture_output=True, text=True, timeout=120
        )

    r = run("--svg", str(svg), "--path-id", "w", "--tol", "0.5", "--json", "--out", str(out))
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert {"fit_error", "pieces", "source_pieces", "knots", "segments", "problem", "status"} <= d.keys()
    assert d["fit_error"] <= 0.5 and d["source_pieces"] == 2 and d["pieces"] == len(d["segments"])
    # The transform applied: the first knot is the path's start moved by 10.
    assert d["problem"]["points"][0] == {"x": 20.0, "y": 80.0}
    assert out.read_text().count("<path") == 1
    r = run("--svg", str(svg), "--tol", "0.5", "--json")
    assert r.returncode == 0 and len(json.loads(r.stdout)["contours"]) == 2
    r = run("--glyph", f"{FONT}:o", "--tol", "2", "--g1")
    assert r.returncode == 0 and "2 contour(s)" in r.stdout, r.stderr
    for bad in (
        ["--svg", str(svg), "--tol", "0"],
        ["--svg", str(svg), "--path-id", "nope", "--tol", "1"],
        ["--glyph", f"{FONT}:nosuchglyph", "--tol", "1"],
        ["--glyph", "nofont", "--tol", "1"],
    ):
        r = run(*bad)
        assert r.returncode == 2 and r.stderr.count("\n") == 1, (bad, r.stderr)
