"""The basic deformations against hand-computed values and the paper's formulas."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.core.geometry.rotations import rotvec_to_matrix
from embryo_viewer.core.warp.deform import (
    Bend,
    Composite,
    Frame,
    PolarAffine,
    Twist,
    deformation_from_dict,
)

IDENTITY_FRAME = Frame([0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
RNG = np.random.default_rng(3)
POINTS = RNG.normal(size=(50, 3))


def test_affine_hand_computed() -> None:
    aff = PolarAffine([0.0, 0, 0], [1.0, 0, 0], [0.0, 0, np.pi / 2], np.diag([2.0, 1, 1]))
    # t = 0.5: Q(t) = 45 deg about z, S(t) = diag(1.5, 1, 1), c(t) = (0.5, 0, 0)
    out = aff.apply(np.array([[1.0, 0, 0]]), 0.5)
    s = 1.5 / np.sqrt(2)
    np.testing.assert_allclose(out, [[s + 0.5, s, 0.0]], atol=1e-15)
    # t = 1: rotation by 90 deg of (2, 0, 0) plus (1, 0, 0)
    np.testing.assert_allclose(
        aff.apply(np.array([[1.0, 0, 0]]), 1.0), [[1.0, 2.0, 0.0]], atol=1e-15
    )


def test_affine_about_its_centre() -> None:
    c = np.array([5.0, -2.0, 1.0])
    aff = PolarAffine(c, [0.0, 0, 0], [0.3, -0.2, 0.9], np.diag([1.2, 0.8, 1.1]))
    for t in (0.25, 0.5, 1.0):
        np.testing.assert_allclose(aff.apply(c[None], t), c[None], atol=1e-14)


def test_affine_from_matrix_polar_and_det_error() -> None:
    q = rotvec_to_matrix([0.2, 0.5, -0.1])
    s = np.array([[1.2, 0.1, 0.0], [0.1, 0.9, 0.05], [0.0, 0.05, 1.1]])
    aff = PolarAffine.from_matrix(np.zeros(3), np.zeros(3), q @ s)
    np.testing.assert_allclose(aff.stretch, s, atol=1e-12)
    np.testing.assert_allclose(rotvec_to_matrix(aff.rotvec), q, atol=1e-12)
    from embryo_viewer.errors import FitError

    with pytest.raises(FitError, match="det"):
        PolarAffine.from_matrix(np.zeros(3), np.zeros(3), np.diag([1.0, 1.0, -1.0]))


def test_twist_hand_computed() -> None:
    tw = Twist(IDENTITY_FRAME, np.pi / 2)
    p = np.array([[1.0, 1.0, 0.0]])
    np.testing.assert_allclose(tw.apply(p, 1.0), [[0.0, 1.0, -1.0]], atol=1e-15)
    h = np.sqrt(0.5)
    np.testing.assert_allclose(tw.apply(p, 0.5), [[h, 1.0, -h]], atol=1e-15)


def test_twist_in_a_frame_is_conjugated() -> None:
    frame = Frame([1.0, 2.0, 3.0], [0.4, -0.3, 0.2])
    tw = Twist(frame, 0.7)
    local = frame.to_local(POINTS)
    expected = frame.to_world(Twist(IDENTITY_FRAME, 0.7).apply(local, 0.6))
    np.testing.assert_allclose(tw.apply(POINTS, 0.6), expected, atol=1e-13)


def test_bend_hand_computed() -> None:
    # r = 1, t = 1: (0, pi/2, 0) goes a quarter round the axis through (1, 0, 0)
    bend = Bend(IDENTITY_FRAME, 1.0)
    np.testing.assert_allclose(
        bend.apply(np.array([[0.0, np.pi / 2, 0.0]]), 1.0), [[1.0, 1.0, 0.0]], atol=1e-15
    )


def test_bend_matches_the_papers_formula() -> None:
    r = 2.5
    bend = Bend(IDENTITY_FRAME, 1.0 / r)
    for t in (0.1, 0.5, 1.0):
        x, y, z = POINTS.T
        rt = r / t
        paper = np.column_stack(
            [rt + (x - rt) * np.cos(y * t / r), -(x - rt) * np.sin(y * t / r), z]
        )
        np.testing.assert_allclose(bend.apply(POINTS, t), paper, atol=1e-12)


@pytest.mark.parametrize(
    "dfm",
    [
        PolarAffine([1.0, 2, 3], [0.5, -1, 2], [0.3, 0.2, 0.1], np.diag([1.5, 0.7, 1.2])),
        Twist(Frame([0.3, 0.1, 0.0], [0.2, 0.1, 0.4]), 0.8),
        Bend(Frame([0.3, 0.1, 0.0], [0.2, 0.1, 0.4]), 0.6),
    ],
)
def test_w0_is_exactly_the_identity(dfm: object) -> None:
    out = dfm.apply(POINTS, 0.0)  # type: ignore[attr-defined]
    assert np.array_equal(out, POINTS)
    assert out is not POINTS
    comp = Composite((dfm,))  # type: ignore[arg-type]
    assert np.array_equal(comp.apply(POINTS, 0.0), POINTS)


def test_bend_is_continuous_near_t0() -> None:
    bend = Bend(Frame([0.3, 0.1, 0.0], [0.2, 0.1, 0.4]), 0.9)
    prev = None
    for t in (1e-300, 1e-200, 1e-16, 1e-12, 1e-8, 1e-4):
        out = bend.apply(POINTS, t)
        assert np.isfinite(out).all()
        # the displacement is O(t): linear in t near 0
        assert np.abs(out - POINTS).max() <= 10.0 * t * (1 + np.abs(POINTS).max() ** 2) + 1e-14
        prev = out
    assert prev is not None
    # and it approaches the limit continuously from the curvature side
    small = Bend(IDENTITY_FRAME, 1e-9).apply(POINTS, 1.0)
    np.testing.assert_allclose(small, POINTS, atol=1e-8)


def test_bend_preserves_lengths_along_the_axis_line() -> None:
    bend = Bend(IDENTITY_FRAME, 0.8)
    y = np.linspace(0, 3, 200)
    line = np.column_stack([np.zeros_like(y), y, np.zeros_like(y)])
    for t in (0.3, 1.0):
        out = bend.apply(line, t)
        kt = 0.8 * t  # the line becomes an arc of radius 1 / kt: chords of equal arcs
        chord = 2.0 / kt * np.sin(kt * np.diff(y) / 2.0)
        np.testing.assert_allclose(np.linalg.norm(np.diff(out, axis=0), axis=1), chord, rtol=1e-10)


def test_composite_applies_in_order() -> None:
    a = PolarAffine([0.0, 0, 0], [1.0, 0, 0], [0.0, 0, 0], np.eye(3))
    b = Bend(IDENTITY_FRAME, 0.5)
    ab = Composite((a, b)).apply(POINTS, 0.7)
    np.testing.assert_allclose(ab, b.apply(a.apply(POINTS, 0.7), 0.7))
    ba = Composite((b, a)).apply(POINTS, 0.7)
    assert not np.allclose(ab, ba)
    assert Composite((a, b)).order == ("affine", "bend")


def test_dict_round_trip() -> None:
    comp = Composite(
        (
            PolarAffine([1.0, 2, 3], [0.5, -1, 2], [0.3, 0.2, 0.1], np.diag([1.5, 0.7, 1.2])),
            Twist(Frame([0.3, 0.1, 0.0], [0.2, 0.1, 0.4]), 0.8),
            Bend(Frame([0.3, 0.1, 0.0], [0.2, 0.1, 0.4]), 0.6),
        )
    )
    again = deformation_from_dict(comp.to_dict())
    np.testing.assert_allclose(again.apply(POINTS, 0.4), comp.apply(POINTS, 0.4), atol=1e-14)
