"""The document's life: open (a project or a chain), new, save, save as, autosave,
recovery of unsaved work, and the question before unsaved edits would be lost."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QFileDialog, QMainWindow, QMenu, QMessageBox

from embryo_viewer.app.document.recent import add_recent, read_recent
from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.qt.chain_mode import ChainMode
from embryo_viewer.app.qt.fit_control import FitControl
from embryo_viewer.app.qt.status import StatusArea
from embryo_viewer.app.qt.worker import ProjectLoader
from embryo_viewer.errors import InputError
from embryo_viewer.io.project import Project, new_project, save_project
from embryo_viewer.io.recovery import AutosaveSession, Orphan, orphans

__all__ = ["DocumentFiles"]

#: how often the unsaved edits are written to the autosave besides after each edit (ms)
AUTOSAVE_EVERY = 60_000


class DocumentFiles:
    """Where the document comes from and goes to.

    Attributes:
        autosaves: this window's own autosave, locked while the window lives.
        loader: the thread reading the project being opened (None before).
    """

    def __init__(
        self,
        window: QMainWindow,
        state: AppState,
        status: StatusArea,
        fits: FitControl,
        chains: ChainMode,
    ) -> None:
        self.window, self.state, self.status = window, state, status
        self.fits, self.chains = fits, chains
        self.loader: ProjectLoader | None = None
        self.autosaves = AutosaveSession()
        self._timer = QTimer(window)
        self._timer.setInterval(AUTOSAVE_EVERY)
        self._timer.timeout.connect(self.autosave)
        self._timer.start()
        state.undo_stack.index_changed.connect(self._edited)

    def _title(self, name: str) -> None:
        self.window.setWindowTitle(f"embryo-viewer — {name}")

    # ------------------------------------------------------------------ opening
    def open_path(self, path: str | os.PathLike[str]) -> bool:
        """Open a chain (``*.evc.json``) or a project (anything else)."""
        if str(path).endswith(".evc.json"):
            return self.open_chain(path)
        return self.open_project(path)

    def open_project(self, path: str | os.PathLike[str]) -> bool:
        """Start reading the project at ``path`` in a worker thread (the window stays
        live, with a busy indicator); it replaces the current one once read, and its
        fit starts. False when the user kept the current project's unsaved edits."""
        if not self.may_discard():
            return False
        self._stop_loading()
        self.loader = ProjectLoader(str(path))
        self.loader.loaded.connect(lambda project, path=path: self._opened(project, path))
        self.loader.failed.connect(self._open_failed)
        self.status.busy(0, cancel=False)
        self.status.say(f"Opening {Path(path).name}…")
        self.loader.start()
        return True

    def _stop_loading(self) -> None:
        if self.loader is not None and self.loader.isRunning():
            self.loader.loaded.disconnect()  # the newer request (or the close) wins
            self.loader.failed.disconnect()
            self.loader.wait(60_000)  # reading is bounded by the file sizes

    def _opened(self, project: Project, path: str | os.PathLike[str]) -> None:
        self.status.idle()
        self.chains.leave()
        self.state.set_project(project)
        self._title(Path(path).name)
        add_recent(path)
        self.fits.start()
        notes = project.source.warnings() + project.target.warnings()
        if notes:  # after the fit's own message, so that it stays readable
            self.status.say(f"{len(notes)} mesh warning(s): " + "; ".join(notes), 20_000)

    def _open_failed(self, message: str) -> None:
        self.status.idle()
        self.status.say("Cannot open the project: " + message)
        QMessageBox.critical(self.window, "Cannot open the project", message)

    def open_chain(self, path: str | os.PathLike[str]) -> bool:
        """Open a chain: one timeline across its stages
        (:mod:`~embryo_viewer.app.qt.chain_mode`)."""
        if not self.may_discard():
            return False
        try:
            self.chains.open(path)
        except InputError as exc:
            QMessageBox.critical(self.window, "Cannot open the chain", str(exc))
            return False
        add_recent(path)
        return True

    def new_project(self, source: str | os.PathLike[str], target: str | os.PathLike[str]) -> bool:
        """A new project of two mesh files; place landmarks, then fit."""
        if not self.may_discard():
            return False
        try:
            project = new_project(source, target)
        except InputError as exc:
            QMessageBox.critical(self.window, "Cannot read the mesh", str(exc))
            return False
        self.chains.leave()
        self.state.set_project(project)
        self.state.edited()  # unsaved
        self.state.dirty_recovered = True
        self.status.say(
            "New project: place at least 4 landmark pairs (Place landmarks), then Fit → Fit again"
        )
        return True

    # ------------------------------------------------------------------ dialogs
    def new_dialog(self) -> None:
        from embryo_viewer.app.qt.new_dialog import NewProjectDialog

        dialog = NewProjectDialog(self.window)
        if dialog.exec():
            self.new_project(*dialog.paths())

    def open_dialog(self) -> None:
        path, _ = QFileDialog.getOpenFileName(
            self.window, "Open project", "", "Projects and chains (*.evp.json *.evc.json *.json)"
        )
        if path:
            self.open_path(path)

    def save_as_dialog(self) -> None:
        if self.state.project is None:
            return
        path, _ = QFileDialog.getSaveFileName(
            self.window, "Save project as", "", "Projects (*.evp.json)"
        )
        if path:
            self.save_as(path)

    def fill_recent(self, menu: QMenu) -> None:
        """``menu`` lists the files opened last (newest first)."""
        menu.clear()
        items = read_recent()
        if not items:
            menu.addAction("(none)").setEnabled(False)
        for path in items:
            act = menu.addAction(str(path))
            act.triggered.connect(lambda _c=False, path=path: self.open_path(path))

    # ------------------------------------------------------------------ saving
    def dirty(self) -> bool:
        """Edits that are not in the project's file."""
        return self.state.project is not None and (
            not self.state.undo_stack.is_clean() or self.state.dirty_recovered
        )

    def _ask_to_save(self, question: str) -> bool:
        """Save, Discard or Cancel the unsaved edits; True to go on (saved or discarded)."""
        if not self.dirty():
            return True
        answer = QMessageBox.question(
            self.window,
            "Unsaved changes",
            question,
            QMessageBox.StandardButton.Save
            | QMessageBox.StandardButton.Discard
            | QMessageBox.StandardButton.Cancel,
        )
        if answer == QMessageBox.StandardButton.Cancel:
            return False
        if answer == QMessageBox.StandardButton.Save:
            return self.save()
        self.autosaves.clear()  # discarded
        return True

    def may_discard(self) -> bool:
        """Before another project replaces this one: its unsaved edits saved or given up."""
        return self._ask_to_save("Save the changes to the current project first?")

    def save_as(self, path: str | os.PathLike[str]) -> bool:
        """Save under a new name (atomic); the project then belongs to that file."""
        self.state.end_stroke()  # a stroke in progress is saved as painted so far
        p = self.state.project
        if p is None:
            return False
        return self._write(p, lambda: save_project(p, path))

    def save(self) -> bool:
        """Save to the project's own file (atomic); Save As when it has none."""
        self.state.end_stroke()  # a stroke in progress is saved as painted so far
        p = self.state.project
        if p is None:
            return False
        if p.path is None:
            self.save_as_dialog()
            return self.state.undo_stack.is_clean()
        return self._write(p, lambda: save_project(p))

    def _write(self, project: Project, write: Callable[[], object]) -> bool:
        try:
            write()
        except (InputError, OSError) as exc:
            QMessageBox.critical(self.window, "Cannot save", str(exc))
            return False
        assert project.path is not None
        self.state.undo_stack.set_clean()
        self.state.dirty_recovered = False
        self.autosaves.clear()
        add_recent(project.path)
        self._title(project.path.name)
        self.status.say(f"Saved {project.path}", 5000)
        return True

    # ------------------------------------------------------------------ autosave and recovery
    def _edited(self, _index: int) -> None:
        self.autosave()

    def autosave(self) -> None:
        """Write the unsaved edits to this window's autosave
        (:mod:`~embryo_viewer.io.recovery`)."""
        if not self.dirty():  # saved, or every edit undone: nothing to recover
            self.autosaves.clear()
            return
        try:
            self.autosaves.write(self.state.project)
        except (OSError, InputError) as exc:
            self.status.say(f"Autosave failed: {exc}", 10000)

    def offer_recovery(self) -> bool:
        """Offer back the unsaved work windows that did not close cleanly left behind,
        newest first; recover the first one accepted. What cannot be loaded is moved
        aside (never deleted) and the message says where; what is neither recovered
        nor declined stays for the next start."""
        found = orphans(self.autosaves.folder)
        recovered = False
        for k, orphan in enumerate(found):
            if recovered:
                orphan.release()  # offered at the next start
                continue
            answer = QMessageBox.question(
                self.window,
                "Recover unsaved work?",
                f"A window of embryo-viewer did not close cleanly. Recover {orphan.describe()}?"
                + (f"\n({len(found) - k - 1} more after this one.)" if k + 1 < len(found) else ""),
                QMessageBox.StandardButton.Yes
                | QMessageBox.StandardButton.No
                | QMessageBox.StandardButton.Cancel,
            )
            if answer == QMessageBox.StandardButton.No:
                orphan.discard()
            elif answer == QMessageBox.StandardButton.Yes:
                recovered = self._recover(orphan)
            else:
                orphan.release()
        return recovered

    def _recover(self, orphan: Orphan) -> bool:
        try:
            project = orphan.load()
        except InputError as exc:
            kept = orphan.set_aside()
            QMessageBox.critical(
                self.window, "Cannot recover", f"{exc}\n\nThe autosave is kept at {kept}."
            )
            return False
        self.state.set_project(project)
        self.state.landmarks_edited()
        self.state.dirty_recovered = True
        try:  # this window's autosave holds the work before the old one goes
            self.autosaves.write(project)
        except (OSError, InputError) as exc:
            orphan.release()
            self.status.say(f"Autosave failed: {exc}", 10000)
        else:
            orphan.discard()
        self.fits.start()
        return True

    # ------------------------------------------------------------------ closing
    def close(self) -> bool:
        """The window closes: unsaved edits saved or given up (False: the user keeps
        the window open), then the autosave released and the loading stopped."""
        if not self._ask_to_save("Save the changes to the project before closing?"):
            return False
        self.autosaves.close()
        self._timer.stop()
        try:
            self.state.undo_stack.index_changed.disconnect(self._edited)
        except ValueError:  # a second close
            pass
        self._stop_loading()
        return True
