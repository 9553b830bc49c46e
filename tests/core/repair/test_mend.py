"""Mending H on the target surface (core/repair/: mend, path, editor, reach): the path
walk, turned triangles mended, far target vertices reached, and nothing else broken on the way."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.core.evaluate.quality import (
    ALONG_ANGLE,
    FOLD_ANGLE,
    folded_triangles,
    path_triangles,
    unit_normals,
)
from embryo_viewer.core.geometry.locate import (
    SurfaceProjector,
    closest_points_fast,
    may_come_within,
)
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.repair import reach as reach_module
from embryo_viewer.core.repair.coverage import Coverage
from embryo_viewer.core.repair.editor import Editor
from embryo_viewer.core.repair.mend import mend_on_surface
from embryo_viewer.core.repair.path import path_flipped, path_walk, to_mend, triangles_to_mend
from embryo_viewer.core.repair.reach import reach_on_surface
from tests.shapes import grid


def test_path_walk_is_the_quality_walk_all_steps_at_once() -> None:
    rng = np.random.default_rng(1)
    K = 20
    for trial in range(60):
        F = rng.integers(0, 12, (30, 3))
        F = F[(F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 0] != F[:, 2])]
        frames = np.cumsum(0.3 * rng.normal(size=(K + 1, 12, 3)), axis=0)
        if trial % 3 == 0:  # a few steps where every triangle is degenerate
            frames[5:9, :, 2] = 0.0
            frames[5:9, :, 1] = frames[5:9, :, 0]
        H = rng.normal(size=(12, 3))
        R = H - frames[-1]

        def at(t: float, frames: np.ndarray = frames, R: np.ndarray = R) -> np.ndarray:
            return frames[round(t * K)] + t * R

        worst, qmin, flipped = path_triangles(at, F, K)
        w, f, q = path_walk(frames, H, F)
        assert w == worst
        np.testing.assert_array_equal(f, flipped)
        assert abs(q - qmin) <= 1e-12
        fast = path_triangles(at, F, K, quality=False)  # the walk without the quality
        assert fast[0] == worst
        np.testing.assert_array_equal(fast[2], flipped)


def test_path_flipped_counts_turns_not_rotations() -> None:
    F = np.array([[0, 1, 2]])
    V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    # W'(t): a half turn about the x axis, in 50 steps; H = W'(1) V: no residual
    angles = np.linspace(0.0, np.pi, 51)
    rot = np.stack(
        [
            np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
            for a in angles
        ]
    )
    frames = np.einsum("kij,nj->kni", rot, V)
    assert not path_flipped(frames, frames[-1], F).any()  # turned smoothly: no flip
    # no W'(t) motion; the residual pulls the third corner through the opposite edge
    still = np.repeat(V[None], 51, axis=0)
    H = V.copy()
    H[2] = [0.5, -1.0, 0.0]
    assert path_flipped(still, H, F).all()
    H[2] = [0.5, 2.0, 0.0]  # the same corner moved the other way: no flip
    assert not path_flipped(still, H, F).any()


def test_a_triangle_turned_over_and_back_on_the_way_is_to_mend() -> None:
    F = np.array([[0, 1, 2]])
    V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    still = np.repeat(V[None], 101, axis=0)
    # straight to x -> -2x, y -> -y / 2: the same orientation at the end, but the
    # area (1 - t)^2 - 2.5 t (1 - t) + t^2 is negative for t in (0.29, 0.71)
    H = V * [-2.0, -0.5, 1.0]
    assert not path_flipped(still, H, F).any()
    assert triangles_to_mend(still, H, F).all()
    assert path_walk(still, H, F)[0] == 1  # evaluate's flipped_faces counts it


def test_a_triangle_nearly_degenerate_on_the_way_is_to_mend() -> None:
    F = np.array([[0, 1, 2]])
    V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    t = np.linspace(0.0, 1.0, 101)
    for squeeze, expected in ((0.9995, True), (0.99, False)):
        # W'(t) flattens the triangle towards its y axis and back; H = W'(1) = V
        frames = (
            V[None] * np.stack([1.0 - squeeze * np.sin(np.pi * t), *[np.ones(101)] * 2], 1)[:, None]
        )
        assert not path_flipped(frames, V, F).any()  # never turned over
        # quality 9e-4 at t = 0.5 (below DEGENERATE_QUALITY), or 0.017
        assert triangles_to_mend(frames, V, F).tolist() == [expected]
    # a sliver of the source itself (quality 1.7e-4) that H makes whole at the end is
    # no thinner on the way than the source made it: not the path's to mend
    thin = V * [1e-4, 1.0, 1.0]
    still = np.repeat(thin[None], 101, axis=0)
    assert path_walk(still, V, F)[2] < 1e-3
    assert not triangles_to_mend(still, V, F).any()
    # the rule itself: thinner on the way than at the start, and below the threshold
    never = np.zeros((3, 100), dtype=bool)
    q_way = np.array([1.7e-5, 1.7e-4, 5e-3])
    q_end, q_start = np.full(3, 0.5), np.array([1.7e-4, 1.7e-4, 0.9])
    assert to_mend(never, q_way, q_end, q_start).tolist() == [True, False, False]


def _folds(mesh: Mesh, P: np.ndarray) -> np.ndarray:
    """(m,) bool: triangles of ``mesh`` at P facing more than FOLD_ANGLE from a neighbour."""
    pairs = mesh.face_neighbours.tocoo()
    return folded_triangles(P, mesh.F, (pairs.row, pairs.col))


def test_a_pleat_is_a_fold_and_a_bend_is_not() -> None:
    V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1.0, 0.0], [0.5, -1.0, 0.0]])
    pair = Mesh(V, np.array([[0, 1, 2], [1, 0, 3]]))
    assert not _folds(pair, V).any()  # flat
    for degrees, folded in ((100.0, False), (150.0, True)):
        a = np.radians(degrees)  # the second triangle turned about the shared edge
        P = V.copy()
        P[3] = [0.5, -np.cos(a), np.sin(a)]
        assert _folds(pair, P).tolist() == [folded, folded]
    assert FOLD_ANGLE == 120.0


def _still(mesh: Mesh, steps: int = 20) -> np.ndarray:
    """W'(t) = identity: the source at every step, (steps + 1, n, 3)."""
    return np.repeat(mesh.V[None], steps + 1, axis=0)


