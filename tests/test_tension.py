"""Brunnett–Wendt tension solver through Python: end conditions by an
independent ODE integration, the paper's example, scaling, batch, errors.
(Completeness against multi-start shooting is crates/solvers/tests/completeness.rs.)"""

import json
import math

import numpy as np
import pytest

import truespline as ts
from reference import end_errors_by_ode
from truespline.cli import main

TOL = 1e-10


def random_problems(n, seed=3):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        start = (rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-math.pi, math.pi))
        ang, d = rng.uniform(0, 2 * math.pi), 10 ** rng.uniform(-0.5, 0.5)
        end = (start[0] + d * math.cos(ang), start[1] + d * math.sin(ang), rng.uniform(-math.pi, math.pi))
        yield start, end, rng.choice([0.0, rng.uniform(0, 100)]) / d**2


def test_every_solution_meets_the_end_conditions_by_ode():
    checked = 0
    for start, end, sigma in random_problems(40):
        res = ts.solve_tension(start, end, sigma)
        energies = [s.total_energy for s in res]
        assert energies == sorted(energies)
        for s in res:
            dp, dt = end_errors_by_ode(s, start, end)
            assert dp < TOL and dt < TOL, (start, end, sigma, s)
            assert s.end_error < TOL and s.periods <= 1 + 1e-9
            checked += 1
    assert checked > 40


def test_paper_example():
    res = ts.solve_tension((0, 0, math.pi / 2), (0.868, -0.497, math.atan2(-0.398, -0.917)), 10.99)
    assert res.status == "ok" and res.case == 1
    f2 = [s for s in res if s.objective == "case1_minus"]
    assert len(f2) == 1 and abs(f2[0].kappa0 * math.hypot(0.868, 0.497) + 4.852) < 5e-3
    assert len(res) == 4 and res.minimizer is res[0]


def test_scaling_chord_1e_minus6_and_1e6():
    base = ts.solve_tension((0, 0, 0.3), (1.0, 0.4, -1.0), 5.0)
    for lam in (1e-6, 1e6):
        scaled = ts.solve_tension((0, 0, 0.3), (lam, 0.4 * lam, -1.0), 5.0 / lam**2)
        assert len(scaled) == len(base)
        for a, b in zip(base, scaled):
            assert b.kappa0 * lam == pytest.approx(a.kappa0, rel=1e-8, abs=1e-9)
            assert b.length / lam == pytest.approx(a.length, rel=1e-8)
            assert b.end_error < TOL


def test_large_tension_and_sigma_zero():
    for sigma in (0.0, 300.0):
        res = ts.solve_tension((0, 0, 0), (1, 0.2, 0.5), sigma)
        assert res.status == "ok" and all(s.end_error < TOL for s in res)
    # σ·d² = 1040: the nearly straight minimiser (energy about 1023 by its
    # boundary layers) is beyond what verification resolves; the one curve
    # found (energy 1380, length 1.2 chords) is listed but not named the
    # minimiser.
    res = ts.solve_tension((0, 0, 0), (1, 0.2, 0.5), 1e3)
    assert res.status == "no_solution" and res.minimizer is None and len(res) >= 1
    assert all(s.end_error < TOL and s.total_energy > 1300 for s in res)
    assert res.message.startswith("the minimiser was not found")
    # σ = 1e4 at chord ~1: the solution hugs the borderline closer than
    # double rounding (curvature ~exp(-70 s)); the result must say so, not
    # claim that no curve exists.
    res = ts.solve_tension((0, 0, 0), (1, 0.2, 0.5), 1e4)
    assert res.status == "no_solution" and "cannot be resolved" in res.message
    # The same shape at chord 0.01 (σ·d² = 1) is solved.
    res = ts.solve_tension((0, 0, 0), (0.01, 0.002, 0.5), 1e4)
    assert res.status == "ok" and all(s.end_error < TOL for s in res)


def test_more_periods_include_the_first():
    one = ts.solve_tension((0, 0, 0), (1, 0.3, 1.0), 2.0)
    two = ts.solve_tension((0, 0, 0), (1, 0.3, 1.0), 2.0, periods=2)
    assert len(two) >= len(one)
    for s in one:
        assert any(abs(t.kappa0 - s.kappa0) < 1e-8 and abs(t.length - s.length) < 1e-8 for t in two)
    assert all(t.periods <= 2 + 1e-9 for t in two)


