"""The effects' options, written once: each :class:`Param` gives both the
``.inx`` dialog entry and the matching command-line argument, so the two
cannot drift apart (``inkex.tester``'s inx check compares them)."""

from __future__ import annotations

from dataclasses import dataclass, field
from xml.sax.saxutils import escape, quoteattr

from truespline import DEFAULTS

__all__ = ["Param", "Effect", "EFFECTS", "inx_xml"]

INX_NS = "http://www.inkscape.org/namespace/inkscape/extension"


@dataclass(frozen=True)
class Param:
    """One option: ``kind`` is ``"float"`` or ``"optiongroup"`` (then
    ``options`` lists ``(value, label)``, the first the default)."""

    name: str
    label: str
    kind: str
    default: float | str
    options: tuple[tuple[str, str], ...] = ()
    lo: float = 0.0
    hi: float = 1e6
    precision: int = 3

    def inx(self) -> str:
        attrs = f"name={quoteattr(self.name)} type={quoteattr(self.kind)} gui-text={quoteattr(self.label)}"
        if self.kind == "float":
            bounds = f' min="{self.lo:g}" max="{self.hi:g}" precision="{self.precision}"'
            return f"  <param {attrs}{bounds}>{self.default:g}</param>"
        rows = "".join(f"\n    <option value={quoteattr(v)}>{escape(t)}</option>" for v, t in self.options)
        return f'  <param {attrs} appearance="combo">{rows}\n  </param>'


@dataclass(frozen=True)
class Effect:
    """One effect: its menu name, Inkscape id, the module the launcher runs
    (``python -m truespline.inkscape <key>``) and its options."""

    key: str
    name: str
    ident: str
    params: tuple[Param, ...] = field(default=())

    @property
    def launcher(self) -> str:
        return f"truespline_{self.key}.py"

    @property
    def action(self) -> str:
        """Inkscape's action for the effect with its last settings
        (Inkscape spells the id's underscores as hyphens)."""
        return self.ident.replace("_", "-") + ".noprefs"

    def default(self, name: str) -> float | str:
        """The default of option ``name``."""
        return next(p.default for p in self.params if p.name == name)


ENERGIES = (
    ("tension", "Tension (σ)"),
    ("free", "Free length"),
    ("scale_invariant", "Scale-invariant"),
    ("length", "Total length"),
)
SIGMA = Param("sigma", "Tension σ (per square document unit)", "float", DEFAULTS["spline_sigma"], lo=1e-9, precision=4)
TOLERANCE = Param("tolerance", "Bézier tolerance (document units)", "float", 0.001, lo=1e-9, hi=1e3, precision=6)
OUTPUT = Param(
    "result", "Result", "optiongroup", "replace", (("replace", "replaces the path"), ("beside", "is added beside it"))
)

EFFECTS = {
    "spline": Effect(
        "spline",
        "Elastic spline through nodes",
        "org.truespline.elastic_spline",
        (
            Param(
                "energy",
                "Energy",
                "optiongroup",
                "scale_invariant",
                (ENERGIES[2], ENERGIES[0], ENERGIES[1], ENERGIES[3]),
            ),
            SIGMA,
            Param("total_length", "Total length (document units; with Total length)", "float", 0.0),
            Param(
                "corners",
                "Corners at",
                "optiongroup",
                "cusp",
                (("cusp", "cusp nodes"), ("none", "no node: every node smooth")),
            ),
            TOLERANCE,
            OUTPUT,
        ),
    ),
    "fit": Effect(
        "fit",
        "Fit elastic spline",
        "org.truespline.fit_elastic",
        (
            Param("fit_tolerance", "Fit tolerance (document units)", "float", 0.1, lo=1e-9, precision=4),
            Param(
                "continuity",
                "Continuity",
                "optiongroup",
                "G2",
                (("G2", "G2: curvature continuous"), ("G1", "G1: knots keep the path's tangent")),
            ),
            Param("energy", "Energy", "optiongroup", "scale_invariant", (ENERGIES[2], ENERGIES[0], ENERGIES[1])),
            SIGMA,
            Param("corner_angle", "Corner where the tangent breaks by more than (°)", "float", 10.0, hi=180),
            TOLERANCE,
            OUTPUT,
        ),
    ),
}


def inx_xml(effect: Effect) -> str:
    """The ``.inx`` file of ``effect``: its dialog, its menu entry and the
    launcher it runs (beside the ``.inx``, with Inkscape's Python)."""
    params = "\n".join(p.inx() for p in effect.params)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by `truespline inkscape-install`; the options are truespline.inkscape.params. -->
<inkscape-extension xmlns="{INX_NS}">
  <name>{escape(effect.name)}</name>
  <id>{effect.ident}</id>
{params}
  <effect>
    <object-type>path</object-type>
    <effects-menu>
      <submenu name="Modify Path"/>
    </effects-menu>
  </effect>
  <script>
    <command location="inx" interpreter="python">{effect.launcher}</command>
  </script>
</inkscape-extension>
"""
