"""The landmark table: name, partition, source and target positions, residual after the
fit; unpaired landmarks (one side missing) are flagged in red."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QAbstractItemView,
    QDockWidget,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from embryo_viewer.app.document.state import AppState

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
        self.table = QTableWidget(0, 6)
        self.table.setHorizontalHeaderLabels(
            ["name", "partition", "source", "target", "residual", ""]
        )
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        from PySide6.QtWidgets import QHeaderView

        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.verticalHeader().setVisible(False)
        self.setMinimumWidth(430)
        self.table.itemChanged.connect(self._renamed)
        self.table.itemSelectionChanged.connect(self._selected_rows)
        layout.addWidget(self.table)
        self.summary = QLabel("")
        self.summary.setWordWrap(True)
        layout.addWidget(self.summary)
        self.setWidget(body)
        state.landmarks_changed.connect(self.refresh)
        state.project_changed.connect(self.refresh)

    def _partitions(self) -> list[str]:
        """The partition of each landmark (of the face it snaps to, source side first)."""
        from embryo_viewer.core.correspond.partition_spec import landmark_partitions

        p = self.state.project
        assert p is not None
        spec = p.partitions
        out = ["whole surface" if spec is None else ""] * len(p.landmarks)
        if spec is None:
            return out
        for side in ("target", "source"):  # the source wins where both exist
            pts, idx = p.side_points(side)
            mesh = p.source if side == "source" else p.target
            labels = landmark_partitions(mesh, getattr(spec, side), pts)
            for i, lab in zip(idx, labels, strict=True):
                out[i] = spec.name(int(lab))
        return out

    def _residuals(self) -> dict[int, float]:
        """|W'(1) x_source - x_target| of each paired landmark (its partition's W')."""
        from embryo_viewer.core.correspond.partition_spec import landmark_partitions

        p = self.state.project
        morph = self.state.morphs.get("proposed")
        if morph is None or p is None or self.state.stale:
            return {}
        idx = [i for i, lm in enumerate(p.landmarks) if lm.paired]
        if not idx:
            return {}
        src, dst = p.landmark_arrays()
        if morph.spec is None:
            labels = np.zeros(len(src), dtype=np.int64)
        else:
            labels = landmark_partitions(p.source, morph.spec.source, src)
        warps = {piece.pid: piece.warp for piece in morph.pieces}
        if any(warps[int(lab)] is None for lab in labels):
            return {}
        moved = np.array(
            [warps[int(lab)].apply(x[None], 1.0)[0] for lab, x in zip(labels, src, strict=True)]
        )
        res = np.linalg.norm(moved - dst, axis=1)
        return dict(zip(idx, res.tolist(), strict=True))

    def refresh(self) -> None:
        p = self.state.project
        self.table.blockSignals(True)
        self.table.setRowCount(0 if p is None else len(p.landmarks))
        if p is not None:
            res = self._residuals()
            parts = self._partitions()
            unpaired = 0
            for i, lm in enumerate(p.landmarks):
                self.table.setItem(i, 0, QTableWidgetItem(lm.name))
                missing = [s for s in ("source", "target") if getattr(lm, s) is None]
                unpaired += bool(missing)
                status = f"unpaired: no {missing[0]}" if missing else ""
                for j, text in (
                    (1, parts[i]),
                    (2, "—" if lm.source is None else _fmt(lm.source)),
                    (3, "—" if lm.target is None else _fmt(lm.target)),
                    (4, f"{res[i]:.4f}" if i in res else ""),
                    (5, status),
                ):
                    item = QTableWidgetItem(text)
                    item.setFlags(item.flags() & ~Qt.ItemFlag.ItemIsEditable)
                    if missing:
                        item.setForeground(QBrush(QColor(190, 30, 30)))
                    self.table.setItem(i, j, item)
            self.summary.setText(
                f"{len(p.landmarks) - unpaired} pairs"
                + (
                    f"; {unpaired} unpaired (select one, then click its missing side with "
                    "Place landmarks)"
                    if unpaired
                    else ""
                )
            )
        self.table.blockSignals(False)

    def _selected_rows(self) -> None:
        rows = sorted({i.row() for i in self.table.selectedIndexes()})
        self.state.select_landmarks(rows)

    def _renamed(self, item: QTableWidgetItem) -> None:
        if item.column() == 0:
            self.state.rename_landmark(item.row(), item.text().strip())
            self.refresh()

    def _delete(self) -> None:
        rows = sorted({i.row() for i in self.table.selectedIndexes()}, reverse=True)
        for r in rows:
            self.state.remove_landmark(r)
