"""An Inkscape path as knots and cubics, and cubics back as path data.

A subpath's *nodes* are its start point and the end point of every
drawing command (a closing command adds its segment, not a node; a last
node on the first is the same node). A node is a *corner* where
``sodipodi:nodetypes`` says ``c`` (cusp), or, without that attribute, where
the tangents of the segments meeting there differ by more than
:data:`SMOOTH_SINE` (Inkscape's ``s``, ``z`` and ``a`` nodes and collinear
handles are smooth).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Subpath", "subpaths", "path_data"]

# Handles this close to collinear (|sin| of their angle) make a smooth node:
# path data written to 6 significant digits keep smooth handles within ~1e-5.
SMOOTH_SINE = 1e-3


@dataclass
class Subpath:
    """One subpath in the coordinates it was read in: ``nodes`` (n, 2),
    ``corner`` (n,) booleans, ``cubics`` (m, 4, 2) control points of the
    drawn curve (arcs and lines raised exactly or within 1e-7 of the size),
    ``closed``."""

    nodes: np.ndarray
    corner: np.ndarray
    cubics: np.ndarray
    closed: bool


def _direction(v: np.ndarray) -> np.ndarray | None:
    n = float(np.hypot(*v))
    return v / n if n > 0 else None


def _tangents(cubic: np.ndarray) -> tuple[np.ndarray | None, np.ndarray | None]:
    """The unit tangents where ``cubic`` starts and ends (a handle on its
    node falls back to the next control point)."""
    start = next((d for d in (_direction(cubic[k] - cubic[0]) for k in (1, 2, 3)) if d is not None), None)
    end = next((d for d in (_direction(cubic[3] - cubic[k]) for k in (2, 1, 0)) if d is not None), None)
    return start, end


def _raw_subpaths(path) -> list[tuple[np.ndarray, list[list[np.ndarray]], bool]]:
    """Each subpath as its start point, one list of cubics per drawing
    command, and whether it is closed; ``path`` an ``inkex.Path``."""
    out: list[tuple[np.ndarray, list[list[np.ndarray]], bool]] = []
    for seg in path.to_absolute().proxy_iterator():
        letter = seg.letter.upper()
        if letter == "M":
            out.append((np.array(seg.end_point, float), [], False))
            continue
        if not out:
            continue
        start, commands, _ = out[-1]
        if letter == "Z":
            end = np.array(seg.previous_end_point, float)
            if commands and not np.array_equal(start, end):
                commands.append([np.array([end, end + (start - end) / 3, end + 2 * (start - end) / 3, start])])
            out[-1] = (start, commands, True)
            continue
        cubics = []
        prev = np.array(seg.previous_end_point, float)
        for curve in seg.to_curves():
            pts = np.array(curve.args, float).reshape(3, 2)
            cubics.append(np.vstack([prev, pts]))
            prev = pts[2]
        commands.append(cubics)
    return out


def subpaths(path, nodetypes: str | None = None) -> list[Subpath]:
    """The subpaths of ``path`` (an ``inkex.Path``) with their nodes and
    corners; ``nodetypes`` is the element's ``sodipodi:nodetypes`` (one
    letter per node, a closed subpath repeating its first), used where its
    length matches. A subpath of a move alone has one node and no cubic."""
    found = []
    for start, commands, closed in _raw_subpaths(path):
        cubics = np.array([c for cmd in commands for c in cmd], float).reshape(-1, 4, 2)
        nodes = [start] + [cmd[-1][3] for cmd in commands]
        ins: list[np.ndarray | None] = [None, *(_tangents(cmd[-1])[1] for cmd in commands)]
        outs: list[np.ndarray | None] = [*(_tangents(cmd[0])[0] for cmd in commands), None]
        if closed and len(nodes) > 1 and np.array_equal(nodes[-1], nodes[0]):
            nodes.pop()
            ins[0] = ins.pop()
            outs.pop()
        corner = []
        for a, b in zip(ins, outs):
            smooth = a is not None and b is not None and abs(a[0] * b[1] - a[1] * b[0]) < SMOOTH_SINE and a @ b > 0
            corner.append(not smooth)
        found.append(Subpath(np.array(nodes, float), np.array(corner, bool), cubics, closed))
    if nodetypes:
        letters = nodetypes.strip()
        if len(letters) == sum(len(s.nodes) + s.closed for s in found):
            at = 0
            for s in found:
                s.corner = np.array([t == "c" for t in letters[at : at + len(s.nodes)]], bool)
                at += len(s.nodes) + s.closed
    return found


def path_data(pieces: list[tuple[np.ndarray, bool]]) -> str:
    """SVG path data for chains of cubics ``(m, 4, 2)``, each closed with
    ``Z`` where its flag says so; coordinates to 12 significant digits."""
    parts = []
    for cubics, closed in pieces:
        f = lambda p: f"{p[0]:.12g},{p[1]:.12g}"
        parts.append("M " + f(cubics[0][0]))
        parts.append("C " + " ".join(" ".join(f(p) for p in c[1:]) for c in cubics))
        if closed:
            parts.append("Z")
    return " ".join(parts)
