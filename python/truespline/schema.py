"""The JSON contract shared by the CLI, the server and the editor
(pydantic v2 models; angles in radians).

``truespline solve --json`` prints a :class:`SolveResponse`; ``POST
/api/solve`` takes a :class:`SolveRequest` (the response's ``problem``
plus drawing options) and answers a :class:`SolveResponse` whose solutions
carry drawing data. ``truespline compare --json`` and the server's
``comparison`` share :class:`Family`. Model names and limits come from the
Rust core (``truespline.MODELS``, ``truespline.LIMITS``); value checks are
the core's (a :class:`truespline.Problem` is built from every request), the
models here check only the JSON's shape and types.
"""

from __future__ import annotations

from typing import Annotated, Any, Optional

from pydantic import BaseModel, ConfigDict, Field

from truespline._core import LIMITS, MODELS, Problem

#: Most drawing samples per solution in one answer (bounds its size).
MAX_DRAW_SAMPLES = 2000
#: Most drawing samples in one answer, over all its curves (about 100 bytes each).
MAX_ANSWER_POINTS = 200_000

#: Numbers: finite floats; JSON integers are accepted, bools and strings not.
Number = Annotated[float, Field(strict=True, allow_inf_nan=False)]
#: Integers: bools and floats are not.
Integer = Annotated[int, Field(strict=True)]


class _Model(BaseModel):
    model_config = ConfigDict(extra="ignore", frozen=True)


class Pose(_Model):
    """A pose: position and tangent angle (radians)."""

    x: Number
    y: Number
    theta: Number


class ProblemModel(_Model):
    """The ``problem`` object: two poses, the model and its parameter,
    the period limit. ``sigma`` applies to ``"tension"``, ``length`` to
    ``"length"``."""

    start: Pose
    end: Pose
    model: Annotated[str, Field(strict=True, json_schema_extra={"enum": list(MODELS)})] = "tension"
    sigma: Optional[Number] = None
    length: Optional[Number] = None
    periods: Annotated[int, Field(strict=True, json_schema_extra={"minimum": 1, "maximum": LIMITS["max_periods"]})] = 1

    def to_problem(self) -> Problem:
        """The validated core problem (raises the core's errors)."""
        pose = lambda p: (p.x, p.y, p.theta)
        return Problem(
            pose(self.start), pose(self.end), self.model, sigma=self.sigma, length=self.length, periods=self.periods
        )

    @classmethod
    def of(cls, p: Problem) -> "ProblemModel":
        """The JSON form of a core problem: ``sigma`` for tension, ``length``
        for fixed length, absent otherwise."""
        pose = lambda t: Pose(x=t[0], y=t[1], theta=t[2])
        extra: dict[str, Any] = {}
        if p.sigma is not None:
            extra["sigma"] = p.sigma
        if p.length is not None:
            extra["length"] = p.length
        return cls(start=pose(p.start), end=pose(p.end), model=p.model, periods=p.periods, **extra)


class Samples(_Model):
    """Drawing data: ``s, x, y, theta, kappa`` uniform in arc length."""

    s: list[float]
    x: list[float]
    y: list[float]
    theta: list[float]
    kappa: list[float]

    @classmethod
    def of(cls, smp) -> "Samples":
        """The drawing data of a :class:`truespline.Samples`."""
        return cls(**{k: getattr(smp, k).tolist() for k in ("s", "x", "y", "theta", "kappa")})


class SolutionModel(_Model):
    """One solution. ``stable`` and ``instability`` (``"saddle"``,
    ``"fold"`` or null) only for free and fixed length; ``samples`` and
    ``path`` (SVG path data) only from the server."""

    sigma: float
    kappa0: float
    dkappa0: float
    length: float
    bending_energy: float
    total_energy: float
    inflectional: bool
    periods: float
    end_error: float
    scale_invariant_energy: float
    objective: str
    regime: str
    minimizer: bool
    stable: Optional[bool] = None
    instability: Optional[str] = None
    samples: Optional[Samples] = None
    path: Optional[str] = None


