"""Discrete minimal-energy trajectories (Bruckstein & Netravali 1990,
sections 3–4): ``links`` equal links, first and last directions given,
from (0, 0) to the positive x-axis, scaled to ΔX = 1.

Costs, Δi = Ψi − Ψi−1: ``"scale_invariant"`` Σ Δi² (3.3); ``"length"``
with ``total_length=L``: Σ Δi²/l with every link of length l = L/links
from (0, 0) to (1, 0), both constraints (3.2) with multipliers
``lambda_x``, ``lambda_y`` (the paper's length-constrained problem, Kallay's
curve in the limit); ``"free_length"`` (also ``"length"`` without a total
length): Σ Δi²/l at ΔX = 1 with l free (Horn's free length, discretised);
``weights`` Σ Wi Δi² (4.2); ``barrier=(K, m)`` ``Σ |Δi/K|^m``
(4.6–4.7, recursion corrected: see the Rust crate's ``discrete`` module).
The numerics are in ``truespline-solvers``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from truespline import _core
from truespline.solve import _floats


@dataclass
class TrajectoryResult:
    """All stationary trajectories (``solutions``, dicts sorted by cost) and
    the minimiser's ``psi``, ``points``, ``lam`` (λ), ``cost``, ``residual``
    (None when there is none: see ``status`` and ``message``)."""

    status: str
    message: str
    solutions: list = field(default_factory=list)
    best: int | None = None

    def _get(self, key):
        return None if self.best is None else self.solutions[self.best][key]

    @property
    def psi(self):
        return self._get("psi")

    @property
    def points(self):
        return self._get("points")

    @property
    def lam(self):
        return self._get("lambda")

    @property
    def cost(self):
        return self._get("cost")

    @property
    def residual(self):
        return self._get("residual")

    def to_json(self) -> dict:
        """``{"status", "message", "psi", "points", "lambda", "cost",
        "residual", "solutions": [...]}`` (the minimiser's fields at the top,
        null when there is none; every stationary trajectory in ``solutions``);
        with a total length also ``"lambda_x"`` and ``"lambda_y"``."""

        def plain(s):
            out = {
                "psi": s["psi"].tolist(),
                "points": s["points"].tolist(),
                "lambda": s["lambda"],
                "cost": s["cost"],
                "residual": s["residual"],
                "stable": s["stable"],
            }
            out.update({k: s[k] for k in ("lambda_x", "lambda_y") if k in s})
            return out

        top = (
            plain(self.solutions[self.best])
            if self.best is not None
            else {"psi": None, "points": None, "lambda": None, "cost": None, "residual": None}
        )
        top.pop("stable", None)
        return {"status": self.status, "message": self.message, **top, "solutions": [plain(s) for s in self.solutions]}


def trajectory(
    links: int,
    psi0: float,
    psiN: float,
    cost: str = "scale_invariant",
    weights=None,
    barrier=None,
    fast: bool = False,
    total_length: float | None = None,
) -> TrajectoryResult:
    """Every stationary discrete trajectory with ``links`` links (N + 1 in
    the paper's notation), first direction ``psi0`` and last ``psiN``
    (radians), under ``ΔY = Σ sin Ψi = 0`` and ``ΔX > 0``, sorted by cost;
    the minimiser is the cheapest strict local minimum.

    ``cost="length", total_length=L``: links of length ``L/links`` from
    (0, 0) to (1, 0) (``L`` above the chord, 1), cost ``Σ Δi²/l``; each
    solution adds the multipliers ``lambda_x`` and ``lambda_y`` of ``ΔX = 1``
    and ``ΔY = 0``. Starts include the link directions of every continuous
    fixed-length curve of the data (Kallay's, up to 3 periods of κ).

    ``fast=True``: only the first strict local minimum that Newton's method
    reaches from the linear interpolation of the angles (then from detours
    of it), without the paper's shooting sweep: much faster, but where
    several minima exist it need not be the cheapest, and ``solutions``
    holds just that one.

    Raises :class:`truespline.TruesplineError` subclasses (``ValueError``)
    for links outside 2..``LIMITS["max_links"]``, non-finite angles,
    weights of the wrong number (links − 1, one per turn) or ≤ 0, K ≤ 0 or
    m outside [2, ``LIMITS["max_barrier_exponent"]``], a total length at
    most the chord or with another cost; ``TypeError`` for non-numbers.
    """
    w = None
    if weights is not None:
        try:
            w = np.asarray(weights, dtype=float).ravel().tolist()
        except (TypeError, ValueError):
            raise TypeError(f"weights must be numbers, one per turn (links - 1), got {weights!r}") from None
    bar = None
    if barrier is not None:
        try:
            k, m = (float(v) for v in barrier)
        except OverflowError:
            raise _core.OutOfRangeError(f"barrier = {barrier!r} is out of range: expected two finite numbers") from None
        except (TypeError, ValueError):
            raise TypeError(f"barrier must be two numbers (K, m), got {barrier!r}") from None
        bar = (k, m)
    if not isinstance(fast, bool):
        raise TypeError(f"fast must be True or False, got {fast!r}")
    status, message, best, sols = _core.trajectory_raw(links, psi0, psiN, cost, w, bar, fast, total_length)
    return TrajectoryResult(status, message, sols, best)


def trajectory_many(links: int, psi0, psiN, cost: str = "scale_invariant", weights=None, barrier=None) -> dict:
    """Batch fast path: :func:`trajectory` with ``fast=True`` for every pair
    ``(psi0[i], psiN[i])`` (radians; arrays of one length), parallel on all
    cores with the GIL released. Returns arrays: ``psi`` (n, links; NaN rows
    where no local minimum was reached), ``points`` (n, links + 1, 2; the
    polylines scaled to ΔX = 1), ``lambda``, ``cost``, ``residual``,
    ``found``; and ``error`` (a message per problem, empty where none).
    """
    a = np.ascontiguousarray(_floats(psi0, "psi0", "angles (radians), one per problem").ravel())
    b = np.ascontiguousarray(_floats(psiN, "psiN", "angles (radians), one per problem").ravel())
    w = None if weights is None else _floats(weights, "weights", "numbers, one per turn (links - 1)").ravel().tolist()
    bar = None if barrier is None else (float(barrier[0]), float(barrier[1]))
    out = _core.trajectory_many_raw(links, a, b, cost, w, bar)
    psi = out["psi"]
    steps = np.stack([np.cos(psi), np.sin(psi)], axis=-1)
    pts = np.concatenate([np.zeros((len(psi), 1, 2)), np.cumsum(steps, axis=1)], axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        out["points"] = pts / pts[:, -1:, :1]
    return out
