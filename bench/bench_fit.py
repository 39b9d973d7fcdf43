"""Fitting glyphs: every contour of a–z, A–Z of DejaVu Sans (Debian's
fonts-dejavu-core) at tol = 1/1000 em, as elastic splines (G2 and G1,
`truespline.fit_all`, scale-invariant energy) next to Schneider's cubic fit
(bench/schneider.py) of the same contours flattened within tol/100 and cut
at the same corners (tangent breaks above 10°); piece counts, the source's
own segment count, and the time of the whole set on one core.

Run: .venv/bin/python bench/bench_fit.py
"""

from __future__ import annotations

import math
import os
import sys
import time

import numpy as np

import truespline as ts

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import schneider  # noqa: E402

FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
LETTERS = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
CORNER = math.radians(10)


def flatten(cubics: np.ndarray, delta: float) -> tuple[list[np.ndarray], list[bool]]:
    """Each cubic as points within ``delta`` of it (the bound 0.75 M/n²),
    and whether a corner precedes it."""
    runs, corners, prev = [], [], None
    for c in cubics:
        m = max(np.hypot(*(c[0] - 2 * c[1] + c[2])), np.hypot(*(c[1] - 2 * c[2] + c[3])))
        n = max(1, math.ceil(math.sqrt(0.75 * m / delta)))
        u = np.linspace(0, 1, n + 1)[:, None]
        v = 1 - u
        runs.append(v**3 * c[0] + 3 * u * v * v * c[1] + 3 * u * u * v * c[2] + u**3 * c[3])
        d0 = next((c[i + 1] - c[i] for i in range(3) if np.hypot(*(c[i + 1] - c[i])) > 0), c[3] - c[0])
        start = math.atan2(d0[1], d0[0])
        corners.append(prev is not None and abs(math.remainder(start - prev, 2 * math.pi)) > CORNER)
        d1 = next((c[3 - i] - c[2 - i] for i in range(3) if np.hypot(*(c[3 - i] - c[2 - i])) > 0), c[3] - c[0])
        prev = math.atan2(d1[1], d1[0])
    return runs, corners


def schneider_count(cubics: np.ndarray, tol: float) -> int:
    """Cubics of Schneider's fit of a closed contour, cut at its corners."""
    if np.hypot(*(cubics[-1][3] - cubics[0][0])) > 1e-9:
        p, q = cubics[-1][3], cubics[0][0]
        cubics = np.vstack([cubics, [[p, p + (q - p) / 3, p + 2 * (q - p) / 3, q]]])
    runs, corners = flatten(cubics, tol / 100)
    cut = [i for i, c in enumerate(corners) if c] or [0]
    # Rotate to start at a corner, then fit each stretch between corners.
    order = runs[cut[0] :] + runs[: cut[0]]
    marks = [(i - cut[0]) % len(runs) for i in cut] + [len(runs)]
    total = 0
    for a, b in zip(marks[:-1], marks[1:]):
        pts = np.vstack([r[:-1] for r in order[a:b]] + [order[b - 1][-1:]])
        total += len(schneider.fit(pts, tol))
    return total


def main() -> None:
    from fontTools.ttLib import TTFont

    font = TTFont(FONT)
    glyphs, cmap = font.getGlyphSet(), font.getBestCmap()
    tol = font["head"].unitsPerEm / 1000
    pens = []
    for ch in LETTERS:
        pen = ts.FitPen(glyphs)
        glyphs[cmap[ord(ch)]].draw(pen)
        pens.append(pen)
    source = sum(len(c) + (np.hypot(*(c[-1][3] - c[0][0])) > 1e-9) for p in pens for c, _ in p.contours)
    contours = sum(len(p.contours) for p in pens)
    t = time.perf_counter()
    cubic = sum(schneider_count(c, tol) for p in pens for c, _ in p.contours)
    t_cubic = time.perf_counter() - t
    rows = []
    for cont in ("G2", "G1"):
        t = time.perf_counter()
        fits = [s for p in pens for s in ts.fit_all(p, tol, continuity=cont)]
        dt = time.perf_counter() - t
        assert all(s.fit_error <= tol for s in fits)
        rows.append((cont, sum(len(s.segments) for s in fits), dt, max(s.fit_error for s in fits) / tol))
    print(f"DejaVu Sans a–z, A–Z: {len(LETTERS)} glyphs, {contours} contours, tol = {tol:g} (1/1000 em)\n")
    print("| fit | pieces | vs Schneider | time (s) | largest error / tol |")
    print("|---|---:|---:|---:|---:|")
    print(f"| source (TrueType segments) | {source} | {source / cubic:.2f} | | |")
    print(f"| Schneider cubics | {cubic} | 1.00 | {t_cubic:.2f} | ≤ 1 (at the points) |")
    for cont, n, dt, err in rows:
        print(f"| elastic spline, {cont} | {n} | {n / cubic:.2f} | {dt:.2f} | {err:.3f} |")


if __name__ == "__main__":
    main()
