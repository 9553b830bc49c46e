"""The one forward model of the paper's basic deformations (METHOD.md §4), and its inverse.

Every place that moves points by a basic deformation goes through these kernels: the
fit (batched over parameter sets), :mod:`~embryo_viewer.core.warp.deform` (``apply``,
``invert``) and the fast :class:`~embryo_viewer.core.warp.warp_eval.WarpEvaluator`. The
kernels work on coordinate components, so that any layout can call them: ``x``,
``y``, ``z`` are arrays of one shape (points along the last axis, or a (3, n) array's
rows), the rate or curvature broadcasts against them.

Bend, in its frame, with ``phi = k y``, ``s = sin(phi / 2)``, ``c = cos(phi / 2)`` and
``q = sinc(phi / 2) = s / (phi / 2)`` (1 at 0)::

    x' = x (1 - 2 s^2) + y s q        (= x cos(phi) + (1 - cos(phi)) / k)
    y' = y c q - 2 x s c              (= sin(phi) / k - x sin(phi))

the paper's ``x' = r/t + (x - r/t) cos(y t / r)``, ``y' = -(x - r/t) sin(y t / r)``
with ``k = t / r``, exact at ``k = 0`` and free of cancellation as ``k -> 0``.
Its inverse holds where the point lies on the near side of the axis (``1 - k x > 0``)
and the bend sweeps less than half a turn (``|k y| < pi``), which the fit's bounds keep.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "bend_xy",
    "bend_xy_inverse",
    "rodrigues",
    "skew",
    "twist_xz",
]

#: [k]x from k (3,): the rows of the flattened 3x3 matrix as entries of k, and their signs
_CROSS_IDX = np.array([0, 2, 1, 2, 0, 0, 1, 0, 0])
_CROSS_SIGN = np.array([0.0, -1.0, 1.0, 1.0, 0.0, -1.0, -1.0, 1.0, 0.0])


def skew(k: np.ndarray) -> np.ndarray:
    """Vectors (m, 3) float64 -> their cross-product matrices [k]x (m, 3, 3)."""
    k = np.asarray(k, dtype=np.float64).reshape(-1, 3)
    return (k[:, _CROSS_IDX] * _CROSS_SIGN).reshape(-1, 3, 3)


def rodrigues(r: np.ndarray) -> np.ndarray:
    """Rotation vectors (..., 3) float64 -> rotation matrices (..., 3, 3) (exact identity at 0)."""
    r = np.asarray(r, dtype=np.float64)
    flat = r.reshape(-1, 3)
    theta = np.sqrt(np.einsum("bi,bi->b", flat, flat))
    safe = np.where(theta > 0.0, theta, 1.0)
    k = flat / safe[:, None]
    s, c = np.sin(theta), np.cos(theta)
    # R = c I + s [k]x + (1 - c) k k^T
    cross = skew(s[:, None] * k)
    out = (1.0 - c)[:, None, None] * (k[:, :, None] * k[:, None, :]) + cross
    out += c[:, None, None] * np.eye(3)
    return out.reshape(*r.shape[:-1], 3, 3)


def twist_xz(
    x: np.ndarray, y: np.ndarray, z: np.ndarray, rate: float | np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The twist about the local y axis by ``rate * y`` radians: new ``(x, z)``.

    ``x' = x cos(a) + z sin(a)``, ``z' = z cos(a) - x sin(a)``, ``a = rate y``; the
    inverse is the same call with ``-rate`` (y does not move).
    """
    ang = y * rate
    c, s = np.cos(ang), np.sin(ang)
    return x * c + z * s, z * c - x * s


def _half_angle(y: np.ndarray, k: float | np.ndarray) -> tuple[np.ndarray, ...]:
    half = 0.5 * (y * k)
    s, c = np.sin(half), np.cos(half)
    q = np.divide(s, half, out=np.ones(np.shape(half)), where=half != 0.0)
    return s, c, q


def bend_xy(x: np.ndarray, y: np.ndarray, k: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The bend of curvature ``k`` (1 / model units) in the local x-y plane: new ``(x, y)``.

    z does not move. ``k`` broadcasts against ``x`` and ``y`` (a fit's batch of
    curvatures, say).
    """
    s, c, q = _half_angle(y, k)
    sq = s * q
    return x * (1.0 - 2.0 * s * s) + y * sq, y * (c * q) - 2.0 * x * (s * c)


def bend_xy_inverse(
    x: np.ndarray, y: np.ndarray, k: float | np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The point ``(x, y)`` that :func:`bend_xy` takes to the given one.

    With ``A = 1 - k x'``, ``B = k y'``: the distance to the axis is
    ``rho = hypot(A, B) / |k|`` and the angle ``phi = atan2(B, A)``, so
    ``y = phi / k`` and ``x = (2 x' - k (x'^2 + y'^2)) / (1 + hypot(A, B))``
    (the form of ``(1 - hypot(A, B)) / k`` without cancellation).
    """
    a = 1.0 - k * x
    b = k * y
    h = np.hypot(a, b)
    phi = np.arctan2(b, a)
    ratio = np.divide(phi, b, out=np.zeros(np.shape(b)), where=b != 0.0)
    ratio = np.where(b != 0.0, ratio, 1.0 / np.where(a != 0.0, a, 1.0))
    return (2.0 * x - k * (x * x + y * y)) / (1.0 + h), y * ratio
