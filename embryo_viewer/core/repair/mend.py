"""Mending H on the target surface, once the disk maps have given it (docs/method.md §5).

The disk maps of :mod:`embryo_viewer.core.correspond.correspondence` leave two kinds of defect
that only the target surface can see:

* triangles turned over on the morph's path, or degenerate at its end or on the
  way (:func:`mend_on_surface`): a chord of the target's junction curve cuts a
  corner, or a digit's tip is reached through too few source vertices;
* target vertices left far from every triangle of H, the tips of features
  smaller than a source edge (:func:`reach_on_surface`).

Both move a few corners of H along the target surface (every trial is brought
back onto it by closest points) and keep a trial only when an :class:`Editor`
finds that it mends something and breaks nothing: no triangle newly turned over,
on the path or at its end; no sliver; no triangle newly folded against its
neighbour; no target vertex newly uncovered.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import partial

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from embryo_viewer.core.evaluate.quality import unit_normals
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.repair.editor import Editor, Verdict
from embryo_viewer.core.repair.reach import reach_far

__all__ = ["MEND_GROW", "mend_and_reach", "mend_clusters", "mend_on_surface"]

#: a mend that is refused is tried again with the vertices up to this many rings
#: around relaxed too
MEND_GROW = 4
#: ... for at most this many sweeps over the corners ...
SEARCH_SWEEPS = 3
#: ... with the free vertices up to this many rings around searched too, if refused
SEARCH_GROW = 1


def _clusters(F: np.ndarray, bad: np.ndarray, n: int) -> list[np.ndarray]:
    """The triangles ``bad`` (m,) bool grouped by shared corners: a list of face indices."""
    faces = np.flatnonzero(bad)
    # faces joined through their corners: a graph on faces + vertices
    rows = np.repeat(np.arange(len(faces)), 3)
    cols = len(faces) + F[faces].ravel()
    size = len(faces) + n
    graph = sp.coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(size, size))
    _, comp = connected_components(graph, directed=False)
    labels = comp[: len(faces)]
    return [faces[labels == c] for c in np.unique(labels)]


def mend_on_surface(
    source: Mesh,
    loop: np.ndarray,
    H: np.ndarray,
    target: Mesh,
    frames: np.ndarray,
    rounds: int = 4,
    relax: int = 2,
    bad: np.ndarray | None = None,
    lenient: float | None = None,
    folds: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """H (k, 3) with the triangles turned over on the path, or degenerate at its end
    or on the way (:func:`~embryo_viewer.core.repair.path.to_mend`), mended on the
    target surface; and the (m,) bool triangles left to mend
    (``bad``: those triangles before, if known).

    What the disk cannot mend: next to a junction, where the target's junction
    curve bends sharply between a triangle's two boundary corners, the free corner
    lands behind the chord. It goes to the apex of a triangle on that chord (as
    high as the chord is long, on the side the triangle has after W'(1)); the
    other free corners of the turned triangles move ``relax`` times to the mean of
    their neighbours; all are brought back onto the target by their closest
    points. Each cluster of such triangles (sharing corners) is mended on its own
    and kept when fewer triangles are left to mend and nothing else breaks
    (:meth:`Editor.judge`); a cluster refused is tried again with the free
    vertices up to :data:`MEND_GROW` rings around relaxed too; then with the
    residual H - W'(1) smoothed over those rings instead. A cluster every such
    proposal failed is searched for: each of its free corners in turn goes to the
    best of a few points on the target around it, where its triangles end least
    turned over or folded and stay thickest on the path (:meth:`Editor.place`;
    the path then swings a corner around, not through, its opposite edge). The vertices
    ``loop`` (b,) stay where they are. ``frames`` (K + 1, k, 3) is W'(t) of the
    source vertices at t = 0, 1/K, ..., 1. ``lenient``: how far (model units) a
    target vertex may end from H (default :data:`MEND_COVER` of the target's
    diagonal). With ``folds``, the pleats are mended afterwards too: triangles
    folded against a neighbour at t = 1, though none turned over on the way
    (:func:`_mend_folds`).
    """
    ed = Editor(source, loop, H, target, frames, bad, lenient)
    mend_clusters(ed, rounds, relax)
    if folds:
        _mend_folds(ed)
    return ed.H, ed.bad


def mend_clusters(ed: Editor, rounds: int = 4, relax: int = 2, search: bool = True) -> None:
    """The edits of :func:`mend_on_surface`, made on ``ed`` (the search for places
    last, unless not ``search``)."""
    if not ed.bad.any():
        return
    F, frames = ed.F, ed.frames
    up_end = unit_normals(frames[-1], F)  # each triangle's side after W'(1)

    def propose(faces: np.ndarray, grow: int) -> np.ndarray:
        """H with the corners of the turned triangles ``faces`` moved (see above), and
        the free vertices within ``grow`` rings of them relaxed with them."""
        H = ed.H
        trial = H.copy()
        pinned = ed.fixed.copy()
        two = faces[ed.fixed[F[faces]].sum(axis=1) == 2]
        if len(two):
            tri = F[two]
            k = np.argmin(ed.fixed[tri], axis=1)  # the free corner's place in the face
            rows = np.arange(len(tri))
            free = tri[rows, k]
            e0, e1 = tri[rows, (k + 1) % 3], tri[rows, (k + 2) % 3]
            d = H[e1] - H[e0]
            # the free corner lies left of e0 -> e1 about the triangle's normal
            side = np.cross(up_end[two], d)
            side /= np.maximum(np.linalg.norm(side, axis=1, keepdims=True), 1e-300)
            apex = 0.5 * (H[e0] + H[e1]) + side * np.linalg.norm(d, axis=1, keepdims=True)
            trial[free] = ed.onto.closest(apex)[0]
            pinned[free] = True
        ed.relax(trial, np.flatnonzero(ed.around(faces, grow) & ~pinned), relax * (1 + grow))
        return trial

    end = frames[-1]

    def smooth_residual(faces: np.ndarray, grow: int) -> np.ndarray:
        """H with the residual H - W'(1) of the free vertices within ``grow`` rings of
        the triangles ``faces`` made the mean of their neighbours' (the path moves
        the triangles more nearly rigidly), back onto the target each time."""
        trial = ed.H.copy()
        idx = np.flatnonzero(ed.around(faces, grow) & ~ed.fixed)
        rows = ed.ring[idx]
        for _ in range(relax * (1 + grow) if len(idx) else 0):
            res = (rows @ (trial - end)) / ed.moves.deg[idx, None]
            trial[idx] = ed.onto.closest(end[idx] + res)[0]
        return trial

    def search_places(faces: np.ndarray, grow: int) -> np.ndarray:
        return _search_places(ed, faces, grow)

    trials = [(propose, g) for g in range(MEND_GROW + 1)]
    trials += [(smooth_residual, g) for g in range(MEND_GROW + 1)]
    if search:
        trials += [(search_places, g) for g in range(SEARCH_GROW + 1)]
    proposals = [partial(how, grow=g) for how, g in trials]
    _mend_rounds(ed, lambda: ed.bad, proposals, rounds, fewer=True)


def _mend_rounds(
    ed: Editor,
    marked: Callable[[], np.ndarray],
    proposals: Sequence[Callable[[np.ndarray], np.ndarray]],
    rounds: int,
    fewer: bool,
    accept: Callable[[Verdict], bool] = lambda judged: True,
) -> None:
    """Round after round (at most ``rounds``, while an edit is kept), each cluster of
    the triangles ``marked()`` (m,) bool (sharing corners) tried with ``proposals``
    in turn, each giving a trial H for the cluster's faces; the first the editor lets
    through (:meth:`Editor.judge` with ``fewer``) and ``accept`` takes is kept. A
    cluster every proposal failed is not tried again as it was."""
    refused: set[tuple[int, ...]] = set()
    for _ in range(rounds):
        bad = marked()
        if not bad.any():
            break
        kept = False
        for faces in _clusters(ed.F, bad, ed.n):
            key = tuple(faces.tolist())
            if key in refused:
                continue
            for propose in proposals:
                trial = propose(faces)
                judged = ed.judge(trial, fewer=fewer)
                if judged is not None and accept(judged):
                    ed.keep(trial, judged)
                    kept = True
                    break
            else:
                refused.add(key)
        if not kept:
            break


def _search_places(ed: Editor, faces: np.ndarray, grow: int) -> np.ndarray:
    """H with the free corners of the triangles ``faces``, and the free vertices
    within ``grow`` rings, each in turn placed where its triangles end least turned
    over, folded or thin (:meth:`Editor.place`), sweep after sweep until none moves
    (at most :data:`SEARCH_SWEEPS`)."""
    trial = ed.H.copy()
    verts = np.flatnonzero(ed.around(faces, grow) & ~ed.fixed)
    for _ in range(SEARCH_SWEEPS):
        moved = [ed.place(trial, int(v)) for v in verts]
        if not any(moved):
            break
    return trial


def _mend_folds(ed: Editor, rounds: int = 4, relax: int = 2, wider: bool = True) -> None:
    """Pleats mended on ``ed`` (:func:`mend_on_surface` with ``folds``), in at most
    ``rounds`` rounds: each cluster of triangles folded against a neighbour (sharing
    corners; :meth:`Editor.folded`) has its free corners moved ``relax`` times to the
    mean of their neighbours; failing that, with the free vertices one ring around too
    (twice as many times); failing that, searched for places (:func:`_search_places`);
    failing that (unless not ``wider``), relaxed with two rings around (three times as
    many), then searched with one ring around. A trial is kept when
    fewer triangles around it are folded and nothing else breaks
    (:meth:`Editor.judge`: no triangle newly turned over on the path, no sliver, no
    target vertex uncovered)."""
    every = np.arange(len(ed.F))

    def relaxed(faces: np.ndarray, grow: int) -> np.ndarray:
        trial = ed.H.copy()
        ed.relax(trial, np.flatnonzero(ed.around(faces, grow) & ~ed.fixed), relax * (1 + grow))
        return trial

    def fewer_folds(judged: Verdict) -> bool:
        return bool(judged.folds.sum() < ed.folds_of(judged.touched).sum())

    proposals = [
        partial(relaxed, grow=0),
        partial(relaxed, grow=1),
        partial(_search_places, ed, grow=0),
    ]
    if wider:
        proposals += [partial(relaxed, grow=2), partial(_search_places, ed, grow=1)]
    _mend_rounds(ed, lambda: ed.folds_of(every), proposals, rounds, False, fewer_folds)


def mend_and_reach(
    source: Mesh,
    loop: np.ndarray,
    H: np.ndarray,
    target: Mesh,
    frames: np.ndarray,
    reach: float,
    bad: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`mend_on_surface` (without its search for places, which is left for the
    few clusters still there after every partition's mend: the mend across
    junctions), then :func:`reach_on_surface` with tolerance ``reach`` for both (one
    neighbourhood search for the two): H (k, 3) and the (m,) bool triangles left
    to mend."""
    ed = Editor(source, loop, H, target, frames, bad, lenient=reach)
    mend_clusters(ed, search=False)
    reach_far(ed, reach)
    return ed.H, ed.bad
