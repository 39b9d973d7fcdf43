"""``truespline reproduce``: the HTML report next to the papers' numbers."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("reproduce", help="write the HTML report that regenerates the papers' tables and figures")
    p.add_argument("--out", default="build/report", metavar="DIR", help="output folder (default build/report)")
    p.set_defaults(run=run)


def run(args) -> int:
    from truespline.report import build_report

    index = build_report(args.out)
    print(f"report written to {index}")
    return 0
