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

import numpy as np
from scipy.linalg import polar
from scipy.optimize import least_squares

from embryo_viewer.core.geometry.rotations import frame_with_axes, matrix_to_rotvec
from embryo_viewer.core.warp.basic import bend_xy, rodrigues, twist_xz
from embryo_viewer.core.warp.deform import Bend, Composite, Frame, PolarAffine, Twist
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
_NPARAM = {"affine": 12, "twist": 7, "bend": 7}

#: weight of the deformation-size penalty relative to the (normalised) residual
PENALTY = 1e-2
#: iteration limits: starts of one stage, joint refinement, polish
NFEV = {"start": 8, "start_best": 30, "joint": 100, "polish": 30}
#: bound on |theta| r and |k| r (r: the landmarks' RMS radius): about 46 degrees of twist or
#: bend per landmark radius. Beyond it a basic deformation no longer describes growth between
#: stages; unbounded fits were seen to trade a strong twist against a strong bend for a small
#: gain in residual, with a wild path.
MAX_RATE = 0.8
#: bounds on the affine's principal stretches (the eigenvalues of S), as principal
#: stretches: real growth between stages stretches an axis 3-10x; beyond these a
#: direction the landmarks leave unconstrained would be squashed or blown up.
STRETCH_RANGE = (0.1, 10.0)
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
            (:func:`~embryo_viewer.core.morph.trajectory.choose_trajectory`).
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


