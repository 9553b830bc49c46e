"""The mouse tools on the real panes: partition brush, eraser and fill, observed edges by
click, landmark dragging; each edit one undo step."""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.geometry.closest import closest_points
from tests.app.gui import facing_vertex, screen_position


def _stroke(pane, points: list[tuple[int, int]], qtbot) -> None:  # type: ignore[no-untyped-def]
    iren = pane.plotter.iren
    iren._mouse_left_button_press(*points[0])
    for p in points[1:]:
        iren._mouse_move(*p)
    iren._mouse_left_button_release(*points[-1])
    qtbot.wait(20)


def test_brush_stroke_paints_faces_and_is_one_undo_step(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    state = window.state
    src = state.project.source
    pane = window.panes["source"]
    window.tool_actions["paint"].trigger()
    assert state.tool == "paint" and window.partition_dock.show_box.isChecked()
    pid = state.add_partition("elbow patch")
    assert pid == 1 and state.current_partition == 1
    aim = facing_vertex(pane, src)
    x, y = screen_position(pane, aim)
    steps_before = state.undo_stack.index()
    _stroke(pane, [(x + dx, y) for dx in range(0, 31, 3)], qtbot)
    labels = state.project.partitions.source
    painted = np.flatnonzero(labels == 1)
    assert len(painted) > 20
    # the painted faces lie around the stroke: within brush radius + stroke length of the aim
    radius = state.brush_radius * src.bbox_diagonal
    d = np.linalg.norm(src.face_centroids[painted] - aim, axis=1)
    assert np.percentile(d, 50) < 3 * radius + 0.1 * src.bbox_diagonal
    assert state.undo_stack.index() == steps_before + 1  # the whole stroke is one step
    assert state.stale
    # the pane shows the partition colours of the labels
    from embryo_viewer.app.qt.partition_dock import partition_colours

    np.testing.assert_array_equal(pane.face_colours(), partition_colours(labels))
    # the live check: partition 1 is a disk on the source but has no faces on the target
    checks = window.partition_dock.check_texts()
    assert "missing on the target" in checks[1]
    assert "2 boundary loops" in checks[0]
    state.undo_stack.undo()
    assert not np.any(state.project.partitions.source == 1)
    state.undo_stack.redo()
    np.testing.assert_array_equal(np.flatnonzero(state.project.partitions.source == 1), painted)


def test_eraser_and_fill(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    state = window.state
    pane = window.panes["target"]
    tgt = state.project.target
    x, y = screen_position(pane, facing_vertex(pane, tgt))
    window.partition_dock.tool_buttons["erase"].setChecked(True)
    assert state.tool == "erase"
    _stroke(pane, [(x, y), (x, y + 10)], qtbot)
    labels = state.project.partitions.target
    erased = np.flatnonzero(labels < 0)
    assert len(erased) > 5
    assert "Unassigned faces: 0 on the source" in window.partition_dock.unassigned.text()
    pid = state.add_partition()
    window.partition_dock.tool_buttons["fill"].setChecked(True)
    _stroke(pane, [(x, y)], qtbot)  # a click in the erased hole fills exactly the hole
    np.testing.assert_array_equal(np.flatnonzero(labels == pid), erased)
    assert not np.any(labels < 0)


def test_remove_and_rename_partition_undo(window) -> None:  # type: ignore[no-untyped-def]
    state = window.state
    spec = state.ensure_partitions()
    spec.source[:10] = 0
    pid = state.add_partition("hand")
    spec.source[:10] = pid
    spec.target[:10] = pid
    state.rename_partition(pid, "left hand")
    assert state.project.partitions.name(pid) == "left hand"
    state.remove_partition(pid)
    assert np.all(spec.source[:10] == -1) and pid not in spec.names
    state.undo_stack.undo()
    assert np.all(spec.source[:10] == pid) and spec.names[pid] == "left hand"
    state.undo_stack.undo()
    assert spec.names[pid] == "hand"


def test_click_toggles_an_observed_edge_in_fig4_and_all_panes(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    state = window.state
    src = state.project.source
    pane = window.panes["source"]
    before = len(state.observed_edges)
    window.tool_actions["edges"].trigger()
    aim = facing_vertex(pane, src)
    x, y = screen_position(pane, aim)
    _stroke(pane, [(x, y)], qtbot)
    assert len(state.observed_edges) == before + 1
    i, j = state.observed_edges[-1]
    assert any(set(e) == {i, j} for e in src.edges.tolist())  # a mesh edge
    assert np.linalg.norm(src.V[i] - aim) < 0.03 * src.bbox_diagonal  # near the click
    assert len(window.fig4.pairs) == before + 1
    for name in ("source", "intermediate", "target"):
        assert len(window.panes[name].edges_shown()) == before + 1
    np.testing.assert_array_equal(state.project.observed_edges, state.observed_edges)
    _stroke(pane, [(x, y)], qtbot)  # the same click removes it
    assert len(state.observed_edges) == before
    state.undo_stack.undo()
    assert len(state.observed_edges) == before + 1


def test_drag_moves_a_landmark_along_the_surface(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    state = window.state
    src = state.project.source
    pane = window.panes["source"]
    window.tool_actions["move"].trigger()
    k = 0
    old = np.array(state.project.landmarks[k].source)
    target_old = np.array(state.project.landmarks[k].target)
    x0, y0 = screen_position(pane, old)
    aim = facing_vertex(pane, src)
    x1, y1 = screen_position(pane, aim)
    path = [(round(x0 + (x1 - x0) * s), round(y0 + (y1 - y0) * s)) for s in np.linspace(0, 1, 8)]
    _stroke(pane, path, qtbot)
    new = state.project.landmarks[k].source
    _, _, d = closest_points(src.V, src.F, new[None])
    assert d[0] < 1e-6 * src.bbox_diagonal  # on the surface
    assert np.linalg.norm(new - aim) < 0.02 * src.bbox_diagonal  # where the drag ended
    np.testing.assert_array_equal(state.project.landmarks[k].target, target_old)
    assert state.stale
    state.undo_stack.undo()
    np.testing.assert_allclose(state.project.landmarks[k].source, old)


def test_a_background_drag_still_turns_the_linked_cameras(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.tool_actions["paint"].trigger()
    src, dst = window.panes["source"], window.panes["target"]
    before = np.array(dst.plotter.camera.position)
    assert src.pick(3, 3) is None  # a corner of the pane shows the background
    _stroke(src, [(3, 3 + 4 * k) for k in range(10)], qtbot)
    assert window.state.project.partitions is None  # nothing painted
    assert np.linalg.norm(np.array(dst.plotter.camera.position) - before) > 1e-3


def test_the_mend_pleats_switch_is_undoable_and_reaches_the_fit(window) -> None:  # type: ignore[no-untyped-def]
    from embryo_viewer.app.qt.worker import FitWorker

    state, action = window.state, window.mend_folds_action
    assert not action.isChecked() and not state.project.mend_folds
    action.trigger()  # Fit > Mend pleats too
    assert state.project.mend_folds and state.stale
    assert FitWorker(state.project).project.mend_folds  # the fit's snapshot asks for it
    state.undo_stack.undo()
    assert not state.project.mend_folds and not action.isChecked()
    state.undo_stack.redo()
    assert state.project.mend_folds and action.isChecked()
