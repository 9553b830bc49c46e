"""The whole method for meshes with their own connectivity (METHOD.md §3, steps 1-4).

1. Partitions: per-face labels with matching ids on source and target, each a disk.
   Source faces that stick out across a junction with all three corners on it
   (ears) are given to the partition across for the morph
   (:func:`~embryo_viewer.core.correspond.partitions.smooth_junctions`).
2. W'_p is fitted per partition from the landmarks that snap into it (a
   partition with fewer than 4 usable landmarks uses the fit over all
   landmarks, and says so).
3. H_p: harmonic-map correspondence of the W'_p-deformed source partition onto
   the target partition (:mod:`correspond`); then, on the whole morph's path,
   the triangles turned over on it, or ending it degenerate, are mended on the target
   surface (:func:`~embryo_viewer.core.repair.mend.mend_on_surface`).
4. Junctions: a vertex shared by several partitions gets the average of the
   positions they give it, at every t; the mesh keeps the source's connectivity.

``W(t) v = W'_p(t) v + t (H_p(v) - W'_p(1) v)``; the linear baseline is
``(1 - t) v + t H(v)`` with the same (averaged) H.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from embryo_viewer.core.correspond.correspondence import Correspondence, harmonic_correspondence
from embryo_viewer.core.correspond.harmonic import boundary_loop
from embryo_viewer.core.correspond.junctions import match_boundaries
from embryo_viewer.core.correspond.partitions import (
    PartitionTopology,
    partition_topology,
    smooth_junctions,
    submesh,
)
from embryo_viewer.core.evaluate.criterion import (
    CriterionResult,
    edge_rates,
    evaluate_trajectory,
    monotone_mask,
)
from embryo_viewer.core.evaluate.quality import folded_on
from embryo_viewer.core.geometry.locate import closest_faces, points_near
from embryo_viewer.core.geometry.mesh import Mesh, vertices_around
from embryo_viewer.core.morph.parallel import Task, run_jobs, run_tasks
from embryo_viewer.core.morph.trajectory import (
    CORRECTIONS,
    LINEAR,
    SAMPLE_STEPS,
    Choice,
    Scored,
    TrajectoryEvaluator,
    _with_path,
    candidates_of,
    explain,
    rank,
    reference_of,
    report,
    sample_edges,
    score,
    shortlist,
    with_arap,
)
from embryo_viewer.core.repair.mend import (
    MEND_COVER,
    PATH_STEPS,
    mend_and_reach,
    mend_on_surface,
)
from embryo_viewer.core.warp.deform import Composite
from embryo_viewer.core.warp.fit import (
    MODEL_GROUPS,
    FitResult,
    combine_model_groups,
    fit_landmarks,
    fit_model_group,
    shape_sample,
)
from embryo_viewer.core.warp.warp_eval import WarpEvaluator
from embryo_viewer.errors import FitError, InputError

__all__ = [
    "PartitionSpec",
    "PartitionStatus",
    "Piece",
    "PartitionedMorph",
    "build_partitioned_morphs",
    "check_label_counts",
    "check_partitions",
    "landmark_partitions",
    "partition_status",
]

#: rings of source vertices around the triangles left after the partitions' own
#: mending that the mend across junctions may move
ACROSS_RINGS = 6
#: ... and this many around the triangles folded against a neighbour at t = 1 (pleats,
#: mended too when asked for)
FOLD_RINGS = 3


@dataclass(frozen=True)
class PartitionSpec:
    """Per-face labels of source (m_s,) and target (m_t,) and the names of the ids.

    The morph's spec (``PartitionedMorph.spec``) is the project's with the source's
    junction ears given across (``ears_moved`` of them; see :func:`smooth_junctions`).
    """

    source: np.ndarray
    target: np.ndarray
    names: dict[int, str] = field(default_factory=dict)
    #: source faces given across a junction by :func:`smooth_junctions` for the morph
    ears_moved: int = 0

    def name(self, pid: int) -> str:
        return self.names.get(pid, str(pid))


def check_label_counts(source: Mesh, target: Mesh, spec: PartitionSpec, where: str = "") -> None:
    """Raise a clear InputError unless each side has one label per face."""
    pre = f"{where}: " if where else ""
    for side, mesh, labels in (("source", source, spec.source), ("target", target, spec.target)):
        if labels.shape != (mesh.n_faces,):
            raise InputError(
                f"{pre}the {side} partitions have {labels.size} labels but the "
                f"{side} mesh has {mesh.n_faces} faces"
            )


def check_partitions(source: Mesh, target: Mesh, spec: PartitionSpec, where: str = "") -> None:
    """Raise a clear InputError unless the partitions are usable.

    Checks: one label per face on each side, the same ids on both sides, and
    every partition a topological disk on both sides.
    """
    pre = f"{where}: " if where else ""
    check_label_counts(source, target, spec, where)
    for side, labels in (("source", spec.source), ("target", spec.target)):
        bad = np.flatnonzero(labels < 0)
        if bad.size:
            raise InputError(
                f"{pre}{bad.size} faces of the {side} have no partition (face {int(bad[0])} is "
                "the first); paint them into a partition"
            )
    ids_s, ids_t = set(np.unique(spec.source).tolist()), set(np.unique(spec.target).tolist())
    for pid in sorted(ids_s ^ ids_t):
        side = "source" if pid in ids_s else "target"
        raise InputError(
            f"{pre}partition {spec.name(pid)!r} is on the {side} only; every "
            "partition needs a counterpart on the other side"
        )
    for side, mesh, labels in (("source", source, spec.source), ("target", target, spec.target)):
        for pid, topo in partition_topology(mesh, labels).items():
            if not topo.is_disk:
                raise InputError(
                    f"{pre}partition {spec.name(pid)!r} on {side} is not a disk: it "
                    f"has {topo.describe()}"
                )


@dataclass(frozen=True)
class PartitionStatus:
    """What one partition id looks like on both sides (None: no face on that side)."""

    pid: int
    source: PartitionTopology | None
    target: PartitionTopology | None

    @property
    def ok(self) -> bool:
        return all(t is not None and t.is_disk for t in (self.source, self.target))

    def describe(self) -> str:
        """ "a disk on both sides", or what is wrong, side by side."""
        if self.ok:
            return "a disk on both sides"
        out = []
        for side, topo in (("source", self.source), ("target", self.target)):
            if topo is None:
                out.append(f"missing on the {side}")
            elif not topo.is_disk:
                out.append(f"{side}: {topo.describe()}")
        return "; ".join(out)


def partition_status(source: Mesh, target: Mesh, spec: PartitionSpec) -> list[PartitionStatus]:
    """Topology of every partition id (named or used) on both sides, sorted by id.

    Faces labelled below 0 are unassigned and belong to no partition.
    """
    top_s = {k: v for k, v in partition_topology(source, spec.source).items() if k >= 0}
    top_t = {k: v for k, v in partition_topology(target, spec.target).items() if k >= 0}
    ids = sorted(set(top_s) | set(top_t) | {k for k in spec.names if k >= 0})
    return [PartitionStatus(i, top_s.get(i), top_t.get(i)) for i in ids]


def auto_split(mesh: Mesh, seed: np.ndarray) -> np.ndarray:
    """Cut a closed surface into two disks: the half of the area nearest ``seed`` (3,)
    along the surface (edge-graph distance), and the rest. Labels (m,) in {0, 1}."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    e = mesh.edges
    w = np.linalg.norm(mesh.V[e[:, 0]] - mesh.V[e[:, 1]], axis=1)
    n = mesh.n_vertices
    g = coo_matrix((np.r_[w, w], (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])), shape=(n, n))
    start = int(np.argmin(np.sum((mesh.V - seed) ** 2, axis=1)))
    dist = dijkstra(g.tocsr(), indices=start)
    fd = dist[mesh.F].mean(axis=1)
    order = np.argsort(fd)
    half = np.searchsorted(np.cumsum(mesh.face_areas[order]), 0.5 * mesh.face_areas.sum())
    labels = np.ones(mesh.n_faces, dtype=np.int64)
    labels[order[: half + 1]] = 0
    return labels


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
        self.H, self.counts = _junction_mean(len(self.V), pieces, {p.pid: p.H for p in pieces})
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


