"""The monotone projection: the chosen W(t) nudged at keyframes so that each edge's
length keeps one direction, from its start to its end.

Every edge of a monotone path lies, at every t, between the extreme of its length so
far (the largest for an edge that grows, the smallest for one that shrinks) and its
end length: a box that H always satisfies. :func:`project` walks the keyframes
``t_k = k / KEYFRAMES``; at each it moves the ends of the edges outside their box
(widened by half the criterion's give-back, so that a rigid edge's noise is left
alone; an edge with further to go made to go at least :data:`PACE` of what is left, so
that one held at its extreme does not wobble between keyframes) back to it, by a few
Jacobi sweeps that move only the vertices of such edges, each vertex's move at most
:data:`MAX_MOVE` of the diagonal. Between keyframes the moves follow the
cubic spline through them (their speed changes smoothly, so no edge's rate jumps at a
keyframe); they are 0 at t = 0 and t = 1, so W(0) = V and W(1) = H stay exact. The
projection is kept only where it helps (the gate): when the whole morph then keeps
more edges monotone by the robust rule and turns no more triangles over on the way,
and the paper's rule finds at most :data:`PAPER_SLACK` fewer.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.interpolate import CubicSpline

from embryo_viewer.core.evaluate.criterion import GIVE_BACK, edge_lengths, evaluate_trajectory
from embryo_viewer.core.evaluate.quality import path_triangles

__all__ = [
    "GAIN",
    "KEYFRAMES",
    "MAX_MOVE",
    "PACE",
    "PAPER_SLACK",
    "SWEEPS",
    "Projection",
    "gated",
    "project",
]

#: keyframes of the projection (the criterion's 100 steps see 5 between two)
KEYFRAMES = 20

#: the share of what is left of an edge's way that it goes at least, at each keyframe
#: (of 0.15, 0.3, 0.5, 0.8 and 1 on the limb pair and stage 13 -> 14, 0.3 kept the most
#: edges monotone by both rules: more pushes the moves to their bound, less lets a held
#: edge wobble)
PACE = 0.3

#: Jacobi sweeps at each keyframe (each moves a violating edge's ends half way to its box)
SWEEPS = 30

#: the largest move of a vertex, as a fraction of the source's bounding-box diagonal: the
#: projection straightens an edge's path, it does not reshape the morph
MAX_MOVE = 2e-3

#: the projection is kept when it makes at least this share more edges monotone (robust)
#: and at most PAPER_SLACK fewer by the paper's rule (the choice's tie: an edge held at
#: its extreme wobbles by less than the give-back between keyframes, which the paper's
#: per-step eps counts)
GAIN = 1e-3
PAPER_SLACK = 0.01


@dataclass(frozen=True)
class Projection:
    """Moves of the vertices ``verts`` (j,) int64 at the keyframes: ``moves``
    (KEYFRAMES + 1, j, 3) float64, zero at t = 0 and t = 1; ``before`` and ``after``
    the morph's robust monotone ratio without and with them, ``largest`` the largest
    move over the diagonal."""

    verts: np.ndarray
    moves: np.ndarray
    before: float
    after: float
    largest: float

    @property
    def keyframes(self) -> int:
        return len(self.moves) - 1

    @cached_property
    def _spline(self) -> CubicSpline:
        ts = np.arange(self.keyframes + 1) / self.keyframes
        return CubicSpline(ts, self.moves, axis=0)

    def at(self, t: float) -> np.ndarray:
        """(j, 3) float64 the moves at time t: the cubic spline through the keyframes'
        (so that the moves' speed, and the edges' rates, change smoothly)."""
        t = float(t)
        if t <= 0.0 or t >= 1.0:  # exactly none at the ends
            return np.zeros(self.moves.shape[1:])
        return np.asarray(self._spline(t))

    def restricted(self, keep: np.ndarray) -> Projection | None:
        """The moves of the vertices ``keep`` (k,) in their new indices (None: none)."""
        local = np.full(int(max(self.verts.max(initial=-1), keep.max(initial=-1))) + 1, -1)
        local[keep] = np.arange(len(keep))
        mine = local[self.verts]
        inside = mine >= 0
        if not inside.any():
            return None
        moves = self.moves[:, inside]
        return Projection(mine[inside], moves, self.before, self.after, self.largest)

    def describe(self) -> str:
        return (
            f"monotone projection: {self.before:.3f} -> {self.after:.3f} of the edges monotone"
            f" (give-backs under {GIVE_BACK:g} ignored), {len(self.verts):,} vertices moved,"
            f" at most {self.largest:.1e} of the diagonal"
        )


def _sweep(Q: np.ndarray, edges: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> bool:
    """One Jacobi sweep: the ends of the edges outside [lo, hi] moved along the edge,
    half the excess each, a vertex of several the mean of its moves. False: none was."""
    d = Q[edges[:, 0]] - Q[edges[:, 1]]
    length = np.sqrt(np.einsum("ij,ij->i", d, d))
    bad = ((length < lo) | (length > hi)) & (length > 0)
    if not bad.any():
        return False
    e, d, length = edges[bad], d[bad], length[bad]
    excess = (length - np.clip(length, lo[bad], hi[bad])) / length
    shift = 0.5 * excess[:, None] * d
    acc = np.zeros_like(Q)
    count = np.zeros(len(Q))
    np.add.at(acc, e[:, 0], -shift)
    np.add.at(acc, e[:, 1], shift)
    np.add.at(count, e.ravel(), 1.0)
    moved = count > 0
    Q[moved] += acc[moved] / count[moved, None]
    return True


def _bounded(Q: np.ndarray, P: np.ndarray, limit: float) -> np.ndarray:
    """Q with each vertex's move from P at most ``limit``."""
    move = Q - P
    norm = np.sqrt(np.einsum("ij,ij->i", move, move))
    scale = np.minimum(1.0, limit / np.maximum(norm, 1e-300))
    return P + move * scale[:, None]


