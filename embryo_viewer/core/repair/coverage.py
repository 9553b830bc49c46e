"""How far each target vertex is from the triangles of a trial H, kept up to date as H
is edited: what the judge of an edit (:mod:`~embryo_viewer.core.repair.editor`) asks
before it lets an edit uncover a target vertex."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from embryo_viewer.core.geometry.closest import _closest_on_triangles_batch
from embryo_viewer.core.geometry.locate import (
    BRUTE_FORCE_PAIRS,
    SurfaceProjector,
    closest_points_fast,
)
from embryo_viewer.core.geometry.mesh import Mesh

__all__ = ["Coverage"]


class Coverage:
    """The distances (k_t,) of the target's vertices to the triangles ``F`` (m, 3) of H.

    Each is measured once, when first asked, then kept up to date as H is edited (for
    the target vertices near the moved corners; the others keep theirs).

    Attributes:
        tree: the k-d tree of the target's vertices.
    """

    def __init__(self, target: Mesh, F: np.ndarray) -> None:
        self.target, self.F = target, F
        self.tree = cKDTree(target.V)
        self._cover = np.full(target.n_vertices, np.nan)  # nan: not measured yet
        # the closest points on H, searched once: on the triangles as they were then,
        # those moved since (kept edits) looked at apart
        self._search: SurfaceProjector | None = None
        self._moved = np.zeros(len(F), dtype=bool)

    def of(self, H: np.ndarray, idx: np.ndarray) -> np.ndarray:
        """(j,) how far the target vertices ``idx`` are from the triangles of ``H`` (n, 3)."""
        todo = idx[np.isnan(self._cover[idx])]
        if len(todo):
            self._cover[todo] = self._distances(H, self.target.V[todo])
        return self._cover[idx]

    def _distances(self, H: np.ndarray, points: np.ndarray) -> np.ndarray:
        """(j,) how far ``points`` (j, 3) are from the triangles of H, exactly: the
        search trees are built once, on H as it was then; a point whose nearest
        triangle there has moved since is measured afresh, and the others against
        the moved triangles too."""
        F = self.F
        if len(F) * len(points) <= BRUTE_FORCE_PAIRS:
            return closest_points_fast(H, F, points)[1]
        _, d, face = self._searched(H).closest(points)
        stale = self._moved[face]
        if stale.any():
            d[stale] = closest_points_fast(H, F, points[stale])[1]
        moved = np.flatnonzero(self._moved)
        if len(moved) and not stale.all():
            fresh = ~stale
            d[fresh] = np.minimum(d[fresh], closest_points_fast(H, F[moved], points[fresh])[1])
        return d

    def _searched(self, H: np.ndarray) -> SurfaceProjector:
        """The search trees, built on ``H`` (n, 3) when first needed."""
        if self._search is None:
            self._search = SurfaceProjector(H, self.F)
            self._moved[:] = False
        return self._search

    def within(
        self,
        H: np.ndarray,
        trial: np.ndarray,
        points: np.ndarray,
        limit: np.ndarray,
        skip: np.ndarray,
    ) -> np.ndarray:
        """(j,) how far ``points`` (j, 3) are from the triangles of ``trial`` (n, 3), H
        with some corners moved, leaving out the triangles ``skip`` (s,) int64 (all that
        moved among them, measured by the caller): exact where at most ``limit`` (j,),
        inf where further.

        Only the triangles that can come within ``limit`` are looked at: on the search
        trees (built on ``H`` if not yet), by their centroids and radii as they were,
        and those moved since, apart. The judge of an edit asks this of the few target
        vertices an edit takes further from its own triangles, where a search of all
        the triangles of the trial would need its trees built afresh.
        """
        F = self.F
        use = np.ones(len(F), dtype=bool)
        use[skip] = False
        far = np.full(len(points), np.inf)
        if len(points) == 0 or not use.any():
            return far
        if len(F) * len(points) <= BRUTE_FORCE_PAIRS:
            d = closest_points_fast(trial, F[use], points)[1]
            return np.where(d <= limit, d, far)
        search = self._searched(H)
        as_built = use & ~self._moved  # the triangles as the trees hold them
        qi, fi = search.faces_within(points, limit)
        keep = as_built[fi]  # the others as they are now, below
        qi, fi = qi[keep], fi[keep]
        best = far.copy()
        if len(qi):
            t = search.tri[fi]
            q = _closest_on_triangles_batch(points[qi], t[:, 0], t[:, 1], t[:, 2])
            np.minimum.at(best, qi, np.linalg.norm(q - points[qi], axis=1))
        moved = np.flatnonzero(use & self._moved)
        if len(moved):
            best = np.minimum(best, closest_points_fast(trial, F[moved], points)[1])
        return np.where(best <= limit, best, far)

    def kept(self, around: np.ndarray, near_targets: np.ndarray, cover: np.ndarray) -> None:
        """An edit was kept: the triangles ``around`` (a,) moved, and the target vertices
        ``near_targets`` (j,) are ``cover`` (j,) from the new H. (A target vertex whose
        nearest triangle moved away may be nearer another: its distance is then an
        upper bound, the one the edit was judged by.)"""
        self._moved[around] = True
        self._cover[near_targets] = cover
