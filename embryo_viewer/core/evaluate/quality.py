"""How good a morph is as geometry: W(1) on the target, covering it, no inverted triangles.

A triangle's orientation is tracked along the path from the source: between two
consecutive steps a triangle *turns over* when its normal reverses
(``n_k . n_(k+1) <= 0``, which a smooth motion cannot do in 1/100 of the time
without passing through a degenerate triangle). A triangle is *flipped* at a step
when it has turned over an odd number of times since the source. A large rigid
rotation of a part (a bending limb) therefore flips nothing, unlike a comparison
with the source's normals.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from embryo_viewer.core.geometry.locate import closest_points_fast
from embryo_viewer.core.geometry.mesh import Mesh

__all__ = [
    "ALONG_ANGLE",
    "FOLD_ANGLE",
    "MorphQuality",
    "folded_on",
    "degenerate_below",
    "flip_history",
    "folded_triangles",
    "morph_quality",
    "normals_under",
    "path_triangles",
    "triangle_quality",
    "unit_normals",
]


@dataclass(frozen=True)
class MorphQuality:
    """Distances are fractions of the target's bounding-box diagonal.

    Attributes:
        max_distance_to_target: largest distance of a W(1) vertex from the target surface.
        hausdorff_target_to_result: largest distance of a target vertex from W(1).
        flipped_faces: the most triangles flipped at any step (see the module).
        min_triangle_quality: the smallest ``4 sqrt(3) area / sum of squared edges`` on
            the path (1 for an equilateral triangle, 0 for a degenerate one).
        folded_faces: triangles of W(1) that face more than :data:`FOLD_ANGLE` degrees
            away from a triangle sharing an edge (a pleat: the shading shows it as a
            dark crease, though no triangle turned over on the way), unless the target
            surface under them turns that way too (:func:`folded_triangles`).
    """

    max_distance_to_target: float
    hausdorff_target_to_result: float
    flipped_faces: int
    min_triangle_quality: float
    folded_faces: int = 0


#: two triangles sharing an edge that face more than this many degrees apart are a fold
FOLD_ANGLE = 120.0
#: ... unless each faces within this many degrees of the surface it lies on, and that
#: surface itself turns more than 90 degrees between them (a fingertip smaller than an
#: edge: the fold is the target's own shape, not a pleat)
ALONG_ANGLE = 60.0


def folded_triangles(
    P: np.ndarray,
    F: np.ndarray,
    pairs: tuple[np.ndarray, np.ndarray],
    along: Callable[[np.ndarray], np.ndarray] | None = None,
) -> np.ndarray:
    """(m,) bool: the triangles F at P (n, 3) that face more than :data:`FOLD_ANGLE`
    degrees away from a neighbour; ``pairs`` (two (p,) int64 arrays) are the
    edge-sharing triangle pairs to test (both orders, e.g. :attr:`Mesh.face_neighbours`'
    COO; a triangle in no pair's first place is not tested).

    ``along``, optional: given (j,) int64 triangles, the (j, 3) unit normals of the
    surface they lie on (:func:`normals_under`; asked only for the triangles of folded
    pairs). A fold is then not counted where both triangles face within
    :data:`ALONG_ANGLE` degrees of their surface and the surface itself turns more
    than 90 degrees between them.
    """
    a, b = pairs
    na, nb = unit_normals(P, F[a]), unit_normals(P, F[b])
    fold = np.einsum("ij,ij->i", na, nb) < np.cos(np.radians(FOLD_ANGLE))
    if along is not None and fold.any():
        i = np.flatnonzero(fold)
        s = along(np.concatenate([a[i], b[i]]))
        sa, sb = s[: len(i)], s[len(i) :]
        near = np.cos(np.radians(ALONG_ANGLE))
        shape = (
            (np.einsum("ij,ij->i", na[i], sa) > near)
            & (np.einsum("ij,ij->i", nb[i], sb) > near)
            & (np.einsum("ij,ij->i", sa, sb) < 0.0)
        )
        fold[i[shape]] = False
    out = np.zeros(len(F), dtype=bool)
    out[a[fold]] = True
    return out


def folded_on(source: Mesh, P: np.ndarray, target: Mesh) -> np.ndarray:
    """(m,) bool: the triangles of ``source`` at P (n, 3) (W(1), on ``target``) folded
    against a neighbour, by the rule of :func:`folded_triangles` with the target's
    normals under them (``evaluate``'s ``folded_faces``)."""
    pairs = source.face_neighbours.tocoo()
    along = normals_under(P, source.F, target)
    return folded_triangles(P, source.F, (pairs.row, pairs.col), along)


def normals_under(
    P: np.ndarray, F: np.ndarray, surface: Mesh
) -> Callable[[np.ndarray], np.ndarray]:
    """The ``along`` of :func:`folded_triangles` for triangles F at P (n, 3) on
    ``surface``: the unit normal of ``surface`` where each asked triangle has its
    centroid nearest."""
    normals = unit_normals(surface.V, surface.F)

    def along(faces: np.ndarray) -> np.ndarray:
        centroids = P[F[faces]].mean(axis=1)
        _, _, face = closest_points_fast(surface.V, surface.F, centroids, return_face=True)
        return normals[face]

    return along


def unit_normals(P: np.ndarray, F: np.ndarray) -> np.ndarray:
    """(m, 3) unit normals of triangles F at P (n, 3) (0 for a degenerate one)."""
    a, b, c = (P[F[:, i]] for i in range(3))
    n = np.cross(b - a, c - a)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)


def _normals(P: np.ndarray, F: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a, b, c = P[F[:, 0]], P[F[:, 1]], P[F[:, 2]]
    n = np.cross(b - a, c - a)
    lsum = np.sum((b - a) ** 2, axis=1) + np.sum((c - b) ** 2, axis=1)
    lsum += np.sum((a - c) ** 2, axis=1)
    q = 2.0 * np.sqrt(3.0) * np.linalg.norm(n, axis=1) / np.maximum(lsum, 1e-300)
    return n, q


def triangle_quality(P: np.ndarray, F: np.ndarray) -> np.ndarray:
    """(m,) ``4 sqrt(3) area / sum of squared edges`` of triangles F at P (n, 3):
    1 for an equilateral triangle, 0 for a degenerate one."""
    return _normals(P, F)[1]


def _corner_normals(P: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """(3, m) the normals of the triangles ``corners`` (3, m) at P (n, 3), by coordinate
    (one gather per coordinate and corner: much cheaper than a cross product of
    gathered (m, 3) rows)."""
    x, y, z = (np.ascontiguousarray(P[:, i]) for i in range(3))
    a, b, c = corners
    ux, uy, uz = x[b] - x[a], y[b] - y[a], z[b] - z[a]
    vx, vy, vz = x[c] - x[a], y[c] - y[a], z[c] - z[a]
    return np.stack([uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx])


def degenerate_below(P0: np.ndarray) -> float:
    """|n|^2 under which a triangle of a path that starts at P0 (n, 3) is degenerate."""
    return 1e-24 * float(np.ptp(P0, axis=0).max()) ** 4


def _turn(n: np.ndarray, ref: np.ndarray, tiny: float) -> np.ndarray:
    """(m,) bool: the triangles whose normal ``n`` (3, m) reverses against ``ref``; the
    proper ones' normals become the reference (``ref`` updated in place): a triangle
    degenerate at this step keeps its last proper normal."""
    ok = np.einsum("ij,ij->j", n, n) > tiny
    turned = ok & (np.einsum("ij,ij->j", n, ref) <= 0)
    if ok.all():
        ref[:] = n
    else:
        ref[:, ok] = n[:, ok]
    return turned


def path_triangles(
    evaluate: Callable[[float], np.ndarray],
    F: np.ndarray,
    steps: int = 100,
    quality: bool = True,
    stop_above: int | None = None,
) -> tuple[int, float, np.ndarray]:
    """Walk t = k / steps: the most flipped triangles at a step, the smallest triangle
    quality (nan with ``quality=False``, which skips it), and the (m,) bool triangles
    flipped at t = 1. With ``stop_above``, the walk ends at the first step where more
    than that many are flipped (the count is then a lower bound, the rest of the
    walk's results those of that step)."""

    corners = np.ascontiguousarray(np.asarray(F, dtype=np.int64).T)  # (3, m)

    def quality_of(P: np.ndarray) -> float:
        return float(_normals(P, F)[1].min()) if quality else float("nan")

    P0 = evaluate(0.0)
    ref, qmin = _corner_normals(P0, corners), quality_of(P0)
    tiny = degenerate_below(P0)
    flipped = np.zeros(len(F), dtype=bool)
    worst = 0
    for k in range(1, steps + 1):
        P = evaluate(k / steps)
        q = quality_of(P)
        flipped ^= _turn(_corner_normals(P, corners), ref, tiny)
        worst = max(worst, int(np.count_nonzero(flipped)))
        qmin = min(qmin, q)
        if stop_above is not None and worst > stop_above:
            break
    return worst, qmin, flipped


def flip_history(frames: np.ndarray, F: np.ndarray, tiny: float) -> np.ndarray:
    """(S, m) bool: the triangles ``F`` (m, 3) flipped at each step k = 1..S of the path
    ``frames`` (S + 1, n, 3), as :func:`path_triangles` counts them (its worst is the
    most of a row); ``tiny`` from :func:`degenerate_below` of the path's start. Each
    triangle's history depends on its own corners' paths alone."""
    corners = np.ascontiguousarray(np.asarray(F, dtype=np.int64).reshape(-1, 3).T)
    out = np.zeros((len(frames) - 1, corners.shape[1]), dtype=bool)
    ref = _corner_normals(frames[0], corners)
    flipped = np.zeros(corners.shape[1], dtype=bool)
    for k in range(1, len(frames)):
        flipped ^= _turn(_corner_normals(frames[k], corners), ref, tiny)
        out[k - 1] = flipped
    return out


def morph_quality(
    source: Mesh, target: Mesh, evaluate: Callable[[float], np.ndarray], steps: int = 100
) -> MorphQuality:
    """The quality of the path ``evaluate(t)`` (n, 3) of ``source``'s vertices onto ``target``."""
    end = evaluate(1.0)
    diag = target.bbox_diagonal
    _, d_on = closest_points_fast(target.V, target.F, end)
    _, d_cover = closest_points_fast(end, source.F, target.V)
    worst, qmin, _ = path_triangles(evaluate, source.F, steps)
    folds = int(np.count_nonzero(folded_on(source, end, target)))
    return MorphQuality(float(d_on.max() / diag), float(d_cover.max() / diag), worst, qmin, folds)
