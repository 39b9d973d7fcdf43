"""The ufo2ft filter ``truespline.fonts.ElasticSplineFilter``: on a UFO
built here with ufoLib2, compiled by ufo2ft and by fontmake, reopened with
fontTools.

Checks, each independent of the filter's own code: every knot an on-curve
point of the new contour within 1e-3 font units before compilation (then
within the unit rounding, 0.5·√2); the new contour within the Bézier
tolerance of ``ts.spline`` on the same knots (Bézier points measured by
``Spline.distance``); unmarked contours identical point for point in the
UFO and segment for segment in the binaries (compared with a build without
the filter).
"""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest
import ufoLib2
from fontTools.pens.recordingPen import RecordingPen
from fontTools.ttLib import TTFont
from ufoLib2.objects import Contour, Point

import cubics
import truespline as ts
from truespline.fonts import LIB_KEY, ElasticSplineFilter

SCREENSHOTS = os.path.join(os.path.dirname(__file__), os.pardir, "build", "screenshots")
FILTERS_KEY = "com.github.googlei18n.ufo2ft.filters"
TOL = 0.01  # the filter's default Bézier tolerance, font units
ROUNDING = 0.5 * math.sqrt(2)  # compiled coordinates are rounded to integers


def P(x, y, kind="line", smooth=True, name=None):
    return Point(x, y, kind, smooth, name)


def build_ufo() -> ufoLib2.Font:
    """4 glyphs: "o" a closed marked contour of smooth knots and an unmarked
    counter; "c" a closed marked contour with corners (points not smooth);
    "s" an open marked contour (a stroke) with a corner; "l" unmarked."""
    font = ufoLib2.Font()
    font.info.familyName, font.info.styleName = "Elastic Test", "Regular"
    font.info.unitsPerEm, font.info.ascender, font.info.descender = 1000, 800, -200
    font.info.xHeight, font.info.capHeight = 500, 700
    o = font.newGlyph("o")
    o.width, o.unicodes = 600, [ord("o")]
    outer = [P(300, -10, name="bottom"), P(560, 250), P(300, 510, name="top"), P(40, 250)]
    o.contours.append(Contour(points=outer, identifier="o-outer"))
    counter = [
        P(300, 60, "curve"), P(200, 60, None, False), P(130, 150, None, False), P(130, 250, "curve"),
        P(130, 350, None, False), P(200, 440, None, False), P(300, 440, "curve"),
        P(400, 440, None, False), P(470, 350, None, False), P(470, 250, "curve"),
        P(470, 150, None, False), P(400, 60, None, False),
    ]  # fmt: skip
    o.contours.append(Contour(points=counter, identifier="o-counter"))
    o.lib[LIB_KEY] = ["o-outer"]
    c = font.newGlyph("c")
    c.width, c.unicodes = 520, [ord("c")]
    cusp = dict(smooth=False)
    shape = [
        P(470, 400, **cusp), P(300, 510, name="top"), P(50, 250), P(300, -10), P(470, 100, **cusp),
        P(410, 170, **cusp), P(300, 90), P(140, 250), P(300, 420), P(410, 330, **cusp),
    ]  # fmt: skip
    c.contours.append(Contour(points=shape))
    c.lib[LIB_KEY] = [0]
    s = font.newGlyph("s")
    s.width, s.unicodes = 500, [ord("s")]
    stroke = [
        P(420, 440, "move", False),
        P(250, 500, name="top"),
        P(90, 380),
        P(420, 120, smooth=False),
        P(250, 0),
        P(60, 60),
    ]
    s.contours.append(Contour(points=stroke))
    s.lib[LIB_KEY] = [0]
    g = font.newGlyph("l")
    g.width, g.unicodes = 300, [ord("l")]
    g.contours.append(
        Contour(
            points=[
                P(100, 0, "line", False),
                P(200, 0, "line", False),
                P(200, 700, "line", False),
                P(100, 700, "line", False),
            ]
        )
    )
    font.newGlyph(".notdef").width = 500
    return font


def knots_of(contour) -> tuple[np.ndarray, list[int], bool]:
    on = [p for p in contour.points if p.type is not None]
    closed = contour.points[0].type != "move"
    corners = [i for i, p in enumerate(on) if not p.smooth and (closed or 0 < i < len(on) - 1)]
    return np.array([(p.x, p.y) for p in on], float), corners, closed


def cubic_points(contour) -> np.ndarray:
    """The (m, 4, 2) cubics of a filtered contour, whose points run
    on, off, off, on, … (a closed one back to its first)."""
    pts = list(contour.points)
    if pts[0].type != "move":
        pts.append(pts[0])
    assert all((p.type is None) == (k % 3 != 0) for k, p in enumerate(pts))
    xy = np.array([(p.x, p.y) for p in pts], float)
    return np.array([xy[k : k + 4] for k in range(0, len(xy) - 1, 3)])


