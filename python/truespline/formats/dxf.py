"""DXF output through ezdxf (``pip install '.[cad]'``).

A curve (an :class:`truespline.Elastica` or a :class:`truespline.Spline`)
is written as one control-point B-spline of degree 3: the Bézier fit within
``tol`` with every interior knot of multiplicity 3, so the B-spline *is*
the Bézier chain (not a fit-point spline, which CAD programs complete with
their own interpolation). With ``polyline=True`` an LWPOLYLINE instead,
its vertices spaced so that the sagitta ``h²κ_max/8`` of every chord stays
below ``tol``.
"""

from __future__ import annotations

import io
import math
from typing import Any

import numpy as np

from truespline._core import DEFAULTS, ArgumentError, OutOfRangeError
from truespline.files import replacing

#: Most LWPOLYLINE vertices one curve may get: ezdxf builds the entity in
#: time growing faster than the count (20,000 vertices in 0.4 s, 40,000 in
#: 2.5 s, 100,000 in 20 s), so beyond this the polyline is refused at once
#: (the B-spline, within the same tol, has a piece budget of its own).
MAX_POLYLINE_VERTICES = 20_000

BEZIER_TOL = DEFAULTS["bezier_tol"]


def _ezdxf():
    try:
        import ezdxf
    except ImportError:
        raise ImportError("DXF output needs ezdxf: pip install '.[cad]'") from None
    return ezdxf


def bspline_data(curve, tol: float) -> tuple[np.ndarray, list[float]]:
    """Control points (m·3 + 1, 2) and knots of the degree-3 B-spline that
    equals the Bézier fit of ``curve`` within ``tol``."""
    bez = curve.to_bezier(tol)
    pts = np.vstack([bez[0, :1]] + [b[1:] for b in bez])
    m = len(bez)
    knots = [0.0] * 4 + [float(k) for k in range(1, m) for _ in range(3)] + [float(m)] * 4
    return pts, knots


def polyline_points(curve, tol: float) -> np.ndarray:
    """Vertices along ``curve`` with every chord's sagitta below ``tol``."""
    if not (math.isfinite(tol) and tol > 0):
        raise OutOfRangeError(f"tol = {tol} is out of range: expected a finite tol > 0")
    segs = curve.segments if hasattr(curve, "segments") else [curve]
    kmax = max(max(abs(s.kappa_m), 1e-300) for s in segs)
    h = math.sqrt(8 * tol / kmax)
    need = max(2.0, math.ceil(curve.length / h) + 1)
    if not need <= MAX_POLYLINE_VERTICES:
        raise ArgumentError(
            f"a polyline within tol = {tol} would need more than {MAX_POLYLINE_VERTICES} vertices: "
            "give a larger tol or write the B-spline"
        )
    return curve.sample(int(need)).points


def document(curves, tol: float = BEZIER_TOL, polyline: bool = False) -> Any:
    """An ezdxf document holding ``curves`` (one curve or a list): each a
    B-spline (or an LWPOLYLINE) within ``tol`` of the exact curve; a closed
    spline's entity is closed."""
    ezdxf = _ezdxf()
    if not isinstance(curves, (list, tuple)):
        curves = [curves]
    for i, c in enumerate(curves):
        if not c.length > 0:
            raise ArgumentError(f"curve {i} has length {c.length}: a DXF entity needs a curve of positive length")
    doc = ezdxf.new("R2010")
    msp = doc.modelspace()
    for c in curves:
        closed = bool(getattr(c, "closed", False))
        if polyline:
            msp.add_lwpolyline(polyline_points(c, tol).tolist(), format="xy", close=closed)
        else:
            pts, knots = bspline_data(c, tol)
            entity = msp.add_open_spline([tuple(p) for p in pts], degree=3, knots=knots)
            # Clamped, its last control point the first: the curve closes; the
            # flag tells a CAD program so (a closed profile, a region).
            entity.closed = closed
    return doc


def write(curves, path: str, tol: float = BEZIER_TOL, polyline: bool = False) -> None:
    """Write :func:`document` of ``curves`` to the DXF file ``path``."""
    doc = document(curves, tol, polyline)
    with replacing(path) as tmp:
        doc.saveas(tmp)


def text(curves, tol: float = BEZIER_TOL, polyline: bool = False) -> str:
    """:func:`document` of ``curves`` as DXF text."""
    buf = io.StringIO()
    document(curves, tol, polyline).write(buf)
    return buf.getvalue()
