"""Principal axes: the centroid, and unit orthogonal directions longest first."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from embryo_viewer.core.geometry.axes import principal_axes


def test_the_axes_of_a_turned_box_of_points_are_its_edges_longest_first() -> None:
    rng = np.random.default_rng(3)
    local = rng.uniform(-1, 1, size=(4000, 3)) * [5.0, 2.0, 0.3]  # long, wide, thin
    turn = Rotation.from_rotvec([0.4, -0.9, 0.2]).as_matrix()
    x = local @ turn.T + [1.0, 2.0, 3.0]
    centre, axes = principal_axes(x)
    np.testing.assert_allclose(centre, x.mean(axis=0))
    np.testing.assert_allclose(axes @ axes.T, np.eye(3), atol=1e-12)
    for i in range(3):  # each axis is the turned box's edge i, up to its sign
        assert abs(axes[i] @ turn[:, i]) > 0.999
