"""Cubic Bézier chains sampled by the Bernstein form, independently of the
package: the tests' reading of every Bézier output."""

import numpy as np


def points(cubics, n: int = 64) -> np.ndarray:
    """``n`` points on each cubic of ``cubics`` ((m, 4, 2) control
    points), in order along the chain: an (m·n, 2) array."""
    c = np.asarray(cubics, float)[:, None]
    t = np.linspace(0, 1, n)[None, :, None]
    mt = 1 - t
    b = mt**3 * c[..., 0, :] + 3 * mt**2 * t * c[..., 1, :] + 3 * mt * t**2 * c[..., 2, :] + t**3 * c[..., 3, :]
    return b.reshape(-1, 2)
