"""Report section: Horn 1983, the symmetric curve of least energy, from the
σ = 0 tension solver, next to Horn's closed forms and printed digits."""

from __future__ import annotations

import math

from truespline.solve import solve_tension

PRINTED = {"c": "0.8346268416…", "H": "1.669253683…", "L": "2.188439615…", "E": "1.435540022…", "E·L": "π"}


def build(out_dir: str) -> str:
    from truespline.report import table

    g = math.gamma(0.25)
    c = g**2 / (2 * math.pi) ** 1.5
    closed = {"c": c, "H": 2 * c, "L": 0.5 * g**4 / (2 * math.pi) ** 2, "E": 1 / c**2, "E·L": math.pi}
    res = solve_tension((-1.0, 0.0, math.pi / 2), (1.0, 0.0, -math.pi / 2), 0.0)
    cur = res[0].curve
    ours = {
        "c": 1 / abs(float(cur.kappa(cur.length / 2))),
        "H": cur.bounding_box()[3],
        "L": cur.length / 2,
        "E": cur.bending_energy / 2,
    }
    ours["E·L"] = ours["E"] * ours["L"]
    rows = [[k, PRINTED[k], f"{closed[k]:.12f}", f"{ours[k]:.12f}", f"{abs(ours[k] / closed[k] - 1):.1e}"] for k in PRINTED]
    return (
        "<h2>Horn: the symmetric curve of least energy</h2>"
        "<p>Through (−1, 0) and (1, 0) with vertical tangents. Horn's E, L, H are for one quadrant of width 1 "
        "(the full curve has 2E and 2L); c = Γ(¼)²/(2π)^{3/2}, H = 2c, L = Γ(¼)⁴/(2(2π)²), E = 1/c², E·L = π; "
        "c is also the smallest radius of curvature (at the top). 'truespline' is the σ = 0 solution of the "
        f"Brunnett–Wendt solver ({len(res)} solution of length ≤ one period), a rectangular elastica "
        f"(parameter {cur.parameter:g}).</p>"
        + table(["quantity", "Horn (printed)", "Horn's closed form", "truespline", "relative difference"], rows)
        + "<p class='note'>Checked in tests/test_horn.py. Horn's comparison curves, the general (non-symmetric) "
        "free-length problem with stability, and Kallay's fixed-length curve are later work.</p>"
    )
