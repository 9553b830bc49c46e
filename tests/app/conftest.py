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
