"""Fitting W' from landmarks: recovery of known deformations on the whole path, errors."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.geometry.rotations import rotvec_to_matrix
from embryo_viewer.core.morph.morph import Morph
from embryo_viewer.core.warp.deform import Bend, Composite, Frame, PolarAffine, Twist
from embryo_viewer.core.warp.fit import ORDERS, TIE_REL, FitCancelled, fit_landmarks, order_name
from embryo_viewer.core.warp.landmarks import flat_within
from embryo_viewer.errors import FitError
from tests.shapes import limb_cloud, limb_landmarks

P = limb_landmarks()
CLOUD = limb_cloud()
PATH_T = (0.25, 0.5, 0.75)


def _path_error(fitted: Composite, true: object) -> float:
    return max(
        float(np.abs(fitted.apply(CLOUD, t) - true.apply(CLOUD, t)).max())  # type: ignore[attr-defined]
        for t in PATH_T
    )


@pytest.mark.parametrize(
    ("name", "true", "active"),
    [
        (
            "rotation",
            PolarAffine(P.mean(0), [0.5, 0.2, 0.0], [0.3, 0.8, 0.2], np.eye(3)),
            ("affine",),
        ),
        ("twist", Twist(Frame([0.1, 0.0, 0.05], [0.0, 0.0, 0.0]), 0.4), ("twist",)),
        ("bend", Bend(Frame([0.0, 0.5, 0.0], [0.0, 0.0, 0.2]), 0.35), ("bend",)),
    ],
)
def test_recovers_pure_deformations_on_the_whole_path(
    name: str, true: object, active: tuple
) -> None:
    fit = fit_landmarks(P, true.apply(P, 1.0))  # type: ignore[attr-defined]
    assert fit.residual_rms < 1e-7
    # recovered as itself, not as a mixture of the others
    assert fit.best.active == active, name
    assert _path_error(fit.deformation, true) < 1e-6


def test_recovers_a_composition_on_the_whole_path() -> None:
    true = Composite(
        (
            PolarAffine(P.mean(0), [0.2, 0.3, 0.0], [0.3, 0.0, 0.0], np.diag([1.2, 1.0, 0.9])),
            Twist(Frame([0.0, 1.0, 0.0], [0.0, 0.0, 0.0]), 0.3),
        )
    )
    fit = fit_landmarks(P, true.apply(P, 1.0))
    assert fit.residual_rms < 1e-7
    assert fit.best.active == ("affine", "twist")
    # the recovered path follows the true one much closer than the linear path does
    # (within the limb the landmarks do not fix where the twist's origin sits along
    # its axis: moved, it turns the limb about that axis, which the affine then undoes)
    H = true.apply(CLOUD, 1.0)
    linear = max(
        float(np.abs(CLOUD + t * (H - CLOUD) - true.apply(CLOUD, t)).max()) for t in PATH_T
    )
    assert _path_error(fit.deformation, true) < 0.5 * linear


def test_reports_all_six_orders() -> None:
    true = Bend(Frame([0.0, 0.5, 0.0], [0.0, 0.0, 0.2]), 0.35)
    seen = []
    fit = fit_landmarks(P, true.apply(P, 1.0), progress=lambda d, n, m: seen.append((d, n)))
    assert set(fit.residuals) == {order_name(o) for o in ORDERS}
    assert len(fit.fits) == 6
    assert all(np.isfinite(v) for v in fit.residuals.values())
    assert fit.residual_rms == min(fit.residuals.values()) or fit.residual_rms < 1e-7
    assert seen and seen[-1][0] == seen[-1][1]


def test_noisy_landmarks_choose_the_lowest_residual_order() -> None:
    rng = np.random.default_rng(5)
    true = Composite(
        (
            PolarAffine(P.mean(0), [0.1, 0.2, 0.0], [0.0, 0.2, 0.1], np.diag([1.1, 1.2, 1.0])),
            Bend(Frame([0.0, 0.6, 0.0], [0.0, 0.0, 0.0]), 0.3),
        )
    )
    Q = true.apply(P, 1.0) + rng.normal(0, 0.01, P.shape)
    fit = fit_landmarks(P, Q)
    best = min(fit.residuals.values())
    # within the tie band of the best order, and the least deformation in it
    assert fit.residual_rms <= best * (1 + TIE_REL) + 1e-12
    tied = [f for f in fit.fits if f.rms <= best * (1 + TIE_REL) + 1e-12]
    assert all(fit.best.magnitude <= f.magnitude for f in tied)
    assert fit.residual_rms < 0.02
    assert fit.landmark_residuals.shape == (len(P),)


def test_cancel() -> None:
    with pytest.raises(FitCancelled):
        fit_landmarks(P, P + 1.0, should_stop=lambda: True)


def test_error_fewer_than_four_landmarks() -> None:
    with pytest.raises(FitError, match="at least 4 landmark pairs.*got 3"):
        fit_landmarks(P[:3], P[:3])


def test_error_coplanar_landmarks() -> None:
    flat = P.copy()
    flat[:, 2] = 0.0
    with pytest.raises(FitError, match="lie in one plane"):
        fit_landmarks(flat, flat + 1.0)


def test_error_duplicate_landmarks_are_named() -> None:
    dup = P.copy()
    dup[5] = dup[2]
    names = [f"lm{i}" for i in range(len(P))]
    with pytest.raises(FitError, match="'lm2' and 'lm5' coincide on the source"):
        fit_landmarks(dup, dup + 1.0, names)


def test_error_mirrored_target_has_det_le_0() -> None:
    mirrored = P * [-1.0, 1.0, 1.0]
    with pytest.raises(FitError, match="det"):
        fit_landmarks(P, mirrored)


def _box_mesh() -> Mesh:
    g = np.linspace(-1, 1, 4)
    xx, yy = np.meshgrid(g, 2 * g)
    V = np.column_stack([xx.ravel(), yy.ravel(), 0.3 * np.sin(xx.ravel() * yy.ravel())])
    n = len(g)
    F = []
    for i in range(n - 1):
        for j in range(n - 1):
            a, b, c, d = i * n + j, i * n + j + 1, (i + 1) * n + j, (i + 1) * n + j + 1
            F += [[a, b, d], [a, d, c]]
    return Mesh(V, np.array(F))


MESH = _box_mesh()


@settings(max_examples=8, deadline=None)
@given(
    rotvec=st.lists(st.floats(-2.5, 2.5), min_size=3, max_size=3),
    shift=st.lists(st.floats(-5, 5), min_size=3, max_size=3),
)
def test_rigid_motions_keep_every_edge_length(rotvec: list, shift: list) -> None:
    R = rotvec_to_matrix(np.array(rotvec))
    target = MESH.V @ R.T + np.array(shift)
    fit = fit_landmarks(MESH.V, target)
    morph = Morph.along(np.array(MESH.V), target, fit.deformation)
    e = MESH.edges
    l0 = np.linalg.norm(MESH.V[e[:, 0]] - MESH.V[e[:, 1]], axis=1)
    for t in (0.1, 0.3, 0.5, 0.7, 0.9, 1.0):
        P_t = morph.evaluate(t)
        lt = np.linalg.norm(P_t[e[:, 0]] - P_t[e[:, 1]], axis=1)
        np.testing.assert_allclose(lt, l0, rtol=1e-6)


def test_the_model_groups_combine_to_the_whole_fit() -> None:
    from embryo_viewer.core.warp.fit import MODEL_GROUPS, combine_model_groups, fit_model_group

    rng = np.random.default_rng(11)
    P = rng.normal(size=(9, 3)) * [0.4, 2.0, 0.4]
    Q = P @ np.diag([1.1, 0.9, 1.0]) + 0.3 * np.sin(P[:, [1]]) + rng.normal(0, 0.01, P.shape)
    whole = fit_landmarks(P, Q)
    groups = [fit_model_group(P, Q, None, g) for g in range(len(MODEL_GROUPS))]
    assert sorted(m for g in groups for m in g) == sorted(m for grp in MODEL_GROUPS for m in grp)
    parts = combine_model_groups(P, Q, None, groups)
    assert parts.order == whole.order
    assert parts.residuals == whole.residuals
    assert np.array_equal(parts.landmark_residuals, whole.landmark_residuals)


def test_a_limb_twisted_bent_and_turned_as_a_whole_is_recovered() -> None:
    """A limb twisted and bent in its own frame, then stretched and turned 77 degrees:
    the fit from every stage at rest reaches the landmarks exactly in the true order
    (the staged start alone ended 2.5% of the landmark radius short), and its path
    keeps closer to the true one than the linear path does."""
    from embryo_viewer.core.warp.landmarks import shape_sample
    from embryo_viewer.validation.known import _body, _spread, _truths

    truth = _truths()["turned, twisted first"]
    body = _body(3, 0.0)
    lm = body.V[_spread(body.V, 16)]
    fit = fit_landmarks(lm, truth.apply(lm, 1.0), shape=shape_sample(body.V))
    assert fit.residual_rms < 1e-6 * fit.scale
    assert fit.best.active == ("twist", "bend", "affine")
    V, H = body.V, truth.apply(body.V, 1.0)

    def off(path: object) -> float:
        return max(
            float(np.linalg.norm(path(t) - truth.apply(V, t), axis=1).mean())  # type: ignore[operator]
            for t in PATH_T
        )

    assert off(lambda t: fit.deformation.apply(V, t)) < 0.8 * off(lambda t: V + t * (H - V))


def test_a_frame_beyond_the_shape_or_beside_its_axis_is_counted() -> None:
    """A twist whose origin lies beyond the shape along its axis turns the whole shape
    (rigid motion the penalty would not see); a bend whose axis line runs beside the
    shape stretches it along the axis. Both are counted in the fit's residuals; a frame
    within the shape and on its axis costs nothing."""
    from embryo_viewer.core.warp.fit_problem import limits

    shape = np.c_[0.2 * np.cos(np.arange(40)), np.linspace(-2.0, 2.0, 40), np.zeros(40)]

    def extra(kind: str, origin: list) -> np.ndarray:
        p = np.r_[origin, [0.0, 0.0, 0.0], [0.3]][None]
        with_penalty = limits((kind,), p, shape, 4, penalty=0.01)[1][0]
        without = limits((kind,), p, shape, 4)[1][0]
        return with_penalty[len(without) :]

    assert np.all(extra("twist", [0.0, 0.5, 0.0]) < 1e-3)  # within the shape
    assert extra("twist", [0.0, 5.0, 0.0]).max() > 0.005  # 3 beyond its end
    assert np.all(extra("bend", [0.0, -2.0, 0.0]) < 1e-3)  # from its base, on its axis
    assert extra("bend", [1.0, -2.0, 0.0]).max() > 0.005  # its axis line beside it


@pytest.mark.parametrize("h", [0.05, 0.2, 0.6])
def test_landmarks_are_flat_within_a_tolerance_by_their_rms_distance_from_the_best_plane(
    h: float,
) -> None:
    # a saddle over a square: the best plane is z = 0 and every corner lies h from it,
    # turned and moved anywhere
    pts = np.array([[1, 1, h], [1, -1, -h], [-1, -1, h], [-1, 1, -h]], dtype=float)
    turn = rotvec_to_matrix(np.array([0.3, -1.1, 0.7]))
    pts = pts @ turn.T + np.array([5.0, -2.0, 3.0])
    assert flat_within(pts, 1.01 * h)
    assert not flat_within(pts, 0.99 * h)