def validate_landmarks(
    source: np.ndarray, target: np.ndarray, names: Sequence[str] | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Check landmark pairs and return them as (k, 3) float64 arrays.

    Raises:
        FitError: wrong shapes, non-finite values, fewer than 4 pairs,
            duplicate landmarks, or all landmarks in one plane.
    """
    src = np.asarray(source, dtype=np.float64)
    dst = np.asarray(target, dtype=np.float64)
    if src.ndim != 2 or src.shape[1] != 3 or dst.shape != src.shape:
        raise FitError(
            f"landmarks must be two (k, 3) arrays of the same shape, got {src.shape} and "
            f"{dst.shape}"
        )
    k = src.shape[0]
    labels = list(names) if names is not None else [f"#{i + 1}" for i in range(k)]
    if k < 4:
        raise FitError(f"need at least 4 landmark pairs to fit a deformation, got {k}")
    for side, pts in (("source", src), ("target", dst)):
        bad = np.flatnonzero(~np.isfinite(pts).all(axis=1))
        if bad.size:
            raise FitError(f"landmark {labels[bad[0]]!r} has a non-finite {side} position")
        extent = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
        diff = pts[:, None, :] - pts[None, :, :]
        dist = np.sqrt(np.einsum("ijk,ijk->ij", diff, diff))
        dist[np.tril_indices(k)] = np.inf
        i, j = np.unravel_index(int(np.argmin(dist)), dist.shape)
        if dist[i, j] <= 1e-9 * max(extent, 1e-300):
            raise FitError(
                f"landmarks {labels[i]!r} and {labels[j]!r} coincide on the {side}; "
                "remove one or move it"
            )
        sv = np.linalg.svd(pts - pts.mean(axis=0), compute_uv=False)
        if sv[2] <= 1e-6 * sv[0]:
            raise FitError(
                f"the {k} {side} landmarks lie in one plane (or on one line); at least 4 "
                "must not be coplanar to fit a 3D deformation"
            )
    return src, dst


# --------------------------------------------------------------------------- forward model
#
# The forward model is batched over parameter sets: ``p`` is (B, n_params) and
# points are (B, k, 3), so that a finite-difference Jacobian is one call.


# affine parameters: translation d (3), rotation vector q (3) of Q, rotation vector u (3)
# of the stretch's principal axes U, log principal stretches l (3):
# L = Q S, S = U diag(exp(l)) U^T. Bounds on l are bounds on the principal stretches.


def _stretch(p: np.ndarray) -> np.ndarray:
    """p (B, 12) -> S (B, 3, 3) = U diag(exp(l)) U^T."""
    u = rodrigues(p[:, 6:9])
    return (u * np.exp(p[:, 9:12])[:, None, :]) @ u.transpose(0, 2, 1)


def _affine_linear(p: np.ndarray) -> np.ndarray:
    """p (B, 12) -> L (B, 3, 3) = rot(q) S."""
    return rodrigues(p[:, 3:6]) @ _stretch(p)


def _affine_apply(
    p: np.ndarray, x: np.ndarray, k: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """p (B, 12), x (B, n, 3) -> (B, n, 3), centres (B, 3): the centre is the mean of
    the first ``k`` points (the landmarks; all when None)."""
    centre = x[:, :k].mean(axis=1)
    lin = _affine_linear(p)
    xc = x - centre[:, None, :]
    out = xc @ lin.transpose(0, 2, 1) + (centre + p[:, :3])[:, None, :]
    return out, centre


def _local(p: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    m = rodrigues(p[:, 3:6])
    return (x - p[:, None, :3]) @ m, m


def _world(loc: np.ndarray, m: np.ndarray, p: np.ndarray) -> np.ndarray:
    return loc @ m.transpose(0, 2, 1) + p[:, None, :3]


def _twist_local(p: np.ndarray, loc: np.ndarray, m: np.ndarray) -> np.ndarray:
    out = loc.copy()
    out[..., 0], out[..., 2] = twist_xz(loc[..., 0], loc[..., 1], loc[..., 2], p[:, 6:7])
    return _world(out, m, p)


def _bend_local(p: np.ndarray, loc: np.ndarray, m: np.ndarray) -> np.ndarray:
    """The bend of points given in its frame: ``loc`` (B, n, 3), ``m`` (B, 3, 3)."""
    out = loc.copy()
    out[..., 0], out[..., 1] = bend_xy(loc[..., 0], loc[..., 1], p[:, 6:7])
    return _world(out, m, p)


def _stage_apply(kind: str, p: np.ndarray, x: np.ndarray, k: int | None = None) -> np.ndarray:
    if kind == "affine":
        return _affine_apply(p, x, k)[0]
    if kind == "twist":
        return _twist_local(p, *_local(p, x))
    return _bend_local(p, *_local(p, x))


def _penalty_groups(order: Sequence[str]) -> list[tuple[np.ndarray, np.ndarray]]:
    """Groups of penalised parameters as (indices, weights).

    Affine: the rotation vector, and the log principal stretches; twist: theta;
    bend: k. The translation is motion, not deformation; the rigid frames and the
    stretch's axes are free.
    """
    groups, i = [], 0
    for kind in order:
        if kind == "affine":
            groups.append((np.arange(i + 3, i + 6), np.ones(3)))
            groups.append((np.arange(i + 9, i + 12), np.ones(3)))
        else:
            groups.append((np.array([i + 6]), np.ones(1)))
        i += _NPARAM[kind]
    return groups


#: smoothing of the group-L1 penalty near zero (normalised units)
_DELTA = 1e-3


def _split(order: Sequence[str], params: np.ndarray) -> list[np.ndarray]:
    """Split (B, n) or (n,) parameters into per-stage blocks."""
    out, i = [], 0
    for kind in order:
        out.append(params[..., i : i + _NPARAM[kind]])
        i += _NPARAM[kind]
    return out


#: a bend keeps every point of the shape (the mesh's sample and the landmarks) within
#: |k x_local| <= BEND_LIMIT of its axis line, on both sides: the bend's own stretch
#: along the axis, 1 - k x, stays within [0.4, 1.6] (at k x = 1 the surface would fold
#: through the axis; far on the other side a bend acts as a large stretch, which is
#: the affine's to give)
BEND_LIMIT = 0.6
#: a bend or a twist sweeps at most this angle (radians) over the shape's extent
#: along its axis
MAX_SWEEP = np.pi
FOLD_WEIGHT = 10.0


def _limits(
    order: Sequence[str], params: np.ndarray, x: np.ndarray, k: int
) -> tuple[np.ndarray, np.ndarray]:
    """params (B, n), x (k + m, 3) landmarks then shape sample -> (B, k, 3) landmarks
    after all stages at t = 1, and (B, f) residuals that grow when a bend or a twist
    leaves its limits over the shape (:data:`BEND_LIMIT`, :data:`MAX_SWEEP`)."""
    cur = np.broadcast_to(x, (len(params), *x.shape))
    limits = []
    for kind, p in zip(order, _split(order, params), strict=True):
        if kind == "affine":
            cur = _affine_apply(p, cur, k)[0]
            continue
        loc, m = _local(p, cur)
        rate = p[:, 6:7]
        span = loc[..., 1].max(axis=1, keepdims=True) - loc[..., 1].min(axis=1, keepdims=True)
        limits.append(FOLD_WEIGHT * np.maximum(np.abs(rate) * span - MAX_SWEEP, 0.0))
        if kind == "bend":  # the limits and the bend from one change of frame
            kx = rate * loc[..., 0]
            limits.append(FOLD_WEIGHT * np.maximum(np.abs(kx) - BEND_LIMIT, 0.0))
            cur = _bend_local(p, loc, m)
        else:
            cur = _twist_local(p, loc, m)
    empty = np.zeros((len(params), 0))
    return cur[:, :k], np.concatenate(limits, axis=1) if limits else empty


class _Problem:
    """Landmark residual plus penalty for one order, with a batched Jacobian."""

    def __init__(
        self,
        order: Sequence[str],
        x: np.ndarray,
        y: np.ndarray,
        penalty: float,
        align: bool = False,
        shape: np.ndarray | None = None,
    ) -> None:
        self.order = tuple(order)
        self.x, self.y = x, y
        self.k = len(x)
        self.pts = x if shape is None or len(shape) == 0 else np.concatenate([x, shape])
        self.penalty = penalty
        self.align = align
        self.groups = _penalty_groups(self.order)
        self.n = sum(_NPARAM[k] for k in self.order)

    def _landmark_residual(self, params: np.ndarray) -> np.ndarray:
        z, folds = _limits(self.order, params, self.pts, self.k)  # (B, k, 3), (B, f)
        if self.align:  # residual after the best affine map (for staged inits)
            a = np.concatenate([z, np.ones((*z.shape[:2], 1))], axis=2)
            sol = np.linalg.lstsq(a[0], self.y, rcond=None)[0] if len(a) == 1 else None
            if sol is not None:
                return np.concatenate([(a[0] @ sol - self.y).reshape(1, -1), folds], axis=1)
            out = np.empty((len(a), z.shape[1] * 3))
            pinv = np.linalg.pinv(a)
            fit = a @ (pinv @ self.y)
            out[:] = (fit - self.y).reshape(len(a), -1)
            return np.concatenate([out, folds], axis=1)
        return np.concatenate([(z - self.y).reshape(len(params), -1), folds], axis=1)

    def fun(self, p: np.ndarray) -> np.ndarray:
        r = self._landmark_residual(p[None])[0]
        return np.concatenate([r, self._penalty_residual(p)])

    def _penalty_residual(self, p: np.ndarray) -> np.ndarray:
        """One residual per group; their squares sum to about 2 penalty^2 sum |g|.

        A (smoothed) group-L1 penalty: among exact fits it prefers the one with
        fewer and smaller deformations, not a spread of small ones.
        """
        out = np.empty(len(self.groups))
        for j, (idx, w) in enumerate(self.groups):
            norm = np.sqrt(np.sum((w * p[idx]) ** 2) + _DELTA**2)
            out[j] = self.penalty * np.sqrt(2.0 * (norm - _DELTA))
        return out

    def _penalty_jac(self, p: np.ndarray) -> np.ndarray:
        jp = np.zeros((len(self.groups), self.n))
        for j, (idx, w) in enumerate(self.groups):
            g = w * p[idx]
            norm = np.sqrt(np.sum(g * g) + _DELTA**2)
            f = 2.0 * (norm - _DELTA)
            if f <= 0.0:
                continue
            jp[j, idx] = self.penalty * w * g / (np.sqrt(f) * norm)
        return jp

    def jac(self, p: np.ndarray) -> np.ndarray:
        h = 1e-7 * np.maximum(1.0, np.abs(p))
        batch = np.repeat(p[None], self.n + 1, axis=0)
        batch[1:][np.diag_indices(self.n)] += h
        r = self._landmark_residual(batch)
        jl = ((r[1:] - r[0]) / h[:, None]).T
        return np.vstack([jl, self._penalty_jac(p)])

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Twist rate and curvature within +-MAX_RATE (normalised units), the affine's
        principal stretches within :data:`STRETCH_RANGE`; the rest free."""
        lo, hi = np.full(self.n, -np.inf), np.full(self.n, np.inf)
        i = 0
        for kind in self.order:
            if kind != "affine":
                lo[i + 6], hi[i + 6] = -MAX_RATE, MAX_RATE
            else:
                lo[i + 9 : i + 12], hi[i + 9 : i + 12] = np.log(STRETCH_RANGE)
            i += _NPARAM[kind]
        return lo, hi

    def solve(self, p0: np.ndarray, max_nfev: int = 100, tol: float = 1e-10) -> np.ndarray:
        """Unbounded least squares; again within the rate bounds if the solution leaves them."""
        lo, hi = self.bounds()
        kw = {
            "jac": self.jac,
            "method": "trf",
            "max_nfev": max_nfev,
            "xtol": tol,
            "ftol": tol,
            "gtol": tol,
        }
        x = least_squares(self.fun, p0, **kw).x
        if np.all((x >= lo) & (x <= hi)):
            return x
        start = np.clip(x, lo + 1e-9, hi - 1e-9)
        return least_squares(self.fun, start, bounds=(lo, hi), **kw).x


def _best_affine(x: np.ndarray, y: np.ndarray, rigid: bool) -> np.ndarray:
    """Affine stage parameters mapping x (k, 3) to y (k, 3) by least squares.

    ``rigid`` fits a rotation only (Kabsch); a full fit with det <= 0 falls
    back to it (the joint refinement and the final check judge the result).
    """
    cx, cy = x.mean(axis=0), y.mean(axis=0)
    xc, yc = x - cx, y - cy
    lin = None
    if not rigid:
        sol, *_ = np.linalg.lstsq(xc, yc, rcond=None)
        if np.linalg.det(sol) > 0:
            lin = sol.T
    if lin is None:
        u, _, vt = np.linalg.svd(xc.T @ yc)
        d = np.sign(np.linalg.det(u @ vt)) or 1.0
        lin = (u @ np.diag([1.0, 1.0, d]) @ vt).T
    q, stretch = polar(lin, side="right")
    w, u = np.linalg.eigh(stretch)
    if np.linalg.det(u) < 0:
        u[:, 0] = -u[:, 0]
    logs = np.log(np.clip(w, *STRETCH_RANGE))
    return np.concatenate([cy - cx, matrix_to_rotvec(q), matrix_to_rotvec(u), logs])


def _init_nonlinear(
    kind: str, x: np.ndarray, y: np.ndarray, align: bool, shape: np.ndarray
) -> np.ndarray:
    """Best starting parameters for a twist or bend stage from several axes."""
    centre = x.mean(axis=0)
    _, _, axes = np.linalg.svd(x - centre)  # principal directions, rows
    frames = []
    for i in range(3):
        if kind == "twist":
            frames.append(frame_with_axes(axes[i]))
        else:
            frames.extend(frame_with_axes(axes[i], axes[j]) for j in range(3) if j != i)
    prob = _Problem((kind,), x, y, PENALTY, align=align, shape=shape)
    best, best_cost = None, np.inf
    # a few iterations from every start, then the best start is followed further
    for rv in frames:
        p = prob.solve(np.concatenate([centre, rv, [0.0]]), max_nfev=NFEV["start"], tol=1e-8)
        cost = float(np.sum(prob.fun(p) ** 2))
        if cost < best_cost:
            best, best_cost = p, cost
    assert best is not None
    return prob.solve(best, max_nfev=NFEV["start_best"], tol=1e-8)


def _staged_init(
    order: Sequence[str],
    x: np.ndarray,
    y: np.ndarray,
    rigid_affine: bool,
    shape: np.ndarray,
    cache: dict[tuple, np.ndarray] | None = None,
) -> np.ndarray:
    """Parameters for each stage, each fitted on what the previous ones left.

    ``cache`` shares the start of a stage between models with the same
    stages before it (the same input) and the same need for alignment.
    """
    params: list[np.ndarray] = []
    k = len(x)
    cur = np.concatenate([x, shape])
    for pos, kind in enumerate(order):
        if kind == "affine":
            p = _best_affine(cur[:k], y, rigid=rigid_affine)
        else:
            align = "affine" in order[pos + 1 :]
            key = (tuple(order[: pos + 1]), align, rigid_affine and "affine" in order[:pos])
            if cache is not None and key in cache:
                p = cache[key]
            else:
                p = _init_nonlinear(kind, cur[:k], y, align=align, shape=cur[k:])
                if cache is not None:
                    cache[key] = p
        params.append(p)
        cur = _stage_apply(kind, p[None], cur[None], k)[0]
    return np.concatenate(params)


def _to_world(
    order: Sequence[str], params: np.ndarray, x: np.ndarray, mean: np.ndarray, scale: float
) -> Composite:
    """Build world-unit deformations from normalised parameters (may raise FitError)."""
    steps = []
    cur = x[None]
    for kind, p in zip(order, _split(order, params[None]), strict=True):
        if kind == "affine":
            nxt, centre = _affine_apply(p, cur)
            stretch = _stretch(p)[0]
            steps.append(
                PolarAffine(mean + scale * centre[0], scale * p[0, :3], p[0, 3:6], stretch)
            )
        elif kind == "twist":
            nxt = _stage_apply(kind, p, cur)
            steps.append(Twist(Frame(mean + scale * p[0, :3], p[0, 3:6]), p[0, 6] / scale))
        else:
            nxt = _stage_apply(kind, p, cur)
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
    cache: dict[tuple, np.ndarray] | None = None,
) -> OrderFit:
    """Fit one sequence of 1 to 3 stages (normalised x -> y, within the limits over
    the normalised ``shape`` (m, 3)); report in world units."""
    prob = _Problem(model, x, y, PENALTY, shape=shape)
    best_p, best_cost = None, np.inf
    # the rigid variant of the affine start leaves more to the twist and the bend;
    # it only makes a difference when the affine stage comes first
    variants = (False, True) if model[0] == "affine" and len(model) > 1 else (False,)
    for rigid in variants:
        p0 = _staged_init(model, x, y, rigid_affine=rigid, shape=shape, cache=cache)
        p = prob.solve(p0, max_nfev=NFEV["joint"])
        cost = float(np.sum(prob.fun(p) ** 2))
        if cost < best_cost:
            best_p, best_cost = p, cost
    assert best_p is not None
    # polish: a much weaker penalty removes its bias on the residual
    polish = _Problem(model, x, y, PENALTY * 1e-3, shape=shape)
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


