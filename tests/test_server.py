"""The editor's JSON API: same schema as ``truespline solve --json``, drawing
data that matches the curves, and every bad request a 4xx with a message
(including 1,000 requests fuzzed from the schema: never a 5xx)."""

import json
import math
import random

import numpy as np
import pytest
from starlette.testclient import TestClient

import truespline as ts
import truespline.compare  # noqa: F401  (ts.compare_json below)
from truespline.server.app import MAX_BODY, create_app

GOOD = {
    "start": {"x": -1, "y": 0, "theta": 1.0},
    "end": {"x": 1, "y": 0.2, "theta": -0.8},
    "model": "tension",
    "sigma": 2.0,
}

# The fixed-length model's request without the tension's sigma.
LENGTH = {"start": GOOD["start"], "end": GOOD["end"], "model": "length"}


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(), raise_server_exceptions=False) as c:
        yield c


def test_health_and_page(client):
    h = client.get("/api/health").json()
    assert h["status"] == "ok" and set(h["models"]) == {"tension", "free", "length", "scale_invariant"}
    page = client.get("/")
    assert page.status_code == 200 and "editor.js" in page.text
    assert client.get("/static/editor.js").status_code == 200


@pytest.mark.parametrize("model", ["tension", "free", "length", "scale_invariant"])
def test_solve_matches_the_library_and_the_cli_schema(client, model):
    params = {"tension": {"sigma": 2.0}, "length": {"length": 3.0}}.get(model, {})
    req = dict({k: GOOD[k] for k in ("start", "end")}, model=model, bezier_tol=1e-6, **params)
    r = client.post("/api/solve", json=req)
    assert r.status_code == 200
    out = r.json()
    start, end = ((p["x"], p["y"], p["theta"]) for p in (req["start"], req["end"]))
    lib = {
        "tension": lambda: ts.solve_tension(start, end, 2.0),
        "free": lambda: ts.solve_free(start, end),
        "length": lambda: ts.solve_length(start, end, 3.0),
        "scale_invariant": lambda: ts.solve_scale_invariant(start, end),
    }[model]()
    ref = lib.to_json()
    assert out["status"] == ref["status"] and len(out["solutions"]) == len(ref["solutions"]) >= 1
    for got, want, sol in zip(out["solutions"], ref["solutions"], lib):
        assert {k: got[k] for k in want} == want
        # Drawing data: the samples lie on the curve; the path is the Bézier fit of the curve.
        smp = got["samples"]
        assert len(smp["x"]) == 200
        pts = sol.curve.point(np.array(smp["s"]))
        assert np.abs(pts - np.column_stack([smp["x"], smp["y"]])).max() < 1e-12
        assert got["path"] == sol.curve.to_svg_path(tol=1e-6 * math.hypot(end[0] - start[0], end[1] - start[1]))


def test_comparison_families_on_request(client):
    out = client.post("/api/solve", json=dict(GOOD, compare=True)).json()
    start, end = ((p["x"], p["y"], p["theta"]) for p in (GOOD["start"], GOOD["end"]))
    ref = ts.compare_json(start, end)["families"][2:]
    got = out["comparison"]
    assert [g["family"] for g in got] == [r["family"] for r in ref]
    for g, r in zip(got, ref):
        assert g["status"] == r["status"] and g["energy"] == r["energy"]
        if g["status"] == "ok":
            assert len(g["x"]) == len(g["y"]) > 10
    assert "comparison" not in client.post("/api/solve", json=GOOD).json()
    assert client.post("/api/solve", json=dict(GOOD, compare="yes")).status_code == 400


def test_no_solution_is_a_200_with_status(client):
    # Chord 1 at σ·d² = 1e5: nothing resolvable (see RESOLVABLE_TENSION).
    r = client.post("/api/solve", json=dict(GOOD, sigma=1e5))
    assert r.status_code == 200 and r.json()["status"] in ("ok", "no_solution") and r.json()["message"]


