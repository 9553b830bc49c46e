"""The correspondence H of one partition pair by disk maps (METHOD.md §3 step 3).

After Kanai, Suzuki & Kimura (2000), with the changes that the bundled models
showed to be needed (docs/method.md §5):

1. Boundaries. Both boundary loops go onto the unit circle: by a boundary match
   (:mod:`embryo_viewer.core.correspond.junctions`: corners to corners, shared borders by
   arc length) or, without one, by arc length from corresponding start points.
2. Disks. Each partition is mapped into its disk by a *spread* map
   (:mod:`embryo_viewer.core.correspond.spread`): the cotangent harmonic map (positive part
   of the weights) re-weighted until no region is crowded. A plain harmonic
   map of a limb squeezes the hand into about 1e-10 of the disk, and the digits
   could then only be reached through a few source vertices.
3. Landmarks. The source disk is warped, fold-free, so that the landmarks'
   images go to their pairs' images (``_landmark_warp``).
4. Geometry. Each source vertex is pulled towards the disk image of its closest
   target point (after W' the surfaces are close), under the spread map's own
   smoothing, let go where the pulls fold the map (``guided_map``).
5. Location. Every source vertex is located in the target's disk; its
   barycentric position on the target surface is H. Triangles that land turned
   over (a chord cutting a corner of the target's boundary curve) are relaxed
   in the disk (``_untangle``).
6. Mending (:mod:`embryo_viewer.core.repair.mend`, called by
   :mod:`embryo_viewer.core.morph.partitioned` once every partition has its H, on the
   whole morph's path). Triangles turned over on the path, or degenerate at its end
   or on the way, are mended on the target surface, where the disk cannot: a free corner
   behind a boundary chord goes in front of it; and target vertices left far
   from H (tips smaller than a source edge) are reached for.

Every step keeps the source disk map free of folded triangles, so H is one-to-one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from embryo_viewer.core.correspond.guided import guided_map, nearest_to_folds
from embryo_viewer.core.correspond.harmonic import (
    boundary_arc_lengths,
    boundary_loop,
    circle_by_arc_length,
    signed_areas_2d,
)
from embryo_viewer.core.correspond.junctions import BoundaryMatch
from embryo_viewer.core.correspond.spread import spread_disk_map
from embryo_viewer.core.evaluate.quality import unit_normals
from embryo_viewer.core.geometry.closest import barycentric, closest_points
from embryo_viewer.core.geometry.locate import TriangleLocator
from embryo_viewer.core.geometry.mesh import Mesh, vertices_around

__all__ = ["Correspondence", "harmonic_correspondence"]


@dataclass(frozen=True)
class Correspondence:
    """H for the vertices of one source partition.

    Attributes:
        H: (k, 3) float64 target position of each source-partition vertex.
        source_uv, target_uv: the final disk maps (k, 2) and (k_t, 2).
        smoothing: the smoothing weight lam of the guided map (see ``guided_map``;
            inf when the pulls could not be kept and the warped spread map is used).
        landmark_error_uv: RMS distance of the landmark images in the disk (radius 1).
        folds: triangles of the source disk map that are folded (0: H is one-to-one).
        turned: source triangles left turned over: from :func:`harmonic_correspondence`,
            those that land against their W'(1) orientation after ``_untangle``;
            in a morph's pieces (:mod:`embryo_viewer.core.morph.partitioned`), those still
            turned over at some step of the whole path, or degenerate at its end or
            on the way, after the mending step (:func:`triangles_to_mend`).
        spread_rounds: re-weighting rounds of the source and target spread maps.
    """

    H: np.ndarray
    source_uv: np.ndarray
    target_uv: np.ndarray
    smoothing: float
    landmark_error_uv: float
    folds: int
    turned: int
    spread_rounds: tuple[int, int]


def _uv_of_points(mesh: Mesh, U: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Disk positions (p, 2) of surface points (p, 3) by barycentric interpolation."""
    if len(points) == 0:
        return np.zeros((0, 2))
    q, face, _ = closest_points(mesh.V, mesh.F, points)
    bary = barycentric(q, *(mesh.V[mesh.F[face, i]] for i in range(3)))
    return np.einsum("ij,ijk->ik", bary, U[mesh.F[face]])


