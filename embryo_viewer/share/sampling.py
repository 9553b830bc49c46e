"""W(t) sampled for sharing: few samples where the path is straight, more where it bends.

An interval of t is halved while the straight blend of its ends is further than the
tolerance from W at its quarters, so that a bend stays a bend and a near-linear stretch
costs few samples. A player that blends neighbouring samples linearly (glTF's LINEAR
weights) then shows W(t) within the tolerance everywhere.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from embryo_viewer.errors import InputError

__all__ = ["MAX_SAMPLES", "TOLERANCE", "Sampled", "check_tolerance", "samples"]

#: the chords between samples stay within this fraction of the source's diagonal
TOLERANCE = 2e-3

#: the most samples of one morph (t = 0 and t = 1 among them)
MAX_SAMPLES = 129


@dataclass(frozen=True)
class Sampled:
    """A morph sampled for export: times ``t`` (s,) from 0 to 1, positions ``P`` (s, n, 3)
    and the triangles ``F`` (m, 3); ``error`` the largest distance of a chord from W,
    over the diagonal, where it was measured."""

    t: np.ndarray
    P: np.ndarray
    F: np.ndarray
    error: float


def _gap(
    evaluate: Callable[[float], np.ndarray], a: float, b: float, Pa: np.ndarray, Pb: np.ndarray
) -> float:
    """The largest distance of the chord Pa -> Pb from W at the quarters of [a, b]."""
    worst = 0.0
    for w in (0.25, 0.5, 0.75):
        d = evaluate(a + w * (b - a)) - ((1.0 - w) * Pa + w * Pb)
        worst = max(worst, float(np.sqrt(np.einsum("ij,ij->i", d, d)).max(initial=0.0)))
    return worst


def check_tolerance(tolerance: float) -> None:
    """Raise InputError unless ``tolerance`` is a positive finite number."""
    if not (np.isfinite(tolerance) and tolerance > 0):
        raise InputError(f"--tolerance must be a positive number, got {tolerance:g}")


def samples(
    evaluate: Callable[[float], np.ndarray],
    F: np.ndarray,
    diagonal: float,
    tolerance: float = TOLERANCE,
) -> Sampled:
    """W(t) of ``evaluate`` sampled so that the straight blends between samples stay
    within ``tolerance`` x ``diagonal`` of it (at most :data:`MAX_SAMPLES`).

    Raises:
        InputError: the tolerance is not a positive finite number.
    """
    check_tolerance(tolerance)
    limit = tolerance * diagonal
    known = {0.0: evaluate(0.0), 1.0: evaluate(1.0)}
    todo = [(0.0, 1.0)]
    error = 0.0
    while todo and len(known) < MAX_SAMPLES:
        a, b = todo.pop()
        gap = _gap(evaluate, a, b, known[a], known[b])
        if gap <= limit:
            error = max(error, gap)
            continue
        m = 0.5 * (a + b)
        known[m] = evaluate(m)
        todo += [(m, b), (a, m)]
    for a, b in todo:  # left when the samples ran out: measured, not halved
        error = max(error, _gap(evaluate, a, b, known[a], known[b]))
    t = np.array(sorted(known))
    P = np.stack([known[x] for x in t])
    return Sampled(t, P, np.asarray(F, dtype=np.int64), error / max(diagonal, 1e-300))
