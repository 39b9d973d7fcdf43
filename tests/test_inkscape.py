"""The Inkscape effects, through inkex's own test harness (``inkex.tester``,
Inkscape's inkex) and end to end in Debian's ``inkscape``.

Every output is checked numerically against an independent reading: the
path data parsed by svgpathtools, the transform applied by hand, each
input node an end point of the output within 1e-6, the output within the
Bézier tolerance of ``ts.spline`` (or ``ts.fit``) on the same nodes, and
the spline G2 at every smooth node (its curvature jumps below 1e-8).
The stored outputs (tests/data/refs, ``EXPORT_COMPARE=3`` regenerates
them) are compared to 3 decimals, inkex's numeric filter.
"""

from __future__ import annotations

import io
import math
import os
import shutil
import subprocess
import sys
from contextlib import redirect_stderr

import numpy as np
import pytest
import svgpathtools
from lxml import etree
from scipy.spatial import cKDTree

import cubics
import truespline as ts
from truespline.inkscape import find_inkex

find_inkex()

import inkex  # noqa: E402
from inkex.inx import InxFile  # noqa: E402
from inkex.tester import ComparisonMixin, TestCase  # noqa: E402
from inkex.tester.filters import CompareNumericFuzzy  # noqa: E402
from inkex.tester.inx import InxMixin  # noqa: E402

from truespline.inkscape.effects import ElasticSpline, FitElastic  # noqa: E402
from truespline.inkscape.install import install  # noqa: E402
from truespline.inkscape.params import EFFECTS  # noqa: E402

DATA = os.path.join(os.path.dirname(__file__), "data")
NODES_SVG = os.path.join(DATA, "inkscape", "nodes.svg")
SCREENSHOTS = os.path.join(os.path.dirname(__file__), os.pardir, "build", "screenshots")

# Bézier tolerance of the effects by default, in mm (the test document's unit, 1 user unit).
TOL = float(EFFECTS["spline"].default("tolerance"))
# The nodes in nodes.svg and what the effect must make of them (knot indices of corners).
EXPECTED_CORNERS = {"zigzag": [], "corner": [3], "loop": [], "curves": [2]}


class TestSplineComparisons(ComparisonMixin, TestCase):
    effect_class = ElasticSpline
    effect_name = "elastic_spline"
    compare_file = "inkscape/nodes.svg"
    compare_filters = [CompareNumericFuzzy()]
    comparisons = [
        ("--id=zigzag", "--id=corner", "--id=loop", "--id=curves"),
        ("--id=corner", "--energy=tension", "--sigma=0.02"),
        ("--id=zigzag", "--energy=length", "--total_length=160", "--result=beside"),
        ("--id=g", "--corners=none"),
    ]


class TestFitComparisons(ComparisonMixin, TestCase):
    effect_class = FitElastic
    effect_name = "fit_elastic"
    compare_file = "inkscape/nodes.svg"
    compare_filters = [CompareNumericFuzzy()]
    comparisons = [("--id=curves", "--id=loop"), ("--id=curves", "--continuity=G1", "--fit_tolerance=0.02")]


class TestInx(InxMixin, TestCase):
    """inkex's inx check on the written files: the class named by the id,
    every option in both the dialog and the arguments, same defaults (the
    launcher is not the effect's module, so the class is named here)."""

    def test_inx_files(self):
        written = [f for f in install(self.tempdir) if f.endswith(".inx")]
        for name, cls in zip(written, (ElasticSpline, FitElastic)):
            inx = InxFile(name)
            self.assertEqual(inx.slug, cls.__name__)
            self.assertEqual(inx.script["script"], os.path.basename(name)[:-4] + ".py")
            self.assertParams(inx, cls)


def run_effect(effect_class, *args: str, svg: str = NODES_SVG) -> tuple[int, bytes, str]:
    """(exit status, output document, stderr) of the effect run as Inkscape runs it."""
    out, err = io.BytesIO(), io.StringIO()
    status = 0
    with redirect_stderr(err):
        try:
            effect_class().run([*args, svg], output=out)
        except SystemExit as e:
            status = int(e.code or 0)
    return status, out.getvalue(), err.getvalue()


