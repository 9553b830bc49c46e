"""The landmark table: name, source and target positions, residual after the fit."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import (
    QDockWidget,
    QHBoxLayout,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from embryo_viewer.app.state import AppState

__all__ = ["LandmarkDock"]


def _fmt(p: np.ndarray) -> str:
    return f"{p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f}"


class LandmarkDock(QDockWidget):
    """Lists the landmark pairs; rename in place, delete, toggle the placing tool.

    Signals:
        placing_toggled(bool): the "Place" tool was switched on or off.
    """

    placing_toggled = Signal(bool)

    def __init__(self, state: AppState, parent: QWidget | None = None) -> None:
        super().__init__("Landmarks", parent)
        self.state = state
        body = QWidget()
        layout = QVBoxLayout(body)
        buttons = QHBoxLayout()
        self.place_button = QPushButton("Place pair")
        self.place_button.setCheckable(True)
        self.place_button.setToolTip("Click the source surface, then the target surface")
        self.place_button.toggled.connect(self.placing_toggled)
        self.delete_button = QPushButton("Delete")
        self.delete_button.clicked.connect(self._delete)
        buttons.addWidget(self.place_button)
        buttons.addWidget(self.delete_button)
        buttons.addStretch(1)
        layout.addLayout(buttons)
        self.table = QTableWidget(0, 4)
        self.table.setHorizontalHeaderLabels(["name", "source", "target", "residual"])
        from PySide6.QtWidgets import QHeaderView

        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.verticalHeader().setVisible(False)
        self.setMinimumWidth(430)
        self.table.itemChanged.connect(self._renamed)
        layout.addWidget(self.table)
        self.setWidget(body)
        state.landmarks_changed.connect(self.refresh)
        state.project_changed.connect(self.refresh)

    def _residuals(self) -> np.ndarray | None:
        morph = self.state.morphs.get("proposed")
        warp = getattr(morph, "warp", None)
        if warp is None or self.state.project is None or not self.state.project.landmarks:
            return None
        src, dst = self.state.project.landmark_arrays()
        return np.linalg.norm(warp.apply(src, 1.0) - dst, axis=1)

    def refresh(self) -> None:
        p = self.state.project
        self.table.blockSignals(True)
        self.table.setRowCount(0 if p is None else len(p.landmarks))
        res = self._residuals()
        if p is not None:
            for i, lm in enumerate(p.landmarks):
                self.table.setItem(i, 0, QTableWidgetItem(lm.name))
                for j, text in (
                    (1, _fmt(lm.source)),
                    (2, _fmt(lm.target)),
                    (3, "" if res is None or self.state.stale else f"{res[i]:.4f}"),
                ):
                    item = QTableWidgetItem(text)
                    item.setFlags(item.flags() & ~Qt.ItemFlag.ItemIsEditable)
                    self.table.setItem(i, j, item)
        self.table.blockSignals(False)

    def _renamed(self, item: QTableWidgetItem) -> None:
        if item.column() == 0:
            self.state.rename_landmark(item.row(), item.text().strip())
            self.refresh()

    def _delete(self) -> None:
        rows = sorted({i.row() for i in self.table.selectedIndexes()}, reverse=True)
        for r in rows:
            self.state.remove_landmark(r)