@pytest.mark.parametrize(
    "body, status, match",
    [
        (b"{", 400, "malformed JSON"),
        (b"[1, 2]", 400, "JSON object"),
        (json.dumps(dict(GOOD, model="spline")).encode(), 400, "unknown model"),
        (json.dumps(GOOD).replace("1.0", "NaN").encode(), 400, "non-finite"),
        (json.dumps(GOOD).replace("2.0", "Infinity").encode(), 400, "non-finite"),
        (json.dumps(dict(GOOD, sigma=-1)).encode(), 400, "sigma must be >= 0"),
        (json.dumps(dict(GOOD, sigma="2")).encode(), 400, "must be a number"),
        (json.dumps(dict(GOOD, periods=0)).encode(), 400, "periods"),
        (
            json.dumps(dict(GOOD, start={"x": 1, "y": 0.2, "theta": 0})).replace('"x": -1', '"x": 1').encode(),
            400,
            "different from the start",
        ),
        (json.dumps(dict(GOOD, start=[0, 0, 0])).encode(), 400, "start must be an object"),
        (json.dumps(dict(GOOD, bezier_tol=0)).encode(), 400, "bezier_tol"),
        (json.dumps(dict(LENGTH, length=1.0)).encode(), 400, "at least the chord"),
        (json.dumps(LENGTH).encode(), 400, "length must be a number"),
        # A parameter the model cannot use is refused, not dropped.
        (json.dumps(dict(GOOD, model="free")).encode(), 400, "only model 'tension' takes sigma"),
        (json.dumps(dict(GOOD, length=2.0)).encode(), 400, "only model 'length' takes a length"),
        (json.dumps(dict(GOOD, pad="x" * (MAX_BODY + 1))).encode(), 413, "over"),
    ],
)
def test_bad_requests_get_4xx_with_a_message(client, body, status, match):
    r = client.post("/api/solve", content=body, headers={"Content-Type": "application/json"})
    assert r.status_code == status and match in r.json()["error"]


def _fuzz(rng):
    def number():
        return rng.choice([0, 1, -1, 1e-300, 1e300, -1e-9, 3.5, 1e6, "1", None, True, [], {}, float("nan")])

    def pose():
        if rng.random() < 0.03:
            return rng.choice([None, 1, "p", [0, 0, 0]])
        p = {k: (number() if rng.random() < 0.08 else rng.uniform(-3, 3)) for k in ("x", "y", "theta")}
        if rng.random() < 0.03:
            p.pop(rng.choice(["x", "y", "theta"]))
        return p

    model = rng.choice(["tension"] * 5 + ["scale_invariant"] * 3 + ["free"] * 2 + ["length"] * 2 + ["fixed", 3, None])
    req = {"start": pose(), "end": pose(), "model": model}
    # Each model's own parameter; now and then one it cannot use.
    if model in ("tension", "fixed", 3, None) or rng.random() < 0.05:
        req["sigma"] = number() if rng.random() < 0.1 else rng.uniform(0, 200)
    if model in ("length", "fixed", 3, None) or rng.random() < 0.05:
        req["length"] = number() if rng.random() < 0.1 else rng.uniform(0.5, 8)
    req["periods"] = rng.choice([1] * 8 + [2, 0, 65, 1.5, "1", None])
    for k in list(req):
        if rng.random() < 0.03:
            del req[k]
    text = json.dumps(req, allow_nan=True)
    if rng.random() < 0.03:
        text = text[: rng.randrange(len(text))]
    return text.encode()


def test_fuzzed_requests_never_give_a_5xx(client):
    rng = random.Random(6)
    codes = {}
    for _ in range(1000):
        r = client.post("/api/solve", content=_fuzz(rng), headers={"Content-Type": "application/json"})
        codes[r.status_code] = codes.get(r.status_code, 0) + 1
        assert r.status_code < 500, r.text
        assert ("error" in r.json()) == (r.status_code != 200)
    assert codes.get(200, 0) > 200 and codes.get(400, 0) > 200  # both paths well exercised
    assert client.get("/api/health").status_code == 200
