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
import secrets
import sys
from contextlib import contextmanager
from typing import Iterable, Iterator

from truespline._core import ArgumentError

#: The path that names standard output (``--svg -``).
STDOUT = "-"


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


def _temporary(real: str) -> str:
    """A new empty file beside ``real``, created with mode 0666 less the
    umask (what the file itself would get)."""
    for _ in range(100):
        tmp = os.path.join(os.path.dirname(real), f".{os.path.basename(real)}.{secrets.token_hex(4)}.partial")
        try:
            os.close(os.open(tmp, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o666))
            return tmp
        except FileExistsError:
            continue
    raise ArgumentError(f"cannot create a temporary file beside {real!r}")


@contextmanager
def replacing(path: str, inputs: Iterable[str] = ()) -> Iterator[str]:
    """A temporary path to write the content of ``path`` to (see
    :func:`output_path`); on leaving the block without an error it is
    renamed over ``path``, otherwise removed."""
    real = output_path(path, inputs)
    tmp = _temporary(real)
    try:
        yield tmp
        if os.path.exists(real):
            # Keep the permissions of the file being replaced.
            os.chmod(tmp, os.stat(real).st_mode & 0o7777)
        os.replace(tmp, real)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def write_text(path: str, text: str, inputs: Iterable[str] = ()) -> None:
    """``text`` (UTF-8) as the file ``path``, through :func:`replacing`;
    ``"-"`` writes it to standard output."""
    if path == STDOUT:
        sys.stdout.write(text)
        return
    with replacing(path, inputs) as tmp, open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
