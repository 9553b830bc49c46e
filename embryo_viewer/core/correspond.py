"""The correspondence H of one partition pair by harmonic maps (METHOD.md §3 step 3).

After Kanai, Suzuki & Kimura (2000): the W'-deformed source partition and the
target partition are each mapped to the unit disk (cotangent harmonic map,
boundary on the circle by arc length). The two boundaries are aligned by
starting both circles at corresponding points: the target boundary point
nearest (in 3D, after W') to the source boundary's first vertex. The source
disk map is then guided towards the target's (each source vertex towards the
disk image of its closest target point, the landmarks strongly towards their
landmarks' images) under a Dirichlet-energy smoothing raised until no
triangle folds. Every source vertex is located in the target's disk, and its
barycentric position on the target surface is H.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from embryo_viewer.core.closest import barycentric, closest_points
from embryo_viewer.core.harmonic import DiskMap, circle_by_arc_length, signed_areas_2d
from embryo_viewer.core.junctions import BoundaryMatch
from embryo_viewer.core.locate import TriangleLocator
from embryo_viewer.core.mesh import Mesh, vertex_normals

__all__ = ["Correspondence", "harmonic_correspondence"]


@dataclass(frozen=True)
class Correspondence:
    """H for the vertices of one source partition.

    Attributes:
        H: (k, 3) float64 target position of each source-partition vertex.
        source_uv, target_uv: the disk maps (k, 2) and (k_t, 2).
        smoothing: the smoothing weight lam of the guided map (see ``_guided_map``).
        folds: triangles of the source disk map that are folded (0: H is one-to-one).
        landmark_error_uv: RMS distance of the landmark images in the disk after the warp.
        weights: "cotangent" or "uniform" for the source and target maps.
    """

    H: np.ndarray
    source_uv: np.ndarray
    target_uv: np.ndarray
    smoothing: float
    landmark_error_uv: float
    folds: int
    weights: tuple[str, str]


def _uv_of_points(mesh: Mesh, U: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Disk positions (p, 2) of surface points (p, 3) by barycentric interpolation."""
    if len(points) == 0:
        return np.zeros((0, 2))
    q, face, _ = closest_points(mesh.V, mesh.F, points)
    bary = barycentric(q, *(mesh.V[mesh.F[face, i]] for i in range(3)))
    return np.einsum("ij,ijk->ik", bary, U[mesh.F[face]])


def _face_normals(mesh: Mesh) -> np.ndarray:
    a, b, cc = (mesh.V[mesh.F[:, i]] for i in range(3))
    n = np.cross(b - a, cc - a)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)


def _guided_map(
    source: Mesh,
    smap: DiskMap,
    Us: np.ndarray,
    target: Mesh,
    Ut: np.ndarray,
    anchor_verts: np.ndarray,
    anchor_uv: np.ndarray,
) -> tuple[np.ndarray, float]:
    """Source disk positions that follow the target's disk where the surfaces are close.

    Every interior source vertex is pulled towards the disk image of its closest
    target point (after W' the surfaces are near each other), landmark vertices
    more strongly towards their landmarks' images; the cotangent (or uniform)
    Dirichlet energy keeps the map smooth. Minimises
    ``sum w_v |u_v - s_v|^2 + lam u^T (-L) u`` with the boundary fixed; ``lam``
    is raised until no triangle folds. Returns the positions, ``lam`` and the
    number of folded triangles left (the fewest found; 0 when fold-free).
    """
    import scipy.sparse as sp
    from scipy.sparse.linalg import cg, splu

    from embryo_viewer.core.harmonic import cotangent_laplacian, uniform_laplacian
    from embryo_viewer.core.locate import closest_points_fast

    q, _, face = closest_points_fast(target.V, target.F, source.V, return_face=True)
    bary = barycentric(q, *(target.V[target.F[face, i]] for i in range(3)))
    s = np.einsum("ij,ijk->ik", bary, Ut[target.F[face]])
    # trust a closest point only where the surfaces face the same way (a point near a
    # thin part can be closest to its far side)
    w = np.einsum("ij,ij->i", vertex_normals(source.V, source.F), _face_normals(target)[face]) > 0.5
    w = w.astype(np.float64)
    if len(anchor_verts):
        s[anchor_verts] = anchor_uv
        w[anchor_verts] = 50.0
    L = (
        cotangent_laplacian(source.V, source.F)
        if smap.weights == "cotangent"
        else uniform_laplacian(source.F, source.n_vertices)
    ).tocsr()
    inner = np.setdiff1d(np.arange(source.n_vertices), smap.loop)
    if len(inner) == 0:  # every vertex on the boundary: nothing to guide
        return Us, 0.0, int((signed_areas_2d(Us, source.F) <= 0).sum())
    Lii = L[inner][:, inner]
    Lib = L[inner][:, smap.loop]
    scale = float(np.mean(np.abs(Lii.diagonal())))
    ub = Us[smap.loop]
    e = source.edges
    ring = sp.coo_matrix(
        (np.ones(2 * len(e)), (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])),
        shape=(source.n_vertices,) * 2,
    ).tocsr()

    last: list[np.ndarray] = []

    def solve(weights: np.ndarray, lam: float) -> np.ndarray:
        """argmin sum w |u - s|^2 + lam u^T (-L) u, boundary fixed: A u = rhs, A symmetric
        positive definite; conjugate gradients from the previous solution (the systems of
        the sweep differ a little), sparse LU if they stall."""
        A = (sp.diags(weights[inner]) - (lam / scale) * Lii).tocsr()
        rhs = weights[inner, None] * s[inner] + (lam / scale) * (Lib @ ub)
        U = Us.copy()
        x0 = last[0] if last else Us[inner]
        M = sp.diags(1.0 / A.diagonal())
        out = np.empty_like(rhs)
        for d in range(2):
            x, info = cg(A, rhs[:, d], x0=x0[:, d], rtol=1e-10, maxiter=2000, M=M)
            if info != 0:
                out = splu(A.tocsc()).solve(rhs)
                break
            out[:, d] = x
        U[inner] = out
        last[:] = [out]
        return U

    best: tuple[int, float, np.ndarray] | None = None
    for lam in (0.01, 0.05, 0.25, 1.0):
        ww = w.copy()
        for _ in range(12):
            U = solve(ww, lam)
            bad = signed_areas_2d(U, source.F) <= 0
            folds = int(bad.sum())
            if folds == 0:
                return U, lam, 0
            if best is None or folds < best[0]:
                best = (folds, lam, U)
            # where the pulls disagree the map folds: let go there (and two rings around)
            near = np.zeros(source.n_vertices)
            near[np.unique(source.F[bad])] = 1.0
            near = ring @ (ring @ near + near) + near
            ww[near > 0] = 0.0
    assert best is not None
    # nothing kept the pull fold-free: the plain harmonic map (fold-free by construction)
    if (signed_areas_2d(Us, source.F) <= 0).sum() == 0:
        return Us, float("inf"), 0
    return best[2], best[1], best[0]


