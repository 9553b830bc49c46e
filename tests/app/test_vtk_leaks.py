"""The app tests' leak check sees a VTK view left open, and lets a closed one go."""

from __future__ import annotations

from tests.app.conftest import _vtk_views


def test_an_open_interactor_is_seen_and_a_closed_one_is_not(qtbot) -> None:  # type: ignore[no-untyped-def]
    from pyvistaqt import QtInteractor

    pane = QtInteractor(multi_samples=1)
    try:
        assert any(v is pane for v in _vtk_views())
    finally:
        pane.close()
    assert not any(v is pane for v in _vtk_views())
