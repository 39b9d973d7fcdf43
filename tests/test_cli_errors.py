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
