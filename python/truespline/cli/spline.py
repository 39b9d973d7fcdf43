"""``truespline spline``: the elastic spline through N knots."""

from __future__ import annotations

import argparse
import json
import math

from truespline._core import DEFAULTS
from truespline.files import STDOUT, write_text


def parse_points(text: str) -> list[tuple[float, float]]:
    """``"x,y x,y ..."`` → a list of (x, y)."""
    pts = []
    for tok in text.split():
        try:
            x, y = (float(v) for v in tok.split(","))
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected knots as X,Y pairs separated by spaces, got {tok!r} in {text!r}"
            ) from None
        pts.append((x, y))
    if not pts:
        raise argparse.ArgumentTypeError("expected at least one X,Y knot")
    return pts


def parse_tangent(text: str) -> tuple[int, float]:
    """``I:DEG`` → (knot index, radians)."""
    try:
        i, deg = text.split(":")
        return int(i), math.radians(float(deg))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected I:DEG (knot index, angle in degrees), got {text!r}") from None


def read_points_file(path: str) -> list[tuple[float, float]]:
    """Knots from a CSV file (two numbers per line; a header line is
    skipped) or a JSON file (``[[x, y], ...]`` or ``[{"x":, "y":}, ...]``)."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if path.lower().endswith(".json"):
        try:
            data = json.loads(text)
            return [(float(p["x"]), float(p["y"])) if isinstance(p, dict) else (float(p[0]), float(p[1])) for p in data]
        except (ValueError, KeyError, TypeError, IndexError, RecursionError):
            # (RecursionError: nesting deeper than the JSON parser's stack.)
            raise ValueError(f'{path}: expected a JSON list of [x, y] pairs or {{"x", "y"}} objects') from None
    pts: list[tuple[float, float]] = []
    for n, line in enumerate(text.splitlines(), 1):
        cells = [c.strip() for c in line.replace(";", ",").split(",") if c.strip()]
        if not cells:
            continue
        try:
            x, y = (float(c) for c in cells[:2])
        except ValueError:
            if n == 1 and not pts:
                continue  # a header
            raise ValueError(f"{path}, line {n}: expected two numbers x, y, got {line.strip()!r}") from None
        pts.append((x, y))
    return pts


def register(sub) -> None:
    from truespline.cli import add_dxf_options, finite_float, output_file, svg_file

    p = sub.add_parser(
        "spline",
        help="the elastic spline through N knots, open or closed",
        description="The elastic spline through the knots: one exact elastica per pair of consecutive knots, "
        "curvature continuous at smooth knots, natural (kappa = 0) open ends unless a tangent is given, "
        "independent pieces at corners. Energy: --tension S (default 1), --free (Horn; the MEC), "
        "--scale-invariant (L*int(kappa^2)) or --total-length L (Kallay). Angles in degrees; JSON in radians.",
    )
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--points", type=parse_points, metavar='"X,Y X,Y ..."', help="the knots")
    src.add_argument("--points-file", metavar="FILE", help="knots from a CSV (x,y per line) or JSON file")
    p.add_argument("--closed", action="store_true", help="join the last knot to the first")
    p.add_argument("--tangent", type=parse_tangent, action="append", default=[], metavar="I:DEG")
    p.add_argument("--corner", type=int, action="append", default=[], metavar="I")
    energy = p.add_mutually_exclusive_group()
    energy.add_argument("--tension", type=finite_float, metavar="S", help="tension sigma >= 0 (default 1)")
    energy.add_argument("--free", action="store_true", help="free length, sigma = 0 (Horn; Levien's MEC)")
    energy.add_argument("--scale-invariant", action="store_true", help="L*int(kappa^2), sigma = int(kappa^2)/L")
    energy.add_argument("--total-length", type=finite_float, metavar="L", help="fixed total length L (Kallay)")
    p.add_argument("--json", action="store_true", help="print JSON (radians)")
    p.add_argument("--svg", type=svg_file, metavar="FILE", help="write an SVG of the spline (- for standard output)")
    p.add_argument("--png", type=output_file, metavar="FILE", help="write a PNG of the spline and its curvature")
    add_dxf_options(p)
    p.add_argument("--tol", type=finite_float, default=DEFAULTS["bezier_tol"], help="Bezier tolerance for SVG output")
    p.set_defaults(run=run)


def run(args) -> int:
    from truespline.cli import write_dxf, write_json
    from truespline.render import plot_png, svg_document
    from truespline.schema import Point, SplineProblemModel, spline_json

    pts = args.points if args.points is not None else read_points_file(args.points_file)
    n = len(pts)
    tangents: list[float | None] | None = None
    if args.tangent:
        tangents = [None] * n
        for i, t in args.tangent:
            if not 0 <= i < n:
                raise ValueError(f"--tangent {i}: knot index out of range: expected 0 <= I <= {n - 1}")
            tangents[i] = t
    extra: dict[str, float]
    if args.free:
        energy, extra = "free", {}
    elif args.scale_invariant:
        energy, extra = "scale_invariant", {}
    elif args.total_length is not None:
        energy, extra = "length", {"total_length": args.total_length}
    else:
        energy, extra = "tension", {} if args.tension is None else {"sigma": args.tension}
    problem = SplineProblemModel(
        points=[Point(x=x, y=y) for x, y in pts],
        closed=args.closed,
        tangents=tangents,
        corners=args.corner,
        energy=energy,
        **extra,
    )
    sp = problem.to_spline()
    if args.svg and sp.segments:
        write_text(args.svg, svg_document(sp.segments, tol=args.tol))
    if args.png and sp.segments:
        plot_png([sp], args.png, title=f"{energy} spline, {n} knots")
    write_dxf(args, [sp] if sp.segments else [])
    if args.svg == STDOUT:
        return 0  # standard output holds the SVG alone
    if args.json:
        write_json(spline_json(sp, problem))
        return 0
    print(f"{sp.status}: {sp.message}")
    if sp.segments:
        print(
            f"sigma {sp.sigma:.10g}  length {sp.length:.10g}  bending E {sp.bending_energy:.10g}  "
            f"total E {sp.total_energy:.10g}  stable {sp.stable}"
        )
        print(f"{'#':>4} {'x':>12} {'y':>12} {'theta deg':>12} {'kappa':>14} {'kappa jump':>11}")
        for i, (p, t, k, j) in enumerate(zip(sp.knots, sp.tangents, sp.curvatures, sp.kappa_jumps)):
            print(f"{i:>4} {p[0]:12.6g} {p[1]:12.6g} {math.degrees(t):12.6f} {k:14.8g} {j:11.2e}")
    for name in (args.svg, args.png, args.dxf):
        if name and sp.segments:
            print(f"wrote {name}")
    return 0
