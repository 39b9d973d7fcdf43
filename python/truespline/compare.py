"""``compare``: every curve family between two poses, side by side.

The exact elastica models (Horn's free length, Bruckstein–Netravali's
scale-invariant energy) next to the families users would otherwise pick:
the least-energy biarc, the G¹ clothoid (Euler spiral) and the cubic
Hermite/Bézier curve with energy-optimal tangent magnitudes (the extension
Bruckstein & Netravali propose in section 4). Numerics in the Rust crate
``truespline-solvers`` (``free``, ``scale_invariant``, ``comparison``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from truespline import _core
from truespline.solve import Problem, solve_free, solve_scale_invariant


@dataclass
class CompareRow:
    """One family: ``energy`` = ∫κ² ds, ``length``, ``scale_invariant_energy``
    = L·∫κ², ``points`` (n, 2) along the curve, ``curve`` (an
    :class:`truespline.Elastica` for the elastica rows, else None),
    ``params`` (the family's), ``status`` ``"ok"`` or a reason it is absent."""

    family: str
    status: str
    energy: float | None = None
    length: float | None = None
    scale_invariant_energy: float | None = None
    params: dict = field(default_factory=dict)
    # Left out of the repr: hundreds of points would bury the rest.
    points: np.ndarray | None = field(default=None, repr=False)
    curve: object = None


def _poses(start, end):
    """The two poses, checked by the core (one :class:`Problem` validation)."""
    p = Problem(start, end, "free")
    return p.start, p.end


def _elastica_row(name, res, extra) -> CompareRow:
    best = res.minimizer
    if best is None:
        return CompareRow(name, res.message)
    c = best.curve
    smp = c.sample(400)
    return CompareRow(
        name,
        "ok",
        best.bending_energy,
        best.length,
        best.scale_invariant_energy,
        {"sigma": best.sigma, "kappa0": best.kappa0, "dkappa0": best.dkappa0, **extra(best)},
        smp.points,
        c,
    )


def compare(start, end) -> list[CompareRow]:
    """Every family between ``start = (x, y, θ)`` and ``end`` (radians):
    rows for the free-length elastica (Horn; the stable minimiser, if any),
    the scale-invariant elastica (the minimiser of L·∫κ²), the least-energy
    biarc, the G¹ clothoid and the least-energy cubic, each with its
    energy ∫κ², length and L·∫κ².

    Raises ValueError for NaN/inf or coincident points; TypeError for
    arguments of the wrong kind.
    """
    a, b = _poses(start, end)
    rows = [
        _elastica_row("elastica, free length (Horn)", solve_free(a, b), lambda s: {"stable": s.stable}),
        _elastica_row("elastica, scale-invariant (Bruckstein-Netravali)", solve_scale_invariant(a, b), lambda s: {}),
    ]
    return rows + comparison_families(a, b)


def comparison_families(start, end) -> list[CompareRow]:
    """Rows for the biarc, clothoid and cubic only (see :func:`compare`)."""
    a, b = _poses(start, end)
    names = {
        "biarc": "biarc (least energy)",
        "clothoid": "clothoid (G1 Euler spiral)",
        "cubic": "cubic Bezier (energy-optimal handles)",
    }
    keys = {"biarc": ("k1", "l1", "k2", "l2"), "clothoid": ("kappa0", "dkappa", "length"), "cubic": ("alpha", "beta")}
    rows = []
    for f in _core.compare_families(a, b):
        if "error" in f:
            rows.append(CompareRow(names[f["name"]], f["error"]))
        else:
            rows.append(
                CompareRow(
                    names[f["name"]],
                    "ok",
                    f["energy"],
                    f["length"],
                    f["energy"] * f["length"],
                    dict(zip(keys[f["name"]], f["params"])),
                    np.asarray(f["points"]),
                )
            )
    return rows


def family(row: CompareRow, drawn: bool = False):
    """A row as the JSON contract's :class:`truespline.schema.Family`; with
    ``drawn``, its points as ``x``, ``y``."""
    from truespline.schema import Family

    xy = {"x": row.points[:, 0].tolist(), "y": row.points[:, 1].tolist()} if drawn and row.points is not None else {}
    return Family(
        family=row.family,
        status=row.status,
        energy=row.energy,
        length=row.length,
        scale_invariant_energy=row.scale_invariant_energy,
        params=row.params,
        **xy,
    )


def compare_json(start, end) -> dict:
    """The JSON form of :func:`compare` (``truespline compare --json``)."""
    from truespline.schema import Pose, dump

    a, b = _poses(start, end)
    return {
        "problem": {"start": dump(Pose(x=a[0], y=a[1], theta=a[2])), "end": dump(Pose(x=b[0], y=b[1], theta=b[2]))},
        "families": [dump(family(r)) for r in compare(a, b)],
    }
