"""The true spline: the elastic curve through N knots, open or closed.

One exact elastic segment (:class:`truespline.Elastica`) joins each pair of
consecutive knots, with one tension σ for the whole spline; the curve is G2
at smooth knots (κ continuous, κ' may jump), G1 where a tangent is given,
and breaks into independent pieces at corners. Open ends are natural
(κ = 0) unless a tangent is given. The energies are those of the papers
(``truespline.MODELS``): ``"tension"`` (Brunnett–Wendt, Σ∫(κ² + σ)),
``"free"`` (Horn; Levien's MEC, σ = 0), ``"length"`` (Kallay: fixed total
length, σ the multiplier) and ``"scale_invariant"`` (Bruckstein–Netravali,
L·∫κ², σ = ∫κ²/L). Solved in Rust (``truespline-solvers``, module
``spline``) by one global Newton on a tridiagonal knot-angle system.
"""

from __future__ import annotations

from collections.abc import Sequence

from numpy.typing import ArrayLike

from truespline import _core
from truespline._core import Spline

__all__ = ["Spline", "spline"]


def spline(
    points: ArrayLike,
    closed: bool = False,
    tangents: ArrayLike | None = None,
    corners: Sequence[int] = (),
    energy: str = "tension",
    sigma: float | None = None,
    total_length: float | None = None,
) -> Spline:
    """The elastic spline through ``points`` (an (n, 2) array).

    ``tangents``: an array of n angles in radians, NaN where free (a given
    tangent makes the knot G1: κ may jump there). ``corners``: knot indices
    where the spline breaks into independent pieces (each end natural).
    ``energy`` one of ``truespline.MODELS``; ``sigma`` is the tension of
    ``"tension"`` (``DEFAULTS["spline_sigma"]``, 1, if not given);
    ``total_length`` the length of ``"length"`` (given with the default
    energy it selects ``"length"``). A ``sigma`` or ``total_length`` the
    energy does not use raises :class:`truespline.ArgumentError`.

    The result's ``status`` is ``"ok"``, ``"no_solution"`` (with no
    segments: Newton did not converge; ``message`` says so) or, for the free
    and fixed-length energies, ``"no_stable_minimizer"`` (the spline is
    stationary but not a minimum). Bad input raises a
    :class:`truespline.TruesplineError` subclass or ``TypeError``.
    """
    if total_length is not None and energy == "tension":
        energy = "length"
    return _core.spline_raw(points, bool(closed), tangents, corners, energy, sigma, total_length)
