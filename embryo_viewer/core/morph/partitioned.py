"""The whole method for meshes with their own connectivity (METHOD.md §3, steps 1-4).

1. Partitions: per-face labels with matching ids on source and target, each a disk.
   Source faces that stick out across a junction with all three corners on it
   (ears) are given to the partition across for the morph
   (:func:`~embryo_viewer.core.correspond.partitions.smooth_junctions`).
2. W'_p is fitted per partition from the landmarks that snap into it (a
   partition with fewer than 4 usable landmarks, or with landmarks in one plane to
   within :data:`FLAT_EDGES` of a mesh edge, uses the fit over all landmarks, and
   says so).
3. H_p: harmonic-map correspondence of the W'_p-deformed source partition onto
   the target partition (:mod:`correspond`); then, on the whole morph's path,
   the triangles turned over on it, or ending it degenerate, are mended on the target
   surface (:func:`~embryo_viewer.core.repair.mend.mend_on_surface`).
4. Junctions: a vertex shared by several partitions gets the average of the
   positions they give it, at every t; the mesh keeps the source's connectivity.

``W(t) v = W'_p(t) v + t (H_p(v) - W'_p(1) v)``; the linear baseline is
``v + t (H(v) - v)`` and the ARAP morph is solved on the whole mesh, both with the
same (averaged) H (:class:`~embryo_viewer.core.morph.morph.Morph`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from embryo_viewer.core.correspond.correspondence import Correspondence, harmonic_correspondence
from embryo_viewer.core.correspond.junctions import match_boundaries
from embryo_viewer.core.correspond.partition_spec import (
    PartitionSpec,
    auto_split,
    check_partitions,
    landmark_partitions,
)
from embryo_viewer.core.correspond.partitions import (
    partition_topology,
    smooth_junctions,
    submesh,
)
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.joint_choice import choose_trajectories
from embryo_viewer.core.morph.morph import METHODS, Morph, Piece
from embryo_viewer.core.morph.trajectory import (
    CORRECTIONS,
)
from embryo_viewer.core.parallel import Task, run_jobs, run_named
from embryo_viewer.core.repair.across import mend_job, mend_pieces
from embryo_viewer.core.repair.editor import MEND_COVER
from embryo_viewer.core.warp.deform import Composite
from embryo_viewer.core.warp.fit import (
    MODEL_GROUPS,
    FitResult,
    combine_model_groups,
    fit_landmarks,
    fit_model_group,
)
from embryo_viewer.core.warp.landmarks import flat_within, shape_sample
from embryo_viewer.errors import FitError, InputError

#: a partition's own landmarks whose RMS distance from their best plane is less than
#: this many mean edge lengths of the mesh (about how far snapping a point to its
#: nearest vertex moves it) are in one plane: its fit is the one over all landmarks
FLAT_EDGES = 0.5

__all__ = ["build_partitioned_morphs"]


def _fit_job(fit: Callable[..., Any], *args: Any) -> Any:
    """``fit(*args)`` (a landmark fit, a model group of one, or their combination; run
    in a worker process), or the FitError it raised, returned for the caller to judge."""
    try:
        return fit(*args)
    except FitError as exc:
        return exc


def _correspondence_job(
    source: Mesh,
    target: Mesh,
    source_labels: np.ndarray,
    target_labels: np.ndarray,
    pid: int,
    warp: Composite,
    src_lm: np.ndarray,
    dst_lm: np.ndarray,
) -> tuple[np.ndarray, Correspondence]:
    """H of partition ``pid`` (run in a worker process): its source vertices and the
    correspondence of its W'(1)-deformed source onto its target."""
    sub_s, verts = submesh(source, source_labels == pid)
    sub_t, _ = submesh(target, target_labels == pid)
    moved = Mesh(warp.apply(sub_s.V, 1.0), sub_s.F)
    moved_all = np.array(source.V)
    moved_all[verts] = moved.V
    match = match_boundaries(source, target, source_labels, target_labels, pid, moved_all)
    corr = harmonic_correspondence(moved, sub_t, warp.apply(src_lm, 1.0), dst_lm, match)
    return verts, corr