def document_paths(svg_bytes: bytes) -> dict[str, tuple[np.ndarray, str]]:
    """Each path's id → (its composed transform as a 2×3 matrix, its d),
    read with lxml and the transforms multiplied here."""
    root = etree.fromstring(svg_bytes)
    found = {}

    def walk(elem, m):
        t = elem.get("transform")
        if t:
            m = m @ np.vstack([np.array(inkex.Transform(t).matrix, float), [0, 0, 1]])
        if etree.QName(elem).localname == "path":
            found[elem.get("id")] = (m[:2], elem.get("d"))
        for child in elem:
            walk(child, m)

    walk(root, np.eye(3))
    return found


def bezier_chain(d: str, m: np.ndarray) -> list[np.ndarray]:
    """The cubics of path data ``d`` (svgpathtools) mapped by ``m``, one (k, 4, 2) array per subpath."""
    chains = []
    for sub in svgpathtools.parse_path(d).continuous_subpaths():
        cubics = []
        for seg in sub:
            if isinstance(seg, svgpathtools.Line):
                p = [
                    seg.start,
                    seg.start + (seg.end - seg.start) / 3,
                    seg.start + 2 * (seg.end - seg.start) / 3,
                    seg.end,
                ]
            else:
                p = list(seg.bpoints())
            cubics.append([[z.real, z.imag] for z in p])
        c = np.array(cubics, float)
        chains.append(c @ m[:, :2].T + m[:, 2])
    return chains


def input_nodes() -> dict[str, np.ndarray]:
    """The nodes of nodes.svg in document coordinates, read with svgpathtools."""
    with open(NODES_SVG, "rb") as f:
        paths = document_paths(f.read())
    out = {}
    for pid in EXPECTED_CORNERS:
        m, d = paths[pid]
        chain = bezier_chain(d, m)[0]
        nodes = np.vstack([chain[:, 0], chain[-1:, 3]])
        if np.allclose(nodes[0], nodes[-1]):
            nodes = nodes[:-1]
        out[pid] = nodes
    return out


def assert_follows(out: np.ndarray, sp: ts.Spline, tol: float) -> None:
    """The output cubics and the spline within ``tol`` of each other, both
    ways: Bézier points to the spline exactly (``sp.distance``); spline
    points to 4,000 samples per cubic, allowing half their largest spacing
    (the nearest sample is at most that farther than the nearest point)."""
    assert sp.distance(cubics.points(out)).max() <= tol * (1 + 1e-9)
    dense = cubics.points(out, 4000)
    spacing = np.hypot(*np.diff(dense, axis=0).T)
    spacing = spacing[spacing < 0.1].max()  # consecutive samples within one cubic
    s = np.linspace(0, sp.length, 4000)
    assert cKDTree(dense).query(sp.point(s))[0].max() <= tol + 0.51 * spacing


@pytest.mark.parametrize(
    "args, energy",
    [((), ("scale_invariant", None, None)), (("--energy=tension", "--sigma=0.02"), ("tension", 0.02, None))],
)
def test_spline_effect_through_every_node(args, energy):
    ids = [f"--id={p}" for p in EXPECTED_CORNERS]
    status, out, err = run_effect(ElasticSpline, *ids, *args)
    assert status == 0, err
    paths = document_paths(out)
    for pid, nodes in input_nodes().items():
        m, d = paths[pid]
        (chain,) = bezier_chain(d, m)
        ends = np.vstack([chain[:, 0], chain[-1:, 3]])
        # Every node is an end point of the output, within 1e-6 (the spline's position check is tighter).
        assert cKDTree(ends).query(nodes)[0].max() < 1e-6
        closed = pid == "loop"
        sp = ts.spline(nodes, closed=closed, corners=EXPECTED_CORNERS[pid], energy=energy[0], sigma=energy[1])
        assert sp.status == "ok"
        smooth = [k for k in range(len(nodes)) if k not in EXPECTED_CORNERS[pid]]
        assert np.abs(sp.kappa_jumps[smooth if closed else smooth[1:-1]]).max() < 1e-8
        assert_follows(chain, sp, TOL)


