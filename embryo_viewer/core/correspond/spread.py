"""Area-spreading disk maps: a harmonic disk map re-weighted until no region is crowded.

A harmonic map of a long partition (a limb cut at the shoulder) crowds its far
end exponentially: on the bundled stage-23 limb the hand, digits included,
gets about 1e-10 of the disk's area per unit of surface area compared with the
shoulder. Two such maps overlaid can then only match the digits through a
handful of source vertices, and the morph misses them.

:func:`spread_disk_map` fixes the boundary on the circle and solves a Tutte
embedding with positive edge weights ``w_ij = sum over the two triangles of
s_f max(cot, eps)``. Each round multiplies every triangle's factor ``s_f`` by
its density ``rho_f = (uv area share) / (surface area share)``: a crowded
triangle (rho < 1) gets weaker springs and its region opens up. With positive
weights on a convex boundary every round is an embedding (Tutte's theorem), so
the result never folds. It converges to a map whose area density is near 1
everywhere (an approximately equiareal map); it is not itself harmonic.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from embryo_viewer.core.correspond.harmonic import (
    DirichletSystem,
    corner_cotangents,
    corner_laplacian,
    signed_areas_2d,
)
from embryo_viewer.core.geometry.mesh import Mesh

__all__ = ["SpreadMap", "spread_disk_map"]

#: smallest cotangent weight kept (relative): obtuse angles would give negative weights
MIN_COT = 0.05


@dataclass(frozen=True)
class SpreadMap:
    """Result of :func:`spread_disk_map`.

    Attributes:
        U: (n, 2) float64 disk positions, boundary as given, no folded triangle.
        L: (n, n) sparse Laplacian of the final weights (rows sum to 0; off-diagonal
            >= 0 once re-weighted): the smoothing under which this map is the minimiser.
        log_density: (m,) log of each triangle's density (0: same share of area in the
            disk as on the surface).
        rounds: re-weighting rounds made (0: the harmonic map was not crowded).
    """

    U: np.ndarray
    L: sp.csr_matrix
    log_density: np.ndarray
    rounds: int


def spread_disk_map(
    mesh: Mesh,
    loop: np.ndarray,
    boundary_uv: np.ndarray,
    rounds: int = 12,
    tolerance: float = 2.5,
) -> SpreadMap:
    """An embedding of the disk ``mesh`` with the boundary ``loop`` (b,) at
    ``boundary_uv`` (b, 2) (convex, e.g. on the unit circle) and no crowded region.

    Starts from the cotangent harmonic map (the clamped weights if it folds), then
    re-weights; stops after ``rounds`` re-weightings, or earlier once 99% of the
    area has a density above ``exp(-tolerance)``.
    """
    V, F = mesh.V, mesh.F
    n = len(V)
    inner = np.setdiff1d(np.arange(n), loop)
    cot = corner_cotangents(V, F)
    base = np.maximum(cot, MIN_COT)
    area = mesh.face_areas
    share = area / max(area.sum(), 1e-300)
    s = np.ones(len(F))
    U = np.zeros((n, 2))
    U[loop] = boundary_uv
    log_rho = np.zeros(len(F))
    done = 0

    def solve(weights: np.ndarray) -> sp.csr_matrix:
        L = corner_laplacian(F, n, weights)
        if len(inner):
            U[inner] = DirichletSystem(L, loop, factor=False).solve(U[loop])
        return L

    # round 0 is the cotangent harmonic map itself when it folds nothing (on a flat
    # patch with its own boundary that is the identity)
    L = solve(cot)
    if (signed_areas_2d(U, F) <= 0).any():
        L = solve(base)
    for done in range(1, rounds + 2):
        uv = np.maximum(signed_areas_2d(U, F), 1e-300)
        log_rho = np.log(uv / uv.sum()) - np.log(np.maximum(share, 1e-300))
        order = np.argsort(log_rho)
        low = log_rho[order[np.searchsorted(np.cumsum(share[order]), 0.01)]]
        if done > rounds or low > -tolerance:
            break
        s = s * np.exp(np.clip(log_rho, -7.0, 7.0))
        s /= np.exp(np.mean(np.log(s)))  # keep the weights near 1 (scale-free)
        L = solve(base * s[:, None])
    return SpreadMap(U, L, log_rho, done - 1)
