"""File → Export → Video… and 3D animation…: the ``embryo-viewer video`` or ``export``
command run as a child process.

Rendering a few hundred frames, or sampling every pair of a chain, takes a while; a
child process keeps the window live (its rendering never touches the window's OpenGL
context), reports each step on its stdout (``progress k n``) and can be cancelled by
ending it (it removes its unfinished file).
"""

from __future__ import annotations

import json
import sys
from collections.abc import Sequence
from pathlib import Path

from PySide6.QtCore import QObject, QProcess, QTimer, Signal

from embryo_viewer.io.atomic import atomic_write_text
from embryo_viewer.io.project import Project, project_dict

__all__ = ["ChildExport"]


class ChildExport(QObject):
    """One export by the command ``command`` (``video`` or ``export``).

    Signals:
        progress(int, int): steps done (frames, pairs), steps in all.
        finished_ok(str): the file written.
        failed(str): the command's one-line message (or why it stopped).
    """

    progress = Signal(int, int)
    finished_ok = Signal(str)
    failed = Signal(str)

    def __init__(
        self,
        command: str,
        source: str | Project,
        output: str,
        options: Sequence[str] = (),
        copy_to: Path | None = None,
    ) -> None:
        """``source``: a project or chain file, or a project as edited, which is first
        written to ``copy_to`` (removed once the command ends; raises OSError when it
        cannot be written)."""
        super().__init__()
        self.output = output
        self._copy: Path | None = None
        if not isinstance(source, str):
            assert copy_to is not None
            atomic_write_text(copy_to, json.dumps(project_dict(source, copy_to)) + "\n")
            self._copy, source = copy_to, str(copy_to)
        self.process = QProcess(self)
        self.process.setProgram(sys.executable)
        self.process.setArguments(
            ["-m", "embryo_viewer.cli", command, source, "-o", output, "--progress-lines", *options]
        )
        self.process.readyReadStandardOutput.connect(self._read)
        self.process.finished.connect(self._finished)
        self.command = command
        self._cancelled = False

    def start(self) -> None:
        self.process.start()

    def cancel(self) -> None:
        """End the command: asked to stop (it removes its unfinished file), then ended."""
        self._cancelled = True
        self.process.terminate()
        QTimer.singleShot(5000, self._kill)

    def _kill(self) -> None:
        if self.process.state() != QProcess.ProcessState.NotRunning:
            self.process.kill()

    def wait(self, ms: int = 30_000) -> bool:
        return self.process.waitForFinished(ms)

    def _read(self) -> None:
        while self.process.canReadLine():
            line = bytes(self.process.readLine()).decode("utf-8", "replace").split()
            if len(line) == 3 and line[0] == "progress":
                self.progress.emit(int(line[1]), int(line[2]))

    def _finished(self, code: int, _status: object) -> None:
        if self._copy is not None:
            self._copy.unlink(missing_ok=True)
        if self._cancelled:
            self.failed.emit("cancelled")
        elif code == 0:
            self.finished_ok.emit(self.output)
        else:
            err = bytes(self.process.readAllStandardError()).decode("utf-8", "replace")
            lines = [x for x in err.strip().splitlines() if "error" in x] or err.splitlines()
            self.failed.emit(
                lines[-1] if lines else f"the {self.command} command ended with {code}"
            )
