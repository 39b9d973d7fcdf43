"""Report section: Horn 1983. The symmetric curve of least energy next to
Horn's closed forms and printed digits; his comparison curves (semicircle,
two arcs, ellipse, n arcs, Cornu spiral) next to his numbers; the
stationary family of his figure 6; the fold at his data (his curve is not a
strict local minimum); a map of where a stable minimiser exists; and
Kallay's fixed-length minimisers through his data as the length varies."""

from __future__ import annotations

import math

import numpy as np

from truespline import _core
from truespline.report.figure import pyplot, save
from truespline.solve import solve_free, solve_length, solve_tension

PRINTED = {"c": "0.8346268416…", "H": "1.669253683…", "L": "2.188439615…", "E": "1.435540022…", "E·L": "π"}
# Horn's printed numbers for the comparison curves: (E, L, H, parameter).
HORN_COMPARISON = {
    "semicircle": ("π/2", "π/2", "1", ""),
    "two arcs": ("1.4789649…", "1.8230795…", "1.2849161…", "θ = 0.412868765…"),
    "ellipse": ("1.4674751…", "1.8311202…", "1.3203823…", "e = 0.6530018…"),
    "Cornu spiral": ("1.441814…", "2.281755…", "1.779525…", ""),
    "3 arcs": ("1.456879…", "", "", ""),
    "4 arcs": ("1.448212…", "", "", ""),
    "5 arcs": ("1.443930…", "", "", ""),
    "6 arcs": ("1.441508…", "", "", ""),
    "8 arcs": ("0.916097·π/2", "", "", ""),
    "16 arcs": ("0.914532·π/2", "", "", ""),
    "32 arcs": ("0.914285·π/2", "", "", ""),
    "64 arcs": ("0.913953·π/2", "", "", ""),
}
DATA = ((-1.0, 0.0, math.pi / 2), (1.0, 0.0, -math.pi / 2))


def _exact_quadrant(cur):
    """The right quadrant of the exact curve, mirrored to Horn's (1, 0) → (0, H)."""
    s = np.linspace(cur.length / 2, cur.length, 400)
    p = cur.point(s)
    return p[::-1]


def _comparison(cur, out_dir):
    from truespline.report import table

    exact_e = cur.bending_energy / 2
    curves = _core.horn_comparisons()
    rows = []
    for c in curves:
        e, l, h, p = HORN_COMPARISON[c["name"]]
        param = {"two arcs": f"θ = {c['parameter']:.9f}", "ellipse": f"e = {c['parameter']:.7f}"}.get(c["name"], "")
        rows.append(
            [
                c["name"],
                e,
                f"{c['energy']:.10f}",
                f"{c['energy'] / (math.pi / 2):.8f}",
                l,
                f"{c['length']:.8f}",
                h,
                f"{c['height']:.8f}",
                p,
                param,
                f"{c['energy'] / exact_e - 1:.2e}",
            ]
        )
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(13, 5.2))
    ex = _exact_quadrant(cur)
    for a in ax:
        a.plot(ex[:, 0], ex[:, 1], color="k", lw=2.2, label=f"exact, E = {exact_e:.6f}")
    for c in curves:
        pts = np.asarray(c["points"])
        target = ax[0] if c["name"] in ("semicircle", "two arcs", "ellipse", "Cornu spiral") else ax[1]
        if target is ax[1] and c["name"] not in ("3 arcs", "8 arcs", "64 arcs"):
            continue
        target.plot(pts[:, 0], pts[:, 1], lw=1.1, label=f"{c['name']}, E = {c['energy']:.6f}")
    for a, t in zip(ax, ("Horn's comparison curves", "optimum multi-arc curves (c-search)")):
        a.set_aspect("equal")
        a.legend(fontsize=8)
        a.set_title(t + ", one quadrant, width 1")
    save(fig, out_dir, "horn_comparison.svg")
    return (
        "<h3>Horn's comparison curves</h3><p>One quadrant, width 1, from (1, 0) vertical to the top. Horn's printed "
        "digits next to ours (crates/solvers/src/comparison.rs; tests/test_horn.py and crates/solvers/tests/comparison.rs "
        "check them). Where they differ: Horn's n-arc energies for n ≥ 6 are above ours: his c-search had not converged "
        "(he notes that more arcs need more significant digits); a direct minimisation over all 2(n − 1) parameters "
        "(SciPy BFGS, in the tests) finds our values, and ours converge to the exact energy at O(1/n²) (the error drops "
        "four-fold per doubling). His energy ratios for the ellipse (0.93422368) and the Cornu curve (0.9178877) are his "
        "rounded energies divided by π/2; ours are 0.934223701 and 0.917887812.</p>"
        + table(
            [
                "curve",
                "E (Horn)",
                "E",
                "E/(π/2)",
                "L (Horn)",
                "L",
                "H (Horn)",
                "H",
                "parameter (Horn)",
                "parameter",
                "E/E_exact − 1",
            ],
            rows,
        )
        + "<img src='horn_comparison.svg' alt='comparison curves'>"
    )