def test_mend_turns_a_pushed_vertex_back_on_the_target_plane() -> None:
    source = grid(8)
    target = grid(21)  # the same square, another tessellation
    frames = _still(source)
    H = source.V.copy()
    v = int(np.argmin(np.linalg.norm(source.V - [0.5, 0.5, 0.0], axis=1)))
    H[v] += [0.2, 0.15, 0.0]  # past its neighbours: the triangles around it turn over
    bad = triangles_to_mend(frames, H, source.F)
    assert bad.sum() >= 2
    rim = source.boundary_vertices
    mended, left = mend_on_surface(source, rim, H, target, frames)
    assert not left.any()
    assert not triangles_to_mend(frames, mended, source.F).any()
    assert _folds(source, H).any() and not _folds(source, mended).any()
    np.testing.assert_array_equal(mended[rim], H[rim])  # the rim stays
    assert np.abs(mended[:, 2]).max() < 1e-12  # on the target
    assert mended[:, :2].min() >= -1e-12 and mended[:, :2].max() <= 1 + 1e-12


def test_reach_moves_a_corner_onto_a_tip_the_source_missed() -> None:
    source = grid(8)  # edges of 1/8
    fine = grid(48)
    V = fine.V.copy()
    tip = np.array([0.56, 0.44])  # a narrow bump between source vertices
    V[:, 2] = 0.06 * np.exp(-np.sum((V[:, :2] - tip) ** 2, axis=1) / 0.006)
    target = Mesh(V, fine.F)
    frames = _still(source)
    H = SurfaceProjector(target.V, target.F).closest(source.V)[0]
    apex = int(np.argmax(V[:, 2]))
    reach = 0.02
    before = closest_points_fast(H, source.F, V[[apex]])[1][0]
    assert before > 2 * reach
    assert not triangles_to_mend(frames, H, source.F).any()
    rim = source.boundary_vertices
    reached, far = reach_on_surface(source, rim, H, target, frames, reach)
    after = closest_points_fast(reached, source.F, V)[1]
    assert after[apex] <= reach
    np.testing.assert_array_equal(far, after > reach)
    # on the target, nothing turned over or degenerate, the rim where it was
    assert closest_points_fast(target.V, target.F, reached)[1].max() < 1e-9
    assert not triangles_to_mend(frames, reached, source.F).any()
    assert path_walk(frames, reached, source.F)[0] == 0
    np.testing.assert_array_equal(reached[rim], H[rim])
    assert not _folds(source, reached).any()
    # and no other target vertex is uncovered for it
    was = closest_points_fast(H, source.F, V)[1]
    assert np.all(after <= np.maximum(1.01 * was, reach) + 1e-12)


