"""The command line: JSON contract, files, exit status 2 on bad input."""

import json
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

import truespline as ts
from truespline.cli import main

CURVE_KEYS = {
    "sigma",
    "kappa0",
    "dkappa0",
    "length",
    "start",
    "end",
    "regime",
    "inflectional",
    "kappa_m",
    "parameter",
    "period",
    "periods",
    "bending_energy",
    "total_energy",
    "inflection_points",
    "curvature_extrema",
    "bounding_box",
    "svg_path",
    "svg_tolerance",
}


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_curve_json_contract(capsys):
    code, out, _ = run(
        capsys,
        "curve",
        "--sigma",
        "2",
        "--kappa0",
        "0.7",
        "--dkappa0=-1.3",
        "--length",
        "3",
        "--start=1,-2,30",
        "--json",
        "--samples",
        "5",
    )
    assert code == 0
    d = json.loads(out)
    assert CURVE_KEYS <= set(d) and len(d["points"]) == 5
    c = ts.Elastica(2, 0.7, -1.3, 3, 1, -2, math.radians(30))
    assert d["start"] == {"x": 1.0, "y": -2.0, "theta": math.radians(30)}
    assert d["end"]["x"] == c.end[0] and d["end"]["theta"] == c.end[2]
    assert d["bending_energy"] == c.bending_energy and d["regime"] == c.regime


def test_infinite_period_is_null(capsys):
    code, out, _ = run(capsys, "curve", "--sigma", "0", "--kappa0", "0", "--dkappa0", "0", "--length", "1", "--json")
    assert code == 0 and json.loads(out)["period"] is None


def test_text_svg_png(capsys, tmp_path):
    svg, png = tmp_path / "c.svg", tmp_path / "c.png"
    code, out, _ = run(
        capsys,
        "curve",
        "--sigma",
        "0",
        "--kappa0",
        "0",
        "--dkappa0",
        "1",
        "--length",
        "4",
        "--svg",
        str(svg),
        "--png",
        str(png),
    )
    assert code == 0 and "bending energy" in out
    root = ET.parse(svg).getroot()
    assert root.tag.endswith("svg") and any(e.tag.endswith("path") for e in root.iter())
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(
    "argv,needle",
    [
        (["curve", "--sigma", "nan", "--kappa0", "0", "--dkappa0", "0", "--length", "1"], "finite"),
        (["curve", "--sigma", "0", "--kappa0", "0", "--dkappa0", "0", "--length", "-1"], "length"),
        (["curve", "--sigma", "0", "--kappa0", "0", "--dkappa0", "0", "--length", "1", "--start", "1,2"], "X,Y,DEG"),
        (
            [
                "curve",
                "--sigma",
                "0",
                "--kappa0",
                "0",
                "--dkappa0",
                "0",
                "--length",
                "1",
                "--svg",
                "/nonexistent/dir/x.svg",
            ],
            "error",
        ),
        (["curve", "--sigma", "0", "--kappa0", "0", "--dkappa0", "1", "--length", "1", "--tol", "0"], "tol"),
        (["curve", "--sigma", "0"], "required"),
        (["frobnicate"], "invalid choice"),
    ],
)
def test_bad_input_exit_2_one_line(capsys, argv, needle):
    try:
        code = main(argv)
    except SystemExit as e:  # argparse's own errors
        code = e.code
    out, err = capsys.readouterr()
    assert code == 2
    assert needle in err and out == ""


def test_reproduce_writes_report(capsys, tmp_path):
    code, out, _ = run(capsys, "reproduce", "--out", str(tmp_path / "rep"))
    assert code == 0 and "index.html" in out
    html = (tmp_path / "rep" / "index.html").read_text()
    assert "Brunnett" in html and (tmp_path / "rep" / "regimes.svg").exists()


def test_installed_entry_point():
    exe = os.path.join(os.path.dirname(sys.executable), "truespline")
    r = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "curve" in r.stdout and "reproduce" in r.stdout
    r = subprocess.run(
        [exe, "curve", "--sigma", "0", "--kappa0", "0", "--dkappa0", "0", "--length", "-1"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