def _family_and_fold(out_dir):
    plt = pyplot()
    fam = solve_free(*DATA, periods=4)
    fig, ax = plt.subplots(1, 3, figsize=(16, 5))
    for s in fam:
        smp = s.curve.sample(1500)
        ax[0].plot(
            smp.x,
            smp.y,
            lw=1.2,
            label=f"{s.periods:.1f} cycles, E = {s.bending_energy:.4f} = "
            f"{s.bending_energy / fam[0].bending_energy:.0f}·E₁",
        )
    ax[0].set_aspect("equal")
    ax[0].legend(fontsize=7)
    ax[0].set_title("Horn's figure 6: stationary curves, same data and length")
    # The fold: symmetric data with end angle ψ from the chord, both branches.
    psis = np.linspace(0.6, math.pi / 2, 60)
    branches = {"stable": [], "saddle": [], "fold": []}
    shown = {}
    for p in psis:
        res = solve_free((-1.0, 0.0, p), (1.0, 0.0, -p))
        for s in res:
            branches["stable" if s.stable else s.instability or "saddle"].append((p, s.bending_energy / 2))
        if abs(p - 1.2) < 0.013 and len(res) == 2:
            shown = {"stable": res[0].curve, "saddle": res[1].curve}
    for k, (lab, col) in {
        "stable": ("stable (minimum)", "#009E73"),
        "saddle": ("unstable (saddle)", "#D55E00"),
        "fold": ("fold (Horn's curve)", "k"),
    }.items():
        if branches[k]:
            a = np.array(branches[k])
            fold = k == "fold"
            ax[1].plot(a[:, 0], a[:, 1], "o" if fold else ".", color=col, label=lab, ms=7 if fold else 3)
    ax[1].axvline(math.pi / 2, color="0.6", ls=":")
    ax[1].set_xlabel("end angle ψ from the chord (symmetric data)")
    ax[1].set_ylabel("E per quadrant")
    ax[1].legend(fontsize=8)
    ax[1].set_title("the two branches meet at ψ = π/2 (a fold)")
    for name, c in shown.items():
        smp = c.sample(800)
        ax[2].plot(smp.x, smp.y, label=f"ψ = 1.2, {name}, E = {c.bending_energy:.4f}")
    cur = fam[0].curve
    smp = cur.sample(800)
    ax[2].plot(smp.x, smp.y, "k", lw=2, label="ψ = π/2: Horn's curve")
    ax[2].set_aspect("equal")
    ax[2].legend(fontsize=8)
    ax[2].set_title("below the fold: a minimum and a saddle")
    save(fig, out_dir, "horn_family.svg")
    return (
        "<h3>Stationary curves and the fold at Horn's data</h3><p>Left: the stationary curves of the free-length problem "
        "through Horn's data (<code>solve_free(..., periods=4)</code>): 1/2, 3/2, 5/2, 7/2 cycles of the same length "
        "with energies 1, 9, 25, 49 times the first, as in Horn's figure 6; all but the first are saddles. Middle: "
        "for symmetric data with end angle ψ below π/2 there are two stationary curves, a strict local minimum and a "
        "saddle; they merge at ψ = π/2, Horn's data, and beyond it there is none. Horn's curve is therefore a "
        "degenerate critical point: its second variation has a zero mode (the lowest mode of the discretised problem "
        "falls like 1/N: 0.13, 0.065, 0.032, 0.016, 0.008 on 100…1600 links), and along that mode the energy changes "
        "at third order, so one side lowers it: <b>Horn's curve is not a strict local minimum</b> of ∫κ² with free "
        "length (tests/test_free.py exhibits the lowering perturbation). This matches Horn's own remark that some "
        "distortions of the optimum change the energy very little. <code>solve_free</code> decides it so: where the "
        "extrapolated lowest mode is zero it measures the odd part of the energy along the null mode, relative to the "
        "energy (2.4, 2.2, 2.1 on 200, 400, 800 links), and reports <code>stable = False</code>, <code>instability = "
        "'fold'</code> and the status <code>no_stable_minimizer</code>.</p>"
        "<img src='horn_family.svg' alt='stationary family and fold'>"
    )


def _stability_map(out_dir):
    plt = pyplot()
    n = 37
    ang = np.linspace(-math.pi, math.pi, n)
    grid = np.full((n, n), np.nan)
    for i, a in enumerate(ang):
        for j, b in enumerate(ang):
            res = solve_free((0.0, 0.0, float(a)), (1.0, 0.0, float(b)))
            if res.minimizer is not None:
                grid[j, i] = res.minimizer.bending_energy
    fig, ax = plt.subplots(figsize=(7, 6))
    im = ax.pcolormesh(
        np.degrees(ang), np.degrees(ang), np.log10(np.maximum(grid, 1e-3)), shading="nearest", cmap="viridis"
    )
    fig.colorbar(im, ax=ax, label="log10 E of the minimiser (white: no stable minimiser)")
    ax.set_xlabel("start angle from the chord (degrees)")
    ax.set_ylabel("end angle from the chord (degrees)")
    ax.set_title("free length, unit chord: where a stable minimiser exists")
    save(fig, out_dir, "horn_map.svg")
    share = np.isfinite(grid).mean()
    return (
        "<h3>Where a curve of least energy exists</h3><p>Unit chord, start and end angles over a "
        f"{n}×{n} grid; colour: the energy of the stable stationary curve of least energy (one period at most); white: "
        f"none (no stable minimiser: the energy can be lowered by growing the curve). A minimiser exists on {share:.0%} "
        "of the grid.</p><img src='horn_map.svg' alt='stability map'>"
    )


