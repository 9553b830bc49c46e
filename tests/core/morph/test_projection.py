"""The monotone projection: moves at keyframes that keep each edge going one way, 0 at
both ends, bounded, kept only where they help, and saved with the build."""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.evaluate.criterion import evaluate_trajectory
from embryo_viewer.core.morph import build as build_module
from embryo_viewer.core.morph.build import build_morphs
from embryo_viewer.core.morph.morph_record import morphs_from_record, record_of
from embryo_viewer.core.morph.projection import MAX_MOVE, Projection, gated, project
from embryo_viewer.validation.known import known_cases


def _case(name: str):  # type: ignore[no-untyped-def]
    return next(c for c in known_cases() if c.name == name)


def _built(case):  # type: ignore[no-untyped-def]
    return build_morphs(
        case.source,
        case.target,
        case.landmarks_source,
        case.landmarks_target,
        methods=("linear", "proposed"),
    )


def test_the_projection_keeps_the_ends_and_bounds_its_moves() -> None:
    case = _case("twist")
    proposed = _built(case)["proposed"]
    p = proposed.projection
    assert p is not None  # a twist's edges dip and come back: the projection helps
    np.testing.assert_array_equal(proposed.evaluate(0.0), case.source.V)
    np.testing.assert_array_equal(proposed.evaluate(1.0), case.target.V)
    assert not p.at(0.0).any() and not p.at(1.0).any()
    diagonal = float(np.linalg.norm(np.ptp(case.source.V, axis=0)))
    lengths = np.sqrt(np.einsum("kjc,kjc->kj", p.moves, p.moves))
    assert lengths.max() <= MAX_MOVE * diagonal * (1 + 1e-12)
    assert p.largest == lengths.max() / diagonal
    # the moves pass through the keyframes', and their speed has no jump at one
    k = p.keyframes
    np.testing.assert_allclose(p.at(3 / k), p.moves[3], atol=1e-15)
    h = 1e-6
    before = (p.at(3 / k) - p.at(3 / k - h)) / h
    after = (p.at(3 / k + h) - p.at(3 / k)) / h
    np.testing.assert_allclose(before, after, atol=1e-3 * np.abs(p.moves).max() * k + 1e-12)
    assert "monotone projection" in p.describe()


def test_the_projection_makes_more_edges_keep_one_way_by_both_rules() -> None:
    case = _case("twist (remeshed)")
    proposed = _built(case)["proposed"]
    assert proposed.projection is not None
    bare = proposed.projected(None)
    edges = case.source.edges
    with_moves = evaluate_trajectory(proposed.evaluate, edges, 100)
    without = evaluate_trajectory(bare.evaluate, edges, 100)
    assert with_moves.robust_monotone_ratio > without.robust_monotone_ratio + 0.02
    assert with_moves.monotone_edge_ratio >= without.monotone_edge_ratio
    assert proposed.projection.before == without.robust_monotone_ratio
    assert proposed.projection.after == with_moves.robust_monotone_ratio


def test_a_path_that_is_monotone_already_is_not_projected() -> None:
    case = _case("rotation")
    proposed = _built(case)["proposed"]
    assert proposed.projection is None
    V, edges = case.source.V, case.source.edges
    assert gated(proposed.evaluate, V, edges, case.source.F) is None
    verts, moves = project(proposed.evaluate, edges, 1.0)
    assert len(verts) == 0 and moves.shape == (21, 0, 3)  # nothing to move


def test_the_gate_refuses_moves_that_turn_triangles_over(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Moves that fold the surface are never kept, however monotone they make it."""
    case = _case("twist")
    proposed = _built(case)["proposed"].projected(None)
    V, F = case.source.V, case.source.F
    n = len(V)

    def folding(frame, edges, diagonal, keyframes=20, give_back=1e-3):  # type: ignore[no-untyped-def]
        moves = np.zeros((keyframes + 1, n, 3))
        moves[1:-1] = -2.0 * (V - V.mean(axis=0))  # every vertex through the centre
        return np.arange(n), moves

    from embryo_viewer.core.morph import projection

    monkeypatch.setattr(projection, "project", folding)
    assert gated(proposed.evaluate, V, case.source.edges, F) is None


def test_a_projected_morph_comes_back_from_its_record_bit_identical() -> None:
    case = _case("twist")
    built = _built(case)
    record = record_of(built)
    assert record is not None
    meta, arrays = record
    assert meta["projection"] is not None and "projection_moves" in arrays
    back = morphs_from_record(meta, arrays, case.source, case.target, ("linear", "proposed"))
    assert isinstance(back["proposed"].projection, Projection)
    for t in (0.0, 0.13, 0.5, 0.77, 1.0):
        np.testing.assert_array_equal(back["proposed"].evaluate(t), built["proposed"].evaluate(t))


def test_a_restricted_morph_carries_the_moves_of_its_vertices() -> None:
    case = _case("twist")
    proposed = _built(case)["proposed"]
    V, F = case.source.V, case.source.F
    keep = np.arange(0, len(V), 2)
    local = np.full(len(V), -1)
    local[keep] = np.arange(len(keep))
    faces = local[F[(local[F] >= 0).all(axis=1)]]
    part = proposed.restricted(keep, faces)
    assert part.projection is not None
    for t in (0.21, 0.5):
        if all(p.trajectory.form != "arap" for p in proposed.pieces):
            np.testing.assert_allclose(part.evaluate(t), proposed.evaluate(t)[keep], atol=1e-12)
        moved = np.zeros((len(V), 3))
        moved[proposed.projection.verts] = proposed.projection.at(t)
        mine = np.zeros((len(keep), 3))
        mine[part.projection.verts] = part.projection.at(t)
        np.testing.assert_array_equal(mine, moved[keep])


def test_every_build_goes_through_the_gate(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    calls = []
    real = build_module.gated

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        calls.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(build_module, "gated", spy)
    _built(_case("bend"))
    assert calls == [1]


def test_the_app_and_evaluate_say_what_the_projection_moved() -> None:
    from embryo_viewer.app.document.summaries import trajectory_reasons

    proposed = _built(_case("twist"))["proposed"]
    assert proposed.projection is not None
    last = trajectory_reasons(proposed).splitlines()[-1]
    assert last == proposed.projection.describe()
    assert f"{len(proposed.projection.verts):,} vertices moved" in last
