"""One user edit of each kind, made through the app's state as the tools make it, and a
snapshot of everything a project file holds, to check that an edit survives.

Also a script: ``python edit_kinds.py PROJECT KIND`` opens the real window on PROJECT,
makes the edit KIND, autosaves, prints ``READY`` and waits to be killed (the crash
test).
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import Any

import numpy as np


def _painted_face(state: Any, side: str, pid: int) -> int:
    """A face of ``side`` that is not in partition ``pid`` (the first one)."""
    labels = getattr(state.ensure_partitions(), side)
    return int(np.flatnonzero(labels != pid)[0])


def _paint(state: Any, side: str, pid: int, tool: str = "paint") -> None:
    mesh = state.mesh(side)
    face = _painted_face(state, side, pid)
    point = mesh.V[mesh.F[face]].mean(axis=0)
    state.current_partition = pid
    state.set_tool(tool)
    state.stroke("press", side, point, face)
    state.stroke("release", side, point, face)


def add_landmark(state: Any) -> None:
    p = state.project
    state.set_tool("place")
    state.place("source", p.source.V[33])
    state.place("target", p.target.V[33])


def rename_landmark(state: Any) -> None:
    state.rename_landmark(0, "renamed landmark")


def remove_landmark(state: Any) -> None:
    state.remove_landmark(1)


def paint_partition(state: Any) -> None:
    """A brush stroke on the target; the eraser where there is one partition only."""
    spec = state.ensure_partitions()
    pid = max(spec.names) if spec.names else 0
    if (spec.target == pid).all():
        _paint(state, "target", -1, tool="erase")
    else:
        _paint(state, "target", pid)


def rename_partition(state: Any) -> None:
    state.ensure_partitions()
    state.rename_partition(0, "renamed partition")


def add_partition(state: Any) -> None:
    """A new partition, painted on the source only (work in progress)."""
    pid = state.add_partition("new partition")
    _paint(state, "source", pid)


def remove_partition(state: Any) -> None:
    spec = state.ensure_partitions()
    state.remove_partition(max(spec.names))


def observe_edge(state: Any) -> None:
    i, j = (int(v) for v in state.project.source.edges[5])
    state.toggle_observed_edge(i, j)


def mend_pleats(state: Any) -> None:
    state.set_mend_folds(not state.project.mend_folds)


EDITS: dict[str, Callable[[Any], None]] = {
    "add landmark": add_landmark,
    "rename landmark": rename_landmark,
    "remove landmark": remove_landmark,
    "paint partition": paint_partition,
    "rename partition": rename_partition,
    "add partition": add_partition,
    "remove partition": remove_partition,
    "observe edge": observe_edge,
    "mend pleats": mend_pleats,
}


def snapshot(project: Any) -> dict[str, Any]:
    """What a project file holds, as comparable values."""
    spec = project.partitions
    return {
        "landmarks": [
            (
                lm.name,
                None if lm.source is None else np.round(np.asarray(lm.source), 9).tolist(),
                None if lm.target is None else np.round(np.asarray(lm.target), 9).tolist(),
            )
            for lm in project.landmarks
        ],
        "partitions": None
        if spec is None
        else (spec.source.tolist(), spec.target.tolist(), sorted(spec.names.items())),
        "observed_edges": np.asarray(project.observed_edges).tolist(),
        "mend_folds": project.mend_folds,
        "correction": project.correction,
    }


def _crash_app(project: str, kind: str) -> None:  # pragma: no cover - run as a script
    from PySide6.QtWidgets import QApplication

    from embryo_viewer.app.qt.main_window import MainWindow

    app = QApplication.instance() or QApplication([])
    w = MainWindow(project)
    w.show()
    deadline = time.monotonic() + 120
    while w.state.project is None and time.monotonic() < deadline:
        app.processEvents()
        time.sleep(0.02)
    EDITS[kind](w.state)
    w.autosave()
    print("READY", flush=True)
    while True:  # until killed
        app.processEvents()
        time.sleep(0.05)


if __name__ == "__main__":  # pragma: no cover
    _crash_app(sys.argv[1], sys.argv[2])
