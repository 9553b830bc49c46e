"""The app's state model: what is open and where the timeline is. Widgets observe it."""

from __future__ import annotations

from typing import Any

import numpy as np
from PySide6.QtCore import QObject, Signal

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

    def __init__(self) -> None:
        super().__init__()
        self.project: Project | None = None
        self.morphs: dict[str, Any] = {}
        self.t = 0.0
        self.method = "proposed"
        self.stale = False
        self.observed_edges = np.zeros((0, 2), dtype=np.int64)

    def set_project(self, project: Project) -> None:
        self.project = project
        self.morphs = {}
        self.observed_edges = np.array(project.observed_edges, dtype=np.int64).reshape(-1, 2)
        self.project_changed.emit()
        self.morphs_changed.emit()

    def set_morphs(self, morphs: dict[str, Any]) -> None:
        self.morphs = morphs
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