class Family(_Model):
    """A comparison family (biarc, clothoid, cubic, or an elastica row):
    energy ∫κ², length, L·∫κ², its parameters; ``x``, ``y`` drawing data
    from the server."""

    family: str
    status: str
    energy: Optional[float] = None
    length: Optional[float] = None
    scale_invariant_energy: Optional[float] = None
    params: dict[str, Any] = Field(default_factory=dict)
    x: Optional[list[float]] = None
    y: Optional[list[float]] = None


class SolveResponse(_Model):
    """The answer to one problem (``truespline solve --json``; the server
    adds drawing data and, on request, ``comparison``)."""

    problem: ProblemModel
    status: str
    message: str
    case: Optional[int]
    solutions: list[SolutionModel]
    comparison: Optional[list[Family]] = None


class SolveRequest(ProblemModel):
    """``POST /api/solve``: a problem plus what the editor draws:
    ``samples`` points per solution, ``bezier_tol`` (relative to the chord)
    for an SVG path of each, ``compare`` for the comparison families."""

    samples: Annotated[int, Field(strict=True, ge=2, le=MAX_DRAW_SAMPLES)] = 200
    compare: Annotated[bool, Field(strict=True)] = False
    bezier_tol: Optional[Annotated[float, Field(strict=True, ge=1e-9, le=0.1, allow_inf_nan=False)]] = None


class Point(_Model):
    """A knot position."""

    x: Number
    y: Number


class SplineProblemModel(_Model):
    """The spline's ``problem`` object: knots, closed or open, given
    tangents (radians, ``null`` where free), corner indices, the energy
    (one of the model names) and its parameter: ``sigma`` for
    ``"tension"``, ``total_length`` for ``"length"``."""

    points: list[Point]
    closed: Annotated[bool, Field(strict=True)] = False
    tangents: Optional[list[Optional[Number]]] = None
    corners: list[Integer] = Field(default_factory=list)
    energy: Annotated[str, Field(strict=True, json_schema_extra={"enum": list(MODELS)})] = "tension"
    sigma: Optional[Number] = None
    total_length: Optional[Number] = None

    @classmethod
    def of(cls, sp) -> "SplineProblemModel":
        """The problem a :class:`truespline.Spline` solves (its knots, given
        tangents, corners and energy)."""
        import math

        tangents = [None if math.isnan(t) else float(t) for t in sp.given_tangents]
        extra: dict[str, float] = {}
        if sp.model == "tension":
            extra["sigma"] = float(sp.sigma)
        elif sp.model == "length":
            extra["total_length"] = float(sp.length)
        return cls(
            points=[Point(x=float(p[0]), y=float(p[1])) for p in sp.knots],
            closed=bool(sp.closed),
            tangents=tangents if any(t is not None for t in tangents) else None,
            corners=list(sp.corners),
            energy=sp.model,
            **extra,
        )

    def to_spline(self):
        """The solved :class:`truespline.Spline` (raises the core's errors)."""
        from truespline.spline import spline

        nan = float("nan")
        tangents = None if self.tangents is None else [nan if t is None else t for t in self.tangents]
        return spline(
            [(p.x, p.y) for p in self.points],
            closed=self.closed,
            tangents=tangents,
            corners=self.corners,
            energy=self.energy,
            sigma=self.sigma,
            total_length=self.total_length,
        )


class KnotModel(_Model):
    """A knot of a solved spline: position, tangent angle and curvature
    (of the segment leaving it), ``kappa_jump = κ_left − κ_right``."""

    x: float
    y: float
    theta: float
    kappa: float
    kappa_jump: float


class SegmentModel(_Model):
    """One elastic segment of a spline; ``samples`` only from the server."""

    start: Pose
    sigma: float
    kappa0: float
    dkappa0: float
    length: float
    bending_energy: float
    inflectional: bool
    samples: Optional[Samples] = None