def _check_orientation(x: np.ndarray, y: np.ndarray) -> None:
    """The least-squares affine map of the landmarks must keep orientation.

    Raises:
        FitError: its det <= 0: the target landmarks are a mirror image of the
            source ones (or swapped between sides), which no growth explains.
    """
    sol, *_ = np.linalg.lstsq(x - x.mean(axis=0), y - y.mean(axis=0), rcond=None)
    det = float(np.linalg.det(sol))
    if det <= 0.0:
        raise FitError(
            f"the fitted affine part has det = {det:.3g} <= 0: the target landmarks are a "
            "mirror image of the source ones; check for left/right landmarks swapped between "
            "source and target"
        )


#: every sequence of distinct stages, shortest first: the sub-models of the 6 orders
MODELS: tuple[tuple[str, ...], ...] = tuple(
    m for n in (1, 2, 3) for m in itertools.permutations(KINDS, n)
)


@dataclass(frozen=True)
class _Normalised:
    """Landmarks checked and normalised: x, y (k, 3) = (src | dst - mean) / scale."""

    src: np.ndarray
    dst: np.ndarray
    mean: np.ndarray
    scale: float
    x: np.ndarray
    y: np.ndarray
    shape: np.ndarray  # (m, 3) the mesh's sample, normalised like x


