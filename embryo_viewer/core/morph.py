"""The morph W(t): the fitted trajectory and the linear baseline (METHOD.md §3).

For a vertex ``v`` of the source with target position ``h_v = H(W'(1) v)``::

    proposed:  W(t) v = W'(t) v + t (h_v - W'(1) v)
    linear:    W(t) v = (1 - t) v + t h_v

so ``W(0) = V`` and ``W(1) = H`` for both. All solving happens when the morph
is built; :meth:`Morph.evaluate` only applies W'(t) (through a
:class:`~embryo_viewer.core.warp_eval.WarpEvaluator`), cheap enough to follow
a slider. A Morph keeps work buffers: use one Morph from one thread at a time.

When the target shares the source's connectivity, ``h_v = V'_v``; a target
with its own connectivity (or any project with partitions) goes through
:mod:`embryo_viewer.core.partitioned` (harmonic maps per partition).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from embryo_viewer.core.criterion import CriterionResult, evaluate_trajectory
from embryo_viewer.core.deform import Composite
from embryo_viewer.core.fit import FitResult, fit_landmarks
from embryo_viewer.core.mesh import Mesh
from embryo_viewer.core.partitioned import PartitionedMorph, PartitionSpec, build_partitioned_morphs
from embryo_viewer.core.warp_eval import WarpEvaluator
from embryo_viewer.errors import InputError

__all__ = ["METHODS", "Morph", "build_morphs", "correspondence"]

METHODS = ("linear", "proposed")


def correspondence(source: Mesh, target: Mesh) -> np.ndarray:
    """Target position of every source vertex, (n, 3) float64.

    Raises:
        InputError: the target has its own connectivity (different vertex
            count or faces); that needs the harmonic-map fitting.
    """
    if source.same_connectivity(target):
        return np.array(target.V)
    raise InputError(
        f"target {target.name!r} does not share the source's connectivity "
        f"({target.n_vertices} vertices / {target.n_faces} faces vs {source.n_vertices} / "
        f"{source.n_faces}); morphing between meshes with their own connectivity needs the "
        "harmonic-map correspondence, which this version does not have yet"
    )


@dataclass(frozen=True, eq=False)
class Morph:
    """A morph of the source vertices ``V`` (n, 3) to their targets ``H`` (n, 3).

    Attributes:
        method: "linear" or "proposed".
        V: (n, 3) float64 source positions.
        H: (n, 3) float64 target position of each source vertex.
        warp: the fitted W' (proposed only).
        fit: the fitting result (proposed only).
    """

    method: str
    V: np.ndarray
    H: np.ndarray
    warp: Composite | None = None
    fit: FitResult | None = None

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {self.method!r}")
        if self.method == "proposed":
            if self.warp is None:
                raise ValueError("the proposed method needs a fitted warp")
            residual = self.H - self.warp.apply(self.V, 1.0)
        else:
            residual = self.H - self.V
        residual.setflags(write=False)
        object.__setattr__(self, "_residual", residual)
        evaluator = WarpEvaluator(self.warp, self.V) if self.warp is not None else None
        object.__setattr__(self, "_evaluator", evaluator)

    @property
    def residual(self) -> np.ndarray:
        """(n, 3) float64 the part moved linearly: ``H - W'(1) V`` (or ``H - V``)."""
        return self._residual  # type: ignore[attr-defined]

    def evaluate(self, t: float) -> np.ndarray:
        """Positions (n, 3) float64 at time ``t`` (exactly V at 0 and H at 1)."""
        t = float(t)
        if t == 0.0:
            return np.array(self.V)
        if t == 1.0:
            return np.array(self.H)
        if self.method == "linear":
            res = self.residual * t
            res += self.V
            return res
        res = self._evaluator(t)  # type: ignore[attr-defined]
        res += t * self.residual
        return res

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


def build_morphs(
    source: Mesh,
    target: Mesh,
    landmarks_source: np.ndarray,
    landmarks_target: np.ndarray,
    names: Sequence[str] | None = None,
    methods: Sequence[str] = METHODS,
    progress: Callable[[int, int, str], None] | None = None,
    partitions: PartitionSpec | None = None,
    mend_folds: bool = False,
) -> dict[str, Morph | PartitionedMorph]:
    """Build the requested morphs of ``source`` onto ``target``.

    A target with the source's connectivity and no partitions: ``H = V'``
    and one W'. Otherwise the whole method: per-partition W', harmonic-map
    correspondence, averaging at the junctions (:mod:`partitioned`); there
    ``mend_folds`` mends the pleats too (slower; H = V' has none to mend).

    Raises:
        InputError: bad partitions, or landmarks that cannot be fitted (FitError).
    """
    for method in methods:
        if method not in METHODS:
            raise InputError(f"unknown method {method!r}; choose from {', '.join(METHODS)}")
    if partitions is not None or not source.same_connectivity(target):
        return dict(
            build_partitioned_morphs(
                source,
                target,
                landmarks_source,
                landmarks_target,
                names,
                partitions,
                methods,
                progress,
                mend_folds,
            )
        )
    h = correspondence(source, target)
    out: dict[str, Morph | PartitionedMorph] = {}
    for method in methods:
        if method == "linear":
            out[method] = Morph("linear", np.array(source.V), h)
        else:
            fit = fit_landmarks(landmarks_source, landmarks_target, names, progress=progress)
            out[method] = Morph("proposed", np.array(source.V), h, fit.deformation, fit)
    return out
