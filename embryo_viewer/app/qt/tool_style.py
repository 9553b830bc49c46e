"""Left-button strokes on a pane's surface for the tools.

A press on the surface starts a stroke (``handler("press", point, face)``, then
``"move"`` and ``"release"``); a press on the background still turns the camera.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np
import vtk

__all__ = ["MouseHandler", "Pickable", "ToolStyle"]

#: handler(kind, point (3,), face) with kind "press", "move" or "release"
MouseHandler = Callable[[str, np.ndarray, int], None]


class Pickable(Protocol):
    """What the style needs of its pane (:class:`~embryo_viewer.app.qt.panes.MeshPane`)."""

    def pick(self, x: int, y: int) -> tuple[np.ndarray, int] | None:
        """The surface point (3,) and face under the display position, if any."""
        ...


class ToolStyle(vtk.vtkInteractorStyleTrackballCamera):
    """Trackball camera, except that a left drag that starts on the mesh goes to a tool."""

    def __init__(self, pane: Pickable, handler: MouseHandler) -> None:
        super().__init__()
        self.pane, self.handler = pane, handler
        self.stroke = False
        self.last: tuple[np.ndarray, int] | None = None
        self.AddObserver("LeftButtonPressEvent", self._press)
        self.AddObserver("MouseMoveEvent", self._move)
        self.AddObserver("LeftButtonReleaseEvent", self._release)

    def _press(self, _obj: object, _event: str) -> None:
        hit = self.pane.pick(*self.GetInteractor().GetEventPosition())
        if hit is None:
            self.OnLeftButtonDown()
            return
        self.stroke, self.last = True, hit
        self.handler("press", *hit)

    def _move(self, _obj: object, _event: str) -> None:
        if not self.stroke:
            self.OnMouseMove()
            return
        hit = self.pane.pick(*self.GetInteractor().GetEventPosition())
        if hit is not None:
            self.last = hit
            self.handler("move", *hit)

    def _release(self, _obj: object, _event: str) -> None:
        if not self.stroke:
            self.OnLeftButtonUp()
            return
        self.stroke = False
        hit = self.pane.pick(*self.GetInteractor().GetEventPosition()) or self.last
        assert hit is not None
        self.handler("release", *hit)
