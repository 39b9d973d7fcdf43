"""The editor in a real browser (Playwright driving Debian's Chromium, which
`make test` installs when missing): load the page, drag the end handle,
check that the drawn paths and the solution list change and match
/api/solve for the new data, switch models, export SVG and parse it.
Screenshots are saved to build/test-artifacts/ (editor.png, editor-free-compare.png)."""

import json
import os
import urllib.request
import xml.etree.ElementTree as ET

from browser import ARTIFACTS, wait_settled


def api(server, problem):
    req = urllib.request.Request(
        server + "/api/solve", data=json.dumps(problem).encode(), headers={"Content-Type": "application/json"}
    )
    with urllib.request.urlopen(req) as r:
        return json.load(r)


def drawn(pg):
    """The drawn paths as (n, 2) point lists (they are polylines 'M x y L x y …')."""
    ds = pg.eval_on_selector_all("#curves path.solution", "els => els.map(e => e.getAttribute('d'))")
    return [[[float(v) for v in seg.split()] for seg in d[1:].split(" L ")] for d in ds]


def as_drawn(res):
    """What the page should draw for an /api/solve answer: each solution's samples."""
    return [[[x, y] for x, y in zip(s["samples"]["x"], s["samples"]["y"])] for s in res["solutions"]]


def rows(pg):
    return pg.eval_on_selector_all(
        "#solutions tbody tr", "els => els.map(e => Array.from(e.cells).map(c => c.textContent))"
    )


def state(pg):
    return pg.evaluate("({...state})")


def problem_of(st):
    import math

    p = {
        "start": {"x": st["x0"], "y": st["y0"], "theta": math.radians(st["t0"])},
        "end": {"x": st["x1"], "y": st["y1"], "theta": math.radians(st["t1"])},
        "model": st["model"],
        "periods": st["periods"],
        "samples": 200,
        "compare": st["compare"],
    }
    if st["model"] == "tension":
        p["sigma"] = st["sigma"]
    if st["model"] == "length":
        p["length"] = st["length"]
    return p


def test_editor_drag_switch_export(server, page, tmp_path):
    pg = page
    pg.goto(server + "/#x0=-1&y0=0&t0=60&x1=1&y1=0&t1=-60&model=tension&sigma=2&periods=1")
    pg.wait_for_function("Number(document.body.dataset.rev) > 0 && !inflight")
    before_paths, before_rows = drawn(pg), rows(pg)
    assert before_paths and len(before_rows) == len(before_paths)
    want = api(server, problem_of(state(pg)))
    assert before_paths == as_drawn(want)

    # Drag the end point handle by (−60, −90) px with the mouse.
    box = pg.locator("#end1").bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    rev = int(pg.evaluate("document.body.dataset.rev"))
    pg.mouse.move(cx, cy)
    pg.mouse.down()
    for i in range(1, 11):
        pg.mouse.move(cx - 6 * i, cy - 9 * i)
    pg.mouse.up()
    wait_settled(pg, rev)
    st = state(pg)
    assert st["y1"] > 0.3 and st["x1"] < 0.9, st
    after_paths, after_rows = drawn(pg), rows(pg)
    assert after_paths != before_paths and after_rows != before_rows
    want = api(server, problem_of(st))
    assert after_paths == as_drawn(want)
    assert len(after_rows) == len(want["solutions"])
    assert "y1=" in pg.url and f"{st['y1']:.4f}"[:5] in pg.url
    # Selecting a row highlights its curve.
    if len(after_rows) > 1:
        pg.locator("#solutions tbody tr").nth(1).click()
        assert "selected" in pg.locator("#solutions tbody tr").nth(1).get_attribute("class")
        assert "faded" not in pg.locator("#curves path.solution").nth(1).get_attribute("class")
    assert pg.locator("#comb line").count() > 10 and pg.locator("#kplot polyline").count() == 1

    # Switch to the scale-invariant model.
    rev = int(pg.evaluate("document.body.dataset.rev"))
    pg.select_option("#model", "scale_invariant")
    wait_settled(pg, rev)
    st = state(pg)
    assert st["model"] == "scale_invariant"
    want = api(server, problem_of(st))
    assert drawn(pg) == as_drawn(want) and want["solutions"]

    # Free length with the comparison overlay: the families drawn match the API.
    rev = int(pg.evaluate("document.body.dataset.rev"))
    pg.select_option("#model", "free")
    wait_settled(pg, rev)
    rev = int(pg.evaluate("document.body.dataset.rev"))
    pg.check("#compare")
    wait_settled(pg, rev)
    st = state(pg)
    assert st["model"] == "free" and st["compare"] and "compare=true" in pg.url
    free = api(server, problem_of(st))
    assert drawn(pg) == as_drawn(free)
    fam = [f for f in free["comparison"] if f["status"] == "ok"]
    assert pg.locator("#comparison path.family").count() == len(fam) >= 2
    assert pg.locator("#comparison-list li").count() == 3
    stable_cells = pg.eval_on_selector_all("#solutions tbody tr", "els => els.map(e => e.cells[6].textContent)")
    assert stable_cells == [{True: "yes", False: "no", None: "undecided"}[s["stable"]] for s in free["solutions"]]
    os.makedirs(ARTIFACTS, exist_ok=True)
    pg.screenshot(path=os.path.join(ARTIFACTS, "editor-free-compare.png"), full_page=True)
    # Fixed length: type L in the field.
    pg.select_option("#model", "length")
    wait_settled(pg, int(pg.evaluate("document.body.dataset.rev")) - 1)
    pg.fill("#length", "3.5")
    wait_settled(pg, int(pg.evaluate("document.body.dataset.rev")) - 1)
    st = state(pg)
    assert st["model"] == "length" and st["length"] == 3.5
    fixed = api(server, problem_of(st))
    assert drawn(pg) == as_drawn(fixed) and all(abs(s["length"] - 3.5) < 1e-12 for s in fixed["solutions"])
    pg.select_option("#model", "scale_invariant")
    wait_settled(pg, int(pg.evaluate("document.body.dataset.rev")) - 1)
    pg.uncheck("#compare")
    wait_settled(pg, int(pg.evaluate("document.body.dataset.rev")) - 1)
    st = state(pg)
    want = api(server, problem_of(st))

    # Export the selected curve as SVG and parse it.
    with pg.expect_download() as dl:
        pg.click("#export-svg")
    path = tmp_path / "curve.svg"
    dl.value.save_as(path)
    root = ET.parse(path).getroot()
    paths = root.findall(".//{http://www.w3.org/2000/svg}path")
    fitted = api(server, dict(problem_of(st), bezier_tol=1e-6))
    assert len(paths) == 1 and paths[0].get("d") == fitted["solutions"][0]["path"]

    os.makedirs(ARTIFACTS, exist_ok=True)
    pg.screenshot(path=os.path.join(ARTIFACTS, "editor.png"), full_page=True)


