"""Report section: Bruckstein & Netravali 1990. The continuous scale-invariant
curves (2.8–2.12) and their discrete approximation's convergence; figures
3–8 (optimal trajectories and the shooting functions ψ(Ψ1; λ), δ(Ψ1; λ) of
(3.6)), the paper's Ψ1 and λ ranges next to ours, figures 9–10 (weights on
the middle third, 4.4) and a barrier figure (4.6–4.7) for m = 2, 4, 8."""

from __future__ import annotations

import math

import numpy as np

from truespline import _core
from truespline.report.figure import pyplot, save
from truespline.solve import solve_scale_invariant
from truespline.trajectory import trajectory

PI = math.pi
# (figure, Ψ0, links, λ range and step, Ψ1 range), from the captions. Fig. 3's
# λ range is printed "[0.26, 0.24]" (read as [−0.26, 0.24]); fig. 7's caption
# says ψ0 = π/2 where the text and its Ψ1 range say −π/2.
FIGURES = [
    (3, 0.0, 10, (-0.26, 0.24, 0.026), (-PI / 4, PI / 4)),
    (4, 0.0, 100, (-0.0021, 0.0021, 0.00021), (-0.1, 0.1)),
    (5, -PI / 4, 10, (-0.036, 0.18, 0.03), (-PI / 4 - PI / 8, PI / 4)),
    (6, -PI / 4, 100, (-0.003, 0.0015, 0.0003), (-PI / 4 - 0.05, -PI / 4 + 0.1)),
    (7, -PI / 2, 10, (-0.45, 0.09, 0.045), (-PI / 2, 0.0)),
    (8, -PI / 2, 100, (-0.0036, 0.0009, 0.0003), (-PI / 2, -PI / 2 + 0.14)),
]
END_ANGLES = np.linspace(-PI, PI, 25)[1:-1]


def _continuous() -> str:
    from truespline.report import table

    rows = []
    for p0, p1 in [(PI / 2, -PI / 2), (0.6, -0.6), (0.3, 0.1), (-0.7, 0.2), (1.0, 0.5), (PI / 2, PI / 2)]:
        res = solve_scale_invariant((0.0, 0.0, p0), (1.0, 0.0, p1))
        b = res.minimizer
        assert b is not None, "symmetric data have a minimiser"
        turn = float(b.curve.theta(b.length) - b.curve.theta(0.0))
        disc = [(n - 1) * trajectory(n, p0, p1).cost for n in (10, 100, 1000)]
        rows.append(
            [
                f"({p0:.4g}, {p1:.4g})",
                len(res),
                b.curve.regime,
                f"{b.scale_invariant_energy:.10f}",
                f"{turn * turn:.10f}",
                f"{b.sigma * b.length - b.bending_energy:.1e}",
            ]
            + [f"{d:.6f}" for d in disc]
        )
    return (
        "<h3>Continuous curves of least C* = L·∫κ² (eqs. 2.8–2.12)</h3>"
        "<p>Unit chord, tangent angles Ψ0, Ψ1 relative to it. Every stationary curve is an elastica with "
        "σ = ∫κ²/L whose end force is perpendicular to the chord (the paper's 2Ψ'' = λ cos Ψ); "
        "<code>solve_scale_invariant</code> finds all of them of at most one period by a univariate search over "
        "the force direction. The minimiser's C* is next to the bound (ΔΨ)² of (2.12) (equal for the circular "
        "arcs of symmetric data) and to the discrete optimum (N+1 links, N·C*_D with N turns). "
        "Misprints corrected: the induced ΔX below (2.9) is ∫cos Ψ, and the first integral (2.11) is "
        "Ψ'² = λ sin Ψ + η.</p>"
        + table(
            [
                "(Ψ0, Ψ1)",
                "solutions",
                "minimiser",
                "C*",
                "(ΔΨ)²",
                "σL − ∫κ²",
                "discrete, 10 links",
                "100 links",
                "1000 links",
            ],
            rows,
        )
        + "<p class='note'>The discrete optimum converges to the continuous one at first order in N (measured order "
        "1.00 between 640 and 1280 links, tests/test_scale_invariant.py): the discrete end directions are those "
        "of the first and last links, half a link from the ends.</p>"
    )


def _family(fig, p0, links, lam_range, p1_range, out_dir):
    plt = pyplot()
    f, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    measured = []
    for pn in END_ANGLES:
        t = trajectory(links, p0, float(pn))
        if t.status != "ok":
            continue
        pts = np.asarray(t.points)
        ax[0].plot(pts[:, 0], pts[:, 1], lw=0.8)
        measured.append((t.psi[1], t.lam))
    ax[0].set_aspect("equal")
    ax[0].set_title(f"(a) minimisers, Ψ0 = {p0:.4g}, {links} links, ΨN over (−π, π)")
    lo, hi, step = lam_range
    p1 = np.linspace(*p1_range, 600)
    for lam in np.arange(lo, hi + 0.5 * step, step):
        end, delta = _core.shoot_scale_invariant(links, p0, p1.tolist(), float(lam))
        ax[1].plot(p1, end, lw=0.8)
        ax[2].plot(p1, delta, lw=0.8)
    ax[1].axhspan(-PI, PI, color="0.93", zorder=0)
    ax[1].set_ylim(-2 * PI, 2 * PI)
    ax[1].set_title("(b) ΨN = ψ(Ψ1; λ)")
    ax[2].axhline(0, color="0.5", lw=0.7)
    ax[2].set_ylim(-links / 2, links / 2)
    ax[2].set_title("(c) ΔY = δ(Ψ1; λ)")
    for a in ax[1:]:
        a.set_xlabel("Ψ1")
    f.suptitle(f"Figure {fig}: λ from {lo} to {hi} step {step} (the caption's)")
    name = f"bn_fig{fig}.svg"
    save(f, out_dir, name)
    return name, measured


