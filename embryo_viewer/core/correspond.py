"""The correspondence H of one partition pair by harmonic maps (METHOD.md §3 step 3).

After Kanai, Suzuki & Kimura (2000): the W'-deformed source partition and the
target partition are each mapped to the unit disk (cotangent harmonic map,
boundary on the circle by arc length). The two boundaries are aligned by
starting both circles at corresponding points: the target boundary point
nearest (in 3D, after W') to the source boundary's first vertex. The images of
the interior landmarks are then aligned by a fold-free warp of the source
disk (a thin-plate spline that keeps the circle fixed, applied in small steps
and stopped short if a triangle would fold). Every source vertex is located in
the target's disk, and its barycentric position on the target surface is H.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from embryo_viewer.core.closest import closest_points
from embryo_viewer.core.harmonic import DiskMap, circle_by_arc_length, signed_areas_2d
from embryo_viewer.core.locate import TriangleLocator
from embryo_viewer.core.mesh import Mesh

__all__ = ["Correspondence", "harmonic_correspondence"]


@dataclass(frozen=True)
class Correspondence:
    """H for the vertices of one source partition.

    Attributes:
        H: (k, 3) float64 target position of each source-partition vertex.
        source_uv, target_uv: the disk maps (k, 2) and (k_t, 2).
        warp_fraction: the smoothing weight lam of the guided map (see ``_guided_map``).
        folds: triangles of the source disk map that are folded (0: H is one-to-one).
        landmark_error_uv: RMS distance of the landmark images in the disk after the warp.
        weights: "cotangent" or "uniform" for the source and target maps.
    """

    H: np.ndarray
    source_uv: np.ndarray
    target_uv: np.ndarray
    warp_fraction: float
    landmark_error_uv: float
    folds: int
    weights: tuple[str, str]


def _uv_of_points(mesh: Mesh, U: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Disk positions (p, 2) of surface points (p, 3) by barycentric interpolation."""
    if len(points) == 0:
        return np.zeros((0, 2))
    q, face, _ = closest_points(mesh.V, mesh.F, points)
    a, b, c = (mesh.V[mesh.F[face, i]] for i in range(3))
    v0, v1, v2 = b - a, c - a, q - a
    d00 = np.einsum("ij,ij->i", v0, v0)
    d01 = np.einsum("ij,ij->i", v0, v1)
    d11 = np.einsum("ij,ij->i", v1, v1)
    d20 = np.einsum("ij,ij->i", v2, v0)
    d21 = np.einsum("ij,ij->i", v2, v1)
    den = np.where(d00 * d11 - d01 * d01 != 0, d00 * d11 - d01 * d01, 1.0)
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    bary = np.column_stack([1 - v - w, v, w])
    return np.einsum("ij,ijk->ik", bary, U[mesh.F[face]])


