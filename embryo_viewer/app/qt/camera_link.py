"""The panes' cameras moved together: rotation, zoom and view-up follow the pane being
moved, each pane keeping its own focal point (its mesh's centre)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from embryo_viewer.app.qt.panes import MeshPane
from embryo_viewer.framing import framing

__all__ = ["CameraLink"]


class CameraLink:
    """Linked cameras over the panes ``shown()`` returns (the three panes, or the strip).

    Attributes:
        linked: the cameras follow each other (*View → Link cameras*).
    """

    def __init__(self, shown: Callable[[], list[MeshPane]]) -> None:
        self.shown = shown
        self.linked = True

    def watch(self, panes: list[MeshPane]) -> None:
        """Follow the camera moves made in ``panes``."""
        for pane in panes:
            pane.plotter.iren.add_observer("InteractionEvent", self._moved)

    def _moved(self, caller: object = None, _event: object = None) -> None:
        if not self.linked:
            return
        group = self.shown()
        src = next((p for p in group if p.plotter.iren.interactor is caller), group[0])
        self.copy_view(src, group)

    def copy_view(self, src: MeshPane, group: list[MeshPane]) -> None:
        """Give the panes of ``group`` the direction, view-up and zoom of ``src``."""
        cam = src.plotter.camera
        direction = np.array(cam.position) - np.array(cam.focal_point)
        for pane in group:
            if pane is src:
                continue
            other = pane.plotter.camera
            focal = np.array(other.focal_point)
            other.position = tuple(focal + direction)
            other.up = cam.up
            other.view_angle = cam.view_angle
            other.parallel_scale = cam.parallel_scale
            pane.plotter.renderer.ResetCameraClippingRange()
            pane.plotter.render()
        src.plotter.render()

    def set_linked(self, on: bool) -> None:
        self.linked = on
        if on:
            self.reset_view()

    def reset_view(self, view: np.ndarray | None = None, up: np.ndarray | None = None) -> None:
        """Every pane shown looks at its own mesh across the thinnest direction of all
        of them, the longest upright, at one common zoom (or along ``view`` with ``up``)."""
        panes = [p for p in self.shown() if p.mesh is not None]
        if not panes:
            return
        cams = framing([np.asarray(p.mesh.points) for p in panes], view, up)
        for pane, f in zip(panes, cams, strict=True):
            cam = pane.plotter.camera
            cam.focal_point = tuple(f.focal)
            cam.up = tuple(f.up)
            cam.view_angle = 30.0
            cam.position = tuple(f.position)
            pane.plotter.renderer.ResetCameraClippingRange()
            pane.request_render()

    def current_view(self, pane: MeshPane) -> tuple[np.ndarray, np.ndarray]:
        """``pane``'s view direction (unit (3,)) and view-up (3,)."""
        cam = pane.plotter.camera
        view = np.array(cam.position) - np.array(cam.focal_point)
        return view / np.linalg.norm(view), np.array(cam.up)
