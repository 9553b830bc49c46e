"""The fit's starting points: the least-squares affine (or rigid) map of the landmarks,
and the start from rest (every twist and bend at rate 0)."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from embryo_viewer.core.warp.fit_problem import affine_apply, split_params, stage_apply
from embryo_viewer.core.warp.fit_starts import best_affine, neutral_init
from tests.shapes import limb_landmarks


def _moved(x: np.ndarray, stretch: np.ndarray) -> np.ndarray:
    turn = Rotation.from_rotvec([0.3, 1.1, -0.4]).as_matrix()
    return (x - x.mean(axis=0)) @ (turn @ stretch).T + x.mean(axis=0) + [0.5, -1.0, 2.0]


def test_the_best_affine_maps_the_landmarks_onto_an_affine_image_of_them() -> None:
    x = limb_landmarks()
    stretch = np.diag([1.3, 0.8, 1.1])
    y = _moved(x, stretch)
    p = best_affine(x, y, rigid=False)
    np.testing.assert_allclose(affine_apply(p[None], x[None])[0][0], y, atol=1e-9)


def test_the_rigid_start_keeps_the_shape_and_fits_a_rigid_motion_exactly() -> None:
    x = limb_landmarks()
    y = _moved(x, np.eye(3))
    p = best_affine(x, y, rigid=True)
    np.testing.assert_allclose(p[9:12], 0.0, atol=1e-12)  # no stretch: log 1
    np.testing.assert_allclose(affine_apply(p[None], x[None])[0][0], y, atol=1e-9)
    stretched = _moved(x, np.diag([1.5, 1.0, 1.0]))
    q = best_affine(x, stretched, rigid=True)
    np.testing.assert_allclose(q[9:12], 0.0, atol=1e-12)  # rigid even when y is not


def test_from_rest_the_twist_and_bend_do_nothing_and_the_affine_fits() -> None:
    x = limb_landmarks()
    y = _moved(x, np.diag([1.2, 0.9, 1.0]))
    order = ("twist", "affine", "bend")
    params = neutral_init(order, x, y)
    twist, affine, bend = split_params(order, params)
    assert twist[-1] == 0.0 and bend[-1] == 0.0  # at rest: rate 0
    np.testing.assert_allclose(stage_apply("twist", twist[None], x[None])[0], x, atol=1e-12)
    np.testing.assert_allclose(affine, best_affine(x, y, rigid=False))