def landmark_partitions(mesh: Mesh, labels: np.ndarray, points: np.ndarray) -> np.ndarray:
    """The partition (p,) int64 of each point (p, 3): the label of the face it snaps to."""
    if len(points) == 0:
        return np.zeros(0, dtype=np.int64)
    # for a point on a vertex or edge shared by two partitions the lowest face index
    # wins on both sides alike, as in a brute-force search
    return labels[closest_faces(mesh.V, mesh.F, points)]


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
) -> dict[str, PartitionedMorph]:
    """The morphs of ``source`` onto ``target`` (each with its own connectivity).

    ``correction``: the forms of the correction the proposed trajectory may take
    (:data:`~embryo_viewer.core.morph.trajectory.CORRECTIONS`).

    ``mend_folds``: mend the pleats too (triangles folded against a neighbour at
    t = 1; slower, see :func:`_mend_pieces`).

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
    own = [pid for pid in ids if 4 <= len(inside[pid]) < len(src_lm)]
    need_all = any(len(inside[pid]) < 4 or len(inside[pid]) == len(src_lm) for pid in ids)
    # the fit over all landmarks (the longest, in its independent model groups) first,
    # then the partitions' own fits
    n_groups = len(MODEL_GROUPS) if need_all else 0
    whole_shape = shape_sample(source.V)
    tasks = [
        Task(_fit_job, (fit_model_group, src_lm, dst_lm, labels, g, whole_shape))
        for g in range(n_groups)
    ]
    tasks += [
        Task(
            _fit_job,
            (
                _fit_partition,
                src_lm[inside[pid]],
                dst_lm[inside[pid]],
                [labels[i] for i in inside[pid]],
                shape_sample(source.V[np.unique(source.F[spec.source == pid])]),
            ),
        )
        for pid in own
    ]
    n_fits = len(tasks)
    # the fits, the correspondences, their mending, the mending across junctions
    total = n_fits + 2 * len(ids) + 2
    steps = [0]
    of_all: list[FitResult | FitError] = []

    def step(what: str) -> None:
        steps[0] += 1
        if progress is not None:
            progress(steps[0], total, what)

    def fit_of_all(groups: list[object]) -> FitResult | FitError:
        """The fit over all landmarks from its model groups (combined once)."""
        if not of_all:
            bad = [g for g in groups if isinstance(g, FitError)]
            of_all.append(
                bad[0] if bad else _fit_job(combine_model_groups, src_lm, dst_lm, labels, groups)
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
            return Task(
                _correspondence_job, lambda r: corr_args(pid, r[0]), (n_groups + own.index(pid),)
            )
        # not in own: need_all is True
        return Task(
            _correspondence_job, lambda r: corr_args(pid, fit_of_all(r)), tuple(range(n_groups))
        )

    # the largest partitions first, so that the last job to finish is a small one; a
    # partition's correspondence starts as soon as its fit is done (no wait for the rest)
    order = sorted(ids, key=lambda pid: -int(np.count_nonzero(spec.source == pid)))
    corr_tasks = [corr_task(pid) for pid in order]
    reach = MEND_COVER * target.bbox_diagonal

    def warps_of(fits: list[object]) -> dict[int, Composite | None] | None:
        """Each partition's W' from the fits' results, as chosen below (None when a
        fit failed, and the choice is left to below)."""
        out: dict[int, Composite | None] = {}
        for pid in ids:
            if pid in own and isinstance(fits[n_groups + own.index(pid)], FitResult):
                out[pid] = fits[n_groups + own.index(pid)].deformation  # type: ignore[union-attr]
                continue
            whole = fit_of_all(fits[:n_groups]) if need_all else None
            if not isinstance(whole, FitResult):
                return None
            out[pid] = whole.deformation
        return out

    def mend_task(pid: int) -> Task:
        """The mending of ``pid`` as soon as its H is in (it needs every fit: the
        junctions follow the mean of their partitions' W'(t))."""

        def args(r: list[object]) -> tuple[object, ...] | None:
            corr, warps = r[-1], warps_of(r[:-1])
            if corr is None or warps is None:
                return None  # mended below, once the fits are settled
            H = corr[1].H  # type: ignore[index]
            return (source, target, spec.source, spec.target, pid, H, warps, reach)

        return Task(_mend_job, args, (*range(n_fits), n_fits + 2 * order.index(pid)))

    # each mending listed right after its correspondence: a free core takes it before
    # the next correspondence, so that a long one (reaching for fingertips) is not
    # left to the end
    for pid, corr in zip(order, corr_tasks, strict=True):
        tasks += [corr, mend_task(pid)]

    def finished(i: int, result: object) -> None:
        if result is None:  # a skipped task: counted when it runs below
            return
        if i < n_groups:
            step(f"fit of all landmarks, part {i + 1} of {n_groups}")
        elif i < n_fits:
            step(f"fit of {spec.name(own[i - n_groups])}")
        else:
            k, mending = divmod(i - n_fits, 2)
            step(f"{'mending ' if mending else 'partition '}{spec.name(order[k])}")

    out_tasks = run_tasks(tasks, finished)
    early = dict(zip(order, out_tasks[n_fits::2], strict=True))
    mended = {
        pid: r for pid, r in zip(order, out_tasks[n_fits + 1 :: 2], strict=True) if r is not None
    }
    global_fit = fit_of_all(out_tasks[:n_groups]) if need_all else None
    fitted = out_tasks[n_groups:n_fits]
    chosen: dict[int, tuple[FitResult, str]] = {}
    for pid in ids:
        k = len(inside[pid])
        if pid in own and isinstance(fitted[own.index(pid)], FitResult):
            chosen[pid] = (fitted[own.index(pid)], f"{k} landmarks of the partition")
            continue
        if not isinstance(global_fit, FitResult):
            global_fit = global_fit or _fit_job(
                _fit_partition, src_lm, dst_lm, labels, whole_shape
            )
            if not isinstance(global_fit, FitResult):
                raise global_fit
        if pid in own:  # coplanar or degenerate inside the partition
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
        if method not in ("linear", "proposed"):
            raise InputError(f"unknown method {method!r}")
    pieces = _mend_pieces(source, target, spec, pieces, mended, reach, step, mend_folds)
    what = "triangles turned over and pleats" if mend_folds else "triangles turned over"
    step(f"{what} mended across junctions")
    if "proposed" in methods:
        pieces = _choose_trajectories(source, spec, pieces, CORRECTIONS[correction])
    step("trajectories chosen by the criterion")
    return {method: PartitionedMorph(method, source.V, pieces, spec) for method in methods}


def _fit_partition(
    src: np.ndarray, dst: np.ndarray, names: Sequence[str], shape: np.ndarray
) -> FitResult:
    """:func:`~embryo_viewer.core.warp.fit.fit_landmarks` with the partition's shape sample."""
    return fit_landmarks(src, dst, names, shape=shape)


