"""``truespline compare``: every curve family between two poses."""

from __future__ import annotations

from truespline.files import STDOUT, write_text


def register(sub) -> None:
    from truespline.cli import parse_pose, svg_file

    p = sub.add_parser(
        "compare",
        help="elastica next to biarc, clothoid and cubic between two poses",
        description="Energy int(kappa^2), length and L*int(kappa^2) of the free-length and scale-invariant "
        "elastica and of the least-energy biarc, the G1 clothoid and the least-energy cubic between "
        "--start and --end (angles in degrees; JSON in radians).",
    )
    p.add_argument("--start", type=parse_pose, required=True, metavar="X,Y,DEG")
    p.add_argument("--end", type=parse_pose, required=True, metavar="X,Y,DEG")
    p.add_argument("--json", action="store_true", help="print JSON (radians)")
    p.add_argument(
        "--svg", type=svg_file, metavar="FILE", help="write an SVG with every family (- for standard output)"
    )
    p.set_defaults(run=run)


def run(args) -> int:
    from truespline.cli import write_json
    from truespline.compare import compare, compare_json
    from truespline.render import polyline_svg

    if args.json:
        write_json(compare_json(args.start, args.end))
    rows = compare(args.start, args.end)
    if args.svg:
        write_text(args.svg, polyline_svg([r.points for r in rows if r.points is not None]))
    if not args.json and args.svg != STDOUT:  # (standard output holds the SVG alone)
        print(f"{'family':<50} {'energy':>12} {'length':>12} {'L*energy':>12}")
        for r in rows:
            if r.status == "ok":
                print(f"{r.family:<50} {r.energy:12.8g} {r.length:12.8g} {r.scale_invariant_energy:12.8g}")
            else:
                print(f"{r.family:<50} {'-':>12}  ({r.status})")
        if args.svg:
            print(f"wrote {args.svg}")
    return 0
