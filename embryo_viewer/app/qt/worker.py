"""Building the morphs off the GUI thread, with progress and cancel.

Every worker is a :class:`Worker`: Python's cyclic garbage is collected on the GUI
thread only. A closed window's panes can be cyclic garbage, and VTK objects destroyed
from a worker thread wait for a lock the GUI thread holds while it waits for that
worker: a deadlock. So the garbage is collected before a worker starts, the cyclic
collector is off while any worker runs (counted), and on again, with a collection on
the GUI thread, once the last one has finished.
"""

from __future__ import annotations

import gc
import threading
import traceback
from typing import Any

from PySide6.QtCore import QThread, QTimer, Signal

from embryo_viewer.builds import cached_morphs
from embryo_viewer.core.warp.fit import FitCancelled
from embryo_viewer.errors import InputError
from embryo_viewer.io.chain import Chain
from embryo_viewer.io.project import Project

__all__ = [
    "ChainWorker",
    "EdgeJudge",
    "FitWorker",
    "ProjectLoader",
    "Worker",
]



def _failure(exc: Exception) -> str:
    """The one-line message of a failed fit; a bug also prints its traceback (stderr)."""
    if isinstance(exc, InputError):
        return str(exc)
    traceback.print_exc()
    return f"internal error: {type(exc).__name__}: {exc}"


_running = 0  # workers started and not yet finished
_running_lock = threading.Lock()
#: the workers started whose end the GUI thread has not seen yet: kept alive until then,
#: so that a worker dropped by its owner as it ends still counts itself out
_alive: set[Worker] = set()


def _collect_later() -> None:
    """The cyclic collector on again once no worker runs, and the garbage collected on
    the GUI thread (this runs there: a queued call of the GUI thread's event loop)."""
    with _running_lock:
        if _running:
            return
        gc.enable()
    gc.collect()


class Worker(QThread):
    """A QThread whose work never collects Python's cyclic garbage (see the module)."""

    def __init__(self) -> None:
        super().__init__()
        self.finished.connect(self._done)
        self._counted = False

    def start(self) -> None:  # type: ignore[override]
        global _running
        gc.collect()  # on the GUI thread, which calls this
        with _running_lock:
            _running += 1
            self._counted = True
            _alive.add(self)
            gc.disable()
        super().start()

    def _done(self) -> None:
        global _running
        with _running_lock:
            if not self._counted:
                return
            self._counted = False
            _running -= 1
            _alive.discard(self)
        QTimer.singleShot(0, _collect_later)


class FitWorker(Worker):
    """Builds the morphs (every method) of a snapshot of the project, or reads them
    from its cache (:mod:`~embryo_viewer.io.morph_cache`) when nothing changed.

    Signals:
        progress(int, int, str): done, total, what.
        finished_ok(object): the :class:`~embryo_viewer.builds.Built` (the morphs by
            method, where they came from, the note on a saved build not used or not
            saved, the stand-in of a large source).
        failed(str): a one-line message for the user.
        cancelled(): the user cancelled.

    Attributes:
        cached: after ``finished_ok``, whether the morphs came from a cache.
    """

    progress = Signal(int, int, str)
    finished_ok = Signal(object)
    failed = Signal(str)
    cancelled = Signal()

    def __init__(self, project: Project, use_cache: bool = True, saved: bool = True) -> None:
        super().__init__()
        # a snapshot: the user may go on editing while the fit runs
        self.project = project.snapshot()
        self.use_cache = use_cache
        self.saved = saved  # as its file says: its build may be saved beside it
        self.cached = False
        self._stop = False

    def cancel(self) -> None:
        self._stop = True

    def _progress(self, done: int, total: int, what: str) -> None:
        if self._stop:
            raise FitCancelled()
        self.progress.emit(done, total, what)

    def run(self) -> None:
        try:
            built = cached_morphs(
                self.project,
                progress=self._progress,
                use_cache=self.use_cache,
                saved=self.saved,
                stand_in=True,
            )
        except FitCancelled:
            self.cancelled.emit()
            return
        except Exception as exc:
            self.failed.emit(_failure(exc))
            return
        if self._stop:
            self.cancelled.emit()
            return
        self.cached = built.cached
        self.finished_ok.emit(built)


class ChainWorker(Worker):
    """Loads and fits every pair of a chain in turn, off the GUI thread.

    Signals:
        progress(int, int, str): pairs done, total, what.
        pair_ready(int, object, dict): pair index, its Project and its morphs.
        note(str): a line for the status bar (a pair's cache not used or not saved).
        failed(str): a one-line message (the pairs before it stay usable).

    Attributes:
        cached: the pairs whose morphs came from their caches.
    """

    progress = Signal(int, int, str)
    pair_ready = Signal(int, object, dict)
    note = Signal(str)
    failed = Signal(str)

    def __init__(self, chain: Chain) -> None:
        super().__init__()
        self.chain = chain
        self.cached: set[int] = set()
        self._stop = False

    def cancel(self) -> None:
        self._stop = True

    def _check_stop(self, _done: int, _total: int, _what: str) -> None:
        if self._stop:  # cancel inside a pair's fit, not only between pairs
            raise FitCancelled()

    def run(self) -> None:
        from embryo_viewer.io.project import load_project

        c = self.chain
        total = len(c.projects)
        meshes: dict = {}  # a stage's mesh, read once for both its pairs
        for k, path in enumerate(c.projects):
            if self._stop:
                return
            what = f"stages {c.stages[k].stage} → {c.stages[k + 1].stage}"
            self.progress.emit(k, total, what)
            try:
                p = load_project(path, meshes)
                built = cached_morphs(p, progress=self._check_stop)
            except FitCancelled:
                return
            except Exception as exc:
                self.failed.emit(f"{what}: {_failure(exc)}")
                return
            if built.cached:
                self.cached.add(k)
            if built.note:
                self.note.emit(f"{what}: {built.note}")
            self.pair_ready.emit(k, p, built.morphs)
        self.progress.emit(total, total, "all pairs")


class ProjectLoader(Worker):
    """Reads a project file (its meshes, landmarks and partitions) off the GUI thread.

    Signals:
        loaded(object): the :class:`~embryo_viewer.io.project.Project`.
        failed(str): a one-line message for the user.
    """

    loaded = Signal(object)
    failed = Signal(str)

    def __init__(self, path: str) -> None:
        super().__init__()
        self.path = path

    def run(self) -> None:
        from embryo_viewer.io.project import load_project

        try:
            project = load_project(self.path)
        except Exception as exc:
            self.failed.emit(_failure(exc))
            return
        self.loaded.emit(project)


class EdgeJudge(Worker):
    """The criterion over every edge of a morph's W(t), off the GUI thread (the
    non-monotone colouring): on a copy of the morph with its own buffers.

    Signals:
        judged(object, str, object): the morph judged, its method and the
            :class:`~embryo_viewer.app.document.state.Judged` (None when the judging failed).
    """

    judged = Signal(object, str, object)

    def __init__(self, morph: Any, method: str, source: Any) -> None:
        super().__init__()
        self.morph, self.method, self.source = morph, method, source

    def run(self) -> None:
        from embryo_viewer.app.document.measures import judge_edges

        try:
            # the copy is made here: its evaluators (an ARAP factorisation) cost time
            result = judge_edges(self.morph.independent(), self.source)
        except Exception:  # a bug: said in the status bar, the colouring stays as it was
            traceback.print_exc()
            result = None
        self.judged.emit(self.morph, self.method, result)
