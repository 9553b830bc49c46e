"""Selecting parts of a mesh from a point on it: brush, fill, nearest edge or vertex.

These are the geometry behind the app's tools (partition brush, eraser, fill,
observed-edge picking); they take a picked surface point and its face and
return face or vertex indices. Lengths are in model units.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse.csgraph import breadth_first_order

from embryo_viewer.core.geometry.mesh import Mesh

__all__ = ["brush_faces", "fill_faces", "nearest_edge", "nearest_vertex"]


def _grow(mesh: Mesh, seed: int, allowed: np.ndarray) -> np.ndarray:
    """Faces reachable from ``seed`` through edge-sharing faces where ``allowed`` (m,) bool."""
    adj = mesh.face_neighbours
    idx = np.flatnonzero(allowed)
    if not allowed[seed]:
        return np.zeros(0, dtype=np.int64)
    sub = adj[idx][:, idx]
    local = int(np.searchsorted(idx, seed))
    order = breadth_first_order(sub, local, directed=False, return_predecessors=False)
    return np.sort(idx[order]).astype(np.int64)


def brush_faces(mesh: Mesh, face: int, point: np.ndarray, radius: float) -> np.ndarray:
    """Faces under a round brush of ``radius`` at ``point`` (3,) on face ``face``.

    A face is under the brush when its centroid is within ``radius`` of the
    point and it is connected to ``face`` through such faces, so the brush never
    jumps across a gap to a nearby but separate part (a neighbouring finger).
    The picked face itself is always included. Returns sorted (k,) int64.
    """
    if not 0 <= face < mesh.n_faces:
        raise IndexError(f"face {face} is out of range (the mesh has {mesh.n_faces} faces)")
    d2 = np.sum((mesh.face_centroids - np.asarray(point, dtype=np.float64)) ** 2, axis=1)
    near = d2 <= radius**2
    near[face] = True
    return _grow(mesh, int(face), near)


def fill_faces(mesh: Mesh, labels: np.ndarray, face: int) -> np.ndarray:
    """The connected region of faces that share the label of ``face`` (labels (m,) int)."""
    if not 0 <= face < mesh.n_faces:
        raise IndexError(f"face {face} is out of range (the mesh has {mesh.n_faces} faces)")
    labels = np.asarray(labels)
    return _grow(mesh, int(face), labels == labels[face])


def nearest_edge(mesh: Mesh, face: int, point: np.ndarray) -> tuple[int, int]:
    """The edge (i, j), i < j, of face ``face`` nearest to ``point`` (3,) on it."""
    tri = mesh.F[face]
    p = np.asarray(point, dtype=np.float64)
    best, best_d = (0, 1), np.inf
    for a, b in ((0, 1), (1, 2), (2, 0)):
        x, y = mesh.V[tri[a]], mesh.V[tri[b]]
        d = y - x
        s = float(np.clip(np.dot(p - x, d) / max(np.dot(d, d), 1e-300), 0.0, 1.0))
        dist = float(np.linalg.norm(p - (x + s * d)))
        if dist < best_d:
            best, best_d = (a, b), dist
    i, j = int(tri[best[0]]), int(tri[best[1]])
    return (i, j) if i < j else (j, i)


def nearest_vertex(mesh: Mesh, face: int, point: np.ndarray) -> int:
    """The vertex of face ``face`` nearest to ``point`` (3,)."""
    tri = mesh.F[face]
    d = np.linalg.norm(mesh.V[tri] - np.asarray(point, dtype=np.float64), axis=1)
    return int(tri[int(np.argmin(d))])
