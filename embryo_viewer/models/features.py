"""The small surface features of the staging criteria, placed along the body curve:
the otic pit, the somites, the nasal pits, the auricular hillocks and the auricle,
the nose and the genital tubercle. Raw units, as :mod:`~embryo_viewer.models.anatomy`.

Each is a small bump (a primitive of the smooth union) or a pit (:class:`~embryo_viewer.
models.sdf.Pit`, carved out of it), scheduled by stage; a size of 0 leaves it out.
"""

from __future__ import annotations

import numpy as np

from embryo_viewer.models.schedule import sched
from embryo_viewer.models.sdf import Ellipsoid, Pit, Primitive
from embryo_viewer.models.spine import Spine

__all__ = ["FEATURES", "surface_features"]


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


#: the features' sizes by stage (raw units; 0: not there), each a piecewise-linear
#: schedule {stage: size}
FEATURES: dict[str, dict[float, float]] = {
    # a pit on each side of the hindbrain, dorsal to the second arch: 13-15, closing
    "otic_pit": {13: 0.035, 15: 0.03, 16: 0.0},
    # segmental ridges along the back, on each side of the dorsal midline
    "somites": {13: 0.05, 15: 0.045, 16: 0.0},
    # two pits on the frontonasal prominence, deepening, then closed into the nose
    "nasal_pits": {15: 0.0, 16: 0.03, 17: 0.035, 19: 0.03, 20: 0.0},
    # the hillocks round the first groove (16-17) grow into the auricle (18-23)
    "auricle": {15: 0.0, 16: 0.025, 18: 0.04, 23: 0.055},
    "nose": {19: 0.0, 20: 0.03, 23: 0.05},
    "genital_tubercle": {16: 0.0, 17: 0.03, 23: 0.05},
}

#: somites along the back (their count on each side) and where (shares of the body
#: curve from the thorax's start to the sacrum's end)
SOMITES, SOMITE_SPAN = 12, (0.15, 0.85)


def _surface(prims: list[Primitive], start: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Where the ray from ``start`` (inside the body) along ``direction`` first leaves
    the union of ``prims`` (3,) (the plain minimum of their distances, to 1e-4)."""
    d = direction / np.linalg.norm(direction)
    ts = np.linspace(0.0, 1.5, 301)
    inside = np.min([p.distance(start + ts[:, None] * d) for p in prims], axis=0) < 0.0
    k = int(np.argmin(inside)) if not inside.all() else len(ts) - 1
    lo, hi = ts[max(k - 1, 0)], ts[k]
    for _ in range(12):
        mid = 0.5 * (lo + hi)
        if min(float(p.distance((start + mid * d)[None])[0]) for p in prims) < 0.0:
            lo = mid
        else:
            hi = mid
    return start + hi * d


def surface_features(
    stage: float, spine: Spine, body: list[Primitive]
) -> dict[str, list[Primitive]]:
    """The features of ``stage`` on the surface of ``body`` (the other primitives),
    placed along ``spine``: each feature's primitives by name (those of ``stage``)."""
    x = np.array([1.0, 0.0, 0.0])
    found: dict[str, list[Primitive]] = {}
    sides = (1.0, -1.0)
    size = sched(stage, FEATURES["otic_pit"])
    if size > 0:
        out = found.setdefault("otic_pit", [])
        p, t, n, r = spine.at(spine.where("hindbrain", 0.45))
        for side in sides:
            ray = _unit(x * side - 0.1 * n)
            at = _surface(body, p, ray) + ray * (0.45 * size)
            out.append(Pit("head", 0.01, Ellipsoid("head", 0.0, tuple(at), (size,) * 3)))
    size = sched(stage, FEATURES["somites"])
    if size > 0:
        out = found.setdefault("somites", [])
        a, b = spine.bounds["thorax"][0], spine.bounds["sacrum"][1]
        for k in range(SOMITES):
            s = a + (b - a) * (SOMITE_SPAN[0] + (SOMITE_SPAN[1] - SOMITE_SPAN[0]) * k / SOMITES)
            p, t, n, r = spine.at(s)
            for side in sides:
                ray = _unit(-n + x * side * 0.6)
                at = _surface(body, p, ray) - ray * (0.5 * size)
                out.append(
                    Ellipsoid(
                        "trunk",
                        0.02,
                        tuple(at),
                        (size, 0.6 * size, 0.8 * size),
                        (tuple(x), tuple(t), tuple(n)),
                    )
                )
    p, t, n, r = spine.at(spine.where("forebrain", 0.12))
    face = p + n * (0.45 * r) - t * (0.1 * r)
    size = sched(stage, FEATURES["nasal_pits"])
    if size > 0:
        out = found.setdefault("nasal_pits", [])
        for side in sides:
            ray = _unit(n + x * side * 0.35)
            at = _surface(body, face, ray) + ray * (0.3 * size)
            out.append(Pit("head", 0.01, Ellipsoid("head", 0.0, tuple(at), (size,) * 3)))
    size = sched(stage, FEATURES["nose"])
    if size > 0:
        out = found.setdefault("nose", [])
        at = _surface(body, face, n) - n * (0.3 * size)
        out.append(Ellipsoid("head", 0.03, tuple(at), (0.9 * size, size, 0.8 * size)))
    size = sched(stage, FEATURES["auricle"])
    if size > 0:
        out = found.setdefault("auricle", [])
        p, t, n, r = spine.at(spine.where("hindbrain", 0.7))
        for side in sides:
            ray = _unit(x * side + 0.25 * n)
            at = _surface(body, p, ray)
            out.append(
                Ellipsoid(
                    "head",
                    0.02,
                    tuple(at),
                    (0.5 * size, 1.4 * size, size),
                    (tuple(x), tuple(t), tuple(n)),
                )
            )
    size = sched(stage, FEATURES["genital_tubercle"])
    if size > 0:
        out = found.setdefault("genital_tubercle", [])
        p, t, n, r = spine.at(spine.where("sacrum", 0.3))
        at = _surface(body, p, n) - n * (0.3 * size)
        out.append(Ellipsoid("trunk", 0.025, tuple(at), (size, size, 1.2 * size)))
    return found
