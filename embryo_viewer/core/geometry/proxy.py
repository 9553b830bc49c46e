"""A coarse stand-in of a large mesh, shown while the t-slider is dragged.

:func:`cluster_proxy` keeps one original vertex per cell of a uniform grid and side
of the surface (vertex clustering, Rossignac and Borrel 1993, with the cells split by
the direction of the normals) and the triangles whose corners fall in three
different cells: a mesh of about the asked number of triangles whose vertices are
vertices of the original, so that W(t) of the stand-in is W(t) of those vertices
(:meth:`~embryo_viewer.core.morph.morph.Morph.restricted`). The stand-in is for the eye
only: it may have small holes and non-manifold edges where the surface is thinner
than a cell.
"""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.geometry.mesh import VertexNormals

__all__ = ["Proxy", "cluster_proxy"]


class Proxy:
    """The stand-in: ``keep`` (k,) int64 the original vertices it is made of, and
    ``faces`` (f, 3) int64 its triangles in the indices of ``keep``."""

    def __init__(self, keep: np.ndarray, faces: np.ndarray) -> None:
        self.keep = keep
        self.faces = faces


def _clusters(V: np.ndarray, normals: np.ndarray, h: float) -> tuple[np.ndarray, int]:
    """The cluster (n,) int64 of every vertex, numbered 0.., and their count: its grid
    cell and the side its normal faces (the largest of its components and that
    component's sign), so that the two sides of a part thinner than a cell (a finger)
    stay apart instead of folding into one another."""
    cell = np.floor((V - V.min(axis=0)) / h).astype(np.int64)
    dims = cell.max(axis=0) + 1
    axis = np.argmax(np.abs(normals), axis=1)
    side = 2 * axis + (normals[np.arange(len(V)), axis] < 0)
    key = ((cell[:, 0] * dims[1] + cell[:, 1]) * dims[2] + cell[:, 2]) * 6 + side
    _, label = np.unique(key, return_inverse=True)
    return label.ravel(), int(label.max()) + 1


def cluster_proxy(V: np.ndarray, F: np.ndarray, faces: int) -> Proxy:
    """About ``faces`` triangles standing for the mesh (V (n, 3), F (m, 3)): one vertex
    per grid cell and side (the one nearest the mean of the cluster's vertices), cells
    sized so that the surface's area gives about ``faces`` / 2 of them."""
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F, dtype=np.int64)
    area = 0.5 * float(
        np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1).sum()
    )
    h = np.sqrt(max(area, 1e-300) / max(faces / 2.0, 1.0))
    label, k = _clusters(V, VertexNormals(F, len(V))(V), h)
    count = np.bincount(label, minlength=k).astype(np.float64)
    sums = [np.bincount(label, weights=V[:, d], minlength=k) for d in range(3)]
    mean: np.ndarray = np.column_stack(sums)
    mean = mean / count[:, None]
    dist = np.sum((V - mean[label]) ** 2, axis=1)
    order = np.lexsort((dist, label))  # by cell, nearest first
    first = np.ones(len(order), dtype=bool)
    first[1:] = label[order[1:]] != label[order[:-1]]
    rep = np.empty(k, dtype=np.int64)
    rep[label[order[first]]] = order[first]
    cf = label[F]
    ok = (cf[:, 0] != cf[:, 1]) & (cf[:, 1] != cf[:, 2]) & (cf[:, 0] != cf[:, 2])
    cf = cf[ok]
    _, unique = np.unique(np.sort(cf, axis=1), axis=0, return_index=True)
    cf = cf[np.sort(unique)]
    used, local = np.unique(cf, return_inverse=True)
    return Proxy(rep[used], local.reshape(-1, 3))
