"""Fast repeated evaluation of a fitted W'(t) on one fixed set of points.

:class:`WarpEvaluator` gives the same result as ``Composite.apply(V, t)`` (to
rounding) with less work per frame, for the slider and for the criterion:

- the points are kept as a (3, n) array, so each coordinate is contiguous;
- consecutive linear maps (the affine stage, a frame's to-world map and the
  next frame's to-local map) are fused into one 3 x 3 map and offset, applied
  with one matrix product;
- :meth:`WarpEvaluator.frames` evaluates many t in one pass (the criterion's steps),
  each stage's maps stacked over t;
- the twist and the bend are the kernels of :mod:`~embryo_viewer.core.warp.basic`, the
  same formulas as the fit's and ``apply``'s (tested to agree to 1e-12).
"""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.warp.basic import bend_xy, rodrigues, twist_xz
from embryo_viewer.core.warp.deform import Bend, Composite, PolarAffine, Twist

__all__ = ["WarpEvaluator"]


class WarpEvaluator:
    """Evaluate ``warp`` at any ``t`` on the fixed points ``V`` (n, 3) float64."""

    def __init__(self, warp: Composite, V: np.ndarray) -> None:
        self.warp = warp
        self.V = np.asarray(V, dtype=np.float64)
        self._cols = np.ascontiguousarray(self.V.T)  # (3, n)
        n = self.V.shape[0]
        self._buf = np.empty((3, n))

    def _linear(self, src: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        fits = src is not self._buf and src.shape == self._buf.shape
        out = np.matmul(a, src, out=self._buf if fits else None)
        out += b[:, None]
        return out

    def __call__(self, t: float, points: np.ndarray | None = None) -> np.ndarray:
        """(n, 3) float64 positions ``W'(t) V`` (a new array); ``W'(t) points`` when
        ``points`` (n, 3) are given instead of the fixed ``V``."""
        t = float(t)
        if points is not None:
            points = np.asarray(points, dtype=np.float64)
            if t == 0.0:
                return np.array(points)
            cur = np.ascontiguousarray(points.T)
        else:
            if t == 0.0:
                return np.array(self.V)
            cur = self._cols
        a = np.eye(3)
        b = np.zeros(3)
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
                cur[0], cur[2] = twist_xz(cur[0], cur[1], cur[2], amount)
            else:
                cur[0], cur[1] = bend_xy(cur[0], cur[1], amount)
            a, b = m, o.copy()  # to world, pending
        out = np.empty((cur.shape[1], 3))
        np.matmul(cur.T, a.T, out=out)
        out += b
        return out

    def frames(self, ts: np.ndarray, points: np.ndarray | None = None) -> np.ndarray:
        """(s, n, 3) float64 ``W'(t) V`` at each of ``ts`` (s,); ``W'(t_i) points[i]``
        when ``points`` (s, n, 3) are given. The same values as calling the evaluator
        at each t (to rounding), with the work per stage done for all t at once."""
        ts = np.asarray(ts, dtype=np.float64).reshape(-1)
        if points is None:
            cur = np.broadcast_to(self._cols, (len(ts), *self._cols.shape))
        else:
            cur = np.asarray(points, dtype=np.float64).transpose(0, 2, 1)
        eye = np.broadcast_to(np.eye(3), (len(ts), 3, 3))
        a, b = eye.copy(), np.zeros((len(ts), 3))
        for step in self.warp.steps:
            if isinstance(step, PolarAffine):
                s_t = (1.0 - ts)[:, None, None] * eye + ts[:, None, None] * step.stretch
                lin = rodrigues(ts[:, None] * step.rotvec) @ s_t  # (s, 3, 3)
                off = step.centre + ts[:, None] * step.translation - lin @ step.centre
                a = lin @ a
                b = np.einsum("sij,sj->si", lin, b) + off
                continue
            assert isinstance(step, (Twist, Bend))
            rate = step.theta if isinstance(step, Twist) else step.curvature
            if rate == 0.0:
                continue
            m, o = step.frame.matrix, step.frame.origin
            a, b = m.T @ a, (b - o) @ m  # to local, fused with what is pending
            cur = a @ cur + b[:, :, None]
            amount = (rate * ts)[:, None]
            if isinstance(step, Twist):
                cur[:, 0], cur[:, 2] = twist_xz(cur[:, 0], cur[:, 1], cur[:, 2], amount)
            else:
                cur[:, 0], cur[:, 1] = bend_xy(cur[:, 0], cur[:, 1], amount)
            a, b = np.broadcast_to(m, (len(ts), 3, 3)), np.broadcast_to(o, (len(ts), 3))
        out = (a @ cur + b[:, :, None]).transpose(0, 2, 1)
        return np.ascontiguousarray(out)
