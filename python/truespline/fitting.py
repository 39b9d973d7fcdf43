"""From the curves users already have to true splines: the elastic spline
with the fewest knots found within a tolerance of a Bézier path, a glyph, a
trace or another curve.

The input becomes a polyline within a known sag of it (cubics flattened by
the bound ``|B''| h²/8``; points are their own polyline); the spline's
deviation is the two-sided Hausdorff distance to it, bounded above with
certainty (branch and bound over the polylines' edges, plus both sags) and
``≤ tol``. Knots are inserted where the deviation is largest until the
spline is within ``tol``, then every knot whose removal keeps it there is
removed (crate ``truespline-fit``; docs/fit.md states the method and its
guarantee). Each candidate is the exact spline of the chosen energy through
its knots, a strict local minimum.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from truespline import _core
from truespline._core import ArgumentError, Elastica, Spline

__all__ = ["FitPen", "fit", "fit_all", "contours"]

CONTINUITIES = ("G2", "G1")

# Elastica and Spline inputs are fitted through their Bézier form within
# this share of tol (so the deviation to the curve itself is at most
# fit_error + BEZIER_SHARE * tol).
BEZIER_SHARE = 1e-3

# An SVG elliptical arc becomes one cubic per at most this many radians
# (Hermite cubics: error below 2e-7 of the radius).
ARC_STEP = math.radians(15)


class FitPen:
    """A fontTools pen (``moveTo``/``lineTo``/``curveTo``/``qCurveTo``/
    ``closePath``/``endPath``) that keeps each contour as cubic Béziers, so
    that ``glyph.draw(pen)`` then :func:`fit_all` ``(pen, tol)`` fits a glyph.
    Quadratic segments are raised to cubics exactly."""

    def __init__(self, glyphSet: Any = None) -> None:
        from fontTools.pens.basePen import BasePen

        outer = self

        class _Pen(BasePen):  # type: ignore[misc]
            def _moveTo(self, pt: tuple[float, float]) -> None:
                outer._start(pt)

            def _lineTo(self, pt: tuple[float, float]) -> None:
                p0 = np.asarray(self._getCurrentPoint(), float)
                p3 = np.asarray(pt, float)
                outer._add([p0, p0 + (p3 - p0) / 3, p0 + 2 * (p3 - p0) / 3, p3])

            def _curveToOne(self, p1: Any, p2: Any, p3: Any) -> None:
                outer._add([self._getCurrentPoint(), p1, p2, p3])

            def _qCurveToOne(self, p1: Any, p2: Any) -> None:
                q0, q1, q2 = (np.asarray(p, float) for p in (self._getCurrentPoint(), p1, p2))
                outer._add([q0, q0 + 2 * (q1 - q0) / 3, q2 + 2 * (q1 - q2) / 3, q2])

            def _closePath(self) -> None:
                outer._finish(True)

            def _endPath(self) -> None:
                outer._finish(False)

        self._pen = _Pen(glyphSet)
        self.contours: list[tuple[np.ndarray, bool]] = []
        self._current: list[Any] = []

    def __getattr__(self, name: str) -> Any:
        # moveTo, lineTo, curveTo, qCurveTo, closePath, endPath, addComponent.
        return getattr(self._pen, name)

    def _start(self, pt: Any) -> None:
        self._current = []

    def _add(self, cubic: list[Any]) -> None:
        self._current.append(np.asarray(cubic, float))

    def _finish(self, closed: bool) -> None:
        if self._current:
            self.contours.append((np.stack(self._current), closed))
        self._current = []


def _svgpathtools() -> Any:
    try:
        import svgpathtools
    except ImportError as e:
        raise ImportError("fitting SVG paths needs svgpathtools: pip install 'truespline[svg]'") from e
    return svgpathtools


def _svg_cubics(d: str) -> list[tuple[np.ndarray, bool]]:
    """Each subpath of SVG path data as cubics (``svgpathtools`` parses)."""
    try:
        path = _svgpathtools().parse_path(d)
    except Exception as e:  # svgpathtools raises several kinds on malformed data
        raise ArgumentError(f"not valid SVG path data ({e}): give the d attribute of a <path>") from e
    return path_cubics(path)


def svg_file_cubics(filename: str, path_id: str | None = None) -> list[tuple[np.ndarray, bool]]:
    """Every subpath of the paths (and shapes) of an SVG file, its
    transforms applied, as cubics; only the element ``path_id`` if given."""
    svgpathtools = _svgpathtools()
    try:
        doc = svgpathtools.Document(filename)
    except OSError:
        raise
    except Exception as e:  # the XML parser's errors
        raise ArgumentError(f"{filename}: not a readable SVG file ({e})") from e
    keep = (lambda el: el.get("id") == path_id) if path_id is not None else (lambda el: True)
    paths = doc.paths(path_filter=keep)
    if not paths:
        where = f" with id {path_id!r}" if path_id is not None else ""
        raise ArgumentError(f"{filename}: no path{where} in the SVG")
    return [c for p in paths for c in path_cubics(p)]


def path_cubics(path: Any) -> list[tuple[np.ndarray, bool]]:
    """An ``svgpathtools.Path``'s subpaths as cubics, and whether each is closed."""
    svgpathtools = _svgpathtools()
    out = []
    for sub in path.continuous_subpaths():
        cubics: list[np.ndarray] = []
        for seg in sub:
            if isinstance(seg, svgpathtools.Arc):
                cubics.extend(_arc_cubics(seg))
            else:
                pts = [complex(p) for p in seg.bpoints()]
                if len(pts) == 2:
                    pts = [pts[0], pts[0] + (pts[1] - pts[0]) / 3, pts[0] + 2 * (pts[1] - pts[0]) / 3, pts[1]]
                elif len(pts) == 3:
                    pts = [pts[0], pts[0] + 2 * (pts[1] - pts[0]) / 3, pts[2] + 2 * (pts[1] - pts[2]) / 3, pts[2]]
                cubics.append(np.array([[p.real, p.imag] for p in pts]))
        if cubics:
            out.append((np.stack(cubics), bool(sub.isclosed())))
    return out


