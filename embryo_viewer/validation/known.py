"""Known trajectories: a limb-like rod moved by a known composition of the basic
deformations, the target on the source's mesh or remeshed."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.warp.deform import Bend, Composite, Frame, PolarAffine, Twist
from embryo_viewer.validation.cases import Case

__all__ = ["known_cases"]


def _icosphere(level: int) -> tuple[np.ndarray, np.ndarray]:
    """Unit icosphere: (n, 3) vertices, (m, 3) outward triangles."""
    g = (1.0 + 5**0.5) / 2.0
    V = np.array(
        [
            [-1, g, 0],
            [1, g, 0],
            [-1, -g, 0],
            [1, -g, 0],
            [0, -1, g],
            [0, 1, g],
            [0, -1, -g],
            [0, 1, -g],
            [g, 0, -1],
            [g, 0, 1],
            [-g, 0, -1],
            [-g, 0, 1],
        ],
        dtype=np.float64,
    )
    F = np.array(
        [
            [0, 11, 5],
            [0, 5, 1],
            [0, 1, 7],
            [0, 7, 10],
            [0, 10, 11],
            [1, 5, 9],
            [5, 11, 4],
            [11, 10, 2],
            [10, 7, 6],
            [7, 1, 8],
            [3, 9, 4],
            [3, 4, 2],
            [3, 2, 6],
            [3, 6, 8],
            [3, 8, 9],
            [4, 9, 5],
            [2, 4, 11],
            [6, 2, 10],
            [8, 6, 7],
            [9, 8, 1],
        ],
        dtype=np.int64,
    )
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    for _ in range(level):
        e = np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
        uniq, inv = np.unique(e, axis=0, return_inverse=True)
        mids = V[uniq[:, 0]] + V[uniq[:, 1]]
        mids /= np.linalg.norm(mids, axis=1, keepdims=True)
        m = len(F)
        idx = inv.reshape(3, m).T + len(V)
        a, b, c = F[:, 0], F[:, 1], F[:, 2]
        ab, bc, ca = idx[:, 0], idx[:, 1], idx[:, 2]
        F = np.vstack([np.c_[a, ab, ca], np.c_[b, bc, ab], np.c_[c, ca, bc], np.c_[ab, bc, ca]])
        V = np.vstack([V, mids])
    return V, F


def _body(level: int, spin: float) -> Mesh:
    """A limb-like body along y (length 4, a rounded, slightly tapering rod open at its
    base), from an
    icosphere turned by ``spin`` radians about a tilted axis before shaping, its
    triangles listed in another order when turned (another mesh of the same
    surface: other vertices, other connectivity)."""
    V, F = _icosphere(level)
    if spin:
        from embryo_viewer.core.warp.basic import rodrigues

        V = V @ rodrigues(spin * np.array([0.3, 0.9, 0.3]) / np.linalg.norm([0.3, 0.9, 0.3])).T
        F = F[np.random.default_rng(0).permutation(len(F))]
    # open at the base, as a limb is where it meets the flank: a disk
    base = V[F].mean(axis=1)[:, 1] < -0.85
    F = F[~base]
    used = np.unique(F)
    remap = np.full(len(V), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    V, F = V[used], remap[F]
    y = V[:, 1]
    taper = 1.0 - 0.25 * (y + 1.0) / 2.0
    P = np.c_[0.55 * V[:, 0] * taper, 2.0 * y, 0.45 * V[:, 2] * taper]
    return Mesh(P, F)


def _truths() -> dict[str, Composite]:
    c = np.zeros(3)
    return {
        "rotation": Composite((PolarAffine(c, [0.4, 0.2, 0.0], [0.0, 0.3, 1.1], np.eye(3)),)),
        "twist": Composite((Twist(Frame([0.05, 0.0, 0.0], [0.0, 0.0, 0.0]), 0.45),)),
        "bend": Composite((Bend(Frame([0.0, -2.0, 0.0], [0.0, 0.0, 0.0]), 0.35),)),
        "composite": Composite(
            (
                PolarAffine(c, [0.3, 0.5, 0.0], [0.2, 0.0, 0.5], np.diag([1.3, 1.5, 1.1])),
                Twist(Frame([0.0, 0.0, 0.0], [0.0, 0.0, 0.2]), 0.3),
                Bend(Frame([0.1, -1.5, 0.0], [0.0, 0.3, 0.0]), 0.25),
            )
        ),
        # a limb twisted and bent in its own frame, then stretched and turned 77 degrees
        # as a whole: in either order of the twist and the bend
        "turned, twisted first": Composite(
            (
                Twist(Frame([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]), 0.3),
                Bend(Frame([0.1, -2.0, 0.0], [0.0, 0.3, 0.0]), 0.25),
                PolarAffine(c, [0.3, 0.5, 0.0], [0.5, 0.0, 1.25], np.diag([1.3, 1.5, 1.1])),
            )
        ),
        "turned, bent first": Composite(
            (
                Bend(Frame([0.1, -2.0, 0.0], [0.0, 0.3, 0.0]), 0.25),
                Twist(Frame([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]), 0.3),
                PolarAffine(c, [0.3, 0.5, 0.0], [0.5, 0.0, 1.25], np.diag([1.3, 1.5, 1.1])),
            )
        ),
        "growth": Composite(
            (
                PolarAffine(c, [0.0, 3.0, 0.0], [0.0, 0.0, 0.2], np.diag([1.6, 3.5, 1.4])),
                Bend(Frame([0.0, -4.0, 0.0], [0.0, 0.0, 0.0]), 0.08),
            )
        ),
    }


def _spread(points: np.ndarray, k: int) -> np.ndarray:
    """Indices (k,) of points spread over ``points`` (farthest-point order from the top)."""
    chosen = [int(np.argmax(points[:, 1]))]
    d = np.linalg.norm(points - points[chosen[0]], axis=1)
    while len(chosen) < k:
        i = int(np.argmax(d))
        chosen.append(i)
        d = np.minimum(d, np.linalg.norm(points - points[i], axis=1))
    return np.array(chosen)


def known_cases(level: int = 4, names: Sequence[str] | None = None) -> list[Case]:
    """Every known trajectory with the source's connectivity and remeshed."""
    src = _body(level, 0.0)
    other = _body(level, 0.37)  # the same surface, other vertices
    lm = src.V[_spread(src.V, 16)]
    out = []
    for name, truth in _truths().items():
        if names is not None and name not in names:
            continue
        same = Mesh(truth.apply(src.V, 1.0), src.F)
        remeshed = Mesh(truth.apply(other.V, 1.0), other.F)
        end = truth.apply(lm, 1.0)
        out.append(Case(f"{name}", "known", src, same, lm, end, truth=truth))
        out.append(Case(f"{name} (remeshed)", "known", src, remeshed, lm, end, truth=truth))
    return out
