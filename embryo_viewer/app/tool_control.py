"""The mouse tools: which tool is on, and what a stroke on a pane's surface does with it.

The strokes go to the document (``place``, ``stroke``, ``move_landmark``,
``toggle_observed_edge``); a landmark being dragged is shown where the mouse is and
moved (one undo step) on release.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QAbstractButton, QDockWidget

from embryo_viewer.app.panes import MeshPane
from embryo_viewer.app.state import AppState
from embryo_viewer.app.status import StatusArea
from embryo_viewer.app.tool_style import MouseHandler
from embryo_viewer.core.geometry.select import nearest_edge

__all__ = ["TOOL_HINTS", "ToolControl"]

TOOL_HINTS = {
    "navigate": "",
    "place": "Placing landmarks: click the source surface, then the target surface",
    "move": "Moving landmarks: drag a landmark along its surface",
    "paint": "Brush: drag on the source or target to paint the selected partition",
    "erase": "Eraser: drag on the source or target to unassign faces",
    "fill": "Fill: click a region of the source or target",
    "edges": "Observed edges: click near an edge of the source to add or remove it",
}


class ToolControl:
    """The tool actions, the panes' mouse handlers and the landmark being dragged.

    Attributes:
        drag: (landmark index, side, point (3,)) while a landmark is dragged, else None.
    """

    def __init__(
        self,
        state: AppState,
        panes: dict[str, MeshPane],
        actions: dict[str, QAction],
        place_button: QAbstractButton,
        partition_dock: QDockWidget,
        show_partitions_box: QAbstractButton,
        status: StatusArea,
        show_landmarks: Callable[[], None],
    ) -> None:
        self.state, self.panes, self.actions = state, panes, actions
        self.place_button, self.partition_dock = place_button, partition_dock
        self.show_partitions_box = show_partitions_box
        self.status, self.show_landmarks = status, show_landmarks
        self.drag: tuple[int, str, np.ndarray] | None = None
        state.tool_changed.connect(self._on_tool)

    def set_placing(self, on: bool) -> None:
        """The landmark dock's *Place* button."""
        if on:
            self.state.set_tool("place")
        elif self.state.tool == "place":
            self.state.set_tool("navigate")

    def _on_tool(self, tool: str) -> None:
        self.actions[tool].setChecked(True)
        self.place_button.blockSignals(True)
        self.place_button.setChecked(tool == "place")
        self.place_button.blockSignals(False)
        on = tool != "navigate"
        for side in ("source", "target"):
            self.panes[side].set_mouse_handler(self._handler(side) if on else None)
        if tool in ("paint", "erase", "fill"):
            self.show_partitions_box.setChecked(True)
            self.partition_dock.raise_()
        self.status.say(TOOL_HINTS[tool])

    def _handler(self, side: str) -> MouseHandler:
        def handle(kind: str, point: np.ndarray, face: int) -> None:
            tool = self.state.tool
            if tool == "place" and kind == "press":
                self.state.place(side, point)
            elif tool in ("paint", "erase", "fill"):
                self.state.stroke(kind, side, point, face)
            elif tool == "move":
                self._drag_landmark(side, kind, point)
            elif tool == "edges" and kind == "press" and side == "source":
                assert self.state.project is not None
                self.state.toggle_observed_edge(
                    *nearest_edge(self.state.project.source, face, point)
                )

        return handle

    def _drag_landmark(self, side: str, kind: str, point: np.ndarray) -> None:
        if kind == "press":
            k = self.state.nearest_landmark(side, point)
            self.drag = None if k is None else (k, side, point)
        elif self.drag is not None and self.drag[1] == side:
            k = self.drag[0]
            self.drag = (k, side, point)
            if kind == "release":
                self.drag = None
                self.state.move_landmark(k, side, point)
        self.show_landmarks()
