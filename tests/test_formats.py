"""Output read back by the readers of other programs: DXF by ezdxf (the
B-spline evaluated by ezdxf, the LWPOLYLINE's vertices) and SVG path data
by svgpathtools; every point of what they read lies within the tolerance
asked for of the exact curve (measured with the exact nearest-point query,
itself tested against brute force in test_nearest.py)."""

from __future__ import annotations

import subprocess
import sys

import ezdxf
import numpy as np
import pytest
import svgpathtools

import truespline as ts
from truespline.formats import dxf

CURVES = [
    ts.Elastica(2.0, 1.0, -0.5, 3.0, 0.2, 0.1, 0.3),
    ts.Elastica(0.0, 0.0, 1.0, 6.0),
    ts.Elastica(9.0, 2.9, 0.1, 5.0, -1.0, 2.0, 1.0),
]


def splines():
    t = np.linspace(0, 2 * np.pi, 8)[:-1]
    return [
        ts.spline(np.c_[np.cos(t) + 0.2 * np.cos(2 * t), np.sin(t)], closed=True, energy="scale_invariant"),
        ts.spline([(0, 0), (1, 1), (2, 0), (3, 1.5)], sigma=0.3),
    ]


@pytest.mark.parametrize("tol", [1e-4, 1e-7])
def test_dxf_bspline_read_back_by_ezdxf_is_within_tol(tmp_path, tol):
    for c in CURVES + splines():
        path = tmp_path / "c.dxf"
        dxf.write(c, str(path), tol=tol)
        (e,) = list(ezdxf.readfile(str(path)).modelspace())
        assert e.dxftype() == "SPLINE" and e.dxf.degree == 3 and e.closed == bool(getattr(c, "closed", False))
        assert len(e.fit_points) == 0  # control points, not fit points
        pts = np.array(list(e.construction_tool().approximate(3000)))[:, :2]
        assert np.max(c.distance(pts)) <= tol
        assert np.allclose(pts[0], c.point(0.0), atol=1e-12) and np.allclose(pts[-1], c.point(c.length), atol=1e-9)


def test_dxf_lwpolyline_on_request(tmp_path):
    for c in CURVES + splines():
        path = tmp_path / "p.dxf"
        dxf.write(c, str(path), tol=1e-5, polyline=True)
        (e,) = list(ezdxf.readfile(str(path)).modelspace())
        assert e.dxftype() == "LWPOLYLINE" and e.closed == bool(getattr(c, "closed", False))
        v = np.array([p[:2] for p in e.get_points()])
        assert np.max(c.distance(v)) < 1e-9
        # The chords: their midpoints within tol of the curve.
        mids = 0.5 * (v[1:] + v[:-1])
        assert np.max(c.distance(mids)) <= 1e-5


@pytest.mark.parametrize("tol", [1e-3, 1e-6])
def test_svg_path_read_back_by_svgpathtools_is_within_tol(tol):
    for c in CURVES + splines():
        # A closed path's Z closes a gap of rounding only (a zero-length line).
        path = [
            seg
            for seg in svgpathtools.parse_path(c.to_svg_path(tol))
            if not (isinstance(seg, svgpathtools.Line) and seg.length() < 1e-12)
        ]
        assert path and all(isinstance(seg, svgpathtools.CubicBezier) for seg in path)
        t = np.linspace(0, 1, 60)
        pts = np.array([[seg.point(v).real, seg.point(v).imag] for seg in path for v in t])
        # svgpathtools reads the printed decimals: allow their rounding (1e-15 relative).
        assert np.max(c.distance(pts)) <= tol * (1 + 1e-9) + 1e-13


def test_cli_dxf(tmp_path):
    out = tmp_path / "s.dxf"
    r = subprocess.run(
        [sys.executable, "-m", "truespline", "spline", "--points", "0,0 1,1 2,0 3,1", "--dxf", str(out)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 0, r.stderr
    assert [e.dxftype() for e in ezdxf.readfile(str(out)).modelspace()] == ["SPLINE"]


def test_to_dxf_methods(tmp_path):
    for c in [CURVES[0], splines()[0]]:
        path = tmp_path / "m.dxf"
        c.to_dxf(str(path), tol=1e-6)
        (e,) = list(ezdxf.readfile(str(path)).modelspace())
        pts = np.array(list(e.construction_tool().approximate(500)))[:, :2]
        assert np.max(c.distance(pts)) <= 1e-6


def test_dxf_polyline_beyond_its_vertex_budget_is_refused_at_once(tmp_path):
    # It once ran past 60 s (ezdxf builds a polyline of 10⁶ vertices slowly).
    path = tmp_path / "x.dxf"
    for c, tol in ((ts.Elastica(1.0, 0.5, 0.8, 4.0), 1e-12), (ts.Elastica(1e12, 0.0, 1e6, 1000.0), 1e-6)):
        with pytest.raises(ts.ArgumentError, match="vertices"):
            c.to_dxf(str(path), tol=tol, polyline=True)
    with pytest.raises(ts.OutOfRangeError, match="tol"):
        CURVES[0].to_dxf(str(path), tol=0.0, polyline=True)
    assert not path.exists()
