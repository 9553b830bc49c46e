"""The landmark pairs as the fit sees them: checked (finite, enough, not all on a
plane, the same orientation), centred on the source's centroid and scaled by its RMS
radius; and the sample of the mesh that the fit's limits hold over."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from embryo_viewer.errors import FitError

__all__ = ["Normalised", "flat_within", "normalise", "shape_sample", "validate_landmarks"]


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


def flat_within(points: np.ndarray, tolerance: float) -> bool:
    """True when ``points`` (k, 3) lie in one plane to within ``tolerance`` (model units):
    their RMS distance from the plane that fits them best is less.

    A landmark snapped to a mesh's nearest vertex moves by up to about half an edge;
    landmarks no further than that from one plane (points of a midline, a limb's chain
    of joints in its flexion plane) leave the stretch across the plane to where they
    were snapped.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(pts) < 4:
        return True
    least = float(np.linalg.svd(pts - pts.mean(axis=0), compute_uv=False)[2])
    return least / np.sqrt(len(pts)) < tolerance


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


@dataclass(frozen=True)
class Normalised:
    """Landmarks checked and normalised: x, y (k, 3) = (src | dst - mean) / scale."""

    src: np.ndarray
    dst: np.ndarray
    mean: np.ndarray
    scale: float
    x: np.ndarray
    y: np.ndarray
    shape: np.ndarray  # (m, 3) the mesh's sample, normalised like x


def normalise(
    source: np.ndarray,
    target: np.ndarray,
    names: Sequence[str] | None,
    shape: np.ndarray | None = None,
) -> Normalised:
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
    return Normalised(src, dst, mean, scale, x, y, (pts - mean) / scale)


def shape_sample(points: np.ndarray, count: int = 32) -> np.ndarray:
    """(<= count, 3) float64 points of ``points`` (n, 3) that stand for the whole mesh in
    the fit's limits: the extreme points along 13 axes (both ways), then an even
    subsample of the rest (deterministic)."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(pts) <= count:
        return pts.copy()
    dirs = np.array(
        [
            [1, 0, 0],
            [0, 1, 0],
            [0, 0, 1],
            [1, 1, 0],
            [1, -1, 0],
            [1, 0, 1],
            [1, 0, -1],
            [0, 1, 1],
            [0, 1, -1],
            [1, 1, 1],
            [1, 1, -1],
            [1, -1, 1],
            [-1, 1, 1],
        ],
        dtype=np.float64,
    )
    proj = (pts - pts.mean(axis=0)) @ dirs.T
    picked = np.unique(np.concatenate([proj.argmax(axis=0), proj.argmin(axis=0)]))
    rest = np.setdiff1d(np.arange(len(pts)), picked)
    extra = rest[np.linspace(0, len(rest) - 1, max(count - len(picked), 0)).astype(np.int64)]
    return pts[np.concatenate([picked, extra])]
