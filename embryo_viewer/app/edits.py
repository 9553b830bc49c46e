"""Undoable edits of the project (landmarks), as QUndoCommands on the state's stack.

Each command stores what it needs to undo itself (the landmark and its index);
pushing one marks the fit stale.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from PySide6.QtGui import QUndoCommand

from embryo_viewer.io.project import Landmark

if TYPE_CHECKING:
    from embryo_viewer.app.state import AppState

__all__ = ["AddLandmark", "RemoveLandmark", "RenameLandmark"]


class AddLandmark(QUndoCommand):
    def __init__(self, state: AppState, landmark: Landmark, index: int | None = None) -> None:
        super().__init__(f"add landmark {landmark.name}")
        self.state, self.landmark = state, landmark
        self.index = index

    def redo(self) -> None:
        lms = self.state.project.landmarks  # type: ignore[union-attr]
        self.index = len(lms) if self.index is None else self.index
        lms.insert(self.index, self.landmark)
        self.state.landmarks_edited()

    def undo(self) -> None:
        self.state.project.landmarks.pop(self.index)  # type: ignore[union-attr]
        self.state.landmarks_edited()


class RemoveLandmark(QUndoCommand):
    def __init__(self, state: AppState, index: int) -> None:
        lm = state.project.landmarks[index]  # type: ignore[union-attr]
        super().__init__(f"delete landmark {lm.name}")
        self.state, self.index, self.landmark = state, index, lm

    def redo(self) -> None:
        self.state.project.landmarks.pop(self.index)  # type: ignore[union-attr]
        self.state.landmarks_edited()

    def undo(self) -> None:
        self.state.project.landmarks.insert(self.index, self.landmark)  # type: ignore[union-attr]
        self.state.landmarks_edited()


class RenameLandmark(QUndoCommand):
    def __init__(self, state: AppState, index: int, name: str) -> None:
        lm = state.project.landmarks[index]  # type: ignore[union-attr]
        super().__init__(f"rename landmark {lm.name} to {name}")
        self.state, self.index, self.old, self.new = state, index, lm.name, name

    def _set(self, name: str) -> None:
        lm = self.state.project.landmarks[self.index]  # type: ignore[union-attr]
        self.state.project.landmarks[self.index] = Landmark(  # type: ignore[union-attr]
            name, np.array(lm.source), np.array(lm.target)
        )
        self.state.landmarks_edited()

    def redo(self) -> None:
        self._set(self.new)

    def undo(self) -> None:
        self._set(self.old)