def _shortlist_job(
    V: np.ndarray,
    H: np.ndarray,
    interior: np.ndarray,
    faces: np.ndarray,
    fit: FitResult | None,
    forms: Sequence[str],
    follow: np.ndarray,
    allowed: int | None = None,
) -> tuple[list[Scored], list[Scored]]:
    """One piece's candidates scored on its ``interior`` (e, 2) edges (away from every
    junction), and the best few of them that turn no more ``faces`` over than the
    trajectory H was mended for, with the paths of its junction vertices ``follow``
    (run in a worker process). ``allowed``: the triangles the mending left turned
    over on the reference's path."""
    if fit is None:
        return [], [_with_path(Scored(LINEAR, 0.0, 0.0), V, H, faces, follow)]
    scored = score(V, H, interior, candidates_of(fit, forms))
    if "arap" in forms:
        scored += score(V, H, interior, with_arap(rank(scored)), faces)
    listed = shortlist(
        V, H, rank(scored), faces, reference_of(fit), SHORTLIST, follow, allowed, with_linear=True
    )
    return scored, listed


#: candidates per piece that the joint choice tries (besides the paper's)
SHORTLIST = 2


def _choose_trajectories(
    source: Mesh, spec: PartitionSpec, pieces: list[Piece], forms: Sequence[str]
) -> list[Piece]:
    """Each piece with its trajectory chosen by the criterion on the whole morph.

    An edge away from the junctions moves with its piece alone; an edge at a junction
    follows the mean of its partitions' trajectories. So each piece's candidates are
    scored on its own interior edges (in the worker processes), and then the pieces'
    choices are settled together: from each piece's best, one piece at a time takes
    the shortlisted candidate that keeps the most edges monotone in all, the junction
    edges counted with the mean paths.
    """
    counts = _junction_mean(source.n_vertices, pieces, {p.pid: p.H for p in pieces})[1]
    shared = counts > 1
    jobs, subs = [], []
    piece_faces = []
    for p in pieces:
        sub, verts = submesh(source, spec.source == p.pid)
        assert np.array_equal(verts, p.verts)
        e = sub.edges
        inner = e[~shared[verts][e].any(axis=1)]
        interior = sample_edges(inner)
        subs.append(len(inner))
        piece_faces.append(sub.F)
        jobs.append([source.V[p.verts], p.H, interior, sub.F, p.fit, tuple(forms)])
    # the junction edges, and the paths of their vertices under each shortlisted
    # candidate (walked in the jobs)
    junction = sample_edges(source.edges[shared[source.edges].any(axis=1)])
    jv, jlocal = np.unique(junction, return_inverse=True)
    jlocal = jlocal.reshape(-1, 2)
    slot = np.full(source.n_vertices, -1, dtype=np.int64)
    slot[jv] = np.arange(len(jv))
    where: list[tuple[np.ndarray, np.ndarray]] = []
    for p, job in zip(pieces, jobs, strict=True):
        mine = np.flatnonzero(slot[p.verts] >= 0)
        where.append((mine, slot[p.verts[mine]]))
        job.append(mine)
        job.append(p.correspondence.turned if p.correspondence is not None else None)
    # the largest pieces first, so that the last job to finish is a small one
    by_size = sorted(range(len(jobs)), key=lambda i: -len(piece_faces[i]))
    ran = run_jobs(_shortlist_job, [tuple(jobs[i]) for i in by_size])
    results = [ran[by_size.index(i)] for i in range(len(jobs))]
    paths: list[list[np.ndarray]] = []
    options: list[list[Scored]] = []
    for _, listed in results:
        cands = [c for c in listed if not c.refused]
        assert all(c.path is not None for c in cands)  # walked with their junction vertices
        options.append(cands)
        paths.append([c.path for c in cands])
    jcount = np.maximum(np.bincount(np.concatenate([w[1] for w in where]), minlength=len(jv)), 1)
    n_junction = int(np.count_nonzero(shared[source.edges].any(axis=1)))
    jscale = n_junction / max(len(junction), 1)

    def total(assign: list[int]) -> float:
        acc = np.zeros((SAMPLE_STEPS + 1, len(jv), 3))
        for (_, slots), path, a in zip(where, paths, assign, strict=True):
            acc[:, slots] += path[a]
        acc /= jcount[None, :, None]
        lengths = np.linalg.norm(acc[:, jlocal[:, 0]] - acc[:, jlocal[:, 1]], axis=2)
        mono = monotone_mask(edge_rates(lengths))
        inner = sum(
            c[a].ratio * n for c, a, n in zip(options, assign, subs, strict=True)
        )
        return inner + jscale * float(np.count_nonzero(mono))

    assign = [0] * len(pieces)
    best = total(assign)
    for _ in range(2):
        changed = False
        for i, cands in enumerate(options):
            for j in range(len(cands)):
                if j == assign[i]:
                    continue
                trial = assign.copy()
                trial[i] = j
                value = total(trial)
                if value > best + 0.5:
                    best, assign, changed = value, trial, True
        if not changed:
            break
    out = []
    for p, (scored, listed), cands, a, faces in zip(
        pieces, results, options, assign, piece_faces, strict=True
    ):
        chosen = cands[a]
        p = replace(p, faces=faces)
        if not scored:
            out.append(replace(p, choice=Choice(LINEAR, (), "no fit: the linear morph")))
            continue
        reason = explain(chosen, scored)
        if a:
            reason += f" (chosen with the junctions over {cands[0].trajectory.label})"
        out.append(replace(p, choice=Choice(chosen.trajectory, report(chosen, scored, listed),
                                            reason)))
    return out