def test_spline_effect_keeps_style_transform_and_unmarked_paths():
    status, out, _ = run_effect(ElasticSpline, "--id=zigzag")
    with open(NODES_SVG, "rb") as f:
        before = etree.fromstring(f.read())
    after = etree.fromstring(out)
    by_id = lambda root: {e.get("id"): e for e in root.iter() if e.get("id")}
    b, a = by_id(before), by_id(after)
    assert status == 0
    assert a["zigzag"].get("style") == b["zigzag"].get("style")
    assert a["g"].get("transform") == b["g"].get("transform")
    assert a["zigzag"].get("{http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd}nodetypes") is None
    for pid in ("corner", "loop", "curves", "dot"):
        assert a[pid].get("d") == b[pid].get("d")


def test_beside_adds_a_path_and_keeps_the_original():
    status, out, _ = run_effect(ElasticSpline, "--id=corner", "--result=beside")
    assert status == 0
    root = etree.fromstring(out)
    paths = [e for e in root.iter("{http://www.w3.org/2000/svg}path")]
    originals = [e for e in paths if e.get("d") == "M 10 60 L 25 50 L 40 62 L 55 48 L 70 60 L 85 52"]
    assert len(originals) == 1 and len(paths) == 7


def test_total_length_in_document_units():
    """--total_length is in mm (the document unit): the spline through the
    transformed nodes (polygon 123.7 mm) has that length in the document."""
    status, out, _ = run_effect(ElasticSpline, "--id=zigzag", "--energy=length", "--total_length=160")
    assert status == 0
    m, d = document_paths(out)["zigzag"]
    (chain,) = bezier_chain(d, m)
    pts = cubics.points(chain, 2000)
    assert abs(np.hypot(*np.diff(pts, axis=0).T).sum() - 160) < 1e-3  # the polygon of 2000 points per cubic


def hausdorff(a: np.ndarray, b: np.ndarray) -> float:
    """Two-sided Hausdorff distance of two cubic chains by 2,000 samples
    per cubic (their spacing here below 1e-2, so the sampling adds at most
    5e-3 to each side; the tests allow that, stated where used)."""
    pa, pb = cubics.points(a, 2000), cubics.points(b, 2000)
    return max(cKDTree(pa).query(pb)[0].max(), cKDTree(pb).query(pa)[0].max())


def document_chain(svg_bytes: bytes, pid: str) -> np.ndarray:
    m, d = document_paths(svg_bytes)[pid]
    (chain,) = bezier_chain(d, m)
    return chain


def test_fit_effect_within_tolerance():
    status, out, err = run_effect(FitElastic, "--id=curves", "--fit_tolerance=0.05")
    assert status == 0, err
    with open(NODES_SVG, "rb") as f:
        before = document_chain(f.read(), "curves")
    after = document_chain(out, "curves")
    assert hausdorff(before, after) <= 0.05 + TOL + 5e-3
    # The path's cusp (its node at (70, 85)) is kept: the output passes through it.
    assert cKDTree(after[:, 0]).query([70, 85])[0] < 1e-6


@pytest.mark.parametrize(
    "effect, args, words",
    [
        (ElasticSpline, (), "select at least one path"),
        (ElasticSpline, ("--id=words",), "select at least one path (the selection holds: text"),
        (ElasticSpline, ("--id=dot",), "path dot: a subpath has one node"),
        (ElasticSpline, ("--id=pair",), "path pair: knots = 2 is out of range"),
        (ElasticSpline, ("--id=corner", "--energy=tension", "--sigma=-1"), "path corner: sigma"),
        (FitElastic, ("--id=dot",), "path dot: a subpath has one node"),
        (FitElastic, ("--id=curves", "--fit_tolerance=0"), "path curves: tol"),
    ],
)
def test_bad_selections_get_inkscapes_error_text(effect, args, words):
    status, out, err = run_effect(effect, *args)
    assert status != 0 and out == b""
    assert words in err and "Traceback" not in err


# End to end in Inkscape ------------------------------------------------------------------------


def inkscape(profile: str, *args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    """Debian's inkscape with its own profile folder; its GUI under a virtual
    X display (xvfb-run), which Inkscape 1.2 needs to run extension actions."""
    env = dict(os.environ, INKSCAPE_PROFILE_DIR=profile)
    cmd = ["inkscape", *args]
    if "--with-gui" in args:
        cmd = ["xvfb-run", "-a", *cmd]
    return subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout, check=False)


