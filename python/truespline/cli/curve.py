"""``truespline curve``: one elastic curve segment from its initial data."""

from __future__ import annotations

import sys

from truespline._core import DEFAULTS, Elastica
from truespline.files import STDOUT, write_text
from truespline.render import curve_json, plot_png, svg_document


def register(sub) -> None:
    from truespline import LIMITS
    from truespline.cli import add_dxf_options, bounded_int, finite_float, output_file, parse_pose, svg_file

    p = sub.add_parser(
        "curve",
        help="evaluate one elastic curve segment (sigma, kappa(0), kappa'(0), length)",
        description="The elastic curve with kappa'' + kappa^3/2 - sigma*kappa/2 = 0 (Brunnett-Wendt eq. 3), "
        "kappa(0)=K, kappa'(0)=D, length L, starting at X,Y with tangent DEG degrees.",
    )
    p.add_argument("--sigma", type=finite_float, required=True, help="tension sigma (any real)")
    p.add_argument("--kappa0", type=finite_float, required=True, help="curvature at the start")
    p.add_argument("--dkappa0", type=finite_float, required=True, help="curvature derivative at the start")
    p.add_argument("--length", type=finite_float, required=True, help="arc length L >= 0")
    p.add_argument(
        "--start", type=parse_pose, default=(0.0, 0.0, 0.0), metavar="X,Y,DEG", help="start pose (default 0,0,0)"
    )
    p.add_argument("--json", action="store_true", help="print JSON (radians) instead of text")
    p.add_argument(
        "--svg", type=svg_file, metavar="FILE", help="write an SVG drawing (exact Bezier path) (- for standard output)"
    )
    p.add_argument("--png", type=output_file, metavar="FILE", help="write a PNG of the curve and its curvature")
    add_dxf_options(p)
    p.add_argument(
        "--tol",
        type=finite_float,
        default=DEFAULTS["bezier_tol"],
        help="Bezier distance tolerance for SVG output (default %(default)g)",
    )
    p.add_argument(
        "--samples",
        type=bounded_int(0, int(LIMITS["max_samples"])),
        default=0,
        help="also list this many points (JSON 'points'; 0 for none, else at least 2)",
    )
    p.set_defaults(run=run)


def run(args) -> int:
    from truespline.cli import write_dxf, write_json

    x0, y0, t0 = args.start
    if args.samples and args.samples < 2:
        raise ValueError(f"--samples must be at least 2, got {args.samples}")
    c = Elastica(args.sigma, args.kappa0, args.dkappa0, args.length, x0, y0, t0)
    data = curve_json(c, tol=args.tol, samples=args.samples)
    if args.svg:
        write_text(args.svg, svg_document([c], tol=args.tol))
    if args.png:
        plot_png([c], args.png, title=f"sigma={c.sigma:g}, {c.regime}")
    write_dxf(args, [c])
    if args.svg == STDOUT:
        return 0  # standard output holds the SVG alone
    if args.json:
        write_json(data)
        return 0
    out = sys.stdout
    e = data["end"]
    print(f"regime           {c.regime} (kappa_m = {c.kappa_m:.12g}, parameter m = {c.parameter:.12g})", file=out)
    print(f"period           {c.period:.12g}   (length = {c.periods:.6g} periods)", file=out)
    print(f"end              x = {e['x']:.12g}, y = {e['y']:.12g}, theta = {e['theta']:.12g} rad", file=out)
    print(f"end curvature    kappa = {e['kappa']:.12g}, kappa' = {e['dkappa']:.12g}", file=out)
    print(f"bending energy   {c.bending_energy:.12g}   total energy {c.total_energy:.12g}", file=out)
    if args.svg:
        print(f"wrote {args.svg}", file=out)
    if args.png:
        print(f"wrote {args.png}", file=out)
    if args.dxf:
        print(f"wrote {args.dxf}", file=out)
    return 0
