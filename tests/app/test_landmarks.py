"""Landmark editing: placing by clicks, rename, delete, undo and redo, stale fit."""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.geometry.closest import closest_points
from tests.app.gui import facing_vertex, screen_position
from tests.resources import DEMO


def test_place_rename_delete_undo_redo(window) -> None:  # type: ignore[no-untyped-def]
    state = window.state
    n = len(state.project.landmarks)
    a, b = state.project.source.V[10], state.project.target.V[10]
    state.place("target", b)  # no source point waiting: ignored
    assert len(state.project.landmarks) == n
    state.place("source", a)
    assert state.pending_source is not None
    state.place("target", b)
    assert len(state.project.landmarks) == n + 1 and state.stale
    new = state.project.landmarks[-1]
    np.testing.assert_allclose(new.source, a)
    assert window.landmark_dock.table.rowCount() == n + 1
    state.rename_landmark(n, "elbow_tip")
    assert state.project.landmarks[n].name == "elbow_tip"
    state.rename_landmark(n, state.project.landmarks[0].name)  # duplicate name: refused
    assert state.project.landmarks[n].name == "elbow_tip"
    state.remove_landmark(0)
    assert len(state.project.landmarks) == n
    stack = state.undo_stack
    stack.undo()  # the delete
    assert len(state.project.landmarks) == n + 1
    stack.undo()  # the rename
    assert state.project.landmarks[n].name != "elbow_tip"
    stack.undo()  # the placement
    assert len(state.project.landmarks) == n
    stack.redo()
    stack.redo()
    assert state.project.landmarks[n].name == "elbow_tip"


def test_click_on_the_panes_places_a_landmark_on_the_surfaces(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    state = window.state
    n = len(state.project.landmarks)
    window.landmark_dock.place_button.setChecked(True)
    aimed = {}
    for side, mesh in (("source", state.project.source), ("target", state.project.target)):
        pane = window.panes[side]
        aimed[side] = facing_vertex(pane, mesh)
        x, y = screen_position(pane, aimed[side])
        pane.plotter.iren._mouse_left_button_click(x, y)
        qtbot.wait(50)
    assert len(state.project.landmarks) == n + 1
    lm = state.project.landmarks[-1]
    for side, mesh, point in (
        ("source", state.project.source, lm.source),
        ("target", state.project.target, lm.target),
    ):
        _, _, d = closest_points(mesh.V, mesh.F, point[None])
        assert d[0] < 1e-6 * mesh.bbox_diagonal  # on the surface that was clicked
        # where the click aimed (one pixel is about 1/300 of the view)
        assert np.linalg.norm(point - aimed[side]) < 0.02 * mesh.bbox_diagonal
    window.landmark_dock.place_button.setChecked(False)


def test_refit_after_edit_clears_stale(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    state = window.state
    state.remove_landmark(len(state.project.landmarks) - 1)
    assert state.stale
    window.start_fit()
    qtbot.waitUntil(lambda: not state.stale, timeout=60_000)
    assert len(state.project.landmarks) == 17


def test_unpaired_landmark_is_flagged_and_paired_by_a_click(qtbot, tmp_path) -> None:  # type: ignore[no-untyped-def]
    import json
    import shutil

    from embryo_viewer.app.qt.main_window import MainWindow

    for f in DEMO.parent.iterdir():
        shutil.copy(f, tmp_path / f.name)
    path = tmp_path / DEMO.name
    data = json.loads(path.read_text())
    lost = data["landmarks"][3].pop("target")
    path.write_text(json.dumps(data))
    w = MainWindow(path)
    qtbot.addWidget(w)
    w.show()
    qtbot.waitUntil(lambda: bool(w.state.morphs), timeout=60_000)
    dock = w.landmark_dock
    assert dock.table.item(3, 5).text() == "unpaired: no target"
    assert "1 unpaired" in dock.summary.text()
    assert 3 not in w.panes["target"].landmarks_shown()
    assert 3 in w.panes["source"].landmarks_shown()
    assert dock.table.item(3, 4).text() == ""  # no residual without a pair
    assert dock.table.item(2, 4).text() != ""
    assert len(w.state.project.landmark_arrays()[0]) == 17
    dock.table.selectRow(3)
    assert w.state.selected == [3]
    w.tool_actions["place"].trigger()
    w.state.place("target", np.array(lost))
    lm = w.state.project.landmarks[3]
    assert lm.paired and np.linalg.norm(lm.target - np.array(lost)) < 1e-6
    assert dock.table.item(3, 5).text() == ""
    assert 3 in w.panes["target"].landmarks_shown()
    w.state.undo_stack.undo()
    assert w.state.project.landmarks[3].target is None
    w.close()
