"""Edge-length change rates and the monotone-edge criterion (METHOD.md §2).

Definitions (fixed for the whole project):

- ``t_k = k / N``, ``k = 0..N`` (default ``N = 100``);
- ``l_e(t)`` the Euclidean length of edge ``e`` of ``W(t) V``;
- rate ``r_e(k) = (l_e(t_{k+1}) - l_e(t_k)) / l_e(t_k)``, ``k = 0..N-1``;
- ``e`` is monotone when ``max_k r_e(k) <= eps`` or ``min_k r_e(k) >= -eps``;
- sign changes: the number of ``k`` where the sign of ``r`` (ignoring
  ``|r| <= eps``) differs from the previous non-zero sign;
- the *robust* rule (not the paper's, reported beside it): ``e`` is monotone when it is
  by the paper's rule, or when its length never comes back by more than
  :data:`GIVE_BACK` of itself: in ``log l_e``, the largest fall from a running maximum
  or the largest rise from a running minimum is at most ``log(1 + GIVE_BACK)``. An
  edge that keeps its length (a rigid part) is then judged by its motion, not by the
  rounding and correspondence noise of 1e-4 of its length that the per-step ``eps``
  counts as sign changes.

Everything is vectorised over edges; :class:`RateAccumulator` consumes one
step at a time so that 300k edges x 101 steps never need the full array.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

__all__ = [
    "GIVE_BACK",
    "CriterionResult",
    "RateAccumulator",
    "edge_lengths",
    "edge_rates",
    "evaluate_trajectory",
    "monotone_mask",
    "robust_monotone_mask",
    "sign_changes",
    "vertex_flags",
    "vertex_rates",
]


def edge_lengths(points: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Lengths of ``edges`` (e, 2) int64 of ``points`` (n, 3) -> (e,) float64."""
    return _EdgeLengths(edges)(points)


class _EdgeLengths:
    """Edge lengths of many frames of one mesh (gathers per coordinate: contiguous)."""

    def __init__(self, edges: np.ndarray) -> None:
        e = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
        self.i = np.ascontiguousarray(e[:, 0])
        self.j = np.ascontiguousarray(e[:, 1])
        self._tmp = np.empty(len(e))

    def __call__(self, points: np.ndarray) -> np.ndarray:
        cols = np.ascontiguousarray(np.asarray(points, dtype=np.float64).T)
        out = np.zeros(len(self.i))
        tmp = self._tmp
        for c in cols:
            np.subtract(c.take(self.i), c.take(self.j), out=tmp)
            tmp *= tmp
            out += tmp
        return np.sqrt(out, out=out)


def _rate(prev: np.ndarray, cur: np.ndarray) -> np.ndarray:
    out = np.zeros_like(cur)
    np.divide(cur - prev, prev, out=out, where=prev > 0)
    return out


def edge_rates(lengths: np.ndarray) -> np.ndarray:
    """Change rates from lengths (N + 1, e) -> (N, e) float64; 0 where a length is 0."""
    lengths = np.asarray(lengths, dtype=np.float64)
    return _rate(lengths[:-1], lengths[1:])


def _signs(rates: np.ndarray, eps: float) -> np.ndarray:
    """-1, 0 or 1 (int8) per rate, 0 within the tolerance."""
    return (rates > eps).view(np.int8) - (rates < -eps).view(np.int8)


def monotone_mask(rates: np.ndarray, eps: float = 1e-6) -> np.ndarray:
    """(N, e) rates -> (e,) bool: the edge never takes both signs beyond ``eps``."""
    return (rates.max(axis=0) <= eps) | (rates.min(axis=0) >= -eps)


#: the robust rule ignores give-backs up to this fraction of an edge's length: ten times
#: the noise (about 1e-4 of an edge) that a remeshed correspondence's per-triangle
#: rotations (about 0.02 rad) leave on a rigid edge of the ARAP morph
GIVE_BACK = 1e-3


def _log_steps(rates: np.ndarray) -> np.ndarray:
    """log(1 + r), a length's change in log, with a length that reaches 0 held at a
    factor of 1e-12."""
    return np.log1p(np.maximum(rates, -1.0 + 1e-12))


