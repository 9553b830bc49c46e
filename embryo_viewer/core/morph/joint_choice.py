"""The pieces' trajectories chosen together: each piece's candidates scored on its
interior edges, then the choices settled with the junction edges, which follow the
mean of their partitions' paths."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from embryo_viewer.core.correspond.junctions import junction_mean
from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.correspond.partitions import (
    submesh,
)
from embryo_viewer.core.evaluate.criterion import (
    edge_rates,
    monotone_mask,
)
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.candidates import (
    SAMPLE_STEPS,
    Choice,
    Scored,
    candidates_of,
    rank,
    reference_of,
    sample_edges,
    score,
    with_arap,
)
from embryo_viewer.core.morph.choice import explain, report, shortlist, with_path
from embryo_viewer.core.morph.morph import Piece
from embryo_viewer.core.morph.trajectory import LINEAR
from embryo_viewer.core.parallel import run_jobs
from embryo_viewer.core.warp.fit import (
    FitResult,
)

__all__ = ["SHORTLIST", "choose_trajectories"]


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
        return [], [with_path(Scored(LINEAR, 0.0, 0.0), V, H, faces, follow)]
    scored = score(V, H, interior, candidates_of(fit, forms))
    if "arap" in forms:
        scored += score(V, H, interior, with_arap(rank(scored)), faces)
    listed = shortlist(
        V, H, rank(scored), faces, reference_of(fit), SHORTLIST, follow, allowed, with_linear=True
    )
    return scored, listed


#: candidates per piece that the joint choice tries (besides the paper's)
SHORTLIST = 2


def choose_trajectories(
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
    counts = junction_mean(source.n_vertices, pieces, {p.pid: p.H for p in pieces})[1]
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
        inner = sum(c[a].ratio * n for c, a, n in zip(options, assign, subs, strict=True))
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
        out.append(
            replace(p, choice=Choice(chosen.trajectory, report(chosen, scored, listed), reason))
        )
    return out
