"""What the document measures for the view, without Qt: the criterion over every edge
of a morph's W(t) (the non-monotone colouring, judged off the GUI thread)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from embryo_viewer.core.evaluate.criterion import vertex_flags
from embryo_viewer.core.geometry.mesh import Mesh

__all__ = ["Judged", "judge_edges"]


@dataclass(frozen=True)
class Judged:
    """The criterion over a morph's W(t): ``flags`` (n,) bool the vertices on an edge
    whose length is not monotone, ``bad`` of the ``edges`` edges are not."""

    flags: np.ndarray
    bad: int
    edges: int


def judge_edges(morph: Any, source: Mesh, steps: int = 50) -> Judged:
    """Every edge of ``source`` under ``morph``'s W(t) at ``steps`` steps (the criterion,
    :func:`~embryo_viewer.core.evaluate.criterion.evaluate_trajectory`); run on a morph of
    the thread's own (``morph.independent()``)."""
    crit = morph.evaluate_criterion(source.edges, steps=steps)
    flags = vertex_flags(~crit.monotone, source.edges, source.n_vertices)
    return Judged(flags, crit.non_monotone_edges, crit.edges)