class SplineResponse(_Model):
    """A solved spline (``truespline spline --json``). ``stable`` is null
    when undecided or when no spline was found (``status`` says which)."""

    problem: SplineProblemModel
    status: str
    message: str
    sigma: Optional[float]
    length: float
    bending_energy: float
    total_energy: float
    stable: Optional[bool]
    knots: list[KnotModel]
    segments: list[SegmentModel]
    path: Optional[str] = None
    #: The model whose spline is returned where the requested energy has no
    #: minimum (``"scale_invariant"`` for the free length), else null.
    alternative: Optional[str] = None
    #: A warm solve (the editor's drag) left the minimum it followed.
    switched: bool = False


class PieceErrorModel(_Model):
    """The largest distance found between one piece of a fit and its input,
    and where (a point of the input or of the spline)."""

    distance: float
    point: list[float]


class FitResponse(SplineResponse):
    """A fitted spline (``truespline fit --json``): the spline's keys, its
    certified two-sided Hausdorff distance to the input ``fit_error``, its
    ``pieces`` (segments), the input's ``source_pieces`` (cubics; 1 for a
    trace) and per piece the largest distance found."""

    fit_error: float
    pieces: int
    source_pieces: int
    piece_errors: list[PieceErrorModel]


class FollowModel(_Model):
    """The spline an edit starts from (the previous answer's ``problem``,
    ``segments`` and ``sigma``): where the new problem differs from it by
    one knot's position, the new spline is solved warm from it
    (``Spline.moved``), following the minimum it was on."""

    problem: SplineProblemModel
    segments: list[SegmentModel]
    sigma: Number

    def moved_spline(self, new: SplineProblemModel):
        """The new problem's spline solved warm from this one, or None where
        it is not this problem with one knot moved."""
        from truespline import _core

        old = self.problem
        same = old.model_dump(exclude={"points"}) == new.model_dump(exclude={"points"})
        moved = [i for i, (a, b) in enumerate(zip(old.points, new.points)) if a != b]
        if not same or len(old.points) != len(new.points) or len(moved) != 1:
            return None
        nan = float("nan")
        tangents = None if old.tangents is None else [nan if t is None else t for t in old.tangents]
        args = (
            [(p.x, p.y) for p in old.points],
            old.closed,
            tangents,
            old.corners,
            old.energy,
            old.sigma,
            old.total_length,
        )
        segs = [[c.start.x, c.start.y, c.start.theta, c.kappa0, c.dkappa0, c.length] for c in self.segments]
        previous = _core._spline_from_state(args, segs, self.sigma, None, "ok", 0, 0.0)
        i = moved[0]
        return previous.moved(i, new.points[i].x, new.points[i].y)


class SplineRequest(SplineProblemModel):
    """``POST /api/spline``: a spline problem plus what the editor draws:
    ``samples`` points per segment, ``bezier_tol`` (relative to the mean
    chord) for the SVG path of the whole spline; ``follow`` the spline the
    edit starts from (a drag follows its minimum; ``switched`` in the answer
    says when it had to leave it)."""

    samples: Annotated[int, Field(strict=True, ge=2, le=MAX_DRAW_SAMPLES)] = 40
    bezier_tol: Optional[Annotated[float, Field(strict=True, ge=1e-9, le=0.1, allow_inf_nan=False)]] = None
    follow: Optional[FollowModel] = None

    def problem(self) -> SplineProblemModel:
        """The spline problem alone."""
        return SplineProblemModel(**self.model_dump(exclude={"samples", "bezier_tol", "follow"}, exclude_unset=True))

    def solved(self):
        """The spline: warm from ``follow`` where that applies, else cold."""
        problem = self.problem()
        warm = None if self.follow is None else self.follow.moved_spline(problem)
        return warm if warm is not None else problem.to_spline()


