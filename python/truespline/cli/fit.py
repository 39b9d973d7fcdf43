"""``truespline fit``: an SVG path, a point trace or a glyph as the elastic
spline with the fewest knots found within a tolerance."""

from __future__ import annotations

from truespline.files import write_text


def register(sub) -> None:
    from truespline.cli import finite_float, output_file

    p = sub.add_parser(
        "fit",
        help="fit an SVG path, a trace or a glyph by an elastic spline within a tolerance",
        description="The elastic spline with the fewest knots found within --tol of the input: the two-sided "
        "Hausdorff distance, certified, is at most --tol. Knots are inserted where the deviation is largest, "
        "then every knot whose removal keeps the fit within --tol is removed; corners are kept where the "
        "input's tangent breaks by more than --corner-angle degrees.",
    )
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--svg", metavar="FILE", help="an SVG file: every path (transforms applied), or --path-id's")
    src.add_argument("--points-file", metavar="FILE", help="an ordered trace: CSV (x,y per line) or JSON")
    src.add_argument("--glyph", metavar="FONT:NAME", help="a glyph of a font file (needs fontTools)")
    p.add_argument("--path-id", metavar="ID", help="with --svg: only the element with this id")
    p.add_argument("--tol", type=finite_float, required=True, help="the largest distance allowed, > 0")
    p.add_argument(
        "--g1", action="store_true", help="tangent (not curvature) continuous: knots take the input's tangent"
    )
    p.add_argument("--energy", default="scale_invariant", choices=["scale_invariant", "tension", "free"])
    p.add_argument("--sigma", type=finite_float, help="with --energy tension: the tension (default 1)")
    p.add_argument("--corner-angle", type=finite_float, default=10.0, metavar="DEG", help="corner threshold (10)")
    p.add_argument("--no-corners", action="store_true", help="no corners: every knot smooth")
    p.add_argument("--out", type=output_file, metavar="FILE", help="write the fitted splines as an SVG")
    p.add_argument(
        "--json",
        action="store_true",
        help="print JSON (radians): the spline keys plus fit_error, "
        "pieces, source_pieces; a list when the input has several contours",
    )
    p.set_defaults(run=run)


def _data(args) -> list:
    """The input as fit_all data: cubic contours or a point array."""
    from truespline.fitting import FitPen, svg_file_cubics

    if args.svg is not None:
        return [(c, closed) for c, closed in svg_file_cubics(args.svg, args.path_id)]
    if args.path_id is not None:
        raise ValueError("--path-id goes with --svg")
    if args.points_file is not None:
        from truespline.cli.spline import read_points_file

        return [(read_points_file(args.points_file), None)]
    font, sep, name = args.glyph.rpartition(":")
    if not sep or not font or not name:
        raise ValueError(f"--glyph: expected FONT:NAME (a font file and a glyph name), got {args.glyph!r}")
    try:
        from fontTools.ttLib import TTFont, TTLibError
    except ImportError as e:
        raise ImportError("--glyph needs fontTools: pip install 'truespline[fonts]'") from e
    try:
        glyphs = TTFont(font).getGlyphSet()
    except TTLibError as e:
        raise ValueError(f"{font}: not a font file fontTools reads ({e})") from e
    if name not in glyphs:
        raise ValueError(f"{font}: no glyph named {name!r}")
    pen = FitPen(glyphs)
    glyphs[name].draw(pen)
    if not pen.contours:
        raise ValueError(f"{font}: glyph {name!r} has no contour")
    return list(pen.contours)


def run(args) -> int:
    from truespline.cli import write_json
    from truespline.fitting import fit_all
    from truespline.render import fit_svg
    from truespline.schema import fit_json

    if args.sigma is not None and args.energy != "tension":
        raise ValueError("--sigma goes with --energy tension")
    kw = dict(
        continuity="G1" if args.g1 else "G2",
        energy=args.energy,
        sigma=args.sigma,
        corners=None if args.no_corners else "auto",
        corner_angle=args.corner_angle,
    )
    splines = []
    for data, closed in _data(args):
        splines += fit_all(data, args.tol, closed=closed, **kw)
    if args.out:
        write_text(args.out, fit_svg(splines, tol=1e-3 * args.tol, y_down=args.svg is not None))
    if args.json:
        out = [fit_json(s) for s in splines]
        write_json(out[0] if len(out) == 1 else {"contours": out})
        return 0
    reports = [s.fit_report or {} for s in splines]
    pieces = sum(len(s.segments) for s in splines)
    source = sum(r["source_pieces"] for r in reports)
    worst = max(r["fit_error"] for r in reports)
    print(
        f"{len(splines)} contour(s): {pieces} elastic pieces (input {source}), fit error {worst:.6g} <= tol {args.tol:g}"
    )
    for i, s in enumerate(splines):
        print(
            f"{i:>4} {'closed' if s.closed else 'open':>6} {len(s.segments):>5} pieces  error {s.fit_error:.6g}  "
            f"stable {s.stable}"
        )
    if args.out:
        print(f"wrote {args.out}")
    return 0
