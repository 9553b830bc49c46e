"""The status bar's busy indicator: a progress bar, *Cancel*, and messages."""

from __future__ import annotations

from PySide6.QtWidgets import QLabel, QMainWindow, QProgressBar, QPushButton

__all__ = ["SYNTHETIC_NOTE", "StatusArea"]

SYNTHETIC_NOTE = "synthetic models — not medical data"


class StatusArea:
    """The window's status bar with a progress bar and a *Cancel* button (hidden when
    idle) and the note that the bundled models are synthetic."""

    def __init__(self, window: QMainWindow) -> None:
        self.bar = window.statusBar()
        self.progress = QProgressBar()
        self.progress.setMaximumWidth(260)
        self.progress.hide()
        self.cancel_button = QPushButton("Cancel")
        self.cancel_button.hide()
        self.bar.addPermanentWidget(self.progress)
        self.bar.addPermanentWidget(self.cancel_button)
        self.bar.addPermanentWidget(QLabel(SYNTHETIC_NOTE))

    def say(self, message: str, ms: int = 0) -> None:
        """Show ``message`` (for ``ms`` milliseconds; 0: until the next one)."""
        self.bar.showMessage(message, ms)

    def busy(self, total: int, cancel: bool = True) -> None:
        """The progress bar (``total`` steps; 0: busy, without steps), and *Cancel*."""
        self.progress.setRange(0, total)
        self.progress.show()
        if cancel:
            self.cancel_button.show()

    def step(self, done: int, total: int) -> None:
        self.progress.setRange(0, total)
        self.progress.setValue(done)

    def idle(self) -> None:
        self.progress.hide()
        self.cancel_button.hide()
