"""The moves the mending tries: a vertex to a better place on the target around it, and
vertices smoothed on the target. Each move is a trial; the editor judges it
(:class:`~embryo_viewer.core.repair.editor.Editor`)."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from embryo_viewer.core.evaluate.quality import folded_triangles
from embryo_viewer.core.geometry.locate import SurfaceProjector
from embryo_viewer.core.geometry.mesh import vertices_around
from embryo_viewer.core.repair.path import path_states

__all__ = ["SEARCH_DIRECTIONS", "SEARCH_RADII", "Moves"]


#: a cluster every other proposal failed is searched for: each free corner in turn
#: goes to the best of the points on the target this many fractions of its edges
#: away ...
SEARCH_RADII = (0.1, 0.25, 0.5)


#: ... in this many directions around it ...
SEARCH_DIRECTIONS = 12


class Moves:
    """Moves of the vertices of a trial H (n, 3) of the triangles ``F`` (m, 3) int64 on
    the target (closest points ``onto``, unit normals ``target_normals`` (m_t, 3)).

    ``ring`` (n, n) and ``face_ring`` (m, m) are the vertex and the edge-sharing triangle
    adjacencies, ``frames`` (K + 1, n, 3) W'(t) of the source vertices at t = k / K.
    """

    def __init__(
        self,
        F: np.ndarray,
        ring: sp.csr_matrix,
        face_ring: sp.csr_matrix,
        onto: SurfaceProjector,
        target_normals: np.ndarray,
        frames: np.ndarray,
    ) -> None:
        self.F = F
        self.n = ring.shape[0]
        self.ring = ring
        self.face_ring = face_ring
        self.onto = onto
        self.target_normals = target_normals
        self.frames = frames
        self.deg = np.asarray(ring.sum(axis=1)).ravel()
        m = len(F)
        # the triangles around each vertex: row v of a (n, m) CSR incidence
        self.fans = sp.csr_matrix(
            (np.ones(3 * m), (F.ravel(), np.repeat(np.arange(m), 3))), shape=(self.n, m)
        )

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
