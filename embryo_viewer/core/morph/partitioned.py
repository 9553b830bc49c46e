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
from functools import partial
from typing import Any, cast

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
from embryo_viewer.core.morph.morph import Morph, Piece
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


class _Progress:
    """The build's steps counted for ``report(done, total, what)`` (None: not told)."""

    def __init__(self, total: int, report: Callable[[int, int, str], None] | None) -> None:
        self.total, self.report, self.done = total, report, 0

    def __call__(self, what: str) -> None:
        self.done += 1
        if self.report is not None:
            self.report(self.done, self.total, what)


def _partitions(
    source: Mesh,
    target: Mesh,
    src_lm: np.ndarray,
    dst_lm: np.ndarray,
    labels: Sequence[str],
    spec: PartitionSpec | None,
) -> tuple[PartitionSpec, np.ndarray]:
    """The partitions checked (one, or a closed surface cut in two by its first landmark,
    when none are given; the source's junction ears given across) and each landmark's
    partition (k,) int64.

    Raises:
        InputError: bad partitions, a landmark in different partitions on the two sides,
            a closed surface without partitions or landmarks.
    """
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
            f"landmark {labels[int(i)]!r} is in partition {spec.name(int(ps[i]))!r} on the "
            f"source but in {spec.name(int(pt[i]))!r} on the target"
        )
    # ears of the source junctions would end flattened on the target's junction curves
    # (the landmarks keep the partitions they were given above)
    smoothed, moved = smooth_junctions(source, spec.source)
    if moved and all(t.is_disk for t in partition_topology(source, smoothed).values()):
        spec = PartitionSpec(smoothed, spec.target, spec.names, moved)
    return spec, ps


#: a task's name: ("fit of all", g) model group g of the fit over all landmarks,
#: ("fit", pid) a partition's own fit, ("H", pid) its correspondence, ("mend", pid) its
#: mending on the whole path
Name = tuple[str, int]