def fixed_length_branch(lengths):
    """The fixed-length minimiser through Horn's data (full curve, chord 2)
    at each length: rows (L, E, σ) of its bending energy and multiplier,
    NaN where there is none."""
    rows = []
    for length in lengths:
        best = solve_length(*DATA, float(length)).minimizer
        rows.append((length, best.bending_energy, best.sigma) if best else (length, math.nan, math.nan))
    return np.array(rows)


def _fixed_length(out_dir, horn_length):
    plt = pyplot()
    branch = fixed_length_branch(np.linspace(2.1, 9.0, 70))
    fig, ax = plt.subplots(1, 3, figsize=(16, 5))
    ax[0].plot(branch[:, 0], branch[:, 1], "k")
    ax[1].plot(branch[:, 0], branch[:, 2], "k")
    for a, lab in ((ax[0], "∫κ² of the minimiser"), (ax[1], "σ, the multiplier (dE/dL = −σ)")):
        a.axvline(horn_length, color="#D55E00", ls=":", label="Horn's length")
        a.set_xlabel("length L (chord 2)")
        a.set_ylabel(lab)
        a.legend(fontsize=8)
    ax[1].set_yscale("symlog", linthresh=1e-2)
    ax[0].set_title("fixed length: energy of the minimiser")
    ax[1].set_title("σ ≥ 0 on both sides, 0 only at Horn's length")
    for length in (2.5, 3.5, horn_length, 6.0, 9.0):
        best = solve_length(*DATA, float(length)).minimizer
        assert best is not None, "these lengths have a stable minimiser"
        smp = best.curve.sample(600)
        ax[2].plot(smp.x, smp.y, lw=2 if length == horn_length else 1, label=f"L = {length:.3f}, σ = {best.sigma:.3g}")
    ax[2].set_aspect("equal")
    ax[2].legend(fontsize=8)
    ax[2].set_title("minimisers through Horn's data")
    save(fig, out_dir, "horn_fixed_length.svg")
    return (
        "<h3>Kallay's fixed-length curves through Horn's data</h3><p>The stable fixed-length minimiser "
        "(<code>solve_length</code>) for L from 2.1 to 9 (chord 2; nearer the chord the end layers are beyond double "
        "precision, and the solver says so). Along this branch dE/dL = −σ. σ vanishes only at Horn's length "
        f"{horn_length:.6f}, where the curve is Horn's, and is positive on both sides. So E(L) has a horizontal "
        "inflection there, not a minimum: lengthening Horn's curve and re-optimising lowers the energy, the same "
        "fold seen above from the free-length side.</p><img src='horn_fixed_length.svg' alt='fixed-length branch'>"
    )


def build(out_dir: str) -> str:
    from truespline.report import table

    g = math.gamma(0.25)
    c = g**2 / (2 * math.pi) ** 1.5
    closed = {"c": c, "H": 2 * c, "L": 0.5 * g**4 / (2 * math.pi) ** 2, "E": 1 / c**2, "E·L": math.pi}
    res = solve_tension(*DATA, 0.0)
    cur = res[0].curve
    ours = {
        "c": 1 / abs(float(cur.kappa(cur.length / 2))),
        "H": cur.bounding_box()[3],
        "L": cur.length / 2,
        "E": cur.bending_energy / 2,
    }
    ours["E·L"] = ours["E"] * ours["L"]
    rows = [
        [k, PRINTED[k], f"{closed[k]:.12f}", f"{ours[k]:.12f}", f"{abs(ours[k] / closed[k] - 1):.1e}"] for k in PRINTED
    ]
    return (
        "<h2>Horn: the curve of least energy</h2>"
        "<p>Through (−1, 0) and (1, 0) with vertical tangents. Horn's E, L, H are for one quadrant of width 1 "
        "(the full curve has 2E and 2L); c = Γ(¼)²/(2π)^{3/2}, H = 2c, L = Γ(¼)⁴/(2(2π)²), E = 1/c², E·L = π; "
        "c is also the smallest radius of curvature (at the top). 'truespline' is the σ = 0 solution of the "
        f"Brunnett–Wendt solver ({len(res)} solution of length ≤ one period), a rectangular elastica "
        f"(parameter {cur.parameter:g}). The Whewell, Cesàro and Cartesian forms are checked against the evaluated "
        "curve with mpmath in tests/test_horn.py.</p>"
        + table(["quantity", "Horn (printed)", "Horn's closed form", "truespline", "relative difference"], rows)
        + _comparison(cur, out_dir)
        + _family_and_fold(out_dir)
        + _stability_map(out_dir)
        + _fixed_length(out_dir, 2 * closed["L"])
    )