def test_batch_matches_single_calls():
    probs = list(random_problems(30, seed=11))
    starts = np.array([p[0] for p in probs])
    ends = np.array([p[1] for p in probs])
    sig = np.array([p[2] for p in probs])
    out = ts.solve_tension_many(starts, ends, sig)
    assert len(out["count"]) == 30 and all(e == "" for e in out["error"])
    for i, (a, b, s) in enumerate(probs):
        single = ts.solve_tension(a, b, s)
        rows = np.where(out["problem"] == i)[0]
        assert len(rows) == len(single) == out["count"][i]
        np.testing.assert_array_equal(out["kappa0"][rows], [x.kappa0 for x in single])
        np.testing.assert_array_equal(out["total_energy"][rows], [x.total_energy for x in single])


def test_batch_reports_bad_rows_without_failing():
    out = ts.solve_tension_many([[0, 0, 0], [0, 0, 0]], [[1, 0, 0], [0, 0, 0]], 1.0)
    assert list(out["count"][:1]) != [-1] and out["count"][1] == -1 and "different from the start" in out["error"][1]
    with pytest.raises(ValueError, match="shape"):
        ts.solve_tension_many(np.zeros((3, 2)), np.zeros((3, 2)), 1.0)


@pytest.mark.parametrize(
    "args,exc,match",
    [
        (((0, 0, 0), (0, 0, 1), 1.0), ValueError, "different from the start"),
        (((0, 0, 0), (1, 0, 0), -1.0), ValueError, "sigma >= 0"),
        (((0, 0, float("nan")), (1, 0, 0), 1.0), ValueError, "finite"),
        (((0, 0), (1, 0, 0), 1.0), TypeError, "three numbers"),
        (((0, 0, 0), (1, 0, 0), "1"), TypeError, "sigma"),
    ],
)
def test_bad_input(args, exc, match):
    with pytest.raises(exc, match=match):
        ts.solve_tension(*args)
    with pytest.raises(ValueError, match="periods"):
        ts.solve_tension((0, 0, 0), (1, 0, 0), 1.0, periods=0)


def test_status_agrees_with_the_solutions():
    # Every result's status matches its list, and an empty one explains itself.
    for start, end, sigma in random_problems(200, seed=5):
        res = ts.solve_tension(start, end, sigma)
        if len(res):
            assert res.status == "ok" and res.minimizer is res[0]
        else:
            assert res.status == "no_solution" and res.minimizer is None
            assert "no elastic curve" in res.message or "cannot be resolved" in res.message


def test_cli_solve_json_contract(capsys):
    code = main(["solve", "--start", "0,0,90", "--end=0.868,-0.497,-156.54", "--tension", "10.99", "--json"])
    assert code == 0
    d = json.loads(capsys.readouterr().out)
    assert {"problem", "status", "message", "solutions"} <= set(d) and d["status"] == "ok"
    keys = {
        "sigma",
        "kappa0",
        "dkappa0",
        "length",
        "bending_energy",
        "total_energy",
        "inflectional",
        "periods",
        "end_error",
    }
    assert all(keys <= set(s) for s in d["solutions"]) and d["solutions"][0]["minimizer"]
    assert d["problem"]["start"]["theta"] == pytest.approx(math.pi / 2)


def test_cli_solve_bad_input(capsys):
    assert main(["solve", "--start", "0,0,0", "--end", "0,0,0", "--tension", "1"]) == 2
    assert "different from the start" in capsys.readouterr().err


def test_cli_solve_files_and_text(capsys, tmp_path):
    import xml.etree.ElementTree as ET

    svg, png = tmp_path / "s.svg", tmp_path / "s.png"
    code = main(
        ["solve", "--start", "0,0,0", "--end", "1,0.3,57.3", "--tension", "2", "--svg", str(svg), "--png", str(png)]
    )
    out = capsys.readouterr().out
    assert code == 0 and "minimiser" in out
    root = ET.parse(svg).getroot()
    n = len(ts.solve_tension((0, 0, 0), (1, 0.3, math.radians(57.3)), 2.0))
    assert sum(1 for e in root.iter() if e.tag.endswith("path")) == n
    assert png.read_bytes()[:4] == b"\x89PNG"