class _Plan:
    """Which fit each partition takes, and the tasks of the build: the fits (the one
    over all landmarks, in its independent model groups, the longest, first; then the
    partitions' own), each partition's correspondence as soon as its fit is in, and its
    mending right after (a free core takes it before the next correspondence, so that a
    long one is not left to the end); the largest partitions first.

    W' is fitted for both methods: the linear baseline uses the same correspondence
    H(W'(1) v) as the proposed one (as in the paper). A partition with fewer than 4
    landmarks, or with its own in one plane to within :data:`FLAT_EDGES` of a mesh edge
    (its stretch across the plane undetermined), takes the fit over all landmarks.
    """

    def __init__(
        self,
        source: Mesh,
        target: Mesh,
        src_lm: np.ndarray,
        dst_lm: np.ndarray,
        labels: Sequence[str],
        spec: PartitionSpec,
        ps: np.ndarray,
    ) -> None:
        self.source, self.target, self.spec = source, target, spec
        self.src_lm, self.dst_lm, self.labels = src_lm, dst_lm, list(labels)
        self.ids = sorted(np.unique(spec.source).tolist())
        self.inside = {pid: np.flatnonzero(ps == pid) for pid in self.ids}
        enough = [pid for pid in self.ids if 4 <= len(self.inside[pid]) < len(src_lm)]
        self.flat = [pid for pid in enough if self._flat(pid)]
        self.own = [pid for pid in enough if pid not in self.flat]
        self.need_all = any(pid not in self.own for pid in self.ids)
        self.n_groups = len(MODEL_GROUPS) if self.need_all else 0
        self.groups: list[Name] = [("fit of all", g) for g in range(self.n_groups)]
        self.whole_shape = shape_sample(source.V)
        self.order = sorted(self.ids, key=lambda pid: -int(np.count_nonzero(spec.source == pid)))
        self.reach = MEND_COVER * target.bbox_diagonal
        self._of_all: FitResult | FitError | None = None
        #: the fits' tasks, in the order fit_tasks lists them
        self.fit_names: list[Name] = [*self.groups, *(("fit", pid) for pid in self.own)]

    def _flat(self, pid: int) -> bool:
        inside = self.inside[pid]
        return flat_within(
            self.src_lm[inside], FLAT_EDGES * self.source.mean_edge_length
        ) or flat_within(self.dst_lm[inside], FLAT_EDGES * self.target.mean_edge_length)

    # ------------------------------------------------------------------ the fits
    def fit_tasks(self) -> dict[Name, Task]:
        src, dst, labels = self.src_lm, self.dst_lm, self.labels
        tasks: dict[Name, Task] = {
            name: Task(_fit_job, (fit_model_group, src, dst, labels, name[1], self.whole_shape))
            for name in self.groups
        }
        for pid in self.own:
            inside = self.inside[pid]
            faces = self.source.F[self.spec.source == pid]
            shape = shape_sample(self.source.V[np.unique(faces)])
            tasks["fit", pid] = Task(
                _fit_job,
                (_fit_partition, src[inside], dst[inside], [labels[i] for i in inside], shape),
            )
        return tasks

    def fit_of_all(self, parts: list[object]) -> FitResult | FitError:
        """The fit over all landmarks from its model groups' results (combined once)."""
        if self._of_all is None:
            bad = [g for g in parts if isinstance(g, FitError)]
            self._of_all = (
                bad[0]
                if bad
                else _fit_job(combine_model_groups, self.src_lm, self.dst_lm, self.labels, parts)
            )
        return self._of_all

    def warps_of(self, fits: dict[Name, object]) -> dict[int, Composite | None] | None:
        """Each partition's W' from the fits' results (None when a fit failed, and the
        choice is left to :meth:`chosen_fits`)."""
        out: dict[int, Composite | None] = {}
        for pid in self.ids:
            own_fit = fits.get(("fit", pid))
            if isinstance(own_fit, FitResult):
                out[pid] = own_fit.deformation
                continue
            whole = self.fit_of_all([fits[g] for g in self.groups]) if self.need_all else None
            if not isinstance(whole, FitResult):
                return None
            out[pid] = whole.deformation
        return out

    # ------------------------------------------------------------------ H and mending
    def corr_args(self, pid: int, fit: object) -> tuple[object, ...] | None:
        """The correspondence job's arguments for ``pid`` with ``fit`` (None: the fit
        failed, and the choice settles this partition)."""
        if not isinstance(fit, FitResult):
            return None
        inside = self.inside[pid]
        spec = self.spec
        return (
            self.source,
            self.target,
            spec.source,
            spec.target,
            pid,
            fit.deformation,
            self.src_lm[inside],
            self.dst_lm[inside],
        )

    def _corr_of_own(self, pid: int, results: list[object]) -> tuple[object, ...] | None:
        return self.corr_args(pid, results[0])

    def _corr_of_all(self, pid: int, results: list[object]) -> tuple[object, ...] | None:
        return self.corr_args(pid, self.fit_of_all(results))

    def _mend_args(self, pid: int, results: list[object]) -> tuple[object, ...] | None:
        corr = results[-1]
        warps = self.warps_of(dict(zip(self.fit_names, results[:-1], strict=True)))
        if corr is None or warps is None:
            return None  # mended by mend_pieces, once the fits are settled
        H = corr[1].H  # type: ignore[index]
        spec = self.spec
        return (self.source, self.target, spec.source, spec.target, pid, H, warps, self.reach)

    def tasks(self) -> dict[Name, Task]:
        """Every task of the build, by name, in the order they are taken."""
        tasks = self.fit_tasks()
        for pid in self.order:
            if pid in self.own:
                tasks["H", pid] = Task(
                    _correspondence_job, partial(self._corr_of_own, pid), (("fit", pid),)
                )
            else:
                tasks["H", pid] = Task(
                    _correspondence_job, partial(self._corr_of_all, pid), tuple(self.groups)
                )
            # the mending needs every fit: the junctions follow their partitions' mean W'(t)
            tasks["mend", pid] = Task(
                mend_job, partial(self._mend_args, pid), (*self.fit_names, ("H", pid))
            )
        return tasks

    def steps(self) -> int:
        """The progress steps: the fits, the correspondences, their mending, the mending
        across junctions and the choice."""
        return len(self.fit_names) + 2 * len(self.ids) + 2

    def describe(self, name: Name) -> str:
        kind, key = name
        if kind == "fit of all":
            return f"fit of all landmarks, part {key + 1} of {self.n_groups}"
        if kind == "fit":
            return f"fit of {self.spec.name(key)}"
        return f"{'mending ' if kind == 'mend' else 'partition '}{self.spec.name(key)}"

    # ------------------------------------------------------------------ the results
    def chosen_fits(self, ran: dict[Name, Any]) -> dict[int, tuple[FitResult, str]]:
        """Each partition's fit and why (its own, else the fit over all landmarks).

        Raises:
            FitError: the fit over all landmarks, needed, failed.
        """
        whole = self.fit_of_all([ran[g] for g in self.groups]) if self.need_all else None
        n = len(self.src_lm)
        chosen: dict[int, tuple[FitResult, str]] = {}
        for pid in self.ids:
            k = len(self.inside[pid])
            own_fit = ran.get(("fit", pid))
            if pid in self.own and isinstance(own_fit, FitResult):
                chosen[pid] = (own_fit, f"{k} landmarks of the partition")
                continue
            if not isinstance(whole, FitResult):
                shape = self.whole_shape
                whole = whole or _fit_job(
                    _fit_partition, self.src_lm, self.dst_lm, self.labels, shape
                )
                if not isinstance(whole, FitResult):
                    raise whole
            if pid in self.flat:
                why = (
                    f"all landmarks (the partition's {k} lie in one plane, within half a mesh edge)"
                )
            elif pid in self.own:  # its own fit failed: degenerate inside the partition
                why = "all landmarks (those of the partition are degenerate)"
            elif k == n:
                why = f"all {k} landmarks (all in this partition)"
            else:
                why = f"all landmarks (the partition has {k})"
            chosen[pid] = (whole, why)
        return chosen

    def pieces(
        self,
        ran: dict[Name, Any],
        chosen: dict[int, tuple[FitResult, str]],
        step: Callable[[str], None],
    ) -> list[Piece]:
        """Each partition's piece: its correspondence (run now for the partitions whose
        own fit failed, with the fit they fell back to) and its fit."""
        early = {pid: ran["H", pid] for pid in self.order}
        late = [pid for pid in self.order if early.get(pid) is None]
        results = run_jobs(
            _correspondence_job,
            [self.corr_args(pid, chosen[pid][0]) for pid in late],  # type: ignore[misc]
            lambda i, _: step(f"partition {self.spec.name(late[i])}"),
        )
        done = {
            **{pid: r for pid, r in early.items() if r is not None},
            **dict(zip(late, results, strict=True)),
        }
        return [
            Piece(
                pid,
                done[pid][0],
                done[pid][1].H,
                chosen[pid][0].deformation,
                chosen[pid][0],
                chosen[pid][1],
                done[pid][1],
            )
            for pid in self.ids
        ]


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
    """The morphs of ``source`` onto ``target`` (each with its own connectivity), in
    plain steps: the partitions (:func:`_partitions`); the plan of the fits,
    correspondences and mending (:class:`_Plan`), run on worker processes; each
    partition's fit chosen and its piece made; the pieces mended across junctions; the
    trajectories chosen by the criterion; the morphs assembled.

    ``correction``: the forms of the correction the proposed trajectory may take
    (:data:`~embryo_viewer.core.morph.trajectory.CORRECTIONS`).

    ``mend_folds``: mend the pleats too (triangles folded against a neighbour at
    t = 1; slower, see :func:`mend_pieces`).

    The methods and the correction are checked by
    :func:`~embryo_viewer.core.morph.build.build_morphs`, its one caller.

    Raises:
        InputError: bad partitions, landmarks in different partitions on the
            two sides, a closed surface that cannot be cut automatically, or landmarks
            that cannot be fitted.
    """
    src_lm = np.asarray(landmarks_source, dtype=np.float64).reshape(-1, 3)
    dst_lm = np.asarray(landmarks_target, dtype=np.float64).reshape(-1, 3)
    labels = list(names) if names is not None else [f"#{i + 1}" for i in range(len(src_lm))]
    spec, ps = _partitions(source, target, src_lm, dst_lm, labels, spec)
    plan = _Plan(source, target, src_lm, dst_lm, labels, spec, ps)
    tasks = plan.tasks()
    step = _Progress(plan.steps(), progress)

    def finished(name: Name, result: object) -> None:
        if result is not None:  # a skipped task is counted when it runs, later
            step(plan.describe(name))

    ran = cast(dict[Name, Any], run_named(tasks, finished))  # type: ignore[arg-type]
    chosen = plan.chosen_fits(ran)
    pieces = plan.pieces(ran, chosen, step)
    mended = {pid: ran["mend", pid] for pid in plan.order if ran["mend", pid] is not None}
    pieces = mend_pieces(source, target, spec, pieces, mended, plan.reach, step, mend_folds)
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
