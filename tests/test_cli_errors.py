"""Malformed command lines: exit status 2 and one line on stderr, never a
traceback, and nothing written."""

import os
import subprocess
import sys

import pytest

CURVE = ["curve", "--sigma", "0", "--kappa0", "0", "--dkappa0", "1", "--length", "4"]


@pytest.mark.parametrize(
    "args",
    [
        CURVE + ["--png", "/"],
        CURVE + ["--svg", "/no/such/dir/x.svg"],
        CURVE + ["--samples", "18446744073709551617"],
        CURVE + ["--samples", "1"],
        CURVE + ["--sigma", "nan"],
        CURVE + ["--tol", "1e-16", "--svg", "x.svg"],
        CURVE + ["--sigma", "1e12", "--svg", "x.svg"],
        ["curve", "--sigma", "0", "--kappa0", "1", "--dkappa0", "0", "--length", "0", "--dxf", "x.dxf"],
        ["spline", "--points", "0,0 1,1 2,0", "--tol", "0", "--svg", "x.svg"],
        ["trajectory", "--links", "10", "--start-angle", "0", "--end-angle", "30", "--weights", "/etc"],
        ["trajectory", "--links", "10", "--start-angle", "0", "--end-angle", "30", "--barrier", "1"],
        ["trajectory", "--links", "10", "--start-angle", "0", "--end-angle", "30", "--total-length", "0.5"],
        ["trajectory", "--links", "10", "--start-angle", "0", "--end-angle", "30", "--total-length", "nan"],
        ["solve", "--start", "0,0", "--end", "1,0,0", "--free"],
        ["solve", "--start", "0,0,0", "--end", "0,0,0", "--free"],
        ["solve", "--start", "0,0,0", "--end", "1,0,0", "--free", "--periods", "0"],
        ["solve", "--start", "0,0,0", "--end", "1,0,0"],
        ["serve", "--host", "999.999.999.999"],
        ["serve", "--port", "70000"],
        ["nonsense"],
    ],
)
def test_exit_2_with_one_line(args, tmp_path):
    run = subprocess.run(
        [sys.executable, "-m", "truespline", *args], capture_output=True, text=True, timeout=60, cwd=tmp_path
    )
    assert run.returncode == 2, run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and "error" in lines[0] and "Traceback" not in run.stderr, run.stderr
    assert os.listdir(tmp_path) == []


def cli(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "truespline", *args], capture_output=True, text=True, timeout=120, cwd=cwd
    )


def test_outputs_never_replace_devices_inputs_or_good_files(tmp_path):
    import stat

    for args in (CURVE + ["--svg", "/dev/full"], CURVE + ["--png", "/dev/full"], CURVE + ["--dxf", "/dev/null"]):
        run = cli(*args, cwd=tmp_path)
        assert run.returncode == 2 and "not a regular file" in run.stderr, run.stderr
    assert stat.S_ISCHR(os.stat("/dev/full").st_mode) and stat.S_ISCHR(os.stat("/dev/null").st_mode)
    assert not os.path.exists("/dev/full.png")
    # The batch's output may be neither its input nor a device.
    src = tmp_path / "in.csv"
    src.write_text("x0,y0,theta0,x1,y1,theta1\n0,0,0,1,0,0.5\n")
    before = src.read_bytes()
    for out in (str(src), "/dev/full", str(tmp_path / "link.csv")):
        if out.endswith("link.csv"):
            os.symlink(src, out)
        run = cli("batch", "--in", str(src), "--out", out, "--model", "scale_invariant", "--quiet", cwd=tmp_path)
        assert run.returncode == 2 and "Traceback" not in run.stderr, run.stderr
        assert "input" in run.stderr or "not a regular file" in run.stderr, run.stderr
    assert src.read_bytes() == before and stat.S_ISCHR(os.stat("/dev/full").st_mode)
    # A failed write leaves the file that was there; a good one replaces it, keeping its mode.
    svg = tmp_path / "keep.svg"
    svg.write_text("old")
    svg.chmod(0o640)
    assert cli("spline", "--points", "0,0 1,1 2,0", "--tol", "0", "--svg", str(svg), cwd=tmp_path).returncode == 2
    assert svg.read_text() == "old"
    assert cli("spline", "--points", "0,0 1,1 2,0", "--svg", str(svg), cwd=tmp_path).returncode == 0
    assert svg.read_text().startswith("<svg") and stat.S_IMODE(os.stat(svg).st_mode) == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.csv", "keep.svg", "link.csv"]


def test_deeply_nested_knots_file_is_a_plain_error(tmp_path):
    f = tmp_path / "deep.json"
    f.write_text("[" * 100_000 + "]" * 100_000)
    run = cli("spline", "--points-file", str(f), cwd=tmp_path)
    assert run.returncode == 2 and "Traceback" not in run.stderr, run.stderr
    assert len(run.stderr.strip().splitlines()) == 1


def test_svg_to_standard_output(tmp_path):
    run = cli(*CURVE, "--svg", "-", cwd=tmp_path)
    assert run.returncode == 0 and run.stdout.startswith("<svg") and run.stdout.rstrip().endswith("</svg>")
    import xml.etree.ElementTree as ET

    assert ET.fromstring(run.stdout).tag.endswith("svg")
    run = cli("spline", "--points", "0,0 1,1 2,0", "--svg", "-", cwd=tmp_path)
    assert run.returncode == 0 and run.stdout.startswith("<svg")
    # Beside --json, or for a binary output, "-" is refused in one line.
    for args in (CURVE + ["--svg", "-", "--json"], CURVE + ["--png", "-"], CURVE + ["--dxf", "-"]):
        run = cli(*args, cwd=tmp_path)
        assert run.returncode == 2 and len(run.stderr.strip().splitlines()) == 1, run.stderr
    assert os.listdir(tmp_path) == []
