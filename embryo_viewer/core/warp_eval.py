"""Fast repeated evaluation of a fitted W'(t) on one fixed set of points.

:class:`WarpEvaluator` gives the same result as ``Composite.apply(V, t)`` (to
rounding) with less work per frame, for the slider and for the criterion:

- the points are kept as a (3, n) array, so each coordinate is contiguous;
- consecutive linear maps (the affine stage, a frame's to-world map and the
  next frame's to-local map) are fused into one 3 x 3 map and offset, applied
  with one matrix product;
- the bend uses two transcendental calls (sin and cos of phi / 2) in the form
  ``x' = x cos(phi) + 2 sin^2(phi / 2) / k_t``, ``y' = sin(phi) / k_t - x sin(phi)``,
  which equals the curvature form of :class:`~embryo_viewer.core.deform.Bend`
  and has no cancellation as ``k_t -> 0``.
"""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.deform import Bend, Composite, PolarAffine, Twist

__all__ = ["WarpEvaluator"]


class WarpEvaluator:
    """Evaluate ``warp`` at any ``t`` on the fixed points ``V`` (n, 3) float64."""

    def __init__(self, warp: Composite, V: np.ndarray) -> None:
        self.warp = warp
        self.V = np.asarray(V, dtype=np.float64)
        self._cols = np.ascontiguousarray(self.V.T)  # (3, n)
        n = self.V.shape[0]
        self._buf = np.empty((3, n))
        self._tmp = [np.empty(n) for _ in range(4)]

    def _linear(self, src: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        out = np.matmul(a, src, out=self._buf if src is not self._buf else None)
        out += b[:, None]
        return out

    def _twist(self, loc: np.ndarray, rate: float) -> None:
        ang, c, s, tmp = self._tmp
        np.multiply(loc[1], rate, out=ang)
        np.cos(ang, out=c)
        np.sin(ang, out=s)
        x, z = loc[0], loc[2]
        np.multiply(x, c, out=tmp)  # x' = x c + z s
        np.multiply(z, s, out=ang)
        tmp += ang
        np.multiply(z, c, out=ang)  # z' = z c - x s
        np.multiply(x, s, out=c)
        ang -= c
        x[...] = tmp
        z[...] = ang

    def _bend(self, loc: np.ndarray, kt: float) -> None:
        half, sh, ch, tmp = self._tmp
        x, y = loc[0], loc[1]
        np.multiply(y, 0.5 * kt, out=half)
        np.sin(half, out=sh)
        np.cos(half, out=ch)
        np.multiply(sh, ch, out=ch)
        ch *= 2.0  # ch := sin(phi)
        np.multiply(sh, sh, out=sh)  # sh := sin^2(phi / 2)
        # x' = x (1 - 2 sh) + 2 sh / kt
        np.multiply(x, sh, out=tmp)
        tmp *= -2.0
        tmp += x
        np.multiply(sh, 2.0 / kt, out=half)
        tmp += half
        # y' = sin(phi) / kt - x sin(phi)
        np.multiply(x, ch, out=half)
        np.multiply(ch, 1.0 / kt, out=y)
        y -= half
        x[...] = tmp

    def __call__(self, t: float) -> np.ndarray:
        """(n, 3) float64 positions ``W'(t) V`` (a new array)."""
        t = float(t)
        if t == 0.0:
            return np.array(self.V)
        a = np.eye(3)
        b = np.zeros(3)
        cur = self._cols
        for step in self.warp.steps:
            if isinstance(step, PolarAffine):
                lin = step.linear_at(t)
                off = step.centre + t * step.translation - lin @ step.centre
                a, b = lin @ a, lin @ b + off
                continue
            assert isinstance(step, (Twist, Bend))
            amount = step.theta * t if isinstance(step, Twist) else step.curvature * t
            if amount == 0.0:
                continue
            m, o = step.frame.matrix, step.frame.origin
            # to local: M^T (p - o), fused with what is pending
            a, b = m.T @ a, m.T @ (b - o)
            cur = self._linear(cur, a, b)
            if isinstance(step, Twist):
                self._twist(cur, amount)
            else:
                self._bend(cur, amount)
            a, b = m, o.copy()  # to world, pending
        out = np.empty_like(self.V)
        np.matmul(cur.T, a.T, out=out)
        out += b
        return out
