"""Save, reopen, autosave and recovery, the unsaved-changes prompt."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtWidgets import QMessageBox

from embryo_viewer.io.project import load_project
from tests.app.gui import open_window

DEMO = Path(__file__).resolve().parents[2] / "resources" / "demo" / "limb"


@pytest.fixture
def project(tmp_path: Path) -> Path:
    for f in DEMO.iterdir():
        shutil.copy(f, tmp_path / f.name)
    return tmp_path / "limb.evp.json"


def _add_pair(w) -> None:  # type: ignore[no-untyped-def]
    p = w.state.project
    w.state.place("source", p.source.V[33])
    w.state.place("target", p.target.V[33])


def test_save_and_reopen(qtbot, project: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    w = open_window(qtbot, project)
    _add_pair(w)
    assert w.autosaves.path.exists()  # edits are autosaved
    assert w.save()
    assert not w.autosaves.path.exists()
    w.close()
    again = load_project(project)
    assert len(again.landmarks) == 19
    np.testing.assert_allclose(again.landmarks[-1].source, again.source.V[33], atol=1e-12)


def test_undoing_every_edit_leaves_nothing_to_recover(qtbot, project: Path) -> None:  # type: ignore[no-untyped-def]
    w = open_window(qtbot, project)
    _add_pair(w)
    assert w.autosaves.path.exists()
    w.state.undo_stack.undo()
    assert not w.autosaves.path.exists()
    w.close()


def test_saving_in_the_middle_of_a_brush_stroke(qtbot, project: Path) -> None:  # type: ignore[no-untyped-def]
    w = open_window(qtbot, project)
    s = w.state
    pid = s.add_partition("stroke")
    s.set_tool("paint")
    mesh = s.project.source
    s.current_partition = pid
    s.stroke("press", "source", mesh.V[mesh.F[10]].mean(axis=0), 10)
    assert w.save()  # the stroke so far becomes an undo step and is saved
    s.stroke("move", "source", mesh.V[mesh.F[40]].mean(axis=0), 40)
    s.stroke("release", "source", mesh.V[mesh.F[40]].mean(axis=0), 40)
    back = load_project(project)
    assert back.partitions is not None and back.partitions.source[10] == pid
    assert w.state.undo_stack.is_clean()
    w.close()


def test_close_can_be_cancelled(qtbot, project: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    w = open_window(qtbot, project)
    _add_pair(w)
    monkeypatch.setattr(QMessageBox, "question", lambda *a, **k: QMessageBox.StandardButton.Cancel)
    w.close()
    assert w.isVisible()
    monkeypatch.setattr(QMessageBox, "question", lambda *a, **k: QMessageBox.StandardButton.Discard)
    w.close()


def test_new_from_two_meshes_place_fit_save_and_recent(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    from embryo_viewer.app.document.recent import read_recent
    from embryo_viewer.app.qt.main_window import MainWindow
    from embryo_viewer.io.project import load_project as load

    demo = load(DEMO / "limb.evp.json")
    w = MainWindow()
    qtbot.addWidget(w)
    w.show()
    assert w.new_project(demo.source_path, demo.target_path)
    assert w.state.project.path is None and not w.state.project.landmarks
    np.testing.assert_allclose(w.panes["source"].points(), demo.source.V)
    np.testing.assert_allclose(w.panes["target"].points(), demo.target.V)
    w.start_fit()  # too few landmarks: a message, no fit
    assert w.worker is None and "at least 4 landmark pairs" in w.statusBar().currentMessage()
    for lm in demo.landmarks[:6]:
        w.state.place("source", lm.source)
        w.state.place("target", lm.target)
    assert len(w.state.project.landmarks) == 6
    w.start_fit()
    qtbot.waitUntil(lambda: bool(w.state.morphs) and not w.state.stale, timeout=60_000)
    out = tmp_path / "mine.evp.json"
    assert w.save_as(out)
    assert read_recent()[0] == out.resolve()
    assert w.windowTitle().endswith("mine.evp.json")
    saved = load(out)
    assert len(saved.landmarks) == 6
    np.testing.assert_allclose(saved.source.V, demo.source.V)
    w.close()


def test_recent_list_keeps_newest_first_once(tmp_path: Path) -> None:
    from embryo_viewer.app.document.recent import MAX_RECENT, add_recent, read_recent

    files = []
    for k in range(MAX_RECENT + 2):
        f = tmp_path / f"p{k}.evp.json"
        f.write_text("{}")
        files.append(f)
        add_recent(f)
    add_recent(files[3])
    items = read_recent()
    assert items[0] == files[3].resolve() and len(items) == MAX_RECENT
    assert len(set(items)) == len(items)
    files[-1].unlink()  # a file that went away drops out of the list
    assert files[-1].resolve() not in read_recent()
