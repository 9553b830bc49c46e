"""File → Export: a screenshot of the panes, or a video or a 3D animation (glTF or a
one-file web page) written by a child process."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QBuffer, QIODevice
from PySide6.QtWidgets import QFileDialog, QInputDialog, QMainWindow, QMessageBox, QWidget

from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.qt.chain_mode import ChainMode
from embryo_viewer.app.qt.child_export import ChildExport
from embryo_viewer.app.qt.panes import MeshPane
from embryo_viewer.app.qt.status import StatusArea
from embryo_viewer.errors import InputError, one_line
from embryo_viewer.io.atomic import atomic_write_bytes
from embryo_viewer.io.outputs import check_output, inputs_of
from embryo_viewer.io.project import Project
from embryo_viewer.io.recovery import AutosaveSession

__all__ = ["SCREENSHOTS", "Exports"]

#: what a screenshot can hold
SCREENSHOTS = ("all panes", "source", "intermediate", "target", "whole window")

#: each export a child process writes: its command, what it is called, the file kinds
CHILDREN = {
    "video": ("video", "the video", "Video (*.mp4 *.gif)"),
    "animation": (
        "export",
        "the 3D animation",
        "Web page, plays offline (*.html);;glTF binary (*.glb);;glTF (*.gltf)",
    ),
}


def _upper(text: str) -> str:
    """``text`` with its first letter a capital (the rest as it is: "3D", not "3d")."""
    return text[:1].upper() + text[1:]


class Exports:
    """Screenshots, videos and 3D animations of what the window shows.

    Attributes:
        video: the video or 3D animation being written (None when none is).
        kind: which of :data:`CHILDREN` it is.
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
        true_size: Callable[[], bool] = lambda: False,
    ) -> None:
        """``widget_of(what)``: the widget of one of :data:`SCREENSHOTS`;
        ``every_pane()``: the panes, drawn before a screenshot; ``true_size()``: whether
        the chain is shown at true size (a 3D animation is exported so)."""
        self.window, self.state, self.status = window, state, status
        self.chains, self.autosaves = chains, autosaves
        self.widget_of, self.every_pane = widget_of, every_pane
        self.true_size = true_size
        self.video: ChildExport | None = None
        self.kind = "video"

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
        self._child_dialog("video")

    def animation_dialog(self) -> None:
        self._child_dialog("animation")

    def _child_dialog(self, kind: str) -> None:
        if self.state.project is None and self.chains.chain is None:
            return
        _, noun, kinds = CHILDREN[kind]
        path, chosen = QFileDialog.getSaveFileName(self.window, f"Export {noun[4:]}", "", kinds)
        if path and not Path(path).suffix:  # the kind chosen in the dialog names the file
            path += chosen.split("*")[1].split(" ")[0].rstrip(")")
        if path:
            self.start(kind, path)

    def export_video(self, path: str | os.PathLike[str], options: list[str] | None = None) -> bool:
        """Write a video (:meth:`start`)."""
        return self.start("video", path, options)

    def export_animation(
        self, path: str | os.PathLike[str], options: list[str] | None = None
    ) -> bool:
        """Write a 3D animation, ``.glb``, ``.gltf`` or a web page ``.html`` (:meth:`start`)."""
        return self.start("animation", path, options)

    def _options(self, kind: str) -> list[str]:
        """The command's options for what the window shows: the method shown or compare
        mode, and true size."""
        compare = self.state.view.compare
        options = ["--compare"] if compare else ["--method", self.state.method]
        if kind == "animation" and self.true_size():
            options.append("--true-size")
        return options

    def start(
        self, kind: str, path: str | os.PathLike[str], options: list[str] | None = None
    ) -> bool:
        """Write ``kind`` (one of :data:`CHILDREN`) of the chain, or of the project as it
        is now (its unsaved edits too: a copy of it is written beside this window's
        autosave), to ``path`` in a child process, with progress and cancel.
        ``options``: more of the command's options (default: the method shown, compare
        mode, true size)."""
        command, noun, _ = CHILDREN[kind]
        title = f"Cannot export {noun}"
        if self.video is not None:
            self.status.say(f"{_upper(CHILDREN[self.kind][1])} is being written already", 5000)
            return False
        why = self._refused(path)
        if why:
            QMessageBox.critical(self.window, title, why)
            return False
        source: str | Project | None = self.state.project
        if self.chains.chain is not None:
            source = str(self.chains.chain.path)
        if source is None:
            return False
        options = self._options(kind) if options is None else options
        # not *.evp.json: never taken for an autosave to recover
        copy = self.autosaves.folder / f"{command}-{self.autosaves.id}.project.json"
        try:
            self.video = ChildExport(command, source, str(path), options, copy_to=copy)
        except OSError as exc:
            QMessageBox.critical(self.window, title, str(exc))
            return False
        self.kind = kind
        self.video.progress.connect(self._on_progress)
        self.video.finished_ok.connect(self._done)
        self.video.failed.connect(self._failed)
        self.status.busy(0)
        self.status.say(f"Writing {noun} {Path(path).name}: fitting…")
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
        step = "frame" if self.kind == "video" else "pair"
        self.status.say(f"Writing {CHILDREN[self.kind][1]}: {step} {done} of {total}")

    def _finished(self) -> None:
        self.status.idle()
        self.video = None

    def _done(self, path: str) -> None:
        self._finished()
        self.status.say(f"Wrote {path}", 10_000)

    def _failed(self, message: str) -> None:
        self._finished()
        noun = CHILDREN[self.kind][1]
        if message == "cancelled":
            self.status.say(f"{_upper(noun[4:])} cancelled", 5000)
            return
        self.status.say(f"{_upper(noun)} failed: " + message)
        QMessageBox.warning(self.window, f"{_upper(noun)} failed", message)
