"""The spline editor (/spline) in Chromium, one test per action: insert a
knot by clicking the curve, delete (Delete key, double-click), undo/redo,
knot types (corner, G1 with its tangent handle), zoom and pan, import
(CSV, SVG, JSON), export (SVG within its own viewBox, JSON, DXF), and an
error clearing the old curve. Each check reads the page's own state and
its last /api/spline answer, and checks the answer independently where it
says something about the curve (the knots it passes through, the tangent
at a G1 knot, the closed flag of the DXF entity)."""

from __future__ import annotations

import json
import math
import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from browser import ARTIFACTS, wait_settled

KNOTS = [(-2.0, -0.5), (-1.0, 0.8), (0.0, -0.3), (1.0, 0.9), (2.0, -0.4)]


def rev(pg) -> int:
    return int(pg.evaluate("document.body.dataset.rev"))


def screen(pg, x: float, y: float) -> tuple[float, float]:
    """The page coordinates of world point (x, y)."""
    return tuple(
        pg.evaluate(
            """([x, y]) => { const p = document.getElementById('canvas').createSVGPoint(); p.x = x; p.y = y;
               const q = p.matrixTransform(document.getElementById('world').getScreenCTM()); return [q.x, q.y]; }""",
            [x, y],
        )
    )


def knots(pg) -> list[tuple[float, float]]:
    return [(k["x"], k["y"]) for k in pg.evaluate("state.knots")]


def act(pg, fn) -> None:
    """Do ``fn()`` and wait for the page to settle after it."""
    r = rev(pg)
    fn()
    wait_settled(pg, r)


def start(pg, server, pts=KNOTS) -> None:
    pg.goto(server + "/spline")
    pg.wait_for_function("typeof state !== 'undefined'")
    for x, y in pts:
        act(pg, lambda x=x, y=y: pg.mouse.click(*screen(pg, x, y)))
    assert same(knots(pg), pts, 0.02)


