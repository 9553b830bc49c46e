"""The document's view state (compare, strip, colouring) and the panes' framing, without Qt."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.app.framing import DISTANCE, common_view, framing
from embryo_viewer.app.state import COLOURS, AppState


def test_compare_and_the_strip_exclude_each_other_and_turn_the_tools_off() -> None:
    state = AppState()
    seen: list[tuple[str, object]] = []
    state.compare_changed.connect(lambda on: seen.append(("compare", on)))
    state.strip_changed.connect(lambda on: seen.append(("strip", on)))
    state.set_tool("paint")
    state.set_strip(True)
    assert state.strip and state.tool == "navigate"
    state.set_compare(True)
    assert state.compare and not state.strip
    state.set_compare(True)  # no change: no event
    assert seen == [("strip", True), ("strip", False), ("compare", True)]


def test_compare_against_linear_shows_proposed_beside_it() -> None:
    state = AppState()
    state.set_method("linear")
    assert state.shown_method() == "linear"
    state.set_compare(True)
    assert state.shown_method() == "proposed"


def test_only_known_colourings() -> None:
    state = AppState()
    colours: list[str] = []
    state.colour_changed.connect(colours.append)
    state.set_colour(COLOURS[1])
    state.set_colour(COLOURS[1])
    assert colours == [COLOURS[1]]
    with pytest.raises(ValueError, match="colouring"):
        state.set_colour("rainbow")


def test_the_view_is_across_the_thinnest_direction_the_longest_upright() -> None:
    rng = np.random.default_rng(0)
    body = rng.normal(size=(4000, 3)) * [1.0, 5.0, 0.3]  # long along y, thin along z
    view, up = common_view([body, 1.2 * body])
    assert abs(view[2]) > 0.99 and up[1] > 0.99
    bigger = 2.0 * body + 10.0
    cams = framing([body, bigger])
    radius = float(np.linalg.norm(np.ptp(bigger, axis=0)))  # the larger of the two
    for cam, pts in zip(cams, (body, bigger), strict=True):
        centre = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
        np.testing.assert_allclose(cam.focal, centre)
        assert np.linalg.norm(cam.position - cam.focal) == pytest.approx(DISTANCE * radius)
        np.testing.assert_allclose(cam.up, common_view([body, bigger])[1])
