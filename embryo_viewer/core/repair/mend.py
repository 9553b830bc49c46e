"""Mending H on the target surface, once the disk maps have given it (docs/method.md §5).

The disk maps of :mod:`embryo_viewer.core.correspond.correspondence` leave two kinds of defect
that only the target surface can see:

* triangles that end the morph's path turned over, or degenerate
  (:func:`mend_on_surface`): a chord of the target's junction curve cuts a
  corner, or a digit's tip is reached through too few source vertices;
* target vertices left far from every triangle of H, the tips of features
  smaller than a source edge (:func:`reach_on_surface`).

Both move a few corners of H along the target surface (every trial is brought
back onto it by closest points) and keep a trial only when an :class:`_Editor`
finds that it mends something and breaks nothing: no triangle newly turned over,
on the path or at its end; no sliver; no triangle newly folded against its
neighbour; no target vertex newly uncovered.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from embryo_viewer.core.evaluate.quality import folded_triangles, triangle_quality, unit_normals
from embryo_viewer.core.geometry.locate import (
    BRUTE_FORCE_PAIRS,
    SurfaceProjector,
    closest_points_fast,
    points_near,
)
from embryo_viewer.core.geometry.mesh import Mesh, vertices_around

__all__ = [
    "DEGENERATE_QUALITY",
    "MEND_COVER",
    "MEND_QUALITY",
    "PATH_STEPS",
    "mend_and_reach",
    "mend_on_surface",
    "path_flipped",
    "reach_on_surface",
    "triangles_to_mend",
]

#: steps of the morph's path on which the mending step checks the flips
PATH_STEPS = 100
#: the least triangle quality a mending step may leave (unless it was lower before)
MEND_QUALITY = 0.01
#: a mend that is refused is tried again with the vertices up to this many rings
#: around relaxed too
MEND_GROW = 4
#: a triangle of H below this quality is degenerate and mended like a turned one
DEGENERATE_QUALITY = 1e-3
#: how far from H a target vertex may end after a mending step, of the target's
#: diagonal; :func:`reach_on_surface` reaches for the target vertices further out
MEND_COVER = 0.005
#: the source vertices (nearest first) tried for each target vertex to reach
REACH_CANDIDATES = 6
#: how far along the way to the target vertex a reaching corner is tried
REACH_STEPS = (1.0, 0.6, 0.3)
#: a reaching corner refused alone is tried with the vertices up to this many rings
#: around dragged along ...
DRAG_RINGS = 2
#: ... when it is one of this many nearest the target vertex
DRAG_CANDIDATES = 3
#: a cluster every other proposal failed is searched for: each free corner in turn
#: goes to the best of the points on the target this many fractions of its edges
#: away ...
SEARCH_RADII = (0.1, 0.25, 0.5)
#: ... in this many directions around it ...
SEARCH_DIRECTIONS = 12
#: ... for at most this many sweeps over the corners ...
SEARCH_SWEEPS = 3
#: ... with the free vertices up to this many rings around searched too, if refused
SEARCH_GROW = 1


def path_flipped(frames: np.ndarray, H: np.ndarray, F: np.ndarray) -> np.ndarray:
    """(m,) bool: triangles F that end the path turned over (an odd number of turns).

    The path is ``frames[k] + t_k (H - frames[-1])`` at t_k = k / K, with ``frames``
    (K + 1, n, 3) the W'(t_k)-deformed source (in a morph, W' averaged at the
    junctions, so that this is the morph's W(t)). Counted by
    :func:`~embryo_viewer.core.evaluate.quality.path_triangles`, the walk behind ``evaluate``'s
    ``flipped_faces``.
    """
    return _path_walk(frames, H, F, quality=False)[1]


def _path_walk(
    frames: np.ndarray, H: np.ndarray, F: np.ndarray, quality: bool = True
) -> tuple[int, np.ndarray, float]:
    """The most triangles of F turned over at one step of the path (see
    :func:`path_flipped`), the (m,) bool ones turned over at its end, and the
    smallest triangle quality on the way (nan with ``quality=False``, which
    skips it)."""
    state, qmin = _path_states(frames, H, F, quality)
    worst = int(state.sum(axis=0).max()) if state.size else 0
    least = float(qmin.min()) if len(qmin) else float("inf")
    return worst, state[:, -1], least if quality else float("nan")


def _path_states(
    frames: np.ndarray, H: np.ndarray, F: np.ndarray, quality: bool = True
) -> tuple[np.ndarray, np.ndarray]:
    """(m, K) bool: whether each triangle of F (m, 3) is turned over after step
    k = 1 .. K of the path (see :func:`path_flipped`); and (m,) the smallest quality
    of each on the way (inf with ``quality=False``, which skips it).

    The walk of :func:`~embryo_viewer.core.evaluate.quality.path_triangles`, all steps at
    once (in blocks of triangles): a triangle turns at a step when its normal
    points against its last proper (not degenerate) normal before.
    """
    K = len(frames) - 1
    tiny = 1e-24 * float(np.ptp(frames[0], axis=0).max()) ** 4  # |n|^2 of a degenerate one
    used, inverse = np.unique(F, return_inverse=True)
    F = inverse.reshape(-1, 3)
    # the path of each corner by coordinate, (3, k, K + 1): every gather below takes
    # whole rows, and the cross products work on contiguous planes
    t = np.arange(K + 1) / K
    P = np.ascontiguousarray(frames[:, used].transpose(2, 1, 0))
    P += (H[used] - frames[-1, used]).T[:, :, None] * t
    states = np.zeros((len(F), K), dtype=bool)
    qmin = np.full(len(F), np.inf)
    steps = np.arange(K + 1)[None, :]
    block = max(1, 200_000 // (K + 1))
    for lo in range(0, len(F), block):
        f = F[lo : lo + block]
        u = P[:, f[:, 1]] - P[:, f[:, 0]]  # the triangles' edges at every step, (3, j, K + 1)
        v = P[:, f[:, 2]] - P[:, f[:, 0]]
        n = np.stack(
            [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        )
        nn = np.einsum("ijk,ijk->jk", n, n)
        if quality:
            w = v - u
            lsum = sum(np.einsum("ijk,ijk->jk", d, d) for d in (u, v, w))
            q = 2.0 * np.sqrt(3.0) * np.sqrt(nn) / np.maximum(lsum, 1e-300)
            qmin[lo : lo + block] = q.min(axis=1)
        ok = nn > tiny
        ok[:, 0] = True  # the source's own orientation is the first reference
        if ok.all():
            ref = n[:, :, :-1]
        else:  # a degenerate step: the last proper normal before it is the reference
            last = np.maximum.accumulate(np.where(ok, steps, 0), axis=1)[:, :-1]
            ref = np.take_along_axis(n, np.broadcast_to(last, (3, *last.shape)), axis=2)
        turned = ok[:, 1:] & (np.einsum("ijk,ijk->jk", n[:, :, 1:], ref) <= 0)
        states[lo : lo + block] = np.logical_xor.accumulate(turned, axis=1)
    return states, qmin


def triangles_to_mend(frames: np.ndarray, H: np.ndarray, F: np.ndarray) -> np.ndarray:
    """(m,) bool: triangles F turned over at some step of the path (see
    :func:`path_flipped`; at its end, or turned and back on the way, which
    ``evaluate``'s ``flipped_faces`` counts too) or degenerate at t = 1 (quality
    below :data:`DEGENERATE_QUALITY`)."""
    state, _ = _path_states(frames, H, F, quality=False)
    return state.any(axis=1) | (triangle_quality(H, F) < DEGENERATE_QUALITY)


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


#: what :meth:`_Editor.judge` says of a trial it lets through: its triangles to mend,
#: the target vertices it measured and their distances, the triangles around its moved
#: corners and their path states and least qualities (:func:`_path_states`), and those
#: triangles with their neighbours and which of them are folded
Judged = tuple[
    np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray
]


class _Editor:
    """H (k, 3) of ``source`` on ``target`` under trial edits, and the judge of each.

    ``loop`` (b,) are the source vertices that must not move; ``frames``
    (K + 1, k, 3) is W'(t) of the source vertices at t = 0, 1/K, ..., 1;
    ``lenient`` how far (model units) a target vertex may end from H after an
    edit (default :data:`MEND_COVER` of the target's diagonal).
    """

    def __init__(
        self,
        source: Mesh,
        loop: np.ndarray,
        H: np.ndarray,
        target: Mesh,
        frames: np.ndarray,
        bad: np.ndarray | None,
        lenient: float | None = None,
    ) -> None:
        self.F = F = source.F
        self.n = source.n_vertices
        self.frames = frames
        self.H = np.array(H, dtype=np.float64)
        self.fixed = np.zeros(self.n, dtype=bool)
        self.fixed[loop] = True
        self.ring = source.vertex_neighbours
        self.face_ring = source.face_neighbours  # triangles sharing an edge
        # each triangle's turns on the path under H, and its least quality there (nan
        # until a judge needs it); both kept up to date
        self.state, _ = _path_states(frames, self.H, F, quality=False)
        self._qpath = np.full(len(F), np.nan)
        self._folds = np.full(len(F), -1, dtype=np.int8)  # folded under H: 1, 0, -1 unknown
        self._under = np.full((len(F), 3), np.nan)  # the target's normal under each, under H
        # the triangles to mend: turned over at some step of the path, or degenerate
        if bad is None:
            bad = self.state.any(axis=1) | (triangle_quality(self.H, F) < DEGENERATE_QUALITY)
        self.bad = bad.copy()
        self.deg = np.asarray(self.ring.sum(axis=1)).ravel()
        self.target = target
        self.lenient = MEND_COVER * target.bbox_diagonal if lenient is None else lenient
        self.target_tree = cKDTree(target.V)
        self.onto = SurfaceProjector(target.V, target.F)  # closest points, trees built once
        self.target_normals = unit_normals(target.V, target.F)
        self._cover = np.full(target.n_vertices, np.nan)  # nan: not measured yet
        # the closest points on H, searched once: on the triangles as they were then,
        # those moved since (kept edits) looked at apart
        self._cover_search: SurfaceProjector | None = None
        self._moved = np.zeros(len(F), dtype=bool)
        m = len(F)
        # the triangles around each vertex: row v of a (n, m) CSR incidence
        self.fans = sp.csr_matrix(
            (np.ones(3 * m), (F.ravel(), np.repeat(np.arange(m), 3))), shape=(self.n, m)
        )

    @property
    def cover(self) -> np.ndarray:
        """(k_t,) how far each target vertex is from the triangles of H."""
        return self.cover_of(np.arange(self.target.n_vertices))

    def cover_of(self, idx: np.ndarray) -> np.ndarray:
        """(j,) how far the target vertices ``idx`` are from the triangles of H: each
        measured once, when first asked, then kept up to date as H is edited (for
        the target vertices near the moved corners; the others keep theirs)."""
        todo = idx[np.isnan(self._cover[idx])]
        if len(todo):
            self._cover[todo] = self._distances(self.target.V[todo])
        return self._cover[idx]

    def _distances(self, points: np.ndarray) -> np.ndarray:
        """(j,) how far ``points`` (j, 3) are from the triangles of H, exactly: the
        search trees are built once, on H as it was then; a point whose nearest
        triangle there has moved since is measured afresh, and the others against
        the moved triangles too."""
        F = self.F
        if len(F) * len(points) <= BRUTE_FORCE_PAIRS:
            return closest_points_fast(self.H, F, points)[1]
        if self._cover_search is None:
            self._cover_search = SurfaceProjector(self.H, F)
            self._moved[:] = False
        _, d, face = self._cover_search.closest(points)
        stale = self._moved[face]
        if stale.any():
            d[stale] = closest_points_fast(self.H, F, points[stale])[1]
        moved = np.flatnonzero(self._moved)
        if len(moved) and not stale.all():
            fresh = ~stale
            d[fresh] = np.minimum(d[fresh], closest_points_fast(self.H, F[moved], points[fresh])[1])
        return d

    def cover_at(self, t: int) -> float:
        """How far the target vertex ``t`` is from the triangles of H (:meth:`cover_of`)."""
        return float(self.cover_of(np.array([t]))[0])

    def qpath(self, faces: np.ndarray) -> np.ndarray:
        """(j,) the least quality of the triangles ``faces`` on the path under H."""
        todo = faces[np.isnan(self._qpath[faces])]
        if len(todo):
            self._qpath[todo] = _path_states(self.frames, self.H, self.F[todo])[1]
        return self._qpath[faces]

    def folds_of(self, faces: np.ndarray) -> np.ndarray:
        """(j,) bool: the triangles ``faces`` folded against a neighbour under H
        (:meth:`folded`, remembered until an edit moves them)."""
        todo = faces[self._folds[faces] < 0]
        if len(todo):
            self._folds[todo] = self.folded(self.H, todo)
        return self._folds[faces] > 0

    def folded(self, P: np.ndarray, faces: np.ndarray) -> np.ndarray:
        """(j,) bool: the triangles ``faces`` folded against a triangle sharing an
        edge at the positions P (:func:`~embryo_viewer.core.evaluate.quality.folded_triangles`:
        a pleat that no turn on the path shows, but the shading does; not where the
        target itself turns that way, at a fingertip smaller than an edge)."""
        rows = self.face_ring[faces].tocoo()

        def along(asked: np.ndarray) -> np.ndarray:
            # the target normal under a triangle whose corners are where H has them is
            # remembered (until an edit moves it)
            corners = P[self.F[asked]]
            same = np.all(corners == self.H[self.F[asked]], axis=(1, 2))
            known = same & ~np.isnan(self._under[asked, 0])
            out = np.empty((len(asked), 3))
            out[known] = self._under[asked[known]]
            need = ~known
            if need.any():
                out[need] = self.target_normals[self.onto.closest(corners[need].mean(axis=1))[2]]
                fresh = need & same
                self._under[asked[fresh]] = out[fresh]
            return out

        return folded_triangles(P, self.F, (faces[rows.row], rows.col), along)[faces]

    def place(self, trial: np.ndarray, v: int) -> bool:
        """Move the vertex ``v`` of ``trial`` (in place) to the best of the points on
        the target around it (:data:`SEARCH_RADII` of its triangles' mean edge away,
        in :data:`SEARCH_DIRECTIONS` directions in the target's tangent plane, each
        brought back onto it): best is fewest triangles around ``v`` turned over on
        the path or folded against a neighbour at its end, then the highest least
        quality of those triangles on the path. True when ``v`` moved."""
        F = self.F
        fan = self.fans.indices[self.fans.indptr[v] : self.fans.indptr[v + 1]]
        corners = trial[F[fan]]
        step = float(np.linalg.norm(corners - corners[:, [1, 2, 0]], axis=2).mean())
        normal = self.target_normals[self.onto.closest(trial[v])[2][0]]
        # a basis of the plane across the normal
        a = np.cross(normal, np.eye(3)[np.argmin(np.abs(normal))])
        a /= np.linalg.norm(a)
        b = np.cross(normal, a)
        turn = 2.0 * np.pi * np.arange(SEARCH_DIRECTIONS) / SEARCH_DIRECTIONS
        ring = np.cos(turn)[:, None] * a + np.sin(turn)[:, None] * b
        offsets = np.concatenate([r * step * ring for r in SEARCH_RADII])
        places = np.vstack([trial[v], self.onto.closest(trial[v] + offsets)[0]])
        bad, quality = self._fan_scores(trial, v, fan, places)
        # the first of the best (a stable sort: the place it has, unless one is better)
        best = np.lexsort((-quality, bad))[0]
        if best == 0:
            return False
        trial[v] = places[best]
        return True

    def _fan_scores(
        self, trial: np.ndarray, v: int, fan: np.ndarray, places: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """For each of ``places`` (c, 3) of the vertex ``v`` in ``trial``: (c,) how many
        of the triangles ``fan`` around ``v`` and their neighbours are turned over at
        some step of the path or folded against each other at its end, and (c,) the
        least quality of ``fan`` on the path. All places at once, on c copies of the
        triangles around."""
        F = self.F
        nbrs = self.face_ring[fan].tocoo()
        touched, inverse = np.unique(np.concatenate([fan, nbrs.col]), return_inverse=True)
        used, corner = np.unique(F[touched], return_inverse=True)
        local = corner.reshape(-1, 3)  # the touched triangles on the used vertices
        c, u, k = len(places), len(used), len(touched)
        P = np.broadcast_to(trial[used], (c, u, 3)).copy()
        P[:, np.searchsorted(used, v)] = places
        P = P.reshape(-1, 3)
        shift = (u * np.arange(c))[:, None, None]
        mine = inverse[: len(fan)]  # the fan among the touched
        fan_F = (local[mine][None] + shift).reshape(-1, 3)
        frames = np.tile(self.frames[:, used], (1, c, 1))
        state, qpath = _path_states(frames, P, fan_F)
        turned = state.any(axis=1).reshape(c, -1)
        # folds: each fan triangle against each neighbour, both ways
        a, b = mine[nbrs.row], inverse[len(fan) :]
        ab = np.concatenate([a, b]), np.concatenate([b, a])
        all_F = (local[None] + shift).reshape(-1, 3)
        offs = k * np.arange(c)[:, None]
        pairs = ((ab[0][None] + offs).ravel(), (ab[1][None] + offs).ravel())

        def along(asked: np.ndarray) -> np.ndarray:
            # (the face with the nearest centroid: near enough to rank the places by,
            # and much cheaper than the closest point; the judge uses that)
            return self.target_normals[self.onto.tree.query(P[all_F[asked]].mean(axis=1))[1]]

        folds = folded_triangles(P, all_F, pairs, along).reshape(c, k)
        # a fan triangle turned and folded is one bad triangle
        folds[:, mine] |= turned
        return folds.sum(axis=1), qpath.reshape(c, -1).min(axis=1)

    def around(self, faces: np.ndarray, grow: int) -> np.ndarray:
        """(n,) bool: the corners of the triangles ``faces`` and the vertices within
        ``grow`` rings of them."""
        near = np.zeros(self.n, dtype=bool)
        near[self.F[faces].ravel()] = True
        return vertices_around(self.ring, near, grow)

    def relax(self, trial: np.ndarray, idx: np.ndarray, times: int) -> None:
        """Move the vertices ``idx`` of ``trial`` ``times`` to the mean of their
        neighbours, each time back onto the target (in place)."""
        if len(idx) == 0 or times == 0:
            return
        rows = self.ring[idx]  # the neighbours of the moving vertices only
        for _ in range(times):
            trial[idx] = self.onto.closest((rows @ trial) / self.deg[idx, None])[0]

    def judge(self, trial: np.ndarray, fewer: bool) -> Judged | None:
        """(the trial's triangles to mend, the target vertices near its moved corners,
        their distances to the trial) when ``trial`` may replace H, else None.

        It may when it leaves fewer triangles to mend (``fewer``) or, without
        ``fewer``, none that H did not have; folds no more triangles against a
        neighbour (:meth:`folded`); turns no more triangles around the moved
        corners over at any step of the path; leaves no triangle there below
        :data:`MEND_QUALITY`, at the end or on the way (unless one was below
        already); and leaves no target vertex near the moved corners further from
        H than it was (beyond ``lenient``).
        """
        F, H = self.F, self.H
        moved = np.any(trial != H, axis=1)
        around = np.flatnonzero(moved[F].any(axis=1))
        if len(around) == 0:
            return None
        q_new = triangle_quality(trial, F[around])
        trial_state, trial_qpath = _path_states(self.frames, trial, F[around])
        trial_bad = self.bad.copy()
        trial_bad[around] = trial_state.any(axis=1) | (q_new < DEGENERATE_QUALITY)
        if fewer and trial_bad.sum() >= self.bad.sum():
            return None
        if not fewer and np.any(trial_bad[around] & ~self.bad[around]):
            return None
        # no triangle turned over on the way that was not before, and no sliver for a
        # flip: the triangles around keep their shape, at the end and on the way
        if trial_state.sum(axis=0).max() > self.state[around].sum(axis=0).max():
            return None
        if q_new.min() < min(MEND_QUALITY, float(triangle_quality(H, F[around]).min())):
            return None
        if trial_qpath.min() < min(MEND_QUALITY, float(self.qpath(around).min())):
            return None
        # no fold: no more triangles face against a neighbour (a turn is not traded for a
        # pleat, which no turn on the path shows but the shading does); tested after the
        # path, which is cheaper to ask
        touched = np.union1d(around, self.face_ring[around].indices)
        trial_folds = self.folded(trial, touched)
        if trial_folds.sum() > self.folds_of(touched).sum():
            return None
        # nor a lost corner of the target: no target vertex near the moved corners
        # ends further from the triangles around them (all others keep theirs)
        pts = np.vstack([H[moved], trial[moved]])
        edges = H[F[around]] - H[F[around]][:, [1, 2, 0]]
        reach = float(np.linalg.norm(edges, axis=2).max())
        # (a target vertex left uncovered is far from H: look a few MEND_COVER out)
        near_t = points_near(self.target_tree, pts, reach + 3.0 * self.lenient)
        new_cover = np.zeros(0)
        if len(near_t):
            # measured on the triangles within two rings of the moved corners
            faces_near = F[vertices_around(self.ring, moved, 2)[F].any(axis=1)]
            tv = self.target.V[near_t]
            was = self.cover_of(near_t)
            before = closest_points_fast(H, faces_near, tv)[1]
            after = closest_points_fast(trial, faces_near, tv)[1]
            # one covered by triangles further away (between digits, say) keeps that
            local = before <= was * (1.0 + 1e-9)
            worse = local & (after > np.maximum(1.01 * before, self.lenient))
            # the distances to the trial: the unchanged triangles are as far as before
            new_cover = np.where(local, after, np.minimum(was, after))
            if worse.any():
                now = closest_points_fast(trial, F, tv[worse])[1]
                if np.any(now > np.maximum(1.01 * was[worse], self.lenient)):
                    return None
                new_cover[worse] = now
        return (
            trial_bad,
            near_t,
            new_cover,
            around,
            trial_state,
            trial_qpath,
            touched,
            trial_folds,
        )

    def keep(self, trial: np.ndarray, judged: Judged) -> None:
        """Make ``trial`` H (``judged``: what :meth:`judge` said of it)."""
        self.H = trial
        self.bad, near_t, new_cover, around, state, qpath, touched, folds = judged
        self.state[around], self._qpath[around] = state, qpath
        # the folds change only where a corner moved or a neighbour's did
        self._folds[touched] = folds
        self._under[around] = np.nan
        self._moved[around] = True
        # (a target vertex whose nearest triangle moved away may be nearer another:
        # its distance is then an upper bound, the one the edit was judged by)
        self._cover[near_t] = new_cover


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
    """H (k, 3) with the triangles whose path ends turned over, or that end degenerate,
    mended on the target surface; and the (m,) bool triangles left to mend
    (``bad``: those triangles before, if known).

    What the disk cannot mend: next to a junction, where the target's junction
    curve bends sharply between a triangle's two boundary corners, the free corner
    lands behind the chord. It goes to the apex of a triangle on that chord (as
    high as the chord is long, on the side the triangle has after W'(1)); the
    other free corners of the turned triangles move ``relax`` times to the mean of
    their neighbours; all are brought back onto the target by their closest
    points. Each cluster of such triangles (sharing corners) is mended on its own
    and kept when fewer triangles are left to mend and nothing else breaks
    (:meth:`_Editor.judge`); a cluster refused is tried again with the free
    vertices up to :data:`MEND_GROW` rings around relaxed too; then with the
    residual H - W'(1) smoothed over those rings instead. A cluster every such
    proposal failed is searched for: each of its free corners in turn goes to the
    best of a few points on the target around it, where its triangles end least
    turned over or folded and stay thickest on the path (:meth:`_Editor.place`;
    the path then swings a corner around, not through, its opposite edge). The vertices
    ``loop`` (b,) stay where they are. ``frames`` (K + 1, k, 3) is W'(t) of the
    source vertices at t = 0, 1/K, ..., 1. ``lenient``: how far (model units) a
    target vertex may end from H (default :data:`MEND_COVER` of the target's
    diagonal). With ``folds``, the pleats are mended afterwards too: triangles
    folded against a neighbour at t = 1, though none turned over on the way
    (:func:`_mend_folds`).
    """
    ed = _Editor(source, loop, H, target, frames, bad, lenient)
    _mend(ed, rounds, relax)
    if folds:
        _mend_folds(ed)
    return ed.H, ed.bad


def _mend(ed: _Editor, rounds: int = 4, relax: int = 2, search: bool = True) -> None:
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
            res = (rows @ (trial - end)) / ed.deg[idx, None]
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
    ed: _Editor,
    marked: Callable[[], np.ndarray],
    proposals: list[Callable[[np.ndarray], np.ndarray]],
    rounds: int,
    fewer: bool,
    accept: Callable[[Judged], bool] = lambda judged: True,
) -> None:
    """Round after round (at most ``rounds``, while an edit is kept), each cluster of
    the triangles ``marked()`` (m,) bool (sharing corners) tried with ``proposals``
    in turn, each giving a trial H for the cluster's faces; the first the editor lets
    through (:meth:`_Editor.judge` with ``fewer``) and ``accept`` takes is kept. A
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


def _search_places(ed: _Editor, faces: np.ndarray, grow: int) -> np.ndarray:
    """H with the free corners of the triangles ``faces``, and the free vertices
    within ``grow`` rings, each in turn placed where its triangles end least turned
    over, folded or thin (:meth:`_Editor.place`), sweep after sweep until none moves
    (at most :data:`SEARCH_SWEEPS`)."""
    trial = ed.H.copy()
    verts = np.flatnonzero(ed.around(faces, grow) & ~ed.fixed)
    for _ in range(SEARCH_SWEEPS):
        moved = [ed.place(trial, int(v)) for v in verts]
        if not any(moved):
            break
    return trial


def _mend_folds(ed: _Editor, rounds: int = 2, relax: int = 2) -> None:
    """Pleats mended on ``ed`` (:func:`mend_on_surface` with ``folds``): each cluster
    of triangles folded against a neighbour (sharing corners; :meth:`_Editor.folded`)
    has its free corners moved ``relax`` times to the mean of their neighbours;
    failing that, with the free vertices one ring around too (twice as many times);
    failing that, searched for places (:func:`_search_places`). A trial is kept when
    fewer triangles around it are folded and nothing else breaks
    (:meth:`_Editor.judge`: no triangle newly turned over on the path, no sliver, no
    target vertex uncovered)."""
    every = np.arange(len(ed.F))

    def relaxed(faces: np.ndarray, grow: int) -> np.ndarray:
        trial = ed.H.copy()
        ed.relax(trial, np.flatnonzero(ed.around(faces, grow) & ~ed.fixed), relax * (1 + grow))
        return trial

    def fewer_folds(judged: Judged) -> bool:
        # (judged[6], judged[7]: the triangles around and which of them fold)
        return bool(judged[7].sum() < ed.folds_of(judged[6]).sum())

    proposals = [
        partial(relaxed, grow=0),
        partial(relaxed, grow=1),
        partial(_search_places, ed, grow=0),
    ]
    _mend_rounds(ed, lambda: ed.folds_of(every), proposals, rounds, False, fewer_folds)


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
    no sliver or pleat and uncovers no other target vertex (:meth:`_Editor.judge`).
    A target vertex whose nearest candidates all failed for the previous one is
    not tried (until an edit is kept). The vertices ``loop`` (b,) stay where they
    are; ``frames`` (K + 1, k, 3) is W'(t) of the source vertices; ``bad``
    (m,) bool the triangles that are to be mended already, if known.
    """
    ed = _Editor(source, loop, H, target, frames, bad, lenient=reach)
    _reach(ed, reach)
    return ed.H, ed.cover > reach


def _reach(ed: _Editor, reach: float) -> None:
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


def _reach_with(ed: _Editor, c: int, t: int, drag_rings: int) -> bool:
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
            here = np.flatnonzero(judged[1] == t)
            if len(here) and judged[2][here[0]] < 0.99 * ed.cover_at(t):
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
    ed = _Editor(source, loop, H, target, frames, bad, lenient=reach)
    _mend(ed, search=False)
    _reach(ed, reach)
    return ed.H, ed.bad
