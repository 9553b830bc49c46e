"""The trajectory of the proposed morph: its forms, and its choice by the criterion."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.core.evaluate.criterion import evaluate_trajectory
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.arap import ArapInterpolator
from embryo_viewer.core.morph.build import build_morphs
from embryo_viewer.core.morph.choice import choose_trajectory
from embryo_viewer.core.morph.trajectory import LINEAR, Trajectory, TrajectoryEvaluator
from embryo_viewer.core.warp.deform import Bend, Composite, Frame, PolarAffine, Twist
from embryo_viewer.validation.known import _body

BODY = _body(3, 0.0)
ROT = Composite((PolarAffine(np.zeros(3), [0.3, 0.0, 0.0], [0.0, 0.2, 1.2], np.eye(3)),))


def _ratio(ev: object, mesh: Mesh = BODY) -> float:
    return evaluate_trajectory(ev, mesh.edges, 100).monotone_edge_ratio  # type: ignore[arg-type]


def _slid(P: np.ndarray, amount: float) -> np.ndarray:
    """P with every vertex slid along the body's surface (about its axis), as a
    correspondence onto a remeshed target slides it."""
    ang = amount * np.sin(3.0 * P[:, 1])
    c, s = np.cos(ang), np.sin(ang)
    return np.c_[P[:, 0] * c + P[:, 2] * s, P[:, 1], P[:, 2] * c - P[:, 0] * s]


@pytest.mark.parametrize("form", ["additive", "body", "arap"])
def test_every_form_starts_at_V_and_ends_exactly_at_H(form: str) -> None:
    H = ROT.apply(_slid(BODY.V, 0.05), 1.0)
    ev = TrajectoryEvaluator(Trajectory(ROT, form, "rot"), BODY.V, H, BODY.F)
    np.testing.assert_array_equal(ev(0.0), BODY.V)
    np.testing.assert_array_equal(ev(1.0), H)
    # and the path reaches its ends continuously
    np.testing.assert_allclose(ev(1e-9), BODY.V, atol=1e-6)
    np.testing.assert_allclose(ev(1.0 - 1e-9), H, atol=1e-6)


@pytest.mark.parametrize("form", ["additive", "body", "arap"])
def test_frames_are_the_path_at_each_t(form: str) -> None:
    """The batched evaluation the choice scores with is the path the morph plays."""
    H = ROT.apply(_slid(BODY.V, 0.05), 1.0)
    for traj in (Trajectory(ROT, form, "rot"), LINEAR):
        ev = TrajectoryEvaluator(traj, BODY.V, H, BODY.F)
        ts = np.linspace(0.0, 1.0, 7)
        frames = ev.frames(ts)
        for i, t in enumerate(ts):
            np.testing.assert_allclose(frames[i], ev(t), atol=1e-12)
        np.testing.assert_array_equal(frames[0], BODY.V)
        np.testing.assert_array_equal(frames[-1], H)


def test_the_body_form_turns_with_a_rotating_body() -> None:
    """A rotation onto a target whose correspondence slides along the surface: the
    additive correction (in world coordinates) does not turn with the body and gives
    constant edges a sign change; carried by the body it does."""
    H = ROT.apply(_slid(BODY.V, 0.03), 1.0)
    additive = _ratio(TrajectoryEvaluator(Trajectory(ROT, "additive"), BODY.V, H))
    body = _ratio(TrajectoryEvaluator(Trajectory(ROT, "body"), BODY.V, H))
    linear = _ratio(TrajectoryEvaluator(LINEAR, BODY.V, H))
    assert body > additive + 0.2
    assert body > linear + 0.5


def test_the_choice_is_never_less_monotone_than_linear() -> None:
    """A W' that has nothing to do with the motion (a strong twist for a plain
    stretch) loses to the identity: the chosen W(t) is the linear morph."""
    H = BODY.V * [1.0, 1.8, 1.0]
    wild = Composite((Twist(Frame([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]), 1.2),))
    choice = choose_trajectory(
        BODY.V, H, BODY.edges, None, BODY.F, candidates=[Trajectory(wild, "additive", "wild")]
    )
    assert choice.chosen.is_linear
    lin = next(c for c in choice.candidates if c.trajectory.is_linear)
    assert all(c.ratio <= lin.ratio for c in choice.candidates)
    assert "linear" in choice.reason


def test_the_fitted_trajectory_wins_where_it_is_more_monotone() -> None:
    bend = Composite((Bend(Frame([0.0, -2.0, 0.0], [0.0, 0.0, 0.0]), 0.35),))
    lm = BODY.V[np.linspace(0, BODY.n_vertices - 1, 16).astype(int)]
    target = Mesh(bend.apply(BODY.V, 1.0), BODY.F)
    morphs = build_morphs(BODY, target, lm, bend.apply(lm, 1.0))
    prop, lin = morphs["proposed"], morphs["linear"]
    assert prop.choice is not None and not prop.choice.chosen.is_linear
    assert prop.choice.chosen.warp is not None
    assert _ratio(prop.evaluate) > _ratio(lin.evaluate) + 0.5
    # what won, and against what, is reported
    assert prop.choice.candidates[0].trajectory is prop.choice.chosen
    assert "linear" in prop.choice.reason


def test_arap_keeps_a_rigid_rotation_rigid_on_the_whole_path() -> None:
    H = ROT.apply(BODY.V, 1.0)
    arap = ArapInterpolator(BODY.V, H, BODY.F)
    e = BODY.edges
    length = np.linalg.norm(BODY.V[e[:, 0]] - BODY.V[e[:, 1]], axis=1)
    for t in (0.2, 0.5, 0.9):
        P = arap(t)
        np.testing.assert_allclose(
            np.linalg.norm(P[e[:, 0]] - P[e[:, 1]], axis=1), length, rtol=1e-9
        )
    np.testing.assert_array_equal(arap(1.0), H)
    # linear interpolation shrinks the same edges on the way
    assert _ratio(lambda t: (1 - t) * BODY.V + t * H) < 0.1


def test_arap_is_a_method_of_build_morphs() -> None:
    H = ROT.apply(BODY.V, 1.0)
    lm = BODY.V[np.linspace(0, BODY.n_vertices - 1, 12).astype(int)]
    morphs = build_morphs(BODY, Mesh(H, BODY.F), lm, ROT.apply(lm, 1.0), methods=("arap",))
    assert set(morphs) == {"arap"}
    assert _ratio(morphs["arap"].evaluate) == 1.0


def _turned_over() -> tuple[np.ndarray, np.ndarray, np.ndarray, Trajectory]:
    """A flat strip turned upside down (half a turn about x): the linear morph's
    straight lines take every triangle through zero area and over; the rotation keeps
    them all."""
    x, y = np.meshgrid(np.arange(4.0), np.arange(2.0))
    V = np.c_[x.ravel(), y.ravel(), np.zeros(8)]
    F = np.array([[0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6]])
    turn = Composite((PolarAffine(np.zeros(3), np.zeros(3), [np.pi, 0.0, 0.0], np.eye(3)),))
    return V, turn.apply(V, 1.0), F, Trajectory(turn, "additive", "affine")


@pytest.mark.parametrize(("count", "taken"), [(985, "affine"), (970, "linear")])
def test_a_path_that_keeps_its_triangles_may_be_a_little_less_monotone_than_linear(
    count: int, taken: str
) -> None:
    """Where the linear morph turns triangles over that the trajectory H was mended for
    keeps, a fitted candidate up to FLIP_SLACK (0.02) less monotone on the sample is
    taken; further below, the linear morph stays."""
    from embryo_viewer.core.morph.candidates import Scored
    from embryo_viewer.core.morph.choice import FLIP_SLACK, _flips, explain, shortlist

    V, H, F, turn = _turned_over()
    assert _flips(LINEAR, V, H, F)[0] == len(F)
    assert _flips(turn, V, H, F)[0] == 0
    ranked = [Scored(LINEAR, 0.0, 0.0, 1000, 1000), Scored(turn, 0.0, 1.0, count, 1000)]
    assert (1000 - count) / 1000 <= FLIP_SLACK or taken == "linear"
    chosen = shortlist(V, H, ranked, F, turn)[0]
    assert chosen.trajectory.label == taken
    # and the reason says why it is less monotone than the linear morph
    assert ("turns triangles over that it keeps" in explain(chosen, ranked)) == (taken != "linear")


def test_the_linear_morph_stays_when_it_turns_nothing_over() -> None:
    from embryo_viewer.core.morph.candidates import Scored
    from embryo_viewer.core.morph.choice import shortlist

    V, _, F, turn = _turned_over()
    H = V + np.array([0.5, 0.0, 0.0])  # a slide: nothing turns over on either path
    ranked = [Scored(LINEAR, 0.0, 0.0, 1000, 1000), Scored(turn, 0.0, 1.0, 990, 1000)]
    assert shortlist(V, H, ranked, F, turn)[0].trajectory.label == "linear"


def test_a_path_that_still_turns_some_over_is_no_reason_to_leave_linear() -> None:
    """A twist about the strip's long axis turns fewer triangles over than the linear
    morph (which turns all six), but still some: the linear morph stays, the more
    monotone one (on real limb-bud growth such a trade lost 0.03 of the edges)."""
    from embryo_viewer.core.morph.candidates import Scored
    from embryo_viewer.core.morph.choice import _flips, shortlist
    from embryo_viewer.core.warp.deform import Frame, Twist

    V, H, F, _ = _turned_over()
    # local y (the twist axis) along the strip's x axis
    twist = Composite((Twist(Frame(np.zeros(3), np.array([0.0, 0.0, -np.pi / 2])), 0.7),))
    partial = Trajectory(twist, "additive", "twist")
    assert 0 < _flips(partial, V, H, F)[0] < _flips(LINEAR, V, H, F)[0]
    ranked = [Scored(LINEAR, 0.0, 0.0, 1000, 1000), Scored(partial, 0.0, 1.0, 990, 1000)]
    assert shortlist(V, H, ranked, F, partial)[0].trajectory.label == "linear"


def test_a_path_that_swings_out_and_back_is_refused() -> None:
    """Nearly a whole turn about the body's long axis ends close to where it began: no
    edge changes length on the way, so the criterion alone would take it over the
    linear morph of the small turn that is left; but every vertex goes round a circle
    instead of across its chord, and the choice refuses it."""
    whole_turn = [0.0, 2.0 * np.pi - 0.3, 0.0]
    turn = Composite((PolarAffine(BODY.V.mean(axis=0), np.zeros(3), whole_turn, np.eye(3)),))
    H = turn.apply(BODY.V, 1.0)
    swing = Trajectory(turn, "additive", "swing")
    assert _ratio(TrajectoryEvaluator(swing, BODY.V, H)) == 1.0
    assert _ratio(TrajectoryEvaluator(LINEAR, BODY.V, H)) < 0.9
    forms = ("additive", "body")
    choice = choose_trajectory(BODY.V, H, BODY.edges, None, BODY.F, forms, candidates=[swing])
    assert choice.chosen.is_linear
    scored = next(c for c in choice.candidates if c.trajectory is swing)
    assert "times as long as the linear morph's" in scored.refused
    # with the default forms the ARAP morph joins: it turns the short way, and is taken
    default = choose_trajectory(BODY.V, H, BODY.edges, None, BODY.F, candidates=[swing])
    assert default.chosen.label == "arap"
    # the same turn the short way round keeps its path and is taken
    short = Composite((PolarAffine(BODY.V.mean(axis=0), np.zeros(3), [0, -0.3, 0], np.eye(3)),))
    taken = choose_trajectory(
        BODY.V, H, BODY.edges, None, BODY.F, candidates=[Trajectory(short, "additive", "short")]
    )
    assert taken.chosen.label == "short"


def test_the_default_choice_takes_arap_where_it_keeps_more_edges_monotone() -> None:
    """A twist: the default's candidates include the ARAP morph and ARAP composed with
    the best fitted W', so the default is at least as monotone as the ARAP method."""
    twist = Composite((Twist(Frame([0.0, -2.0, 0.0], [0.0, 0.0, 0.0]), 0.8),))
    target = Mesh(twist.apply(BODY.V, 1.0), BODY.F)
    lm = BODY.V[np.linspace(0, BODY.n_vertices - 1, 16).astype(int)]
    morphs = build_morphs(BODY, target, lm, twist.apply(lm, 1.0))
    prop, arap = morphs["proposed"], morphs["arap"]
    assert prop.choice is not None
    labels = {c.trajectory.label for c in prop.choice.candidates}
    assert "arap" in labels  # the ARAP morph is one of the candidates
    assert any(  # and ARAP composed with a fitted W'
        c.trajectory.form == "arap" and c.trajectory.warp is not None
        for c in prop.choice.candidates
    )
    assert _ratio(prop.evaluate) >= _ratio(arap.evaluate) - 0.01
    assert _ratio(prop.evaluate) > _ratio(morphs["linear"].evaluate) + 0.05


def test_the_choice_judges_a_rigid_part_by_its_motion_not_its_noise() -> None:
    """A rotation onto a target whose correspondence jitters by 1e-5 of the body: the
    fitted rotation's edges keep their length to within the jitter. The paper's rule
    counts the jitter as sign changes on nearly every edge; the choice's (robust) rule
    sees the rotation keep them, and takes it over the linear morph."""
    rng = np.random.default_rng(3)
    H = ROT.apply(BODY.V, 1.0) + rng.normal(scale=1e-5, size=BODY.V.shape)
    choice = choose_trajectory(
        BODY.V, H, BODY.edges, None, BODY.F, candidates=[Trajectory(ROT, "additive", "rot")]
    )
    rot = next(c for c in choice.candidates if c.trajectory.label == "rot")
    assert rot.ratio > 0.95
    assert rot.paper_ratio < rot.ratio - 0.2  # the jitter, counted by the paper's rule
    assert choice.chosen.warp is ROT  # the rotation, in one form of its correction
    ev = TrajectoryEvaluator(choice.chosen, BODY.V, H, BODY.F)
    assert evaluate_trajectory(ev, BODY.edges, 100).robust_monotone_ratio > 0.95