def spline_json(sp, problem: SplineProblemModel, samples: int | None = None, path: str | None = None) -> dict:
    """The JSON form of a :class:`truespline.Spline` solved from ``problem``;
    with ``samples``, each segment's drawing data; ``path`` the SVG path."""
    import math

    def drawing(c) -> dict[str, Any]:
        if samples is None:
            return {}
        smp = c.sample(samples)
        return {"samples": Samples.of(smp)}

    found = bool(sp.segments)
    knots = [
        KnotModel(x=float(p[0]), y=float(p[1]), theta=float(t), kappa=float(k), kappa_jump=float(j))
        for p, t, k, j in zip(sp.knots, sp.tangents, sp.curvatures, sp.kappa_jumps)
    ]
    segments = [
        SegmentModel(
            start=Pose(x=c.start[0], y=c.start[1], theta=c.start[2]),
            sigma=c.sigma,
            kappa0=c.kappa0,
            dkappa0=c.dkappa0,
            length=c.length,
            bending_energy=c.bending_energy,
            inflectional=c.inflectional,
            **drawing(c),
        )
        for c in sp.segments
    ]
    extra = {"path": path} if path is not None else {}
    return dump(
        SplineResponse(
            problem=problem,
            status=sp.status,
            message=sp.message,
            sigma=sp.sigma if found and math.isfinite(sp.sigma) else None,
            length=sp.length,
            bending_energy=sp.bending_energy,
            total_energy=sp.total_energy if found else 0.0,
            stable=sp.stable,
            knots=knots,
            segments=segments,
            alternative=sp.alternative,
            switched=sp.switched,
            **extra,
        )
    )


class Health(_Model):
    """``GET /api/health``: alive, the version, the model names and the
    limits (the editor takes its bounds from here)."""

    status: str
    version: str
    models: list[str]
    limits: dict[str, float]


def solution_model(result, i: int, **drawing) -> SolutionModel:
    """Solution ``i`` of a :class:`truespline.SolveResult` as JSON data."""
    s = result[i]
    stable = {"stable": s.stable, "instability": s.instability} if result.problem.has_stability else {}
    return SolutionModel(
        sigma=s.sigma,
        kappa0=s.kappa0,
        dkappa0=s.dkappa0,
        length=s.length,
        bending_energy=s.bending_energy,
        total_energy=s.total_energy,
        inflectional=s.inflectional,
        periods=s.periods,
        end_error=s.end_error,
        scale_invariant_energy=s.scale_invariant_energy,
        objective=s.objective,
        regime=s.curve.regime,
        minimizer=i == result.minimizer_index,
        **stable,
        **drawing,
    )


def response(result, solutions: list[SolutionModel] | None = None, **extra) -> SolveResponse:
    """The :class:`SolveResponse` of a result (its solutions, or the given ones)."""
    sols = solutions if solutions is not None else [solution_model(result, i) for i in range(len(result))]
    return SolveResponse(
        problem=ProblemModel.of(result.problem),
        status=result.status,
        message=result.message,
        case=result.case,
        solutions=sols,
        **extra,
    )


def dump(model: BaseModel) -> dict:
    """The JSON dict of a model: fields not set are left out."""
    return model.model_dump(mode="json", exclude_unset=True)


def solve_json(result) -> dict:
    """The JSON form of a :class:`truespline.SolveResult` (``SolveResult.to_json``)."""
    return dump(response(result))


def fit_json(sp) -> dict:
    """The JSON form of a fitted :class:`truespline.Spline` (``FitResponse``)."""
    report = sp.fit_report
    if report is None:
        raise ValueError("not a fitted spline: truespline.fit makes one")
    base = spline_json(sp, SplineProblemModel.of(sp))
    return dump(
        FitResponse(
            **base,
            fit_error=report["fit_error"],
            pieces=report["pieces"],
            source_pieces=report["source_pieces"],
            piece_errors=[PieceErrorModel(**e) for e in report["piece_errors"]],
        )
    )
