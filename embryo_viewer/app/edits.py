"""Undoable edits of the project, as QUndoCommands on the state's stack.

Landmarks (add, remove, rename, move), partitions (a brush stroke, a name, a
removal) and the observed edges. Each command stores what it needs to undo
itself; pushing one marks the fit stale.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
from PySide6.QtGui import QUndoCommand

from embryo_viewer.io.project import Landmark

if TYPE_CHECKING:
    from embryo_viewer.app.state import AppState

__all__ = [
    "AddLandmark",
    "MoveLandmark",
    "PaintFaces",
    "RemoveLandmark",
    "RemovePartition",
    "RenameLandmark",
    "SetMendFolds",
    "SetObservedEdges",
    "SetPartitionName",
]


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
        lms = self.state.project.landmarks  # type: ignore[union-attr]
        lms[self.index] = replace(lms[self.index], name=name)
        self.state.landmarks_edited()

    def redo(self) -> None:
        self._set(self.new)

    def undo(self) -> None:
        self._set(self.old)


class MoveLandmark(QUndoCommand):
    def __init__(self, state: AppState, index: int, side: str, point: np.ndarray) -> None:
        lm = state.project.landmarks[index]  # type: ignore[union-attr]
        old = getattr(lm, side)
        verb = "place" if old is None else "move"
        super().__init__(f"{verb} landmark {lm.name} on the {side}")
        self.state, self.index, self.side = state, index, side
        self.old = None if old is None else np.array(old)
        self.new = np.array(point, dtype=np.float64)

    def _set(self, point: np.ndarray | None) -> None:
        lms = self.state.project.landmarks  # type: ignore[union-attr]
        moved = None if point is None else np.array(point)
        lms[self.index] = replace(lms[self.index], **{self.side: moved})
        self.state.landmarks_edited()

    def redo(self) -> None:
        self._set(self.new)

    def undo(self) -> None:
        self._set(self.old)


class PaintFaces(QUndoCommand):
    """One brush, eraser or fill stroke: faces (k,) of one side, labels before and after.

    The stroke has already changed the labels when it is pushed; the first redo
    only announces it."""

    def __init__(
        self, state: AppState, side: str, faces: np.ndarray, before: np.ndarray, after: np.ndarray
    ) -> None:
        super().__init__(f"paint {len(faces)} faces of the {side}")
        self.state, self.side, self.faces = state, side, faces
        self.before, self.after = before, after

    def _labels(self) -> np.ndarray:
        spec = self.state.project.partitions  # type: ignore[union-attr]
        return spec.source if self.side == "source" else spec.target

    def redo(self) -> None:
        self._labels()[self.faces] = self.after
        self.state.edited()
        self.state.partitions_changed.emit()

    def undo(self) -> None:
        self._labels()[self.faces] = self.before
        self.state.edited()
        self.state.partitions_changed.emit()


class SetPartitionName(QUndoCommand):
    """Name (or add, when new) partition ``pid``."""

    def __init__(self, state: AppState, pid: int, name: str) -> None:
        spec = state.project.partitions  # type: ignore[union-attr]
        self.old = spec.names.get(pid)
        text = f"name partition {pid} {name!r}" if self.old else f"add partition {name!r}"
        super().__init__(text)
        self.state, self.pid, self.name = state, pid, name

    def _set(self, name: str | None) -> None:
        names = self.state.project.partitions.names  # type: ignore[union-attr]
        if name is None:
            names.pop(self.pid, None)
        else:
            names[self.pid] = name
        self.state.edited()
        self.state.partitions_changed.emit()

    def redo(self) -> None:
        self._set(self.name)

    def undo(self) -> None:
        self._set(self.old)


class RemovePartition(QUndoCommand):
    """Unassign every face of partition ``pid`` on both sides and drop its name."""

    def __init__(self, state: AppState, pid: int) -> None:
        spec = state.project.partitions  # type: ignore[union-attr]
        super().__init__(f"remove partition {spec.name(pid)!r}")
        self.state, self.pid, self.name = state, pid, spec.names.get(pid)
        self.faces = {s: np.flatnonzero(getattr(spec, s) == pid) for s in ("source", "target")}

    def redo(self) -> None:
        spec = self.state.project.partitions  # type: ignore[union-attr]
        for side, faces in self.faces.items():
            getattr(spec, side)[faces] = -1
        spec.names.pop(self.pid, None)
        self.state.edited()
        self.state.partitions_changed.emit()

    def undo(self) -> None:
        spec = self.state.project.partitions  # type: ignore[union-attr]
        for side, faces in self.faces.items():
            getattr(spec, side)[faces] = self.pid
        if self.name is not None:
            spec.names[self.pid] = self.name
        self.state.edited()
        self.state.partitions_changed.emit()


class SetObservedEdges(QUndoCommand):
    """Replace the observed edges (q, 2) of Fig. 4 (adding or removing one)."""

    def __init__(self, state: AppState, edges: np.ndarray, text: str) -> None:
        super().__init__(text)
        self.state, self.new, self.old = state, edges, np.array(state.observed_edges)

    def _set(self, edges: np.ndarray) -> None:
        self.state.observed_edges = np.array(edges, dtype=np.int64).reshape(-1, 2)
        if self.state.project is not None:
            self.state.project.observed_edges = np.array(self.state.observed_edges)
        self.state.observed_edges_changed.emit()

    def redo(self) -> None:
        self._set(self.new)

    def undo(self) -> None:
        self._set(self.old)


class SetMendFolds(QUndoCommand):
    """Switch the mending of pleats on or off (the project's ``"mending": {"folds": ...}``);
    the fit goes stale."""

    def __init__(self, state: AppState, value: bool) -> None:
        super().__init__("mend pleats" if value else "leave pleats")
        self.state, self.new = state, bool(value)
        self.old = state.project.mend_folds  # type: ignore[union-attr]

    def _set(self, value: bool) -> None:
        self.state.project.mend_folds = value  # type: ignore[union-attr]
        self.state.mend_folds_changed.emit(value)
        self.state.edited()

    def redo(self) -> None:
        self._set(self.new)

    def undo(self) -> None:
        self._set(self.old)
