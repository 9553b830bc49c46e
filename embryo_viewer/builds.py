"""A project's morphs built, or read from its saved build: what the app and the
command line ask for.

This is the one place that runs the method on a project: :func:`build_project` hands
the project's meshes, paired landmarks, partitions and settings to
:func:`~embryo_viewer.core.morph.build.build_morphs`; :func:`cached_morphs` reads the
saved build when it is up to date (:mod:`~embryo_viewer.io.morph_cache`) and builds
and saves it otherwise. The file layer (:mod:`embryo_viewer.io`) reads and writes;
it never builds.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.geometry.proxy import Proxy, cluster_proxy
from embryo_viewer.core.morph.build import build_morphs
from embryo_viewer.core.morph.morph import METHODS, Morph
from embryo_viewer.io.morph_cache import morph_key, read_cache, write_cache
from embryo_viewer.io.partitions import check_ready
from embryo_viewer.io.project import Project

__all__ = [
    "STAND_IN_ABOVE",
    "STAND_IN_FACES",
    "Built",
    "StandIn",
    "build_project",
    "cached_morphs",
    "stand_in_of",
]

#: a source with more triangles than this is dragged as a stand-in of STAND_IN_FACES
STAND_IN_ABOVE = 200_000
STAND_IN_FACES = 40_000


def build_project(
    project: Project,
    methods: Sequence[str] = METHODS,
    progress: Callable[[int, int, str], None] | None = None,
) -> dict[str, Morph]:
    """The project's morphs by method (:func:`~embryo_viewer.core.morph.build.build_morphs`
    on its meshes, paired landmarks and partitions, mending pleats if its
    ``mend_folds``, with its trajectory correction).

    Raises:
        InputError: partitions not ready (named with the project file), landmarks that
            cannot be fitted.
    """
    if project.partitions is not None:
        check_ready(project.source, project.target, project.partitions, project.path)
    src, dst = project.landmark_arrays()
    return build_morphs(
        project.source,
        project.target,
        src,
        dst,
        project.paired_names,
        methods,
        progress=progress,
        partitions=project.partitions,
        mend_folds=project.mend_folds,
        correction=project.correction,
    )


@dataclass(frozen=True)
class StandIn:
    """A coarse stand-in of a large source that the slider drags: ``mesh`` its vertices
    (source indices) and triangles, ``morphs`` each method's morph restricted to them."""

    mesh: Proxy
    morphs: dict[str, Morph]

    def positions(self, method: str, t: float) -> np.ndarray:
        """(k, 3) the stand-in's vertices under ``method`` at time ``t``."""
        return self.morphs[method].evaluate(t)


def stand_in_of(source: Mesh, morphs: dict[str, Morph]) -> StandIn | None:
    """The stand-in of ``source`` (about :data:`STAND_IN_FACES` triangles) for a source
    of more than :data:`STAND_IN_ABOVE`, else None."""
    if source.n_faces <= STAND_IN_ABOVE:
        return None
    mesh = cluster_proxy(source.V, source.F, STAND_IN_FACES)
    restricted = {m: morph.restricted(mesh.keep, mesh.faces) for m, morph in morphs.items()}
    return StandIn(mesh, restricted)


@dataclass(frozen=True)
class Built:
    """Morphs by method, and where they come from.

    Attributes:
        morphs: by method.
        cached: True when read from a cache, False when built now.
        path: the cache read or written (None: none written).
        note: one line for the user ('' when all went as expected): why a cache
            found was not used, or why the new one could not be saved.
        stand_in: what the slider drags for a large source (:func:`stand_in_of`; None
            unless asked for and the source is large).
    """

    morphs: dict[str, Morph]
    cached: bool
    path: Path | None
    note: str = ""
    stand_in: StandIn | None = None


def cached_morphs(
    project: Project,
    methods: Sequence[str] = METHODS,
    progress: Callable[[int, int, str], None] | None = None,
    use_cache: bool = True,
    saved: bool = True,
    stand_in: bool = False,
) -> Built:
    """The morphs ``methods`` of ``project``: from its cache when the key matches,
    else built (``progress`` as for the build) and saved for next time (beside the
    project only when it is ``saved``: as its file says); with ``stand_in``, the
    stand-in of a large source too (:func:`stand_in_of`).

    Raises:
        InputError: what the build raises (a failed build is not cached).
    """
    built = _cached(project, methods, progress, use_cache, saved)
    if not stand_in:
        return built
    return replace(built, stand_in=stand_in_of(project.source, built.morphs))


def _cached(
    project: Project,
    methods: Sequence[str],
    progress: Callable[[int, int, str], None] | None,
    use_cache: bool,
    saved: bool,
) -> Built:
    if not use_cache:
        return Built(build_project(project, methods, progress), False, None)
    key = morph_key(project)
    morphs, path, note = read_cache(project, key, methods)
    if morphs is not None:
        return Built(morphs, True, path)
    built = build_project(project, methods, progress)
    try:
        written = write_cache(project, built, key, saved)
    except OSError as exc:
        failed = f"the morphs could not be saved for next time ({exc})"
        return Built(built, False, None, f"{note}; {failed}" if note else failed)
    return Built(built, False, written, note)
