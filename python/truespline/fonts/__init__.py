"""Elastic splines in fonts: a ufo2ft filter that replaces the marked
contours of each glyph by the elastic spline through their on-curve points
(docs/fonts.md states the convention).

A contour is *marked* when the glyph's lib key :data:`LIB_KEY` lists it,
by its UFO identifier (a string) or its index (an integer). Its on-curve
points are the knots: a ``smooth`` point is a G2 knot, any other a corner;
a closed contour is a closed spline, an open one has natural ends. Off-curve
points are ignored (they are what the filter writes). The replacement is
cubic, within ``tolerance`` font units of the exact spline, each knot an
on-curve point that keeps its name and identifier; ``fontmake`` turns it
into quadratics for TrueType after the pre-filters (cu2qu).

Run it from the UFO's lib (``com.github.googlei18n.ufo2ft.filters``:
``{"namespace": "truespline.fonts", "name": "elasticSpline", "pre": true}``)
or ``fontmake -u Font.ufo --filter "truespline.fonts::ElasticSplineFilter(pre=True)"``.
Needs ``pip install truespline[fonts]``.
"""

from truespline.fonts.elasticSpline import LIB_KEY, TOLERANCE, ElasticSplineFilter, marked, spline_contours

__all__ = ["LIB_KEY", "TOLERANCE", "ElasticSplineFilter", "marked", "spline_contours"]
