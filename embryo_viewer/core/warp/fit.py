"""Fitting the composite deformation W' to landmark pairs (METHOD.md §3 step 2, §4.4).

For each of the 6 orders of {affine, twist, bend}:

1. every deformation is initialised in turn on what the previous ones left:
   the affine by least squares (full and rigid variants), the twist and the
   bend from several starting axes (the principal axes of the landmarks), each
   judged after the best affine alignment when an affine stage still follows;
2. all parameters are refined jointly with ``scipy.optimize.least_squares`` to
   minimise the landmark residual at t = 1, plus a small penalty on the size
   of each deformation (so that among exact fits the simplest one wins). The
   affine centre is recomputed from the landmarks as they enter the affine
   stage at every evaluation (never frozen).

The order with the lowest RMS residual is kept; orders within a tie tolerance
of it are decided by the least total deformation (``Composite.magnitude``), so
that a pure bend is recovered as a bend, not as a rotation plus another bend.

All work is done in normalised coordinates (landmarks centred on the source
centroid and divided by their RMS radius) and converted back at the end.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from embryo_viewer.core.warp.deform import (
    Bend,
    Composite,
    Deformation,
    Frame,
    PolarAffine,
    Twist,
)
from embryo_viewer.core.warp.fit_problem import (
    PENALTY,
    Problem,
    affine_apply,
    split_params,
    stage_apply,
    stretch_matrix,
)
from embryo_viewer.core.warp.fit_starts import NFEV, neutral_init, staged_init
from embryo_viewer.core.warp.landmarks import (
    Normalised,
    normalise,
    validate_landmarks,
)
from embryo_viewer.errors import FitError

__all__ = [
    "KINDS",
    "ORDERS",
    "FitCancelled",
    "FitResult",
    "OrderFit",
    "fit_landmarks",
    "order_name",
    "validate_landmarks",
]

KINDS = ("affine", "twist", "bend")
ORDERS: tuple[tuple[str, ...], ...] = tuple(itertools.permutations(KINDS))

#: refine every sequence of two or three stages from all of them at rest too
#: (:func:`~embryo_viewer.core.warp.fit_starts.neutral_init`), not only from the
#: staged starts
REST_START = True

#: orders whose RMS is within max(TIE_REL * best, TIE_ABS * scale) of the best tie
TIE_REL = 0.5
TIE_ABS = 1e-6

ProgressFn = Callable[[int, int, str], None]


class FitCancelled(Exception):
    """Raised when the caller's ``should_stop`` returned True."""


def order_name(order: Sequence[str]) -> str:
    """``("affine", "twist", "bend") -> "affine-twist-bend"``."""
    return "-".join(order)


@dataclass(frozen=True, eq=False)
class OrderFit:
    """The fit of one order.

    Attributes:
        order: e.g. ``("bend", "affine", "twist")``.
        deformation: the fitted W' or None when the order is invalid.
        rms: RMS landmark residual at t = 1, model units.
        magnitude: total deformation size plus the landmarks' mean path length,
            both dimensionless (relative to the landmarks' RMS radius).
        valid: False when the fit is unusable (e.g. affine det <= 0).
        message: why it is invalid ('' when valid).
        active: the stages that are not the identity, in order.
    """

    order: tuple[str, ...]
    deformation: Composite | None
    rms: float
    magnitude: float
    valid: bool
    message: str = ""
    active: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.active:
            object.__setattr__(self, "active", tuple(self.order))

    @property
    def name(self) -> str:
        return order_name(self.order)


