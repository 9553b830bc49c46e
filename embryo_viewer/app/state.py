"""The app's state model: what is open and where the timeline is. Widgets observe it."""

from __future__ import annotations

from typing import Any

import numpy as np
from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QUndoStack

from embryo_viewer.io.project import Project

__all__ = ["AppState"]


class AppState(QObject):
    """Project, built morphs, time t in [0, 1] and the method shown.

    Signals:
        project_changed(): a project was opened (morphs are not built yet).
        morphs_changed(): the morphs were (re)built, or cleared.
        t_changed(float): the time moved.
        method_changed(str): "proposed" or "linear".
        stale_changed(bool): edits after a fit make it stale.
    """

    project_changed = Signal()
    morphs_changed = Signal()
    t_changed = Signal(float)
    method_changed = Signal(str)
    stale_changed = Signal(bool)
    landmarks_changed = Signal()
    pending_changed = Signal()

    def __init__(self) -> None:
        super().__init__()
        self.project: Project | None = None
        self.morphs: dict[str, Any] = {}
        self.t = 0.0
        self.method = "proposed"
        self.stale = False
        self.observed_edges = np.zeros((0, 2), dtype=np.int64)
        self.undo_stack = QUndoStack(self)
        self.pending_source: np.ndarray | None = None  # a placed source point awaiting its target

    # ------------------------------------------------------------------ landmarks
    def landmarks_edited(self) -> None:
        """Called by the undo commands after they change the landmarks."""
        self.stale = True
        self.stale_changed.emit(True)
        self.landmarks_changed.emit()

    def unique_name(self, stem: str = "landmark") -> str:
        names = set(self.project.landmark_names) if self.project else set()
        k = len(names) + 1
        while f"{stem}_{k}" in names:
            k += 1
        return f"{stem}_{k}"

    def place(self, side: str, point: np.ndarray) -> None:
        """A click on the ``side`` surface while placing landmarks (a Qt-free tool event).

        The point is snapped to the nearest point of that surface. A source point
        waits for its target point; the pair becomes one landmark (one undo step).
        A target click with no source point waiting is ignored.
        """
        from embryo_viewer.app.edits import AddLandmark
        from embryo_viewer.core.closest import closest_points
        from embryo_viewer.io.project import Landmark

        if self.project is None:
            return
        mesh = self.project.source if side == "source" else self.project.target
        point = closest_points(mesh.V, mesh.F, np.asarray(point, dtype=np.float64)[None])[0][0]
        if side == "source":
            self.pending_source = np.asarray(point, dtype=np.float64)
            self.pending_changed.emit()
        elif side == "target" and self.pending_source is not None:
            lm = Landmark(
                self.unique_name(), self.pending_source, np.asarray(point, dtype=np.float64)
            )
            self.pending_source = None
            self.pending_changed.emit()
            self.undo_stack.push(AddLandmark(self, lm))

    def remove_landmark(self, index: int) -> None:
        from embryo_viewer.app.edits import RemoveLandmark

        self.undo_stack.push(RemoveLandmark(self, index))

    def rename_landmark(self, index: int, name: str) -> None:
        from embryo_viewer.app.edits import RenameLandmark

        if self.project is None or not name or name in self.project.landmark_names:
            return
        self.undo_stack.push(RenameLandmark(self, index, name))

    def set_project(self, project: Project) -> None:
        self.project = project
        self.morphs = {}
        self.undo_stack.clear()
        self.pending_source = None
        self.observed_edges = np.array(project.observed_edges, dtype=np.int64).reshape(-1, 2)
        self.project_changed.emit()
        self.morphs_changed.emit()

    def set_morphs(self, morphs: dict[str, Any]) -> None:
        self.morphs = morphs
        self.landmarks_changed.emit()  # residuals are new
        self.stale = False
        self.stale_changed.emit(False)
        self.morphs_changed.emit()

    def set_t(self, t: float) -> None:
        t = float(min(max(t, 0.0), 1.0))
        if t != self.t:
            self.t = t
            self.t_changed.emit(t)

    def set_method(self, method: str) -> None:
        if method not in ("proposed", "linear"):
            raise ValueError(method)
        if method != self.method:
            self.method = method
            self.method_changed.emit(method)

    def positions(self, method: str | None = None, t: float | None = None) -> np.ndarray | None:
        """(n, 3) intermediate positions from the core (None before the morphs are built)."""
        morph = self.morphs.get(method or self.method)
        if morph is None:
            return None
        return morph.evaluate(self.t if t is None else t)
