"""Report section: Brunnett–Wendt's bound on κ_m (Theorem 9, Corollary 10),
ours next to the paper's table."""

from __future__ import annotations

from truespline._core import kappa_m_bound
from truespline.report.figure import pyplot, save

# BW section 4: "σ < s → |κ_m| < b" from the authors' implementation.
PAPER_TABLE = [(7.0, 11.0), (22.8, 12.0), (40.0, 13.0), (55.1, 14.0), (74.4, 15.0), (1000.0, 45.0)]


def build(out_dir: str) -> str:
    plt = pyplot()
    import numpy as np

    from truespline.report import table

    rows = []
    for sigma, paper in PAPER_TABLE:
        ours, eps = kappa_m_bound(sigma)
        verdict = "holds" if ours < paper else f"too small by {ours - paper:.4f}"
        rows.append([f"σ < {sigma:g}", f"{paper:g}", f"{ours:.10f}", f"{eps:.6g}", verdict])
    s = np.concatenate([[0.0], np.geomspace(0.01, 1000, 300)])
    b = np.array([kappa_m_bound(v)[0] for v in s])
    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    ax.plot(s, b, color="#0072B2", label="optimal bound of eq. 37 (ours)")
    ax.step(
        [0] + [p[0] for p in PAPER_TABLE],
        [PAPER_TABLE[0][1]] + [p[1] for p in PAPER_TABLE],
        where="pre",
        color="#D55E00",
        label="BW's table",
    )
    ax.set_xscale("symlog", linthresh=1)
    ax.set_xlabel("σ (chord 1)")
    ax.set_ylabel("bound on |κ_m|")
    ax.legend(fontsize=8)
    save(fig, out_dir, "bw_kappa_bound.svg")
    sigma0 = kappa_m_bound(0.0)[0]
    return (
        "<h2>Brunnett–Wendt: the bound on κ_m (Theorem 9, Corollary 10)</h2>"
        "<p>For chord 1 and length ≤ one period, κ_m² ≤ max{2σ + ε, (4√2 K(m_ε))² + σ} with "
        "m_ε = 1 − ε/(2(σ+ε)) (BW eq. 37). We take the ε* where both terms meet, which gives the "
        "smallest bound; for σ = 0 (outside BW's σ &gt; 0) the same argument gives "
        f"|κ_m| ≤ 4√2 K(½) = {sigma0:.10f}.</p>"
        + table(["range", "paper |κ_m| <", "ours (at the range's end)", "ε*", "paper's entry"], rows)
        + '<img src="bw_kappa_bound.svg" alt="kappa_m bound">'
        "<p class='note'>The entry σ &lt; 40 → 13 is slightly too small: the optimal bound reaches 13 at "
        "σ = 39.5667 (mpmath). The bound is checked in crates/solvers/tests/bounds.rs: at the bound the "
        "inflectional curve's period is exactly the chord, 1.</p>"
    )
