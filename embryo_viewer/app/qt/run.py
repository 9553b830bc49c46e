"""Start the app: ``run(project_path)`` creates the QApplication and the window."""

from __future__ import annotations

import os
import sys

__all__ = ["run"]


def run(project_path: str | os.PathLike[str] | None) -> int:
    from PySide6.QtWidgets import QApplication

    from embryo_viewer.app.qt.main_window import MainWindow

    app = QApplication.instance() or QApplication(sys.argv[:1])
    window = MainWindow(project_path)
    window.show()
    return int(app.exec())
