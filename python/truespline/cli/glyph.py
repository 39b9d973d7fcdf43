"""``truespline glyph``: one glyph of a UFO with its marked contours made
elastic splines (the ufo2ft filter ``truespline.fonts.ElasticSplineFilter``),
as an SVG preview."""

from __future__ import annotations

from truespline.files import write_text


def register(sub) -> None:
    from truespline.cli import finite_float, svg_file

    p = sub.add_parser(
        "glyph",
        help="preview a UFO glyph with its marked contours as elastic splines",
        description="Applies truespline.fonts.ElasticSplineFilter to one glyph of a UFO (the contours its lib key "
        "org.truespline.splines lists; docs/fonts.md) and writes the glyph as an SVG, knots as dots. "
        "The UFO is not changed. Needs truespline[fonts].",
    )
    p.add_argument("--ufo", required=True, metavar="FONT.ufo", help="the UFO font (a folder)")
    p.add_argument("--glyph", required=True, metavar="NAME", help="the glyph's name")
    p.add_argument("--energy", default="scale_invariant", choices=["scale_invariant", "tension", "free"])
    p.add_argument("--sigma", type=finite_float, help="with --energy tension: the tension, per square font unit")
    p.add_argument(
        "--corners", default="cusp", choices=["cusp", "none"], help="cusp: points not smooth are corners (default)"
    )
    p.add_argument("--tol", type=finite_float, help="Bézier tolerance in font units (default 0.01)")
    p.add_argument("--svg", type=svg_file, required=True, metavar="FILE", help="the SVG to write, or - for stdout")
    p.set_defaults(run=run)


def run(args) -> int:
    try:
        import ufoLib2
        from ufoLib2.errors import Error as UfoError

        from truespline.fonts import TOLERANCE, ElasticSplineFilter, spline_contours
    except ImportError as e:
        raise ImportError(f"truespline glyph needs ufoLib2 and ufo2ft ({e}): pip install 'truespline[fonts]'") from e
    from truespline.render import glyph_svg

    if args.sigma is not None and args.energy != "tension":
        raise ValueError("--sigma goes with --energy tension")
    tol = TOLERANCE if args.tol is None else args.tol
    ElasticSplineFilter(energy=args.energy, sigma=args.sigma, tolerance=tol, corners=args.corners)  # its checks
    try:
        font = ufoLib2.Font.open(args.ufo)
    except (UfoError, OSError) as e:
        raise ValueError(f"{args.ufo}: not a UFO font ufoLib2 reads ({e})") from e
    if args.glyph not in font:
        raise ValueError(f"{args.ufo}: no glyph named {args.glyph!r}")
    glyph = font[args.glyph].copy()
    splines = spline_contours(glyph, args.energy, args.sigma, tol, args.corners)
    write_text(args.svg, glyph_svg(glyph, splines, font))
    if args.svg != "-":
        knots = sum(len(s.knots) for s in splines)
        print(f"glyph {args.glyph}: {len(splines)} marked contour(s), {knots} knots; wrote {args.svg}")
    return 0
