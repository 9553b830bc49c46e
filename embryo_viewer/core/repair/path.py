"""The morph's path under a trial H: which triangles turn over on the way, and how
thin they get (the walk of :func:`~embryo_viewer.core.evaluate.quality.path_triangles`,
all steps at once, on frames of W'(t) given in advance)."""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.evaluate.quality import triangle_quality

__all__ = [
    "DEGENERATE_QUALITY",
    "PATH_STEPS",
    "path_flipped",
    "path_states",
    "path_walk",
    "to_mend",
    "triangles_to_mend",
]


#: steps of the morph's path on which the mending step checks the flips
PATH_STEPS = 100


#: a triangle of H below this quality is degenerate and mended like a turned one
DEGENERATE_QUALITY = 1e-3


def path_flipped(frames: np.ndarray, H: np.ndarray, F: np.ndarray) -> np.ndarray:
    """(m,) bool: triangles F that end the path turned over (an odd number of turns).

    The path is ``frames[k] + t_k (H - frames[-1])`` at t_k = k / K, with ``frames``
    (K + 1, n, 3) the W'(t_k)-deformed source (in a morph, W' averaged at the
    junctions, so that this is the morph's W(t)). Counted by
    :func:`~embryo_viewer.core.evaluate.quality.path_triangles`, the walk behind ``evaluate``'s
    ``flipped_faces``.
    """
    return path_walk(frames, H, F, quality=False)[1]


def path_walk(
    frames: np.ndarray, H: np.ndarray, F: np.ndarray, quality: bool = True
) -> tuple[int, np.ndarray, float]:
    """The most triangles of F turned over at one step of the path (see
    :func:`path_flipped`), the (m,) bool ones turned over at its end, and the
    smallest triangle quality on the way (nan with ``quality=False``, which
    skips it)."""
    state, qmin = path_states(frames, H, F, quality)
    worst = int(state.sum(axis=0).max()) if state.size else 0
    least = float(qmin.min()) if len(qmin) else float("inf")
    return worst, state[:, -1], least if quality else float("nan")


def path_states(
    frames: np.ndarray, H: np.ndarray, F: np.ndarray, quality: bool = True
) -> tuple[np.ndarray, np.ndarray]:
    """(m, K) bool: whether each triangle of F (m, 3) is turned over after step
    k = 1 .. K of the path (see :func:`path_flipped`); and (m,) the smallest quality
    of each on the way (inf with ``quality=False``, which skips it).

    The walk of :func:`~embryo_viewer.core.evaluate.quality.path_triangles`, all steps at
    once (in blocks of triangles): a triangle turns at a step when its normal
    points against its last proper (not degenerate) normal before.
    """
    K = len(frames) - 1
    tiny = 1e-24 * float(np.ptp(frames[0], axis=0).max()) ** 4  # |n|^2 of a degenerate one
    used, inverse = np.unique(F, return_inverse=True)
    F = inverse.reshape(-1, 3)
    # the path of each corner by coordinate, (3, k, K + 1): every gather below takes
    # whole rows, and the cross products work on contiguous planes
    t = np.arange(K + 1) / K
    P = np.ascontiguousarray(frames[:, used].transpose(2, 1, 0))
    P += (H[used] - frames[-1, used]).T[:, :, None] * t
    states = np.zeros((len(F), K), dtype=bool)
    qmin = np.full(len(F), np.inf)
    steps = np.arange(K + 1)[None, :]
    block = max(1, 200_000 // (K + 1))
    for lo in range(0, len(F), block):
        f = F[lo : lo + block]
        u = P[:, f[:, 1]] - P[:, f[:, 0]]  # the triangles' edges at every step, (3, j, K + 1)
        v = P[:, f[:, 2]] - P[:, f[:, 0]]
        n = np.stack(
            [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        )
        nn = np.einsum("ijk,ijk->jk", n, n)
        if quality:
            w = v - u
            lsum = sum(np.einsum("ijk,ijk->jk", d, d) for d in (u, v, w))
            q = 2.0 * np.sqrt(3.0) * np.sqrt(nn) / np.maximum(lsum, 1e-300)
            qmin[lo : lo + block] = q.min(axis=1)
        ok = nn > tiny
        ok[:, 0] = True  # the source's own orientation is the first reference
        if ok.all():
            ref = n[:, :, :-1]
        else:  # a degenerate step: the last proper normal before it is the reference
            last = np.maximum.accumulate(np.where(ok, steps, 0), axis=1)[:, :-1]
            ref = np.take_along_axis(n, np.broadcast_to(last, (3, *last.shape)), axis=2)
        turned = ok[:, 1:] & (np.einsum("ijk,ijk->jk", n[:, :, 1:], ref) <= 0)
        states[lo : lo + block] = np.logical_xor.accumulate(turned, axis=1)
    return states, qmin


def to_mend(
    state: np.ndarray, qpath: np.ndarray, q_end: np.ndarray, q_start: np.ndarray
) -> np.ndarray:
    """(m,) bool: the triangles to mend, from their path states (m, K) and least
    qualities on the path (m,) (:func:`path_states`) and their qualities at t = 1 and
    t = 0 (m,): turned over at some step, or degenerate (quality below
    :data:`DEGENERATE_QUALITY`) at the end, or on the way and thinner there than the
    source's own triangle (one that nearly turns over and back; a sliver of the source
    mesh that stays as thin is not the path's to mend)."""
    on_way = (qpath < DEGENERATE_QUALITY) & (qpath < q_start)
    return state.any(axis=1) | (q_end < DEGENERATE_QUALITY) | on_way


def triangles_to_mend(frames: np.ndarray, H: np.ndarray, F: np.ndarray) -> np.ndarray:
    """(m,) bool: triangles F turned over at some step of the path (see
    :func:`path_flipped`; at its end, or turned and back on the way, which
    ``evaluate``'s ``flipped_faces`` counts too) or degenerate at t = 1 or on the way
    (:func:`to_mend`)."""
    state, qpath = path_states(frames, H, F)
    return to_mend(state, qpath, triangle_quality(H, F), triangle_quality(frames[0], F))
