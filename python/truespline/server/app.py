"""The ``truespline serve`` application (Starlette on uvicorn).

``POST /api/solve`` takes the ``problem`` object of ``truespline solve
--json`` (:class:`truespline.schema.SolveRequest`: ``{"start": {"x", "y",
"theta"}, "end": {...}, "model", "sigma", "length", "periods"}``, radians)
and answers with the same JSON as the CLI
(:class:`truespline.schema.SolveResponse`), plus per solution what the
editor draws: ``"samples"`` (``s, x, y, theta, kappa`` at ``samples``
points uniform in arc length: the drawn polyline, the curvature comb and
the κ(s) plot) and, when the request has ``"bezier_tol"`` (relative to the
chord), ``"path"``: SVG path data of cubic Béziers within that distance of
the curve (for export; fitting costs about 0.5 ms per piece, too slow for
every drag step). With ``"compare": true`` the answer adds
``"comparison"``: the biarc, clothoid and cubic for the same data (the
:class:`truespline.schema.Family` of ``truespline compare --json`` plus
``x``, ``y``). ``GET /api/health`` says it is alive and gives the model
names and limits; ``GET /api/openapi.json`` is the OpenAPI document of
these bodies; ``GET /`` is the editor (static files shipped in the
package, no CDN). ``POST /api/spline`` takes the ``problem`` of
``truespline spline --json`` (:class:`truespline.schema.SplineRequest`)
and answers its JSON (:class:`truespline.schema.SplineResponse`) with
``samples`` per segment and, with ``bezier_tol``, the ``path``; ``POST
/api/spline.dxf`` takes the same body and answers the spline as a DXF
file; ``GET /spline`` is the spline editor.

Bad requests (bodies over 64 KiB, malformed JSON, non-finite numbers,
wrong types, unknown models, values the core refuses, answers of more than
``schema.MAX_ANSWER_POINTS`` sample points) get 4xx with a message. Each solve
runs in a worker process (:mod:`truespline.server.workers`) that is ended
at the time limit (503); beyond the number of solves the workers can take,
the answer is 503 with ``Retry-After``.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
from collections.abc import Mapping
from typing import Any

import pydantic
from starlette.applications import Starlette
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from truespline import DEFAULTS, LIMITS, MODELS, __version__, schema
from truespline.compare import comparison_families, family
from truespline.server.workers import Busy, TimeLimit, Workers
from truespline.solve import solve

MAX_BODY = 64 * 1024
TIME_LIMIT_S = 5.0
STATIC = os.path.join(os.path.dirname(__file__), "static")


class BadRequest(ValueError):
    """A request the API rejects with 400 and this message."""


def _reject_constant(name):
    raise BadRequest(f"non-finite number {name} in the request: every number must be finite")


def _describe(err: Mapping[str, Any]) -> str:
    """One pydantic error as a sentence naming the field."""
    where = ".".join(str(p) for p in err["loc"])
    got = json.dumps(err.get("input"), default=str)[:80]
    kind = err["type"]
    if not where:
        return "the request must be a JSON object (the 'problem' of truespline solve --json)"
    if kind in ("model_type", "dict_type", "model_attributes_type"):
        return f'{where} must be an object {{"x", "y", "theta"}} (theta in radians), got {got}'
    if kind == "finite_number":
        return f"{where} must be a finite number, got a non-finite {got}"
    if kind in ("float_type", "float_parsing", "int_from_float"):
        return f"{where} must be a number, got {got}"
    if kind == "int_type":
        return f"{where} must be an integer, got {got}"
    if kind == "bool_type":
        return f"{where} must be true or false, got {got}"
    if kind == "missing":
        return f"{where} is missing"
    return f"{where}: {err['msg']}, got {got}"


def parse_request(body: bytes, model: type[pydantic.BaseModel] = schema.SolveRequest) -> Any:
    """The request of a body (shape and types; values are the core's), or BadRequest."""
    try:
        req = json.loads(body, parse_constant=_reject_constant)
    except BadRequest:
        raise
    except RecursionError:
        raise BadRequest("malformed JSON: nested too deeply") from None
    except (ValueError, UnicodeDecodeError) as e:
        raise BadRequest(f"malformed JSON: {e}") from None
    try:
        return model.model_validate(req)
    except pydantic.ValidationError as e:
        raise BadRequest(_describe(e.errors()[0])) from None


def check_answer_size(points: int) -> None:
    """Refuse an answer of more than :data:`truespline.schema.MAX_ANSWER_POINTS` sample points."""
    if points > schema.MAX_ANSWER_POINTS:
        raise BadRequest(
            f"the answer would hold {points} sample points (curves × samples), over the limit of "
            f"{schema.MAX_ANSWER_POINTS}: ask for fewer samples or fewer periods"
        )


def solve_problem(req: schema.SolveRequest) -> dict:
    """The CLI's solve JSON for the request, plus drawing data per solution."""
    res = solve(req.to_problem())
    check_answer_size(len(res) * req.samples)
    start, end = res.problem.start, res.problem.end
    chord = math.hypot(end[0] - start[0], end[1] - start[1])
    sols = []
    for i, s in enumerate(res):
        c = s.curve
        smp = c.sample(req.samples)
        drawing: dict[str, Any] = {"samples": schema.Samples.of(smp)}
        if req.bezier_tol is not None:
            drawing["path"] = c.to_svg_path(tol=req.bezier_tol * chord)
        sols.append(schema.solution_model(res, i, **drawing))
    extra = {"comparison": [family(r, drawn=True) for r in comparison_families(start, end)]} if req.compare else {}
    return schema.dump(schema.response(res, sols, **extra))


def solve_spline_request(req: schema.SplineRequest) -> dict:
    """The CLI's spline JSON for the request, plus drawing data."""
    sp = req.solved()
    check_answer_size(len(sp.segments) * req.samples)
    path = None
    if req.bezier_tol is not None and sp.segments:
        path = sp.to_svg_path(tol=req.bezier_tol * sp.length / len(sp.segments))
    return schema.spline_json(sp, req.problem(), samples=req.samples, path=path)


def spline_dxf_request(req: schema.SplineRequest) -> str:
    """The DXF text of the request's spline (its B-spline within
    ``bezier_tol`` of the mean chord, default ``DEFAULTS["bezier_tol"]``)."""
    from truespline.formats import dxf

    try:
        dxf._ezdxf()
    except ImportError as e:
        raise ValueError(str(e)) from None
    sp = req.solved()
    if not sp.segments:
        raise ValueError(f"no spline to write: {sp.message}")
    tol = (req.bezier_tol or DEFAULTS["bezier_tol"]) * sp.length / len(sp.segments)
    return dxf.text(sp, tol)


async def _answer(request: Request, model, work, media_type: str | None = None):
    """Read a bounded body, parse it as ``model`` here, run ``work`` in a
    worker process under the time limit; 400 for bad input, 413, 503 when
    busy (with Retry-After) or at the limit."""
    size = request.headers.get("content-length")
    if size is not None and (not size.isdigit() or int(size) > MAX_BODY):
        return JSONResponse({"error": f"request body over {MAX_BODY} bytes"}, status_code=413)
    body = b""
    async for chunk in request.stream():
        body += chunk
        if len(body) > MAX_BODY:
            return JSONResponse({"error": f"request body over {MAX_BODY} bytes"}, status_code=413)
    workers: Workers = request.app.state.workers
    try:
        req = parse_request(body, model)
        status, content = await workers.run(work, req)
    except BadRequest as e:
        return JSONResponse({"error": str(e)}, status_code=400)
    except Busy:
        return JSONResponse(
            {"error": f"the server is busy with {workers.capacity} solves; retry shortly"},
            status_code=503,
            headers={"Retry-After": "1"},
        )
    except TimeLimit:
        return JSONResponse(
            {"error": f"the solve took longer than the limit of {workers.time_limit} s and was stopped"},
            status_code=503,
        )
    if media_type is not None and status == 200:
        # The work returned text (encoded as one JSON string by the worker).
        return Response(json.loads(content), media_type=media_type)
    return Response(content, status_code=status, media_type="application/json")


async def api_spline(request: Request):
    return await _answer(request, schema.SplineRequest, solve_spline_request)


async def api_spline_dxf(request: Request):
    return await _answer(request, schema.SplineRequest, spline_dxf_request, media_type="application/dxf")


async def api_solve(request: Request):
    return await _answer(request, schema.SolveRequest, solve_problem)


async def health(request: Request):
    return JSONResponse(
        schema.dump(schema.Health(status="ok", version=__version__, models=list(MODELS), limits=LIMITS))
    )


def openapi_document() -> dict:
    """The OpenAPI 3.1 document of the API, its bodies' JSON Schemas from the pydantic models."""
    defs: dict = {}

    def ref(model, mode="validation"):
        js = model.model_json_schema(ref_template="#/components/schemas/{model}", mode=mode)
        defs.update(js.pop("$defs", {}))
        defs[model.__name__] = js
        return {"$ref": f"#/components/schemas/{model.__name__}"}

    error = {"type": "object", "properties": {"error": {"type": "string"}}, "required": ["error"]}
    bad = {
        "description": "bad request: the message says what was wrong",
        "content": {"application/json": {"schema": error}},
    }
    return {
        "openapi": "3.1.0",
        "info": {
            "title": "truespline",
            "version": __version__,
            "description": "Exact minimal-energy plane curves (elastica) between two poses.",
        },
        "paths": {
            "/api/solve": {
                "post": {
                    "summary": "every solution of one two-pose problem, with drawing data",
                    "requestBody": {
                        "required": True,
                        "content": {"application/json": {"schema": ref(schema.SolveRequest)}},
                    },
                    "responses": {
                        "200": {
                            "description": "the answer (status ok, no_solution or no_stable_minimizer)",
                            "content": {"application/json": {"schema": ref(schema.SolveResponse, "serialization")}},
                        },
                        "400": bad,
                        "413": bad,
                        "503": bad,
                    },
                }
            },
            "/api/spline": {
                "post": {
                    "summary": "the elastic spline through N knots, with drawing data",
                    "requestBody": {
                        "required": True,
                        "content": {"application/json": {"schema": ref(schema.SplineRequest)}},
                    },
                    "responses": {
                        "200": {
                            "description": "the spline (status ok, no_solution or no_stable_minimizer)",
                            "content": {"application/json": {"schema": ref(schema.SplineResponse, "serialization")}},
                        },
                        "400": bad,
                        "413": bad,
                        "503": bad,
                    },
                }
            },
            "/api/spline.dxf": {
                "post": {
                    "summary": "the same spline as a DXF file (one B-spline entity, closed for a closed spline)",
                    "requestBody": {
                        "required": True,
                        "content": {"application/json": {"schema": ref(schema.SplineRequest)}},
                    },
                    "responses": {
                        "200": {"description": "the DXF text", "content": {"application/dxf": {}}},
                        "400": bad,
                        "413": bad,
                        "503": bad,
                    },
                }
            },
            "/api/health": {
                "get": {
                    "summary": "alive, version, model names and limits",
                    "responses": {
                        "200": {
                            "description": "ok",
                            "content": {"application/json": {"schema": ref(schema.Health, "serialization")}},
                        }
                    },
                }
            },
            "/api/openapi.json": {
                "get": {"summary": "this document", "responses": {"200": {"description": "OpenAPI 3.1"}}}
            },
        },
        "components": {"schemas": defs},
    }


async def openapi(request: Request):
    return JSONResponse(openapi_document())


async def spline_page(request: Request):
    return FileResponse(os.path.join(STATIC, "spline.html"))


async def index(request: Request):
    return FileResponse(os.path.join(STATIC, "index.html"))


def create_app(time_limit: float = TIME_LIMIT_S, processes: int | None = None, queue: int | None = None) -> Starlette:
    """The application; solves run in ``processes`` worker processes (all
    cores by default), at most ``processes + queue`` at a time, each ended
    after ``time_limit`` seconds."""
    workers = Workers(time_limit, processes, queue)

    @contextlib.asynccontextmanager
    async def lifespan(app):
        yield
        workers.close()

    app = Starlette(
        routes=[
            Route("/", index),
            Route("/api/solve", api_solve, methods=["POST"]),
            Route("/api/spline", api_spline, methods=["POST"]),
            Route("/api/spline.dxf", api_spline_dxf, methods=["POST"]),
            Route("/spline", spline_page),
            Route("/api/health", health),
            Route("/api/openapi.json", openapi),
            Mount("/static", StaticFiles(directory=STATIC), name="static"),
        ],
        lifespan=lifespan,
    )
    app.state.workers = workers
    return app
