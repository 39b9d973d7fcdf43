"""The two Inkscape effects. Each selected path (groups are entered) is read
in the document's user units (its transform and its groups' applied), the
curve computed there, and written back in the path's own coordinates, so
the style, the transform and the id stay as they were. Lengths in the
dialog are in the document's display units; a tension σ is per square
display unit. A selection with no path, a subpath of one node or a spline
that cannot be solved stops the effect with Inkscape's error dialog
(``inkex.AbortExtension``) and leaves the document as it was.
"""

from __future__ import annotations

import inkex
import numpy as np

import truespline as ts
from truespline.inkscape.params import EFFECTS, Effect
from truespline.inkscape.paths import Subpath, path_data, subpaths

__all__ = ["ElasticSpline", "FitElastic"]


def _composed(elem: inkex.BaseElement) -> np.ndarray:
    """The element's transform times its ancestors', as a 2×3 matrix, read
    from the raw attributes: inkex's ``get("transform")`` and
    ``composed_transform`` write each transform back rounded to 6 digits."""
    m = np.eye(3)
    for e in (elem, *elem.iterancestors()):
        t = e.attrib.get("transform")
        if t:
            m = np.vstack([np.array(inkex.Transform(t).matrix, float), [0, 0, 1]]) @ m
    return m[:2]


def _apply(m: np.ndarray, pts: np.ndarray) -> np.ndarray:
    return pts @ m[:, :2].T + m[:, 2]


class _PathEffect(inkex.EffectExtension):
    """The shared reading, unit handling and writing of both effects."""

    spec: Effect

    def add_arguments(self, pars) -> None:
        for p in self.spec.params:
            if p.kind == "float":
                pars.add_argument(f"--{p.name}", type=float, default=p.default)
            else:
                pars.add_argument(f"--{p.name}", default=p.default, choices=[v for v, _ in p.options])

    def length(self, value: float) -> float:
        """A length in display units, in user units."""
        return float(self.svg.unittouu(f"{value!r}{self.svg.document_unit}"))

    def sigma(self) -> float | None:
        """The tension σ in user units (the dialog's is per square display unit), with the tension energy."""
        o = self.options
        return o.sigma / self.length(1.0) ** 2 if o.energy == "tension" else None

    def cubics(self, sub: Subpath, label: str) -> np.ndarray:
        """The effect's curve for one subpath (document user units), as cubics."""
        raise NotImplementedError

    def effect(self) -> None:
        selected = self.svg.selection
        paths = list(selected.get(inkex.PathElement))
        if not paths:
            kinds = sorted({type(e).__name__.replace("Element", "").lower() for e in selected})
            what = f" (the selection holds: {', '.join(kinds)})" if kinds else ""
            raise inkex.AbortExtension(
                f"{self.spec.name}: select at least one path{what}; convert shapes and text with "
                "Path ▸ Object to Path first."
            )
        for elem in paths:
            self.replace(elem)

    def replace(self, elem: inkex.PathElement) -> None:
        label = elem.get_id()
        m = _composed(elem)
        if abs(np.linalg.det(m[:, :2])) < 1e-300:
            raise inkex.AbortExtension(f"path {label}: its transform is singular (it draws nothing)")
        inverse = np.linalg.inv(np.vstack([m, [0, 0, 1]]))[:2]
        pieces = []
        for sub in subpaths(elem.path, elem.get("sodipodi:nodetypes")):
            if len(sub.nodes) < 2:
                raise inkex.AbortExtension(f"path {label}: a subpath has one node; it needs two or more")
            sub.nodes, sub.cubics = _apply(m, sub.nodes), _apply(m, sub.cubics)
            try:
                pieces.append((_apply(inverse, self.cubics(sub, label)), sub.closed))
            except ts.TruesplineError as e:
                raise inkex.AbortExtension(f"path {label}: {e}") from None
        if not pieces:
            raise inkex.AbortExtension(f"path {label}: it has no node")
        out = elem if self.options.result == "replace" else elem.duplicate()
        out.set("d", path_data(pieces))
        # The node types described the old nodes; Inkscape reads the new ones from the curve.
        out.set("sodipodi:nodetypes", None)


class ElasticSpline(_PathEffect):
    """Every node a knot: :func:`truespline.spline` through each subpath's
    nodes (cusp nodes corners unless ``--corners none``, a closed subpath a
    closed spline), written as cubics within ``--tolerance``."""

    spec = EFFECTS["spline"]

    def cubics(self, sub: Subpath, label: str) -> np.ndarray:
        o = self.options
        n = len(sub.nodes)
        corners = [] if o.corners == "none" else [int(k) for k in np.flatnonzero(sub.corner)]
        if not sub.closed:
            corners = [k for k in corners if 0 < k < n - 1]
        total = self.length(o.total_length) if o.energy == "length" else None
        sp = ts.spline(
            sub.nodes, closed=sub.closed, corners=corners, energy=o.energy, sigma=self.sigma(), total_length=total
        )
        if sp.status == "no_solution":
            raise inkex.AbortExtension(f"path {label}: no elastic spline through its nodes: {sp.message}")
        if sp.status != "ok":
            inkex.errormsg(f"path {label}: {sp.message}")
        return sp.to_bezier(self.length(o.tolerance))


class FitElastic(_PathEffect):
    """The fewest elastic pieces within ``--fit_tolerance`` of each subpath
    (:func:`truespline.fit`: the certified Hausdorff distance), written as
    cubics within ``--tolerance`` of the fitted spline."""

    spec = EFFECTS["fit"]

    def cubics(self, sub: Subpath, label: str) -> np.ndarray:
        o = self.options
        sp = ts.fit(
            sub.cubics,
            self.length(o.fit_tolerance),
            continuity=o.continuity,
            energy=o.energy,
            sigma=self.sigma(),
            closed=sub.closed,
            corner_angle=o.corner_angle,
        )
        return sp.to_bezier(self.length(o.tolerance))


BY_KEY = {"spline": ElasticSpline, "fit": FitElastic}
