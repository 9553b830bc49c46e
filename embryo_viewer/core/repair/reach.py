"""Reaching for the target vertices that H leaves far from every triangle: the tips
of features smaller than a source edge (a fingertip of stage 23, say)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from embryo_viewer.core.geometry.mesh import Mesh, vertices_around
from embryo_viewer.core.repair.editor import Editor

__all__ = [
    "DRAG_CANDIDATES",
    "DRAG_RINGS",
    "REACH_CANDIDATES",
    "REACH_STEPS",
    "reach_far",
    "reach_on_surface",
]


#: the source vertices (nearest first) tried for each target vertex to reach
REACH_CANDIDATES = 6


#: how far along the way to the target vertex a reaching corner is tried
REACH_STEPS = (1.0, 0.6, 0.3)


#: a reaching corner refused alone is tried with the vertices up to this many rings
#: around dragged along ...
DRAG_RINGS = 2


#: ... when it is one of this many nearest the target vertex
DRAG_CANDIDATES = 3


def reach_on_surface(
    source: Mesh,
    loop: np.ndarray,
    H: np.ndarray,
    target: Mesh,
    frames: np.ndarray,
    reach: float,
    bad: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """H (k, 3) with source vertices moved towards the target vertices that are
    further than ``reach`` (model units) from every triangle of H; and the (k_t,)
    bool target vertices still that far.

    A target vertex far from H is the tip of a feature smaller than a source
    edge (a fingertip of stage 23, say). For each such vertex, furthest first,
    the nearest free source vertices (:data:`REACH_CANDIDATES`) are tried in
    turn: moved all the way to it, or part of the way (:data:`REACH_STEPS`), their
    neighbours relaxed once; if that is refused, and the vertex is one of the
    :data:`DRAG_CANDIDATES` nearest, with the free vertices up to 1 and 2 rings
    around dragged along (the further, the less; :data:`DRAG_RINGS`). A trial is
    kept when the target vertex ends nearer, and it turns no triangle over, makes
    no sliver or pleat and uncovers no other target vertex (:meth:`Editor.judge`).
    A target vertex whose nearest candidates all failed for the previous one is
    not tried (until an edit is kept). The vertices ``loop`` (b,) stay where they
    are; ``frames`` (K + 1, k, 3) is W'(t) of the source vertices; ``bad``
    (m,) bool the triangles that are to be mended already, if known.
    """
    ed = Editor(source, loop, H, target, frames, bad, lenient=reach)
    reach_far(ed, reach)
    return ed.H, ed.cover > reach


def reach_far(ed: Editor, reach: float) -> None:
    """The edits of :func:`reach_on_surface`, made on ``ed``."""
    target = ed.target
    corners = cKDTree(ed.H)
    # a target vertex near a corner of H is near H: only the others are measured
    maybe = np.flatnonzero(corners.query(target.V)[0] > reach)
    if len(maybe) == 0:
        return
    far = maybe[ed.cover_of(maybe) > reach]
    if len(far) == 0:
        return
    far = far[np.argsort(-ed.cover_of(far))]
    k = min(REACH_CANDIDATES, ed.n)
    _, cands = corners.query(target.V[far], k=k)  # H is not edited before here
    failed: set[tuple[int, ...]] = set()  # candidates that reached nothing, as they were
    for t, cand in zip(far, np.reshape(cands, (len(far), k)), strict=True):
        # a target vertex whose nearest corners all failed for a further one next to it
        # (the same DRAG_CANDIDATES nearest, H unchanged since) is not tried again
        key = tuple(cand[:DRAG_CANDIDATES].tolist())
        if key in failed:
            continue
        for rank, c in enumerate(cand):
            if ed.cover_at(t) <= reach:
                break
            if ed.fixed[c]:
                continue
            if _reach_with(ed, c, t, DRAG_RINGS if rank < DRAG_CANDIDATES else 0):
                failed.clear()  # H changed: what failed may not fail now
                break
        else:
            if ed.cover_at(t) > reach:
                failed.add(key)


def _reach_with(ed: Editor, c: int, t: int, drag_rings: int) -> bool:
    """One corner ``c`` of H moved towards the target vertex ``t``: alone, its
    neighbours relaxed after it; then with the free vertices up to 1, ...,
    ``drag_rings`` rings around dragged along, less the further out (one corner
    pulled to a tip alone can fold its fan over). Each all the way or part of it
    (:data:`REACH_STEPS`); the first trial the editor keeps that brings ``t``
    nearer is kept (True)."""
    ring = ed.ring
    goal = ed.target.V[t]
    for rings in range(drag_rings + 1):
        if rings == 0:
            nbrs = ring.indices[ring.indptr[c] : ring.indptr[c + 1]]
            nbrs = nbrs[~ed.fixed[nbrs]]
        else:  # only once the corner alone was refused
            idx, w = _drag_weights(ring, c, ed.fixed, rings)
        for frac in REACH_STEPS:
            trial = ed.H.copy()
            step = frac * (goal - ed.H[c])
            if rings == 0:
                trial[c] = ed.onto.closest(ed.H[c] + step)[0]
                ed.relax(trial, nbrs, 1)
            else:
                trial[idx] = ed.onto.closest(ed.H[idx] + w[:, None] * step)[0]
            judged = ed.judge(trial, fewer=False)
            if judged is None:
                continue
            here = np.flatnonzero(judged.near_targets == t)
            if len(here) and judged.cover[here[0]] < 0.99 * ed.cover_at(t):
                ed.keep(trial, judged)
                return True
    return False


def _drag_weights(ring, c: int, fixed: np.ndarray, rings: int) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """The free vertices within ``rings`` edges of ``c`` (``ring``: the vertex adjacency)
    and how far each is dragged along with it: 1 for ``c``, less by ``1 / (rings + 1)``
    for each ring out."""
    hops = np.full(len(fixed), rings + 1)
    start = np.zeros(len(fixed), dtype=bool)
    start[c] = True
    for r in range(rings, -1, -1):  # the nearer rings overwrite the further
        hops[vertices_around(ring, start, r)] = r
    idx = np.flatnonzero((hops <= rings) & ~fixed)
    return idx, 1.0 - hops[idx] / (rings + 1.0)