def _normalise(
    source: np.ndarray,
    target: np.ndarray,
    names: Sequence[str] | None,
    shape: np.ndarray | None = None,
) -> _Normalised:
    src, dst = validate_landmarks(source, target, names)
    mean = src.mean(axis=0)
    scale = float(np.sqrt(np.mean(np.sum((src - mean) ** 2, axis=1))))
    x = (src - mean) / scale
    y = (dst - mean) / scale
    _check_orientation(x, y)
    pts = np.zeros((0, 3)) if shape is None else np.asarray(shape, dtype=np.float64)
    pts = pts.reshape(-1, 3)
    if not np.isfinite(pts).all():
        raise FitError("the mesh sample given to the fit has non-finite coordinates")
    return _Normalised(src, dst, mean, scale, x, y, (pts - mean) / scale)


def shape_sample(points: np.ndarray, count: int = 32) -> np.ndarray:
    """(<= count, 3) float64 points of ``points`` (n, 3) that stand for the whole mesh in
    the fit's limits: the extreme points along 13 axes (both ways), then an even
    subsample of the rest (deterministic)."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(pts) <= count:
        return pts.copy()
    dirs = np.array(
        [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -1, 0], [1, 0, 1], [1, 0, -1],
         [0, 1, 1], [0, 1, -1], [1, 1, 1], [1, 1, -1], [1, -1, 1], [-1, 1, 1]],
        dtype=np.float64,
    )
    proj = (pts - pts.mean(axis=0)) @ dirs.T
    picked = np.unique(np.concatenate([proj.argmax(axis=0), proj.argmin(axis=0)]))
    rest = np.setdiff1d(np.arange(len(pts)), picked)
    extra = rest[np.linspace(0, len(rest) - 1, max(count - len(picked), 0)).astype(np.int64)]
    return pts[np.concatenate([picked, extra])]


def _fit_models(
    lm: _Normalised,
    models: Sequence[tuple[str, ...]],
    progress: Callable[[tuple[str, ...]], None] | None = None,
    should_stop: Callable[[], bool] | None = None,
) -> dict[tuple[str, ...], OrderFit]:
    """Fit ``models`` (shortest first); a model with an exact shorter one inside it
    is skipped: it could at best tie with it, and ties go to the shorter one."""
    model_fits: dict[tuple[str, ...], OrderFit] = {}
    cache: dict[tuple, np.ndarray] = {}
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


def _combine(lm: _Normalised, model_fits: dict[tuple[str, ...], OrderFit]) -> FitResult:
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
    return FitResult(
        best, tuple(fits), lm.scale, np.sqrt(np.sum(res * res, axis=1)), models
    )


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
    lm = _normalise(source, target, names, shape)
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
    return _fit_models(_normalise(source, target, names, shape), MODEL_GROUPS[group])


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
    return _combine(_normalise(source, target, names), merged)
