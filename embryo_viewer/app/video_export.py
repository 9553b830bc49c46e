"""File → Export video…: the ``embryo-viewer video`` command run as a child process.

Rendering and encoding a few hundred frames takes a while; a child process keeps the
window live (its rendering never touches the window's OpenGL context), reports each
frame on its stdout (``progress k n``) and can be cancelled by ending it.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

from PySide6.QtCore import QObject, QProcess, QTimer, Signal

__all__ = ["VideoExport"]


class VideoExport(QObject):
    """One export.

    Signals:
        progress(int, int): frames done, frames in all.
        finished_ok(str): the file written.
        failed(str): the command's one-line message (or why it stopped).
    """

    progress = Signal(int, int)
    finished_ok = Signal(str)
    failed = Signal(str)

    def __init__(self, source: str, output: str, options: Sequence[str] = ()) -> None:
        super().__init__()
        self.output = output
        self.process = QProcess(self)
        self.process.setProgram(sys.executable)
        self.process.setArguments(
            ["-m", "embryo_viewer.cli", "video", source, "-o", output, "--progress-lines", *options]
        )
        self.process.readyReadStandardOutput.connect(self._read)
        self.process.finished.connect(self._finished)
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
        if self._cancelled:
            self.failed.emit("cancelled")
        elif code == 0:
            self.finished_ok.emit(self.output)
        else:
            err = bytes(self.process.readAllStandardError()).decode("utf-8", "replace")
            lines = [x for x in err.strip().splitlines() if "error" in x] or err.splitlines()
            self.failed.emit(lines[-1] if lines else f"the video command ended with {code}")
