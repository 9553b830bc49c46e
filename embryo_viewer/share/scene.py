"""What a shared file shows: morphs laid out on one clock and in one space, and the
camera that frames them.

A :class:`Part` is one morph (one stage pair, one method): its samples, when it plays
(``start`` seconds, for :data:`DURATION`), when it is shown, its scale along t (true
size: model units to metres, linear in t like the app's), where it stands (side by
side in compare), and its landmarks (name and source vertex). A chain's pairs follow
one another on the clock, pair k from k x :data:`DURATION` seconds; the methods of a
comparison stand side by side across the view.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from embryo_viewer.framing import DISTANCE, common_view
from embryo_viewer.share.sampling import Sampled

__all__ = [
    "COLOURS",
    "DURATION",
    "GAP",
    "YFOV",
    "Camera",
    "Part",
    "camera_for",
    "on_clock",
    "side_by_side",
]

#: seconds the animation of t from 0 to 1 takes
DURATION = 4.0

#: the camera's vertical field of view, radians (the app's panes: 30 degrees)
YFOV = math.radians(30.0)

#: the space between two methods side by side, over the width of one
GAP = 0.15

#: each method's colour (linear RGB), the same in every file
COLOURS = {
    "proposed": (0.80, 0.52, 0.42),
    "linear": (0.42, 0.55, 0.75),
    "arap": (0.45, 0.68, 0.45),
}


@dataclass(frozen=True)
class Part:
    """One morph of a file.

    Attributes:
        sampled: its samples of W(t).
        name: the node's name (the project's file name without ``.evp.json``).
        method: ``linear``, ``proposed`` or ``arap``.
        extras: what the node says (stages, ages, CRLs, method, chord error).
        start: seconds on the file's clock at which its t = 0 plays.
        shown: the seconds it is visible, (on, off) with off None for "to the end";
            None: always.
        scale: its scale at t = 0 and t = 1 (linear between), model units to the
            file's units (1: model units; true size: metres).
        offset: (3,) where its origin stands (side by side in compare).
        landmarks: (name, source vertex index) of each landmark it carries.
    """

    sampled: Sampled
    name: str
    method: str
    extras: dict[str, Any]
    start: float = 0.0
    shown: tuple[float, float | None] | None = None
    scale: tuple[float, float] = (1.0, 1.0)
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    landmarks: tuple[tuple[str, int], ...] = field(default=())

    def placed(self, stride: int = 1) -> np.ndarray:
        """(s, n / stride, 3) where its vertices stand at its samples, scaled and offset."""
        t = self.sampled.t
        s = (1.0 - t) * self.scale[0] + t * self.scale[1]
        return self.sampled.P[:, ::stride] * s[:, None, None] + np.asarray(self.offset)


@dataclass(frozen=True)
class Camera:
    """A perspective camera: ``position`` (3,), the point it looks at ``target`` (3,),
    its ``up`` (3,, unit), vertical field of view ``yfov`` (radians) and clipping
    distances ``near`` < ``far`` (the file's units)."""

    position: np.ndarray
    target: np.ndarray
    up: np.ndarray
    yfov: float
    near: float
    far: float

    def rotation(self) -> np.ndarray:
        """(4,) the glTF node rotation (x, y, z, w) that turns a camera looking down -z
        with +y up to look from ``position`` at ``target`` with ``up``."""
        from scipy.spatial.transform import Rotation

        back = self.position - self.target
        back = back / np.linalg.norm(back)
        right = np.cross(self.up, back)
        right = right / np.linalg.norm(right)
        up = np.cross(back, right)
        return Rotation.from_matrix(np.column_stack([right, up, back])).as_quat()


def _sample_points(parts: Sequence[Part], most: int = 60_000) -> np.ndarray:
    """(p, 3) points of every part at every sample, thinned to about ``most``."""
    total = sum(p.sampled.P.shape[0] * p.sampled.P.shape[1] for p in parts)
    stride = max(total // most, 1)
    return np.vstack([p.placed(stride).reshape(-1, 3) for p in parts])


def camera_for(
    parts: Sequence[Part],
    view: np.ndarray | None = None,
    up: np.ndarray | None = None,
) -> Camera:
    """The one camera that frames every part at every time: along ``view`` with ``up``
    (default: across the thinnest principal direction of all the points, as the app's
    panes look), at the app's distance of :data:`~embryo_viewer.app.framing.DISTANCE`
    diagonals from the centre of their bounding box."""
    points = _sample_points(parts)
    if view is None or up is None:
        view, up = common_view([points])
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = 0.5 * (lo + hi)
    diagonal = float(np.linalg.norm(hi - lo)) or 1.0
    distance = DISTANCE * diagonal
    return Camera(
        position=centre + np.asarray(view) * distance,
        target=centre,
        up=np.asarray(up, dtype=np.float64),
        yfov=YFOV,
        near=distance / 100.0,
        far=distance * 10.0,
    )


def on_clock(parts: Sequence[Part], pairs: int) -> list[Part]:
    """Each part of pair k (``extras["pair"]``) playing from k x :data:`DURATION` and,
    in a chain of more than one pair, shown only then (the last from then on)."""
    out = []
    for part in parts:
        k = int(part.extras.get("pair", 0))
        on = k * DURATION
        off = None if k == pairs - 1 else (k + 1) * DURATION
        out.append(replace(part, start=on, shown=None if pairs == 1 else (on, off)))
    return out


def side_by_side(
    parts: Sequence[Part], methods: Sequence[str]
) -> tuple[list[Part], np.ndarray, np.ndarray]:
    """The parts of each method moved across the view so that the methods stand side by
    side, in the order of ``methods`` from left to right, :data:`GAP` of a width apart;
    with the view direction (3,) and up (3,) they were placed across."""
    points = _sample_points(parts)
    view, up = common_view([points])
    right = np.cross(up, view)
    right = right / np.linalg.norm(right)
    across = points @ right
    width = float(across.max() - across.min()) if len(across) else 0.0
    step = (1.0 + GAP) * width
    centre = 0.5 * (len(methods) - 1)
    out = [
        replace(part, offset=tuple((methods.index(part.method) - centre) * step * right))
        for part in parts
    ]
    return out, view, up
