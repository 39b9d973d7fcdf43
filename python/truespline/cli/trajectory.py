"""``truespline trajectory``: discrete minimal-energy trajectories
(Bruckstein & Netravali sections 3–4)."""

from __future__ import annotations

import argparse
import math

from truespline.files import STDOUT, write_text


def _weights(text: str):
    import os

    if os.path.isdir(text):
        raise argparse.ArgumentTypeError(f"expected a file or comma-separated weights, got the directory {text!r}")
    if os.path.exists(text):
        try:
            with open(text, encoding="utf-8") as f:
                text = f.read().replace("\n", ",")
        except (OSError, UnicodeDecodeError) as e:
            raise argparse.ArgumentTypeError(f"cannot read the weights file {text!r}: {e}") from None
    try:
        return [float(v) for v in text.replace(" ", ",").split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a file or comma-separated weights, got {text[:60]!r}") from None


def _barrier(text: str):
    try:
        k, m = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected K,M (two numbers), got {text!r}") from None
    return k, m


def register(sub) -> None:
    from truespline.cli import finite_float, svg_file

    p = sub.add_parser(
        "trajectory",
        help="discrete minimal-energy trajectories (Bruckstein-Netravali)",
        description="Polygons of --links equal links from (0,0) to the positive x-axis (scaled to dX = 1) "
        "with first and last directions given in degrees, minimising the sum of squared turns (scale "
        "invariant), optionally weighted or with a curvature barrier; --length-constrained minimises the "
        "discrete bending energy sum(turn^2)/l with dX = 1 instead (l free); --total-length L fixes the "
        "length: links of length L/links from (0,0) to (1,0). JSON angles are radians.",
    )
    p.add_argument("--links", type=int, required=True, metavar="N")
    p.add_argument("--start-angle", type=finite_float, required=True, metavar="DEG")
    p.add_argument("--end-angle", type=finite_float, required=True, metavar="DEG")
    p.add_argument("--weights", type=_weights, metavar="FILE|w1,w2,...", help="one weight per turn (links - 1)")
    p.add_argument("--barrier", type=_barrier, metavar="K,M", help="cost sum |turn/K|^M (M >= 2)")
    p.add_argument(
        "--length-constrained",
        action="store_true",
        help="cost sum(turn^2)/l with dX = 1 and the link length l free (Horn's free length, discretised)",
    )
    p.add_argument(
        "--total-length",
        type=finite_float,
        metavar="L",
        help="links of length L/links from (0,0) to (1,0), cost sum(turn^2)/l (eq. 3.1-3.2; L above the chord 1); "
        "the JSON adds lambda_x and lambda_y",
    )
    p.add_argument("--json", action="store_true", help="print JSON (radians)")
    p.add_argument(
        "--svg", type=svg_file, metavar="FILE", help="write an SVG of the trajectories (- for standard output)"
    )
    p.set_defaults(run=run)


def run(args) -> int:
    from truespline.cli import write_json
    from truespline.render import polyline_svg
    from truespline.trajectory import trajectory

    res = trajectory(
        args.links,
        math.radians(args.start_angle),
        math.radians(args.end_angle),
        cost="free_length" if args.length_constrained else "length" if args.total_length else "scale_invariant",
        weights=args.weights,
        barrier=args.barrier,
        total_length=args.total_length,
    )
    if args.svg and res.solutions:
        write_text(args.svg, polyline_svg([s["points"] for s in res.solutions], res.best))
    if args.svg == STDOUT:
        return 0  # standard output holds the SVG alone
    if args.json:
        write_json(res.to_json())
        return 0
    print(f"{res.status}: {res.message}")
    for i, s in enumerate(res.solutions):
        mark = "  (minimiser)" if i == res.best else ""
        print(
            f"{i:>2} cost {s['cost']:.12g}  lambda {s['lambda']:.8g}  residual {s['residual']:.1e}  "
            f"{'stable' if s['stable'] else 'unstable'}{mark}"
        )
    if args.svg and res.solutions:
        print(f"wrote {args.svg}")
    return 0