def _tps(centres: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Thin-plate spline coefficients for 2D ``values`` (c, 2) at ``centres`` (c, 2)."""
    c = len(centres)
    d = np.linalg.norm(centres[:, None] - centres[None], axis=2)
    K = np.where(d > 0, d * d * np.log(np.where(d > 0, d, 1.0)), 0.0)
    P = np.column_stack([np.ones(c), centres])
    A = np.zeros((c + 3, c + 3))
    A[:c, :c] = K + 1e-9 * np.eye(c)
    A[:c, c:] = P
    A[c:, :c] = P.T
    rhs = np.zeros((c + 3, 2))
    rhs[:c] = values
    return np.linalg.solve(A, rhs)


def _tps_eval(centres: np.ndarray, coef: np.ndarray, X: np.ndarray) -> np.ndarray:
    d = np.linalg.norm(X[:, None] - centres[None], axis=2)
    K = np.where(d > 0, d * d * np.log(np.where(d > 0, d, 1.0)), 0.0)
    c = len(centres)
    return K @ coef[:c] + coef[c] + X @ coef[c + 1 :]


def _warp_disk(
    U: np.ndarray, F: np.ndarray, loop: np.ndarray, src: np.ndarray, dst: np.ndarray, steps: int = 8
) -> tuple[np.ndarray, float]:
    """Move the landmark images ``src`` towards ``dst`` (p, 2) without folding any triangle.

    The displacement is a thin-plate spline through the landmarks, zero at 32
    anchors on the circle; the boundary vertices stay where they are. It is
    applied in ``steps`` equal parts, each accepted only if no triangle folds.
    Returns the warped positions and the fraction of the displacement applied.
    """
    if len(src) == 0:
        return U, 1.0
    ang = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    anchors = np.column_stack([np.cos(ang), np.sin(ang)])
    centres = np.vstack([src, anchors])
    disp = np.vstack([dst - src, np.zeros_like(anchors)])
    coef = _tps(centres, disp)
    full = _tps_eval(centres, coef, U)
    full[loop] = 0.0
    # keep every point inside the unit disk
    cur = U.copy()
    applied = 0.0
    for _ in range(steps):
        trial = cur + full / steps
        r = np.linalg.norm(trial, axis=1)
        trial[r > 1.0] /= r[r > 1.0][:, None]
        if (signed_areas_2d(trial, F) <= 0).any():
            break
        cur = trial
        applied += 1.0 / steps
    return cur, applied


def _radial_warp(
    U: np.ndarray, F: np.ndarray, src_uv: np.ndarray, dst_uv: np.ndarray
) -> np.ndarray:
    """A fold-free warp of the disk ``(r, a) -> (f(r), a + g(r))`` that brings the landmark
    images ``src_uv`` towards ``dst_uv``.

    ``f`` is a monotone (PCHIP) interpolant of the landmark radii with f(0) = 0 and f(1) = 1;
    ``g`` interpolates the landmarks' angle differences with g(1) = 0 (the boundary stays).
    Harmonic maps of long shapes crowd their far end near the centre; this undoes most of
    the difference in crowding between source and target, without folding.
    """
    from scipy.interpolate import PchipInterpolator

    rs = np.linalg.norm(src_uv, axis=1)
    rt = np.linalg.norm(dst_uv, axis=1)
    keep = (rs < 0.97) & (rt < 0.97)
    if keep.sum() == 0:
        return U
    rs, rt = rs[keep], rt[keep]
    da = np.angle(
        np.exp(
            1j
            * (
                np.arctan2(dst_uv[keep, 1], dst_uv[keep, 0])
                - np.arctan2(src_uv[keep, 1], src_uv[keep, 0])
            )
        )
    )
    order = np.argsort(rs)
    rs, rt, da = rs[order], rt[order], da[order]
    # merge landmarks at (almost) the same radius, then force the radii to increase
    knots_s, knots_t, knots_a = [0.0], [0.0], [float(da[0])]
    for r0, r1, a in zip(rs, rt, da, strict=True):
        if r0 - knots_s[-1] < 1e-3:
            continue
        knots_s.append(float(r0))
        knots_t.append(max(float(r1), knots_t[-1] + 1e-3))
        knots_a.append(float(a))
    knots_s.append(1.0)
    knots_t.append(1.0)
    knots_a.append(0.0)
    ks, kt = np.array(knots_s), np.array(knots_t)
    kt = np.minimum(kt, 1.0 - 1e-3 * (len(kt) - 1 - np.arange(len(kt))))
    kt = np.maximum.accumulate(kt + 1e-9 * np.arange(len(kt)))
    kt[-1] = 1.0
    f = PchipInterpolator(ks, kt)
    g = PchipInterpolator(ks, np.array(knots_a))
    r = np.linalg.norm(U, axis=1)
    a = np.arctan2(U[:, 1], U[:, 0]) + g(np.clip(r, 0, 1))
    rn = f(np.clip(r, 0, 1))
    out = np.column_stack([rn * np.cos(a), rn * np.sin(a)])
    on_circle = r >= 1.0 - 1e-12
    out[on_circle] = U[on_circle]
    return out


def _align_landmarks(
    source: Mesh,
    smap: DiskMap,
    Us: np.ndarray,
    points: np.ndarray,
    src_uv: np.ndarray,
    dst_uv: np.ndarray,
) -> tuple[np.ndarray, float]:
    """Re-solve the source map with each landmark's nearest vertex held at its target image.

    The harmonic map with these extra constraints is solved for the full
    displacement, then for 3/4, 1/2, 1/4 of it until no triangle folds; the
    fraction used is returned (0: the free map is kept).
    """
    verts = np.array([int(np.argmin(np.sum((source.V - p) ** 2, axis=1))) for p in points])
    keep = ~np.isin(verts, smap.loop)
    verts, shift = verts[keep], (dst_uv - src_uv)[keep]
    verts, first = np.unique(verts, return_index=True)
    shift = shift[first]
    if len(verts) == 0:
        return Us, 0.0
    cmap = DiskMap(source, weights=smap.weights, extra_fixed=verts)
    order = np.searchsorted(verts, cmap.extra)
    boundary = Us[cmap.loop]
    for fraction in (1.0, 0.75, 0.5, 0.25):
        target_uv = Us[cmap.extra] + fraction * shift[order]
        r = np.linalg.norm(target_uv, axis=1)
        target_uv[r > 0.98] *= (0.98 / r[r > 0.98])[:, None]
        U = cmap.solve(boundary, target_uv)
        if not (signed_areas_2d(U, source.F) <= 0).any():
            return U, fraction
    return Us, 0.0


def _barycentric_3d(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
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
    return np.column_stack([1 - v - w, v, w])


def _face_normals(mesh: Mesh) -> np.ndarray:
    a, b, cc = (mesh.V[mesh.F[:, i]] for i in range(3))
    n = np.cross(b - a, cc - a)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)


def _vertex_normals(mesh: Mesh) -> np.ndarray:
    a, b, cc = (mesh.V[mesh.F[:, i]] for i in range(3))
    fn = np.cross(b - a, cc - a)
    vn = np.zeros_like(mesh.V)
    for i in range(3):
        np.add.at(vn, mesh.F[:, i], fn)
    return vn / np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-300)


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
    is raised until no triangle folds. Returns the positions and ``lam``
    (inf: the plain harmonic map was kept).
    """
    import scipy.sparse as sp
    from scipy.sparse.linalg import splu

    from embryo_viewer.core.harmonic import cotangent_laplacian, uniform_laplacian
    from embryo_viewer.core.locate import closest_points_fast

    q, _, face = closest_points_fast(target.V, target.F, source.V, return_face=True)
    bary = _barycentric_3d(q, *(target.V[target.F[face, i]] for i in range(3)))
    s = np.einsum("ij,ijk->ik", bary, Ut[target.F[face]])
    # trust a closest point only where the surfaces face the same way (a point near a
    # thin part can be closest to its far side)
    w = np.einsum("ij,ij->i", _vertex_normals(source), _face_normals(target)[face]) > 0.5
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
    Lii = L[inner][:, inner]
    Lib = L[inner][:, smap.loop]
    scale = float(np.mean(np.abs(Lii.diagonal())))
    ub = Us[smap.loop]
    best: tuple[int, float, np.ndarray] | None = None
    for lam in (0.002, 0.01, 0.05, 0.25, 1.0, 5.0, 25.0):
        A = sp.diags(w[inner]) - (lam / scale) * Lii
        rhs = w[inner, None] * s[inner] + (lam / scale) * (Lib @ ub)
        U = Us.copy()
        U[inner] = splu(A.tocsc()).solve(rhs)
        folds = int((signed_areas_2d(U, source.F) <= 0).sum())
        if folds == 0:
            return U, lam, 0
        if best is None or folds < best[0]:
            best = (folds, lam, U)
    assert best is not None
    return best[2], best[1], best[0]


def harmonic_correspondence(
    source: Mesh,
    target: Mesh,
    source_landmarks: np.ndarray | None = None,
    target_landmarks: np.ndarray | None = None,
) -> Correspondence:
    """H for every vertex of the (W'-deformed) source partition onto the target partition.

    Args:
        source: the source partition after W'(1), a disk.
        target: the target partition, a disk.
        source_landmarks, target_landmarks: (p, 3) landmark pairs inside the
            partition (after W' on the source side), aligned in the disk.
    """
    smap, _ = DiskMap.fold_free(source)
    tmap, _ = DiskMap.fold_free(target)
    # start the target circle at the boundary point nearest the source's first boundary vertex
    first = source.V[smap.loop[0]]
    k = int(np.argmin(np.linalg.norm(target.V[tmap.loop] - first, axis=1)))
    t_loop = np.roll(tmap.loop, -k)
    Us = smap.solve(circle_by_arc_length(source.V, smap.loop))
    # positions for t_loop's order, put back in tmap.loop's order
    Ut = tmap.solve(np.roll(circle_by_arc_length(target.V, t_loop), k, axis=0))
    fraction, err = 1.0, 0.0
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
    fraction = lam
    if has_lm:
        moved = _uv_of_points(source, Us, source_landmarks)
        err = float(np.sqrt(np.mean(np.sum((moved - dst_uv) ** 2, axis=1))))
    face, bary = TriangleLocator(Ut, target.F).locate(Us)
    H = np.einsum("ij,ijk->ik", bary, target.V[target.F[face]])
    return Correspondence(H, Us, Ut, fraction, err, folds, (smap.weights, tmap.weights))
