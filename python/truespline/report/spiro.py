"""libspiro (Debian's ``libspiro1``, Levien's C library as FontForge and
Inkscape ship it) through ctypes: the Spiro curve through knots and its
bending energy, the peer the spline is compared with (the report's spline
section, tests/test_spline_spiro.py, bench/spline_vs_spiro.py). Written here
because no Python package exposes libspiro's solved segments.

A solved Spiro segment is a polynomial spiral of unit length with
``θ(t) = k0 t + k1 t²/2 + k2 t³/6 + k3 t⁴/24``, ``t ∈ [−½, ½]`` (``ks`` of
``spiro_seg``), scaled to its chord ``seg_ch``: its length is
``L = seg_ch / |∫ e^{iθ}|`` and ``∫κ² ds = (1/L)∫κ_unit(t)² dt`` with
``κ_unit = θ'``. Both integrals by Gauss–Legendre quadrature (degree 64:
the integrands are smooth, exact to rounding here)."""

from __future__ import annotations

import ctypes
import ctypes.util

import numpy as np

_NAME = ctypes.util.find_library("spiro") or "libspiro.so.1"


class _CP(ctypes.Structure):
    _fields_ = [("x", ctypes.c_double), ("y", ctypes.c_double), ("ty", ctypes.c_char)]


class _Seg(ctypes.Structure):
    _fields_ = [
        ("x", ctypes.c_double),
        ("y", ctypes.c_double),
        ("ty", ctypes.c_char),
        ("bend_th", ctypes.c_double),
        ("ks", ctypes.c_double * 4),
        ("seg_ch", ctypes.c_double),
        ("seg_th", ctypes.c_double),
        ("l", ctypes.c_double),
    ]


def library():
    """The loaded libspiro, or None where it is not installed."""
    try:
        lib = ctypes.CDLL(_NAME)
    except OSError:
        return None
    lib.run_spiro.restype = ctypes.POINTER(_Seg)
    lib.run_spiro.argtypes = [ctypes.POINTER(_CP), ctypes.c_int]
    lib.free_spiro.argtypes = [ctypes.POINTER(_Seg)]
    return lib


_T, _W = np.polynomial.legendre.leggauss(64)
_T, _W = _T / 2, _W / 2  # on [−½, ½]


def segments(points, closed: bool, kind: bytes = b"c"):
    """Per Spiro segment ``(ks, seg_ch, L, ∫κ²)``; every knot of type
    ``kind`` (``b"c"``: G2, as the elastic spline; ``b"o"``: Spiro's G4),
    open ends '{' … '}'."""
    lib = library()
    if lib is None:
        raise RuntimeError("libspiro is not installed: install Debian's libspiro1 (`make libspiro`)")
    n = len(points)
    types = [kind] * n if closed else [b"{"] + [kind] * (n - 2) + [b"}"]
    cps = (_CP * n)(*[_CP(float(x), float(y), t) for (x, y), t in zip(points, types)])
    seg = lib.run_spiro(cps, n)
    if not seg:
        raise RuntimeError("libspiro did not converge")
    out = []
    try:
        for i in range(n if closed else n - 1):
            k = np.array(seg[i].ks[:])
            theta = k[0] * _T + k[1] * _T**2 / 2 + k[2] * _T**3 / 6 + k[3] * _T**4 / 24
            kappa = k[0] + k[1] * _T + k[2] * _T**2 / 2 + k[3] * _T**3 / 6
            chord_unit = abs(np.sum(_W * np.exp(1j * theta)))
            length = seg[i].seg_ch / chord_unit
            out.append((k, seg[i].seg_ch, length, np.sum(_W * kappa**2) / length))
    finally:
        lib.free_spiro(seg)
    return out


def energy(points, closed: bool, kind: bytes = b"c") -> tuple[float, float]:
    """``(∫κ² ds, L)`` of the Spiro curve through ``points``."""
    segs = segments(points, closed, kind)
    return sum(s[3] for s in segs), sum(s[2] for s in segs)


def kappa_ends(points, closed: bool, kind: bytes = b"c") -> list[tuple[float, float]]:
    """Curvature at the start and end of each Spiro segment."""
    out = []
    for k, _, length, _ in segments(points, closed, kind):
        at = lambda t: k[0] + k[1] * t + k[2] * t**2 / 2 + k[3] * t**3 / 6  # noqa: E731
        out.append((at(-0.5) / length, at(0.5) / length))
    return out
