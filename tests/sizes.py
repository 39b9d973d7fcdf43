"""Campaign sizes. ``make test`` runs every test with its campaigns at a
size that keeps the whole suite within minutes; ``make test-full`` sets
``TRUESPLINE_FULL=1`` and runs them at full size. The Rust campaigns read
the same variable (crates/solvers/tests/common)."""

import os

FULL = bool(os.environ.get("TRUESPLINE_FULL"))


def size(quick: int, full: int) -> int:
    """``full`` under ``make test-full``, else ``quick``."""
    return full if FULL else quick
