"""Where the panes' cameras look from: pure geometry over numpy arrays, no Qt or VTK.

:func:`common_view` is the one view direction and view-up for several meshes shown side
by side; :func:`framing` places each pane's camera on its own mesh at one common zoom.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = ["Framing", "common_view", "framing"]

#: the camera stands this many of the largest mesh's diagonals from each centre
DISTANCE = 1.9
#: at most this many points of all meshes feed the principal directions
SAMPLE = 20_000


def common_view(points: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The view direction (3,) across the thinnest principal direction of all the
    points (n_i, 3) together, and the view-up (3,) along the longest, each turned to
    face +x and +y (unit vectors)."""
    allp = np.vstack([np.asarray(p, dtype=np.float64) for p in points])
    centred = allp - allp.mean(axis=0)
    _, _, vt = np.linalg.svd(centred[:: max(len(centred) // SAMPLE, 1)], full_matrices=False)
    up = vt[0] if vt[0] @ [0.0, 1.0, 0.0] >= 0 else -vt[0]
    view = vt[2] if vt[2] @ [1.0, 0.0, 0.0] >= 0 else -vt[2]
    return view, up


class Framing:
    """One pane's camera: ``focal`` (3,) its mesh's bounding-box centre, ``position`` (3,)
    and ``up`` (3,)."""

    def __init__(self, focal: np.ndarray, position: np.ndarray, up: np.ndarray) -> None:
        self.focal, self.position, self.up = focal, position, up


def framing(
    points: Sequence[np.ndarray],
    view: np.ndarray | None = None,
    up: np.ndarray | None = None,
) -> list[Framing]:
    """A camera per mesh (points (n_i, 3)): along ``view`` with ``up`` (default
    :func:`common_view`), at :data:`DISTANCE` times the largest diagonal from its own
    centre, so that every pane shows its mesh at the same zoom."""
    if view is None or up is None:
        view, up = common_view(points)
    radius = max(float(np.linalg.norm(np.ptp(np.asarray(p), axis=0))) for p in points)
    out = []
    for p in points:
        pts = np.asarray(p)
        centre = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
        out.append(Framing(centre, centre + np.asarray(view) * (DISTANCE * radius), np.asarray(up)))
    return out