@dataclass(frozen=True, eq=False)
class FitResult:
    """All orders and the chosen one.

    Attributes:
        best: the chosen order's fit.
        fits: the fits of every order tried, in :data:`ORDERS` order.
        scale: RMS radius of the source landmarks (model units).
        landmark_residuals: (k,) float64 distances |W'(1) p_i - p'_i| for the best fit.
        models: the fit of every sequence fitted (the 6 orders and the shorter ones),
            the candidates of the trajectory's choice
            (:func:`~embryo_viewer.core.morph.choice.choose_trajectory`).
    """

    best: OrderFit
    fits: tuple[OrderFit, ...]
    scale: float
    landmark_residuals: np.ndarray
    models: tuple[OrderFit, ...] = ()

    @property
    def order(self) -> tuple[str, ...]:
        return self.best.order

    @property
    def deformation(self) -> Composite:
        assert self.best.deformation is not None
        return self.best.deformation

    @property
    def residual_rms(self) -> float:
        return self.best.rms

    @property
    def residuals(self) -> dict[str, float]:
        """RMS residual of every order by name (``inf`` for an invalid order)."""
        return {f.name: (f.rms if f.valid else float("inf")) for f in self.fits}


# --------------------------------------------------------------------------- validation


def _short_way(rotvec: np.ndarray) -> np.ndarray:
    """The rotation vector (3,) of the same rotation with its angle within pi: the
    affine's rotation is interpolated by its angle, and the fit leaves the angle free
    (rigid motion is not penalised), so that the same end is not reached the long
    way round."""
    angle = float(np.linalg.norm(rotvec))
    if angle <= np.pi:
        return rotvec
    return rotvec * (1.0 - 2.0 * np.pi * np.ceil((angle - np.pi) / (2.0 * np.pi)) / angle)


def _to_world(
    order: Sequence[str], params: np.ndarray, x: np.ndarray, mean: np.ndarray, scale: float
) -> Composite:
    """Build world-unit deformations from normalised parameters (may raise FitError)."""
    steps: list[Deformation] = []
    cur = x[None]
    for kind, p in zip(order, split_params(order, params[None]), strict=True):
        if kind == "affine":
            nxt, centre = affine_apply(p, cur)
            stretch = stretch_matrix(p)[0]
            steps.append(
                PolarAffine(
                    mean + scale * centre[0], scale * p[0, :3], _short_way(p[0, 3:6]), stretch
                )
            )
        elif kind == "twist":
            nxt = stage_apply(kind, p, cur)
            steps.append(Twist(Frame(mean + scale * p[0, :3], p[0, 3:6]), p[0, 6] / scale))
        else:
            nxt = stage_apply(kind, p, cur)
            steps.append(Bend(Frame(mean + scale * p[0, :3], p[0, 3:6]), p[0, 6] / scale))
        cur = nxt
    return Composite(tuple(steps))


def _fit_model(
    model: tuple[str, ...],
    x: np.ndarray,
    y: np.ndarray,
    mean: np.ndarray,
    scale: float,
    src: np.ndarray,
    dst: np.ndarray,
    shape: np.ndarray,
    cache: dict[tuple[Any, ...], np.ndarray] | None = None,
) -> OrderFit:
    """Fit one sequence of 1 to 3 stages (normalised x -> y, within the limits over
    the normalised ``shape`` (m, 3)); report in world units."""
    prob = Problem(model, x, y, PENALTY, shape=shape)
    best_p, best_cost = None, np.inf
    # the rigid variant of the affine start leaves more to the twist and the bend;
    # it only makes a difference when the affine stage comes first
    variants = (False, True) if model[0] == "affine" and len(model) > 1 else (False,)
    starts = [
        staged_init(model, x, y, rigid_affine=rigid, shape=shape, cache=cache) for rigid in variants
    ]
    if REST_START and len(model) > 1:  # a single stage's starts include its rest
        starts.append(neutral_init(model, x, y))
    for p0 in starts:
        p = prob.solve(p0, max_nfev=NFEV["joint"])
        cost = float(np.sum(prob.fun(p) ** 2))
        if cost < best_cost:
            best_p, best_cost = p, cost
    assert best_p is not None
    # polish: a much weaker penalty removes its bias on the residual
    polish = Problem(model, x, y, PENALTY * 1e-3, shape=shape)
    best_p = polish.solve(best_p, max_nfev=NFEV["polish"])
    try:
        comp = _to_world(model, best_p, x, mean, scale)
    except FitError as exc:
        return OrderFit(model, None, float("inf"), float("inf"), False, str(exc))
    res = comp.apply(src, 1.0) - dst
    rms = float(np.sqrt(np.mean(np.sum(res * res, axis=1))))
    return OrderFit(model, comp, rms, comp.magnitude(scale) + _motion(comp, src, scale), True)


