"""The fit of the open project, in a worker thread: started, followed, cancelled."""

from __future__ import annotations

from PySide6.QtWidgets import QMessageBox, QWidget

from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.qt.status import StatusArea
from embryo_viewer.app.qt.worker import FitWorker
from embryo_viewer.builds import Built

__all__ = ["FitControl"]


class FitControl:
    """Fits the document's project (:class:`~embryo_viewer.app.qt.worker.FitWorker`, read
    from its saved build when that is up to date) and hands the build to the document.

    Attributes:
        worker: the last fit's worker (None before the first).
    """

    def __init__(self, parent: QWidget, state: AppState, status: StatusArea) -> None:
        self.parent, self.state, self.status = parent, state, status
        self.worker: FitWorker | None = None

    def running(self) -> bool:
        return self.worker is not None and self.worker.isRunning()

    def start(self) -> None:
        """Fit again (nothing while a fit runs, or with fewer than 4 landmark pairs)."""
        if self.state.project is None or self.running():
            return
        n = len(self.state.project.landmarks)
        if n < 4:
            self.status.say(
                f"The fit needs at least 4 landmark pairs; the project has {n}. "
                "Use Place landmarks: click the source, then the target."
            )
            return
        saved = self.state.undo_stack.is_clean() and not self.state.dirty_recovered
        self.worker = FitWorker(self.state.project, saved=saved)
        self.worker.progress.connect(self._on_progress)
        self.worker.finished_ok.connect(self._on_fitted)
        self.worker.failed.connect(self.failed)
        self.worker.cancelled.connect(lambda: self.status.say("Fit cancelled"))
        self.worker.finished.connect(self.status.idle)
        self.status.busy(0)
        self.status.say("Fitting W' in all 6 orders and building the morph…")
        self.worker.start()

    def cancel(self) -> None:
        if self.worker is not None:
            self.worker.cancel()

    def stop(self) -> None:
        """Cancel a running fit and wait for it (the window closes)."""
        if self.running():
            assert self.worker is not None
            self.worker.cancel()
            self.worker.wait(30000)

    def _on_fitted(self, built: Built) -> None:
        self.state.set_built(built)

    def _on_progress(self, done: int, total: int, what: str) -> None:
        self.status.step(done, total)
        self.status.say(f"Fitting: {what} ({done}/{total})")

    def failed(self, message: str) -> None:
        QMessageBox.warning(self.parent, "The fit failed", message)
        self.status.say("The fit failed: " + message)

