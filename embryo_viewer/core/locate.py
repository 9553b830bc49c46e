"""Point location in a planar triangulation, and fast closest points on a surface.

:class:`TriangleLocator` buckets the triangles of a 2D mesh on a uniform grid;
a query tests only the triangles of its cell (vectorised over all queries).
A point outside every triangle (just outside a polygonal boundary) is clamped
to the nearest point of the nearest triangle.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

__all__ = ["TriangleLocator", "closest_points_fast"]


def _barycentric_2d(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    v0, v1, v2 = b - a, c - a, p - a
    den = v0[:, 0] * v1[:, 1] - v1[:, 0] * v0[:, 1]
    den = np.where(np.abs(den) > 0, den, 1e-300)
    v = (v2[:, 0] * v1[:, 1] - v1[:, 0] * v2[:, 1]) / den
    w = (v0[:, 0] * v2[:, 1] - v2[:, 0] * v0[:, 1]) / den
    return np.column_stack([1.0 - v - w, v, w])


class TriangleLocator:
    """Locate points in the triangles ``F`` (m, 3) of plane positions ``U`` (n, 2)."""

    def __init__(self, U: np.ndarray, F: np.ndarray, cells: int | None = None) -> None:
        self.U = np.asarray(U, dtype=np.float64)
        self.F = np.asarray(F, dtype=np.int64)
        tri = self.U[self.F]
        self.lo = tri.min(axis=(0, 1)) - 1e-9
        self.hi = tri.max(axis=(0, 1)) + 1e-9
        g = cells or max(int(np.sqrt(len(F) / 2)), 1)
        self.g = g
        size = (self.hi - self.lo) / g
        self.size = size
        tmin = np.floor((tri.min(axis=1) - self.lo) / size).astype(np.int64).clip(0, g - 1)
        tmax = np.floor((tri.max(axis=1) - self.lo) / size).astype(np.int64).clip(0, g - 1)
        # every (cell, triangle) pair, built without a per-triangle loop
        nx = tmax[:, 0] - tmin[:, 0] + 1
        ny = tmax[:, 1] - tmin[:, 1] + 1
        count = nx * ny
        tri_id = np.repeat(np.arange(len(F)), count)
        offset = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
        cx = tmin[tri_id, 0] + offset % nx[tri_id]
        cy = tmin[tri_id, 1] + offset // nx[tri_id]
        cell = cx * g + cy
        order = np.argsort(cell, kind="stable")
        self._tri = tri_id[order]
        self._start = np.searchsorted(cell[order], np.arange(g * g + 1))
        self._centroids = cKDTree(tri.mean(axis=1))

    def locate(self, P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Triangle (k,) int64 and barycentric coordinates (k, 3) of each point of ``P`` (k, 2)."""
        P = np.asarray(P, dtype=np.float64)
        k = len(P)
        c = np.floor((P - self.lo) / self.size).astype(np.int64).clip(0, self.g - 1)
        cell = c[:, 0] * self.g + c[:, 1]
        s, e = self._start[cell], self._start[cell + 1]
        n = e - s
        q = np.repeat(np.arange(k), n)
        cand = self._tri[np.repeat(s, n) + (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n))]
        tri = self.U[self.F[cand]]
        bary = _barycentric_2d(P[q], tri[:, 0], tri[:, 1], tri[:, 2])
        inside = bary.min(axis=1) >= -1e-12
        face = np.full(k, -1, dtype=np.int64)
        out_bary = np.zeros((k, 3))
        # the first containing triangle of each point
        hit_q, first = np.unique(q[inside], return_index=True)
        face[hit_q] = cand[inside][first]
        out_bary[hit_q] = bary[inside][first]
        missing = np.flatnonzero(face < 0)
        if len(missing):
            face[missing], out_bary[missing] = self._clamp(P[missing])
        return face, out_bary

    def _clamp(self, P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Nearest point on the nearest of a few triangles, for points outside all of them."""
        _, near = self._centroids.query(P, k=min(8, len(self.F)))
        near = near.reshape(len(P), -1)
        best_face = np.zeros(len(P), dtype=np.int64)
        best_bary = np.zeros((len(P), 3))
        best_d = np.full(len(P), np.inf)
        for j in range(near.shape[1]):
            f = near[:, j]
            tri = self.U[self.F[f]]
            bary = _barycentric_2d(P, tri[:, 0], tri[:, 1], tri[:, 2]).clip(0.0, None)
            bary /= bary.sum(axis=1, keepdims=True)
            q = np.einsum("ij,ijk->ik", bary, tri)
            d = np.linalg.norm(q - P, axis=1)
            better = d < best_d
            best_face[better], best_bary[better], best_d[better] = (
                f[better],
                bary[better],
                d[better],
            )
        return best_face, best_bary


def closest_points_fast(
    V: np.ndarray, F: np.ndarray, points: np.ndarray, k: int = 8, return_face: bool = False
) -> tuple[np.ndarray, ...]:
    """Exact closest surface points for many queries, (q, 3) points and (q,) distances
    (and (q,) int64 faces with ``return_face``).

    A first guess from the ``k`` faces nearest by centroid gives a distance d;
    every face that could hold a closer point has its centroid within
    d + (the largest centroid-to-corner radius), so those are all tested.
    """
    from embryo_viewer.core.closest import _closest_on_triangles_batch

    points = np.asarray(points, dtype=np.float64)
    tri = V[F]
    cen = tri.mean(axis=1)
    rmax = float(np.max(np.linalg.norm(tri - cen[:, None, :], axis=2)))
    tree = cKDTree(cen)
    _, near = tree.query(points, k=min(k, len(F)))
    near = near.reshape(len(points), -1)
    best = np.full(len(points), np.inf)
    out = np.zeros_like(points)
    face = np.zeros(len(points), dtype=np.int64)
    for j in range(near.shape[1]):
        t = tri[near[:, j]]
        q = _closest_on_triangles_batch(points, t[:, 0], t[:, 1], t[:, 2])
        d = np.linalg.norm(q - points, axis=1)
        better = d < best
        out[better], best[better], face[better] = q[better], d[better], near[better, j]
    cand = tree.query_ball_point(points, best + rmax)
    counts = np.fromiter((len(c) for c in cand), dtype=np.int64, count=len(points))
    qi = np.repeat(np.arange(len(points)), counts)
    fi = np.fromiter((f for c in cand for f in c), dtype=np.int64, count=int(counts.sum()))
    for s0 in range(0, len(qi), 500_000):
        qq, ff = qi[s0 : s0 + 500_000], fi[s0 : s0 + 500_000]
        t = tri[ff]
        q = _closest_on_triangles_batch(points[qq], t[:, 0], t[:, 1], t[:, 2])
        d = np.linalg.norm(q - points[qq], axis=1)
        order = np.lexsort((d, qq))
        first = np.unique(qq[order], return_index=True)[1]
        sel = order[first]
        idx = qq[sel]
        better = d[sel] < best[idx]
        out[idx[better]], best[idx[better]] = q[sel][better], d[sel][better]
        face[idx[better]] = ff[sel][better]
    if return_face:
        return out, best, face
    return out, best