def same(a, b, tol: float = 1e-9) -> bool:
    """Point lists equal within ``tol`` (same length)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return a.shape == b.shape and (a.size == 0 or float(np.abs(a - b).max()) <= tol)


def last(pg) -> dict:
    return pg.evaluate("window.lastSpline")


def test_insert_on_the_curve(server, page):
    start(page, server)
    before = knots(page)
    res = last(page)
    seg = res["segments"][1]["samples"]
    mid = len(seg["x"]) // 2
    x, y = seg["x"][mid], seg["y"][mid]
    act(page, lambda: page.mouse.click(*screen(page, x, y)))
    got = knots(page)
    assert len(got) == 6 and got[2] == pytest.approx((x, y), abs=0.02)
    assert same(got[:2], before[:2]) and same(got[3:], before[2:])
    res = last(page)
    assert res["status"] == "ok" and len(res["segments"]) == 5
    assert same([(p["x"], p["y"]) for p in res["problem"]["points"]], got)


def test_delete_undo_redo(server, page):
    start(page, server)
    before = knots(page)
    # Select knot 1 (press and release on it without moving), then Delete.
    page.mouse.click(*screen(page, *before[1]))
    act(page, lambda: page.keyboard.press("Delete"))
    assert same(knots(page), before[:1] + before[2:])
    # Double-click removes the knot under the pointer.
    act(page, lambda: page.mouse.dblclick(*screen(page, *before[3])))
    assert same(knots(page), [before[0], before[2], before[4]])
    assert len(last(page)["segments"]) == 2
    act(page, lambda: page.keyboard.press("Control+z"))
    assert same(knots(page), before[:1] + before[2:])
    act(page, lambda: page.keyboard.press("Control+z"))
    assert same(knots(page), before)
    act(page, lambda: page.keyboard.press("Control+Shift+z"))
    assert same(knots(page), before[:1] + before[2:])
    act(page, lambda: page.click("#redo"))
    assert same(knots(page), [before[0], before[2], before[4]])
    assert page.is_disabled("#redo") and not page.is_disabled("#undo")


def test_knot_types_corner_and_g1_handle(server, page):
    start(page, server)
    page.mouse.click(*screen(page, *KNOTS[2]))
    act(page, lambda: page.select_option("#knot-type", "corner"))
    res = last(page)
    assert res["problem"]["corners"] == [2] and res["status"] == "ok"
    assert page.locator("#knots rect.corner").count() == 1
    # A corner: the pieces on its two sides are independent, each natural at it.
    assert abs(res["segments"][2]["kappa0"]) < 1e-9
    act(page, lambda: page.select_option("#knot-type", "g1"))
    res = last(page)
    theta = res["problem"]["tangents"][2]
    assert res["problem"].get("corners", []) == [] and theta is not None
    # Drag the tangent handle to 45 degrees: the curve's tangent at the knot follows.
    handle = page.locator("#knots .tangent-handle")
    box = handle.bounding_box()
    x, y = KNOTS[2]
    target = screen(page, x + 0.5 * math.cos(math.pi / 4), y + 0.5 * math.sin(math.pi / 4))
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    for t in (0.3, 0.6, 1.0):
        page.mouse.move(
            *[a + t * (b - a) for a, b in zip((box["x"] + box["width"] / 2, box["y"] + box["height"] / 2), target)]
        )
    r = rev(page)
    page.mouse.up()
    page.wait_for_function(f"Number(document.body.dataset.rev) >= {r} && !inflight && !pending")
    res = last(page)
    given = res["problem"]["tangents"][2]
    assert given == pytest.approx(math.pi / 4, abs=0.05)
    k = res["knots"][2]
    assert math.remainder(k["theta"] - given, 2 * math.pi) == pytest.approx(0, abs=1e-9)
    seg = res["segments"][2]
    assert seg["start"]["theta"] == pytest.approx(given, abs=1e-9)


def test_zoom_and_pan_keep_the_knots(server, page):
    start(page, server)
    vb0 = [float(v) for v in page.get_attribute("#canvas", "viewBox").split()]
    cx, cy = screen(page, 0.0, 0.0)
    page.mouse.move(cx, cy)
    page.mouse.wheel(0, -400)
    page.wait_for_function(f"document.getElementById('canvas').getAttribute('viewBox') !== '{' '.join(map(str, vb0))}'")
    vb1 = [float(v) for v in page.get_attribute("#canvas", "viewBox").split()]
    assert vb1[2] < 0.8 * vb0[2]  # zoomed in
    assert screen(page, 0.0, 0.0) == pytest.approx((cx, cy), abs=1.0)  # about the pointer
    assert same(knots(page), KNOTS, 0.02)
    page.keyboard.down("Shift")
    page.mouse.move(cx, cy)
    page.mouse.down()
    page.mouse.move(cx + 100, cy + 40, steps=5)
    page.mouse.up()
    page.keyboard.up("Shift")
    assert screen(page, 0.0, 0.0) == pytest.approx((cx + 100, cy + 40), abs=1.5)
    assert same(knots(page), KNOTS, 0.02)
    page.click("#fit")
    for x, y in KNOTS:
        sx, sy = screen(page, x, y)
        box = page.locator("#canvas").bounding_box()
        assert box["x"] <= sx <= box["x"] + box["width"] and box["y"] <= sy <= box["y"] + box["height"]


@pytest.mark.parametrize(
    "name, text, want, closed",
    [
        ("knots.csv", "x,y\n0,0\n1,1\n2,0\n3,1\n", [(0, 0), (1, 1), (2, 0), (3, 1)], False),
        (
            "drawing.svg",
            '<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 L 1 -0.5 l 1 0.5 C 2.5 0 3 1 2 1 Z"/></svg>',
            [(0, 0), (1, 0.5), (2, 0), (2, -1)],
            True,
        ),
        (
            "problem.json",
            json.dumps(
                {"points": [{"x": 0, "y": 0}, {"x": 1, "y": 0.5}, {"x": 2, "y": 0}], "corners": [], "closed": False}
            ),
            [(0, 0), (1, 0.5), (2, 0)],
            False,
        ),
    ],
)
def test_import(server, page, tmp_path, name, text, want, closed):
    page.goto(server + "/spline")
    page.wait_for_function("typeof state !== 'undefined'")
    f = tmp_path / name
    f.write_text(text)
    act(page, lambda: page.set_input_files("#import", str(f)))
    assert same(knots(page), want)
    assert page.evaluate("state.closed") is closed
    res = last(page)
    assert res["status"] == "ok" and same([(p["x"], p["y"]) for p in res["problem"]["points"]], want)


def test_import_error_is_shown(server, page, tmp_path):
    page.goto(server + "/spline")
    page.wait_for_function("typeof state !== 'undefined'")
    f = tmp_path / "bad.csv"
    f.write_text("0,0\n1,one\n")
    act(page, lambda: page.set_input_files("#import", str(f)))
    assert "CSV line 2" in page.inner_text("#message") and knots(page) == []


def test_exports(server, page, tmp_path):
    start(page, server, KNOTS[:4])
    act(page, lambda: page.check("#closed"))
    res = last(page)
    assert res["status"] == "ok" and res["problem"]["closed"] is True
    with page.expect_download() as dl:
        page.click("#export-svg")
    svg = tmp_path / "spline.svg"
    dl.value.save_as(svg)
    root = ET.parse(svg).getroot()
    x0, y0, w, h = (float(v) for v in root.get("viewBox").split())
    # Every point of the curve inside the exported viewBox (y flipped by the group).
    for seg in res["segments"]:
        for x, y in zip(seg["samples"]["x"], seg["samples"]["y"]):
            assert x0 < x < x0 + w and y0 < -y < y0 + h
    with page.expect_download() as dl:
        page.click("#export-json")
    js = tmp_path / "spline.json"
    dl.value.save_as(js)
    doc = json.loads(js.read_text())
    assert doc["problem"] == res["problem"] and doc["total_energy"] == pytest.approx(res["total_energy"], rel=1e-12)
    with page.expect_download() as dl:
        page.click("#export-dxf")
    dxf = tmp_path / "spline.dxf"
    dl.value.save_as(dxf)
    import ezdxf

    entities = list(ezdxf.readfile(str(dxf)).modelspace())
    assert len(entities) == 1 and entities[0].dxftype() == "SPLINE" and entities[0].closed
    ctrl = [tuple(p)[:2] for p in entities[0].control_points]
    # The B-spline passes through every knot (its Bézier joints include them).
    for x, y in knots(page):
        assert min(math.hypot(x - a, y - b) for a, b in ctrl) < 1e-9
    os.makedirs(ARTIFACTS, exist_ok=True)
    page.screenshot(path=os.path.join(ARTIFACTS, "spline-editor-closed.png"))


def test_error_clears_the_old_curve(server, page):
    start(page, server, KNOTS[:3])
    assert page.locator("#curves path").count() == 2
    # A fourth knot on the third: coincident knots are refused (400).
    act(page, lambda: page.evaluate("state.knots.push({...state.knots[2]}); solve()"))
    assert page.locator("#curves path").count() == 0
    assert "error" in page.get_attribute("#message", "class") and "coincid" in page.inner_text("#message")
    assert page.evaluate("window.lastSpline") is None


def post_spline(server, body) -> dict:
    import urllib.request

    req = urllib.request.Request(
        server + "/api/spline", data=json.dumps(body).encode(), headers={"Content-Type": "application/json"}
    )
    with urllib.request.urlopen(req) as r:
        return json.load(r)


def test_follow_solves_warm_from_the_previous_answer(server):
    """`follow` with one knot moved: the answer is `Spline.moved` of the
    previous spline (the same minimum followed); with two knots moved it is
    ignored (the cold solve)."""
    import truespline as ts

    pts = [(0, 0), (1, 1), (2, 0.5), (3, 1.5), (4, 0), (5, 1)]
    body = {"points": [{"x": x, "y": y} for x, y in pts], "energy": "tension", "sigma": 1.0}
    first = post_spline(server, body)
    follow = {
        "problem": first["problem"],
        "segments": [{k: v for k, v in s.items() if k != "samples"} for s in first["segments"]],
        "sigma": first["sigma"],
    }
    one = [list(p) for p in pts]
    one[2] = [2.05, 0.55]
    warm = post_spline(server, {**body, "points": [{"x": x, "y": y} for x, y in one], "follow": follow})
    want = ts.spline(pts, sigma=1.0).moved(2, 2.05, 0.55)
    assert warm["status"] == "ok" and warm["total_energy"] == pytest.approx(want.total_energy, rel=1e-12)
    assert [s["kappa0"] for s in warm["segments"]] == pytest.approx(
        [c.kappa0 for c in want.segments], rel=1e-9, abs=1e-12
    )
    two = [list(p) for p in one]
    two[4] = [4.1, 0.1]
    cold = post_spline(server, {**body, "points": [{"x": x, "y": y} for x, y in two], "follow": follow})
    assert cold["total_energy"] == pytest.approx(ts.spline(two, sigma=1.0).total_energy, rel=1e-12)


def test_drag_sends_the_previous_answer(server, page):
    start(page, server)
    sent = []
    page.on("request", lambda r: r.url.endswith("/api/spline") and sent.append(json.loads(r.post_data)))
    x, y = screen(page, *knots(page)[2])
    r = rev(page)
    page.mouse.move(x, y)
    page.mouse.down()
    for i in range(1, 6):
        page.mouse.move(x + 4 * i, y - 6 * i)
    page.mouse.up()
    wait_settled(page, r)
    assert sent and all("follow" in b for b in sent)
    res = last(page)
    assert res["status"] == "ok" and same([(p["x"], p["y"]) for p in res["problem"]["points"]], knots(page))
