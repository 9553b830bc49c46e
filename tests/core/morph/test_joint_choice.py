"""The pieces' choices settled together (core.morph.joint_choice.settle): the most
monotone assignment, but never one that turns a triangle at a junction over."""

from __future__ import annotations

import numpy as np

from benchmarks.joint_settle import settle_on_whole_paths
from embryo_viewer.core.evaluate.quality import degenerate_below, flip_history, path_triangles
from embryo_viewer.core.morph.candidates import Scored
from embryo_viewer.core.morph.joint_choice import Junctions, settle
from embryo_viewer.core.morph.trajectory import ARAP, LINEAR

STEPS = 10


def _still(points: np.ndarray) -> np.ndarray:
    """(STEPS + 1, j, 3): the points not moving."""
    return np.repeat(np.asarray(points, dtype=np.float64)[None], STEPS + 1, axis=0)


def _option(count: int) -> Scored:
    return Scored(LINEAR, 0.0, 0.0, count=count, judged=100)


def _two_pieces() -> tuple[list[list[Scored]], list[list[np.ndarray]], Junctions]:
    """Piece A holds the triangle (s, a1, a2) whose corner s is shared with piece B.
    A's one option keeps s at the origin; B's first option (the more monotone) sends
    its copy of s to (0, -4, 0), its second keeps it. The junction vertex follows the
    mean of its two copies: with B's first option it ends at (0, -2, 0), across the
    edge a1 a2 at y = -1, and the triangle turns over."""
    s = [0.0, 0.0, 0.0]
    a1, a2 = [1.0, -1.0, 0.0], [-1.0, -1.0, 0.0]
    t = np.linspace(0.0, 1.0, STEPS + 1)[:, None, None]
    # slots: 0 = s (in both pieces), 1 = a1, 2 = a2 (in A only), 3 = b (in B only)
    path_a = _still([s, a1, a2])
    b = [0.0, 3.0, 0.0]
    away = _still([s, b]) + t * np.array([[0.0, -4.0, 0.0], [0.0, 0.0, 0.0]])
    options = [[_option(50)], [_option(90), _option(60)]]
    paths = [[path_a], [away, _still([s, b])]]
    junctions = Junctions(
        slots=[np.array([0, 1, 2]), np.array([0, 3])],
        count=np.array([2.0, 1.0, 1.0, 1.0]),
        edges=np.array([[0, 3]]),
        faces=np.array([[0, 1, 2]]),
        scale=1.0,
        interior=[100, 100],
    )
    return options, paths, junctions


def test_the_more_monotone_option_is_refused_when_it_turns_a_junction_triangle_over() -> None:
    options, paths, junctions = _two_pieces()
    first = junctions.mean_paths([paths[0][0], paths[1][0]])
    second = junctions.mean_paths([paths[0][0], paths[1][1]])
    # B's first option alone would win on the criterion (90 against 60 monotone edges)...
    assert junctions.monotone(first, [0.5, 0.9]) > junctions.monotone(second, [0.5, 0.6])
    # ...but the mean path of the shared corner turns A's triangle over
    assert junctions.flips(first) == 1
    assert junctions.flips(second) == 0
    assert settle(options, paths, junctions) == [0, 1]


def test_without_a_turned_triangle_the_most_monotone_option_is_taken() -> None:
    options, paths, junctions = _two_pieces()
    # the same, the shared corner moving along the edge instead of across it
    t = np.linspace(0.0, 1.0, STEPS + 1)[:, None, None]
    paths[1][0] = _still([[0.0, 0.0, 0.0], [0.0, 3.0, 0.0]]) + t * np.array(
        [[0.0, 0.5, 0.0], [0.0, 0.0, 0.0]]
    )
    assert junctions.flips(junctions.mean_paths([paths[0][0], paths[1][0]])) == 0
    assert settle(options, paths, junctions) == [0, 0]


