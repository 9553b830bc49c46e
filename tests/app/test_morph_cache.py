"""The app opens saved builds instead of fitting, says when one cannot be used, and a
chain opens from its pairs' caches."""

from __future__ import annotations

import shutil
from pathlib import Path

from tests.resources import DEMO, SERIES


def _demo_copy(folder: Path) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for name in ("limb.evp.json", "source.ply", "target.ply", "limb.morphs.npz"):
        shutil.copy(DEMO.parent / name, folder / name)
    return folder / "limb.evp.json"


def _open(qtbot, path: Path):  # type: ignore[no-untyped-def]
    from embryo_viewer.app.qt.main_window import MainWindow

    w = MainWindow(path)
    qtbot.addWidget(w)
    w.show()
    qtbot.waitUntil(lambda: bool(w.state.morphs), timeout=60_000)
    return w


def test_a_project_opens_from_its_saved_build(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    w = _open(qtbot, _demo_copy(tmp_path / "demo"))
    try:
        assert w.worker is not None and w.worker.cached
        assert "(the saved build)" in w.statusBar().currentMessage()
    finally:
        w.close()


def test_a_corrupt_saved_build_is_said_and_fitted_again(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = _demo_copy(tmp_path / "demo")
    cache = path.with_name("limb.morphs.npz")
    cache.write_bytes(cache.read_bytes()[:1000])
    w = _open(qtbot, path)
    try:
        assert w.worker is not None and not w.worker.cached
        message = w.statusBar().currentMessage()
        assert "unreadable" in message and "limb.morphs.npz" in message
    finally:
        w.close()


def test_an_edit_is_fitted_with_what_was_edited(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """After a landmark moves, the fit is not the saved build's; undoing it is again."""
    w = _open(qtbot, _demo_copy(tmp_path / "demo"))
    try:
        state = w.state
        lm = state.project.landmarks[0]
        state.move_landmark(0, "target", lm.target + 0.01)
        w.start_fit()
        qtbot.waitUntil(lambda: not w.worker.isRunning(), timeout=60_000)
        assert not w.worker.cached
        state.undo_stack.undo()
        w.start_fit()
        qtbot.waitUntil(lambda: not w.worker.isRunning(), timeout=60_000)
        assert w.worker.cached
    finally:
        w.close()


def test_the_chain_opens_from_its_saved_builds(qtbot) -> None:  # type: ignore[no-untyped-def]
    from embryo_viewer.app.qt.main_window import MainWindow

    w = MainWindow(SERIES / "chain_13_23.evc.json")
    qtbot.addWidget(w)
    w.show()
    try:
        n = len(w.chain.projects)
        qtbot.waitUntil(lambda: len(w.chain_pairs) == n, timeout=120_000)
        assert w.chain_worker.cached == set(range(n))
        w.set_chain_time(n - 0.5)  # the last pair, scrubbed at once
        assert w.chain_index == n - 1
    finally:
        w.close()