def test_no_solution_message_in_page(server, page):
    pg = page
    # Unresolvable tension (σ·d² = 1e5): the page shows the message, no curves.
    pg.goto(server + "/#x0=-1&y0=0&t0=90&x1=1&y1=0&t1=90&model=tension&sigma=100000&periods=1")
    pg.reload()
    pg.wait_for_function("Number(document.body.dataset.rev) > 0 && !inflight && !pending")
    res = api(server, problem_of(state(pg)))
    text = pg.inner_text("#message")
    assert res["status"] == "no_solution" and text == res["message"]
    assert "error" in pg.get_attribute("#message", "class") and drawn(pg) == []


def test_spline_editor_add_five_knots_and_drag(server, page):
    """The spline page: five clicks add five knots, dragging one re-solves;
    the page's last /api/spline answer passes through every knot (segment
    ends integrated by the closed form, to 1e-9) with no curvature jump."""
    pg = page
    pg.goto(server + "/spline")
    box = pg.locator("#canvas").bounding_box()
    x0, y0, w, h = box["x"], box["y"], box["width"], box["height"]
    for i, (fx, fy) in enumerate([(0.2, 0.6), (0.35, 0.35), (0.5, 0.55), (0.65, 0.35), (0.8, 0.6)]):
        rev = int(pg.evaluate("document.body.dataset.rev"))
        pg.mouse.click(x0 + fx * w, y0 + fy * h)
        if i >= 1:
            wait_settled(pg, rev)
    assert pg.locator("#knots circle").count() == 5
    before = pg.evaluate("window.lastSpline")
    knot = pg.locator("#knots circle").nth(2).bounding_box()
    cx, cy = knot["x"] + knot["width"] / 2, knot["y"] + knot["height"] / 2
    rev = int(pg.evaluate("document.body.dataset.rev"))
    pg.mouse.move(cx, cy)
    pg.mouse.down()
    for i in range(1, 8):
        pg.mouse.move(cx + 3 * i, cy - 8 * i)
    pg.mouse.up()
    wait_settled(pg, rev)
    res = pg.evaluate("window.lastSpline")
    assert res["status"] == "ok", res["message"]
    assert res["knots"][2]["y"] > before["knots"][2]["y"] + 0.1
    import truespline as ts

    pts = [(k["x"], k["y"]) for k in res["knots"]]
    assert pts == [(p["x"], p["y"]) for p in res["problem"]["points"]]
    for i, seg in enumerate(res["segments"]):
        c = ts.Elastica(
            seg["sigma"],
            seg["kappa0"],
            seg["dkappa0"],
            seg["length"],
            seg["start"]["x"],
            seg["start"]["y"],
            seg["start"]["theta"],
        )
        end = c.end
        assert abs(end[0] - pts[i + 1][0]) < 1e-9 and abs(end[1] - pts[i + 1][1]) < 1e-9
        if i + 1 < len(res["segments"]):
            assert abs(c.kappa(c.length) - res["segments"][i + 1]["kappa0"]) < 1e-9
    assert all(abs(k["kappa_jump"]) < 1e-9 for k in res["knots"])
    assert pg.locator("#comb line").count() > 10
    pg.screenshot(path=os.path.join(ARTIFACTS, "spline-editor.png"))
