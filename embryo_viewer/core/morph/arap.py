"""As-rigid-as-possible shape interpolation (Alexa, Cohen-Or, Levin, SIGGRAPH 2000).

For a triangle mesh with vertices ``V`` (n, 3) moving to ``H`` (n, 3) (the same
connectivity ``F`` (m, 3); with meshes of their own connectivity, H is the
correspondence), each triangle's affine map is taken in 3D with the unit normal as a
third edge (so that it is a full 3 x 3 map, as in deformation transfer), ``A_f = R_f
S_f`` by polar decomposition. At time t the wanted map is ``A_f(t) = R_f(t) ((1 - t)
I + t S_f)``, ``R_f(t)`` the rotation by t times the angle of ``R_f`` about its axis.
The positions at t are the least-squares fit of every triangle's gradient to
``A_f(t)`` (a Poisson problem, area-weighted), with the cotangent Laplacian factorised
once, one vertex of each connected piece held on its straight line; then the whole is
shifted so that the area-weighted centroid moves on its straight line.

Evaluating a frame is six multiply-adds of precomputed per-triangle terms (the
Rodrigues formula and the stretch are linear in them), a sparse product and two
triangular solves with 3 right-hand sides: cheap enough for the slider.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components
from scipy.spatial.transform import Rotation

from embryo_viewer.core.geometry.cholesky import factor_spd
from embryo_viewer.core.warp.basic import skew

__all__ = ["ArapInterpolator"]


def _frames(P: np.ndarray, F: np.ndarray) -> np.ndarray:
    """(m, 3, 3) columns: the two edges and the unit normal of each triangle."""
    a, b, c = P[F[:, 0]], P[F[:, 1]], P[F[:, 2]]
    e1, e2 = b - a, c - a
    n = np.cross(e1, e2)
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    n = n / np.where(norm > 0, norm, 1.0)
    return np.stack([e1, e2, n], axis=2)


def _in_plane(M: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """(m, 3, 3) the gradient targets of maps ``M`` (m, 3, 3): ``M`` restricted to each
    triangle's plane, ``(M (I - n n^T))^T``, laid out as d x_d / d coord c."""
    Mn = np.einsum("mij,mj->mi", M, normal)
    return M.transpose(0, 2, 1) - normal[:, :, None] * Mn[:, None, :]


