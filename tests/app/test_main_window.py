"""The app driven through its real widgets."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.cli import main
from tests.resources import DEMO


def test_slider_drives_the_intermediate_pane(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.slider.setValue(350)
    assert window.state.t == pytest.approx(0.35)
    expected = window.state.morphs["proposed"].evaluate(0.35)
    np.testing.assert_allclose(window.panes["intermediate"].points(), expected, atol=1e-12)
    assert window.t_box.value() == pytest.approx(0.35)
    # the typed value moves the slider
    window.t_box.setValue(0.8)
    assert window.slider.value() == 800
    np.testing.assert_allclose(
        window.panes["intermediate"].points(),
        window.state.morphs["proposed"].evaluate(0.8),
        atol=1e-12,
    )


def test_method_switch_shows_linear(window) -> None:  # type: ignore[no-untyped-def]
    window.slider.setValue(500)
    window.method_box.setCurrentText("linear")
    lin = window.state.morphs["linear"].evaluate(0.5)
    np.testing.assert_allclose(window.panes["intermediate"].points(), lin, atol=1e-12)
    assert "linear" in window.panes["intermediate"].title.text()


def test_fig4_dock_has_the_rates_and_a_cursor(window) -> None:  # type: ignore[no-untyped-def]
    assert set(window.fig4.rates) == {"linear", "proposed"}
    assert window.fig4.rates["linear"].shape == (100, 4)


def test_fig4_cursor_follows(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.slider.setValue(250)
    qtbot.waitUntil(
        lambda: window.fig4._cursors[0].get_xdata()[0] == pytest.approx(25.0), timeout=2_000
    )


def test_play_advances_and_loops(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.state.set_t(0.98)
    window.play_button.setChecked(True)
    qtbot.waitUntil(lambda: window.state.t < 0.5, timeout=5_000)  # looped past 1
    window.play_button.setChecked(False)


def test_source_and_target_shown(window) -> None:  # type: ignore[no-untyped-def]
    p = window.state.project
    np.testing.assert_allclose(window.panes["source"].points(), p.source.V)
    np.testing.assert_allclose(window.panes["target"].points(), p.target.V)


def test_bad_project_gives_a_dialog_not_a_crash(qtbot, tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from PySide6.QtWidgets import QMessageBox

    from embryo_viewer.app.qt.main_window import MainWindow

    seen = []
    monkeypatch.setattr(QMessageBox, "critical", lambda *a, **k: seen.append(a[2]))
    bad = tmp_path / "bad.evp.json"
    bad.write_text('{"format": "nope"}')
    w = MainWindow()
    qtbot.addWidget(w)
    assert w.open_project(bad)  # read in a worker thread: the window stays live
    qtbot.waitUntil(lambda: bool(seen), timeout=30_000)
    assert "'format' is 'nope'" in seen[0] and "bad.evp.json" in seen[0]
    assert w.state.project is None
    w.close()


def test_screenshot_command_is_deterministic(tmp_path) -> None:
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    assert main(["screenshot", str(DEMO), "--t", "0.5", "-o", str(a), "--size", "600x300"]) == 0
    assert main(["screenshot", str(DEMO), "--t", "0.5", "-o", str(b), "--size", "600x300"]) == 0
    assert a.read_bytes() == b.read_bytes()
    from matplotlib.image import imread

    img = imread(a)
    assert img.shape[:2] == (300, 600)
    assert img[..., :3].std() > 0.01  # not blank


def test_colour_by_rate_and_non_monotone(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    from embryo_viewer.core.evaluate.criterion import vertex_rates

    window.slider.setValue(300)
    window.colour_box.setCurrentText("change rate")
    pane = window.panes["intermediate"]
    morph = window.state.morphs["proposed"]
    edges = window.state.project.source.edges
    expected = vertex_rates(morph.evaluate(0.3), morph.evaluate(0.31), edges)
    np.testing.assert_allclose(pane.mesh.point_data["colour"], expected)
    assert pane.plotter.scalar_bars
    window.colour_box.setCurrentText("non-monotone edges")
    # judged off the GUI thread, on a morph of the thread's own; coloured when done
    assert window.view.judge is not None
    qtbot.waitUntil(lambda: window.state.judged("proposed") is not None, timeout=60_000)
    qtbot.waitUntil(lambda: "non-monotone" in str(pane.plotter.scalar_bars.keys()), timeout=10_000)
    flags = pane.mesh.point_data["colour"]
    assert set(np.unique(flags)) <= {0.0, 1.0}
    judged = window.state.judged("proposed")
    np.testing.assert_array_equal(flags, judged.flags.astype(float))
    window.colour_box.setCurrentText("plain")
    assert not pane.plotter.scalar_bars


def test_compare_mode_shows_linear_and_proposed(window) -> None:  # type: ignore[no-untyped-def]
    window.slider.setValue(600)
    window.compare_box.setChecked(True)
    np.testing.assert_allclose(
        window.panes["source"].points(), window.state.morphs["linear"].evaluate(0.6), atol=1e-12
    )
    np.testing.assert_allclose(
        window.panes["intermediate"].points(),
        window.state.morphs["proposed"].evaluate(0.6),
        atol=1e-12,
    )
    window.compare_box.setChecked(False)
    np.testing.assert_allclose(window.panes["source"].points(), window.state.project.source.V)


def test_strip_mode_shows_the_morph_at_four_times(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.strip_box.setChecked(True)
    assert window.views.currentIndex() == 1 and len(window.strip_panes) == 4
    for method in ("proposed", "linear"):
        window.method_box.setCurrentText(method)
        morph = window.state.morphs[method]
        for pane, t in zip(window.strip_panes, (0.0, 0.4, 0.6, 1.0), strict=True):
            np.testing.assert_allclose(pane.points(), morph.evaluate(t), atol=1e-12)
            assert pane.title.text() == f"{method}, t = {t:g}"
    window.compare_box.setChecked(True)  # compare and strip exclude each other
    assert not window.strip_box.isChecked() and window.views.currentIndex() == 0


def test_fit_summary_and_export_screenshot(window, tmp_path) -> None:  # type: ignore[no-untyped-def]
    from PySide6.QtGui import QImage

    from embryo_viewer.app.document.summaries import fit_summary

    fit = window.state.morphs["proposed"].fit
    text = fit_summary(fit)
    assert " → ".join(fit.order) in text
    assert text.count("·") == 5  # six orders
    for what in ("all panes", "source"):
        out = tmp_path / f"{what}.png"
        window.export_screenshot(out, what)
        img = QImage(str(out))
        assert not img.isNull()
        pane = window.panes["source"]
        if what == "source":
            assert abs(img.width() - pane.width()) <= 2
        else:
            assert img.width() > 2 * pane.width()


def test_an_export_never_overwrites_an_input_or_a_special_file(window, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """File → Export follows the output policy: the project, the meshes it names and a
    FIFO are refused with a message, and nothing is written."""
    import os

    from tests.app.conftest import SHOWN

    project = window.state.project
    assert project is not None and project.path is not None
    inputs = [project.path, project.source_path]
    before = [p.read_bytes() for p in inputs]
    fifo = tmp_path / "pipe.png"
    os.mkfifo(fifo)
    for path in (*inputs, fifo):
        SHOWN.clear()
        assert not window.export_screenshot(path)
        assert SHOWN and SHOWN[0][0] == "critical"
        assert not window.export_video(path)
    assert [p.read_bytes() for p in inputs] == before
    assert fifo.is_fifo()
    assert window.export_screenshot(tmp_path / "fine.png")  # and an ordinary file is written
    assert (tmp_path / "fine.png").stat().st_size > 0


def test_arap_is_a_method_of_the_app_and_of_compare_mode(window) -> None:  # type: ignore[no-untyped-def]
    window.slider.setValue(400)
    window.method_box.setCurrentText("arap")
    arap = window.state.morphs["arap"].evaluate(0.4)
    np.testing.assert_allclose(window.panes["intermediate"].points(), arap, atol=1e-12)
    assert "arap" in window.panes["intermediate"].title.text()
    window.compare_box.setChecked(True)  # arap against linear
    np.testing.assert_allclose(window.panes["intermediate"].points(), arap, atol=1e-12)
    np.testing.assert_allclose(
        window.panes["source"].points(), window.state.morphs["linear"].evaluate(0.4), atol=1e-12
    )
    window.compare_box.setChecked(False)
    window.method_box.setCurrentText("proposed")


def test_the_app_says_which_trajectory_won_and_why(window) -> None:  # type: ignore[no-untyped-def]
    from embryo_viewer.app.document.summaries import trajectory_summary

    morph = window.state.morphs["proposed"]
    chosen = morph.choice.label
    assert chosen in trajectory_summary(morph)
    tip = window.method_box.toolTip()
    assert morph.choice.reason in tip and "linear" in tip


def test_a_dragged_slider_shows_only_its_latest_value(window, qtbot, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """The values of a drag coalesce: 50 moves before the window draws again are one
    update, at the last value; releasing the slider shows where it was let go."""
    pane = window.panes["intermediate"]
    shown: list[np.ndarray] = []
    real = pane.update_points
    monkeypatch.setattr(pane, "update_points", lambda P: shown.append(P) or real(P))
    window.slider.setSliderDown(True)
    for k in range(50):
        window.slider.setValue(100 + 10 * k)
    assert shown == []  # nothing drawn while the moves come in
    qtbot.waitUntil(lambda: len(shown) == 1, timeout=5000)
    qtbot.wait(50)
    assert len(shown) == 1 and window.state.t == pytest.approx(0.59)
    np.testing.assert_allclose(shown[0], window.state.morphs["proposed"].evaluate(0.59))
    window.slider.setValue(700)
    window.slider.setSliderDown(False)  # released: shown at once
    window.slider.sliderReleased.emit()
    assert window.state.t == pytest.approx(0.7)


def test_the_numbers_follow_a_drag_and_are_exact_when_it_ends(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """While the slider is dragged the t box and titles follow a few times a second;
    the pane follows every drawn value; released, everything says where it stopped."""
    window.slider.setSliderDown(True)
    window.slider.setValue(420)
    qtbot.waitUntil(lambda: window.state.t == pytest.approx(0.42), timeout=5000)
    qtbot.waitUntil(lambda: window.t_box.value() == pytest.approx(0.42), timeout=5000)
    window.slider.setValue(430)
    window.slider.setSliderDown(False)  # emits sliderReleased
    assert window.state.t == pytest.approx(0.43) and window.t_box.value() == pytest.approx(0.43)
    assert "t = 0.430" in window.panes["intermediate"].title.text()
    steps = next(iter(window.fig4.rates.values())).shape[0]
    for line in window.fig4._cursors:  # the plot's cursor too
        assert line.get_xdata()[0] == pytest.approx(0.43 * steps)


def test_a_large_mesh_is_dragged_as_its_stand_in(qtbot, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Above STAND_IN_ABOVE faces the intermediate pane shows a stand-in while the slider
    is down (its points the morph at its vertices), the whole mesh once released."""
    import embryo_viewer.builds as builds
    from embryo_viewer.app.qt.main_window import MainWindow

    monkeypatch.setattr(builds, "STAND_IN_ABOVE", 1000)
    monkeypatch.setattr(builds, "STAND_IN_FACES", 1500)
    w = MainWindow(DEMO)
    qtbot.addWidget(w)
    w.show()
    try:
        qtbot.waitUntil(lambda: bool(w.state.morphs), timeout=60_000)
        assert w.state.stand_in is not None
        stand_in = w.state.stand_in.mesh
        assert 700 < len(stand_in.faces) < 3000
        pane = w.panes["intermediate"]
        w.slider.setSliderDown(True)
        assert pane.proxy_shown
        w.slider.setValue(370)
        qtbot.waitUntil(lambda: w.state.t == pytest.approx(0.37), timeout=5000)
        np.testing.assert_allclose(
            np.asarray(pane._proxy.points),
            w.state.morphs["proposed"].evaluate(0.37)[stand_in.keep],
            atol=1e-12,
        )
        assert not pane.plotter.actors["mesh"].GetVisibility()
        w.slider.setSliderDown(False)
        assert not pane.proxy_shown and pane.plotter.actors["mesh"].GetVisibility()
        np.testing.assert_allclose(pane.points(), w.state.morphs["proposed"].evaluate(0.37))
    finally:
        w.close()
