"""Where the fit of a sequence starts: each stage fitted in turn on what the previous
ones left (the affine by least squares, full or rigid; the twist and the bend from
several axes, the principal axes of the landmarks), and every stage at once from rest,
before the joint refinement."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy.linalg import polar

from embryo_viewer.core.geometry.axes import principal_axes
from embryo_viewer.core.geometry.rotations import frame_with_axes, matrix_to_rotvec
from embryo_viewer.core.warp.fit_problem import (
    PENALTY,
    STRETCH_RANGE,
    Problem,
    stage_apply,
)

__all__ = ["NFEV", "best_affine", "init_nonlinear", "neutral_init", "staged_init"]


#: iteration limits: starts of one stage, joint refinement, polish
NFEV = {"start": 8, "start_best": 30, "joint": 100, "polish": 30}


def best_affine(x: np.ndarray, y: np.ndarray, rigid: bool) -> np.ndarray:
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


def init_nonlinear(
    kind: str, x: np.ndarray, y: np.ndarray, align: bool, shape: np.ndarray
) -> np.ndarray:
    """Best starting parameters for a twist or bend stage from several axes."""
    centre, axes = principal_axes(x)
    frames = []
    for i in range(3):
        if kind == "twist":
            frames.append(frame_with_axes(axes[i]))
        else:
            frames.extend(frame_with_axes(axes[i], axes[j]) for j in range(3) if j != i)
    prob = Problem((kind,), x, y, PENALTY, align=align, shape=shape)
    best, best_cost = None, np.inf
    # a few iterations from every start, then the best start is followed further
    for rv in frames:
        p = prob.solve(np.concatenate([centre, rv, [0.0]]), max_nfev=NFEV["start"], tol=1e-8)
        cost = float(np.sum(prob.fun(p) ** 2))
        if cost < best_cost:
            best, best_cost = p, cost
    assert best is not None
    return prob.solve(best, max_nfev=NFEV["start_best"], tol=1e-8)


def staged_init(
    order: Sequence[str],
    x: np.ndarray,
    y: np.ndarray,
    rigid_affine: bool,
    shape: np.ndarray,
    cache: dict[tuple[Any, ...], np.ndarray] | None = None,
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
            p = best_affine(cur[:k], y, rigid=rigid_affine)
        else:
            align = "affine" in order[pos + 1 :]
            key = (tuple(order[: pos + 1]), align, rigid_affine and "affine" in order[:pos])
            if cache is not None and key in cache:
                p = cache[key]
            else:
                p = init_nonlinear(kind, cur[:k], y, align=align, shape=cur[k:])
                if cache is not None:
                    cache[key] = p
        params.append(p)
        cur = stage_apply(kind, p[None], cur[None], k)[0]
    return np.concatenate(params)


def neutral_init(order: Sequence[str], x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Parameters with every twist and bend at rest (rate 0) on the landmarks' longest
    axis through their centroid (a bend in the plane of the two longest axes) and the
    affine mapping x (k, 3) to y (k, 3) by least squares.

    The staged start fits one stage at a time, so the first nonlinear stage takes on
    what a later one should give (a twist twisted further to stand in for the bend
    still missing) and the joint refinement can stay in that basin. From rest no
    stage has taken anything yet: on a limb twisted and bent in its own frame, then
    stretched and turned 77 degrees as a whole, the staged start ended 2.5% of the
    landmark radius short, the start from rest reached the landmarks.
    """
    centre, axes = principal_axes(x)
    parts = []
    for kind in order:
        if kind == "affine":
            parts.append(best_affine(x, y, rigid=False))
        else:
            rv = frame_with_axes(axes[0]) if kind == "twist" else frame_with_axes(axes[0], axes[1])
            parts.append(np.concatenate([centre, rv, [0.0]]))
    return np.concatenate(parts)
