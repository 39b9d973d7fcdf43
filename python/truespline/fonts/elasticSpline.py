"""The filter ``truespline.fonts.ElasticSplineFilter`` and what it is made
of. The module's name follows ufo2ft's convention, so that a UFO's lib
finds the filter as ``{"namespace": "truespline.fonts", "name":
"elasticSpline"}``."""

from __future__ import annotations

import logging
from typing import Any

import numpy as np
from fontTools.pens.recordingPen import RecordingPointPen
from ufo2ft.filters import BaseFilter

import truespline as ts
from truespline._core import ArgumentError, TruesplineError

__all__ = ["LIB_KEY", "ElasticSplineFilter", "marked", "spline_contours"]

LIB_KEY = "org.truespline.splines"

log = logging.getLogger(__name__)

# Default Bézier tolerance in font units: far below the unit grid that
# compilation rounds to.
TOLERANCE = 0.01


def marked(glyph: Any) -> set[int]:
    """Indices of the contours of ``glyph`` that :data:`LIB_KEY` lists."""
    listed = glyph.lib.get(LIB_KEY, [])
    if not isinstance(listed, (list, tuple)):
        raise ArgumentError(f"glyph {glyph.name!r}: lib key {LIB_KEY} must be a list of contour identifiers or indices")
    ids = {c.identifier: k for k, c in enumerate(glyph) if getattr(c, "identifier", None)}
    found = set()
    for item in listed:
        if isinstance(item, int) and not isinstance(item, bool) and 0 <= item < len(glyph):
            found.add(item)
        elif isinstance(item, str) and item in ids:
            found.add(ids[item])
        else:
            raise ArgumentError(
                f"glyph {glyph.name!r}: {LIB_KEY} lists {item!r}, which is neither a contour identifier of the "
                f"glyph nor a contour index from 0 to {len(glyph) - 1}"
            )
    return found


def _knots(contour: Any) -> tuple[list[tuple[tuple[float, float], bool, dict]], bool, dict]:
    """A contour's on-curve points as ``((x, y), smooth, extra)`` (extra:
    the point's name and identifier, where it has them), whether it is
    closed, and the contour's own identifier; read through the point-pen
    protocol, so any UFO library's glyphs do (ufoLib2, defcon)."""
    rec = RecordingPointPen()
    contour.drawPoints(rec)
    begin = {k: v for op, _, kw in rec.value if op == "beginPath" for k, v in kw.items() if v is not None}
    knots, closed = [], True
    for op, args, kw in rec.value:
        if op != "addPoint" or args[1] is None:
            continue
        pt, segment_type, smooth, name = args
        closed = closed and segment_type != "move"
        extra = {k: v for k, v in (("name", name), ("identifier", kw.get("identifier"))) if v is not None}
        knots.append(((float(pt[0]), float(pt[1])), bool(smooth), extra))
    return knots, closed, begin


def spline_contours(
    glyph: Any, energy: str, sigma: float | None, tolerance: float, corners: str = "cusp"
) -> list[ts.Spline]:
    """Replace the marked contours of ``glyph`` in place (the others are
    drawn back point for point, in order) and return their splines;
    ``corners`` is ``"cusp"`` (points not smooth are corners) or ``"none"``."""
    chosen = marked(glyph)
    if not chosen:
        return []
    contours = list(glyph)
    glyph.clearContours()
    pen = glyph.getPointPen()
    splines = []
    for k, contour in enumerate(contours):
        if k not in chosen:
            contour.drawPoints(pen)
            continue
        try:
            sp = _draw(pen, contour, energy, sigma, tolerance, corners == "cusp")
        except TruesplineError as e:
            raise type(e)(f"glyph {glyph.name!r}, contour {k}: {e}") from None
        splines.append(sp)
    return splines


def _draw(pen: Any, contour: Any, energy: str, sigma: float | None, tolerance: float, cusps: bool) -> ts.Spline:
    """Draw the spline through ``contour``'s knots into ``pen``, knot 0
    first as the contour had it; return the spline."""
    knots, closed, begin = _knots(contour)
    if not knots:
        raise ArgumentError("it has no on-curve point to draw a spline through")
    pts = np.array([p for p, _, _ in knots], float)
    ends = (0, len(knots) - 1)
    corners = [i for i, (_, smooth, _) in enumerate(knots) if cusps and not smooth and (closed or i not in ends)]
    sp = ts.spline(pts, closed=closed, corners=corners, energy=energy, sigma=sigma)
    if sp.status == "no_solution":
        raise ArgumentError(f"no elastic spline through its {len(pts)} on-curve points: {sp.message}")
    if sp.status != "ok":
        log.warning("%s", sp.message)
    kept = set(corners)
    pen.beginPath(**begin)
    xy, _, extra = knots[0]
    pen.addPoint(xy, segmentType="curve" if closed else "move", smooth=closed and 0 not in kept, **extra)
    segments = sp.segments
    for i, seg in enumerate(segments):
        cubics = seg.to_bezier(tolerance)
        for j, c in enumerate(cubics):
            pen.addPoint((float(c[1, 0]), float(c[1, 1])))
            pen.addPoint((float(c[2, 0]), float(c[2, 1])))
            if j < len(cubics) - 1:
                pen.addPoint((float(c[3, 0]), float(c[3, 1])), segmentType="curve", smooth=True)
            elif not (closed and i == len(segments) - 1):
                # The knot itself: its coordinates as given, its name and identifier kept.
                xy, _, extra = knots[i + 1]
                pen.addPoint(xy, segmentType="curve", smooth=i + 1 not in kept, **extra)
    pen.endPath()
    return sp


class ElasticSplineFilter(BaseFilter):
    """ufo2ft filter: each marked contour (:data:`LIB_KEY`) becomes the
    elastic spline through its on-curve points. Options: ``energy`` (one of
    ``truespline.MODELS`` but ``"length"``; default ``"scale_invariant"``,
    which needs no scale), ``sigma`` (the tension of ``"tension"``, per
    square font unit), ``tolerance`` (of the cubics, font units),
    ``corners`` (``"cusp"``: points not smooth are corners; ``"none"``: every
    knot G2). Use it as a pre-filter (``pre=True``): before cu2qu and
    overlap removal."""

    _kwargs = {"energy": "scale_invariant", "sigma": None, "tolerance": TOLERANCE, "corners": "cusp"}

    def start(self) -> None:
        o = self.options
        if o.energy not in ts.MODELS or o.energy == "length":
            models = ", ".join(m for m in ts.MODELS if m != "length")
            raise ArgumentError(f"energy must be one of {models}, got {o.energy!r}")
        if not isinstance(o.tolerance, (int, float)) or not o.tolerance > 0:
            raise ArgumentError(f"tolerance must be a number of font units > 0, got {o.tolerance!r}")
        if o.corners not in ("cusp", "none"):
            raise ArgumentError(f"corners must be 'cusp' (points not smooth) or 'none', got {o.corners!r}")

    def filter(self, glyph: Any) -> bool:
        o = self.options
        return bool(spline_contours(glyph, o.energy, o.sigma, float(o.tolerance), o.corners))
