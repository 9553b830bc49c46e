"""Point location in a planar triangulation, and fast closest points on a surface.

:class:`TriangleLocator` tests, for each query, the triangles of a 2D mesh whose
centroids are nearest (vectorised over all queries).
A point outside every triangle (just outside a polygonal boundary) is clamped
to the nearest point of the nearest triangle.
"""

from __future__ import annotations

from itertools import chain

import numpy as np
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

__all__ = [
    "SurfaceProjector",
    "TriangleLocator",
    "closest_faces",
    "closest_points_fast",
    "may_come_within",
    "points_near",
]

#: up to this many point-triangle pairs, :func:`closest_points_fast` tests them all
BRUTE_FORCE_PAIRS = 40_000


def _barycentric_2d(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    v0, v1, v2 = b - a, c - a, p - a
    den = v0[:, 0] * v1[:, 1] - v1[:, 0] * v0[:, 1]
    den = np.where(np.abs(den) > 0, den, 1e-300)
    v = (v2[:, 0] * v1[:, 1] - v1[:, 0] * v2[:, 1]) / den
    w = (v0[:, 0] * v2[:, 1] - v2[:, 0] * v0[:, 1]) / den
    return np.column_stack([1.0 - v - w, v, w])


class TriangleLocator:
    """Locate points in the triangles ``F`` (m, 3) of plane positions ``U`` (n, 2).

    Candidates are the triangles with the nearest centroids (a k-d tree), which
    adapts to triangulations whose density varies by orders of magnitude, as
    harmonic disk maps do (a uniform grid would pile thousands of tiny
    triangles into one cell).
    """

    def __init__(self, U: np.ndarray, F: np.ndarray) -> None:
        self.U = np.asarray(U, dtype=np.float64)
        self.F = np.asarray(F, dtype=np.int64)
        self._centroids = cKDTree(self.U[self.F].mean(axis=1))

    def _first_containing(self, P: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Among the k triangles with the nearest centroids: the first that contains
        each point (-1 where none does) and its barycentric coordinates."""
        k = min(k, len(self.F))
        _, cand = self._centroids.query(P, k=k)
        cand = cand.reshape(len(P), k)
        face = np.full(len(P), -1, dtype=np.int64)
        out = np.zeros((len(P), 3))
        for j in range(k):
            todo = np.flatnonzero(face < 0)
            if len(todo) == 0:
                break
            f = cand[todo, j]
            tri = self.U[self.F[f]]
            bary = _barycentric_2d(P[todo], tri[:, 0], tri[:, 1], tri[:, 2])
            hit = bary.min(axis=1) >= -1e-12
            face[todo[hit]] = f[hit]
            out[todo[hit]] = bary[hit]
        return face, out

    def locate(self, P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Triangle (k,) int64 and barycentric coordinates (k, 3) of each point of ``P`` (k, 2)."""
        P = np.asarray(P, dtype=np.float64)
        face, bary = self._first_containing(P, 8)
        missing = np.flatnonzero(face < 0)
        if len(missing):  # long thin triangles: their centroids can be far from the point
            f2, b2 = self._first_containing(P[missing], 64)
            face[missing], bary[missing] = f2, b2
            missing = missing[f2 < 0]
        if len(missing):
            face[missing], bary[missing] = self._clamp(P[missing])
        return face, bary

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


def _bounding_spheres(tri: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Triangles (m, 3, 3) -> their centroids (m, 3) and centroid-to-corner radii (m,)."""
    cen = tri.mean(axis=1)
    return cen, np.max(np.linalg.norm(tri - cen[:, None, :], axis=2), axis=1)


class SurfaceProjector:
    """Exact closest points on the surface (V (n, 3), F (m, 3)), its search trees
    built once for many calls of :meth:`closest`.

    A first guess from the ``k`` faces nearest by centroid gives a distance d;
    every face that could hold a closer point has its centroid within d + its
    centroid-to-corner radius, so those are all tested: the faces up to twice the
    median radius are looked up against the largest radius among them, the rest
    against theirs, and each is tested only if its own radius lets it be nearer.
    """

    def __init__(self, V: np.ndarray, F: np.ndarray, k: int = 3) -> None:
        self.tri = np.asarray(V, dtype=np.float64)[F]
        self.centroids, self.radius = _bounding_spheres(self.tri)
        cen = self.centroids
        self.k = min(k, len(F))
        self.tree = cKDTree(cen)
        self.margin = 1e-9 * float(self.radius.max()) if len(F) else 0.0
        split = 2.0 * float(np.median(self.radius))
        # faces grouped by radius: a few large ones would widen every query
        self.groups = []
        for group in (np.flatnonzero(self.radius <= split), np.flatnonzero(self.radius > split)):
            if len(group):
                self.groups.append((group, cKDTree(cen[group]), float(self.radius[group].max())))

    def faces_within(self, points: np.ndarray, bound: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The pairs (point, face), (p,) int64 each, of ``points`` (q, 3) and the faces
        that may hold a point within ``bound`` (q,) of them: those whose centroid lies
        within the bound plus their centroid-to-corner radius (a rounding margin more,
        so that every face that could tie is kept); of both groups in one batch."""
        rows = np.arange(len(points))
        qis, fis = [], []
        for group, gtree, rmax in self.groups:
            cand = gtree.query_ball_point(points, bound + rmax)
            counts = np.fromiter((len(c) for c in cand), dtype=np.int64, count=len(points))
            qis.append(np.repeat(rows, counts))
            fis.append(
                group[
                    np.fromiter(chain.from_iterable(cand), dtype=np.int64, count=int(counts.sum()))
                ]
            )
        qi, fi = np.concatenate(qis), np.concatenate(fis)
        # only the faces whose own bound (centroid distance less radius) lets them be
        # that near (the ball used the group's largest radius)
        low = np.linalg.norm(points[qi] - self.centroids[fi], axis=1) - self.radius[fi]
        keep = low <= bound[qi] * (1.0 + 1e-9) + self.margin
        return qi[keep], fi[keep]

    def closest(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Closest points (q, 3), distances (q,) and faces (q,) int64 of ``points`` (q, 3)."""
        from embryo_viewer.core.geometry.closest import _closest_on_triangles_batch

        points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        tri = self.tri
        best = np.full(len(points), np.inf)
        out = np.zeros_like(points)
        face = np.zeros(len(points), dtype=np.int64)
        if len(points) == 0:
            return out, best, face
        _, near = self.tree.query(points, k=self.k)
        near = near.reshape(len(points), -1)
        # the first guess: the nearest of the k faces nearest by centroid (all in one batch)
        rep = np.repeat(points, near.shape[1], axis=0)
        t = tri[near.ravel()]
        q = _closest_on_triangles_batch(rep, t[:, 0], t[:, 1], t[:, 2])
        d = np.linalg.norm(q - rep, axis=1).reshape(near.shape)
        rows = np.arange(len(points))
        j = np.argmin(d, axis=1)  # the first of equals, as a scan in order keeps it
        out, best = q.reshape(*near.shape, 3)[rows, j], d[rows, j]
        face = near[rows, j]
        # every face that could be nearer than the guess
        qi, fi = self.faces_within(points, best)
        for s0 in range(0, len(qi), 500_000):
            qq, ff = qi[s0 : s0 + 500_000], fi[s0 : s0 + 500_000]
            t = tri[ff]
            q = _closest_on_triangles_batch(points[qq], t[:, 0], t[:, 1], t[:, 2])
            d = np.linalg.norm(q - points[qq], axis=1)
            order = np.lexsort((d, qq))  # stable: of equals, the first in qq's order
            first = np.unique(qq[order], return_index=True)[1]
            sel = order[first]
            idx = qq[sel]
            better = d[sel] < best[idx]
            out[idx[better]], best[idx[better]] = q[sel][better], d[sel][better]
            face[idx[better]] = ff[sel][better]
        return out, best, face


def closest_points_fast(
    V: np.ndarray, F: np.ndarray, points: np.ndarray, k: int = 3, return_face: bool = False
) -> tuple[np.ndarray, ...]:
    """Exact closest surface points for many queries, (q, 3) points and (q,) distances
    (and (q,) int64 faces with ``return_face``); see :class:`SurfaceProjector`.

    Few points against few faces (a mending step's neighbourhood) are tested all
    against all in one batch, which is cheaper than building the search trees.
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    F = np.asarray(F, dtype=np.int64)
    if 0 < len(F) * len(points) <= BRUTE_FORCE_PAIRS:
        from embryo_viewer.core.geometry.closest import _closest_on_triangles_batch

        tri = np.asarray(V, dtype=np.float64)[F]
        pi = np.repeat(np.arange(len(points)), len(F))
        fi = np.tile(np.arange(len(F)), len(points))
        q = _closest_on_triangles_batch(points[pi], tri[fi, 0], tri[fi, 1], tri[fi, 2])
        d = np.linalg.norm(q - points[pi], axis=1).reshape(len(points), len(F))
        face = np.argmin(d, axis=1)
        rows = np.arange(len(points))
        out, best = q.reshape(len(points), len(F), 3)[rows, face], d[rows, face]
    else:
        out, best, face = SurfaceProjector(V, F, k).closest(points)
    if return_face:
        return out, best, face
    return out, best


def closest_faces(V: np.ndarray, F: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(k,) int64 face nearest each of ``points`` (k, 3), exactly as the brute-force
    :func:`~embryo_viewer.core.geometry.closest.closest_points` picks it (the lowest face index
    among equally near faces, e.g. at a vertex or edge that faces share), but testing
    only the faces that can be nearest: those whose centroid lies within the distance
    found by :class:`SurfaceProjector` plus their centroid-to-corner radius."""
    from embryo_viewer.core.geometry.closest import _closest_on_triangles

    points = np.atleast_2d(np.asarray(points, dtype=np.float64))
    if len(points) == 0:
        return np.zeros(0, dtype=np.int64)
    proj = SurfaceProjector(V, F)
    _, dist, _ = proj.closest(points)
    tri, cen, radius = proj.tri, proj.centroids, proj.radius
    margin = 1e-9 * float(np.ptp(V, axis=0).max())  # rounding between the two searches
    # the faces whose centroid is near enough for their group's largest radius (a
    # margin more: the test below decides, in the arithmetic of the brute force)
    near: list[list[np.ndarray]] = [[] for _ in points]
    for group, gtree, rmax in proj.groups:
        for i, hit in enumerate(gtree.query_ball_point(points, dist + 2.0 * margin + rmax)):
            near[i].append(group[np.asarray(hit, dtype=np.int64)])
    out = np.empty(len(points), dtype=np.int64)
    for i, p in enumerate(points):  # a few landmarks
        cand = np.sort(np.concatenate(near[i]))  # in face order
        reach = np.linalg.norm(cen[cand] - p, axis=1) - radius[cand]
        cand = cand[reach <= dist[i] + margin]
        q = _closest_on_triangles(p, tri[cand, 0], tri[cand, 1], tri[cand, 2])
        out[i] = cand[int(np.argmin(np.einsum("ij,ij->i", q - p, q - p)))]
    return out


def points_near(tree: cKDTree, points: np.ndarray, r: float | np.ndarray) -> np.ndarray:
    """(j,) int64 sorted: the indices of ``tree``'s points within ``r`` (a float, or
    (q,) one per point) of any of ``points`` (q, 3)."""
    hits = tree.query_ball_point(points, r)
    return np.unique(np.concatenate([np.asarray(h, dtype=np.int64) for h in hits]))


def may_come_within(
    V: np.ndarray, F: np.ndarray, points: np.ndarray, limit: np.ndarray
) -> np.ndarray:
    """(q,) bool: the ``points`` (q, 3) that may lie within ``limit`` (q,) of a triangle
    ``F`` (m, 3) of ``V``: False only where every triangle's centroid is further than
    ``limit`` plus its centroid-to-corner radius (and a rounding margin), so that the
    point is certainly further than ``limit`` from all of them."""
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    out = np.zeros(len(points), dtype=bool)
    if len(F) == 0 or len(points) == 0:
        return out
    cen, radius = _bounding_spheres(np.asarray(V, dtype=np.float64)[F])
    margin = 1e-9 * (1.0 + float(radius.max()) + float(np.abs(points).max()))
    step = max(1, 1_000_000 // len(F))
    for s0 in range(0, len(points), step):
        d = cdist(points[s0 : s0 + step], cen) - radius[None, :]
        out[s0 : s0 + step] = d.min(axis=1) <= limit[s0 : s0 + step] + margin
    return out