Field = Callable[[np.ndarray], np.ndarray]


def _gaussian_field(p: np.ndarray, values: np.ndarray, width: float) -> Field:
    """The Gaussian interpolant (width ``width``) of ``values`` (k, 2) at ``p`` (k, 2):
    a function of points (n, 2) -> (n, 2)."""
    phi = np.exp(-np.sum((p[:, None] - p[None]) ** 2, axis=2) / width**2)
    coef = np.linalg.solve(phi + 1e-9 * np.eye(len(p)), values)
    return lambda x: np.exp(-np.sum((x[:, None] - p[None]) ** 2, axis=2) / width**2) @ coef


def _tps_kernel(d2: np.ndarray) -> np.ndarray:
    """The thin-plate spline's r^2 log r, from squared distances."""
    return 0.5 * d2 * np.log(np.where(d2 > 0.0, d2, 1.0))


def _thin_plate_field(p: np.ndarray, values: np.ndarray, width: float) -> Field:
    """The thin-plate spline through ``values`` (k, 2) at ``p`` (k, 2), with its affine
    part (a constant one for fewer than 3 landmarks): the interpolant of least bending,
    which moves a cluster of close landmarks together instead of oscillating between
    them. ``width`` is not used (the Gaussian's signature)."""
    k = len(p)
    P = np.concatenate([np.ones((k, 1)), p], axis=1) if k >= 3 else np.ones((k, 1))
    m = P.shape[1]
    A = np.zeros((k + m, k + m))
    A[:k, :k] = _tps_kernel(np.sum((p[:, None] - p[None]) ** 2, axis=2))
    A[:k, k:], A[k:, :k] = P, P.T
    rhs = np.concatenate([values, np.zeros((m, 2))])
    sol = np.linalg.lstsq(A + 1e-12 * np.eye(k + m), rhs, rcond=None)[0]
    w, a = sol[:k], sol[k:]

    def field(x: np.ndarray) -> np.ndarray:
        Px = np.concatenate([np.ones((len(x), 1)), x], axis=1)[:, :m]
        return _tps_kernel(np.sum((x[:, None] - p[None]) ** 2, axis=2)) @ w + Px @ a

    return field


def _landmark_warp(
    F: np.ndarray,
    loop: np.ndarray,
    U: np.ndarray,
    verts: np.ndarray,
    goal: np.ndarray,
    steps: int = 10,
    width: float = 0.2,
) -> np.ndarray:
    """Move the disk positions ``U`` (n, 2) of the triangles ``F`` so that ``verts`` (p,)
    reach ``goal`` (p, 2), never folding a triangle; the boundary ``loop`` stays put.

    The warp of Gaussians (:func:`_warp_with`); where it leaves a landmark short (the
    Gaussians of close landmarks oscillate between them, and the folds that makes
    stop it), the warp of a thin-plate spline too, and the one that brings the
    landmarks nearer their goals is kept.
    """
    out = _warp_with(_gaussian_field, F, loop, U, verts, goal, steps, width)
    if len(verts) == 0:
        return out
    short = np.linalg.norm(out[verts] - goal, axis=1)
    if short.max() <= 1e-9:
        return out
    other = _warp_with(_thin_plate_field, F, loop, U, verts, goal, steps, width)
    if np.sum(np.linalg.norm(other[verts] - goal, axis=1) ** 2) < np.sum(short**2):
        return other
    return out