def _weights_and_barrier(out_dir) -> str:
    plt = pyplot()
    links, n = 100, 99
    p0, pn = PI / 3, -PI / 3
    f, ax = plt.subplots(1, 2, figsize=(12, 4.2))
    for panel, ws in [(0, (1.0, 10.0, 100.0)), (1, (1.0, 0.1, 0.01))]:
        for w in ws:
            # (4.4): W_i = w for turns i in [(N+1)/3, 2(N+1)/3].
            weights = [w if (n + 1) / 3 <= i <= 2 * (n + 1) / 3 else 1.0 for i in range(1, n + 1)]
            t = trajectory(links, p0, pn, weights=weights)
            pts = np.asarray(t.points)
            ax[panel].plot(pts[:, 0], pts[:, 1], label=f"w = {w:g}, C*_W = {t.cost:.4f}")
        ax[panel].set_aspect("equal")
        ax[panel].legend(fontsize=8)
        ax[panel].set_title(f"Figure {9 + panel}: 100 links, Ψ0 = π/3, ΨN = −π/3")
    save(f, out_dir, "bn_fig9_10.svg")

    p0, pn = PI / 2, 0.0
    base = trajectory(links, p0, pn)
    k = 0.8 * float(np.abs(np.diff(base.psi)).max())
    f, ax = plt.subplots(1, 2, figsize=(12, 4.2))
    rows = []
    for m in (2, 4, 8):
        t = trajectory(links, p0, pn, barrier=(k, m))
        pts = np.asarray(t.points)
        turns = np.abs(np.diff(t.psi))
        ax[0].plot(pts[:, 0], pts[:, 1], label=f"m = {m}")
        ax[1].plot(np.arange(1, links), turns, label=f"m = {m}")
        rows.append([m, f"{t.cost:.6f}", f"{turns.max():.6f}", f"{turns.max() / k:.4f}"])
    ax[1].axhline(k, color="0.4", ls="--", lw=0.8, label="K")
    ax[0].set_aspect("equal")
    for a in ax:
        a.legend(fontsize=8)
    ax[0].set_title(f"Barrier ρ = |Δ/K|^m, 100 links, Ψ0 = π/2, ΨN = 0, K = {k:.5f}")
    ax[1].set_title("|Ψi − Ψi−1| per turn")
    save(f, out_dir, "bn_barrier.svg")
    from truespline.report import table

    return (
        "<h3>Weighted energies (4.2–4.4), figures 9 and 10</h3><p>Weights w on the turns of the middle third; "
        "the paper does not give its end directions, so these use Ψ0 = π/3, ΨN = −π/3 (a circular arc for w = 1). "
        "As the paper says, the curve straightens where w is large and bends where it is small.</p>"
        "<img src='bn_fig9_10.svg' alt='weighted designs'>"
        "<h3>Curvature barrier (4.5–4.7)</h3><p>K is 0.8 times the largest turn of the unweighted optimum (m = 2). "
        "As m grows, turns above K cost more and more and turns below it less and less: the largest turn is pushed "
        "below K and the turns even out, so ρ acts as a barrier |Δ| ≤ K. The printed "
        "barrier recursion is the one for exponent 2m; the corrected one (derived from the Lagrangian) is used.</p>"
        "<img src='bn_barrier.svg' alt='barrier designs'>"
        + table(["m", "cost Σρ", "largest turn", "largest turn / K"], rows, left=0)
    )


def build(out_dir: str) -> str:
    from truespline.report import table

    parts = [
        _continuous(),
        "<h3>Discrete optimal trajectories: figures 3–8</h3><p>Panel (a): the minimiser for each "
        "end direction ΨN on a grid over (−π, π), scaled to ΔX = 1. Panels (b), (c): the paper's shooting "
        "functions (3.6) over its Ψ1 range for its λ values; trajectories are where δ = 0 with ψ in [−π, π] "
        "(shaded).</p>",
    ]
    rows = []
    for fig, p0, links, lam, p1r in FIGURES:
        name, measured = _family(fig, p0, links, lam, p1r, out_dir)
        parts.append(f"<img src='{name}' alt='figure {fig}'>")
        m1 = [m[0] for m in measured]
        ml = [m[1] for m in measured]
        rows.append(
            [
                fig,
                f"{p0:.4f}",
                links,
                f"[{p1r[0]:.4f}, {p1r[1]:.4f}]",
                f"[{min(m1):.4f}, {max(m1):.4f}]",
                f"[{lam[0]}, {lam[1]}]",
                f"[{min(ml):.5f}, {max(ml):.5f}]",
            ]
        )
    parts.append(
        "<p>Ranges of the first direction Ψ1 and of λ (the multiplier of Σ sin Ψi in (3.4), unit links): the paper's "
        "captions (the ranges it plotted) next to those of our minimisers to "
        f"{len(END_ANGLES)} end directions over (−π, π). The paper's summary: about π/2 around Ψ0 and λ in "
        "[−1, 1] for 10 links; about 0.2 rad and λ in [−0.01, 0.01] for 100 links.</p>"
        + table(
            ["figure", "Ψ0", "links", "Ψ1 range (paper)", "Ψ1 range (ours)", "λ range (paper)", "λ range (ours)"],
            rows,
            left=0,
        )
    )
    parts.append(_weights_and_barrier(out_dir))
    return "<h2>Bruckstein &amp; Netravali: scale-invariant energy and discrete trajectories</h2>" + "".join(parts)