@pytest.mark.parametrize("energy, sigma", [("scale_invariant", None), ("tension", 1e-4)])
def test_filter_replaces_marked_contours_only(energy, sigma):
    font = build_ufo()
    before = {name: [list(c.points) for c in font[name].contours] for name in font.keys()}
    knots = {name: knots_of(font[name].contours[0]) for name in ("o", "c", "s")}
    modified = ElasticSplineFilter(energy=energy, sigma=sigma)(font)
    assert modified == {"o", "c", "s"}
    # Unmarked contours point for point (the counter of "o", all of "l").
    assert list(font["o"].contours[1].points) == before["o"][1]
    assert [list(c.points) for c in font["l"].contours] == before["l"]
    assert font["o"].contours[0].identifier == "o-outer"
    for name, (pts, corners, closed) in knots.items():
        contour = font[name].contours[0]
        on = [p for p in contour.points if p.type is not None]
        assert all(p.type in ("curve", "move") for p in on)
        sp = ts.spline(pts, closed=closed, corners=corners, energy=energy, sigma=sigma)
        assert sp.status == "ok"
        # Every knot an on-curve point within 1e-3 (written as given: exactly).
        on_xy = np.array([(p.x, p.y) for p in on], float)
        assert np.abs(on_xy[:, None] - pts[None]).max(axis=2).min(axis=0).max() < 1e-3
        named = {p.name: (p.x, p.y) for p in on if p.name}
        assert "top" in named
        # The outline within the Bézier tolerance of the spline on the same knots.
        chain = cubic_points(contour)
        assert sp.distance(cubics.points(chain)).max() <= TOL * (1 + 1e-9)
        assert np.allclose(chain[1:, 0], chain[:-1, 3])
        smooth = [k for k in range(len(pts)) if k not in corners]
        assert np.abs(sp.kappa_jumps[smooth if closed else smooth[1:-1]]).max() < 1e-9


def compiled(font: ufoLib2.Font, kind: str) -> TTFont:
    import io

    import ufo2ft

    binary = (ufo2ft.compileOTF if kind == "otf" else ufo2ft.compileTTF)(font)
    buf = io.BytesIO()
    binary.save(buf)
    buf.seek(0)
    return TTFont(buf)


def outline(tt: TTFont, name: str) -> list[list]:
    """The glyph's recorded pen calls, one list per contour."""
    pen = RecordingPen()
    tt.getGlyphSet()[name].draw(pen)
    contours: list[list] = []
    for op in pen.value:
        if op[0] == "moveTo":
            contours.append([])
        contours[-1].append(op)
    return contours


def outline_points(value: list, n: int) -> np.ndarray:
    """Points on a recorded outline: each cubic and quadratic at n
    parameters, each line at its ends."""
    pts, cur, start = [], None, None
    for op, args in value:
        if op == "moveTo":
            cur = start = np.array(args[0], float)
        elif op == "lineTo":
            cur = np.array(args[0], float)
            pts.append(cur)
        elif op == "curveTo":
            c = np.array([cur, *args], float)
            pts.append(cubics.points(c[None], n))
            cur = c[-1]
        elif op == "qCurveTo":
            from fontTools.pens.basePen import decomposeQuadraticSegment

            for b, e in decomposeQuadraticSegment(args):
                q = np.array([cur, b, e], float)
                t = np.linspace(0, 1, n)[:, None]
                pts.append((1 - t) ** 2 * q[0] + 2 * (1 - t) * t * q[1] + t**2 * q[2])
                cur = q[-1]
        elif op in ("closePath", "endPath") and start is not None:
            pts.append(start)
    return np.vstack([np.atleast_2d(p) for p in pts])


@pytest.mark.parametrize("kind", ["otf", "ttf"])
def test_compiled_fonts_from_the_lib_key(kind):
    """The filter named in the UFO's lib; the compiled outline checked
    against ts.spline: knots within rounding (plus the 400-point sampling's
    spacing, below 0.01); the marked contour's points within tol + rounding
    (OTF) or tol + cu2qu's 1 font unit + rounding (TTF: quadratics within
    1/1000 em); the unmarked contours as compiled without the filter."""
    from scipy.spatial import cKDTree

    plain = build_ufo()
    font = build_ufo()
    font.lib[FILTERS_KEY] = [{"namespace": "truespline.fonts", "name": "elasticSpline", "pre": True}]
    knots = {name: knots_of(font[name].contours[0]) for name in ("o", "c", "s")}
    tt, ref = compiled(font, kind), compiled(plain, kind)
    assert outline(tt, "l") == outline(ref, "l")
    assert outline(tt, "o")[1] == outline(ref, "o")[1]
    slack = TOL + ROUNDING + (1.0 if kind == "ttf" else 0.0)
    for name, (pts, corners, closed) in knots.items():
        sp = ts.spline(pts, closed=closed, corners=corners, energy="scale_invariant")
        # The binary closes an open contour by a line back to its start: its points are the ends only.
        on = outline_points(outline(tt, name)[0], 400)
        assert cKDTree(on).query(pts)[0].max() <= ROUNDING + 0.01
        assert sp.distance(on).max() <= slack