def _warp_with(
    interpolant: Callable[[np.ndarray, np.ndarray, float], Field],
    F: np.ndarray,
    loop: np.ndarray,
    U: np.ndarray,
    verts: np.ndarray,
    goal: np.ndarray,
    steps: int,
    width: float,
) -> np.ndarray:
    """The landmark warp with one interpolant of the landmarks' displacements.

    In ``steps`` rounds each landmark vertex is moved by its remaining displacement over
    the rounds left. The displacement of the whole disk is a smooth field through the
    landmarks' displacements (``interpolant(p, values, width)``: the Gaussians of
    ``width`` (disk radius 1) centred on them, or the thin-plate spline), times
    ``1 - |x|^2`` so that it vanishes on the circle. Each round is applied with the
    largest step in 1, 1/2, ..., 1/64 that folds nothing, so the warp is fold-free
    whatever the landmarks ask; a landmark that cannot get there (its pair would turn
    the disk over) stays short.
    """
    verts, first = np.unique(verts, return_index=True)
    goal = goal[first]
    cur = U.copy()
    left = steps
    while left > 0 and len(verts):
        falloff = np.clip(1.0 - np.sum(cur**2, axis=1), 0.0, None)
        falloff[loop] = 0.0
        p = cur[verts]
        want = (goal - p) / left
        bp = np.maximum(np.clip(1.0 - np.sum(p**2, axis=1), 0.0, None), 1e-3)
        field = interpolant(p, want / bp[:, None], width)(cur)
        d = falloff[:, None] * field
        d[verts] = want
        step = 1.0
        while True:
            trial = cur + step * d
            bad = signed_areas_2d(trial, F) <= 0
            if not bad.any():
                cur = trial
                left -= 1
                break
            if step < 1.0 / 64.0:
                # jammed: the landmark nearest the folds asks for an arrangement the
                # other side does not have; it is let go and the round made again
                keep = np.arange(len(verts)) != nearest_to_folds(p, trial, F, bad)
                verts, goal = verts[keep], goal[keep]
                break
            step /= 2.0
    return cur


def _untangle(
    source: Mesh,
    loop: np.ndarray,
    Us: np.ndarray,
    target: Mesh,
    locator: TriangleLocator,
    Hb: np.ndarray | None,
    rounds: int = 30,
) -> tuple[np.ndarray, np.ndarray, int]:
    """H from the source disk ``Us`` (k, 2), with the triangles that land turned over
    on the target relaxed in the disk until none is left (or ``rounds`` are spent).

    A source triangle lands turned over when its normal on the target (its corners at
    H) points against its normal on the W'(1)-deformed source, the orientation the
    path comes from. This happens next to the boundary, where a chord of the
    target's boundary curve cuts a corner, and where a thin triangle spans a crease.
    Each round moves the interior corners of those triangles (and their rings) to
    the mean of their neighbours in the disk (those next to the boundary further in),
    a step that is kept only where it folds nothing in the disk. Returns the disk
    positions, H (k, 3) and the triangles still turned over.
    """
    F = source.F
    normals = unit_normals(source.V, source.F)  # the W'(1)-deformed source: the path's orientation
    fixed = np.zeros(source.n_vertices, dtype=bool)
    fixed[loop] = True
    ring = source.vertex_neighbours
    deg = np.asarray(ring.sum(axis=1)).ravel()
    U = Us.copy()
    face, bary = locator.locate(U)
    changed = np.ones(source.n_vertices, dtype=bool)
    bad = np.zeros(len(F), dtype=bool)
    for _ in range(rounds + 1):
        if not changed.all():  # only the vertices moved last round are located again
            idx = np.flatnonzero(changed)
            face[idx], bary[idx] = locator.locate(U[idx])
        H = np.einsum("ij,ijk->ik", bary, target.V[target.F[face]])
        if Hb is not None:
            H[loop] = Hb
        a, b, c = H[F[:, 0]], H[F[:, 1]], H[F[:, 2]]
        bad = np.einsum("ij,ij->i", np.cross(b - a, c - a), normals) <= 0
        if not bad.any():
            break
        corners = np.zeros(source.n_vertices, dtype=bool)
        corners[F[bad].ravel()] = True
        move = vertices_around(ring, corners, 1) & ~fixed
        if not move.any():
            break
        trial = U.copy()
        trial[move] = (ring @ U)[move] / deg[move, None]
        # a corner next to the boundary goes further in: the chord of the target's
        # boundary curve cuts its corner
        edge = np.zeros(source.n_vertices, dtype=bool)
        edge[F[bad & fixed[F].any(axis=1)].ravel()] = True
        edge &= ~fixed
        r = np.linalg.norm(trial[edge], axis=1, keepdims=True)
        trial[edge] *= np.maximum(1.0 - 1.5 * (1.0 - r), 0.5 * r) / np.maximum(r, 1e-300)
        folded = signed_areas_2d(trial, F) <= 0
        if folded.any():  # keep the old positions around the new folds
            keep = np.zeros(source.n_vertices, dtype=bool)
            keep[F[folded].ravel()] = True
            trial[keep] = U[keep]
            if (signed_areas_2d(trial, F) <= 0).any():
                break
        changed = np.any(trial != U, axis=1)
        U = trial
    return U, H, int(bad.sum())