def _target_basis(axis: np.ndarray, S: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """(6, m, 9) the six terms whose weighted sum is the gradient target of ``A(t) = R(t) ((1 - t)
    I + t S)``, with ``R(t) = cos(t a) I + sin(t a) [k]x + (1 - cos(t a)) k k^T``
    (Rodrigues, k the unit ``axis`` (m, 3), a the angle): the in-plane parts of ``I,
    [k]x, k k^T`` (weighted by 1 - t) and of the same times ``S`` (weighted by t), each
    times cos, sin and 1 - cos. The restriction to the plane is linear, so a frame is
    six multiply-adds instead of m rotations and products."""
    m = len(axis)
    cross = skew(axis)
    outer = axis[:, :, None] * axis[:, None, :]
    eye = np.broadcast_to(np.eye(3), (m, 3, 3))
    rotation_terms = (eye, cross, outer)
    terms = [_in_plane(r, normal) for r in rotation_terms]
    terms += [_in_plane(r @ S, normal) for r in rotation_terms]
    return np.stack(terms).reshape(6, m, 9)


class ArapInterpolator:
    """ARAP interpolation of ``V`` (n, 3) to ``H`` (n, 3) over triangles ``F`` (m, 3);
    ``self(t)`` is (n, 3) float64, exactly V at 0 and H at 1."""

    def __init__(self, V: np.ndarray, H: np.ndarray, F: np.ndarray) -> None:
        self.V = np.asarray(V, dtype=np.float64)
        self.H = np.asarray(H, dtype=np.float64)
        F = np.asarray(F, dtype=np.int64)
        n, m = len(self.V), len(F)
        src = _frames(self.V, F)
        dst = _frames(self.H, F)
        a, b, c = self.V[F[:, 0]], self.V[F[:, 1]], self.V[F[:, 2]]
        area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
        good = area > 1e-14 * max(float(area.max(initial=0.0)), 1e-300)
        inv = np.zeros_like(src)
        inv[good] = np.linalg.inv(src[good])
        A = dst @ inv
        A[~good] = np.eye(3)
        u, _, vt = np.linalg.svd(A)
        d = np.sign(np.linalg.det(u @ vt))
        u[:, :, 2] *= d[:, None]
        R = u @ vt
        S = np.einsum("mji,mjk->mik", R, A)  # R^T A
        S = 0.5 * (S + S.transpose(0, 2, 1))
        rotvec = Rotation.from_matrix(R).as_rotvec()
        self._angle = np.sqrt(np.einsum("mi,mi->m", rotvec, rotvec))
        axis = rotvec / np.where(self._angle > 0, self._angle, 1.0)[:, None]
        # gradient of the piecewise-linear hat functions on each source triangle:
        # rows of inv (the first two) give d(barycentric)/dx in the triangle's plane
        g1, g2 = inv[:, 0, :], inv[:, 1, :]
        grads = np.stack([-(g1 + g2), g1, g2], axis=1)  # (m, 3 corners, 3 coords)
        self._basis = _target_basis(axis, S, src[:, :, 2])
        w = np.where(good, area, 0.0)
        rows = (3 * np.arange(m)[:, None, None] + np.arange(3)[None, None, :]).repeat(3, axis=1)
        cols = np.broadcast_to(F[:, :, None], (m, 3, 3))
        G = sp.csr_matrix((grads.ravel(), (rows.ravel(), cols.ravel())), shape=(3 * m, n))
        self._GtW = (G.T @ sp.diags(np.repeat(w, 3))).tocsr()
        L = (self._GtW @ G).tocsr()
        # one vertex of each connected piece held on its straight line
        _, piece = connected_components(L, directed=False)
        self._pinned = np.unique(piece, return_index=True)[1]
        free = np.ones(n, dtype=bool)
        free[self._pinned] = False
        self._free = np.flatnonzero(free)
        self._L_fp = L[self._free][:, self._pinned]
        self._factor = factor_spd(L[self._free][:, self._free] if self._free.size else L)
        self._weights: np.ndarray = np.bincount(F.ravel(), weights=np.repeat(area, 3), minlength=n)
        self._weights = self._weights / max(float(self._weights.sum()), 1e-300)

    def _centroid(self, P: np.ndarray) -> np.ndarray:
        return self._weights @ P

    def __call__(self, t: float) -> np.ndarray:
        t = float(t)
        if t == 0.0:
            return np.array(self.V)
        if t == 1.0:
            return np.array(self.H)
        # the wanted gradient of each coordinate, A(t) restricted to the triangle's plane,
        # as the sum of the precomputed terms (:func:`_target_basis`), laid out (3m, 3)
        phi = t * self._angle
        cos, sin = np.cos(phi), np.sin(phi)
        parts = np.stack([cos, sin, 1.0 - cos])
        weights = np.concatenate([(1.0 - t) * parts, t * parts])  # (6, m), as the basis
        target = np.einsum("km,kmj->mj", weights, self._basis)
        b = self._GtW @ target.reshape(-1, 3)
        pinned = (1.0 - t) * self.V[self._pinned] + t * self.H[self._pinned]
        out = np.empty_like(self.V)
        out[self._pinned] = pinned
        if self._free.size:
            rhs = b[self._free] - self._L_fp @ pinned
            out[self._free] = self._factor.solve(rhs)
        out += (1.0 - t) * self._centroid(self.V) + t * self._centroid(self.H) - self._centroid(
            out
        )
        return out
