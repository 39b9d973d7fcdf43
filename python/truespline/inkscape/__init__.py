"""truespline inside Inkscape: two effect extensions (an ``.inx`` file and a
launcher each) under *Extensions ▸ Modify Path*:

- *Elastic spline through nodes* (:class:`~truespline.inkscape.effects.ElasticSpline`):
  every node of the selected paths becomes a knot (cusp nodes corners,
  smooth nodes G2, a closed subpath a closed spline);
- *Fit elastic spline* (:class:`~truespline.inkscape.effects.FitElastic`):
  the selected paths refitted by the fewest elastic pieces within a
  tolerance (:func:`truespline.fit`).

``truespline inkscape-install`` writes both into the user's extensions
folder (:mod:`truespline.inkscape.install`). The effects run on the
``inkex`` that comes with Inkscape (the one matching the program that calls
them); :func:`find_inkex` makes it importable from the Python that has
truespline. Nothing here imports ``inkex`` at import time.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys

__all__ = ["EXTENSIONS_DIR_ENV", "find_inkex", "inkscape_directory"]

# The launcher passes Inkscape's own extensions folder (where inkex lives) in
# this variable; `truespline inkscape-install` records it at install time.
EXTENSIONS_DIR_ENV = "TRUESPLINE_INKSCAPE_EXTENSIONS"

# Where Debian's (and most Linux distributions') inkscape keeps its inkex.
_SYSTEM_EXTENSIONS = ("/usr/share/inkscape/extensions", "/usr/local/share/inkscape/extensions")


def inkscape_directory(inkscape: str | None, which: str) -> str | None:
    """Inkscape's ``--system-data-directory`` or ``--user-data-directory``
    (``which`` is ``"system"`` or ``"user"``), or None where the program is
    not found or does not answer within 60 s."""
    exe = inkscape or shutil.which("inkscape")
    if exe is None:
        return None
    try:
        done = subprocess.run(
            [exe, f"--{which}-data-directory"], capture_output=True, text=True, timeout=60, check=False
        )
    except (OSError, subprocess.TimeoutExpired):
        return None
    lines = done.stdout.strip().splitlines()
    return lines[-1].strip() if done.returncode == 0 and lines else None


def find_inkex() -> None:
    """Make ``import inkex`` work: nothing to do where it already imports
    (inside Inkscape, or installed), else the folder named by
    :data:`EXTENSIONS_DIR_ENV`, the usual system folders, then the folder
    that ``inkscape --system-data-directory`` names. Raises ImportError
    saying what to install where none holds it."""
    try:
        import inkex  # noqa: F401

        return
    except ImportError:
        pass
    candidates = [os.environ.get(EXTENSIONS_DIR_ENV, ""), *_SYSTEM_EXTENSIONS]
    for folder in candidates:
        if folder and os.path.isfile(os.path.join(folder, "inkex", "__init__.py")):
            sys.path.append(folder)
            return
    data = inkscape_directory(None, "system")
    if data and os.path.isfile(os.path.join(data, "extensions", "inkex", "__init__.py")):
        sys.path.append(os.path.join(data, "extensions"))
        return
    raise ImportError(
        "inkex (Inkscape's extension library) was not found: install Inkscape 1.2 or newer "
        f"(Debian: apt install inkscape), or name its extensions folder in {EXTENSIONS_DIR_ENV}"
    )
