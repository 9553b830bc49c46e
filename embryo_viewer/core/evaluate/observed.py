"""The edges Fig. 4 observes when the user picked none: the most non-monotone ones
under linear interpolation, spread over the mesh."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from embryo_viewer.core.evaluate.criterion import edge_lengths, edge_rates
from embryo_viewer.core.geometry.mesh import Mesh

__all__ = ["SPREAD", "choose_observed_edges"]

#: the picked edges' midpoints lie at least this fraction of the diagonal apart, so
#: that the plot shows several places, not one crease four times
SPREAD = 0.1


def choose_observed_edges(
    linear: Callable[[float], np.ndarray], mesh: Mesh, count: int = 4, steps: int = 100
) -> np.ndarray:
    """(count, 2) int64: ``count`` edges of ``mesh`` that are most non-monotone under
    the linear morph ``linear(t)`` (n, 3).

    Among the edges whose rate changes sign over ``steps`` steps, those with the
    largest swing (max rate - min rate), each at least :data:`SPREAD` of the
    bounding-box diagonal from the ones already picked.
    """
    edges = mesh.edges
    lengths = np.stack([edge_lengths(linear(k / steps), edges) for k in range(steps + 1)])
    rates = edge_rates(lengths)
    swing = np.where(
        (rates.max(axis=0) > 1e-6) & (rates.min(axis=0) < -1e-6),
        rates.max(axis=0) - rates.min(axis=0),
        0.0,
    )
    order = np.argsort(-swing)
    mid = 0.5 * (mesh.V[edges[:, 0]] + mesh.V[edges[:, 1]])
    picked: list[int] = []
    gap = SPREAD * mesh.bbox_diagonal
    for i in order:
        if all(np.linalg.norm(mid[i] - mid[j]) >= gap for j in picked):
            picked.append(int(i))
        if len(picked) == count:
            break
    return edges[picked]
