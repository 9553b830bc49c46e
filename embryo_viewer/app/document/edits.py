"""Undoable edits of the project: commands (:class:`~embryo_viewer.app.document.events.Command`)
on the document's undo stack, without Qt.

Landmarks (add, remove, rename, move), partitions (a brush stroke, a name, a
removal), the observed edges and the pleat setting. Each command stores the
difference it makes (the faces and labels a stroke changed, the landmark before and
after) and tells the document what changed through :class:`Editable`; every edit
but the observed edges marks the fit stale.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Protocol

import numpy as np

from embryo_viewer.app.document.events import Command
from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.io.project import Landmark, Project

__all__ = [
    "AddLandmark",
    "Editable",
    "MoveLandmark",
    "PaintFaces",
    "RemoveLandmark",
    "RemovePartition",
    "RenameLandmark",
    "SetMendFolds",
    "SetObservedEdges",
    "SetPartitionName",
]



def _spec(state: Editable) -> PartitionSpec:
    """The partitions being edited (a partition edit is made only when there are some)."""
    assert state.project is not None and state.project.partitions is not None
    return state.project.partitions

class Editable(Protocol):
    """What the commands edit and whom they tell (the document,
    :class:`~embryo_viewer.app.document.state.AppState`)."""

    project: Project | None
    observed_edges: np.ndarray

    def landmarks_edited(self) -> None: ...

    def partitions_edited(self) -> None: ...

    def observed_edges_edited(self, edges: np.ndarray) -> None: ...

    def mend_folds_edited(self, value: bool) -> None: ...


class AddLandmark(Command):
    def __init__(self, state: Editable, landmark: Landmark, index: int | None = None) -> None:
        super().__init__(f"add landmark {landmark.name}")
        self.state, self.landmark = state, landmark
        self.index = index

    def redo(self) -> None:
        lms = self.state.project.landmarks  # type: ignore[union-attr]
        self.index = len(lms) if self.index is None else self.index
        lms.insert(self.index, self.landmark)
        self.state.landmarks_edited()

    def undo(self) -> None:
        lms = self.state.project.landmarks  # type: ignore[union-attr]
        lms.pop(len(lms) - 1 if self.index is None else self.index)
        self.state.landmarks_edited()


class RemoveLandmark(Command):
    def __init__(self, state: Editable, index: int) -> None:
        lm = state.project.landmarks[index]  # type: ignore[union-attr]
        super().__init__(f"delete landmark {lm.name}")
        self.state, self.index, self.landmark = state, index, lm

    def redo(self) -> None:
        self.state.project.landmarks.pop(self.index)  # type: ignore[union-attr]
        self.state.landmarks_edited()

    def undo(self) -> None:
        self.state.project.landmarks.insert(self.index, self.landmark)  # type: ignore[union-attr]
        self.state.landmarks_edited()


class RenameLandmark(Command):
    def __init__(self, state: Editable, index: int, name: str) -> None:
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


class MoveLandmark(Command):
    def __init__(self, state: Editable, index: int, side: str, point: np.ndarray) -> None:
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


class PaintFaces(Command):
    """One brush, eraser or fill stroke: faces (k,) of one side, labels before and after.

    The stroke has already changed the labels when it is pushed; the first redo
    only announces it."""

    def __init__(
        self, state: Editable, side: str, faces: np.ndarray, before: np.ndarray, after: np.ndarray
    ) -> None:
        super().__init__(f"paint {len(faces)} faces of the {side}")
        self.state, self.side, self.faces = state, side, faces
        self.before, self.after = before, after

    def _labels(self) -> np.ndarray:
        spec = _spec(self.state)
        return spec.source if self.side == "source" else spec.target

    def redo(self) -> None:
        self._labels()[self.faces] = self.after
        self.state.partitions_edited()

    def undo(self) -> None:
        self._labels()[self.faces] = self.before
        self.state.partitions_edited()


class SetPartitionName(Command):
    """Name (or add, when new) partition ``pid``."""

    def __init__(self, state: Editable, pid: int, name: str) -> None:
        spec = _spec(state)
        self.old = spec.names.get(pid)
        text = f"name partition {pid} {name!r}" if self.old else f"add partition {name!r}"
        super().__init__(text)
        self.state, self.pid, self.name = state, pid, name

    def _set(self, name: str | None) -> None:
        names = _spec(self.state).names
        if name is None:
            names.pop(self.pid, None)
        else:
            names[self.pid] = name
        self.state.partitions_edited()

    def redo(self) -> None:
        self._set(self.name)

    def undo(self) -> None:
        self._set(self.old)


class RemovePartition(Command):
    """Unassign every face of partition ``pid`` on both sides and drop its name."""

    def __init__(self, state: Editable, pid: int) -> None:
        spec = _spec(state)
        super().__init__(f"remove partition {spec.name(pid)!r}")
        self.state, self.pid, self.name = state, pid, spec.names.get(pid)
        self.faces = {s: np.flatnonzero(getattr(spec, s) == pid) for s in ("source", "target")}

    def redo(self) -> None:
        spec = _spec(self.state)
        for side, faces in self.faces.items():
            getattr(spec, side)[faces] = -1
        spec.names.pop(self.pid, None)
        self.state.partitions_edited()

    def undo(self) -> None:
        spec = _spec(self.state)
        for side, faces in self.faces.items():
            getattr(spec, side)[faces] = self.pid
        if self.name is not None:
            spec.names[self.pid] = self.name
        self.state.partitions_edited()


class SetObservedEdges(Command):
    """Replace the observed edges (q, 2) of Fig. 4 (adding or removing one)."""

    def __init__(self, state: Editable, edges: np.ndarray, text: str) -> None:
        super().__init__(text)
        self.state, self.new, self.old = state, edges, np.array(state.observed_edges)

    def _set(self, edges: np.ndarray) -> None:
        self.state.observed_edges_edited(edges)

    def redo(self) -> None:
        self._set(self.new)

    def undo(self) -> None:
        self._set(self.old)


class SetMendFolds(Command):
    """Switch the mending of pleats on or off (the project's ``"mending": {"folds": ...}``);
    the fit goes stale."""

    def __init__(self, state: Editable, value: bool) -> None:
        super().__init__("mend pleats" if value else "leave pleats")
        self.state, self.new = state, bool(value)
        self.old = state.project.mend_folds  # type: ignore[union-attr]

    def _set(self, value: bool) -> None:
        self.state.mend_folds_edited(value)

    def redo(self) -> None:
        self._set(self.new)

    def undo(self) -> None:
        self._set(self.old)
