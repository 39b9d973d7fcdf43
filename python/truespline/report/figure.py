"""Figure plumbing shared by the report sections."""

from __future__ import annotations

import os


def pyplot():
    """matplotlib's pyplot on the file-only Agg backend, imported on first use
    (the solvers and the CLI do not need matplotlib)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, out_dir: str, name: str) -> None:
    """Lay out `fig`, write it to `out_dir/name` and free it."""
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name))
    pyplot().close(fig)
