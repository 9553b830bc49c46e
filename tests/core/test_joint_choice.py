"""The pieces' choices settled together (core.morph.joint_choice.settle): the most
monotone assignment, but never one that turns a triangle at a junction over."""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.morph.candidates import Scored
from embryo_viewer.core.morph.joint_choice import Junctions, settle
from embryo_viewer.core.morph.trajectory import LINEAR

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