def _motion(comp: Composite, points: np.ndarray, scale: float, steps: int = 16) -> float:
    """Mean path length of ``points`` (k, 3) under ``comp`` for t in [0, 1], over ``scale``.

    Exact fits of the same end can travel very different paths (a bend about
    a far-away frame swept back by the affine); this term prefers the short one.
    """
    path = np.stack([comp.apply(points, k / steps) for k in range(steps + 1)])
    return float(np.mean(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=2), axis=0)) / scale)


def _identity(kind: str) -> PolarAffine | Twist | Bend:
    if kind == "affine":
        return PolarAffine.identity()
    frame = Frame(np.zeros(3), np.zeros(3))
    return Twist(frame, 0.0) if kind == "twist" else Bend(frame, 0.0)


def _embed(fit: OrderFit, order: tuple[str, ...]) -> OrderFit:
    """A fit of a sub-sequence of ``order`` as a fit of ``order`` (identity elsewhere)."""
    if fit.deformation is None:
        return OrderFit(order, None, fit.rms, fit.magnitude, False, fit.message, fit.active)
    by_kind = {step.kind: step for step in fit.deformation.steps}
    steps = tuple(by_kind.get(kind) or _identity(kind) for kind in order)
    return OrderFit(order, Composite(steps), fit.rms, fit.magnitude, True, "", fit.order)


def _is_subsequence(model: tuple[str, ...], order: tuple[str, ...]) -> bool:
    it = iter(order)
    return all(kind in it for kind in model)


def _choose(fits: Sequence[OrderFit], scale: float) -> OrderFit | None:
    """Lowest RMS; within the tie tolerance, least deformation (plus the landmarks'
    path), then fewest active stages.

    Least deformation first: with principal stretches free up to 10x, a single affine
    can come within the band by stretching hard (on the bundled 18 -> 23 limb: RMS
    0.051, deformation 2.8) where a bend with a twist bends (RMS 0.043, 1.9)."""
    valid = [f for f in fits if f.valid]
    if not valid:
        return None
    best_rms = min(f.rms for f in valid)
    tol = max(TIE_REL * best_rms, TIE_ABS * scale)
    tied = [f for f in valid if f.rms <= best_rms + tol]
    return min(tied, key=lambda f: (f.magnitude, len(f.active), f.rms))


#: every sequence of distinct stages, shortest first: the sub-models of the 6 orders
MODELS: tuple[tuple[str, ...], ...] = tuple(
    m for n in (1, 2, 3) for m in itertools.permutations(KINDS, n)
)


def _fit_models(
    lm: Normalised,
    models: Sequence[tuple[str, ...]],
    progress: Callable[[tuple[str, ...]], None] | None = None,
    should_stop: Callable[[], bool] | None = None,
) -> dict[tuple[str, ...], OrderFit]:
    """Fit ``models`` (shortest first); a model with an exact shorter one inside it
    is skipped: it could at best tie with it, and ties go to the shorter one."""
    model_fits: dict[tuple[str, ...], OrderFit] = {}
    cache: dict[tuple[Any, ...], np.ndarray] = {}
    exact = TIE_ABS * lm.scale
    for model in models:
        if should_stop is not None and should_stop():
            raise FitCancelled()
        if not any(
            len(m) < len(model) and f.valid and f.rms <= exact and _is_subsequence(m, model)
            for m, f in model_fits.items()
        ):
            model_fits[model] = _fit_model(
                model, lm.x, lm.y, lm.mean, lm.scale, lm.src, lm.dst, lm.shape, cache
            )
        if progress is not None:
            progress(model)
    return model_fits


