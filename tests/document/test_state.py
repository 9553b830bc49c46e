"""The app's document model (AppState) without Qt: every edit through its methods, the
events it sends, undo and redo, the stale fit, and that it never loads Qt."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.app.document.state import AppState
from embryo_viewer.io.project import load_project
from tests.app.edit_kinds import EDITS, snapshot
from tests.resources import copy_pair

#: the event each kind of edit sends (besides the undo stack's)
EVENT_OF = {
    "add landmark": "landmarks_changed",
    "rename landmark": "landmarks_changed",
    "remove landmark": "landmarks_changed",
    "paint partition": "partitions_changed",
    "rename partition": "partitions_changed",
    "add partition": "partitions_changed",
    "remove partition": "partitions_changed",
    "observe edge": "observed_edges_changed",
    "mend pleats": "mend_folds_changed",
}
EVENTS = sorted(set(EVENT_OF.values()) | {"stale_changed", "partitions_painted"})


@pytest.fixture(scope="module")
def pair(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return copy_pair(tmp_path_factory.mktemp("pair") / "pair")


def _opened(path: Path) -> tuple[AppState, dict[str, list[tuple]]]:
    state = AppState()
    state.set_project(load_project(path))
    seen: dict[str, list[tuple]] = {name: [] for name in EVENTS}
    for name in EVENTS:
        getattr(state, name).connect(lambda *a, _n=name: seen[_n].append(a))
    return state, seen


def test_the_document_model_loads_no_qt() -> None:
    code = (
        "import sys\n"
        "import embryo_viewer.app.document.state, embryo_viewer.app.document.edits\n"
        "import embryo_viewer.app.document.events\n"
        "import embryo_viewer.app.document.measures, embryo_viewer.framing\n"
        "import embryo_viewer.app.document.view_state, embryo_viewer.app.document.tools\n"
        "import embryo_viewer.app.document.chain_time\n"
        "print(','.join(m for m in sys.modules if m.split('.')[0] in "
        "('PySide6', 'shiboken6', 'pyvista', 'pyvistaqt', 'vtk', 'matplotlib')))\n"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert res.stdout.strip() == ""


@pytest.mark.parametrize("kind", list(EDITS))
def test_every_edit_is_one_undo_step_with_its_event(pair: Path, kind: str) -> None:
    state, seen = _opened(pair)
    before = snapshot(state.project)
    EDITS[kind](state)
    after = snapshot(state.project)
    assert after != before
    # "add partition" is two steps (the name, then the stroke); the others one
    steps = 2 if kind == "add partition" else 1
    assert state.undo_stack.index() == steps and not state.undo_stack.is_clean()
    assert seen[EVENT_OF[kind]], f"{kind} sent no {EVENT_OF[kind]}"
    if kind == "observe edge":  # the Fig. 4 edges do not change the morph
        assert not state.stale
    else:
        assert state.stale and seen["stale_changed"][-1] == (True,)
    for _ in range(steps):
        state.undo_stack.undo()
    assert snapshot(state.project) == before and state.undo_stack.is_clean()
    for _ in range(steps):
        state.undo_stack.redo()
    assert snapshot(state.project) == after


def test_a_stroke_paints_live_and_becomes_one_step_on_release(pair: Path) -> None:
    state, seen = _opened(pair)
    spec = state.ensure_partitions()
    mesh = state.mesh("source")
    start = spec.source.copy()
    faces = np.flatnonzero(spec.source != 0)[:3]
    state.current_partition = 0
    state.set_tool("paint")
    for kind, face in zip(("press", "move", "move"), faces, strict=True):
        state.stroke(kind, "source", mesh.V[mesh.F[face]].mean(axis=0), int(face))
    assert (spec.source[faces] == 0).all()  # painted as the brush moves
    assert len(seen["partitions_painted"]) == 3 and seen["partitions_painted"][0] == ("source",)
    assert state.undo_stack.index() == 0  # not a step until the stroke ends
    state.end_stroke()  # a save in the middle of the stroke ends it
    assert state.undo_stack.index() == 1
    state.undo_stack.undo()
    assert np.array_equal(spec.source, start)


def test_a_target_click_without_a_source_point_waiting_adds_nothing(pair: Path) -> None:
    state, _ = _opened(pair)
    pending: list[tuple] = []
    state.pending_changed.connect(lambda: pending.append(()))
    n = len(state.project.landmarks)
    state.set_tool("place")
    state.place("target", state.project.target.V[10])
    assert len(state.project.landmarks) == n and state.undo_stack.index() == 0
    state.place("source", state.project.source.V[10])
    assert state.pending_source is not None and len(pending) == 1
    state.set_tool("navigate")  # leaving the tool drops the waiting point
    assert state.pending_source is None and len(pending) == 2


def test_opening_a_project_forgets_the_edits_of_the_last(pair: Path) -> None:
    state, _ = _opened(pair)
    EDITS["rename landmark"](state)
    state.set_project(load_project(pair))
    assert state.undo_stack.count() == 0 and state.undo_stack.is_clean()
    assert not state.project.landmarks[0].name == "renamed landmark"


def test_the_build_comes_to_the_document_whole(monkeypatch: pytest.MonkeyPatch) -> None:
    """A build reaches the document as one typed Built: its morphs, where they came from
    and, for a large source, the stand-in the slider drags (its points the morph's at
    its vertices)."""
    import embryo_viewer.builds as builds
    from tests.resources import DEMO

    monkeypatch.setattr(builds, "STAND_IN_ABOVE", 1000)
    monkeypatch.setattr(builds, "STAND_IN_FACES", 1500)
    project = load_project(DEMO)
    built = builds.cached_morphs(project, stand_in=True)
    assert built.cached and built.stand_in is not None  # the shipped build, read
    state = AppState()
    state.set_project(project)
    state.set_built(built)
    assert state.build is built and state.morphs is built.morphs
    state.set_t(0.37)
    keep = built.stand_in.mesh.keep
    np.testing.assert_allclose(
        state.proxy_positions("proposed"), built.morphs["proposed"].evaluate(0.37)[keep]
    )
    assert builds.cached_morphs(project).stand_in is None  # only when asked for
    state.set_project(project)  # another project: its build forgotten
    assert state.build is None and state.stand_in is None