@pytest.mark.slow
def test_reach_drags_the_ring_along_where_one_corner_would_fold_its_fan(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    source = grid(8)
    fine = grid(64)
    V = fine.V.copy()
    # a tip taller and narrower than a source edge: one corner pulled up alone folds
    # or turns the triangles around it, so it only gets part of the way
    V[:, 2] = 0.12 * np.exp(-np.sum((V[:, :2] - [0.5, 0.5]) ** 2, axis=1) / 0.003)
    target = Mesh(V, fine.F)
    frames = _still(source)
    H = SurfaceProjector(target.V, target.F).closest(source.V)[0]
    apex = int(np.argmax(V[:, 2]))
    rim = source.boundary_vertices

    def reach(rings: int) -> tuple[np.ndarray, float]:
        monkeypatch.setattr(reach_module, "DRAG_RINGS", rings)
        reached, _ = reach_on_surface(source, rim, H, target, frames, 0.02)
        return reached, float(closest_points_fast(reached, source.F, V[[apex]])[1][0])

    before = float(closest_points_fast(H, source.F, V[[apex]])[1][0])
    rings = reach_module.DRAG_RINGS
    _, alone = reach(0)
    dragged, along = reach(rings)
    assert along < 0.8 * alone < before
    # and the drag breaks nothing: on the target, nothing turned over or folded, the
    # rim where it was, no other target vertex uncovered
    assert closest_points_fast(target.V, target.F, dragged)[1].max() < 1e-9
    assert not triangles_to_mend(frames, dragged, source.F).any()
    assert path_walk(frames, dragged, source.F)[0] == 0
    assert not _folds(source, dragged).any()
    np.testing.assert_array_equal(dragged[rim], H[rim])
    was = closest_points_fast(H, source.F, V)[1]
    after = closest_points_fast(dragged, source.F, V)[1]
    assert np.all(after <= np.maximum(1.01 * was, 0.02) + 1e-12)


def test_a_fold_the_target_has_is_not_a_pleat() -> None:
    V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1.0, 0.0], [0.5, -1.0, 0.0]])
    F = np.array([[0, 1, 2], [1, 0, 3]])
    pairs = (np.array([0, 1]), np.array([1, 0]))
    a = np.radians(150.0)
    P = V.copy()
    P[3] = [0.5, -np.cos(a), np.sin(a)]  # folded 150 degrees about the shared edge
    own = unit_normals(P, F)
    # over a fingertip the target turns as the triangles do: its own shape, no pleat
    assert not folded_triangles(P, F, pairs, lambda faces: own[faces]).any()
    # over a flat target one triangle faces against it: a pleat
    flat = np.tile([0.0, 0.0, 1.0], (2, 1))
    assert folded_triangles(P, F, pairs, lambda faces: flat[faces]).all()
    # nor is a fold excused where a triangle faces away from its own surface
    tilted = own.copy()
    tilted[1] = -own[1]
    assert folded_triangles(P, F, pairs, lambda faces: tilted[faces]).all()
    assert ALONG_ANGLE == 60.0


def test_small_closest_point_queries_match_the_search_trees() -> None:
    rng = np.random.default_rng(4)
    sheet = grid(6)
    V = sheet.V + 0.05 * rng.normal(size=sheet.V.shape)
    pts = rng.uniform(-0.2, 1.2, size=(30, 3))
    q, d, f = closest_points_fast(V, sheet.F, pts, return_face=True)  # all pairs (2,160)
    q2, d2, _ = SurfaceProjector(V, sheet.F).closest(pts)
    np.testing.assert_allclose(d, d2, atol=1e-12)
    np.testing.assert_allclose(q, q2, atol=1e-12)
    # the face given holds the point given
    tri = V[sheet.F[f]]
    assert np.all(
        np.linalg.norm(tri.mean(axis=1) - q, axis=1)
        <= np.max(np.linalg.norm(tri - tri.mean(axis=1)[:, None], axis=2), axis=1) + 1e-12
    )


