"""The landmark warp of a source disk (core.correspond.correspondence._landmark_warp):
every landmark brought to its goal, no triangle folded, where the Gaussians' warp
alone stops short."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from embryo_viewer.core.correspond import correspondence
from embryo_viewer.core.correspond.harmonic import signed_areas_2d
from tests.shapes import disk_patch, random_interior

#: the inputs of the warp of stage 21's right upper limb onto stage 22's, saved from the
#: bundled build: its disk (spread map), and its shoulder, elbow, wrist and five fingertips
#: with their goals (the target landmarks' images); the wrist, thumb and index finger
#: have to move 0.13-0.17 while the others move 0.09
CASE = Path(__file__).resolve().parents[2] / "data" / "landmark_warp_21_22_right_limb.npz"


def _load() -> tuple[np.ndarray, ...]:
    with np.load(CASE, allow_pickle=False) as z:
        return (
            z["faces"].astype(np.int64),
            z["loop"].astype(np.int64),
            z["uv"],
            z["verts"].astype(np.int64),
            z["goal"],
        )


def test_the_warp_brings_a_hands_landmarks_to_their_goals_where_the_gaussians_stop_short() -> None:
    F, loop, U, verts, goal = _load()
    assert (signed_areas_2d(U, F) > 0).all()
    out = correspondence._landmark_warp(F, loop, U, verts, goal)
    assert np.linalg.norm(out[verts] - goal, axis=1).max() < 1e-6
    assert (signed_areas_2d(out, F) > 0).all()
    np.testing.assert_array_equal(out[loop], U[loop])
    # the Gaussians of close landmarks oscillate between them: their warp jams and lets
    # the wrist, the thumb and the index finger go
    gauss = correspondence._warp_with(
        correspondence._gaussian_field, F, loop, U, verts, goal, 10, 0.2
    )
    assert np.linalg.norm(gauss[verts] - goal, axis=1).max() > 0.03
    assert (signed_areas_2d(gauss, F) > 0).all()


def test_where_the_gaussians_reach_their_warp_is_kept() -> None:
    m = disk_patch(64, random_interior(500, 3))
    U, F, loop = m.V[:, :2], m.F, np.arange(64)
    verts = np.array([100, 200, 300])
    goal = U[verts] + np.array([[0.05, 0.0], [0.0, -0.04], [-0.03, 0.03]])
    out = correspondence._landmark_warp(F, loop, U, verts, goal)
    gauss = correspondence._warp_with(
        correspondence._gaussian_field, F, loop, U, verts, goal, 10, 0.2
    )
    np.testing.assert_array_equal(out, gauss)
    assert np.linalg.norm(out[verts] - goal, axis=1).max() < 1e-9
