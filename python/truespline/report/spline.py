"""Report section: the spline through N knots. The circle test (the
scale-invariant spline of co-circular knots is the circle, the MEC is not),
the extensionality test (a knot inserted on a spline changes nothing) and
the energy next to libspiro's curve through the same knots."""

from __future__ import annotations

import html

import numpy as np

from truespline.report import spiro
from truespline.report.figure import pyplot, save
from truespline.spline import spline


def knot_sets(count: int = 12, seed: int = 11):
    """Random knot sets, alternately open (a wavy row) and closed (a
    perturbed circle), 4 to 11 knots: ``(points, closed)``."""
    rng = np.random.default_rng(seed)
    for i in range(count):
        closed = i % 2 == 1
        n = int(rng.integers(4, 12))
        if closed:
            t = np.sort(rng.uniform(0, 2 * np.pi, n))
            r = 1 + 0.3 * rng.uniform(-1, 1, n)
            yield np.c_[r * np.cos(t), r * np.sin(t)], True
        else:
            x = np.cumsum(rng.uniform(0.5, 1.5, n))
            yield np.c_[x, rng.uniform(-0.6, 0.6, n)], False


def spiro_table() -> list[list[str]]:
    """Rows: knots, closed, Spiro ∫κ², MEC ∫κ² (— where it has no stable
    spline), Spiro L·∫κ², scale-invariant L·∫κ²."""
    rows = []
    for pts, closed in knot_sets():
        b, length = spiro.energy(pts, closed)
        mec = spline(pts, closed=closed, energy="free")
        si = spline(pts, closed=closed, energy="scale_invariant")
        m = f"{mec.bending_energy:.6g}" if mec.status == "ok" and mec.stable else "—"
        rows.append([str(len(pts)), str(closed), f"{b:.6g}", m, f"{b * length:.6g}", f"{si.objective:.6g}"])
    return rows


def build(out_dir: str) -> str:
    from truespline.report import table

    plt = pyplot()
    t = 0.2 + 2 * np.pi * np.arange(7) / 7
    pts = np.c_[2 * np.cos(t), 2 * np.sin(t)]
    fig, ax = plt.subplots(figsize=(5.2, 5.2))
    rows = []
    for energy, label, col in [
        ("scale_invariant", "scale_invariant", "#0072B2"),
        ("tension", "tension σ = κ²", "#009E73"),
        ("free", "free (MEC)", "#D55E00"),
    ]:
        sp = spline(pts, closed=True, energy=energy, sigma=0.25 if energy == "tension" else None)
        smp = sp.sample(1401)
        dev = np.max(np.abs(np.hypot(smp.x, smp.y) - 2.0))
        ax.plot(smp.x, smp.y, color=col, lw=1.4, label=f"{label}: max |r − 2| = {dev:.2e}")
        rows.append([label, f"{sp.sigma:.12g}", f"{sp.length:.12g}", f"{sp.bending_energy:.12g}", f"{dev:.3e}"])
    ax.plot(pts[:, 0], pts[:, 1], "ko", ms=4)
    ax.set_aspect("equal")
    ax.legend(fontsize=7, loc="lower center")
    save(fig, out_dir, "spline_circle.svg")

    rng = np.random.default_rng(3)
    x = np.sort(rng.uniform(0, 5, 6))
    base_pts = np.c_[x, 0.5 * np.sin(1.4 * x)]
    ext = []
    for energy in ("tension", "scale_invariant"):
        sp = spline(base_pts, energy=energy)
        c = sp.segments[2]
        more = spline(np.insert(base_pts, 3, c.point(0.37 * c.length), axis=0), energy=energy)
        s = np.linspace(0, min(sp.length, more.length), 301)  # the lengths agree to rounding
        ext.append(
            [
                energy,
                f"{abs(more.length - sp.length):.1e}",
                f"{abs(more.bending_energy - sp.bending_energy):.1e}",
                f"{np.max(np.abs(more.point(s) - sp.point(s))):.1e}",
            ]
        )
    if spiro.library() is not None:
        peer = table(
            ["knots", "closed", "Spiro ∫κ²", "MEC ∫κ²", "Spiro L·∫κ²", "scale-invariant L·∫κ²"], spiro_table(), left=2
        )
    else:
        peer = "<p class='note'>libspiro (Debian's libspiro1) is not installed: the energy table is left out.</p>"
    return (
        "<h2>The spline through N knots</h2>"
        "<p>Seven co-circular knots (radius 2), closed: the scale-invariant spline (σ = ∫κ²/L found by Newton) "
        "and the tension spline with σ = κ² = ¼ are the circle; the MEC (σ = 0) is not: with no tension its "
        "arcs bulge outside the circle between the knots (Levien 2009).</p>"
        + table(["energy", "σ", "length", "∫κ²", "max |r − 2|"], rows)
        + '<img src="spline_circle.svg" alt="splines through co-circular knots">'
        "<p>Extensionality: a knot inserted at 37 % of the third segment of a spline through six knots; the new "
        "spline is the same curve (differences at 301 points of equal arc length):</p>"
        + table(["energy", "|Δ length|", "|Δ ∫κ²|", "max |Δ point|"], ext)
        + "<p>Energy next to Spiro (libspiro, G2 <code>c</code> points, open ends <code>{ }</code>) on the same "
        "knots: the MEC, where it exists and is stable, has no more ∫κ² than Spiro's curve, and the "
        "scale-invariant spline no more L·∫κ² (tests/test_spline_spiro.py asserts both).</p>"
        + peer
        + f"<p class='note'>{html.escape('Computed by truespline.spline; tests/test_spline.py checks each number.')}</p>"
    )
