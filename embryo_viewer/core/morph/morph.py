"""The morph W(t): pieces of the source, each on its own trajectory, averaged at the
junctions (METHOD.md §3).

For a vertex ``v`` of a piece with target position ``h_v`` (``H(W'(1) v)`` through the
piece's correspondence, or the target's own vertex when it shares the source's
connectivity)::

    proposed:  W(t) v = W'(t) v + t (h_v - W'(1) v)        (additive correction)
           or  W(t) v = W'(t)(v + t (W'(1)^-1 h_v - v))    (correction with the body)
    linear:    W(t) v = v + t (h_v - v)
    arap:      as-rigid-as-possible interpolation of V to H (:mod:`arap`)

so ``W(0) = V`` and ``W(1) = H`` for all. The proposed path may carry the moves of
its monotone projection (:mod:`~embryo_viewer.core.morph.projection`), 0 at both ends.
A vertex shared by several pieces (a junction) gets the mean of their positions at
every t; ``H`` is that mean at t = 1. The linear and ARAP morphs are of the whole mesh
to the averaged ``H``; the proposed one follows each piece's trajectory, chosen by
the criterion among the fitted sequences and the identity (:mod:`~embryo_viewer.core.morph.choice`).

A target with the source's connectivity and no partitions is one piece, the whole
mesh, with ``spec`` None. All solving happens when the morph is built;
:meth:`Morph.evaluate` is cheap enough to follow a slider. A Morph keeps work
buffers: use one Morph from one thread at a time (:meth:`Morph.independent` gives
another its own).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from embryo_viewer.core.correspond.correspondence import Correspondence
from embryo_viewer.core.correspond.junctions import junction_mean
from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.evaluate.criterion import CriterionResult, evaluate_trajectory
from embryo_viewer.core.morph.candidates import Choice
from embryo_viewer.core.morph.projection import Projection
from embryo_viewer.core.morph.trajectory import ARAP, LINEAR, Trajectory, TrajectoryEvaluator
from embryo_viewer.core.warp.deform import Composite
from embryo_viewer.core.warp.fit import FitResult

__all__ = ["METHODS", "WHOLE_MESH", "Morph", "Piece"]

METHODS = ("linear", "proposed", "arap")

#: the name of the one piece of a morph without partitions
WHOLE_MESH = "whole mesh"


@dataclass
class Piece:
    """One partition's part of a morph (or the whole mesh): its source vertices
    ``verts`` (k,) int64, their targets ``H`` (k, 3) float64, the fit its W' (``warp``)
    comes from and which landmarks it used (``fit_scope``), its correspondence (None
    when the target shares the source's connectivity), its trajectory's choice, and
    its triangles ``faces`` (f, 3) int64 in the indices of ``verts``."""

    pid: int
    verts: np.ndarray
    H: np.ndarray
    warp: Composite | None
    fit: FitResult | None
    fit_scope: str
    correspondence: Correspondence | None
    choice: Choice | None = None
    faces: np.ndarray | None = None

    @property
    def trajectory(self) -> Trajectory:
        """The proposed trajectory of this piece: the chosen one, else the linear morph."""
        return self.choice.chosen if self.choice is not None else LINEAR


class Morph:
    """W(t) of the source vertices ``V`` (n, 3) float64, assembled from ``pieces``.

    Attributes:
        method: "linear", "proposed" or "arap".
        V: (n, 3) float64 source positions; H: (n, 3) float64 their targets (the
            pieces' mean at the junctions); counts: (n,) how many pieces hold each.
        pieces: the pieces; spec: the partitions they are (None: one piece, the
            whole mesh); faces: (m, 3) int64 the source's triangles (the ARAP morph
            is solved on them).
        largest: the piece with the most vertices.
        fit, warp, choice: those of the largest piece (proposed only, else None);
            ``fits`` and ``choices`` hold every piece's by name.
    """

    def __init__(
        self,
        method: str,
        V: np.ndarray,
        pieces: list[Piece],
        spec: PartitionSpec | None = None,
        faces: np.ndarray | None = None,
        projection: Projection | None = None,
    ) -> None:
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {method!r}")
        if method == "arap" and faces is None:
            raise ValueError("the arap method needs the triangles")
        if not pieces:
            raise ValueError("a morph needs at least one piece")
        self.method = method
        if projection is not None and method != "proposed":
            raise ValueError("only the proposed morph is projected")
        self.projection = projection
        self.V = np.asarray(V, dtype=np.float64)
        self.spec = spec
        self.faces = faces
        self.H, self.counts = junction_mean(len(self.V), pieces, {p.pid: p.H for p in pieces})
        self._whole: TrajectoryEvaluator | None = None
        self.pieces = list(pieces)
        #: the pieces' evaluators (by index), this morph's own, built when first asked
        #: for (the ARAP form factorises a Laplacian)
        self._evaluators: dict[int, TrajectoryEvaluator] = {}
        self._in_order = len(pieces) == 1 and np.array_equal(
            pieces[0].verts, np.arange(len(self.V))
        )
        largest = max(pieces, key=lambda p: len(p.verts))
        self.largest = largest
        proposed = method == "proposed"
        self.fit = largest.fit if proposed else None
        self.warp = largest.warp if proposed else None
        self.choice = largest.choice if proposed else None

    @classmethod
    def whole(
        cls,
        method: str,
        V: np.ndarray,
        H: np.ndarray,
        faces: np.ndarray | None = None,
        fit: FitResult | None = None,
        choice: Choice | None = None,
    ) -> Morph:
        """The morph of ``V`` (n, 3) onto ``H`` (n, 3) as one piece, the whole mesh
        (``faces`` (m, 3) its triangles; ``fit`` and ``choice`` of the proposed one)."""
        V = np.asarray(V, dtype=np.float64)
        verts = np.arange(len(V), dtype=np.int64)
        warp = fit.deformation if fit is not None else None
        if warp is None and choice is not None:
            warp = choice.chosen.warp
        piece = Piece(
            0,
            verts,
            np.asarray(H, dtype=np.float64),
            warp,
            fit,
            "all landmarks",
            None,
            choice=choice,
            faces=faces,
        )
        return cls(method, V, [piece], None, faces)

    @classmethod
    def along(
        cls,
        V: np.ndarray,
        H: np.ndarray,
        warp: Composite,
        form: str = "additive",
        faces: np.ndarray | None = None,
    ) -> Morph:
        """The proposed morph of ``V`` onto ``H`` along a given W' ``warp`` with the
        correction's ``form`` (no fit, no choice by the criterion)."""
        choice = Choice(Trajectory(warp, form, "given"), reason="given")
        return cls.whole("proposed", V, H, faces, choice=choice)

    def name(self, piece: Piece) -> str:
        """The name of ``piece``: its partition's, or "whole mesh"."""
        return WHOLE_MESH if self.spec is None else self.spec.name(piece.pid)

    @property
    def fits(self) -> dict[str, FitResult | None]:
        """Each piece's fit, by name."""
        return {self.name(p): p.fit for p in self.pieces}

    @property
    def choices(self) -> dict[str, Choice | None]:
        """Each piece's trajectory choice, by name."""
        return {self.name(p): p.choice for p in self.pieces}

    def evaluate(self, t: float) -> np.ndarray:
        """(n, 3) float64 positions at time t (exactly V at 0, H at 1)."""
        t = float(t)
        if t == 0.0:
            return np.array(self.V)
        if t == 1.0:
            return np.array(self.H)
        if self.method != "proposed":
            if self._whole is None:
                traj = ARAP if self.method == "arap" else LINEAR
                self._whole = TrajectoryEvaluator(traj, self.V, self.H, self.faces)
            return self._whole(t)
        if self._in_order:  # one piece holding every vertex in order
            acc = self._evaluator(0)(t)
        else:
            acc = np.zeros_like(self.V)
            for i, p in enumerate(self.pieces):
                acc[p.verts] += self._evaluator(i)(t)
            acc /= self.counts[:, None]
        if self.projection is not None:
            acc[self.projection.verts] += self.projection.at(t)
        return acc

    def _evaluator(self, i: int) -> TrajectoryEvaluator:
        ev = self._evaluators.get(i)
        if ev is None:
            p = self.pieces[i]
            ev = self._evaluators[i] = TrajectoryEvaluator(
                p.trajectory, self.V[p.verts], p.H, p.faces
            )
        return ev

    def evaluate_criterion(
        self,
        edges: np.ndarray,
        steps: int = 100,
        eps: float = 1e-6,
        observed: np.ndarray | None = None,
        progress: Callable[[int, int], None] | None = None,
    ) -> CriterionResult:
        """The monotone-edge criterion over this morph (see :mod:`criterion`)."""
        return evaluate_trajectory(self.evaluate, edges, steps, eps, observed, progress)

    def independent(self) -> Morph:
        """The same morph with evaluators of its own, to evaluate from another thread."""
        return Morph(self.method, self.V, self.pieces, self.spec, self.faces, self.projection)

    def projected(self, projection: Projection | None) -> Morph:
        """This morph with the monotone ``projection``'s moves added to its path."""
        return Morph(self.method, self.V, self.pieces, self.spec, self.faces, projection)

    def restricted(self, keep: np.ndarray, faces: np.ndarray) -> Morph:
        """This morph of the source vertices ``keep`` (k,) only, with triangles ``faces``
        (f, 3) in their indices (a stand-in, :mod:`~embryo_viewer.core.geometry.proxy`):
        the same positions as ``evaluate(t)[keep]``, except where the ARAP form is
        taken, solved on ``faces``. Its ``spec`` stays the whole mesh's (for the names)."""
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
            pieces.append(replace(p, verts=mine[inside], H=p.H[inside], faces=position[own]))
        whole_faces = None if self.faces is None else faces
        moves = None if self.projection is None else self.projection.restricted(keep)
        return Morph(self.method, self.V[keep], pieces, self.spec, whole_faces, moves)