def _matched_boundary(
    target: Mesh, tloop: np.ndarray, match: BoundaryMatch
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Target circle (k_t, 2) by arc length, the source boundary on it (k_s, 2) and the
    source boundary's target points (k_s, 3) from a boundary match."""
    seg = boundary_arc_lengths(target.V[tloop])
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
            (:func:`~embryo_viewer.core.correspond.junctions.match_boundaries`); the boundary
            vertices are then sent exactly there. Default: both loops by arc
            length, started at the target point nearest the first source vertex.
    """
    sloop, tloop = boundary_loop(source.F), boundary_loop(target.F)
    Hb = None
    if boundary is not None:
        if len(boundary.pos) != len(sloop):
            raise ValueError("the boundary match does not belong to this partition")
        circle_t, circle_s, Hb = _matched_boundary(target, tloop, boundary)
    else:
        # start the target circle at the boundary point nearest the source's first vertex
        k = int(np.argmin(np.linalg.norm(target.V[tloop] - source.V[sloop[0]], axis=1)))
        circle_s = circle_by_arc_length(source.V, sloop)
        # positions for the rolled loop's order, put back in tloop's order
        circle_t = np.roll(circle_by_arc_length(target.V, np.roll(tloop, -k)), k, axis=0)
    # both disks uncrowded (a harmonic map of a limb squeezes the hand into ~1e-10 of it)
    sspread = spread_disk_map(source, sloop, circle_s)
    tspread = spread_disk_map(target, tloop, circle_t)
    Us, Ut = sspread.U, tspread.U
    err = 0.0
    has_lm = source_landmarks is not None and len(source_landmarks) > 0
    if has_lm:
        assert source_landmarks is not None and target_landmarks is not None
        dst_uv = _uv_of_points(target, Ut, target_landmarks)
        verts = np.array(
            [int(np.argmin(np.sum((source.V - p) ** 2, axis=1))) for p in source_landmarks]
        )
        inner = ~np.isin(verts, sloop)
        verts, anchor = verts[inner], dst_uv[inner]
        Us = _landmark_warp(source.F, sloop, Us, verts, anchor)
    else:
        verts, anchor = np.zeros(0, dtype=np.int64), np.zeros((0, 2))
    Us, lam, folds = guided_map(source, sloop, Us, sspread.L, target, Ut, verts, anchor)
    if has_lm:
        assert source_landmarks is not None
        moved = _uv_of_points(source, Us, source_landmarks)
        err = float(np.sqrt(np.mean(np.sum((moved - dst_uv) ** 2, axis=1))))
    Us, H, turned = _untangle(source, sloop, Us, target, TriangleLocator(Ut, target.F), Hb)
    return Correspondence(H, Us, Ut, lam, err, folds, turned, (sspread.rounds, tspread.rounds))
