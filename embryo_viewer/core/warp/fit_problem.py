"""The least-squares problem of one sequence of basic deformations (METHOD.md §4.4).

The forward model is batched over parameter sets: ``p`` is (B, n_params) and points
are (B, k, 3), so that a finite-difference Jacobian is one call. The parameters of a
stage: affine, translation d (3), rotation vector q (3) of Q, rotation vector u (3) of
the stretch's principal axes U, log principal stretches l (3), so that L = Q S,
S = U diag(exp(l)) U^T and bounds on l are bounds on the principal stretches; twist and
bend, a frame's origin (3) and rotation vector (3), then the rate or curvature (1).

:class:`Problem` is the landmark residual at t = 1, the limits of the bends and twists
over the mesh's sample, and a group-L1 penalty on the size of each deformation (rigid
motion free, what a twist's or a bend's frame carries from outside the shape counted:
:func:`limits`), with their bounds (:data:`STRETCH_RANGE`, :data:`MAX_RATE`, :data:`BEND_LIMIT`,
:data:`MAX_SWEEP`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.optimize import least_squares

from embryo_viewer.core.warp.basic import bend_xy, rodrigues, twist_xz

__all__ = [
    "BEND_LIMIT",
    "MAX_RATE",
    "MAX_SWEEP",
    "NPARAM",
    "PENALTY",
    "STRETCH_RANGE",
    "Problem",
    "affine_apply",
    "limits",
    "split_params",
    "stage_apply",
    "stretch_matrix",
]

NPARAM = {"affine": 12, "twist": 7, "bend": 7}


#: weight of the deformation-size penalty relative to the (normalised) residual
PENALTY = 1e-2


#: bound on |theta| r and |k| r (r: the landmarks' RMS radius): about 46 degrees of twist or
#: bend per landmark radius. Beyond it a basic deformation no longer describes growth between
#: stages; unbounded fits were seen to trade a strong twist against a strong bend for a small
#: gain in residual, with a wild path.
MAX_RATE = 0.8


#: bounds on the affine's principal stretches (the eigenvalues of S), as principal
#: stretches: real growth between stages stretches an axis 3-10x; beyond these a
#: direction the landmarks leave unconstrained would be squashed or blown up.
STRETCH_RANGE = (0.1, 10.0)


def stretch_matrix(p: np.ndarray, u: np.ndarray | None = None) -> np.ndarray:
    """p (B, 12) -> S (B, 3, 3) = U diag(exp(l)) U^T (``u``: U when already made)."""
    u = rodrigues(p[:, 6:9]) if u is None else u
    return (u * np.exp(p[:, 9:12])[:, None, :]) @ u.transpose(0, 2, 1)


def affine_apply(
    p: np.ndarray,
    x: np.ndarray,
    k: int | None = None,
    q: np.ndarray | None = None,
    u: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """p (B, 12), x (B, n, 3) -> (B, n, 3), centres (B, 3): the centre is the mean of
    the first ``k`` points (the landmarks; all when None). ``q``, ``u`` (B, 3, 3): the
    rotation Q and the stretch's axes U when already made."""
    centre = x[:, :k].mean(axis=1)
    lin = (rodrigues(p[:, 3:6]) if q is None else q) @ stretch_matrix(p, u)
    xc = x - centre[:, None, :]
    out = xc @ lin.transpose(0, 2, 1) + (centre + p[:, :3])[:, None, :]
    return out, centre