@pytest.fixture(scope="module")
def profile(tmp_path_factory):
    if shutil.which("inkscape") is None or shutil.which("xvfb-run") is None:
        pytest.fail("Debian's inkscape and xvfb-run are needed: make test installs them (make inkscape)")
    folder = str(tmp_path_factory.mktemp("inkscape-profile"))
    done = subprocess.run(
        [sys.executable, "-m", "truespline", "inkscape-install", "--dir", os.path.join(folder, "extensions")],
        capture_output=True,
        text=True,
        check=True,
    )
    assert done.stdout.count(".inx") == 2
    return folder


def test_inkscape_lists_both_effects(profile):
    listed = inkscape(profile, "--with-gui", "--batch-process", "--action-list").stdout
    for effect in EFFECTS.values():
        assert effect.action in listed


def apply_in_inkscape(profile: str, effect: str, ids: str, out) -> bytes:
    """The document after Inkscape applied ``effect`` (its defaults) to ``ids``."""
    done = inkscape(
        profile,
        "--with-gui",
        "--batch-process",
        f"--actions=select-by-id:{ids};{EFFECTS[effect].action};export-filename:{out};export-plain-svg;export-do",
        NODES_SVG,
    )
    assert out.exists(), done.stderr
    return out.read_bytes()


def test_inkscape_applies_the_spline_effect(profile, tmp_path):
    out = tmp_path / "spline.svg"
    result = apply_in_inkscape(profile, "spline", "zigzag,corner,loop,curves", out)
    energy = EFFECTS["spline"].default("energy")
    for pid, nodes in input_nodes().items():
        chain = document_chain(result, pid)
        ends = np.vstack([chain[:, 0], chain[-1:, 3]])
        assert cKDTree(ends).query(nodes)[0].max() < 1e-6
        sp = ts.spline(nodes, closed=pid == "loop", corners=EXPECTED_CORNERS[pid], energy=energy)
        assert_follows(chain, sp, TOL)
    os.makedirs(SCREENSHOTS, exist_ok=True)
    for name, svg in (("inkscape-nodes.png", NODES_SVG), ("inkscape-spline.png", str(out))):
        png = os.path.join(SCREENSHOTS, name)
        inkscape(
            profile,
            "--export-type=png",
            "--export-dpi=96",
            "--export-background=white",
            f"--export-filename={png}",
            svg,
        )
        assert os.path.getsize(png) > 1000


def test_inkscape_applies_the_fit_effect(profile, tmp_path):
    result = apply_in_inkscape(profile, "fit", "curves", tmp_path / "fit.svg")
    with open(NODES_SVG, "rb") as f:
        before = document_chain(f.read(), "curves")
    fit_tol = EFFECTS["fit"].default("fit_tolerance")
    assert hausdorff(before, document_chain(result, "curves")) <= fit_tol + TOL + 5e-3


def test_inkscape_error_dialog_text_not_a_traceback(profile, tmp_path):
    """The launcher as Inkscape runs it (its own python3, the file last):
    an impossible selection ends with the AbortExtension text, status 1."""
    launcher = os.path.join(profile, "extensions", EFFECTS["spline"].launcher)
    done = subprocess.run(
        ["python3", launcher, "--id=words", NODES_SVG], capture_output=True, text=True, timeout=120, check=False
    )
    assert done.returncode != 0 and done.stdout == ""
    assert "select at least one path" in done.stderr and "Traceback" not in done.stderr


def test_math_of_the_check():
    """The independent reading itself: a unit circle's four-arc Bézier (the
    usual 0.5523 handles) is within its known 2.7e-4 of the circle."""
    k = 4 / 3 * math.tan(math.pi / 8)
    d = f"M 1 0 C 1 {k} {k} 1 0 1 C {-k} 1 -1 {k} -1 0 C -1 {-k} {-k} -1 0 -1 C {k} -1 1 {-k} 1 0 Z"
    (chain,) = bezier_chain(d, np.array([[1.0, 0, 0], [0, 1, 0]]))
    r = np.hypot(*cubics.points(chain, 1000).T)
    assert abs(r.max() - 1 - 2.7253e-4) < 1e-7
