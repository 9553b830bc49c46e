"""A morph assembled from per-partition pieces, averaged at the junctions."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from embryo_viewer.core.correspond.correspondence import Correspondence
from embryo_viewer.core.correspond.junctions import junction_mean
from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.evaluate.criterion import (
    CriterionResult,
    evaluate_trajectory,
)
from embryo_viewer.core.morph.candidates import Choice
from embryo_viewer.core.morph.trajectory import LINEAR, TrajectoryEvaluator
from embryo_viewer.core.warp.deform import Composite
from embryo_viewer.core.warp.fit import (
    FitResult,
)

__all__ = ["PartitionedMorph", "Piece"]


@dataclass
class Piece:
    """One partition's part of a morph: its source vertices ``verts`` (k,) int64, their
    targets ``H`` (k, 3) float64, the fit its W' (``warp``) comes from and which
    landmarks it used (``fit_scope``), its correspondence, its trajectory's choice, and
    its triangles ``faces`` (f, 3) int64 in the indices of ``verts``."""

    pid: int
    verts: np.ndarray  # source vertex indices of this partition
    H: np.ndarray  # (k, 3) target positions
    warp: Composite | None
    fit: FitResult | None
    fit_scope: str
    correspondence: Correspondence | None
    evaluator: TrajectoryEvaluator | None = None
    choice: Choice | None = None
    faces: np.ndarray | None = None  # (f, 3) the piece's triangles, in verts' indices

    @property
    def residual(self) -> np.ndarray | None:
        """(k, 3) the proposed trajectory's correction (see :mod:`trajectory`)."""
        return None if self.evaluator is None else self.evaluator.correction


class PartitionedMorph:
    """W(t) assembled from per-partition pieces, averaged at junctions.

    Attributes:
        method: "linear" or "proposed".
        V: (n, 3) source positions; H: (n, 3) averaged target positions.
        fit: the fit of the largest partition (for reports); ``fits`` holds all.
    """

    def __init__(self, method: str, V: np.ndarray, pieces: list[Piece], spec: PartitionSpec):
        self.method = method
        self.V = np.asarray(V, dtype=np.float64)
        self.pieces = pieces
        self.spec = spec
        self.H, self.counts = junction_mean(len(self.V), pieces, {p.pid: p.H for p in pieces})
        if method == "proposed":
            pieces = [replace(p) for p in pieces]  # the evaluators are this morph's own
            for p in pieces:
                traj = p.choice.chosen if p.choice is not None else LINEAR
                p.evaluator = TrajectoryEvaluator(traj, self.V[p.verts], p.H, p.faces)
            self.pieces = pieces
        largest = max(pieces, key=lambda p: len(p.verts))
        self.fit = largest.fit if method == "proposed" else None
        self.warp = largest.warp if method == "proposed" else None
        self.choice = largest.choice if method == "proposed" else None

    @property
    def fits(self) -> dict[str, FitResult | None]:
        return {self.spec.name(p.pid): p.fit for p in self.pieces}

    @property
    def choices(self) -> dict[str, Choice | None]:
        """Each partition's trajectory choice, by name."""
        return {self.spec.name(p.pid): p.choice for p in self.pieces}

    def evaluate(self, t: float) -> np.ndarray:
        """(n, 3) float64 positions at time t (exactly V at 0, H at 1)."""
        t = float(t)
        if t == 0.0:
            return np.array(self.V)
        if t == 1.0:
            return np.array(self.H)
        if self.method == "linear":
            return (1.0 - t) * self.V + t * self.H
        acc = np.zeros_like(self.V)
        for p in self.pieces:
            assert p.evaluator is not None
            acc[p.verts] += p.evaluator(t)
        acc /= self.counts[:, None]
        return acc

    def evaluate_criterion(
        self,
        edges: np.ndarray,
        steps: int = 100,
        eps: float = 1e-6,
        observed: np.ndarray | None = None,
        progress: Callable[[int, int], None] | None = None,
    ) -> CriterionResult:
        return evaluate_trajectory(self.evaluate, edges, steps, eps, observed, progress)

    def independent(self) -> PartitionedMorph:
        """The same morph with evaluators of its own, to evaluate from another thread."""
        pieces = [replace(p, evaluator=None) for p in self.pieces]
        return PartitionedMorph(self.method, self.V, pieces, self.spec)

    def restricted(self, keep: np.ndarray, faces: np.ndarray) -> PartitionedMorph:
        """This morph of the source vertices ``keep`` (k,) only, with triangles ``faces``
        (f, 3) in their indices (a stand-in, :mod:`~embryo_viewer.core.geometry.proxy`): the
        same positions as ``evaluate(t)[keep]``, except where a piece takes the ARAP
        form, solved on ``faces``. Its ``spec`` stays the whole mesh's (for the names)."""
        keep = np.asarray(keep, dtype=np.int64)
        local = np.full(len(self.V), -1, dtype=np.int64)
        local[keep] = np.arange(len(keep))
        pieces = []
        for p in self.pieces:
            mine = local[p.verts]
            inside = mine >= 0
            if not inside.any():
                continue
            position = np.full(len(keep), -1, dtype=np.int64)
            position[mine[inside]] = np.arange(int(inside.sum()))
            own = faces[(position[faces] >= 0).all(axis=1)]
            pieces.append(
                replace(p, verts=mine[inside], H=p.H[inside], faces=position[own], evaluator=None)
            )
        return PartitionedMorph(self.method, self.V[keep], pieces, self.spec)
