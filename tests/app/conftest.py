"""GUI tests: real widgets under Xvfb (pytest-xvfb starts it). In CI a missing screen fails."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from tests.resources import DEMO


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Every GUI test opens real widgets: marked slow."""
    here = Path(__file__).resolve().parent
    for item in items:
        if here in Path(str(item.fspath)).resolve().parents:
            item.add_marker(pytest.mark.slow)


@pytest.fixture(autouse=True)
def _need_display() -> None:
    if not os.environ.get("DISPLAY"):
        if os.environ.get("CI") == "true":
            pytest.fail("no virtual screen (Xvfb) in CI: the GUI tests must run")
        pytest.skip("no display (install xvfb to run the GUI tests)")


def _vtk_views() -> list[object]:
    """The pyvista plotters and pyvistaqt interactors alive now and not closed (their
    render windows and OpenGL contexts held; gc collected first)."""
    import gc

    import pyvista as pv
    from pyvistaqt import QtInteractor

    gc.collect()
    views = [o for o in gc.get_objects() if isinstance(o, (pv.BasePlotter, QtInteractor))]
    return [o for o in views if not getattr(o, "_closed", False)]


@pytest.fixture(autouse=True)
def _no_leaked_vtk(request: pytest.FixtureRequest):  # type: ignore[no-untyped-def]
    """A test leaves no VTK view of its own open once its fixtures are done (the idea of
    pyvistaqt's ``check_gc``): a plotter or interactor left open holds an OpenGL
    context and its meshes for the rest of the run. (The objects themselves may live
    on until pytest lets go of the test's fixtures; closed, they hold nothing.)"""
    before = {id(o) for o in _vtk_views()}
    yield
    left = [o for o in _vtk_views() if id(o) not in before]
    assert not left, f"{request.node.name} left {len(left)} VTK view(s) open: {left[:3]}"


@pytest.fixture(autouse=True)
def _autosave_dir(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setenv("EMBRYO_VIEWER_AUTOSAVE_DIR", str(tmp_path / "autosave"))
    monkeypatch.setenv("EMBRYO_VIEWER_CONFIG_DIR", str(tmp_path / "config"))


#: the message boxes the app showed during the current test: (kind, text)
SHOWN: list[tuple[str, str]] = []


@pytest.fixture(autouse=True)
def _no_modal_questions(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Closing a window with edits asks a question; tests answer Discard unless they say else."""
    from PySide6.QtWidgets import QMessageBox

    SHOWN.clear()
    monkeypatch.setattr(QMessageBox, "question", lambda *a, **k: QMessageBox.StandardButton.Discard)
    # a message box would wait for a click that never comes: shown ones are recorded
    for kind in ("warning", "critical", "information"):
        monkeypatch.setattr(
            QMessageBox,
            kind,
            lambda *a, _kind=kind, **k: SHOWN.append((_kind, str(a[2]) if len(a) > 2 else ""))
            or QMessageBox.StandardButton.Ok,
        )




@pytest.fixture
def window(qtbot):  # type: ignore[no-untyped-def]
    """The main window on the bundled same-connectivity limb, with the morphs built."""
    from embryo_viewer.app.qt.main_window import MainWindow

    w = MainWindow(DEMO)
    qtbot.addWidget(w)
    w.show()
    qtbot.waitExposed(w)
    qtbot.waitUntil(lambda: bool(w.state.morphs), timeout=60_000)
    yield w
    w.close()