def _matched_boundary(
    target: Mesh, tloop: np.ndarray, match: BoundaryMatch
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Target circle (k_t, 2) by arc length, the source boundary on it (k_s, 2) and the
    source boundary's target points (k_s, 3) from a boundary match."""
    seg = np.linalg.norm(target.V[np.roll(tloop, -1)] - target.V[tloop], axis=1)
    frac = seg / seg.sum()
    theta_t = 2.0 * np.pi * np.concatenate([[0.0], np.cumsum(frac)[:-1]])
    theta = theta_t[match.pos] + match.lam * 2.0 * np.pi * frac[match.pos]
    a = target.V[tloop[match.pos]]
    b = target.V[tloop[(match.pos + 1) % len(tloop)]]
    Hb = (1.0 - match.lam)[:, None] * a + match.lam[:, None] * b
    circle_t = np.column_stack([np.cos(theta_t), np.sin(theta_t)])
    return circle_t, np.column_stack([np.cos(theta), np.sin(theta)]), Hb


def harmonic_correspondence(
    source: Mesh,
    target: Mesh,
    source_landmarks: np.ndarray | None = None,
    target_landmarks: np.ndarray | None = None,
    boundary: BoundaryMatch | None = None,
) -> Correspondence:
    """H for every vertex of the (W'-deformed) source partition onto the target partition.

    Args:
        source: the source partition after W'(1), a disk.
        target: the target partition, a disk.
        source_landmarks, target_landmarks: (p, 3) landmark pairs inside the
            partition (after W' on the source side), aligned in the disk.
        boundary: where the source boundary goes on the target's
            (:func:`~embryo_viewer.core.junctions.match_boundaries`); the boundary
            vertices are then sent exactly there. Default: both loops by arc
            length, started at the target point nearest the first source vertex.
    """
    smap, _ = DiskMap.fold_free(source)
    tmap, _ = DiskMap.fold_free(target)
    Hb = None
    if boundary is not None:
        if len(boundary.pos) != len(smap.loop):
            raise ValueError("the boundary match does not belong to this partition")
        circle_t, circle_s, Hb = _matched_boundary(target, tmap.loop, boundary)
        Us = smap.solve(circle_s)
        Ut = tmap.solve(circle_t)
    else:
        # start the target circle at the boundary point nearest the source's first vertex
        first = source.V[smap.loop[0]]
        k = int(np.argmin(np.linalg.norm(target.V[tmap.loop] - first, axis=1)))
        t_loop = np.roll(tmap.loop, -k)
        Us = smap.solve(circle_by_arc_length(source.V, smap.loop))
        # positions for t_loop's order, put back in tmap.loop's order
        Ut = tmap.solve(np.roll(circle_by_arc_length(target.V, t_loop), k, axis=0))
    err = 0.0
    has_lm = source_landmarks is not None and len(source_landmarks) > 0
    if has_lm:
        assert source_landmarks is not None and target_landmarks is not None
        dst_uv = _uv_of_points(target, Ut, target_landmarks)
        verts = np.array(
            [int(np.argmin(np.sum((source.V - p) ** 2, axis=1))) for p in source_landmarks]
        )
        inner = ~np.isin(verts, smap.loop)
        verts, anchor = verts[inner], dst_uv[inner]
    else:
        verts, anchor = np.zeros(0, dtype=np.int64), np.zeros((0, 2))
    Us, lam, folds = _guided_map(source, smap, Us, target, Ut, verts, anchor)
    if has_lm:
        moved = _uv_of_points(source, Us, source_landmarks)
        err = float(np.sqrt(np.mean(np.sum((moved - dst_uv) ** 2, axis=1))))
    face, bary = TriangleLocator(Ut, target.F).locate(Us)
    H = np.einsum("ij,ijk->ik", bary, target.V[target.F[face]])
    if Hb is not None:
        H[smap.loop] = Hb
    return Correspondence(H, Us, Ut, lam, err, folds, (smap.weights, tmap.weights))
