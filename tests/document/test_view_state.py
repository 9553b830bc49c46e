"""The document's view state (compare, strip, colouring) and the panes' framing, without Qt."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.app.document.measures import judge_edges
from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.document.view_state import COLOURS
from embryo_viewer.builds import cached_morphs
from embryo_viewer.framing import DISTANCE, common_view, framing
from embryo_viewer.io.project import load_project
from tests.resources import DEMO, copy_pair


def test_compare_and_the_strip_exclude_each_other_and_turn_the_tools_off() -> None:
    state = AppState()
    seen: list[tuple[str, object]] = []
    state.view.compare_changed.connect(lambda on: seen.append(("compare", on)))
    state.view.strip_changed.connect(lambda on: seen.append(("strip", on)))
    state.set_tool("paint")
    state.view.set_strip(True)
    assert state.view.strip and state.tool == "navigate"
    state.view.set_compare(True)
    assert state.view.compare and not state.view.strip
    state.view.set_compare(True)  # no change: no event
    assert seen == [("strip", True), ("strip", False), ("compare", True)]


def test_compare_against_linear_shows_proposed_beside_it() -> None:
    state = AppState()
    state.set_method("linear")
    assert state.shown_method() == "linear"
    state.view.set_compare(True)
    assert state.shown_method() == "proposed"


def test_only_known_colourings() -> None:
    state = AppState()
    colours: list[str] = []
    state.view.colour_changed.connect(colours.append)
    state.view.set_colour(COLOURS[1])
    state.view.set_colour(COLOURS[1])
    assert colours == [COLOURS[1]]
    with pytest.raises(ValueError, match="colouring"):
        state.view.set_colour("rainbow")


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


def test_the_edges_are_judged_on_a_morph_of_the_threads_own(tmp_path: Path) -> None:
    """The same-connectivity demo and a partitioned stage pair: a morph's independent copy
    gives the same positions, and its judgement is kept for that morph only."""
    for project in (load_project(DEMO), load_project(copy_pair(tmp_path / "pair"))):
        morph = cached_morphs(project, ("proposed",)).morphs["proposed"]
        own = morph.independent()
        assert own is not morph
        for t in (0.0, 0.3, 0.77, 1.0):
            np.testing.assert_array_equal(own.evaluate(t), morph.evaluate(t))
        state = AppState()
        state.set_project(project)
        state.set_morphs({"proposed": morph})
        assert state.judged("proposed") is None
        judged = judge_edges(own, project.source)
        crit = morph.evaluate_criterion(project.source.edges, steps=50)
        assert judged.bad == crit.non_monotone_edges and judged.edges == crit.edges
        state.store_judged(morph, "proposed", judged)
        assert state.judged("proposed") is judged
        state.set_morphs({"proposed": own})  # other morphs: the judgement is not theirs
        assert state.judged("proposed") is None
