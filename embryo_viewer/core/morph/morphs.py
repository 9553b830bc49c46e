"""The morph W(t): the fitted trajectory, the linear baseline and ARAP (METHOD.md §3).

For a vertex ``v`` of the source with target position ``h_v = H(W'(1) v)``::

    proposed:  W(t) v = W'(t) v + t (h_v - W'(1) v)        (additive correction)
           or  W(t) v = W'(t)(v + t (W'(1)^-1 h_v - v))    (correction with the body)
    linear:    W(t) v = (1 - t) v + t h_v
    arap:      as-rigid-as-possible interpolation of V to H (:mod:`arap`)

so ``W(0) = V`` and ``W(1) = H`` for all. The proposed W' and form are chosen by the
criterion among the fitted sequences and the identity
(:func:`~embryo_viewer.core.morph.choice.choose_trajectory`). All solving happens when
the morph is built; :meth:`Morph.evaluate` is cheap enough to follow a slider. A
Morph keeps work buffers: use one Morph from one thread at a time.

When the target shares the source's connectivity, ``h_v = V'_v``; a target
with its own connectivity (or any project with partitions) goes through
:mod:`embryo_viewer.core.morph.partitioned` (harmonic maps per partition).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np

from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.evaluate.criterion import CriterionResult, evaluate_trajectory
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.candidates import Choice
from embryo_viewer.core.morph.choice import choose_trajectory
from embryo_viewer.core.morph.partitioned import build_partitioned_morphs
from embryo_viewer.core.morph.piecewise import PartitionedMorph
from embryo_viewer.core.morph.trajectory import (
    ARAP,
    CORRECTIONS,
    LINEAR,
    Trajectory,
    TrajectoryEvaluator,
)
from embryo_viewer.core.warp.deform import Composite
from embryo_viewer.core.warp.fit import FitResult, fit_landmarks
from embryo_viewer.core.warp.landmarks import shape_sample
from embryo_viewer.errors import InputError

__all__ = ["METHODS", "Morph", "build_morphs", "correspondence"]

METHODS = ("linear", "proposed", "arap")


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
        method: "linear", "proposed" or "arap".
        V: (n, 3) float64 source positions.
        H: (n, 3) float64 target position of each source vertex.
        warp: the W' the proposed W(t) follows (None: the identity, when the
            criterion chose the linear morph, or for "linear").
        fit: the fitting result (proposed only).
        form: the correction's form ("additive" or "body", see
            :mod:`~embryo_viewer.core.morph.trajectory`).
        choice: how the trajectory was chosen (proposed only; None when given).
    """

    method: str
    V: np.ndarray
    H: np.ndarray
    warp: Composite | None = None
    fit: FitResult | None = None
    form: str = "additive"
    choice: Choice | None = None
    faces: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {self.method!r}")
        if self.method == "proposed" and self.warp is None and self.choice is None:
            raise ValueError("the proposed method needs a fitted warp or a choice")
        if self.method == "arap" and self.faces is None:
            raise ValueError("the arap method needs the triangles")
        if self.method == "linear":
            traj = LINEAR
        elif self.method == "arap":
            traj = ARAP
        elif self.choice is not None:
            traj = self.choice.chosen
            object.__setattr__(self, "warp", traj.warp)
            object.__setattr__(self, "form", traj.form)
        else:
            traj = Trajectory(self.warp, self.form, "given")
        object.__setattr__(self, "trajectory", traj)

    @cached_property
    def _evaluator(self) -> TrajectoryEvaluator:
        """Built when first asked for (the ARAP form factorises its Laplacian)."""
        return TrajectoryEvaluator(self.trajectory, self.V, self.H, self.faces)  # type: ignore[attr-defined]

    @property
    def choices(self) -> dict[str, Choice | None]:
        """The trajectory's choice by piece name, as a partitioned morph gives them
        ("whole mesh"; empty when the trajectory was given)."""
        return {"whole mesh": self.choice} if self.choice is not None else {}

    @property
    def residual(self) -> np.ndarray:
        """(n, 3) float64 the correction: ``H - W'(1) V`` (additive), ``H - V`` (linear,
        arap), or ``W'(1)^-1 H - V`` (body)."""
        return self._evaluator.correction

    def evaluate(self, t: float) -> np.ndarray:
        """Positions (n, 3) float64 at time ``t`` (exactly V at 0 and H at 1)."""
        return self._evaluator(t)

    def independent(self) -> Morph:
        """The same morph with work buffers of its own, to evaluate from another thread."""
        return replace(self)

    def restricted(self, keep: np.ndarray, faces: np.ndarray) -> Morph:
        """This morph of the vertices ``keep`` (k,) only, with triangles ``faces`` (f, 3)
        in their indices (a stand-in, :mod:`~embryo_viewer.core.geometry.proxy`): the same
        positions as ``evaluate(t)[keep]``, except for the ARAP form, which is solved on
        ``faces``."""
        return replace(self, V=self.V[keep], H=self.H[keep], faces=faces)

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
    correction: str = "auto",
) -> dict[str, Morph | PartitionedMorph]:
    """Build the requested morphs of ``source`` onto ``target``.

    A target with the source's connectivity and no partitions: ``H = V'``
    and one W'. Otherwise the whole method: per-partition W', harmonic-map
    correspondence, averaging at the junctions (:mod:`partitioned`); there
    ``mend_folds`` mends the pleats too (slower; H = V' has none to mend).
    ``correction`` ("auto", "additive" or "body") is the form of the correction the
    proposed trajectory may take (:func:`~embryo_viewer.core.morph.choice.choose_trajectory`).

    Raises:
        InputError: bad partitions, or landmarks that cannot be fitted (FitError).
    """
    for method in methods:
        if method not in METHODS:
            raise InputError(f"unknown method {method!r}; choose from {', '.join(METHODS)}")
    if correction not in CORRECTIONS:
        raise InputError(
            f"unknown correction {correction!r}; choose from {', '.join(CORRECTIONS)}"
        )
    if partitions is not None or not source.same_connectivity(target):
        inner = [m for m in methods if m != "arap"] or ["linear"]
        built: dict[str, Morph | PartitionedMorph] = dict(
            build_partitioned_morphs(
                source,
                target,
                landmarks_source,
                landmarks_target,
                names,
                partitions,
                inner,
                progress,
                mend_folds,
                correction,
            )
        )
        if "arap" in methods:
            H = next(iter(built.values())).H
            built["arap"] = Morph("arap", np.array(source.V), H, faces=source.F)
        return {m: built[m] for m in methods}
    h = correspondence(source, target)
    out: dict[str, Morph | PartitionedMorph] = {}
    for method in methods:
        if method == "linear":
            out[method] = Morph("linear", np.array(source.V), h)
        elif method == "arap":
            out[method] = Morph("arap", np.array(source.V), h, faces=source.F)
        else:
            fit = fit_landmarks(
                landmarks_source,
                landmarks_target,
                names,
                progress=progress,
                shape=shape_sample(source.V),
            )
            choice = choose_trajectory(
                source.V, h, source.edges, fit, source.F, CORRECTIONS[correction]
            )
            out[method] = Morph(
                "proposed", np.array(source.V), h, fit=fit, choice=choice, faces=source.F
            )
    return out
