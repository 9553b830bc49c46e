"""One forward model: the fit's batched kernels, ``apply`` and the fast evaluator agree,
and every basic deformation has an exact closed-form inverse."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.core.warp import fit as fitmod
from embryo_viewer.core.warp import fit_problem
from embryo_viewer.core.warp.basic import bend_xy, bend_xy_inverse
from embryo_viewer.core.warp.deform import Bend, Composite, Frame, PolarAffine, Twist
from embryo_viewer.core.warp.warp_eval import WarpEvaluator

RNG = np.random.default_rng(11)
POINTS = RNG.normal(size=(200, 3))


def _params(order: tuple[str, ...]) -> np.ndarray:
    out = []
    for kind in order:
        if kind == "affine":
            out.append(
                np.r_[
                    RNG.normal(size=3) * 0.3,
                    RNG.normal(size=3) * 0.4,
                    RNG.normal(size=3),
                    RNG.uniform(-1.0, 1.5, size=3),
                ]
            )
        else:
            out.append(np.r_[RNG.normal(size=3) * 0.2, RNG.normal(size=3), [0.3]])
    return np.concatenate(out)


@pytest.mark.parametrize("order", fitmod.ORDERS)
def test_fit_kernels_apply_and_evaluator_agree(order: tuple[str, ...]) -> None:
    params = _params(order)
    lm = POINTS[:20]
    # the fit's forward model (landmarks first: the affine centre is their mean)
    fitted = fit_problem.limits(order, params[None], POINTS, len(lm))[0][0]
    comp = fitmod._to_world(order, params, lm, np.zeros(3), 1.0)
    np.testing.assert_allclose(comp.apply(lm, 1.0), fitted, atol=1e-12)
    ev = WarpEvaluator(comp, POINTS)
    for t in (0.0, 0.3, 0.77, 1.0):
        np.testing.assert_allclose(ev(t), comp.apply(POINTS, t), atol=1e-12)
        np.testing.assert_allclose(ev(t, POINTS[::-1]), comp.apply(POINTS[::-1], t), atol=1e-12)


@pytest.mark.parametrize("order", fitmod.ORDERS)
def test_the_evaluators_frames_are_its_calls_at_each_t(order: tuple[str, ...]) -> None:
    """The criterion's batched evaluation (all t at once) gives each t's positions."""
    comp = fitmod._to_world(order, _params(order), POINTS[:20], np.zeros(3), 1.0)
    ev = WarpEvaluator(comp, POINTS)
    ts = np.array([0.0, 0.1, 0.5, 0.93, 1.0])
    frames = ev.frames(ts)
    moved = np.stack([POINTS + 0.1 * k for k in range(len(ts))])
    along = ev.frames(ts, moved)
    for i, t in enumerate(ts):
        np.testing.assert_allclose(frames[i], comp.apply(POINTS, t), atol=1e-12)
        np.testing.assert_allclose(along[i], comp.apply(moved[i], t), atol=1e-12)


def test_bend_kernel_is_the_papers_formula_and_exact_at_zero() -> None:
    x, y = POINTS[:, 0], POINTS[:, 1]
    k = 0.4
    r = 1.0 / k
    px = r + (x - r) * np.cos(y / r)
    py = -(x - r) * np.sin(y / r)
    bx, by = bend_xy(x, y, k)
    np.testing.assert_allclose(bx, px, atol=1e-12)
    np.testing.assert_allclose(by, py, atol=1e-12)
    zx, zy = bend_xy(x, y, 0.0)
    assert np.array_equal(zx, x) and np.array_equal(zy, y)
    # no cancellation as k -> 0: the first-order term k y^2 / 2
    tx, _ = bend_xy(x, y, 1e-9)
    np.testing.assert_allclose(tx - x, 0.5e-9 * y * y, rtol=1e-6, atol=1e-15)


@pytest.mark.parametrize("k", [1e-12, 1e-5, 0.3, -0.45, 1.0])
def test_bend_inverse(k: float) -> None:
    pts = POINTS * 0.5
    # the inverse's domain: the near side of the axis, less than half a turn
    pts = pts[(1.0 - k * pts[:, 0] > 0.05) & (np.abs(k * pts[:, 1]) < 3.0)]
    x, y = pts[:, 0], pts[:, 1]
    bx, by = bend_xy(x, y, k)
    ix, iy = bend_xy_inverse(bx, by, k)
    np.testing.assert_allclose(ix, x, atol=1e-12)
    np.testing.assert_allclose(iy, y, atol=1e-12)


DEFORMATIONS = [
    PolarAffine(
        [0.1, 0.2, 0.0],
        [0.5, -0.3, 0.2],
        [0.3, 0.8, -0.2],
        np.array([[3.0, 0.4, 0.0], [0.4, 0.6, 0.1], [0.0, 0.1, 1.5]]),
    ),
    Twist(Frame([0.1, 0.0, 0.3], [0.2, -0.4, 0.1]), 0.9),
    Bend(Frame([0.0, 0.5, -0.1], [0.0, 0.3, 0.2]), 0.35),
]


@pytest.mark.parametrize("dfm", [*DEFORMATIONS, Composite(tuple(DEFORMATIONS))])
def test_invert_undoes_apply_on_the_whole_path(dfm: object) -> None:
    pts = POINTS * 0.25  # inside the bend's domain after the other steps
    for t in (0.0, 0.25, 0.6, 1.0):
        moved = dfm.apply(pts, t)  # type: ignore[attr-defined]
        np.testing.assert_allclose(dfm.invert(moved, t), pts, atol=1e-11)  # type: ignore[attr-defined]


def test_principal_stretches_are_bounded_as_principal_stretches() -> None:
    lo, hi = fit_problem.Problem(("affine",), POINTS[:8], POINTS[:8], 0.0).bounds()
    p = np.clip(np.r_[np.zeros(6), RNG.normal(size=3), [5.0, -5.0, 0.0]], lo, hi)
    stretch = fit_problem.stretch_matrix(p[None])[0]
    eig = np.linalg.eigvalsh(stretch)
    np.testing.assert_allclose(eig, sorted([10.0, 0.1, 1.0]), rtol=1e-12)
