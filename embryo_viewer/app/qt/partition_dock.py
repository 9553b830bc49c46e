"""The partition dock: the list of partitions and the brush, eraser and fill tools.

Each row shows a partition's colour, name (editable), face counts on both
sides and, live, whether it is a valid disk on both sides (from the core's
:func:`~embryo_viewer.core.correspond.partition_spec.partition_status`).
"""

from __future__ import annotations

import numpy as np
from matplotlib import colormaps
from PySide6.QtCore import Qt
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QAbstractItemView,
    QCheckBox,
    QDockWidget,
    QDoubleSpinBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from embryo_viewer.app.document.state import AppState

__all__ = ["UNASSIGNED_RGB", "PartitionDock", "partition_colours", "partition_rgb"]

UNASSIGNED_RGB = (150, 150, 150)
_TAB20 = np.array(colormaps["tab20"].colors)
#: light tab20 tones first: shaded surfaces stay readable and landmarks stand out on them
_PALETTE = (_TAB20[[1, 3, 5, 7, 9, 11, 13, 17, 19, 0, 2, 4]] * 255).astype(np.uint8)


def partition_rgb(pid: int) -> tuple[int, int, int]:
    """The colour of partition ``pid`` (grey for unassigned faces, id < 0)."""
    if pid < 0:
        return UNASSIGNED_RGB
    r, g, b = _PALETTE[pid % len(_PALETTE)]
    return int(r), int(g), int(b)


def partition_colours(labels: np.ndarray) -> np.ndarray:
    """Face colours (m, 3) uint8 for per-face partition labels (m,)."""
    labels = np.asarray(labels, dtype=np.int64)
    out = _PALETTE[np.mod(labels, len(_PALETTE))]
    out[labels < 0] = UNASSIGNED_RGB
    return out


