"""Rotation helpers over numpy arrays (rotation vectors, matrices).

A rotation vector ``r`` (3,) float64 encodes the rotation by ``|r|`` radians
about the unit axis ``r / |r|``.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation


def rotvec_to_matrix(rotvec: np.ndarray) -> np.ndarray:
    """Rodrigues' formula. ``rotvec`` (3,) float64 -> (3, 3) float64 rotation matrix.

    Exact identity for a zero vector; accurate for small angles.
    """
    r = np.asarray(rotvec, dtype=np.float64)
    theta = float(np.sqrt(r @ r))
    if theta == 0.0:
        return np.eye(3)
    k = r / theta
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + np.sin(theta) * kx + (1.0 - np.cos(theta)) * (kx @ kx)


def matrix_to_rotvec(matrix: np.ndarray) -> np.ndarray:
    """Log map of a rotation (3, 3) float64, det +1 -> rotation vector (3,), angle in [0, pi]."""
    return Rotation.from_matrix(np.asarray(matrix, dtype=np.float64)).as_rotvec()


def frame_with_axes(y_axis: np.ndarray, x_axis: np.ndarray | None = None) -> np.ndarray:
    """Rotation vector of a frame whose local y axis is ``y_axis`` (3,).

    The local x axis is ``x_axis`` made orthogonal to y (or any orthogonal
    direction when not given); z completes a right-handed frame.
    """
    y = np.asarray(y_axis, dtype=np.float64)
    y = y / np.linalg.norm(y)
    if x_axis is None:
        trial = np.eye(3)[int(np.argmin(np.abs(y)))]
    else:
        trial = np.asarray(x_axis, dtype=np.float64)
    x = trial - (trial @ y) * y
    norm = np.linalg.norm(x)
    if norm < 1e-12:
        trial = np.eye(3)[int(np.argmin(np.abs(y)))]
        x = trial - (trial @ y) * y
        norm = np.linalg.norm(x)
    x = x / norm
    z = np.cross(x, y)
    return matrix_to_rotvec(np.column_stack([x, y, z]))