def _mend_pieces(
    source: Mesh,
    target: Mesh,
    spec: PartitionSpec,
    pieces: list[Piece],
    mended: dict[int, tuple[np.ndarray, np.ndarray]],
    reach: float,
    step: Callable[[str], None],
    mend_folds: bool = False,
) -> list[Piece]:
    """The pieces with H mended where the proposed path turns a triangle over, or
    ends it degenerate, and where it leaves target vertices uncovered
    (:mod:`~embryo_viewer.core.repair.mend`); with ``mend_folds``, where W(1) folds a
    triangle against a neighbour too (most pleats touch a junction, so these are
    mended across junctions, after the partitions).

    The path is the whole morph's, junctions averaged: a junction vertex follows
    the mean of its partitions' W'(t), which a partition's own path does not see.
    First one job per partition (:func:`_mend_job`, with its junction vertices kept
    where they are; ``mended`` holds those already run in the task graph, the rest
    run here on the worker processes, reaching for target vertices further than
    ``reach``); then, for the triangles left, one mend on the surface around them
    (:func:`_mend_across`, with the search for places), where a junction vertex
    moves too, the same way in all its partitions.
    """
    warps = {p.pid: p.warp for p in pieces}
    todo = [
        p
        for p in pieces
        if p.correspondence is not None and p.warp is not None and p.pid not in mended
    ]
    late = run_jobs(
        _mend_job,
        [(source, target, spec.source, spec.target, p.pid, p.H, warps, reach) for p in todo],
        lambda i, _: step(f"mending {spec.name(todo[i].pid)}"),
    )
    mended = {**mended, **{p.pid: r for p, r in zip(todo, late, strict=True)}}
    H = {p.pid: p.H for p in pieces}
    left = np.zeros(source.n_faces, dtype=bool)
    for pid, (Hp, faces) in mended.items():
        H[pid] = Hp
        left[faces] = True
    if left.any() or mend_folds:
        H, left = _mend_across(source, target, spec.source, pieces, H, left, mend_folds)
    out = []
    for p in pieces:
        if p.pid not in H or p.correspondence is None:
            out.append(p)
            continue
        turned = int(np.count_nonzero(left[spec.source == p.pid]))
        corr = replace(p.correspondence, H=H[p.pid], turned=turned)
        out.append(replace(p, H=H[p.pid], correspondence=corr))
    return out


