"""The ``truespline`` command line.

Subcommands register themselves in :data:`COMMANDS`; each gets its own
argparse sub-parser. Machine output is JSON (``--json``), angles in radians;
on the command line angles are degrees. Bad input exits with status 2 and
one line on stderr.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys

from truespline import __version__
from truespline.cli import batch, compare, curve, fit, glyph, inkscape, reproduce, serve, solve, spline, trajectory

COMMANDS = (curve, solve, spline, fit, compare, trajectory, batch, reproduce, serve, glyph, inkscape)


def parse_pose(text: str) -> tuple[float, float, float]:
    """``X,Y,DEG`` → (x, y, theta in radians)."""
    parts = text.split(",")
    try:
        x, y, deg = (float(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected X,Y,DEG (three numbers separated by commas), got {text!r}"
        ) from None
    if not all(math.isfinite(v) for v in (x, y, deg)):
        raise argparse.ArgumentTypeError(f"pose values must be finite numbers, got {text!r}")
    return x, y, math.radians(deg)


def finite_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return v


def output_file(text: str) -> str:
    """An output path: a new name in a folder that exists, or a regular
    file (see :func:`truespline.files.output_path`)."""
    from truespline.files import output_path

    try:
        output_path(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None
    return text


def svg_file(text: str) -> str:
    """``--svg``'s path: an :func:`output_file`, or ``-`` for standard
    output (which then holds the SVG alone: the text summary is left out,
    and ``--json`` is refused beside it)."""
    from truespline.files import STDOUT

    return text if text == STDOUT else output_file(text)


def bounded_int(lo: int, hi: int):
    """An argparse type: an integer from ``lo`` to ``hi``."""

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"expected an integer from {lo} to {hi}, got {text}")
        return v

    return parse


def add_dxf_options(p) -> None:
    """``--dxf FILE`` (a control-point B-spline per curve, within ``--tol``)
    and ``--dxf-polyline`` (LWPOLYLINEs instead); needs the [cad] extra."""
    p.add_argument("--dxf", type=output_file, metavar="FILE", help="write a DXF (B-splines within --tol; needs ezdxf)")
    p.add_argument("--dxf-polyline", action="store_true", help="with --dxf: LWPOLYLINEs instead of B-splines")


def write_dxf(args, curves) -> None:
    """The ``--dxf`` file of ``curves``, if asked for."""
    if args.dxf and curves:
        from truespline.formats import dxf

        dxf.write(list(curves), args.dxf, tol=args.tol, polyline=args.dxf_polyline)


def write_json(obj: dict) -> None:
    json.dump(obj, sys.stdout, indent=2, allow_nan=False)
    sys.stdout.write("\n")


class _Parser(argparse.ArgumentParser):
    """Malformed arguments: one line on stderr (what was wrong; ``--help``
    shows the usage), exit status 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="truespline",
        description="Exact minimal-energy plane curves (elastica). Angles on the command line are "
        "degrees, in JSON radians.",
    )
    p.add_argument("--version", action="version", version=f"truespline {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for mod in COMMANDS:
        mod.register(sub)
    return p


#: A value that starts with a minus sign: a negative number or a list of
#: numbers such as a pose ``-1,0,90`` or knots ``-1,0 2,3``.
_NEGATIVE_VALUE = re.compile(r"^-\.?\d[\d.,eE+ -]*$")


def _join_negative_values(argv: list[str]) -> list[str]:
    """``--start -1,0,90`` as ``--start=-1,0,90``: argparse takes a token
    that starts with ``-`` and is not a plain negative number for an option,
    so a pose like ``-1,0,90`` after its option would be refused."""
    out: list[str] = []
    for a in argv:
        prev = out[-1] if out else ""
        if _NEGATIVE_VALUE.match(a) and prev.startswith("--") and "=" not in prev:
            out[-1] = f"{prev}={a}"
        else:
            out.append(a)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(_join_negative_values(sys.argv[1:] if argv is None else list(argv)))
    if not args.command:
        parser.print_help()
        return 2
    if getattr(args, "svg", None) == "-" and getattr(args, "json", False):
        parser.error("--svg - and --json both write to standard output: give --svg a file name")
    try:
        return int(args.run(args) or 0)
    except (ValueError, OverflowError) as e:
        print(f"truespline {args.command}: error: {e}", file=sys.stderr)
        return 2
    except ImportError as e:
        print(f"truespline {args.command}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"truespline {args.command}: interrupted", file=sys.stderr)
        return 130
    except OSError as e:
        print(f"truespline {args.command}: error: {e.strerror or e}: {e.filename or ''}".rstrip(": "), file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
