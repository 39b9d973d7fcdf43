"""``truespline solve``: every minimal-energy curve between two poses."""

from __future__ import annotations

from truespline._core import DEFAULTS
from truespline.files import STDOUT, write_text


def register(sub) -> None:
    from truespline import LIMITS
    from truespline.cli import add_dxf_options, finite_float, output_file, parse_pose, svg_file

    p = sub.add_parser(
        "solve",
        help="all minimal-energy curves between two poses (tension, free length, fixed length or scale-invariant)",
        description="Every elastic curve from --start to --end (positions and tangent directions, angles in "
        "degrees) of length at most --periods periods of its curvature: with tension S (Brunnett-Wendt), sorted "
        "by total energy; stationary with the length free (Horn) or fixed (Kallay), with their stability; or "
        "stationary for the scale-invariant energy L*int(kappa^2) (Bruckstein-Netravali). Sorted by energy; the "
        "minimiser is named. JSON angles are radians.",
    )
    p.add_argument("--start", type=parse_pose, required=True, metavar="X,Y,DEG")
    p.add_argument("--end", type=parse_pose, required=True, metavar="X,Y,DEG")
    model = p.add_mutually_exclusive_group(required=True)
    model.add_argument("--tension", type=finite_float, metavar="S", help="tension sigma >= 0")
    model.add_argument(
        "--scale-invariant", action="store_true", help="free length, energy L*int(kappa^2) (Bruckstein-Netravali 2.8)"
    )
    model.add_argument(
        "--free",
        action="store_true",
        help="free length, energy int(kappa^2) (Horn): stationary curves and their stability",
    )
    model.add_argument(
        "--length",
        type=finite_float,
        metavar="L",
        help="fixed length L, energy int(kappa^2) (Kallay): sigma is the multiplier",
    )
    p.add_argument(
        "--periods",
        type=int,
        default=1,
        metavar="N",
        help=f"longest solution in periods of kappa (1..{LIMITS['max_periods']}, default 1)",
    )
    p.add_argument("--json", action="store_true", help="print JSON (radians)")
    p.add_argument("--svg", type=svg_file, metavar="FILE", help="write an SVG of all solutions (- for standard output)")
    p.add_argument("--png", type=output_file, metavar="FILE", help="write a PNG of all solutions and their curvature")
    add_dxf_options(p)
    p.add_argument("--tol", type=finite_float, default=DEFAULTS["bezier_tol"], help="Bezier tolerance for SVG output")
    p.set_defaults(run=run)


def run(args) -> int:
    from truespline.cli import write_dxf, write_json
    from truespline.render import plot_png, svg_document
    from truespline.solve import solve_free, solve_length, solve_scale_invariant, solve_tension

    if args.length is not None:
        res = solve_length(args.start, args.end, args.length, periods=args.periods)
        title = f"length {args.length:g}"
    elif args.free:
        res = solve_free(args.start, args.end, periods=args.periods)
        title = "free length"
    elif args.scale_invariant:
        res = solve_scale_invariant(args.start, args.end, periods=args.periods)
        title = "scale-invariant"
    else:
        res = solve_tension(args.start, args.end, args.tension, periods=args.periods)
        title = f"tension {args.tension:g}"
    curves = [s.curve for s in res]
    if args.svg and curves:
        write_text(args.svg, svg_document(curves, tol=args.tol))
    if args.png and curves:
        plot_png(curves, args.png, title=f"{title}: {len(curves)} solution(s)")
    write_dxf(args, curves)
    if args.svg == STDOUT:
        return 0  # standard output holds the SVG alone
    if args.json:
        write_json(res.to_json())
        return 0
    print(f"{res.status}: {res.message}")
    if curves:
        print(
            f"{'#':>2} {'sigma':>12} {'kappa0':>14} {'dkappa0':>14} {'length':>12} {'bending E':>12} {'total E':>12} "
            f"{'L*bending E':>12} {'periods':>8} {'stable':>7}  regime"
        )
        for i, s in enumerate(res):
            print(
                f"{i:>2} {s.sigma:12.8g} {s.kappa0:14.8g} {s.dkappa0:14.8g} {s.length:12.8g} {s.bending_energy:12.8g} "
                f"{s.total_energy:12.8g} {s.scale_invariant_energy:12.8g} {s.periods:8.4f} {('-' if s.stable is None else str(s.stable)):>7}  {s.curve.regime}"
                f"{'  (minimiser)' if i == res.minimizer_index else ''}"
            )
    for name in (args.svg, args.png, args.dxf):
        if name and curves:
            print(f"wrote {name}")
    return 0
