"""A chain's timeline without a window (``app/chain_time.ChainTime``): T = k + t, only
pairs that are read, playing on and looping."""

from __future__ import annotations

import pytest

from embryo_viewer.app.document.chain_time import ChainTime
from embryo_viewer.io.chain import load_chain
from tests.resources import CHAIN


@pytest.fixture()
def timeline() -> ChainTime:
    return ChainTime(load_chain(CHAIN))


def test_the_first_pair_read_is_shown_and_the_time_is_its_own(timeline: ChainTime) -> None:
    assert timeline.index == -1 and timeline.time(0.3) == pytest.approx(0.3)
    assert timeline.locate(2.5) is None  # nothing read yet
    assert timeline.read(1, None, {})  # type: ignore[arg-type]  # the first read: shown
    timeline.index = 1
    assert not timeline.read(0, None, {})  # type: ignore[arg-type]  # another pair: not
    assert timeline.time(0.25) == pytest.approx(1.25)
    assert timeline.read(1, None, {})  # type: ignore[arg-type]  # the pair shown, again


def test_only_a_pair_that_is_read_can_be_gone_to(timeline: ChainTime) -> None:
    timeline.read(0, None, {})  # type: ignore[arg-type]
    timeline.index = 0
    assert timeline.locate(0.4) == (0, pytest.approx(0.4))
    assert timeline.locate(3.5) is None
    assert "still being fitted" in timeline.waiting(3.5) and "16" in timeline.waiting(3.5)
    timeline.read(3, None, {})  # type: ignore[arg-type]
    assert timeline.locate(3.5) == (3, pytest.approx(0.5))
    span = timeline.chain.span
    assert timeline.locate(span + 5) is None  # clamped to the last pair, not read


def test_playing_goes_on_as_far_as_the_pairs_read_then_loops(timeline: ChainTime) -> None:
    for k in (0, 1):
        timeline.read(k, None, {})  # type: ignore[arg-type]
    timeline.index = 1
    assert timeline.played(0.5, 0.25) == pytest.approx(1.75)
    assert timeline.played(0.9, 0.5) == 0.0  # past the pairs read: back to the start
    for k in range(int(timeline.chain.span)):
        timeline.read(k, None, {})  # type: ignore[arg-type]
    timeline.index = int(timeline.chain.span) - 1
    assert timeline.played(1.0, 0.01) == 0.0  # past the end: loops
