"""File → Export: a screenshot of the panes, or a video written by a child process."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QBuffer, QIODevice
from PySide6.QtWidgets import QFileDialog, QInputDialog, QMainWindow, QMessageBox, QWidget

from embryo_viewer.app.chain_mode import ChainMode
from embryo_viewer.app.panes import MeshPane
from embryo_viewer.app.state import AppState
from embryo_viewer.app.status import StatusArea
from embryo_viewer.app.video_export import VideoExport
from embryo_viewer.errors import InputError, one_line
from embryo_viewer.io.atomic import atomic_write_bytes
from embryo_viewer.io.outputs import check_output, inputs_of
from embryo_viewer.io.project import Project
from embryo_viewer.io.recovery import AutosaveSession

__all__ = ["SCREENSHOTS", "Exports"]

#: what a screenshot can hold
SCREENSHOTS = ("all panes", "source", "intermediate", "target", "whole window")


class Exports:
    """Screenshots and videos of what the window shows.

    Attributes:
        video: the video being written (None when none is).
    """

    def __init__(
        self,
        window: QMainWindow,
        state: AppState,
        status: StatusArea,
        chains: ChainMode,
        autosaves: AutosaveSession,
        widget_of: Callable[[str], QWidget],
        every_pane: Callable[[], list[MeshPane]],
    ) -> None:
        """``widget_of(what)``: the widget of one of :data:`SCREENSHOTS`;
        ``every_pane()``: the panes, drawn before a screenshot."""
        self.window, self.state, self.status = window, state, status
        self.chains, self.autosaves = chains, autosaves
        self.widget_of, self.every_pane = widget_of, every_pane
        self.video: VideoExport | None = None

    def screenshot_dialog(self) -> None:
        what, ok = QInputDialog.getItem(
            self.window, "Export screenshot", "What to export:", list(SCREENSHOTS), 0, False
        )
        if not ok:
            return
        path, _ = QFileDialog.getSaveFileName(self.window, "Export screenshot", "", "PNG (*.png)")
        if path:
            self.screenshot(path, what)

    def _refused(self, path: str | os.PathLike[str]) -> str:
        """Why ``path`` may not be written (the output policy of
        :mod:`embryo_viewer.io.outputs`: not the project, the chain or a file they name,
        not a device or FIFO, its folder there), or ""."""
        project = self.state.project
        read = [p for p in (project and project.path, self._chain_path()) if p is not None]
        try:
            check_output(Path(path), folder=False, inputs=inputs_of(read))
        except InputError as exc:
            return one_line(str(exc))
        return ""

    def _chain_path(self) -> Path | None:
        return None if self.chains.chain is None else self.chains.chain.path

    def screenshot(self, path: str | os.PathLike[str], what: str = "all panes") -> bool:
        """Save the panes shown ("all panes"), one pane, or the whole window as a PNG
        (atomically, by the output policy); False, said in a dialog, when refused."""
        why = self._refused(path)
        if why:
            QMessageBox.critical(self.window, "Cannot save the screenshot", why)
            return False
        widget = self.widget_of(what)
        for pane in self.every_pane():
            pane.flush()  # what is waiting to be drawn is in the picture
        buffer = QBuffer()
        buffer.open(QIODevice.OpenModeFlag.WriteOnly)
        if not widget.grab().save(buffer, "PNG"):
            QMessageBox.critical(self.window, "Cannot save the screenshot", f"{path}: not drawn")
            return False
        try:
            atomic_write_bytes(path, bytes(buffer.data()))
        except (InputError, OSError) as exc:
            where = getattr(exc, "filename", None) or path
            text = str(exc) if isinstance(exc, InputError) else f"{where}: {exc.strerror}"
            QMessageBox.critical(self.window, "Cannot save the screenshot", one_line(text))
            return False
        return True

    def video_dialog(self) -> None:
        if self.state.project is None and self.chains.chain is None:
            return
        path, _ = QFileDialog.getSaveFileName(
            self.window, "Export video", "", "Video (*.mp4 *.gif)"
        )
        if path:
            self.export_video(path)

    def export_video(self, path: str | os.PathLike[str], options: list[str] | None = None) -> bool:
        """Write a video of the chain, or of the project as it is now (its unsaved edits
        too: a copy of it is written beside this window's autosave), to ``path`` in a
        child process, with progress and cancel. ``options``: more of the video
        command's options (default: the method shown, and compare mode)."""
        if self.video is not None:
            self.status.say("A video is being written already", 5000)
            return False
        why = self._refused(path)
        if why:
            QMessageBox.critical(self.window, "Cannot export the video", why)
            return False
        source: str | Project | None = self.state.project
        if self.chains.chain is not None:
            source = str(self.chains.chain.path)
        if source is None:
            return False
        if options is None:
            compare = self.state.view.compare
            options = ["--compare"] if compare else ["--method", self.state.method]
        # not *.evp.json: never taken for an autosave to recover
        copy = self.autosaves.folder / f"video-{self.autosaves.id}.project.json"
        try:
            self.video = VideoExport(source, str(path), options, copy_to=copy)
        except OSError as exc:
            QMessageBox.critical(self.window, "Cannot export the video", str(exc))
            return False
        self.video.progress.connect(self._on_progress)
        self.video.finished_ok.connect(self._done)
        self.video.failed.connect(self._failed)
        self.status.busy(0)
        self.status.say(f"Writing the video {Path(path).name}: fitting…")
        self.video.start()
        return True

    def cancel(self) -> None:
        if self.video is not None:
            self.video.cancel()

    def stop(self) -> None:
        """Cancel the video being written and wait for it (the window closes)."""
        if self.video is not None:
            self.video.cancel()
            self.video.wait()

    def _on_progress(self, done: int, total: int) -> None:
        self.status.step(done, total)
        self.status.say(f"Writing the video: frame {done} of {total}")

    def _finished(self) -> None:
        self.status.idle()
        self.video = None

    def _done(self, path: str) -> None:
        self._finished()
        self.status.say(f"Wrote {path}", 10_000)

    def _failed(self, message: str) -> None:
        self._finished()
        if message == "cancelled":
            self.status.say("Video cancelled", 5000)
            return
        self.status.say("The video failed: " + message)
        QMessageBox.warning(self.window, "The video failed", message)
