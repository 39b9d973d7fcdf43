"""``truespline inkscape-install``: the Inkscape effects (Extensions ▸
Modify Path ▸ Elastic spline through nodes / Fit elastic spline) written
into Inkscape's user extensions folder."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser(
        "inkscape-install",
        help="install the Inkscape extensions (Extensions > Modify Path)",
        description="Writes each effect's .inx file and a launcher (which runs the effect in this Python, the one "
        "that has truespline) into Inkscape's user extensions folder, or --dir. Restart Inkscape afterwards.",
    )
    p.add_argument("--dir", metavar="DIR", help="the folder to write into (default: the one Inkscape names)")
    p.add_argument(
        "--inkscape", metavar="PROGRAM", help="the inkscape program to ask for its folders (default: PATH's)"
    )
    p.set_defaults(run=run)


def run(args) -> int:
    from truespline.inkscape.install import install

    for path in install(args.dir, args.inkscape):
        print(path)
    return 0