def project(
    frame: Callable[[float], np.ndarray],
    edges: np.ndarray,
    diagonal: float,
    keyframes: int = KEYFRAMES,
    give_back: float = GIVE_BACK,
) -> tuple[np.ndarray, np.ndarray]:
    """The moves of the path ``frame(t)`` (n, 3) at ``keyframes`` that keep each of
    ``edges`` (e, 2) between its previous and its end length (see the module).

    Returns:
        verts (j,) int64 the vertices moved at some keyframe, and moves
        (keyframes + 1, j, 3) float64.
    """
    edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    start = frame(0.0)
    first = edge_lengths(start, edges)
    end = edge_lengths(frame(1.0), edges)
    grows = end >= first
    # the extreme so far of each edge's length: a growing edge may not fall below its
    # running maximum, a shrinking one not rise above its running minimum, by more than
    # half the give-back the robust rule allows
    extreme = first.copy()
    margin = 0.5 * give_back
    moves = np.zeros((keyframes + 1, len(start), 3))
    for k in range(1, keyframes):
        P = frame(k / keyframes)
        # an edge that has further to go is made to go a share of what is left (PACE),
        # so that a held edge keeps moving its way and does not wobble between keyframes
        left = end - extreme
        far = np.abs(left) > margin * extreme  # a way to go longer than the noise
        ahead = extreme + PACE * left / (keyframes - k + 1)
        below, above = extreme * (1.0 - margin), extreme * (1.0 + margin)
        floor = np.where(far, np.maximum(below, ahead), below)
        ceiling = np.where(far, np.minimum(above, ahead), above)
        lo = np.where(grows, floor, end * (1.0 - margin))
        hi = np.where(grows, end * (1.0 + margin), ceiling)
        Q = P.copy()
        for _ in range(SWEEPS):
            if not _sweep(Q, edges, lo, hi):
                break
        Q = _bounded(Q, P, MAX_MOVE * diagonal)
        moves[k] = Q - P
        now = edge_lengths(Q, edges)
        extreme = np.where(grows, np.maximum(extreme, now), np.minimum(extreme, now))
    verts = np.flatnonzero(np.abs(moves).max(axis=(0, 2)) > 0)
    return verts, moves[:, verts]


def gated(
    evaluate: Callable[[float], np.ndarray],
    V: np.ndarray,
    edges: np.ndarray,
    faces: np.ndarray,
    steps: int = 100,
) -> Projection | None:
    """The projection of the morph ``evaluate`` of the source vertices ``V`` (n, 3), or
    None where it does not help: fewer than :data:`GAIN` more of ``edges`` monotone by
    the robust rule over ``steps``, or more of ``faces`` turned over on the way."""
    diagonal = float(np.linalg.norm(np.ptp(V, axis=0))) if len(V) else 0.0
    verts, moves = project(evaluate, edges, diagonal)
    if not len(verts):
        return None
    trial = Projection(verts, moves, 0.0, 0.0, 0.0)

    def moved(t: float) -> np.ndarray:
        P = evaluate(t)
        P[verts] += trial.at(t)
        return P

    base = evaluate_trajectory(evaluate, edges, steps)
    trial_crit = evaluate_trajectory(moved, edges, steps)
    before, after = base.robust_monotone_ratio, trial_crit.robust_monotone_ratio
    if after < before + GAIN:
        return None
    if trial_crit.monotone_edge_ratio < base.monotone_edge_ratio - PAPER_SLACK:
        return None  # moves held edges at lengths the paper's rule sees wobble
    if len(faces):
        turned = path_triangles(evaluate, faces, steps, quality=False)[0]
        if path_triangles(moved, faces, steps, quality=False, stop_above=turned)[0] > turned:
            return None
    largest = float(np.sqrt(np.einsum("kjc,kjc->kj", moves, moves)).max()) / max(diagonal, 1e-300)
    return Projection(verts, moves, before, after, largest)
