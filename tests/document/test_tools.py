"""The mouse tools' strokes on the document, without a window (``app/tools.Strokes``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.document.tools import TOOL_HINTS, Strokes
from embryo_viewer.io.project import load_project
from tests.resources import copy_pair


@pytest.fixture()
def strokes(tmp_path: Path) -> Strokes:
    state = AppState()
    state.set_project(load_project(copy_pair(tmp_path / "pair")))
    return Strokes(state)


def _on(mesh, face: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    return mesh.V[mesh.F[face]].mean(axis=0)


def test_placing_a_pair_clicks_the_source_then_the_target(strokes: Strokes) -> None:
    state = strokes.state
    n = len(state.project.landmarks)
    state.set_tool("place")
    src, dst = state.mesh("source"), state.mesh("target")
    assert not strokes.handle("source", "press", _on(src, 5), 5)
    strokes.handle("source", "release", _on(src, 5), 5)  # a release places nothing
    assert len(state.project.landmarks) == n
    strokes.handle("target", "press", _on(dst, 7), 7)
    assert len(state.project.landmarks) == n + 1 and state.undo_stack.index() == 1


def test_a_landmark_is_dragged_and_moved_once_on_release(strokes: Strokes) -> None:
    state = strokes.state
    state.set_tool("move")
    k = next(i for i, lm in enumerate(state.project.landmarks) if lm.source is not None)
    start = np.array(state.project.landmarks[k].source)
    src = state.mesh("source")
    face = int(np.argmin(np.linalg.norm(src.V[src.F].mean(axis=1) - start, axis=1)))
    assert strokes.handle("source", "press", start, face)  # the landmarks are redrawn
    assert strokes.drag is not None and strokes.drag[0] == k
    to = start + 0.01 * (src.V.max(axis=0) - src.V.min(axis=0))
    strokes.handle("source", "move", to, face)
    assert strokes.drag is not None and np.array_equal(strokes.drag[2], to)
    assert state.undo_stack.index() == 0  # nothing moved in the document yet
    strokes.handle("source", "release", to, face)
    assert strokes.drag is None and state.undo_stack.index() == 1
    assert not np.array_equal(state.project.landmarks[k].source, start)


def test_a_brush_stroke_paints_and_an_edge_click_observes_an_edge(strokes: Strokes) -> None:
    state = strokes.state
    spec = state.ensure_partitions()
    src = state.mesh("source")
    face = int(np.flatnonzero(spec.source != 0)[0])
    state.current_partition = 0
    state.set_tool("paint")
    for kind in ("press", "move", "release"):
        assert not strokes.handle("source", kind, _on(src, face), face)
    assert spec.source[face] == 0 and state.undo_stack.index() == 1
    state.set_tool("edges")
    before = len(state.observed_edges)
    strokes.handle("target", "press", _on(state.mesh("target"), 3), 3)  # the source only
    assert len(state.observed_edges) == before
    strokes.handle("source", "press", _on(src, 3), 3)
    assert len(state.observed_edges) == before + 1


def test_every_tool_has_a_hint() -> None:
    from embryo_viewer.app.document.state import TOOLS

    assert set(TOOL_HINTS) == set(TOOLS)
