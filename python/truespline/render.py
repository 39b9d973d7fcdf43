"""Drawing curves for people: standalone SVG documents (exact Bézier paths)
and PNG images (matplotlib), plus the JSON form of a curve for machines."""

from __future__ import annotations

import math
from typing import Any, Iterable, Sequence

from truespline._core import DEFAULTS, Elastica
from truespline.files import replacing

BEZIER_TOL = DEFAULTS["bezier_tol"]

# Colours for several curves in one drawing (colour-blind safe, Okabe–Ito).
PALETTE = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000")


def finite_or_none(v: float) -> float | None:
    """JSON has no inf/NaN: such values are written as null."""
    return v if math.isfinite(v) else None


def curve_json(c: Elastica, tol: float = BEZIER_TOL, samples: int = 0) -> dict:
    """The machine form of one curve: its defining data and derived numbers,
    angles in radians. Keys are a contract: add, never rename."""
    x0, y0, t0 = c.start
    x1, y1, t1 = c.end
    out = {
        "sigma": c.sigma,
        "kappa0": c.kappa0,
        "dkappa0": c.dkappa0,
        "length": c.length,
        "start": {"x": x0, "y": y0, "theta": t0},
        "end": {"x": x1, "y": y1, "theta": t1, "kappa": float(c.kappa(c.length)), "dkappa": float(c.dkappa(c.length))},
        "regime": c.regime,
        "inflectional": c.inflectional,
        "kappa_m": c.kappa_m,
        "parameter": c.parameter,
        "period": finite_or_none(c.period),
        "periods": c.periods,
        "bending_energy": c.bending_energy,
        "total_energy": c.total_energy,
        "inflection_points": c.inflection_points(),
        "curvature_extrema": [{"s": s, "kappa": k, "is_max": m} for s, k, m in c.curvature_extrema()],
        "bounding_box": list(c.bounding_box()),
        "svg_path": c.to_svg_path(tol),
        "svg_tolerance": tol,
    }
    if samples:
        out["points"] = c.to_polyline(samples).tolist()
    return out


def _svg_frame(
    xmin: float, ymin: float, xmax: float, ymax: float, width_px: int, y_down: bool = False
) -> tuple[list[str], float]:
    """Opening tags of an SVG showing the box with a 6 % margin (y axis up,
    or SVG's own y down), and a stroke width."""
    span = max(xmax - xmin, ymax - ymin, 1e-12)
    pad = 0.06 * span
    vy = ymin - pad if y_down else -(ymax + pad)
    vx, vw, vh = xmin - pad, (xmax - xmin) + 2 * pad, (ymax - ymin) + 2 * pad
    return [
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{vx} {vy} {vw} {vh}" '
        f'width="{width_px}" height="{max(1, round(width_px * vh / vw))}">',
        "<g>" if y_down else '<g transform="scale(1,-1)">',
    ], span / 250


def svg_document(curves: Sequence[Elastica], tol: float = BEZIER_TOL, width_px: int = 640) -> str:
    """A standalone SVG drawing the curves as exact-to-`tol` Bézier paths,
    y axis up, with start (filled) and end (open) points marked."""
    boxes = [c.bounding_box() for c in curves]
    parts, stroke = _svg_frame(
        min(b[0] for b in boxes), min(b[1] for b in boxes), max(b[2] for b in boxes), max(b[3] for b in boxes), width_px
    )
    for i, c in enumerate(curves):
        col = PALETTE[i % len(PALETTE)]
        parts.append(f'<path d="{c.to_svg_path(tol)}" fill="none" stroke="{col}" stroke-width="{stroke}"/>')
        (x0, y0, _), (x1, y1, _) = c.start, c.end
        parts.append(f'<circle cx="{x0}" cy="{y0}" r="{2.5 * stroke}" fill="{col}"/>')
        parts.append(
            f'<circle cx="{x1}" cy="{y1}" r="{2.5 * stroke}" fill="white" stroke="{col}" stroke-width="{stroke}"/>'
        )
    parts += ["</g>", "</svg>", ""]
    return "\n".join(parts)


def fit_svg(splines: Sequence[Any], tol: float, y_down: bool = False, width_px: int = 640) -> str:
    """A standalone SVG of fitted splines, one ``<path>`` each (closed ones
    end in ``Z``), knots as dots; ``y_down`` keeps the input's SVG axes
    (else y up, as the other drawings)."""
    boxes = [s.bounding_box() for s in splines]
    xmin, ymin = min(b[0] for b in boxes), min(b[1] for b in boxes)
    xmax, ymax = max(b[2] for b in boxes), max(b[3] for b in boxes)
    parts, stroke = _svg_frame(xmin, ymin, xmax, ymax, width_px, y_down)
    for i, sp in enumerate(splines):
        col = PALETTE[i % len(PALETTE)]
        parts.append(f'<path d="{sp.to_svg_path(tol)}" fill="none" stroke="{col}" stroke-width="{stroke}"/>')
        for x, y in sp.knots:
            parts.append(f'<circle cx="{x}" cy="{y}" r="{1.5 * stroke}" fill="{col}"/>')
    parts += ["</g>", "</svg>", ""]
    return "\n".join(parts)


