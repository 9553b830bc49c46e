"""Self-intersection test of a triangle mesh.

Candidate pairs come from a k-d tree on face centroids; pairs that share a
vertex are skipped (they touch by construction); every remaining pair is
tested exactly with segment-triangle intersections (an edge of one crossing
the other), vectorised over all pairs.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

__all__ = ["self_intersecting_pairs"]


def _segments_hit_triangles(
    p0: np.ndarray, p1: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray, eps: float
) -> np.ndarray:
    """Möller-Trumbore over rows: does segment p0-p1 cross triangle abc? (k,) bool."""
    d = p1 - p0
    e1, e2 = b - a, c - a
    h = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, h)
    ok = np.abs(det) > eps
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = p0 - a
    u = inv * np.einsum("ij,ij->i", s, h)
    q = np.cross(s, e1)
    v = inv * np.einsum("ij,ij->i", d, q)
    t = inv * np.einsum("ij,ij->i", e2, q)
    return ok & (u > 1e-9) & (v > 1e-9) & (u + v < 1 - 1e-9) & (t > 1e-9) & (t < 1 - 1e-9)


def self_intersecting_pairs(V: np.ndarray, F: np.ndarray, chunk: int = 200_000) -> np.ndarray:
    """Pairs of faces (p, 2) int64 of the mesh (V (n, 3), F (m, 3)) that cross each other."""
    tri = V[F]
    cen = tri.mean(axis=1)
    rad = np.max(np.linalg.norm(tri - cen[:, None, :], axis=2), axis=1)
    pairs = cKDTree(cen).query_pairs(2.0 * float(rad.max()), output_type="ndarray")
    if len(pairs) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    fa, fb = F[pairs[:, 0]], F[pairs[:, 1]]
    shares = (fa[:, :, None] == fb[:, None, :]).any(axis=(1, 2))
    near = (
        np.linalg.norm(cen[pairs[:, 0]] - cen[pairs[:, 1]], axis=1)
        <= rad[pairs[:, 0]] + rad[pairs[:, 1]]
    )
    pairs = pairs[~shares & near]
    eps = 1e-14 * float(np.abs(V).max() + 1.0) ** 2
    hits = []
    for start in range(0, len(pairs), chunk):
        pr = pairs[start : start + chunk]
        ta, tb = tri[pr[:, 0]], tri[pr[:, 1]]
        hit = np.zeros(len(pr), dtype=bool)
        for x, y in ((ta, tb), (tb, ta)):
            for i, j in ((0, 1), (1, 2), (2, 0)):
                hit |= _segments_hit_triangles(x[:, i], x[:, j], y[:, 0], y[:, 1], y[:, 2], eps)
        hits.append(pr[hit])
    return np.concatenate(hits).astype(np.int64)
