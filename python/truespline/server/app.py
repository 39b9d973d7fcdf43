"""The ``truespline serve`` application (Starlette on uvicorn).

``POST /api/solve`` takes the ``problem`` object of ``truespline solve
--json`` (``{"start": {"x", "y", "theta"}, "end": {...}, "model":
"tension" | "free" | "length" | "scale_invariant", "sigma", "length",
"periods"}``, radians) and answers
with the same JSON as the CLI, plus per solution what the editor draws:
``"samples"`` (``s, x, y, theta, kappa`` at ``samples`` points uniform in
arc length: the drawn polyline, the curvature comb and the κ(s) plot) and,
when the request has ``"bezier_tol"`` (relative to the chord), ``"path"``:
SVG path data of cubic Béziers within that distance of the curve (for
export; fitting costs about 1 ms per piece, too slow for every drag step).
With ``"compare": true`` the answer adds ``"comparison"``: the biarc,
clothoid and cubic for the same data (``family, status, energy, length,
scale_invariant_energy, x, y``). ``GET /api/health`` says it is alive;
``GET /`` is the editor (static files shipped in the package, no CDN).

Bad requests (bodies over 64 KiB, malformed JSON, non-finite numbers,
unknown models or fields out of range) get 4xx with a message; each solve
runs in a worker thread under a time limit.
"""

from __future__ import annotations

import json
import math
import os

import anyio
from starlette.applications import Starlette
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from truespline import __version__
from truespline.compare import comparison_families
from truespline.solve import solve_free, solve_length, solve_scale_invariant, solve_tension

MAX_BODY = 64 * 1024
TIME_LIMIT_S = 5.0
MODELS = ("tension", "free", "length", "scale_invariant")
MAX_SAMPLES = 2000
STATIC = os.path.join(os.path.dirname(__file__), "static")


class BadRequest(ValueError):
    """A request the API rejects with 400 and this message."""


def _reject_constant(name):
    raise BadRequest(f"non-finite number {name} in the request: every number must be finite")


def _number(obj, key, where, default=None):
    v = obj.get(key, default)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise BadRequest(f"{where}.{key} must be a number, got {json.dumps(v)}")
    v = float(v)
    if not math.isfinite(v):
        raise BadRequest(f"{where}.{key} must be finite, got {v}")
    return v


def _pose(req, key):
    p = req.get(key)
    if not isinstance(p, dict):
        raise BadRequest(f"{key} must be an object {{\"x\", \"y\", \"theta\"}} (theta in radians)")
    return tuple(_number(p, k, key) for k in ("x", "y", "theta"))


def _integer(req, key, default, lo, hi):
    v = req.get(key, default)
    if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
        raise BadRequest(f"{key} must be an integer from {lo} to {hi}, got {json.dumps(v)}")
    return v


def parse_problem(body: bytes) -> dict:
    """The validated problem of a request body, or BadRequest."""
    try:
        req = json.loads(body, parse_constant=_reject_constant)
    except BadRequest:
        raise
    except (ValueError, UnicodeDecodeError) as e:
        raise BadRequest(f"malformed JSON: {e}") from None
    if not isinstance(req, dict):
        raise BadRequest("the request must be a JSON object (the 'problem' of truespline solve --json)")
    model = req.get("model", "tension")
    if model not in MODELS:
        raise BadRequest(f"unknown model {json.dumps(model)}; known: {', '.join(MODELS)}")
    out = {"start": _pose(req, "start"), "end": _pose(req, "end"), "model": model,
           "periods": _integer(req, "periods", 1, 1, 64), "samples": _integer(req, "samples", 200, 2, MAX_SAMPLES)}
    if model == "tension":
        out["sigma"] = _number(req, "sigma", "problem")
        if out["sigma"] < 0:
            raise BadRequest(f"sigma must be >= 0, got {out['sigma']}")
    if model == "length":
        out["length"] = _number(req, "length", "problem")
    out["compare"] = req.get("compare", False)
    if not isinstance(out["compare"], bool):
        raise BadRequest(f"compare must be true or false, got {json.dumps(out['compare'])}")
    out["bezier_tol"] = None
    if "bezier_tol" in req:
        tol = _number(req, "bezier_tol", "problem")
        if not 1e-9 <= tol <= 0.1:
            raise BadRequest(f"bezier_tol must be from 1e-9 to 0.1 (relative to the chord), got {tol}")
        out["bezier_tol"] = tol
    return out


def solve_problem(p: dict) -> dict:
    """The CLI's solve JSON for problem ``p``, plus drawing data per solution."""
    if p["model"] == "tension":
        res = solve_tension(p["start"], p["end"], p["sigma"], periods=p["periods"])
    elif p["model"] == "free":
        res = solve_free(p["start"], p["end"], periods=p["periods"])
    elif p["model"] == "length":
        res = solve_length(p["start"], p["end"], p["length"], periods=p["periods"])
    else:
        res = solve_scale_invariant(p["start"], p["end"], periods=p["periods"])
    out = res.to_json()
    if p["compare"]:
        out["comparison"] = [
            {"family": r.family, "status": r.status, "energy": r.energy, "length": r.length, "scale_invariant_energy": r.scale_invariant_energy,
             **({"x": r.points[:, 0].tolist(), "y": r.points[:, 1].tolist()} if r.points is not None else {})}
            for r in comparison_families(p["start"], p["end"])
        ]
    chord = math.hypot(p["end"][0] - p["start"][0], p["end"][1] - p["start"][1])
    for s, js in zip(res, out["solutions"]):
        c = s.curve
        smp = c.sample(p["samples"])
        if p["bezier_tol"] is not None:
            js["path"] = c.to_svg_path(tol=p["bezier_tol"] * chord)
        js["samples"] = {k: getattr(smp, k).tolist() for k in ("s", "x", "y", "theta", "kappa")}
    return out


async def api_solve(request: Request):
    size = request.headers.get("content-length")
    if size is not None and (not size.isdigit() or int(size) > MAX_BODY):
        return JSONResponse({"error": f"request body over {MAX_BODY} bytes"}, status_code=413)
    body = b""
    async for chunk in request.stream():
        body += chunk
        if len(body) > MAX_BODY:
            return JSONResponse({"error": f"request body over {MAX_BODY} bytes"}, status_code=413)
    try:
        problem = parse_problem(body)
        with anyio.fail_after(TIME_LIMIT_S):
            result = await anyio.to_thread.run_sync(solve_problem, problem, abandon_on_cancel=True)
    except TimeoutError:
        return JSONResponse({"error": f"the solve took longer than the limit of {TIME_LIMIT_S} s"}, status_code=503)
    except (ValueError, TypeError) as e:
        # BadRequest and the solvers' own ValueError/TypeError (e.g. coincident points).
        return JSONResponse({"error": str(e)}, status_code=400)
    return JSONResponse(result)


async def health(request: Request):
    return JSONResponse({"status": "ok", "version": __version__, "models": list(MODELS)})


async def index(request: Request):
    return FileResponse(os.path.join(STATIC, "index.html"))


def create_app() -> Starlette:
    return Starlette(routes=[
        Route("/", index),
        Route("/api/solve", api_solve, methods=["POST"]),
        Route("/api/health", health),
        Mount("/static", StaticFiles(directory=STATIC), name="static"),
    ])