def glyph_svg(glyph: Any, splines: Sequence[Any], glyph_set: Any = None, width_px: int = 640) -> str:
    """A standalone SVG of a glyph (any object with ``draw(pen)``: its
    outline filled, drawn with fontTools' SVG pen), font units y up, the
    knots of ``splines`` as dots."""
    from fontTools.pens.boundsPen import BoundsPen
    from fontTools.pens.svgPathPen import SVGPathPen

    bounds, outline = BoundsPen(glyph_set), SVGPathPen(glyph_set)
    glyph.draw(bounds)
    glyph.draw(outline)
    xmin, ymin, xmax, ymax = bounds.bounds or (0.0, 0.0, 1.0, 1.0)
    parts, stroke = _svg_frame(xmin, ymin, xmax, ymax, width_px)
    parts.append(f'<path d="{outline.getCommands()}" fill="#d9e4f2" stroke="#1f4e8c" stroke-width="{stroke}"/>')
    for i, sp in enumerate(splines):
        col = PALETTE[i % len(PALETTE)]
        parts += [f'<circle cx="{x}" cy="{y}" r="{2 * stroke}" fill="{col}"/>' for x, y in sp.knots]
    parts += ["</g>", "</svg>", ""]
    return "\n".join(parts)


def polyline_svg(polys, best: int | None = None, width_px: int = 640) -> str:
    """A standalone SVG of polylines ((n, 2) point arrays), y axis up; the
    one at index `best` drawn thicker."""
    xs = [p[0] for poly in polys for p in poly]
    ys = [p[1] for poly in polys for p in poly]
    parts, stroke = _svg_frame(min(xs), min(ys), max(xs), max(ys), width_px)
    for i, poly in enumerate(polys):
        pts = " ".join(f"{x},{y}" for x, y in poly)
        parts.append(
            f'<polyline points="{pts}" fill="none" stroke="{PALETTE[i % len(PALETTE)]}" '
            f'stroke-width="{stroke * (2.5 if i == best else 1)}"/>'
        )
    parts += ["</g>", "</svg>", ""]
    return "\n".join(parts)


def plot(curve: Any, ax: Any = None, knots: bool = True, comb: float = 0.0, **style: Any) -> Any:
    """Draw ``curve`` (an :class:`Elastica` or a :class:`Spline`) into the
    matplotlib axes ``ax`` (a new figure's if None) and return the axes: the
    polyline within 1e-4 of its bounding box's size of the curve (its
    ``sample(tol=...)``; a segment by its count), the knots of a spline as
    dots (``knots``), and the curvature comb at ``comb`` (tips at
    ``x − comb·κ·n``; 0: none). ``style`` goes to ``ax.plot``."""
    if ax is None:
        import matplotlib.pyplot as plt

        ax = plt.figure().add_subplot()
    x0, y0, x1, y1 = curve.bounding_box()
    size = max(x1 - x0, y1 - y0, 1e-300)
    pts = curve.sample(tol=1e-4 * size).points if hasattr(curve, "knots") else curve.to_polyline(1000)
    (line,) = ax.plot(pts[:, 0], pts[:, 1], **({"lw": 1.6} | style))
    if knots and hasattr(curve, "knots"):
        k = curve.knots
        ax.plot(k[:, 0], k[:, 1], "o", color=line.get_color(), ms=4)
    if comb:
        base, tips = curve.curvature_comb(int(DEFAULTS["comb_samples"]), comb)
        for b, t in zip(base, tips):
            ax.plot([b[0], t[0]], [b[1], t[1]], color="0.6", lw=0.6)
        ax.plot(tips[:, 0], tips[:, 1], color="0.4", lw=0.8)
    ax.set_aspect("equal", adjustable="datalim")
    return ax


def plot_png(curves: Iterable[Any], path: str, title: str = "", samples: int = 1000) -> None:
    """A PNG of the curves (left) and their curvature κ(s) (right):
    :class:`truespline.Elastica` segments or whole splines (:class:`truespline.Spline`)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, axk) = plt.subplots(1, 2, figsize=(10, 4.2))
    for i, c in enumerate(curves):
        col = PALETTE[i % len(PALETTE)]
        smp = c.sample(samples)
        ax.plot(smp.x, smp.y, color=col, lw=1.6, label=f"{getattr(c, 'regime', 'spline')}, E={c.bending_energy:.4g}")
        axk.plot(smp.s, smp.kappa, color=col, lw=1.4)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(title or "curve")
    ax.legend(fontsize=8)
    axk.axhline(0, color="0.7", lw=0.8)
    axk.set_xlabel("s")
    axk.set_ylabel("κ(s)")
    axk.set_title("curvature")
    fig.tight_layout()
    try:
        # Written through replacing: savefig itself would append ".png" to
        # a name without it and write into whatever the path is.
        with replacing(path) as tmp, open(tmp, "wb") as f:
            fig.savefig(f, format="png", dpi=110)
    finally:
        plt.close(fig)