def build_partitioned_morphs(
    source: Mesh,
    target: Mesh,
    landmarks_source: np.ndarray,
    landmarks_target: np.ndarray,
    names: Sequence[str] | None = None,
    spec: PartitionSpec | None = None,
    methods: Sequence[str] = ("linear", "proposed"),
    progress: Callable[[int, int, str], None] | None = None,
    mend_folds: bool = False,
    correction: str = "auto",
) -> dict[str, Morph]:
    """The morphs of ``source`` onto ``target`` (each with its own connectivity).

    ``correction``: the forms of the correction the proposed trajectory may take
    (:data:`~embryo_viewer.core.morph.trajectory.CORRECTIONS`).

    ``mend_folds``: mend the pleats too (triangles folded against a neighbour at
    t = 1; slower, see :func:`mend_pieces`).

    Raises:
        InputError: bad partitions, landmarks in different partitions on the
            two sides, a closed surface that cannot be cut automatically, or
            landmarks that cannot be fitted.
    """
    src_lm = np.asarray(landmarks_source, dtype=np.float64).reshape(-1, 3)
    dst_lm = np.asarray(landmarks_target, dtype=np.float64).reshape(-1, 3)
    labels = list(names) if names is not None else [f"#{i + 1}" for i in range(len(src_lm))]
    if spec is None:
        one_s = np.zeros(source.n_faces, dtype=np.int64)
        one_t = np.zeros(target.n_faces, dtype=np.int64)
        if source.report.boundary_loops == 0 or target.report.boundary_loops == 0:
            if len(src_lm) == 0:
                raise InputError(
                    "a closed surface needs partitions (or at least one landmark to "
                    "cut it automatically)"
                )
            one_s, one_t = auto_split(source, src_lm[0]), auto_split(target, dst_lm[0])
            spec = PartitionSpec(one_s, one_t, {0: "near first landmark", 1: "far half"})
        else:
            spec = PartitionSpec(one_s, one_t, {0: "whole surface"})
    check_partitions(source, target, spec)
    ps = landmark_partitions(source, spec.source, src_lm)
    pt = landmark_partitions(target, spec.target, dst_lm)
    for i in np.flatnonzero(ps != pt):
        raise InputError(
            f"landmark {labels[i]!r} is in partition {spec.name(int(ps[i]))!r} on the "
            f"source but in {spec.name(int(pt[i]))!r} on the target"
        )
    # ears of the source junctions would end flattened on the target's junction curves
    # (the landmarks keep the partitions they were given above)
    smoothed, moved = smooth_junctions(source, spec.source)
    if moved and all(t.is_disk for t in partition_topology(source, smoothed).values()):
        spec = PartitionSpec(smoothed, spec.target, spec.names, moved)
    ids = sorted(np.unique(spec.source).tolist())
    inside = {pid: np.flatnonzero(ps == pid) for pid in ids}
    # W' is fitted for both methods: the linear baseline uses the same correspondence
    # H(W'(1) v) as the proposed one (as in the paper)
    # a partition's own landmarks in one plane to within how far snapping them to a
    # vertex moves them leave its stretch across the plane undetermined: the fit over
    # all landmarks then
    enough = [pid for pid in ids if 4 <= len(inside[pid]) < len(src_lm)]
    flat = [
        pid
        for pid in enough
        if flat_within(src_lm[inside[pid]], FLAT_EDGES * source.mean_edge_length)
        or flat_within(dst_lm[inside[pid]], FLAT_EDGES * target.mean_edge_length)
    ]
    own = [pid for pid in enough if pid not in flat]
    need_all = any(pid not in own for pid in ids)
    # the fit over all landmarks (the longest, in its independent model groups) first,
    # then the partitions' own fits
    n_groups = len(MODEL_GROUPS) if need_all else 0
    whole_shape = shape_sample(source.V)
    # the tasks by name: ("fit of all", g) the model groups of the fit over all
    # landmarks (the longest, first), ("fit", pid) a partition's own fit, ("H", pid) its
    # correspondence, ("mend", pid) its mending on the whole path
    tasks: dict[tuple[str, int], Task] = {
        ("fit of all", g): Task(_fit_job, (fit_model_group, src_lm, dst_lm, labels, g, whole_shape))
        for g in range(n_groups)
    }
    for pid in own:
        tasks["fit", pid] = Task(
            _fit_job,
            (
                _fit_partition,
                src_lm[inside[pid]],
                dst_lm[inside[pid]],
                [labels[i] for i in inside[pid]],
                shape_sample(source.V[np.unique(source.F[spec.source == pid])]),
            ),
        )
    groups = [("fit of all", g) for g in range(n_groups)]
    fit_names = list(tasks)
    # the fits, the correspondences, their mending, the mending across junctions
    total = len(fit_names) + 2 * len(ids) + 2
    steps = [0]
    of_all: list[FitResult | FitError] = []

    def step(what: str) -> None:
        steps[0] += 1
        if progress is not None:
            progress(steps[0], total, what)

    def fit_of_all(parts: list[object]) -> FitResult | FitError:
        """The fit over all landmarks from its model groups' results (combined once)."""
        if not of_all:
            bad = [g for g in parts if isinstance(g, FitError)]
            of_all.append(
                bad[0] if bad else _fit_job(combine_model_groups, src_lm, dst_lm, labels, parts)
            )
        return of_all[0]

    def corr_args(pid: int, fit: object) -> tuple[object, ...] | None:
        if not isinstance(fit, FitResult):
            return None  # the fit failed: the choice below settles this partition
        return (
            source,
            target,
            spec.source,
            spec.target,
            pid,
            fit.deformation,
            src_lm[inside[pid]],
            dst_lm[inside[pid]],
        )

    def corr_task(pid: int) -> Task:
        """H of ``pid`` as soon as its fit is in: its own, or the one over all landmarks."""
        if pid in own:
            return Task(_correspondence_job, lambda r: corr_args(pid, r[0]), (("fit", pid),))
        # not in own: need_all is True
        return Task(_correspondence_job, lambda r: corr_args(pid, fit_of_all(r)), tuple(groups))

    # the largest partitions first, so that the last job to finish is a small one; a
    # partition's correspondence starts as soon as its fit is done (no wait for the rest)
    order = sorted(ids, key=lambda pid: -int(np.count_nonzero(spec.source == pid)))
    reach = MEND_COVER * target.bbox_diagonal

    def warps_of(fits: dict[tuple[str, int], object]) -> dict[int, Composite | None] | None:
        """Each partition's W' from the fits' results, as chosen below (None when a
        fit failed, and the choice is left to below)."""
        out: dict[int, Composite | None] = {}
        for pid in ids:
            own_fit = fits.get(("fit", pid))
            if isinstance(own_fit, FitResult):
                out[pid] = own_fit.deformation
                continue
            whole = fit_of_all([fits[g] for g in groups]) if need_all else None
            if not isinstance(whole, FitResult):
                return None
            out[pid] = whole.deformation
        return out

    def mend_task(pid: int) -> Task:
        """The mending of ``pid`` as soon as its H is in (it needs every fit: the
        junctions follow the mean of their partitions' W'(t))."""

        def args(r: list[object]) -> tuple[object, ...] | None:
            corr, warps = r[-1], warps_of(dict(zip(fit_names, r[:-1], strict=True)))
            if corr is None or warps is None:
                return None  # mended below, once the fits are settled
            H = corr[1].H  # type: ignore[index]
            return (source, target, spec.source, spec.target, pid, H, warps, reach)

        return Task(mend_job, args, (*fit_names, ("H", pid)))

    # each mending listed right after its correspondence: a free core takes it before
    # the next correspondence, so that a long one (reaching for fingertips) is not
    # left to the end
    for pid in order:
        tasks["H", pid] = corr_task(pid)
        tasks["mend", pid] = mend_task(pid)

    def finished(name: tuple[str, int], result: object) -> None:
        if result is None:  # a skipped task: counted when it runs below
            return
        kind, key = name
        if kind == "fit of all":
            step(f"fit of all landmarks, part {key + 1} of {n_groups}")
        elif kind == "fit":
            step(f"fit of {spec.name(key)}")
        else:
            step(f"{'mending ' if kind == 'mend' else 'partition '}{spec.name(key)}")

    ran = run_named(tasks, finished)  # type: ignore[arg-type]
    early = {pid: ran["H", pid] for pid in order}
    mended = {pid: ran["mend", pid] for pid in order if ran["mend", pid] is not None}
    global_fit = fit_of_all([ran[g] for g in groups]) if need_all else None
    fitted = {pid: ran["fit", pid] for pid in own}
    chosen: dict[int, tuple[FitResult, str]] = {}
    for pid in ids:
        k = len(inside[pid])
        if pid in own and isinstance(fitted[pid], FitResult):
            chosen[pid] = (fitted[pid], f"{k} landmarks of the partition")
            continue
        if not isinstance(global_fit, FitResult):
            global_fit = global_fit or _fit_job(_fit_partition, src_lm, dst_lm, labels, whole_shape)
            if not isinstance(global_fit, FitResult):
                raise global_fit
        if pid in flat:
            chosen[pid] = (
                global_fit,
                f"all landmarks (the partition's {k} lie in one plane, within half a mesh edge)",
            )
        elif pid in own:  # its own fit failed: degenerate inside the partition
            chosen[pid] = (global_fit, "all landmarks (those of the partition are degenerate)")
        elif k == len(src_lm):
            chosen[pid] = (global_fit, f"all {k} landmarks (all in this partition)")
        else:
            chosen[pid] = (global_fit, f"all landmarks (the partition has {k})")
    # partitions whose own fit failed: their correspondence with the fit they fell back to
    late = [pid for pid in order if early.get(pid) is None]
    results = run_jobs(
        _correspondence_job,
        [corr_args(pid, chosen[pid][0]) for pid in late],  # type: ignore[misc]
        lambda i, _: step(f"partition {spec.name(late[i])}"),
    )
    done = {
        **{pid: r for pid, r in early.items() if r is not None},
        **dict(zip(late, results, strict=True)),
    }
    pieces = [
        Piece(
            pid,
            done[pid][0],
            done[pid][1].H,
            chosen[pid][0].deformation,
            chosen[pid][0],
            chosen[pid][1],
            done[pid][1],
        )
        for pid in ids
    ]
    for method in methods:
        if method not in METHODS:
            raise InputError(f"unknown method {method!r}")
    pieces = mend_pieces(source, target, spec, pieces, mended, reach, step, mend_folds)
    what = "triangles turned over and pleats" if mend_folds else "triangles turned over"
    step(f"{what} mended across junctions")
    if "proposed" in methods:
        pieces = choose_trajectories(source, spec, pieces, CORRECTIONS[correction])
    step("trajectories chosen by the criterion")
    return {method: Morph(method, source.V, pieces, spec, source.F) for method in methods}


def _fit_partition(
    src: np.ndarray, dst: np.ndarray, names: Sequence[str], shape: np.ndarray
) -> FitResult:
    """:func:`~embryo_viewer.core.warp.fit.fit_landmarks` with the partition's shape sample."""
    return fit_landmarks(src, dst, names, shape=shape)
