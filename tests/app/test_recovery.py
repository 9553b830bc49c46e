"""Nothing lost: every kind of edit survives save, save-as elsewhere, and a crash
(autosave, then recovery at the next start); one autosave per window, locked."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from PySide6.QtWidgets import QMessageBox

from embryo_viewer.io.project import load_project, save_project
from embryo_viewer.io.recovery import AutosaveSession, orphans
from tests.app.edit_kinds import EDITS, snapshot
from tests.app.gui import open_window
from tests.resources import copy_pair

ROOT = Path(__file__).resolve().parents[2]
DEMO = ROOT / "resources" / "demo" / "limb"


@pytest.fixture
def pair(tmp_path: Path) -> Path:
    """A bundled stage pair whose partitions are read from labels files."""
    return copy_pair(tmp_path / "pair")


@pytest.fixture
def demo(tmp_path: Path) -> Path:
    folder = tmp_path / "demo"
    shutil.copytree(DEMO, folder)
    return folder / "limb.evp.json"


def _edited(qtbot, path: Path, kind: str):  # type: ignore[no-untyped-def]
    """The project at ``path`` with the edit ``kind`` made through the app's state."""
    from embryo_viewer.app.document.state import AppState

    state = AppState()
    state.set_project(load_project(path))
    before = snapshot(state.project)
    EDITS[kind](state)
    after = snapshot(state.project)
    assert after != before, f"{kind} changed nothing"
    assert not state.undo_stack.is_clean()
    return state.project, after


@pytest.mark.parametrize("kind", list(EDITS))
def test_every_edit_survives_save_save_as_and_recovery(
    qtbot,
    pair: Path,
    tmp_path: Path,
    kind: str,  # type: ignore[no-untyped-def]
) -> None:
    project, after = _edited(qtbot, pair, kind)
    # Save As into another folder: the copy opens, with the edit
    other = tmp_path / "elsewhere" / "deeper" / "copy.evp.json"
    other.parent.mkdir(parents=True)
    project.path = pair
    save_project(project, other)
    assert snapshot(load_project(other)) == after
    # the autosave of a window that then crashed (its lock gone, its file left)
    project.path = pair
    session = AutosaveSession(tmp_path / "autosave")
    session.write(project)
    session._lock.close()  # as when the process dies
    session._lock = None
    (found,) = orphans(tmp_path / "autosave")
    recovered = found.load()
    assert recovered.path == pair.resolve()
    assert snapshot(recovered) == after
    found.discard()
    # Save in place
    save_project(project, pair)
    assert snapshot(load_project(pair)) == after


def test_a_live_windows_autosave_is_never_offered_to_another(tmp_path: Path, pair: Path) -> None:
    folder = tmp_path / "autosave"
    first, second = AutosaveSession(folder), AutosaveSession(folder)
    first.write(load_project(pair))
    assert orphans(folder) == []  # held by a live session (this process holds its lock)
    second.close()
    assert first.path.exists()
    first.close()
    assert not first.path.exists()
    assert list(folder.iterdir()) == []


def test_what_cannot_be_recovered_is_kept_aside(tmp_path: Path) -> None:
    folder = tmp_path / "autosave"
    folder.mkdir()
    broken = folder / "123-abc.evp.json"
    broken.write_text('{"format": "embryo-viewer-project", "version": 1, "source": "gone.ply"')
    (found,) = orphans(folder)
    with pytest.raises(Exception, match="123-abc.evp.json"):
        found.load()
    kept = found.set_aside()
    assert kept.parent == folder / "unrecoverable"
    assert kept.read_text().startswith('{"format"')
    assert orphans(folder) == []


def test_recovery_after_a_crash_in_the_window(qtbot, demo: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """A second window never sees the first one's live work; once the first is gone
    without closing, the next start offers it, and recovering it keeps the work in the
    new window's autosave."""


    w = open_window(qtbot, demo)
    EDITS["add landmark"](w.state)
    assert w.autosaves.path.exists()
    asked: list[str] = []

    def answer(*args, **kw):  # type: ignore[no-untyped-def]
        asked.append(args[2])
        return QMessageBox.StandardButton.Yes

    monkeypatch.setattr(QMessageBox, "question", answer)
    w2 = open_window(qtbot, demo)
    assert asked == []  # w is alive: its autosave is not offered
    assert len(w2.state.project.landmarks) == 18
    w2.close()
    left = w.autosaves.path
    w.autosaves._lock.close()  # w dies without closing
    w.autosaves._lock = None
    w3 = open_window(qtbot, demo)
    assert len(asked) == 1 and "limb.evp.json" in asked[0]
    assert len(w3.state.project.landmarks) == 19
    assert w3.state.project.path == demo.resolve()
    assert not left.exists() and w3.autosaves.path.exists()
    monkeypatch.setattr(QMessageBox, "question", lambda *a, **k: QMessageBox.StandardButton.Discard)
    w3.close()
    assert not w3.autosaves.path.exists()
    w.close()


@pytest.mark.parametrize("kind", list(EDITS))
def test_sigkill_after_an_edit_and_the_restart_offers_exactly_it(
    qtbot,
    demo: Path,
    tmp_path: Path,
    monkeypatch,
    kind: str,  # type: ignore[no-untyped-def]
) -> None:
    """A real app process, killed with SIGKILL right after the edit was autosaved."""


    env = dict(os.environ, PYTHONPATH=str(ROOT), EMBRYO_VIEWER_WORKERS="1")
    log = tmp_path / "app-stderr.txt"
    with log.open("w") as err:  # a file, not a pipe: the app's messages never block it
        proc = subprocess.Popen(
            [sys.executable, str(Path(__file__).with_name("edit_kinds.py")), str(demo), kind],
            stdout=subprocess.PIPE,
            stderr=err,
            text=True,
            env=env,
            cwd=ROOT,
        )
    try:
        line = proc.stdout.readline() if proc.stdout else ""
        assert line.strip() == "READY", log.read_text()[-2000:]
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(30)
    _, expected = _edited(qtbot, demo, kind)  # the same edit, made here
    monkeypatch.setattr(QMessageBox, "question", lambda *a, **k: QMessageBox.StandardButton.Yes)
    w = open_window(qtbot, demo)
    assert snapshot(w.state.project) == expected
    assert w.files.dirty()
    monkeypatch.setattr(QMessageBox, "question", lambda *a, **k: QMessageBox.StandardButton.Discard)
    w.close()
    assert orphans() == []