class PartitionDock(QDockWidget):
    """Partitions: the list, add / remove / rename, brush radius, the three tools."""

    def __init__(self, state: AppState, parent: QWidget | None = None) -> None:
        super().__init__("Partitions", parent)
        self.state = state
        body = QWidget()
        layout = QVBoxLayout(body)
        tools = QHBoxLayout()
        self.tool_buttons: dict[str, QPushButton] = {}
        for tool, text, tip in (
            ("paint", "Brush", "Paint faces with the selected partition (drag on the surface)"),
            ("erase", "Eraser", "Unassign faces (drag on the surface)"),
            ("fill", "Fill", "Give the selected partition to the connected region clicked"),
        ):
            b = QPushButton(text)
            b.setCheckable(True)
            b.setToolTip(tip)
            b.toggled.connect(lambda on, tool=tool: self._tool_button(tool, on))
            self.tool_buttons[tool] = b
            tools.addWidget(b)
        tools.addWidget(QLabel("radius"))
        self.radius = QDoubleSpinBox()
        self.radius.setRange(0.2, 25.0)
        self.radius.setDecimals(1)
        self.radius.setSingleStep(0.5)
        self.radius.setSuffix(" %")
        self.radius.setToolTip("Brush radius, in % of the mesh's bounding-box diagonal")
        self.radius.setValue(100 * state.brush_radius)
        self.radius.valueChanged.connect(lambda v: setattr(state, "brush_radius", v / 100.0))
        tools.addWidget(self.radius)
        tools.addStretch(1)
        layout.addLayout(tools)
        self.show_box = QCheckBox("Show partitions on source and target")
        layout.addWidget(self.show_box)
        self.table = QTableWidget(0, 5)
        self.table.setHorizontalHeaderLabels(["", "name", "source", "target", "check"])
        header = self.table.horizontalHeader()
        header.setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        header.setSectionResizeMode(4, QHeaderView.ResizeMode.Stretch)
        self.table.verticalHeader().setVisible(False)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.table.itemChanged.connect(self._renamed)
        self.table.itemSelectionChanged.connect(self._selected)
        layout.addWidget(self.table, 1)
        self.unassigned = QLabel("")
        self.unassigned.setWordWrap(True)
        layout.addWidget(self.unassigned)
        row = QHBoxLayout()
        self.add_button = QPushButton("Add")
        self.add_button.clicked.connect(lambda: self.state.add_partition())
        self.remove_button = QPushButton("Remove")
        self.remove_button.setToolTip("Unassign the faces of the selected partition")
        self.remove_button.clicked.connect(self._remove)
        row.addWidget(self.add_button)
        row.addWidget(self.remove_button)
        row.addStretch(1)
        layout.addLayout(row)
        self.setWidget(body)
        self._ids: list[int] = []
        state.partitions_changed.connect(self.refresh)
        state.project_changed.connect(self.refresh)
        state.tool_changed.connect(self._on_tool)

    # ------------------------------------------------------------------ tools
    def _tool_button(self, tool: str, on: bool) -> None:
        if on:
            self.state.set_tool(tool)
        elif self.state.tool == tool:
            self.state.set_tool("navigate")

    def _on_tool(self, tool: str) -> None:
        for name, b in self.tool_buttons.items():
            b.blockSignals(True)
            b.setChecked(name == tool)
            b.blockSignals(False)

    # ------------------------------------------------------------------ list
    def refresh(self) -> None:
        from embryo_viewer.core.correspond.partition_spec import partition_status

        p = self.state.project
        self.table.blockSignals(True)
        self.table.setRowCount(0)
        self._ids = []
        if p is None:
            self.table.blockSignals(False)
            return
        spec = p.partitions
        if spec is None:
            rows = [(0, "whole surface (no partitions)", p.source.n_faces, p.target.n_faces, "")]
            self.unassigned.setText("Paint with the brush to divide the surfaces into partitions.")
        else:
            status = {s.pid: s for s in partition_status(p.source, p.target, spec)}
            rows = []
            for pid in self.state.partition_ids():
                st = status.get(pid)
                check = "no faces yet" if st is None else st.describe()
                rows.append(
                    (
                        pid,
                        spec.name(pid),
                        int(np.count_nonzero(spec.source == pid)),
                        int(np.count_nonzero(spec.target == pid)),
                        check,
                    )
                )
            un_s = int(np.count_nonzero(spec.source < 0))
            un_t = int(np.count_nonzero(spec.target < 0))
            self.unassigned.setText(
                f"Unassigned faces: {un_s} on the source, {un_t} on the target "
                "(the fit needs every face in a partition)."
                if un_s or un_t
                else "Every face is in a partition."
            )
        self.table.setRowCount(len(rows))
        for r, (pid, name, ns, nt, check) in enumerate(rows):
            self._ids.append(pid)
            swatch = QTableWidgetItem("")
            swatch.setBackground(QBrush(QColor(*partition_rgb(pid))))
            swatch.setFlags(Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable)
            self.table.setItem(r, 0, swatch)
            self.table.setItem(r, 1, QTableWidgetItem(name))
            for c, text in ((2, str(ns)), (3, str(nt)), (4, check)):
                item = QTableWidgetItem(text)
                item.setFlags(Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable)
                if c == 4:
                    bad = check not in ("a disk on both sides", "")
                    item.setForeground(QBrush(QColor(190, 30, 30) if bad else QColor(20, 120, 40)))
                    item.setText(("✗ " if bad else "✓ ") + check if check else "")
                self.table.setItem(r, c, item)
        if self.state.current_partition in self._ids:
            self.table.selectRow(self._ids.index(self.state.current_partition))
        self.table.blockSignals(False)

    def check_texts(self) -> dict[int, str]:
        """The check column by partition id (what the user reads)."""
        return {pid: self.table.item(r, 4).text() for r, pid in enumerate(self._ids)}

    def _selected(self) -> None:
        rows = {i.row() for i in self.table.selectedIndexes()}
        if rows:
            self.state.current_partition = self._ids[min(rows)]

    def _renamed(self, item: QTableWidgetItem) -> None:
        if item.column() == 1 and self.state.project is not None:
            name = item.text().strip()
            pid = self._ids[item.row()]
            if self.state.project.partitions is None and name:
                self.state.ensure_partitions()
            self.state.rename_partition(pid, name)
            self.refresh()

    def _remove(self) -> None:
        if self.state.project is None or self.state.project.partitions is None:
            return
        rows = {i.row() for i in self.table.selectedIndexes()}
        if rows:
            self.state.remove_partition(self._ids[min(rows)])
