"""The mouse tools in the window: the tool actions and buttons, and the panes' mouse
handlers, which pass each stroke to :class:`~embryo_viewer.app.document.tools.Strokes`."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QAbstractButton, QDockWidget

from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.document.tools import TOOL_HINTS, Strokes
from embryo_viewer.app.qt.panes import MeshPane
from embryo_viewer.app.qt.status import StatusArea
from embryo_viewer.app.qt.tool_style import MouseHandler

__all__ = ["ToolControl"]

class ToolControl:
    """The tool actions and the panes' mouse handlers; the strokes are ``strokes``'."""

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
        self.strokes = Strokes(state)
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

    @property
    def drag(self) -> tuple[int, str, np.ndarray] | None:
        """(landmark index, side, point (3,)) while a landmark is dragged, else None."""
        return self.strokes.drag

    def _handler(self, side: str) -> MouseHandler:
        def handle(kind: str, point: np.ndarray, face: int) -> None:
            if self.strokes.handle(side, kind, point, face):
                self.show_landmarks()

        return handle
