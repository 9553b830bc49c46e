"""Mending on the whole morph's path (not in the paper): each partition's H mended
where the path, junctions averaged, turns a triangle over or leaves the target
uncovered; then what is left, and the pleats when asked for, mended across the
junctions on the target surface."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Protocol, TypeVar

import numpy as np
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from embryo_viewer.core.correspond.correspondence import Correspondence
from embryo_viewer.core.correspond.harmonic import boundary_loop
from embryo_viewer.core.correspond.junctions import junction_mean
from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.correspond.partitions import (
    submesh,
)
from embryo_viewer.core.evaluate.quality import folded_on
from embryo_viewer.core.geometry.locate import points_near
from embryo_viewer.core.geometry.mesh import Mesh, vertices_around
from embryo_viewer.core.parallel import run_jobs
from embryo_viewer.core.repair.editor import MEND_COVER
from embryo_viewer.core.repair.mend import mend_and_reach, mend_on_surface
from embryo_viewer.core.repair.path import PATH_STEPS
from embryo_viewer.core.warp.deform import Composite
from embryo_viewer.core.warp.warp_eval import WarpEvaluator


class MendedPiece(Protocol):
    """What the mending reads of a partition's piece of the morph
    (:class:`~embryo_viewer.core.morph.morph.Piece`, a dataclass)."""

    pid: int
    verts: np.ndarray
    H: np.ndarray
    warp: Composite | None
    correspondence: Correspondence | None


PieceT = TypeVar("PieceT", bound=MendedPiece)

__all__ = [
    "ACROSS_RINGS",
    "FOLD_RINGS",
    "MendedPiece",
    "mend_across",
    "mend_job",
    "mend_pieces",
    "path_frames",
]

#: rings of source vertices around the triangles left after the partitions' own
#: mending that the mend across junctions may move
ACROSS_RINGS = 6


#: ... and this many around the triangles folded against a neighbour at t = 1 (pleats,
#: mended too when asked for)
FOLD_RINGS = 3


def mend_pieces(
    source: Mesh,
    target: Mesh,
    spec: PartitionSpec,
    pieces: Sequence[PieceT],
    mended: dict[int, tuple[np.ndarray, np.ndarray]],
    reach: float,
    step: Callable[[str], None],
    mend_folds: bool = False,
) -> list[PieceT]:
    """The pieces with H mended where the proposed path turns a triangle over, or
    makes it degenerate (at its end or on the way), and where it leaves target vertices
    uncovered
    (:mod:`~embryo_viewer.core.repair.mend`); with ``mend_folds``, where W(1) folds a
    triangle against a neighbour too (most pleats touch a junction, so these are
    mended across junctions, after the partitions).

    The path is the whole morph's, junctions averaged: a junction vertex follows
    the mean of its partitions' W'(t), which a partition's own path does not see.
    First one job per partition (:func:`mend_job`, with its junction vertices kept
    where they are; ``mended`` holds those already run in the task graph, the rest
    run here on the worker processes, reaching for target vertices further than
    ``reach``); then, for the triangles left, one mend on the surface around them
    (:func:`mend_across`, with the search for places), where a junction vertex
    moves too, the same way in all its partitions.
    """
    warps = {p.pid: p.warp for p in pieces}
    todo = [
        p
        for p in pieces
        if p.correspondence is not None and p.warp is not None and p.pid not in mended
    ]
    late = run_jobs(
        mend_job,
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
        H, left = mend_across(source, target, spec.source, pieces, H, left, mend_folds)
    out = []
    for p in pieces:
        if p.pid not in H or p.correspondence is None:
            out.append(p)
            continue
        turned = int(np.count_nonzero(left[spec.source == p.pid]))
        corr = replace(p.correspondence, H=H[p.pid], turned=turned)
        out.append(replace(p, H=H[p.pid], correspondence=corr))  # type: ignore[type-var]
    return out


def path_frames(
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


def mend_job(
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
    from H are reached for (:func:`~embryo_viewer.core.repair.reach.reach_on_surface`).
    """
    faces = source_labels == pid
    sub_s, verts = submesh(source, faces)
    frames = path_frames(source, source_labels, verts, warps)
    sub_t, _ = submesh(target, target_labels == pid)
    rim = boundary_loop(sub_s.F)
    H, bad = mend_and_reach(sub_s, rim, H, sub_t, frames, reach)
    return H, np.flatnonzero(faces)[bad]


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
    :func:`mend_across` (run in a worker process)."""
    return mend_on_surface(patch, rim, start, around, frames, bad=bad, lenient=lenient, folds=folds)


def mend_across(
    source: Mesh,
    target: Mesh,
    labels: np.ndarray,
    pieces: Sequence[PieceT],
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
    end = junction_mean(source.n_vertices, pieces, H)[0]  # W(1)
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
    frames = path_frames(source, labels, verts, warps)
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
