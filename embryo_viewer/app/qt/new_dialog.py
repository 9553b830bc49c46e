"""File → New from two meshes: pick the source and the target mesh files."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QWidget,
)

from embryo_viewer.io.meshes import MESH_SUFFIXES

__all__ = ["NewProjectDialog"]

MESH_FILTER = "Meshes (" + " ".join(f"*{s}" for s in MESH_SUFFIXES) + ")"


class NewProjectDialog(QDialog):
    """Two file fields (source, target); OK once both name existing files."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle("New project from two meshes")
        form = QFormLayout(self)
        form.addRow(
            QLabel(
                "The source is the earlier stage, the target the later one. Each may have "
                "its own connectivity.\nFormats: " + ", ".join(MESH_SUFFIXES)
            )
        )
        self.fields: dict[str, QLineEdit] = {}
        for side in ("source", "target"):
            edit = QLineEdit()
            edit.setMinimumWidth(420)
            edit.textChanged.connect(self._validate)
            browse = QPushButton("Browse…")
            browse.clicked.connect(lambda _c=False, side=side: self._browse(side))
            row = QHBoxLayout()
            row.addWidget(edit, 1)
            row.addWidget(browse)
            form.addRow(f"{side.capitalize()} mesh", row)
            self.fields[side] = edit
        self.buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        form.addRow(self.buttons)
        self._validate()

    def _browse(self, side: str) -> None:
        path, _ = QFileDialog.getOpenFileName(self, f"{side.capitalize()} mesh", "", MESH_FILTER)
        if path:
            self.fields[side].setText(path)

    def _validate(self) -> None:
        ok = all(Path(f.text()).is_file() for f in self.fields.values())
        self.buttons.button(QDialogButtonBox.StandardButton.Ok).setEnabled(ok)

    def paths(self) -> tuple[Path, Path]:
        return Path(self.fields["source"].text()), Path(self.fields["target"].text())
