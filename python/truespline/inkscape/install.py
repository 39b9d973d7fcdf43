"""``truespline inkscape-install``: each effect's ``.inx`` file and its
launcher, written into Inkscape's user extensions folder. The launcher is a
small Python file that Inkscape runs with its own Python; it runs the
effect in the Python that has truespline (recorded here, with the folder of
Inkscape's ``inkex``)."""

from __future__ import annotations

import os
import sys

from truespline.files import write_text
from truespline.inkscape import EXTENSIONS_DIR_ENV, inkscape_directory
from truespline.inkscape.params import EFFECTS, Effect, inx_xml

__all__ = ["default_folder", "install", "launcher"]


def default_folder(inkscape: str | None = None) -> str:
    """The user extensions folder: the one Inkscape names
    (``--user-data-directory``), else its usual place on this system."""
    found = inkscape_directory(inkscape, "user")
    if found:
        return os.path.join(found, "extensions")
    if sys.platform == "win32":
        return os.path.join(os.environ.get("APPDATA", os.path.expanduser("~")), "inkscape", "extensions")
    if sys.platform == "darwin":
        base = "~/Library/Application Support/org.inkscape.Inkscape/config/inkscape"
        return os.path.join(os.path.expanduser(base), "extensions")
    config = os.environ.get("XDG_CONFIG_HOME") or os.path.expanduser("~/.config")
    return os.path.join(config, "inkscape", "extensions")


def launcher(effect: Effect, python: str, inkex_folder: str | None) -> str:
    """The launcher's text: ``python -m truespline.inkscape KEY`` with
    Inkscape's arguments, its standard streams and its exit status."""
    return f'''#!/usr/bin/env python3
"""{effect.name}: written by `truespline inkscape-install`; runs the effect
in the Python that has truespline. Run that command again after moving it."""
import os
import subprocess
import sys

PYTHON = {python!r}
INKEX = {inkex_folder!r}
env = dict(os.environ)
if INKEX:
    env.setdefault({EXTENSIONS_DIR_ENV!r}, INKEX)
sys.exit(subprocess.call([PYTHON, "-m", "truespline.inkscape", {effect.key!r}, *sys.argv[1:]], env=env))
'''


def install(folder: str | None = None, inkscape: str | None = None) -> list[str]:
    """Write every effect into ``folder`` (default :func:`default_folder`);
    the files written, in order."""
    target = folder or default_folder(inkscape)
    os.makedirs(target, exist_ok=True)
    data = inkscape_directory(inkscape, "system")
    inkex_folder = os.path.join(data, "extensions") if data else None
    written = []
    for effect in EFFECTS.values():
        inx = os.path.join(target, f"truespline_{effect.key}.inx")
        run = os.path.join(target, effect.launcher)
        write_text(inx, inx_xml(effect))
        write_text(run, launcher(effect, sys.executable, inkex_folder))
        os.chmod(run, 0o755)
        written += [inx, run]
    return written
