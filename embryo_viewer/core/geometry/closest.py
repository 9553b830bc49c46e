"""Closest points on a triangle mesh (landmark snapping).

Exact point-triangle distance (Ericson, Real-Time Collision Detection §5.1.5),
vectorised over the faces that can hold the closest point of each query: a face
whose bounding sphere (about its centroid) is farther than the nearest vertex cannot,
so only the faces of the spheres within that distance are measured (found with a
k-d tree of the centroids). The result is the one of measuring every face.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

__all__ = ["barycentric", "closest_points"]


def _closest_on_triangles(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Closest point to ``p`` (3,) on each triangle (a, b, c each (m, 3)) -> (m, 3)."""
    return _closest_on_triangles_batch(p, a, b, c)


def _closest_on_triangles_batch(
    p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray
) -> np.ndarray:
    """Closest point of ``p`` ((3,) or (m, 3), row by row) on triangles a, b, c (m, 3) -> (m, 3)."""
    ab, ac, ap = b - a, c - a, p - a
    d1 = np.einsum("ij,ij->i", ab, ap)
    d2 = np.einsum("ij,ij->i", ac, ap)
    bp = p - b
    d3 = np.einsum("ij,ij->i", ab, bp)
    d4 = np.einsum("ij,ij->i", ac, bp)
    cp = p - c
    d5 = np.einsum("ij,ij->i", ab, cp)
    d6 = np.einsum("ij,ij->i", ac, cp)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2

    def ratio(num: np.ndarray, den: np.ndarray) -> np.ndarray:
        """num / den, 0 where den is 0 (where it is used, num is 0 then too)."""
        return np.divide(num, den, out=np.zeros_like(num), where=den != 0)

    # the region of each row, later ones taking precedence as in Ericson's order; then
    # each row's point by its region's formula, computed on those rows only
    region = np.zeros(len(d1), dtype=np.int8)
    region[(va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0)] = 1  # edge bc
    region[(vb <= 0) & (d2 >= 0) & (d6 <= 0)] = 2  # edge ac
    region[(d6 >= 0) & (d5 <= d6)] = 3  # corner c
    region[(vc <= 0) & (d1 >= 0) & (d3 <= 0)] = 4  # edge ab
    region[(d3 >= 0) & (d4 <= d3)] = 5  # corner b
    region[(d1 <= 0) & (d2 <= 0)] = 6  # corner a
    out = np.empty_like(ab)
    i = np.flatnonzero(region == 0)  # inside the face
    if len(i):
        denom = va[i] + vb[i] + vc[i]
        v, w = ratio(vb[i], denom), ratio(vc[i], denom)
        out[i] = a[i] + ab[i] * v[:, None] + ac[i] * w[:, None]
    i = np.flatnonzero(region == 1)
    if len(i):
        e43, e56 = d4[i] - d3[i], d5[i] - d6[i]
        out[i] = b[i] + (c[i] - b[i]) * ratio(e43, e43 + e56)[:, None]
    i = np.flatnonzero(region == 2)
    if len(i):
        out[i] = a[i] + ac[i] * ratio(d2[i], d2[i] - d6[i])[:, None]
    i = np.flatnonzero(region == 4)
    if len(i):
        out[i] = a[i] + ab[i] * ratio(d1[i], d1[i] - d3[i])[:, None]
    for r, corner in ((3, c), (5, b), (6, a)):
        i = np.flatnonzero(region == r)
        out[i] = corner[i]
    return out


def closest_points(
    V: np.ndarray, F: np.ndarray, points: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closest surface points of the mesh (V (n, 3), F (m, 3)) to ``points`` (k, 3).

    Returns:
        closest: (k, 3) float64 points on the surface.
        face: (k,) int64 index of the face each lies on.
        distance: (k,) float64 distances from the query points.
    """
    pts = np.atleast_2d(np.asarray(points, dtype=np.float64))
    V = np.asarray(V, dtype=np.float64)
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    closest = np.empty_like(pts)
    face = np.empty(len(pts), dtype=np.int64)
    dist = np.empty(len(pts))
    if len(pts) == 0:
        return closest, face, dist
    centroid = (a + b + c) / 3.0
    radius = np.sqrt(
        np.max([np.einsum("ij,ij->i", x - centroid, x - centroid) for x in (a, b, c)], axis=0)
    )
    used = np.unique(F)
    nearest_vertex, _ = cKDTree(V[used]).query(pts)
    tree = cKDTree(centroid)
    reach = float(radius.max())
    # a margin for the rounding of the bound (a point on a vertex is on all its faces:
    # every one of them must be measured for the lowest index to win the tie)
    margin = 1e-9 * float(np.linalg.norm(np.ptp(V[used], axis=0))) + 1e-300
    for i, p in enumerate(pts):  # the few query points; vectorised over the faces near each
        bound = nearest_vertex[i] + margin
        near = np.array(tree.query_ball_point(p, bound + reach + margin), dtype=np.int64)
        near = np.sort(near[np.linalg.norm(centroid[near] - p, axis=1) - radius[near] <= bound])
        q = _closest_on_triangles(p, a[near], b[near], c[near])
        d2 = np.einsum("ij,ij->i", q - p, q - p)
        j = int(np.argmin(d2))
        closest[i], face[i], dist[i] = q[j], near[j], np.sqrt(d2[j])
    return closest, face, dist


def barycentric(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Barycentric coordinates (k, 3) of points ``p`` (k, 3) in triangles a, b, c (each (k, 3)).

    Exact for points in the triangles' planes; a degenerate triangle gives its first corner.
    """
    v0, v1, v2 = b - a, c - a, p - a
    d00 = np.einsum("ij,ij->i", v0, v0)
    d01 = np.einsum("ij,ij->i", v0, v1)
    d11 = np.einsum("ij,ij->i", v1, v1)
    d20 = np.einsum("ij,ij->i", v2, v0)
    d21 = np.einsum("ij,ij->i", v2, v1)
    den = d00 * d11 - d01 * d01
    den = np.where(den != 0, den, 1.0)
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    return np.column_stack([1.0 - v - w, v, w])
