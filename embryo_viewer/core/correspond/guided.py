"""The source's disk map guided by the target where the two surfaces are close: each
interior source vertex pulled towards the disk image of its closest target point (after
W' the surfaces are near each other), the landmarks more strongly, the map kept smooth
by the spread map's quadratic energy; pulls let go where the map folds or crowds."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from embryo_viewer.core.correspond.harmonic import (
    signed_areas_2d,
)
from embryo_viewer.core.evaluate.quality import unit_normals
from embryo_viewer.core.geometry.cholesky import solve_spd
from embryo_viewer.core.geometry.closest import barycentric
from embryo_viewer.core.geometry.locate import closest_points_fast
from embryo_viewer.core.geometry.mesh import Mesh, vertex_normals, vertices_around

__all__ = [
    "ANCHOR_PULL",
    "FOLD_ROUNDS",
    "LAMBDAS",
    "STRETCH_LIMIT",
    "STRETCH_ROUNDS",
    "guided_map",
    "nearest_to_folds",
]


#: a guided triangle covering more than this many times the target area the spread map
#: gave it has its neighbourhood's pulls let go (at most STRETCH_ROUNDS times)
STRETCH_LIMIT = 3.0


STRETCH_ROUNDS = 6

#: rounds of letting go where the map folds, before the stretch rounds
FOLD_ROUNDS = 12

#: how strongly a landmark vertex is pulled to its landmark's image (a vertex near the
#: target pulls with 1)
ANCHOR_PULL = 50.0

#: the smoothing weights tried, the least smoothing first
LAMBDAS = (0.01, 0.05, 0.25, 1.0)


def nearest_to_folds(points: np.ndarray, U: np.ndarray, F: np.ndarray, bad: np.ndarray) -> int:
    """Index of the disk point of ``points`` (p, 2) nearest the folded triangles ``bad``."""
    centre = U[F[bad]].mean(axis=1)
    return int(np.argmin(np.min(np.linalg.norm(points[:, None] - centre[None], axis=2), axis=1)))


def guided_map(
    source: Mesh,
    loop: np.ndarray,
    Us: np.ndarray,
    L: sp.csr_matrix,
    target: Mesh,
    Ut: np.ndarray,
    anchor_verts: np.ndarray,
    anchor_uv: np.ndarray,
) -> tuple[np.ndarray, float, int]:
    """Source disk positions that follow the target's disk where the surfaces are close.

    Every interior source vertex is pulled towards the disk image of its closest
    target point (after W' the surfaces are near each other), landmark vertices
    more strongly towards their landmarks' images; the quadratic energy of ``L``
    (the spread map's, whose minimiser the unwarped spread map is) keeps the map
    smooth. Minimises ``sum w_v |u_v - s_v|^2 + lam u^T (-L) u`` with the boundary
    fixed. No pull is trusted where the surfaces face different ways, nor within
    two rings of the boundary (it would squash vertices onto the target's boundary).

    For each ``lam`` (0.01 to 1): where the map folds, the pulls on the folded
    triangles and two rings around are let go (a landmark nearest the folds when no
    other pull is left there) and the map solved again; once fold-free, the pulls
    around triangles stretched more than ``STRETCH_LIMIT`` times their area in
    ``Us`` are let go too (at most ``STRETCH_ROUNDS`` times), so that the pulls do not
    crowd the rest. A map that leaves the landmarks further from their images than
    ``Us`` did (by half as much again, or 0.01) is not taken. If nothing is taken,
    the landmarks alone are tried, then ``Us`` itself (fold-free) is returned.

    Returns the positions, ``lam`` (inf for ``Us``) and the number of folded
    triangles (0: the result is fold-free).
    """

    s, w = _pulls(source, loop, target, Ut, anchor_verts, anchor_uv)
    inner = np.setdiff1d(np.arange(source.n_vertices), loop)
    if len(inner) == 0:  # every vertex on the boundary: nothing to guide
        return Us, 0.0, int((signed_areas_2d(Us, source.F) <= 0).sum())
    solver = _Guided(source, loop, inner, Us, L, s, anchor_verts, anchor_uv)
    tries = [w]
    if len(anchor_verts):  # then the landmarks alone, if all the pulls cannot be kept
        wa = np.zeros_like(w)
        wa[anchor_verts] = ANCHOR_PULL
        tries.append(wa)
    for w0 in tries:
        for lam in LAMBDAS:
            U = solver.attempt(w0, lam)
            if U is not None:
                return U, lam, 0
    # nothing kept the pulls fold-free: the unguided (warped spread) map, fold-free by
    # construction (a spread map, then only checked warp steps)
    return Us, float("inf"), int((signed_areas_2d(Us, source.F) <= 0).sum())


def _pulls(
    source: Mesh,
    loop: np.ndarray,
    target: Mesh,
    Ut: np.ndarray,
    anchor_verts: np.ndarray,
    anchor_uv: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Where each source vertex is pulled in the disk, (n, 2), and how strongly, (n,):
    the disk image of its closest target point where the surfaces face the same way
    (a point near a thin part can be closest to its far side), none within two rings
    of the boundary (a pull there goes to the target's boundary and would squash the
    vertex onto it), the landmarks to their images at :data:`ANCHOR_PULL`."""
    q, _, face = closest_points_fast(target.V, target.F, source.V, return_face=True)
    bary = barycentric(q, *(target.V[target.F[face, i]] for i in range(3)))
    s = np.einsum("ij,ijk->ik", bary, Ut[target.F[face]])
    facing = unit_normals(target.V, target.F[face])
    w = np.einsum("ij,ij->i", vertex_normals(source.V, source.F), facing) > 0.5
    w = w.astype(np.float64)
    on_loop = np.zeros(source.n_vertices, dtype=bool)
    on_loop[loop] = True
    w[vertices_around(source.vertex_neighbours, on_loop, 2)] = 0.0
    if len(anchor_verts):
        s[anchor_verts] = anchor_uv
        w[anchor_verts] = ANCHOR_PULL
    return s, w


class _Guided:
    """The guided map's solves for one source disk: ``argmin sum w |u - s|^2 + lam u^T
    (-L) u`` with the boundary fixed, and the letting go of pulls."""

    def __init__(
        self,
        source: Mesh,
        loop: np.ndarray,
        inner: np.ndarray,
        Us: np.ndarray,
        L: sp.csr_matrix,
        s: np.ndarray,
        anchor_verts: np.ndarray,
        anchor_uv: np.ndarray,
    ) -> None:
        L = L.tocsr()
        self.F, self.ring, self.n = source.F, source.vertex_neighbours, source.n_vertices
        self.inner, self.Us, self.s = inner, Us, s
        self.Lii = L[inner][:, inner]
        self.Lib = L[inner][:, loop]
        self.scale = float(np.mean(np.abs(self.Lii.diagonal())))
        self.ub = Us[loop]
        self.anchor_verts, self.anchor_uv = anchor_verts, anchor_uv
        self.base_area = np.maximum(signed_areas_2d(Us, self.F), 1e-300)
        # the pulls may not undo the landmark warp: no worse than it left the landmarks
        start = self.anchor_error(Us)
        self.allowed = max(1.5 * start, start + 0.01)

    def solve(self, weights: np.ndarray, lam: float) -> np.ndarray:
        """The map with pulls ``weights`` (n,): A u = rhs, A symmetric positive
        definite, factorised (both coordinates in one solve)."""
        inner, c = self.inner, lam / self.scale
        A = (sp.diags(weights[inner]) - c * self.Lii).tocsc()
        rhs = weights[inner, None] * self.s[inner] + c * (self.Lib @ self.ub)
        U = self.Us.copy()
        U[inner] = solve_spd(A, rhs)
        return U

    def anchor_error(self, U: np.ndarray) -> float:
        if len(self.anchor_verts) == 0:
            return 0.0
        d = U[self.anchor_verts] - self.anchor_uv
        return float(np.sqrt(np.mean(np.sum(d**2, axis=1))))

    def release(self, ww: np.ndarray, tris: np.ndarray, keep_anchors: bool, U: np.ndarray) -> bool:
        """Let go of the pulls on the triangles ``tris`` of the map ``U`` and two rings
        around them (or, when none is left there, of the landmark nearest them, unless
        ``keep_anchors``); False when nothing was left to let go."""
        corners = np.zeros(self.n, dtype=bool)
        corners[self.F[tris].ravel()] = True
        near = vertices_around(self.ring, corners, 2)
        anchors = self.anchor_verts
        if keep_anchors:
            near[anchors] = False
        if not (ww[near] > 0).any():
            held = anchors[ww[anchors] > 0] if not keep_anchors else anchors[:0]
            if len(held) == 0:
                return False
            # a landmark pulls the map over further away: the one nearest the folds goes
            ww[held[nearest_to_folds(U[held], U, self.F, tris)]] = 0.0
            return True
        ww[near] = 0.0
        return True

    def attempt(self, w0: np.ndarray, lam: float) -> np.ndarray | None:
        """The map with pulls ``w0`` and ``lam``, letting go where it folds, then where
        it over-stretches; None when no fold-free map keeps the landmarks close."""
        ww = w0.copy()
        kept: np.ndarray | None = None  # the last fold-free map with this lam
        stretch_rounds = STRETCH_ROUNDS
        for _ in range(FOLD_ROUNDS + STRETCH_ROUNDS):
            U = self.solve(ww, lam)
            area = signed_areas_2d(U, self.F)
            bad = area <= 0
            if bad.any():
                # where the pulls disagree the map folds: let go there
                if not self.release(ww, bad, False, U):
                    break
                continue
            if self.anchor_error(U) > self.allowed:
                break
            kept = U
            # over-stretched: a triangle covering several times the target area the
            # spread map gave it, while the pulls crowd its neighbours
            over = area / self.base_area > STRETCH_LIMIT
            if stretch_rounds == 0 or not over.any():
                return U
            if not self.release(ww, over, True, U):
                return U
            stretch_rounds -= 1
        return kept