def robust_monotone_mask(
    rates: np.ndarray, eps: float = 1e-6, give_back: float = GIVE_BACK
) -> np.ndarray:
    """(N, e) rates -> (e,) bool: monotone by :func:`monotone_mask`, or never coming
    back by more than ``give_back`` of its length (the module's robust rule)."""
    rates = np.asarray(rates, dtype=np.float64)
    acc = _GiveBack(rates.shape[1])
    for r in rates:
        acc.add(r)
    return monotone_mask(rates, eps) | acc.within(give_back)


class _GiveBack:
    """The largest fall of log-length from its running maximum and rise from its
    running minimum, per edge, fed one step of rates at a time."""

    def __init__(self, n_edges: int) -> None:
        self.level = np.zeros(n_edges)
        self.top = np.zeros(n_edges)
        self.bottom = np.zeros(n_edges)
        self.fall = np.zeros(n_edges)
        self.rise = np.zeros(n_edges)

    def add(self, r: np.ndarray) -> None:
        self.level += _log_steps(r)
        np.maximum(self.top, self.level, out=self.top)
        np.minimum(self.bottom, self.level, out=self.bottom)
        np.maximum(self.fall, self.top - self.level, out=self.fall)
        np.maximum(self.rise, self.level - self.bottom, out=self.rise)

    def within(self, give_back: float) -> np.ndarray:
        """(e,) bool: the edge gives back at most ``give_back`` of its length one way."""
        limit = np.log1p(give_back)
        return np.minimum(self.fall, self.rise) <= limit


def sign_changes(rates: np.ndarray, eps: float = 1e-6) -> np.ndarray:
    """(N, e) rates -> (e,) int64 number of sign changes (zeros within eps ignored)."""
    acc = RateAccumulator(rates.shape[1], eps)
    for r in rates:
        acc.add_rates(r)
    return acc.sign_changes


class RateAccumulator:
    """Streaming monotonicity statistics over the steps of a trajectory.

    Feed lengths (``add_lengths``, (e,) per step t_0, t_1, ...) or rates
    (``add_rates``). Tracks per edge the max and min rate, the last non-zero
    sign and the number of sign changes, and keeps the full rate history of
    the ``observed`` edge indices.
    """

    def __init__(
        self,
        n_edges: int,
        eps: float = 1e-6,
        observed: np.ndarray | None = None,
        give_back: float = GIVE_BACK,
    ):
        self.eps = float(eps)
        self.give_back = float(give_back)
        self._give = _GiveBack(n_edges)
        self.max_rate = np.full(n_edges, -np.inf)
        self.min_rate = np.full(n_edges, np.inf)
        self.last_sign = np.zeros(n_edges, dtype=np.int8)
        self.sign_changes = np.zeros(n_edges, dtype=np.int64)
        self.observed = None if observed is None else np.asarray(observed, dtype=np.int64)
        self.observed_rates: list[np.ndarray] = []
        self._prev: np.ndarray | None = None
        self.steps = 0

    def add_lengths(self, lengths: np.ndarray) -> None:
        if self._prev is not None:
            self.add_rates(_rate(self._prev, lengths))
        self._prev = lengths

    def add_rates(self, r: np.ndarray) -> None:
        np.maximum(self.max_rate, r, out=self.max_rate)
        np.minimum(self.min_rate, r, out=self.min_rate)
        s = _signs(r, self.eps)
        # opposite non-zero signs are the only pairs whose product is negative
        self.sign_changes += (s * self.last_sign) < 0
        np.copyto(self.last_sign, s, where=s != 0)
        self._give.add(r)
        if self.observed is not None:
            self.observed_rates.append(r[self.observed].copy())
        self.steps += 1

    @property
    def monotone(self) -> np.ndarray:
        """(e,) bool."""
        return (self.max_rate <= self.eps) | (self.min_rate >= -self.eps)

    @property
    def robust_monotone(self) -> np.ndarray:
        """(e,) bool by the robust rule (:func:`robust_monotone_mask`)."""
        return self.monotone | self._give.within(self.give_back)


