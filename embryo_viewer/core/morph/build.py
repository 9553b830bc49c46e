"""The build of a project's morphs: one method or all, of a target with the source's
connectivity (one piece) or with its own (the whole method, :mod:`partitioned`).

The morph itself, W(t), is :class:`~embryo_viewer.core.morph.morph.Morph`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.choice import choose_trajectory
from embryo_viewer.core.morph.morph import METHODS, Morph
from embryo_viewer.core.morph.partitioned import build_partitioned_morphs
from embryo_viewer.core.morph.projection import gated
from embryo_viewer.core.morph.trajectory import CORRECTIONS
from embryo_viewer.core.warp.fit import fit_landmarks
from embryo_viewer.core.warp.landmarks import shape_sample
from embryo_viewer.errors import InputError

__all__ = ["build_morphs"]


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
) -> dict[str, Morph]:
    """Build the requested morphs of ``source`` onto ``target``.

    A target with the source's connectivity and no partitions: ``H = V'``
    and one W'. Otherwise the whole method: per-partition W', harmonic-map
    correspondence, averaging at the junctions (:mod:`partitioned`); there
    ``mend_folds`` mends the pleats too (slower; H = V' has none to mend).
    ``correction`` (a key of :data:`~embryo_viewer.core.morph.trajectory.CORRECTIONS`)
    names the forms of the correction the proposed trajectory may take
    (:func:`~embryo_viewer.core.morph.choice.choose_trajectory`). The methods and the
    correction are checked here, once, before any work.

    Raises:
        InputError: bad partitions, or landmarks that cannot be fitted (FitError).
    """
    for method in methods:
        if method not in METHODS:
            raise InputError(f"unknown method {method!r}; choose from {', '.join(METHODS)}")
    if correction not in CORRECTIONS:
        raise InputError(f"unknown correction {correction!r}; choose from {', '.join(CORRECTIONS)}")
    if partitions is not None or not source.same_connectivity(target):
        built = build_partitioned_morphs(
            source,
            target,
            landmarks_source,
            landmarks_target,
            names=names,
            spec=partitions,
            methods=methods,
            progress=progress,
            mend_folds=mend_folds,
            correction=correction,
        )
        return _projected(built, source, progress)
    h = np.array(target.V)  # the same connectivity: each vertex's target is its twin
    V = np.array(source.V)
    out: dict[str, Morph] = {}
    for method in methods:
        if method != "proposed":
            out[method] = Morph.whole(method, V, h, faces=source.F)
            continue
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
        out[method] = Morph.whole("proposed", V, h, faces=source.F, fit=fit, choice=choice)
    return _projected(out, source, progress)


def _projected(
    morphs: dict[str, Morph],
    source: Mesh,
    progress: Callable[[int, int, str], None] | None,
) -> dict[str, Morph]:
    """The build with the proposed morph's monotone projection, where it helps
    (:func:`~embryo_viewer.core.morph.projection.gated`)."""
    proposed = morphs.get("proposed")
    if proposed is None:
        return morphs
    projection = gated(proposed.evaluate, source.V, source.edges, source.F)
    if progress is not None:
        progress(1, 1, "monotone projection")
    return {**morphs, "proposed": proposed.projected(projection)}
