"""Output files that never harm what is there.

Every file truespline writes (SVG, PNG, DXF, Parquet) goes through
:func:`replacing`: the path must be a new name or a regular file, not one of
the inputs; the content is written under a temporary name in the same
folder and renamed over the target only once complete, so a failed or
interrupted write leaves the old file (or none), and a device node, pipe or
directory is never replaced.
"""

from __future__ import annotations

import os
import sys
import tempfile
from contextlib import contextmanager
from typing import Iterable, Iterator

from truespline._core import ArgumentError


def output_path(path: str, inputs: Iterable[str] = ()) -> str:
    """The file ``path`` names (symbolic links followed), checked as an
    output: a new name in an existing folder or an existing regular file,
    and none of ``inputs``. Raises :class:`truespline.ArgumentError`."""
    if not isinstance(path, (str, os.PathLike)) or not os.fspath(path):
        raise ArgumentError(f"expected a file name to write, got {path!r}")
    if path == STDOUT:
        raise ArgumentError("standard output ('-') takes the SVG only (--svg -): give this output a file name")
    real = os.path.realpath(path)
    if os.path.exists(real) and not os.path.isfile(real):
        kind = "a directory" if os.path.isdir(real) else "not a regular file (a device, pipe or socket)"
        raise ArgumentError(f"cannot write {os.fspath(path)!r}: it is {kind}; give a new file name or a regular file")
    folder = os.path.dirname(real)
    if not os.path.isdir(folder):
        raise ArgumentError(f"cannot write {os.fspath(path)!r}: the directory {folder!r} does not exist")
    for src in inputs:
        if src is not None and os.path.exists(src) and os.path.exists(real) and os.path.samefile(src, real):
            raise ArgumentError(f"the output {os.fspath(path)!r} is the input file: give another name for the output")
    return real


@contextmanager
def replacing(path: str, inputs: Iterable[str] = (), suffix: str = "") -> Iterator[str]:
    """A temporary path to write the content of ``path`` to (see
    :func:`output_path`); on leaving the block without an error it is
    renamed over ``path``, otherwise removed. ``suffix`` ends the temporary
    name (for writers that choose a format by it)."""
    real = output_path(path, inputs)
    fd, tmp = tempfile.mkstemp(
        prefix=f".{os.path.basename(real)}.", suffix=f".partial{suffix}", dir=os.path.dirname(real)
    )
    os.close(fd)
    try:
        yield tmp
        if os.path.exists(real):
            # Keep the permissions of the file being replaced.
            os.chmod(tmp, os.stat(real).st_mode & 0o7777)
        else:
            os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, real)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


#: The path that names standard output (``--svg -``).
STDOUT = "-"


def write_text(path: str, text: str, inputs: Iterable[str] = ()) -> None:
    """``text`` (UTF-8) as the file ``path``, through :func:`replacing`;
    ``"-"`` writes it to standard output."""
    if path == STDOUT:
        sys.stdout.write(text)
        return
    with replacing(path, inputs) as tmp, open(tmp, "w", encoding="utf-8") as f:
        f.write(text)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