@dataclass(frozen=True)
class CriterionResult:
    """The criterion over one trajectory.

    Attributes:
        steps: N (rates at k = 0..N-1).
        edges: number of edges judged.
        non_monotone_edges: edges whose rate takes both signs.
        max_sign_changes: the most sign changes of any edge.
        monotone: (e,) bool per edge.
        sign_changes: (e,) int64 per edge.
        observed_rates: (N, q) float64 rates of the observed edges (q may be 0).
        robust_monotone: (e,) bool per edge by the robust rule (:data:`GIVE_BACK`).
        give_back: the fraction of an edge's length the robust rule ignores.
    """

    steps: int
    edges: int
    non_monotone_edges: int
    max_sign_changes: int
    monotone: np.ndarray
    sign_changes: np.ndarray
    observed_rates: np.ndarray
    robust_monotone: np.ndarray
    give_back: float = GIVE_BACK

    @property
    def monotone_edge_ratio(self) -> float:
        return 1.0 - self.non_monotone_edges / self.edges if self.edges else 1.0

    @property
    def robust_monotone_ratio(self) -> float:
        """The monotone edge ratio by the robust rule (give-backs up to ``give_back``
        of an edge's length ignored)."""
        return float(np.count_nonzero(self.robust_monotone)) / self.edges if self.edges else 1.0

    def summary(self) -> dict[str, float | int]:
        return {
            "monotone_edge_ratio": self.monotone_edge_ratio,
            "robust_monotone_ratio": self.robust_monotone_ratio,
            "give_back": self.give_back,
            "edges": self.edges,
            "non_monotone_edges": self.non_monotone_edges,
            "max_sign_changes": self.max_sign_changes,
        }


def evaluate_trajectory(
    frame: Callable[[float], np.ndarray],
    edges: np.ndarray,
    steps: int = 100,
    eps: float = 1e-6,
    observed: np.ndarray | None = None,
    progress: Callable[[int, int], None] | None = None,
    give_back: float = GIVE_BACK,
) -> CriterionResult:
    """Run the criterion on the trajectory ``frame(t) -> (n, 3)`` at t = k / steps.

    Args:
        frame: positions of the mesh at time t.
        edges: (e, 2) int64 edges to judge.
        steps: N >= 1.
        eps: tolerance on the rates.
        give_back: the fraction of an edge's length the robust rule ignores.
        observed: (q, 2) int64 vertex pairs whose rates are kept in full.
        progress: called as ``progress(k, steps + 1)`` after each frame.
    """
    if steps < 1:
        raise ValueError(f"steps must be >= 1, got {steps}")
    edges = np.asarray(edges, dtype=np.int64)
    obs = None if observed is None else np.asarray(observed, dtype=np.int64).reshape(-1, 2)
    all_edges = edges if obs is None or len(obs) == 0 else np.vstack([edges, obs])
    n = len(edges)
    acc = RateAccumulator(len(all_edges), eps, observed=None, give_back=give_back)
    measure = _EdgeLengths(all_edges)
    obs_rates: list[np.ndarray] = []
    prev_obs = None
    for k in range(steps + 1):
        lengths = measure(frame(k / steps))
        acc.add_lengths(lengths)
        if prev_obs is not None:
            obs_rates.append(_rate(prev_obs, lengths[n:]))
        prev_obs = lengths[n:]
        if progress is not None:
            progress(k + 1, steps + 1)
    mono = acc.monotone[:n]
    changes = acc.sign_changes[:n]
    return CriterionResult(
        steps=steps,
        edges=n,
        non_monotone_edges=int(np.count_nonzero(~mono)),
        max_sign_changes=int(changes.max()) if n else 0,
        monotone=mono,
        sign_changes=changes,
        observed_rates=np.array(obs_rates).reshape(steps, -1),
        robust_monotone=acc.robust_monotone[:n],
        give_back=give_back,
    )


def vertex_rates(before: np.ndarray, after: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Per-vertex mean change rate of the incident edges between two frames.

    Args:
        before, after: (n, 3) positions at t and t + dt.
        edges: (e, 2) int64.

    Returns:
        (n,) float64 mean of ``(l_after - l_before) / l_before`` over each vertex's edges.
    """
    r = _rate(edge_lengths(before, edges), edge_lengths(after, edges))
    n = len(before)
    total = np.bincount(edges[:, 0], weights=r, minlength=n) + np.bincount(
        edges[:, 1], weights=r, minlength=n
    )
    count = np.bincount(edges[:, 0], minlength=n) + np.bincount(edges[:, 1], minlength=n)
    return total / np.maximum(count, 1)


def vertex_flags(edge_mask: np.ndarray, edges: np.ndarray, n: int) -> np.ndarray:
    """(n,) bool: the vertex touches an edge where ``edge_mask`` (e,) is True."""
    out = np.zeros(n, dtype=bool)
    out[edges[edge_mask, 0]] = True
    out[edges[edge_mask, 1]] = True
    return out
