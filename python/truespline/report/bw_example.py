"""Report section: Brunnett–Wendt's worked example (section 5, figure 1):
every intermediate number next to the paper's, both objective functions
with their subdivision points and zeros, and all solution curves."""

from __future__ import annotations

import math

import numpy as np

from truespline import _core
from truespline.report.figure import pyplot, save
from truespline.solve import solve_tension

# BW section 5, normalised data as printed.
P = (0.868, -0.497)
V = (-0.917, -0.398)
SIGMA = 10.99
PAPER = {
    "interval": "[−11.5, −2.71] ∪ [−0.356, 11.5]",
    "R1": [-4.006, 0.478, 1.079],
    "R2": [-4.375, -3.777, -2.718, 2.299, 4.076],
    "special": [-3.315, 3.315, 0.675, -5.283],
    "solution": -4.852,
}


def problem():
    """Start at 0 with tangent (0, 1), end P with tangent direction V."""
    return (0.0, 0.0, math.pi / 2), (P[0], P[1], math.atan2(V[1], V[0])), SIGMA


def build(out_dir: str) -> str:
    plt = pyplot()

    from truespline.report import table

    start, end, sigma = problem()
    _, _, sig_n, _, ivs, (r1, r2), special = _core.tension_analysis(start, end, sigma, 11.5)
    ours_bound = _core.kappa_m_bound(sig_n)[0]
    res = solve_tension(start, end, sigma)
    chord = math.hypot(*P)

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.3))
    k = np.linspace(-11.5, 11.5, 4001)
    colors = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"]
    for ax, branch, roots, name in [
        (axes[0], "plus", r1, "f1 (κ1 = (−V¹ + √·)/P²)"),
        (axes[1], "minus", r2, "f2 (κ1 = (−V¹ − √·)/P²)"),
    ]:
        f = np.array(_core.tension_objective(start, end, sigma, branch, k.tolist()))
        ax.plot(k, f, color="0.2", lw=1.0)
        ax.axhline(0, color="0.6", lw=0.7)
        for r in roots:
            ax.axvline(r, color="#999999", lw=0.7, ls="--")
        for sv in special:
            ax.axvline(sv, color="#E69F00", lw=0.7, ls=":")
        for i, s in enumerate(res):
            if s.objective == f"case1_{branch}":
                ax.plot([s.kappa0 * chord], [0], "o", color=colors[i % len(colors)], ms=7)
        ax.set_ylim(-3, 3)
        ax.set_xlabel("κ0")
        ax.set_title(name, fontsize=9)
    ax = axes[2]
    for i, s in enumerate(res):
        smp = s.curve.sample(600)
        ax.plot(smp.x, smp.y, color=colors[i % len(colors)], lw=1.5, label=f"κ0={s.kappa0:.4f}, E={s.total_energy:.3f}")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7)
    ax.set_title("all solutions of length ≤ one period", fontsize=9)
    save(fig, out_dir, "bw_example.svg")

    fmt = lambda xs: ", ".join(f"{x:.3f}" for x in sorted(xs))  # noqa: E731
    iv = " ∪ ".join(f"[{a:.3f}, {b:.3f}]" for a, b in ivs)
    rows = [
        ["κ_m bound (σ = 10.99)", "|κ_m| < 11.5 (from the table)", f"{ours_bound:.6f} (optimal ε)"],
        ["Î = I ∩ (18), with bound 11.5", PAPER["interval"], iv + "  (with the factor 2 of the corrected (18))"],
        ["roots of (40) for f1, R1", fmt(PAPER["R1"]), fmt(r1)],
        ["roots of (40) for f2, R2", fmt(PAPER["R2"]), fmt(r2)],
        ["special values (45)", fmt(PAPER["special"]), fmt(special)],
        [
            "solution of f2",
            f"{PAPER['solution']}",
            ", ".join(f"{s.kappa0 * chord:.4f}" for s in res if s.objective == "case1_minus"),
        ],
        [
            "solutions of f1",
            "(not discussed)",
            ", ".join(f"{s.kappa0 * chord:.4f}" for s in res if s.objective == "case1_plus"),
        ],
    ]
    sol_rows = [
        [
            i,
            s.objective,
            f"{s.kappa0:.8f}",
            f"{s.dkappa0:.8f}",
            f"{s.length:.8f}",
            f"{s.bending_energy:.8f}",
            f"{s.total_energy:.8f}",
            s.curve.regime,
            f"{s.periods:.4f}",
            f"{s.end_error:.1e}",
        ]
        for i, s in enumerate(res)
    ]
    return (
        "<h2>Brunnett–Wendt: the worked example (section 5, figure 1)</h2>"
        f"<p>P = {P}, V = {V}, σ = {SIGMA} (normalised; the printed data are rounded to 3 digits, so |P| = {chord:.5f}; "
        "we normalise them exactly, |P| = |V| = 1, which moves the third digit of some numbers below). "
        "Left and middle: the two objective functions (35) of case 1, grey dashed lines the zeros of (40) "
        "(borderline κ_m² = 2σ, where the curve type changes), orange dotted lines the special values (45), "
        "dots the zeros that are solutions.</p>"
        + table(["quantity", "paper", "truespline"], rows)
        + '<img src="bw_example.svg" alt="BW figure 1">'
        + table(
            ["#", "objective", "κ0", "κ0'", "L", "∫κ²", "∫κ²+σ", "regime", "periods", "end error"], sol_rows, left=2
        )
        + "<p>How this relates to the paper's text: BW's walk-through follows only the second objective function f2, "
        "and its statement that κ0 = −4.852 is 'the only solution found' refers to f2. The complete list has "
        f"{len(res)} solutions of length ≤ one period: the f2 zero −4.852 and "
        f"{sum(1 for s in res if s.objective == 'case1_plus')} zeros of f1 (which BW do not discuss). The solution of "
        "least total energy is listed first. Completeness is tested against multi-start shooting on 200 random "
        "problems (crates/solvers/tests/completeness.rs); every end condition against an independent ODE "
        "integration (tests/test_tension.py). BW note that f2 vanishes at the special value −5.283 without a "
        "solution there (Theorem 8's exception κ0' = 0); the solver checks every zero against the end conditions, "
        "so such zeros are never returned.</p>"
        "<p class='note'>Misprint: inequality (18) as printed lacks the factor 2 in its linear term; only the corrected "
        "form reproduces the printed Î. Polynomial (40) agrees with the resultant of (17) and (43) for |V| = 1.</p>"
    )
