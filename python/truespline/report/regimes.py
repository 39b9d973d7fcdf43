"""Report section: the classes of elastic curves (Brunnett–Wendt Theorem 2,
Euler's classification) with their curvature functions.

Every curve is normalised to κ_m² − σ = R = 2 and starts at a curvature
maximum (κ0 = κ_m, κ0' = 0). For the cn form (inflectional) with parameter
k²: κ_m² = 2Rk², σ = κ_m² − R; for the dn form with parameter m = 2R/κ_m²:
κ_m = 2, R = 2m, σ = 4 − 2m.
"""

from __future__ import annotations

import math

from truespline._core import Elastica
from truespline.report.figure import pyplot, save

R = 2.0
# Love's figure-eight elastica: the parameter k² with 2E(k²) = K(k²) (mpmath: 0.826114765984970).
FIGURE_EIGHT_K2 = 0.8261147659849703


def gallery() -> list[tuple[str, Elastica]]:
    """(label, curve) for each class, two periods long where periodic."""
    out = []
    for k2, label in [
        (0.1, "σ < 0: k² = 0.1"),
        (0.3, "σ < 0: k² = 0.3"),
        (0.5, "σ = 0: rectangular, k² = ½ (Horn)"),
        (0.7, "σ > 0: k² = 0.7"),
        (FIGURE_EIGHT_K2, "σ > 0: figure eight, k² = 0.8261"),
        (0.97, "σ > 0: k² = 0.97"),
    ]:
        km2 = 2 * R * k2
        c = Elastica(km2 - R, math.sqrt(km2), 0.0, 1.0)
        out.append((f"inflectional, {label}", Elastica(c.sigma, c.kappa0, 0.0, 2 * c.period)))
    # The borderline loop, from s = −7 to 7 about its curvature maximum: start
    # at the far end of the half from the maximum, traversed backwards.
    back = Elastica(2.0, 2.0, 0.0, 7.0).reversed()
    out.append(("borderline κ_m² = 2σ (sech)", Elastica(2.0, back.kappa0, back.dkappa0, 14.0, *back.start)))
    for m in (0.9, 0.5, 0.2):
        c = Elastica(4 - 2 * m, 2.0, 0.0, 1.0)
        out.append((f"non-inflectional, 1/k² = {m}", Elastica(c.sigma, 2.0, 0.0, 2 * c.period)))
    out.append(("circle κ_m² = σ", Elastica(4.0, 2.0, 0.0, math.pi)))
    return out


def build(out_dir: str) -> str:
    plt = pyplot()

    from truespline.report import table

    cases = gallery()
    fig, axes = plt.subplots(4, len(cases) // 2 + len(cases) % 2, figsize=(15, 10))
    cols = axes.shape[1]
    for i, (label, c) in enumerate(cases):
        r, col = 2 * (i // cols), i % cols
        smp = c.sample(800)
        ax, axk = axes[r, col], axes[r + 1, col]
        ax.plot(smp.x, smp.y, color="#0072B2", lw=1.4)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(label, fontsize=8)
        ax.set_xticks([])
        ax.set_yticks([])
        axk.plot(smp.s, smp.kappa, color="#D55E00", lw=1.2)
        axk.axhline(0, color="0.7", lw=0.7)
        axk.tick_params(labelsize=7)
        axk.set_xlabel("s", fontsize=7)
    for j in range(len(cases), 2 * cols):
        axes[2 * (j // cols), j % cols].axis("off")
        axes[2 * (j // cols) + 1, j % cols].axis("off")
    fig.suptitle("Elastic curves κ'' + κ³/2 − σκ/2 = 0: each class with its curvature κ(s)", fontsize=11)
    save(fig, out_dir, "regimes.svg")

    rows = []
    for label, c in cases:
        rows.append(
            [
                label,
                c.regime,
                f"{c.sigma:.6g}",
                f"{c.kappa_m:.6g}",
                f"{c.parameter:.6g}",
                "∞" if not math.isfinite(c.period) else f"{c.period:.10g}",
                f"{c.length:.6g}",
                f"{c.bending_energy:.10g}",
            ]
        )
    tab = table(["curve", "regime", "σ", "κ_m", "m", "period T", "length", "∫κ²"], rows, left=2)
    return (
        "<h2>Elastic curves: the classes of Brunnett–Wendt Theorem 2</h2>"
        "<p>Curvature of an elastic curve with tension σ: inflectional (κ_m² &gt; 2σ) "
        "<code>κ = κ_m cn(√((κ_m²−σ)/2)(s−s_m) | k²)</code>, k² = κ_m²/(2(κ_m²−σ)) (BW eqs. 4–5); "
        "non-inflectional (κ_m² ≤ 2σ) <code>κ = κ_m dn(κ_m(s−s_m)/2 | 1/k²)</code> (BW eq. 6). "
        "Horn's curve (σ = 0) is the rectangular elastica, k² = ½. All curves below have κ_m² − σ = 2 and "
        "start at a curvature maximum.</p>"
        '<img src="regimes.svg" alt="elastica classes">'
        + tab
        + "<p class='note'>Checked in tests/test_elastica_ode.py (closed form vs. extended-precision ODE, "
        "10,000 segments in every class) and crates/core/tests/elastica.rs (BW eqs. 8–12, periods).</p>"
    )