def _local(
    p: np.ndarray, x: np.ndarray, m: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Points ``x`` in a twist's or bend's frame, and its rotation (``m`` when made)."""
    m = rodrigues(p[:, 3:6]) if m is None else m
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


def stage_apply(kind: str, p: np.ndarray, x: np.ndarray, k: int | None = None) -> np.ndarray:
    if kind == "affine":
        return affine_apply(p, x, k)[0]
    if kind == "twist":
        return _twist_local(p, *_local(p, x))
    return _bend_local(p, *_local(p, x))


def _penalty_groups(order: Sequence[str]) -> np.ndarray:
    """The groups of penalised parameters, (g, 3) int64 indices (a group of one
    parameter padded with ``n``, the index of a zero appended to the parameters).

    Affine: the log principal stretches; twist: theta; bend: k. The translation and
    the rotation are motion, not deformation, and so are the rigid frames and the
    stretch's axes: free. A rotation counted here would be moved out of sight into the
    frame of a twist or a bend (one whose origin slides along its axis turns the body
    with it), where it follows another path: :func:`limits` counts what a frame
    carries that way instead.
    """
    n = sum(NPARAM[kind] for kind in order)
    groups, i = [], 0
    for kind in order:
        if kind == "affine":
            if not FRAMES_COUNTED:  # the rotation counted instead (benchmarks compare)
                groups.append([i + 3, i + 4, i + 5])
            groups.append([i + 9, i + 10, i + 11])
        else:
            groups.append([i + 6, n, n])
        i += NPARAM[kind]
    return np.array(groups, dtype=np.int64).reshape(-1, 3)


#: smoothing of the group-L1 penalty near zero (normalised units)
_DELTA = 1e-3


def split_params(order: Sequence[str], params: np.ndarray) -> list[np.ndarray]:
    """Split (B, n) or (n,) parameters into per-stage blocks."""
    out, i = [], 0
    for kind in order:
        out.append(params[..., i : i + NPARAM[kind]])
        i += NPARAM[kind]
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


#: count what a twist's or a bend's frame carries from outside the shape (its turn, a
#: bend's mean stretch: :func:`limits`) and leave the affine's rotation free; False
#: penalises the rotation instead and leaves the frames free (what
#: ``benchmarks/fit_frames.py`` compares against)
FRAMES_COUNTED = True


def _rotations(order: Sequence[str], params: np.ndarray) -> list[np.ndarray]:
    """Every rotation matrix of one evaluation, from one call: per stage (B, 3, 3) the
    affine's Q and U, a twist's or bend's frame."""
    vecs, i = [], 0
    for kind in order:
        vecs.append(params[:, i + 3 : i + 6])
        if kind == "affine":
            vecs.append(params[:, i + 6 : i + 9])
        i += NPARAM[kind]
    mats = rodrigues(np.stack(vecs, axis=1))  # (B, r, 3, 3)
    return [mats[:, j] for j in range(len(vecs))]


def _smooth_root(v: np.ndarray) -> np.ndarray:
    """sqrt(2 v) for v >= 0, smoothed near 0 (by :data:`_DELTA`): a residual whose
    square is about 2 v, the penalty's group-L1 form."""
    return np.sqrt(2.0 * (np.sqrt(v * v + _DELTA**2) - _DELTA))


def limits(
    order: Sequence[str], params: np.ndarray, x: np.ndarray, k: int, penalty: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:
    """params (B, n), x (k + m, 3) landmarks then shape sample -> (B, k, 3) landmarks
    after all stages at t = 1, and (B, f) residuals that grow when a bend or a twist
    leaves its limits over the shape (:data:`BEND_LIMIT`, :data:`MAX_SWEEP`).

    With ``penalty`` > 0 the residuals also hold the rigid motion and the stretch a
    twist or a bend would carry out of sight of the penalty on the affine's stretches
    (:meth:`Problem._penalty_residual`), each ``penalty`` times the root of twice its
    size, as the penalty's own groups: a frame whose origin lies beyond the shape along
    its axis turns the whole shape with it (``|rate|`` times the gap, radians), and a
    bend whose axis line runs beside the shape stretches it along the axis by
    ``1 - k x`` on average (its log). Within the shape and centred on its axis neither
    costs anything; beyond, the affine gives them where they are counted.
    """
    cur = np.broadcast_to(x, (len(params), *x.shape))
    rots = iter(_rotations(order, params))
    limits = []
    for kind, p in zip(order, split_params(order, params), strict=True):
        if kind == "affine":
            q, u = next(rots), next(rots)
            cur = affine_apply(p, cur, k, q, u)[0]
            continue
        loc, m = _local(p, cur, next(rots))
        rate = p[:, 6:7]
        lo = loc[..., 1].min(axis=1, keepdims=True)  # the shape's extent along the axis
        hi = loc[..., 1].max(axis=1, keepdims=True)
        limits.append(FOLD_WEIGHT * np.maximum(np.abs(rate) * (hi - lo) - MAX_SWEEP, 0.0))
        if penalty:  # the turn of the shape's nearest point when the origin lies beyond it
            gap = np.maximum(np.maximum(lo, -hi), 0.0)
            limits.append(penalty * _smooth_root(np.abs(rate) * gap))
        if kind == "bend":  # the limits and the bend from one change of frame
            kx = rate * loc[..., 0]
            limits.append(FOLD_WEIGHT * np.maximum(np.abs(kx) - BEND_LIMIT, 0.0))
            if penalty:  # the stretch along the axis the bend gives the shape on average
                grow = np.log(np.maximum(1.0 - kx.mean(axis=1, keepdims=True), 0.1))
                limits.append(penalty * _smooth_root(np.abs(grow)))
            cur = _bend_local(p, loc, m)
        else:
            cur = _twist_local(p, loc, m)
    empty = np.zeros((len(params), 0))
    return cur[:, :k], np.concatenate(limits, axis=1) if limits else empty


class Problem:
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
        self.n = sum(NPARAM[k] for k in self.order)

    def _landmark_residual(self, params: np.ndarray) -> np.ndarray:
        # (B, k, 3), (B, f)
        z, folds = limits(
            self.order, params, self.pts, self.k, self.penalty if FRAMES_COUNTED else 0.0
        )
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
        _, norm = self._groups_of(p)
        return self.penalty * np.sqrt(2.0 * (norm - _DELTA))

    def _groups_of(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The penalised groups' values (g, 3) and their smoothed norms (g,)."""
        g = np.append(p, 0.0)[self.groups]
        return g, np.sqrt(np.sum(g * g, axis=1) + _DELTA**2)

    def _penalty_jac(self, p: np.ndarray) -> np.ndarray:
        g, norm = self._groups_of(p)
        f = 2.0 * (norm - _DELTA)
        on = f > 0.0
        jp = np.zeros((len(self.groups), self.n + 1))
        rows = np.flatnonzero(on)
        jp[rows[:, None], self.groups[on]] = (self.penalty * g[on]) / (np.sqrt(f[on]) * norm[on])[
            :, None
        ]
        return jp[:, : self.n]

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
            i += NPARAM[kind]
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