def test_a_place_is_searched_where_the_fan_turns_over_least_and_stays_thickest() -> None:
    source = grid(8)
    target = grid(21)
    frames = _still(source)
    H = source.V.copy()
    v = int(np.argmin(np.linalg.norm(source.V - [0.5, 0.5, 0.0], axis=1)))
    H[v] += [0.2, 0.15, 0.0]  # past its neighbours: its fan turns over on the way
    ed = Editor(source, source.boundary_vertices, H, target, frames, None)
    fan = np.flatnonzero((source.F == v).any(axis=1))
    turned_before = int(triangles_to_mend(frames, H, source.F)[fan].sum())
    assert turned_before >= 2
    trial = H.copy()
    moves = 0
    while ed.place(trial, v):  # each move at most half an edge of its fan
        moves += 1
        assert moves < 20
    assert moves >= 2
    # only v moved, along the target plane, to where none of its triangles turns over
    moved = np.flatnonzero(np.any(trial != H, axis=1))
    assert moved.tolist() == [v]
    assert abs(trial[v, 2]) < 1e-12
    assert not triangles_to_mend(frames, trial, source.F)[fan].any()
    assert not _folds(source, trial).any()
    assert path_walk(frames, trial, source.F[fan])[2] > 0.1


def test_may_come_within_never_rules_out_a_point_that_is_within() -> None:
    rng = np.random.default_rng(7)
    sheet = grid(12)
    V = sheet.V + 0.03 * rng.normal(size=sheet.V.shape)
    pts = rng.uniform(-0.3, 1.3, size=(400, 3))
    d = closest_points_fast(V, sheet.F, pts)[1]
    limit = rng.uniform(0.0, 0.4, size=len(pts))
    maybe = may_come_within(V, sheet.F, pts, limit)
    assert maybe[d <= limit].all()  # never a false "no"
    assert not maybe.all()  # and it rules out most of the far ones
    assert np.mean(maybe[d > 2.0 * limit + 0.2]) < 0.5


def test_coverage_within_is_the_distance_to_the_trial_where_it_is_near() -> None:
    """The judge's question of the target vertices an edit takes further from its own
    triangles: how far the rest of the trial is, exactly where within the limit, on
    search trees built before earlier kept edits moved some triangles."""
    rng = np.random.default_rng(8)
    sheet = grid(16)  # 450 triangles: the search trees, not all pairs
    H = sheet.V + 0.02 * rng.normal(size=sheet.V.shape)
    target = Mesh(sheet.V + 0.01, sheet.F)
    cov = Coverage(target, sheet.F)
    pts = rng.uniform(-0.1, 1.1, size=(200, 3)) * [1.0, 1.0, 0.1]
    cov.of(H, np.arange(target.n_vertices))  # the trees built on H as it is now
    # an edit kept since: two corners moved, their triangles marked
    kept = H.copy()
    kept[[40, 41]] += [0.0, 0.0, 0.2]
    cov.kept(np.flatnonzero(np.isin(sheet.F, [40, 41]).any(axis=1)), np.zeros(0, int), np.zeros(0))
    # the trial moves one more corner; its triangles are left to the caller
    trial = kept.copy()
    trial[100] += [0.05, 0.0, 0.1]
    skip = np.flatnonzero((sheet.F == 100).any(axis=1))
    limit = rng.uniform(0.0, 0.15, size=len(pts))
    got = cov.within(kept, trial, pts, limit, skip)
    rest = np.setdiff1d(np.arange(len(sheet.F)), skip)
    truth = closest_points_fast(trial, sheet.F[rest], pts)[1]
    near = truth <= limit
    assert near.any() and (~near).any()
    np.testing.assert_array_equal(got[near], truth[near])
    assert np.isinf(got[~near]).all()