def _path_frames(
    source: Mesh, labels: np.ndarray, verts: np.ndarray, warps: dict[int, Composite | None]
) -> np.ndarray:
    """(PATH_STEPS + 1, k, 3) W'(t) of the source vertices ``verts`` (k,) at
    t = 0, 1/PATH_STEPS, ..., 1: a vertex of several partitions (a junction) follows
    the mean of their W'(t), as in the morph. ``labels`` (m,) are the faces'."""
    frames = np.zeros((PATH_STEPS + 1, len(verts), 3))
    count = np.zeros(len(verts))
    local = np.full(source.n_vertices, -1, dtype=np.int64)
    local[verts] = np.arange(len(verts))
    for q, wq in warps.items():
        if wq is None:
            continue
        members = local[np.unique(source.F[labels == q])]
        members = members[members >= 0]
        if len(members) == 0:
            continue
        # the evaluator the morph itself walks with (the same positions, less work)
        ev = WarpEvaluator(wq, source.V[verts[members]])
        for k in range(PATH_STEPS + 1):
            frames[k, members] += ev(k / PATH_STEPS)
        count[members] += 1
    return frames / count[None, :, None]


def _mend_job(
    source: Mesh,
    target: Mesh,
    source_labels: np.ndarray,
    target_labels: np.ndarray,
    pid: int,
    H: np.ndarray,
    warps: dict[int, Composite | None],
    reach: float,
) -> tuple[np.ndarray, np.ndarray]:
    """The mending step of partition ``pid`` (run in a worker process): H and the
    (j,) int64 source faces left to mend.

    The partition's part of the whole path: W'_pid(t) for its own vertices, the
    mean over their partitions' W'(t) for its junction vertices. Turned-over
    triangles are mended first, then the target vertices further than ``reach``
    from H are reached for (:func:`~embryo_viewer.core.repair.mend.reach_on_surface`).
    """
    faces = source_labels == pid
    sub_s, verts = submesh(source, faces)
    frames = _path_frames(source, source_labels, verts, warps)
    sub_t, _ = submesh(target, target_labels == pid)
    rim = boundary_loop(sub_s.F)
    H, bad = mend_and_reach(sub_s, rim, H, sub_t, frames, reach)
    return H, np.flatnonzero(faces)[bad]


