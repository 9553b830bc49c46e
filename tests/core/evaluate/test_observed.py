"""The edges Fig. 4 observes by default: sign-changing under linear, the largest swings,
spread over the mesh."""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.evaluate.criterion import edge_lengths, edge_rates
from embryo_viewer.core.evaluate.observed import SPREAD, choose_observed_edges
from embryo_viewer.io.project import load_project
from tests.resources import DEMO


def _rates(path, edges: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    return edge_rates(np.stack([edge_lengths(path(k / 50), edges) for k in range(51)]))


def test_the_default_edges_change_sign_under_linear_and_lie_apart() -> None:
    project = load_project(DEMO)  # one connectivity: vertex i goes to vertex i
    V, H = project.source.V, project.target.V

    def linear(t: float) -> np.ndarray:
        return (1.0 - t) * V + t * H

    picked = choose_observed_edges(linear, project.source, 4, 50)
    assert picked.shape == (4, 2)
    rates = _rates(linear, picked)
    assert ((rates.max(axis=0) > 1e-6) & (rates.min(axis=0) < -1e-6)).all()
    mid = 0.5 * (V[picked[:, 0]] + V[picked[:, 1]])
    gaps = np.linalg.norm(mid[:, None] - mid[None], axis=2)[np.triu_indices(4, 1)]
    assert gaps.min() >= SPREAD * project.source.bbox_diagonal
    # the largest swing of all the sign-changing edges is among them
    edges = project.source.edges
    every = _rates(linear, edges)
    changing = (every.max(axis=0) > 1e-6) & (every.min(axis=0) < -1e-6)
    top = edges[int(np.argmax(np.where(changing, every.max(axis=0) - every.min(axis=0), 0.0)))]
    assert any((p == top).all() for p in picked)
