"""The principal axes of a point set over numpy arrays."""

from __future__ import annotations

import numpy as np

__all__ = ["principal_axes"]


def principal_axes(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The centroid (3,) of the points ``x`` (k, 3) float64 and their principal
    directions (3, 3), unit rows, the longest extent first (the last: the normal of the
    plane the points lie closest to). A direction's sign is the SVD's."""
    centre = x.mean(axis=0)
    return centre, np.linalg.svd(x - centre, full_matrices=False)[2]
