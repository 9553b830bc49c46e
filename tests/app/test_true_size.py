"""True size: one camera for the whole chain, each stage at its crown-rump length, a
millimetre scale bar; crossing a stage boundary moves nothing but the embryo."""

from __future__ import annotations

import numpy as np
import pytest

from tests.resources import SERIES


@pytest.fixture
def chain_window(qtbot):  # type: ignore[no-untyped-def]
    from embryo_viewer.app.qt.main_window import MainWindow

    w = MainWindow(SERIES / "chain_13_23.evc.json")
    qtbot.addWidget(w)
    w.resize(1500, 900)
    w.show()
    qtbot.waitExposed(w)
    qtbot.waitUntil(lambda: len(w.chain_pairs) == len(w.chain.projects), timeout=120_000)
    yield w
    w.close()


def _at(w, qtbot, T: float):  # type: ignore[no-untyped-def]
    """Where the intermediate pane shows skin (h, w) bool (not the background, the
    caption, the scale bar or the coloured observed edges), and its camera (6,), at
    chain time T. Skin is told by its hue, lit or in shade (green and blue in the skin
    colour's proportions to red), so that the triangles' shading, which follows each
    stage's own triangulation, does not count as the embryo moving."""
    w.set_chain_time(T)
    pane = w.panes["intermediate"]
    pane.flush()
    img = np.asarray(pane.plotter.screenshot(return_img=True)).astype(float)
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    red = np.maximum(r, 1.0)
    skin = (r > 40) & (r < 250) & (g > 0.72 * red) & (g < 0.95 * red)
    skin &= (b > 0.6 * red) & (b < 0.9 * red)
    cam = pane.plotter.camera
    return skin, np.array([*cam.position, *cam.focal_point])


def _same_camera(a: np.ndarray, b: np.ndarray) -> bool:
    """The same camera, to the last bits VTK's own arithmetic leaves."""
    return bool(np.allclose(a, b, rtol=1e-12, atol=1e-12))


def _jump(a: np.ndarray, b: np.ndarray) -> tuple[float, float, float]:
    """How the skin moved between two pictures: the relative change of its area, the
    shift of its centroid (pixels) and how much of it the two share."""
    ya, xa = np.nonzero(a)
    yb, xb = np.nonzero(b)
    area = abs(len(ya) - len(yb)) / len(ya)
    shift = float(np.hypot(xa.mean() - xb.mean(), ya.mean() - yb.mean()))
    return area, shift, float((a & b).sum() / (a | b).sum())


def test_true_size_holds_the_camera_across_every_stage_boundary(chain_window, qtbot) -> None:  # type: ignore[no-untyped-def]
    w = chain_window
    w.true_size_action.setChecked(True)
    pane = w.panes["intermediate"]
    assert pane.scale_bar is not None and pane.scale_bar.label.endswith(" mm")
    cameras = []
    for k in range(1, len(w.chain.projects)):
        before, cam_before = _at(w, qtbot, k - 1e-4)
        after, cam_after = _at(w, qtbot, k)
        cameras += [cam_before, cam_after]
        area, shift, shared = _jump(before, after)
        # the same embryo in the same place (the edges of a picture of a few thousand
        # pixels move by the two stages' triangulations, nothing more)
        assert area < 0.03 and shift < 1.5 and shared > 0.93, (k, area, shift, shared)
    assert all(_same_camera(c, cameras[0]) for c in cameras)  # one camera for the chain
    assert pane.caption().replace("\n", ", ") == w.chain.plain_label(w.chain_time())


def test_per_pane_framing_reframes_at_a_boundary(chain_window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """What the true size mode removes: with each pair framed on its own, the camera
    changes at every boundary and the embryo jumps where the stages meet (by more
    than the true size mode allows anywhere)."""
    w = chain_window
    jumps = []
    for k in range(1, len(w.chain.projects)):
        before, cam_before = _at(w, qtbot, k - 1e-4)
        after, cam_after = _at(w, qtbot, k)
        assert not _same_camera(cam_before, cam_after), k
        jumps.append(_jump(before, after))
    area, shift, _ = np.max(jumps, axis=0)
    assert area > 0.03 and shift > 2.0, jumps


def test_the_embryo_grows_at_true_size(chain_window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """Stage 23 (30 mm) fills about (30/5)^2 the pixels of stage 13 (5 mm) at true size,
    and the panes' scales are the stages' mm per model unit."""
    w = chain_window
    w.true_size_action.setChecked(True)
    small, _ = _at(w, qtbot, 0.0)
    large, _ = _at(w, qtbot, float(len(w.chain.projects)))
    assert large.sum() > 10 * small.sum()
    w.set_chain_time(4.5)
    mm = w.chain.mm_per_unit(w.true_size.extents)
    assert w.panes["source"].scale == pytest.approx(mm[4])
    assert w.panes["target"].scale == pytest.approx(mm[5])
    assert w.panes["intermediate"].scale == pytest.approx(0.5 * (mm[4] + mm[5]))
    w.true_size_action.setChecked(False)
    assert w.panes["intermediate"].scale == 1.0 and w.panes["intermediate"].scale_bar is None
    assert w.panes["intermediate"].caption() == ""


def test_the_scale_bar_is_a_round_length_that_follows_the_zoom(chain_window, qtbot) -> None:  # type: ignore[no-untyped-def]
    from embryo_viewer.app.qt.scale_bar import nice_length

    assert [nice_length(x) for x in (0.7, 1.0, 3.2, 9.99, 45.0)] == [0.5, 1.0, 2.0, 5.0, 20.0]
    w = chain_window
    w.true_size_action.setChecked(True)
    pane = w.panes["intermediate"]
    pane.render_now()
    first = pane.scale_bar.label
    pane.plotter.camera.zoom(4.0)
    pane.render_now()
    assert float(pane.scale_bar.label.split()[0]) < float(first.split()[0])
