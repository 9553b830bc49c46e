"""The judge of every repair: H under trial edits, and whether an edit mends
something and breaks nothing (no triangle newly turned over on the path or at its
end, no sliver, no triangle newly folded against its neighbour, no target vertex
newly uncovered). The trials come from :mod:`~embryo_viewer.core.repair.moves`; the
folds are watched by :mod:`~embryo_viewer.core.repair.folds`, the target's coverage by
:mod:`~embryo_viewer.core.repair.coverage`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from embryo_viewer.core.evaluate.quality import triangle_quality, unit_normals
from embryo_viewer.core.geometry.locate import (
    SurfaceProjector,
    closest_points_fast,
    may_come_within,
    points_near,
)
from embryo_viewer.core.geometry.mesh import Mesh, vertices_around
from embryo_viewer.core.repair.coverage import Coverage
from embryo_viewer.core.repair.folds import Folds
from embryo_viewer.core.repair.moves import Moves
from embryo_viewer.core.repair.path import path_states, to_mend

__all__ = ["MEND_COVER", "MEND_QUALITY", "Editor", "Verdict"]


#: the least triangle quality a mending step may leave (unless it was lower before)
MEND_QUALITY = 0.01


#: how far from H a target vertex may end after a mending step, of the target's
#: diagonal; :func:`reach_on_surface` reaches for the target vertices further out
MEND_COVER = 0.005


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
        face_ring = source.face_neighbours  # triangles sharing an edge
        self.face_ring = face_ring
        # each triangle's turns on the path under H, and its least quality there; both
        # kept up to date
        self.state, self._qpath = path_states(frames, self.H, F)
        self._q0 = triangle_quality(frames[0], F)  # the source's own
        # the triangles to mend: turned over at some step of the path, or degenerate
        # at its end or on the way
        if bad is None:
            bad = to_mend(self.state, self._qpath, triangle_quality(self.H, F), self._q0)
        self.bad = bad.copy()
        self.target = target
        self.lenient = MEND_COVER * target.bbox_diagonal if lenient is None else lenient
        self.coverage = Coverage(target, F)
        self.onto = SurfaceProjector(target.V, target.F)  # closest points, trees built once
        normals = unit_normals(target.V, target.F)
        self.folds = Folds(F, face_ring, self.onto, normals)
        self.moves = Moves(F, self.ring, face_ring, self.onto, normals, frames)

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
        return self._qpath[faces]

    def folds_of(self, faces: np.ndarray) -> np.ndarray:
        """(j,) bool: the triangles ``faces`` folded against a neighbour under H
        (:meth:`Folds.of`)."""
        return self.folds.of(self.H, faces)

    def place(self, trial: np.ndarray, v: int) -> bool:
        """Move the vertex ``v`` of ``trial`` to a better place (:meth:`Moves.place`)."""
        return self.moves.place(trial, v)

    def around(self, faces: np.ndarray, grow: int) -> np.ndarray:
        """(n,) bool: the corners of ``faces`` and ``grow`` rings more (:meth:`Moves.around`)."""
        return self.moves.around(faces, grow)

    def relax(self, trial: np.ndarray, idx: np.ndarray, times: int) -> None:
        """Smooth the vertices ``idx`` of ``trial`` on the target (:meth:`Moves.relax`)."""
        self.moves.relax(trial, idx, times)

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
        trial_bad[around] = to_mend(trial_state, trial_qpath, q_new, self._q0[around])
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
        trial_folds = self.folds.folded(trial, H, touched)
        if trial_folds.sum() > self.folds_of(touched).sum():
            return None
        # nor a lost corner of the target
        cover = self._cover_after(trial, moved, around)
        if cover is None:
            return None
        near_t, new_cover = cover
        return Verdict(
            trial_bad, near_t, new_cover, around, trial_state, trial_qpath, touched, trial_folds
        )

    def _cover_after(
        self, trial: np.ndarray, moved: np.ndarray, around: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray] | None:
        """The target vertices near the moved corners of ``trial`` and their distances
        to it, or None when one of them ends further from the triangles around them
        than it was from H (beyond ``lenient``; all others keep their cover)."""
        F, H = self.F, self.H
        pts = np.vstack([H[moved], trial[moved]])
        edges = H[F[around]] - H[F[around]][:, [1, 2, 0]]
        reach = float(np.linalg.norm(edges, axis=2).max())
        # (a target vertex left uncovered is far from H: look a few MEND_COVER out)
        near_t = points_near(self.coverage.tree, pts, reach + 3.0 * self.lenient)
        new_cover = np.zeros(0)
        if len(near_t):
            # measured on the triangles within two rings of the moved corners
            near_idx = np.flatnonzero(vertices_around(self.ring, moved, 2)[F].any(axis=1))
            faces_near = F[near_idx]
            tv = self.target.V[near_t]
            was = self.cover_of(near_t)
            new_cover = was.copy()
            # only those that the triangles near the moved corners may reach as near as
            # their cover (before or after) can change: the others keep it
            as_near = was * (1.0 + 1e-9)
            sub = np.flatnonzero(
                may_come_within(H, faces_near, tv, as_near)
                | may_come_within(trial, faces_near, tv, as_near)
            )
            if len(sub):
                tv, was = tv[sub], was[sub]
                before = closest_points_fast(H, faces_near, tv)[1]
                after = closest_points_fast(trial, faces_near, tv)[1]
                # one covered by triangles further away (between digits, say) keeps that
                local = before <= as_near[sub]
                worse = local & (after > np.maximum(1.01 * before, self.lenient))
                # the distances to the trial: the unchanged triangles are as far as before
                new_cover[sub] = np.where(local, after, np.minimum(was, after))
                if worse.any():
                    # the rest of the trial's triangles may still cover them, as near as H did
                    limit = np.maximum(1.01 * was[worse], self.lenient)
                    rest = self.coverage.within(H, trial, tv[worse], limit, near_idx)
                    now = np.minimum(after[worse], rest)
                    if np.any(now > limit):
                        return None
                    new_cover[sub[worse]] = now
        return near_t, new_cover

    def keep(self, trial: np.ndarray, judged: Verdict) -> None:
        """Make ``trial`` H (``judged``: what :meth:`judge` said of it)."""
        self.H = trial
        v = judged
        self.bad = v.bad
        self.state[v.around], self._qpath[v.around] = v.states, v.qpath
        # the folds change only where a corner moved or a neighbour's did
        self.folds.kept(v.around, v.touched, v.folds)
        self.coverage.kept(v.around, v.near_targets, v.cover)
