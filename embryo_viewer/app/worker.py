"""Building the morphs off the GUI thread, with progress and cancel."""

from __future__ import annotations

import traceback
from typing import Any

from PySide6.QtCore import QThread, Signal

from embryo_viewer.core.fit import FitCancelled
from embryo_viewer.core.partitioned import PartitionSpec
from embryo_viewer.errors import InputError
from embryo_viewer.io.chain import Chain
from embryo_viewer.io.project import Project

__all__ = ["ChainWorker", "FitWorker", "ProjectLoader"]


def _failure(exc: Exception) -> str:
    """The one-line message of a failed fit; a bug also prints its traceback (stderr)."""
    if isinstance(exc, InputError):
        return str(exc)
    traceback.print_exc()
    return f"internal error: {type(exc).__name__}: {exc}"


class FitWorker(QThread):
    """Fits W' (all orders, every partition) and builds both morphs.

    Signals:
        progress(int, int, str): done, total, what.
        finished_ok(dict): the morphs {"linear": ..., "proposed": ...}.
        failed(str): a one-line message for the user.
        cancelled(): the user cancelled.
    """

    progress = Signal(int, int, str)
    finished_ok = Signal(dict)
    failed = Signal(str)
    cancelled = Signal()

    def __init__(self, project: Project) -> None:
        super().__init__()
        self.project = project
        self._stop = False
        # a snapshot: the user may go on editing while the fit runs
        self.landmarks = project.landmark_arrays()
        self.names = list(project.paired_names)
        spec = project.partitions
        self.partitions = (
            None
            if spec is None
            else PartitionSpec(spec.source.copy(), spec.target.copy(), dict(spec.names))
        )
        self.mend_folds = project.mend_folds
        self.correction = project.correction

    def cancel(self) -> None:
        self._stop = True

    def _progress(self, done: int, total: int, what: str) -> None:
        if self._stop:
            raise FitCancelled()
        self.progress.emit(done, total, what)

    def run(self) -> None:
        from embryo_viewer.core.morph import build_morphs

        p = self.project
        src, dst = self.landmarks
        try:
            morphs: dict[str, Any] = build_morphs(
                p.source,
                p.target,
                src,
                dst,
                self.names,
                progress=self._progress,
                partitions=self.partitions,
                mend_folds=self.mend_folds,
                correction=self.correction,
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
        self.finished_ok.emit(morphs)


class ChainWorker(QThread):
    """Loads and fits every pair of a chain in turn, off the GUI thread.

    Signals:
        progress(int, int, str): pairs done, total, what.
        pair_ready(int, object, dict): pair index, its Project and its morphs.
        failed(str): a one-line message (the pairs before it stay usable).
    """

    progress = Signal(int, int, str)
    pair_ready = Signal(int, object, dict)
    failed = Signal(str)

    def __init__(self, chain: Chain) -> None:
        super().__init__()
        self.chain = chain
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
        for k, path in enumerate(c.projects):
            if self._stop:
                return
            what = f"stages {c.stages[k].stage} → {c.stages[k + 1].stage}"
            self.progress.emit(k, total, what)
            try:
                p = load_project(path)
                morphs = p.build_morphs(progress=self._check_stop)
            except FitCancelled:
                return
            except Exception as exc:
                self.failed.emit(f"{what}: {_failure(exc)}")
                return
            self.pair_ready.emit(k, p, morphs)
        self.progress.emit(total, total, "all pairs")


class ProjectLoader(QThread):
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
