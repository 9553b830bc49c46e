"""The pieces' trajectories chosen together: each piece's candidates scored on its
interior edges, then the choices settled with the junction edges, which follow the
mean of their partitions' paths."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from embryo_viewer.core.correspond.junctions import junction_mean
from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.correspond.partitions import (
    submesh,
)
from embryo_viewer.core.evaluate.criterion import (
    edge_rates,
    robust_monotone_mask,
)
from embryo_viewer.core.evaluate.quality import degenerate_below, flip_history, path_triangles
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.candidates import (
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

__all__ = [
    "SHORTLIST",
    "Junctions",
    "best_end",
    "choose_trajectories",
    "settle",
    "settle_starts",
]


@dataclass(frozen=True)
class Junctions:
    """What the pieces' choices are settled on: the followed vertices (junction
    vertices and the corners of the triangles at the junctions), each piece's
    ``slots`` among them (j_i,) (in the order of its candidates' paths), ``count``
    (v,) the pieces each is in, the sampled junction ``edges`` (e, 2) and the
    junction ``faces`` (f, 3) in slot indices, ``scale`` the junction edges per
    sampled one and ``interior`` (p,) each piece's interior edges."""

    slots: list[np.ndarray]
    count: np.ndarray
    edges: np.ndarray
    faces: np.ndarray
    scale: float
    interior: list[int]

    def mean_paths(self, paths: Sequence[np.ndarray]) -> np.ndarray:
        """(S + 1, v, 3) the followed vertices' paths from each piece's (S + 1, j_i, 3),
        a junction vertex's the mean of its pieces'."""
        acc = np.zeros((len(paths[0]), len(self.count), 3))
        for slots, path in zip(self.slots, paths, strict=True):
            acc[:, slots] += path
        acc /= self.count[None, :, None]
        return acc

    def monotone_edges(self, acc: np.ndarray, which: np.ndarray | None = None) -> np.ndarray:
        """(e,) bool: the sampled junction edges (those of ``which``, when given) that keep
        one sign of change on the mean paths ``acc`` (:meth:`mean_paths`), by the
        criterion's robust rule as the pieces' candidates are scored."""
        e = self.edges if which is None else self.edges[which]
        lengths = np.linalg.norm(acc[:, e[:, 0]] - acc[:, e[:, 1]], axis=2)
        return robust_monotone_mask(edge_rates(lengths))

    def total(self, ratios: Sequence[float], junction_monotone: int) -> float:
        """The monotone edges of the whole morph: each piece's interior ones (its ratio
        times its interior edges) and the junction ones (``junction_monotone`` of the
        sample, scaled to all)."""
        inner = sum(r * n for r, n in zip(ratios, self.interior, strict=True))
        return inner + self.scale * float(junction_monotone)

    def monotone(self, acc: np.ndarray, ratios: Sequence[float]) -> float:
        """:meth:`total` with the junction edges judged on the mean paths ``acc``."""
        return self.total(ratios, int(np.count_nonzero(self.monotone_edges(acc))))

    def flips(self, acc: np.ndarray) -> int:
        """The most triangles at the junctions turned over at a step of the mean paths
        ``acc`` (:meth:`mean_paths`)."""
        if not len(self.faces):
            return 0
        steps = len(acc) - 1
        return path_triangles(lambda t: acc[round(t * steps)], self.faces, steps, quality=False)[0]


class _Running:
    """The whole morph's monotone edges and junction flips under one assignment of the
    pieces' options, updated when one piece changes its option: only the followed
    vertices of that piece, the junction edges and triangles on them are computed
    again (each junction vertex's mean path summed in the pieces' order, as
    :meth:`Junctions.mean_paths` sums it)."""

    def __init__(
        self,
        junctions: Junctions,
        options: Sequence[Sequence[Scored]],
        paths: Sequence[Sequence[np.ndarray]],
        assign: list[int],
    ) -> None:
        self.j, self.options, self.paths = junctions, options, paths
        self.assign = list(assign)
        self.acc = junctions.mean_paths([p[a] for p, a in zip(paths, assign, strict=True)])
        e, f = junctions.edges, junctions.faces
        # every option starts at the source (no junction: nothing to turn over)
        self.tiny = degenerate_below(self.acc[0]) if self.acc.shape[1] else 0.0
        self.mono = junctions.monotone_edges(self.acc)
        self.turns = flip_history(self.acc, f, self.tiny)
        n_vertices = len(junctions.count)
        # per piece: its slots' junction edges and triangles, and every piece's
        # followed vertices among its slots (their positions in both)
        self.edges_of, self.faces_of, self.overlap = [], [], []
        for slots in junctions.slots:
            mine = np.zeros(n_vertices, dtype=bool)
            mine[slots] = True
            self.edges_of.append(np.flatnonzero(mine[e].any(axis=1)))
            self.faces_of.append(np.flatnonzero(mine[f].any(axis=1)) if len(f) else f[:0, 0])
            where = np.full(n_vertices, -1, dtype=np.int64)
            where[slots] = np.arange(len(slots))
            pairs = []
            for other in junctions.slots:
                at = where[other]
                keep = np.flatnonzero(at >= 0)
                pairs.append((keep, at[keep]))
            self.overlap.append(pairs)

    def value(self, mono: np.ndarray, assign: Sequence[int]) -> float:
        ratios = [c[a].ratio for c, a in zip(self.options, assign, strict=True)]
        return self.j.total(ratios, int(np.count_nonzero(mono)))

    def worst(self, turns: np.ndarray) -> int:
        return int(turns.sum(axis=1).max()) if turns.size else 0

    def trial(self, i: int, option: int) -> tuple[list[int], np.ndarray, np.ndarray]:
        """Piece ``i`` taking ``option``: the assignment, its mean paths and its
        monotone junction edges (the triangles' flips are :meth:`turned`'s)."""
        assign = self.assign.copy()
        assign[i] = option
        slots = self.j.slots[i]
        mean = np.zeros((len(self.acc), len(slots), 3))
        for k, (keep, at) in enumerate(self.overlap[i]):
            if len(keep):
                mean[:, at] += self.paths[k][assign[k]][:, keep]
        mean /= self.j.count[slots][None, :, None]
        acc = self.acc.copy()
        acc[:, slots] = mean
        mono = self.mono.copy()
        mono[self.edges_of[i]] = self.j.monotone_edges(acc, self.edges_of[i])
        return assign, acc, mono

    def turned(self, i: int, acc: np.ndarray) -> np.ndarray:
        """The junction triangles' flip history with piece ``i``'s vertices on ``acc``."""
        turns = self.turns.copy()
        which = self.faces_of[i]
        if len(which):
            turns[:, which] = flip_history(acc, self.j.faces[which], self.tiny)
        return turns

    def take(self, assign: list[int], acc: np.ndarray, mono: np.ndarray, turns: np.ndarray) -> None:
        self.assign, self.acc, self.mono, self.turns = assign, acc, mono, turns


def settle(
    options: Sequence[Sequence[Scored]], paths: Sequence[Sequence[np.ndarray]], junctions: Junctions
) -> list[int]:
    """Which of its ``options`` each piece takes (their ``paths`` of the piece's followed
    vertices): from each piece's first, one piece at a time takes the option that keeps
    the most edges monotone in all, but never one that turns more triangles over at
    the junctions (where the pieces' paths are averaged, which no piece's own check
    sees) than the assignment it replaces; an assignment that turns some over gives
    way to one that turns fewer.

    Where every piece may take the linear morph, the same is done from all of them
    linear too, and the better of the two ends is kept (fewer triangles turned over,
    then more edges monotone; the first on a tie): one piece at a time cannot leave an
    assignment whose junctions lose more than any one piece's change gains back, and
    the whole linear morph is the one the method must never fall below.
    """
    starts = settle_starts(options)
    return best_end([_settle_from(_Running(junctions, options, paths, s)) for s in starts])


def settle_starts(options: Sequence[Sequence[Scored]]) -> list[list[int]]:
    """The assignments :func:`settle` walks from: each piece's first option, and every
    piece's linear one when each piece has one (and that is not the same)."""
    first = [0] * len(options)
    linear = [
        next((j for j, c in enumerate(cands) if c.trajectory.is_linear), -1) for cands in options
    ]
    if min(linear, default=-1) >= 0 and linear != first:
        return [first, linear]
    return [first]


def best_end(ends: Sequence[tuple[list[int], float, int]]) -> list[int]:
    """Of the walks' ends (assignment, monotone edges in all, most junction triangles
    turned over), the one that turns fewer over, then keeps more monotone (by more than
    half an edge); the first on a tie."""
    best = ends[0]
    for end in ends[1:]:
        if end[2] < best[2] or (end[2] == best[2] and end[1] > best[1] + 0.5):
            best = end
    return best[0]


def _settle_from(run: _Running) -> tuple[list[int], float, int]:
    """:func:`settle`'s walk from ``run``'s assignment: the assignment it ends on, its
    monotone edges in all and the most junction triangles it turns over at a step."""
    best, worst = run.value(run.mono, run.assign), run.worst(run.turns)
    for _ in range(2):
        changed = False
        for i, cands in enumerate(run.options):
            for j in range(len(cands)):
                if j == run.assign[i]:
                    continue
                trial, acc, mono = run.trial(i, j)
                value = run.value(mono, trial)
                if value > best + 0.5 or worst:
                    turns = run.turned(i, acc)
                    turned = run.worst(turns)
                    if turned < worst or (turned == worst and value > best + 0.5):
                        best, worst, changed = value, turned, True
                        run.take(trial, acc, mono, turns)
        if not changed:
            break
    return run.assign, best, worst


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
    # and the triangles at the junctions (a corner on one): they follow the mean
    # paths too, which no piece's own flip check sees
    ring = source.F[shared[source.F].any(axis=1)]
    jv, inverse = np.unique(np.concatenate([junction.ravel(), ring.ravel()]), return_inverse=True)
    jlocal = inverse[: junction.size].reshape(-1, 2)
    jfaces = inverse[junction.size :].reshape(-1, 3)
    slot = np.full(source.n_vertices, -1, dtype=np.int64)
    slot[jv] = np.arange(len(jv))
    slots: list[np.ndarray] = []
    for p, job in zip(pieces, jobs, strict=True):
        mine = np.flatnonzero(slot[p.verts] >= 0)
        slots.append(slot[p.verts[mine]])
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
    count = np.maximum(np.bincount(np.concatenate(slots), minlength=len(jv)), 1)
    n_junction = int(np.count_nonzero(shared[source.edges].any(axis=1)))
    scale = n_junction / max(len(junction), 1)
    junctions = Junctions(slots, count, jlocal, jfaces, scale, subs)
    assign = settle(options, paths, junctions)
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
