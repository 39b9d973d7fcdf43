"""``truespline batch``: a file of two-pose problems solved on all cores or
on a Dask cluster, streamed a partition at a time."""

from __future__ import annotations

import sys


def register(sub) -> None:
    from truespline import MODELS

    p = sub.add_parser(
        "batch",
        help="solve a Parquet or CSV file of problems, locally on all cores or on a Dask cluster",
        description="Reads --in (Parquet, or CSV by its suffix) with columns x0, y0, theta0, x1, y1, theta1 "
        "(radians; optional per-row sigma or length) and writes --out (Parquet): one row per solution (problem, "
        "the solution keys of 'solve --json', status, message) and one per problem without a solution (its "
        "status and message; 'error' for a row the core refuses). Without --scheduler it runs on all cores "
        "here; with it, on that Dask cluster. The output appears under its name only when complete.",
    )
    p.add_argument("--in", dest="input", required=True, metavar="FILE")
    p.add_argument("--out", required=True, metavar="FILE")
    p.add_argument("--model", required=True, choices=MODELS)
    p.add_argument("--sigma", type=float, metavar="S", help="tension for every row without a sigma column")
    p.add_argument("--length", type=float, metavar="L", help="length for every row without a length column")
    p.add_argument("--periods", type=int, default=1, metavar="N")
    p.add_argument("--scheduler", metavar="ADDRESS", help="Dask scheduler address (tcp://host:port)")
    p.add_argument("--partition-rows", type=int, default=50_000, metavar="N", help="rows per partition (default 50000)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=run)


def run(args) -> int:
    from truespline.batch import run_batch

    if args.partition_rows < 1:
        raise ValueError(f"--partition-rows must be at least 1, got {args.partition_rows}")
    progress = not args.quiet and sys.stderr.isatty()
    done = run_batch(
        args.input,
        args.out,
        args.model,
        sigma=args.sigma,
        length=args.length,
        periods=args.periods,
        scheduler=args.scheduler,
        partition_rows=args.partition_rows,
        progress=progress,
    )
    if not args.quiet:
        print(f"wrote {args.out}: {done} problems", file=sys.stderr)
    return 0