def _combine(lm: Normalised, model_fits: dict[tuple[str, ...], OrderFit]) -> FitResult:
    """The fit of every order from the fits of its sub-models, and the best order."""
    fits = []
    for order in ORDERS:
        candidates = [_embed(f, order) for m, f in model_fits.items() if _is_subsequence(m, order)]
        chosen = _choose(candidates, lm.scale)
        assert chosen is not None or order in model_fits
        fits.append(chosen if chosen is not None else _embed(model_fits[order], order))
    best = _choose(fits, lm.scale)
    if best is None:
        raise FitError(fits[0].message)
    assert best.deformation is not None
    res = best.deformation.apply(lm.src, 1.0) - lm.dst
    models = tuple(f for m, f in sorted(model_fits.items(), key=lambda kv: MODELS.index(kv[0])))
    return FitResult(best, tuple(fits), lm.scale, np.sqrt(np.sum(res * res, axis=1)), models)


def fit_landmarks(
    source: np.ndarray,
    target: np.ndarray,
    names: Sequence[str] | None = None,
    progress: ProgressFn | None = None,
    should_stop: Callable[[], bool] | None = None,
    shape: np.ndarray | None = None,
) -> FitResult:
    """Fit W' to landmark pairs in every order and keep the best.

    Each of the 6 orders is fitted in full; a fit in which some stages are the
    identity (one of the 9 shorter sequences, fitted on their own) counts as a
    fit of every order that contains it, and wins within the tie tolerance
    because it is simpler. Reported per order: the best of these.

    Args:
        source: (k, 3) float64 landmark positions on the source, k >= 4.
        target: (k, 3) float64 corresponding positions on the target.
        names: k landmark names for error messages.
        progress: called as ``progress(done, total, message)`` after each model.
        should_stop: polled between models; True raises :class:`FitCancelled`.
        shape: (m, 3) float64 points standing for the mesh (:func:`shape_sample`): a
            bend's and a twist's limits hold over them too, not only at the landmarks.

    Raises:
        FitError: bad landmarks (see :func:`validate_landmarks`) or no order
            with a valid affine part (det <= 0 everywhere).
    """
    lm = normalise(source, target, names, shape)
    count = [0]

    def report(model: tuple[str, ...]) -> None:
        count[0] += 1
        if progress is not None:
            progress(count[0], len(MODELS), order_name(model))

    return _combine(lm, _fit_models(lm, MODELS, report, should_stop))


#: the models by their first stage: independent pieces of :func:`fit_landmarks`
#: (a stage's start is shared only between models with the same stages before it)
MODEL_GROUPS: tuple[tuple[tuple[str, ...], ...], ...] = tuple(
    tuple(m for m in MODELS if m[0] == kind) for kind in KINDS
)


def fit_model_group(
    source: np.ndarray,
    target: np.ndarray,
    names: Sequence[str] | None,
    group: int,
    shape: np.ndarray | None = None,
) -> dict[tuple[str, ...], OrderFit]:
    """The fits of the models of ``MODEL_GROUPS[group]``, for :func:`combine_model_groups`.

    ``fit_landmarks`` split in independent parts (to run on several processes);
    the combined result is the same as ``fit_landmarks``'s.
    """
    return _fit_models(normalise(source, target, names, shape), MODEL_GROUPS[group])


def combine_model_groups(
    source: np.ndarray,
    target: np.ndarray,
    names: Sequence[str] | None,
    groups: Sequence[dict[tuple[str, ...], OrderFit]],
) -> FitResult:
    """The :class:`FitResult` of the fits of all of :data:`MODEL_GROUPS`."""
    merged: dict[tuple[str, ...], OrderFit] = {}
    for g in groups:
        merged.update(g)
    return _combine(normalise(source, target, names), merged)
