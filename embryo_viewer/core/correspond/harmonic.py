"""Harmonic maps of disk-like meshes onto the unit disk (after Kanai, Suzuki & Kimura 2000).

- :func:`cotangent_laplacian`: the (n, n) sparse cotangent Laplacian.
- :func:`boundary_loop`: the ordered boundary of a disk, oriented with the faces.
- :func:`boundary_curve`, :func:`boundary_arc_lengths`: a boundary as the curve it
  follows, not its staircase of mesh edges, and the lengths along it.
- :func:`circle_by_arc_length`: boundary vertices onto the unit circle.
- :class:`DirichletSystem`: the interior of a Laplacian system with some vertices
  fixed, the one harmonic solve behind the disk maps (:class:`DiskMap`, and each
  round of the spread map of :mod:`~embryo_viewer.core.correspond.spread`).
- :class:`DiskMap`: factorises the interior system once and solves both
  coordinates; falls back to positive (uniform) weights when the cotangent
  embedding folds (obtuse triangles can make cotangent weights negative).

Sparse throughout: no dense matrix is ever formed.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from embryo_viewer.core.geometry.cholesky import factor_spd, solve_spd
from embryo_viewer.core.geometry.mesh import Mesh, edge_adjacency, unique_edges
from embryo_viewer.errors import InputError

__all__ = [
    "DirichletSystem",
    "DiskMap",
    "boundary_arc_lengths",
    "boundary_curve",
    "boundary_loop",
    "circle_by_arc_length",
    "corner_cotangents",
    "corner_laplacian",
    "cotangent_laplacian",
    "signed_areas_2d",
]


def corner_cotangents(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """(m, 3) cotangent of the angle at each corner; corner k is opposite the edge
    ``F[:, k+1] - F[:, k+2]``."""
    P0, P1, P2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    # |u x v| is twice the triangle's area at every corner: one cross product per face
    e1, e2 = P1 - P0, P2 - P0
    c = np.empty_like(e1)
    c[:, 0] = e1[:, 1] * e2[:, 2] - e1[:, 2] * e2[:, 1]
    c[:, 1] = e1[:, 2] * e2[:, 0] - e1[:, 0] * e2[:, 2]
    c[:, 2] = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    inv = 1.0 / np.maximum(np.sqrt(np.einsum("ij,ij->i", c, c)), 1e-300)
    P = (P0, P1, P2)
    out = np.empty((len(F), 3))
    for k in range(3):
        o, i, j = P[k], P[(k + 1) % 3], P[(k + 2) % 3]
        out[:, k] = np.einsum("ij,ij->i", i - o, j - o) * inv
    return out


def corner_laplacian(F: np.ndarray, n: int, w: np.ndarray) -> sp.csr_matrix:
    """(n, n) symmetric Laplacian from per-corner weights ``w`` (m, 3), each put on the
    edge opposite its corner (summed over the two triangles of an edge); rows sum to 0."""
    i = np.concatenate([F[:, 1], F[:, 2], F[:, 0]])
    j = np.concatenate([F[:, 2], F[:, 0], F[:, 1]])
    ww = np.asarray(w, dtype=np.float64).T.ravel()
    diag = -(np.bincount(i, ww, n) + np.bincount(j, ww, n))
    d = np.arange(n)
    return sp.csr_matrix(
        (np.concatenate([ww, ww, diag]), (np.concatenate([i, j, d]), np.concatenate([j, i, d]))),
        shape=(n, n),
    )


def cotangent_laplacian(V: np.ndarray, F: np.ndarray) -> sp.csr_matrix:
    """(n, n) symmetric cotangent Laplacian, ``L_ij = (cot a_ij + cot b_ij) / 2``, rows sum to 0.

    Same sign convention as libigl's ``cotmatrix``: off-diagonal entries are
    the weights, the diagonal is minus their sum (negative semi-definite).
    """
    return corner_laplacian(F, len(V), 0.5 * corner_cotangents(V, F))


def uniform_laplacian(F: np.ndarray, n: int) -> sp.csr_matrix:
    """(n, n) graph Laplacian with unit weights (always gives a fold-free Tutte embedding)."""
    W = edge_adjacency(unique_edges(F), n)
    return (W - sp.diags(np.asarray(W.sum(axis=1)).ravel())).tocsr()


def boundary_loop(F: np.ndarray) -> np.ndarray:
    """The boundary of a disk as an ordered vertex loop (b,) int64, in the faces' orientation.

    Raises:
        InputError: no boundary, or more than one boundary loop.
    """
    half = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]).astype(np.int64)
    base = int(F.max()) + 1
    key = half[:, 0] * base + half[:, 1]
    twin = np.sort(half[:, 1] * base + half[:, 0])
    pos = np.searchsorted(twin, key).clip(0, len(twin) - 1)
    border = half[twin[pos] != key]  # half-edges whose opposite is missing
    if len(border) == 0:
        raise InputError("the surface has no boundary: a closed surface is not a disk")
    nxt = np.full(base, -1, dtype=np.int64)
    if len(np.unique(border[:, 0])) != len(border):
        raise InputError("the boundary is not a simple loop (non-manifold boundary vertex)")
    nxt[border[:, 0]] = border[:, 1]
    start = int(border[:, 0].min())
    loop = [start]
    cur = int(nxt[start])
    while cur != start:
        if cur < 0 or len(loop) > len(border):
            raise InputError("the boundary is not a simple loop (non-manifold boundary vertex)")
        loop.append(cur)
        cur = int(nxt[cur])
    if len(loop) != len(border):
        raise InputError(
            f"the surface has more than one boundary loop ({len(border)} boundary "
            f"edges, {len(loop)} in the first loop)"
        )
    return np.asarray(loop, dtype=np.int64)


#: rounds of [1/4, 1/2, 1/4] smoothing of a boundary before its arc length is measured
#: (:func:`boundary_curve`): they take out zigzags up to about 8 edges long and keep
#: the course of the curve over a few tens of edges (docs/method.md, "Matching the
#: boundaries", has the measurements behind 15)
ARC_SMOOTHING = 15


def boundary_curve(P: np.ndarray, closed: bool = True) -> np.ndarray:
    """(b, 3) the curve that the polyline ``P`` (b, 3) of mesh edges follows: its
    vertices after :data:`ARC_SMOOTHING` rounds of [1/4, 1/2, 1/4] smoothing (an open
    polyline keeps its ends).

    A partition's boundary runs along mesh edges, a staircase round the curve it
    follows: its raw length can be twice the curve's, and unevenly so along the way
    (on the stage-19 head at 40,000 faces the raw arc length put the chin 0.44 of the
    loop from the back of the neck, the curve 0.50).
    """
    Q = np.array(P, dtype=np.float64)
    if len(Q) < 3:
        return Q
    for _ in range(ARC_SMOOTHING):
        if closed:
            Q = 0.5 * Q + 0.25 * (np.roll(Q, 1, axis=0) + np.roll(Q, -1, axis=0))
        else:
            Q[1:-1] = 0.5 * Q[1:-1] + 0.25 * (Q[:-2] + Q[2:])
    return Q


def boundary_arc_lengths(P: np.ndarray, closed: bool = True) -> np.ndarray:
    """Edge lengths of the polyline ``P`` (b, 3) measured along the curve it follows
    (:func:`boundary_curve`): (b,) for a closed loop (``P[b-1] -> P[0]`` last),
    (b - 1,) for an open one."""
    Q = boundary_curve(P, closed)
    if closed:
        return np.linalg.norm(np.roll(Q, -1, axis=0) - Q, axis=1)
    return np.linalg.norm(Q[1:] - Q[:-1], axis=1)


def circle_by_arc_length(V: np.ndarray, loop: np.ndarray, start_angle: float = 0.0) -> np.ndarray:
    """(b, 2) positions on the unit circle, spaced by the boundary's arc length
    (:func:`boundary_arc_lengths`).

    ``loop[0]`` goes to angle ``start_angle``; angles increase along the loop.
    """
    seg = boundary_arc_lengths(V[loop])
    s = np.concatenate([[0.0], np.cumsum(seg)[:-1]]) / seg.sum()
    ang = start_angle + 2.0 * np.pi * s
    return np.column_stack([np.cos(ang), np.sin(ang)])


def signed_areas_2d(U: np.ndarray, F: np.ndarray) -> np.ndarray:
    """(m,) signed areas of triangles ``F`` in the plane positions ``U`` (n, 2)."""
    a, b, c = U[F[:, 0]], U[F[:, 1]], U[F[:, 2]]
    return 0.5 * (
        (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    )


class DirichletSystem:
    """``-L_ii u_i = L_ib u_b``: the interior vertices of a Laplacian ``L`` (n, n) with the
    vertices ``fixed`` (b,) held at given positions (the harmonic extension).

    Attributes:
        interior: (i,) int64 the vertices not fixed, in increasing order.
        A: (i, i) ``-L_ii``, symmetric positive definite for a Laplacian with positive
            weights (or cotangent weights on a good mesh).
        B: (i, b) ``L_ib``, the pull of the fixed vertices.
    """

    def __init__(self, L: sp.spmatrix, fixed: np.ndarray, factor: bool = True) -> None:
        """``factor``: factorise ``A`` now, for several :meth:`solve` calls; else each
        call solves afresh (:func:`~embryo_viewer.core.geometry.cholesky.solve_spd`)."""
        L = L.tocsc()
        n = L.shape[0]
        self.fixed = np.asarray(fixed, dtype=np.int64)
        interior = np.ones(n, dtype=bool)
        interior[self.fixed] = False
        self.interior = np.flatnonzero(interior)
        self.A = -L[self.interior][:, self.interior]
        self.B = L[self.interior][:, self.fixed]
        self._factor = factor_spd(self.A) if factor and len(self.interior) else None

    def solve(self, fixed_values: np.ndarray) -> np.ndarray:
        """(i, k) the interior positions for the fixed ones at ``fixed_values`` (b, k)."""
        rhs = self.B @ fixed_values
        if self._factor is not None:
            return self._factor.solve(rhs)
        return solve_spd(self.A, rhs)


class DiskMap:
    """Harmonic map of a disk-like mesh to the unit disk.

    Build once (finds the boundary, factorises the interior block of the
    Laplacian); :meth:`solve` maps any boundary positions on the circle to the
    whole disk, both coordinates in one solve.

    Attributes:
        mesh: the disk (one boundary loop).
        loop: (b,) boundary vertices in order.
        weights: "cotangent", or "uniform" after a fallback.
    """

    def __init__(
        self, mesh: Mesh, weights: str = "cotangent", extra_fixed: np.ndarray | None = None
    ) -> None:
        self.mesh = mesh
        self.loop = boundary_loop(mesh.F)
        n = mesh.n_vertices
        self.extra = (
            np.zeros(0, dtype=np.int64)
            if extra_fixed is None
            else np.setdiff1d(np.asarray(extra_fixed, dtype=np.int64), self.loop)
        )
        self.fixed = np.concatenate([self.loop, self.extra])
        self.weights = weights
        L = (
            cotangent_laplacian(mesh.V, mesh.F)
            if weights == "cotangent"
            else uniform_laplacian(mesh.F, n)
        )
        self.system = DirichletSystem(L, self.fixed)
        self.interior = self.system.interior

    def solve(self, boundary_uv: np.ndarray, extra_uv: np.ndarray | None = None) -> np.ndarray:
        """Disk positions (n, 2) float64 with the boundary at ``boundary_uv`` (b, 2) and the
        extra fixed vertices (in the order of ``self.extra``) at ``extra_uv``."""
        U = np.zeros((self.mesh.n_vertices, 2))
        U[self.loop] = boundary_uv
        fixed_uv = boundary_uv
        if len(self.extra):
            assert extra_uv is not None
            U[self.extra] = extra_uv
            fixed_uv = np.vstack([boundary_uv, extra_uv])
        if len(self.interior):
            U[self.interior] = self.system.solve(fixed_uv)
        return U

    def map(self, start_angle: float = 0.0) -> np.ndarray:
        """The harmonic map with the boundary on the circle by arc length, (n, 2)."""
        return self.solve(circle_by_arc_length(self.mesh.V, self.loop, start_angle))

    @classmethod
    def fold_free(cls, mesh: Mesh, start_angle: float = 0.0) -> tuple[DiskMap, np.ndarray]:
        """Cotangent map, or the uniform (Tutte) map when the cotangent one folds a triangle."""
        dm = cls(mesh)
        U = dm.map(start_angle)
        if (signed_areas_2d(U, mesh.F) <= 0).any():
            dm = cls(mesh, weights="uniform")
            U = dm.map(start_angle)
        return dm, U
