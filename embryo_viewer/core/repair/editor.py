"""The judge of every repair: H under trial edits, and whether an edit mends
something and breaks nothing (no triangle newly turned over on the path or at its
end, no sliver, no triangle newly folded against its neighbour, no target vertex
newly uncovered)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from embryo_viewer.core.evaluate.quality import folded_triangles, triangle_quality, unit_normals
from embryo_viewer.core.geometry.locate import (
    SurfaceProjector,
    closest_points_fast,
    points_near,
)
from embryo_viewer.core.geometry.mesh import Mesh, vertices_around
from embryo_viewer.core.repair.coverage import Coverage
from embryo_viewer.core.repair.path import DEGENERATE_QUALITY, path_states

__all__ = ["MEND_COVER", "MEND_QUALITY", "Editor", "Verdict"]


#: the least triangle quality a mending step may leave (unless it was lower before)
MEND_QUALITY = 0.01


#: how far from H a target vertex may end after a mending step, of the target's
#: diagonal; :func:`reach_on_surface` reaches for the target vertices further out
MEND_COVER = 0.005


#: a cluster every other proposal failed is searched for: each free corner in turn
#: goes to the best of the points on the target this many fractions of its edges
#: away ...
SEARCH_RADII = (0.1, 0.25, 0.5)


#: ... in this many directions around it ...
SEARCH_DIRECTIONS = 12


@dataclass(frozen=True)
class Verdict:
    """What :meth:`Editor.judge` says of a trial it lets through, for :meth:`Editor.keep`.

    Attributes:
        bad: (m,) bool the trial's triangles to mend.
        near_targets: (j,) int64 the target vertices it measured, near its moved corners.
        cover: (j,) their distances to the trial's triangles.
        around: (a,) int64 the triangles around its moved corners.
        states: (a, K) bool their path states (:func:`~embryo_viewer.core.repair.path.path_states`).
        qpath: (a,) their least qualities on the path.
        touched: (b,) int64 those triangles with their neighbours.
        folds: (b,) bool which of them are folded against a neighbour.
    """

    bad: np.ndarray
    near_targets: np.ndarray
    cover: np.ndarray
    around: np.ndarray
    states: np.ndarray
    qpath: np.ndarray
    touched: np.ndarray
    folds: np.ndarray


class Editor:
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
        self.state, _ = path_states(frames, self.H, F, quality=False)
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
        self.coverage = Coverage(target, F)
        self.onto = SurfaceProjector(target.V, target.F)  # closest points, trees built once
        self.target_normals = unit_normals(target.V, target.F)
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
        """(j,) how far the target vertices ``idx`` are from the triangles of H
        (:meth:`Coverage.of`)."""
        return self.coverage.of(self.H, idx)

    def cover_at(self, t: int) -> float:
        """How far the target vertex ``t`` is from the triangles of H (:meth:`cover_of`)."""
        return float(self.cover_of(np.array([t]))[0])

    def qpath(self, faces: np.ndarray) -> np.ndarray:
        """(j,) the least quality of the triangles ``faces`` on the path under H."""
        todo = faces[np.isnan(self._qpath[faces])]
        if len(todo):
            self._qpath[todo] = path_states(self.frames, self.H, self.F[todo])[1]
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
        state, qpath = path_states(frames, P, fan_F)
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

    def judge(self, trial: np.ndarray, fewer: bool) -> Verdict | None:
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
        trial_state, trial_qpath = path_states(self.frames, trial, F[around])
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
        near_t = points_near(self.coverage.tree, pts, reach + 3.0 * self.lenient)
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
        return Verdict(
            trial_bad, near_t, new_cover, around, trial_state, trial_qpath, touched, trial_folds
        )

    def keep(self, trial: np.ndarray, judged: Verdict) -> None:
        """Make ``trial`` H (``judged``: what :meth:`judge` said of it)."""
        self.H = trial
        v = judged
        self.bad = v.bad
        self.state[v.around], self._qpath[v.around] = v.states, v.qpath
        # the folds change only where a corner moved or a neighbour's did
        self._folds[v.touched] = v.folds
        self._under[v.around] = np.nan
        self.coverage.kept(v.around, v.near_targets, v.cover)