def _random_pieces(
    seed: int,
) -> tuple[list[list[Scored]], list[list[np.ndarray]], Junctions]:
    """Four pieces sharing junction vertices of a jittered grid, three options each whose
    paths wobble (some edges not monotone, some triangles turned over)."""
    rng = np.random.default_rng(seed)
    side = 6
    grid = np.stack(np.meshgrid(np.arange(side), np.arange(side), indexing="ij"), -1)
    base = np.concatenate([grid.reshape(-1, 2), np.zeros((side * side, 1))], axis=1)
    idx = np.arange(side * side).reshape(side, side)
    faces = np.concatenate(
        [
            np.stack([idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:]], -1).reshape(-1, 3),
            np.stack([idx[:-1, :-1], idx[1:, 1:], idx[:-1, 1:]], -1).reshape(-1, 3),
        ]
    )
    edges = np.unique(np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1), axis=0)
    # each piece follows a block of the grid; the blocks overlap in bands
    slots = [
        idx[: side // 2 + 1, : side // 2 + 1].ravel(),
        idx[: side // 2 + 1, side // 2 - 1 :].ravel(),
        idx[side // 2 - 1 :, : side // 2 + 1].ravel(),
        idx[side // 2 - 1 :, side // 2 - 1 :].ravel(),
    ]
    count = np.bincount(np.concatenate(slots), minlength=side * side).astype(np.float64)
    t = np.linspace(0.0, 1.0, STEPS + 1)[:, None, None]
    options, paths = [], []
    for s in slots:
        opts, ps = [], []
        for _ in range(3):
            end = rng.normal(scale=0.6, size=(len(s), 3))
            wobble = rng.normal(scale=0.5, size=(len(s), 3))
            ps.append(base[s][None] + t * end + np.sin(np.pi * t) * wobble)
            opts.append(_option(int(rng.integers(40, 100))))
        options.append(opts)
        paths.append(ps)
    junctions = Junctions(slots, count, edges, faces, 1.5, [100] * 4)
    return options, paths, junctions


def test_where_one_change_at_a_time_cannot_reach_the_all_linear_morph_it_is_tried_too() -> None:
    """Two pieces share the junction edge s-u. Each piece's fitted option (90 of its 100
    interior edges monotone, against 80 linear) sends its copy of u out and back, so the
    junction edge, on the mean of the copies, grows and then shrinks whenever one piece
    or both take the fitted option; it counts for 100 edges. Both fitted: 180 edges
    monotone in all; one piece linear: 170; both linear: 260. From each piece's best,
    no one change gains; the walk from the all-linear assignment finds the most."""
    t = np.linspace(0.0, 1.0, STEPS + 1)[:, None]
    s = np.zeros((STEPS + 1, 3))
    u_linear = np.concatenate([1.0 + t, np.zeros((STEPS + 1, 2))], axis=1)
    u_fitted = u_linear + np.concatenate([3.0 * np.sin(np.pi * t), np.zeros((STEPS + 1, 2))], 1)
    fitted = Scored(ARAP, 0.0, 1.0, count=90, judged=100)
    linear = Scored(LINEAR, 0.0, 0.0, count=80, judged=100)
    options = [[fitted, linear], [fitted, linear]]
    paths = [[np.stack([s, u], axis=1) for u in (u_fitted, u_linear)] for _ in range(2)]
    junctions = Junctions(
        slots=[np.array([0, 1]), np.array([0, 1])],
        count=np.array([2.0, 2.0]),
        edges=np.array([[0, 1]]),
        faces=np.zeros((0, 3), dtype=np.int64),
        scale=100.0,
        interior=[100, 100],
    )
    value = {}
    for a in ([0, 0], [0, 1], [1, 0], [1, 1]):
        acc = junctions.mean_paths([paths[i][a[i]] for i in range(2)])
        value[tuple(a)] = junctions.monotone(acc, [options[i][a[i]].ratio for i in range(2)])
    assert value == {(0, 0): 180.0, (0, 1): 170.0, (1, 0): 170.0, (1, 1): 260.0}
    assert settle(options, paths, junctions) == [1, 1]
    assert settle_on_whole_paths(options, paths, junctions) == [1, 1]


def test_settle_agrees_with_the_rule_computed_on_the_whole_mean_paths() -> None:
    taken = set()
    for seed in range(12):
        options, paths, junctions = _random_pieces(seed)
        chosen = settle(options, paths, junctions)
        assert chosen == settle_on_whole_paths(options, paths, junctions)
        taken.add(tuple(chosen))
    assert len(taken) > 3  # the cases do not all settle the same way


def test_flip_history_counts_as_the_path_walk_does() -> None:
    """Each row of the history holds the triangles flipped at that step: its most is the
    walk's worst, its last row the walk's flipped at t = 1, for any subset of triangles."""
    for seed in range(6):
        options, paths, junctions = _random_pieces(seed)
        acc = junctions.mean_paths([p[0] for p in paths])
        F = junctions.faces
        worst, _, at_end = path_triangles(
            lambda t, a=acc: a[round(t * STEPS)], F, STEPS, quality=False
        )
        history = flip_history(acc, F, degenerate_below(acc[0]))
        assert history.shape == (STEPS, len(F))
        assert int(history.sum(axis=1).max()) == worst > 0
        assert np.array_equal(history[-1], at_end)
        part = np.arange(0, len(F), 3)
        assert np.array_equal(
            flip_history(acc, F[part], degenerate_below(acc[0])), history[:, part]
        )


def test_a_single_piece_without_junctions_takes_its_most_monotone_option() -> None:
    empty = np.zeros((STEPS + 1, 0, 3))
    junctions = Junctions(
        slots=[np.zeros(0, dtype=np.int64)],
        count=np.ones(0),
        edges=np.zeros((0, 2), dtype=np.int64),
        faces=np.zeros((0, 3), dtype=np.int64),
        scale=1.0,
        interior=[100],
    )
    assert settle([[_option(50), _option(90)]], [[empty, empty]], junctions) == [1]