def _junction_mean(
    n: int, pieces: list[Piece], H: dict[int, np.ndarray]
) -> tuple[np.ndarray, np.ndarray]:
    """(n, 3) H of every one of the n source vertices, a junction vertex's the mean of
    its partitions' (``H``: each piece's, by partition id); and (n,) how many
    partitions each vertex is in."""
    out = np.zeros((n, 3))
    count = np.zeros(n)
    for p in pieces:
        out[p.verts] += H[p.pid]
        count[p.verts] += 1
    return out / count[:, None], count


def _mend_piece(
    patch: Mesh,
    rim: np.ndarray,
    start: np.ndarray,
    around: Mesh,
    frames: np.ndarray,
    bad: np.ndarray,
    lenient: float,
    folds: bool,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`~embryo_viewer.core.repair.mend.mend_on_surface` of one piece of the patch of
    :func:`_mend_across` (run in a worker process)."""
    return mend_on_surface(patch, rim, start, around, frames, bad=bad, lenient=lenient, folds=folds)


def _mend_across(
    source: Mesh,
    target: Mesh,
    labels: np.ndarray,
    pieces: list[Piece],
    H: dict[int, np.ndarray],
    left: np.ndarray,
    mend_folds: bool = False,
) -> tuple[dict[int, np.ndarray], np.ndarray]:
    """The triangles ``left`` (m,) bool mended on the whole surface, and with
    ``mend_folds`` the pleats (the triangles W(1) folds against a neighbour,
    :func:`~embryo_viewer.core.evaluate.quality.folded_on`, as ``evaluate`` counts them): H per
    partition and the (m,) bool triangles still to mend.

    A patch of :data:`ACROSS_RINGS` rings around the triangles to mend, and
    :data:`FOLD_RINGS` around the folded ones (across junctions), is mended on the
    target around it (all partitions) with its rim kept; a junction vertex starts
    from, and ends at, one position for all its partitions. The patch's separate
    pieces are mended apart, on the worker processes (:func:`_mend_piece`).
    """
    end = _junction_mean(source.n_vertices, pieces, H)[0]  # W(1)
    folded = folded_on(source, end, target) if mend_folds else np.zeros_like(left)
    if not (left.any() or folded.any()):
        return H, left
    ring = source.vertex_neighbours
    near = np.zeros(source.n_vertices, dtype=bool)
    near[source.F[left].ravel()] = True
    near = vertices_around(ring, near, ACROSS_RINGS)
    if folded.any():
        pleat = np.zeros(source.n_vertices, dtype=bool)
        pleat[source.F[folded].ravel()] = True
        near |= vertices_around(ring, pleat, FOLD_RINGS)
    faces = np.flatnonzero(near[source.F].all(axis=1))
    patch, verts = submesh(source, faces)
    local = np.full(source.n_vertices, -1, dtype=np.int64)
    local[verts] = np.arange(len(verts))
    start = end[verts]
    warps = {p.pid: p.warp for p in pieces}
    frames = _path_frames(source, labels, verts, warps)
    # the target around the patch (a patch's corner moves a few of its own edges at most)
    lenient = MEND_COVER * target.bbox_diagonal
    e = patch.edges
    lengths = np.linalg.norm(start[e[:, 0]] - start[e[:, 1]], axis=1)
    longest = np.zeros(len(verts))
    np.maximum.at(longest, e[:, 0], lengths)
    np.maximum.at(longest, e[:, 1], lengths)
    close = np.zeros(target.n_vertices, dtype=bool)
    close[points_near(cKDTree(target.V), start, 3.0 * longest + 3.0 * lenient)] = True
    around, _ = submesh(target, close[target.F].any(axis=1))
    folds = bool(folded.any())
    # the patch's separate pieces (around clusters far apart, pleats most of all) are
    # mended apart, on the worker processes, the piece with the most to mend first
    _, piece = connected_components(patch.vertex_neighbours, directed=False)
    face_piece = piece[patch.F[:, 0]]
    bad = left[faces]
    todo = bad | folded[faces]
    work = np.bincount(face_piece[todo], minlength=int(face_piece.max()) + 1)
    ids = np.argsort(-work, kind="stable")
    jobs, parts = [], []
    for c in ids:
        mine = face_piece == c
        sub, sv = submesh(patch, mine)
        # (every edge of the patch lies in one piece: its rim is the patch's there)
        rim = sub.boundary_vertices
        jobs.append((sub, rim, start[sv], around, frames[:, sv], bad[mine], lenient, folds))
        parts.append((mine, sv))
    Hp = start.copy()
    still_patch = np.zeros(len(patch.F), dtype=bool)
    for (mine, sv), (Hc, still_c) in zip(parts, run_jobs(_mend_piece, jobs), strict=True):
        Hp[sv], still_patch[mine] = Hc, still_c
    out = {}
    for p in pieces:
        mine = local[p.verts]
        inside = mine >= 0
        Hq = H[p.pid].copy()
        Hq[inside] = Hp[mine[inside]]
        out[p.pid] = Hq
    still = left.copy()
    still[faces] = still_patch
    return out, still
