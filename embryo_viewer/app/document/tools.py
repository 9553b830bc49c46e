"""What a mouse stroke on a pane's surface does with the tool that is on (Qt-free).

A stroke is a ``kind`` ("press", "move" or "release") at a surface ``point`` (3,) of
face ``face`` on the ``side`` ("source" or "target"). It goes to the document
(``place``, ``stroke``, ``move_landmark``, ``toggle_observed_edge``); a landmark being
dragged is shown where the mouse is and moved (one undo step) on release.
"""

from __future__ import annotations

import numpy as np

from embryo_viewer.app.document.state import AppState
from embryo_viewer.core.geometry.select import nearest_edge

__all__ = ["TOOL_HINTS", "Strokes"]

TOOL_HINTS = {
    "navigate": "",
    "place": "Placing landmarks: click the source surface, then the target surface",
    "move": "Moving landmarks: drag a landmark along its surface",
    "paint": "Brush: drag on the source or target to paint the selected partition",
    "erase": "Eraser: drag on the source or target to unassign faces",
    "fill": "Fill: click a region of the source or target",
    "edges": "Observed edges: click near an edge of the source to add or remove it",
}


class Strokes:
    """The strokes of the mouse tools on ``state``'s document.

    Attributes:
        drag: (landmark index, side, point (3,)) while a landmark is dragged, else None.
    """

    def __init__(self, state: AppState) -> None:
        self.state = state
        self.drag: tuple[int, str, np.ndarray] | None = None

    def handle(self, side: str, kind: str, point: np.ndarray, face: int) -> bool:
        """Do what the tool on does with this stroke; True when the dragged landmark
        moved (the landmarks are to be drawn again)."""
        state = self.state
        tool = state.tool
        if tool == "place" and kind == "press":
            state.place(side, point)
        elif tool in ("paint", "erase", "fill"):
            state.stroke(kind, side, point, face)
        elif tool == "move":
            self._drag_landmark(side, kind, point)
            return True
        elif tool == "edges" and kind == "press" and side == "source":
            assert state.project is not None
            state.toggle_observed_edge(*nearest_edge(state.project.source, face, point))
        return False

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