def _arc_cubics(arc: Any) -> list[np.ndarray]:
    """An SVG arc as Hermite cubics, one per at most ``ARC_STEP`` of it."""
    k = max(1, math.ceil(abs(math.radians(arc.delta)) / ARC_STEP))
    out = []
    for i in range(k):
        t0, t1 = i / k, (i + 1) / k
        p0, p1 = arc.point(t0), arc.point(t1)
        d0, d1 = arc.derivative(t0) * (t1 - t0) / 3, arc.derivative(t1) * (t1 - t0) / 3
        out.append(np.array([[z.real, z.imag] for z in (p0, p0 + d0, p1 - d1, p1)]))
    return out


def contours(data: Any, tol: float) -> list[tuple[str, np.ndarray, bool | None]]:
    """The input as contours ``(kind, array, closed)``: ``kind`` is
    ``"points"`` (an (n, 2) array) or ``"cubics"`` (an (m, 4, 2) array),
    ``closed`` None where the data do not say."""
    if isinstance(data, FitPen):
        if not data.contours:
            raise ArgumentError("the pen holds no contour: draw a glyph into it first (glyph.draw(pen))")
        return [("cubics", c, closed) for c, closed in data.contours]
    if isinstance(data, str):
        found = _svg_cubics(data)
        if not found:
            raise ArgumentError("the SVG path data hold no segment")
        return [("cubics", c, closed) for c, closed in found]
    if isinstance(data, Spline):
        return [("cubics", data.to_bezier(BEZIER_SHARE * tol), data.closed)]
    if isinstance(data, Elastica):
        return [("cubics", data.to_bezier(BEZIER_SHARE * tol), False)]
    try:
        arr = np.asarray(data, dtype=float)
    except (TypeError, ValueError) as e:
        raise TypeError(
            "data must be an (n, 2) array of points, an (m, 4, 2) array of cubic Bézier control points, "
            "an Elastica or Spline, SVG path data or a FitPen"
        ) from e
    if arr.ndim == 2 and arr.shape[1] == 2:
        return [("points", arr, None)]
    if arr.ndim == 3 and arr.shape[1:] == (4, 2):
        return [("cubics", arr, None)]
    raise ArgumentError(
        f"data of shape {arr.shape}: give an (n, 2) array of points or an (m, 4, 2) array of cubic control points"
    )


def fit_all(
    data: Any,
    tol: float,
    continuity: str = "G2",
    energy: str = "scale_invariant",
    sigma: float | None = None,
    closed: bool | None = None,
    corners: str | None = "auto",
    corner_angle: float = 10.0,
) -> list[Spline]:
    """The fit of every contour of ``data`` (see :func:`fit`), in order."""
    if continuity not in CONTINUITIES:
        raise ArgumentError(f"continuity must be one of {', '.join(CONTINUITIES)}, got {continuity!r}")
    if corners not in ("auto", None):
        raise ArgumentError(f"corners must be 'auto' (tangent breaks above corner_angle) or None, got {corners!r}")
    if isinstance(tol, bool) or not isinstance(tol, (int, float)):
        raise TypeError(f"tol must be a number (a distance > 0), got {tol!r}")
    angle = None if corners is None else math.radians(corner_angle)
    out = []
    for kind, arr, said in contours(data, tol):
        shut = said if closed is None else closed
        pts, cubics = (arr, None) if kind == "points" else (None, arr)
        out.append(_core.fit_raw(pts, cubics, tol, shut, angle, continuity, energy, sigma))
    return out


def fit(
    data: Any,
    tol: float,
    continuity: str = "G2",
    energy: str = "scale_invariant",
    sigma: float | None = None,
    closed: bool | None = None,
    corners: str | None = "auto",
    corner_angle: float = 10.0,
) -> Spline:
    """The elastic spline with the fewest knots found within ``tol`` of ``data``.

    ``data``: an (n, 2) array of ordered points (a trace or scan, dense:
    the deviation is measured to the polyline through them), an (m, 4, 2)
    array of cubic Bézier control points (one chain), an
    :class:`Elastica` or :class:`Spline`, SVG path data (one subpath), or a
    :class:`FitPen` holding one contour (several: :func:`fit_all`).

    ``continuity``: ``"G2"`` (κ continuous at every smooth knot; open ends
    natural, as the strip's) or ``"G1"`` (each knot takes the input's
    tangent; κ may jump). ``energy``: one of ``truespline.MODELS`` but
    ``"length"`` (``sigma`` the tension of ``"tension"``). ``closed``:
    None reads it from the data (a closed path, or ends within tol).
    ``corners="auto"`` keeps a corner where the input's tangent breaks by
    more than ``corner_angle`` degrees (None: no corners).

    The result's ``fit_error`` is the certified two-sided Hausdorff distance
    between the input and the spline (``≤ tol``); ``fit_report`` gives the
    largest distance per piece and where. Raises
    :class:`truespline.TruesplineError` (a ``ValueError``) with the reason
    where no fit within ``tol`` is found, ``TypeError`` for data of the
    wrong kind.
    """
    found = fit_all(data, tol, continuity, energy, sigma, closed, corners, corner_angle)
    if len(found) != 1:
        raise ArgumentError(f"data hold {len(found)} contours: fit_all(data, tol) fits each")
    return found[0]