def test_fontmake_command_line(tmp_path):
    """fontmake's own --filter syntax, the UFO without any lib entry
    (fontmake's overlap removal refuses an open contour, so it is kept)."""
    from scipy.spatial import cKDTree

    font = build_ufo()
    ufo = str(tmp_path / "Elastic.ufo")
    font.save(ufo)
    out = tmp_path / "out"
    done = subprocess.run(
        [
            sys.executable, "-m", "fontmake", "-u", ufo, "-o", "otf", "ttf", "--output-dir", str(out),
            "--filter", "truespline.fonts::ElasticSplineFilter(pre=True)",
            "--keep-overlaps",  # overlap removal refuses open contours ("s")
        ],
        capture_output=True, text=True, timeout=300, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-2000:]
    for suffix in ("otf", "ttf"):
        (path,) = out.glob(f"*.{suffix}")
        tt = TTFont(path)
        pts, corners, closed = knots_of(build_ufo()["o"].contours[0])
        assert cKDTree(outline_points(outline(tt, "o")[0], 400)).query(pts)[0].max() <= ROUNDING + 0.01
    render_font(TTFont(next(out.glob("*.otf"))), os.path.join(SCREENSHOTS, "font-glyphs.png"))


def render_font(tt: TTFont, png: str) -> None:
    """The compiled glyphs drawn with fontTools' matplotlib pen."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from fontTools.pens.basePen import BasePen
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path

    class MplPen(BasePen):
        def __init__(self, gs):
            super().__init__(gs)
            self.verts, self.codes = [], []

        def _moveTo(self, p):
            self.verts.append(p)
            self.codes.append(Path.MOVETO)

        def _lineTo(self, p):
            self.verts.append(p)
            self.codes.append(Path.LINETO)

        def _curveToOne(self, a, b, c):
            self.verts += [a, b, c]
            self.codes += [Path.CURVE4] * 3

        def _closePath(self):
            self.verts.append(self.verts[-1])
            self.codes.append(Path.CLOSEPOLY)

    gs = tt.getGlyphSet()
    fig, ax = plt.subplots(figsize=(6, 3))
    x = 0
    for name in ("c", "o", "l"):
        pen = MplPen(gs)
        gs[name].draw(pen)
        verts = np.array(pen.verts, float) + [x, 0]
        ax.add_patch(PathPatch(Path(verts, pen.codes), facecolor="#1f4e8c", edgecolor="none"))
        x += gs[name].width
    ax.set_xlim(-50, x + 50)
    ax.set_ylim(-250, 850)
    ax.set_aspect("equal")
    ax.axis("off")
    os.makedirs(os.path.dirname(png), exist_ok=True)
    fig.savefig(png, dpi=100, bbox_inches="tight")
    plt.close(fig)
    assert os.path.getsize(png) > 1000


def test_glyph_command(tmp_path):
    ufo = str(tmp_path / "Elastic.ufo")
    build_ufo().save(ufo)
    svg = tmp_path / "o.svg"
    done = subprocess.run(
        [sys.executable, "-m", "truespline", "glyph", "--ufo", ufo, "--glyph", "o", "--svg", str(svg)],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "1 marked contour(s), 4 knots" in done.stdout
    text = svg.read_text()
    assert text.count("<circle") == 4 and "<path" in text
    for args, words in [
        (["--glyph", "x"], "no glyph named 'x'"),
        (["--glyph", "o", "--sigma", "2"], "--sigma goes with --energy tension"),
        (["--glyph", "o", "--tol", "0"], "tolerance must be a number of font units > 0"),
    ]:
        done = subprocess.run(
            [sys.executable, "-m", "truespline", "glyph", "--ufo", ufo, "--svg", str(svg), *args],
            capture_output=True, text=True, check=False,
        )  # fmt: skip
        assert done.returncode == 2 and words in done.stderr and "Traceback" not in done.stderr


def test_corners_none_makes_every_knot_smooth():
    font = build_ufo()
    pts, _, closed = knots_of(font["s"].contours[0])
    ElasticSplineFilter(corners="none")(font)
    sp = ts.spline(pts, closed=closed, energy="scale_invariant")
    chain = cubic_points(font["s"].contours[0])
    assert sp.distance(cubics.points(chain)).max() <= TOL * (1 + 1e-9)
    assert all(p.smooth for p in font["s"].contours[0].points[1:] if p.type)


def test_bad_marks_and_options_say_what_is_wrong():
    font = build_ufo()
    font["o"].lib[LIB_KEY] = ["nope"]
    with pytest.raises(ts.ArgumentError, match="glyph 'o': org.truespline.splines lists 'nope'"):
        ElasticSplineFilter()(font)
    font["o"].lib[LIB_KEY] = "o-outer"
    with pytest.raises(ts.ArgumentError, match="must be a list"):
        ElasticSplineFilter()(font)
    with pytest.raises(ts.ArgumentError, match="energy must be one of"):
        ElasticSplineFilter(energy="length")
    with pytest.raises(ts.ArgumentError, match="corners must be 'cusp'"):
        ElasticSplineFilter(corners="all")
    font = build_ufo()
    font["c"].contours[0].points[2].x, font["c"].contours[0].points[2].y = 300, 510  # a knot on the one before
    with pytest.raises(ts.TruesplineError, match="glyph 'c', contour 0"):
        ElasticSplineFilter()(font)
