"""Which triangles of a trial H are folded against a neighbour: a pleat that no turn on
the path shows but the shading does (not where the target itself turns that way, at a
fingertip smaller than an edge). Remembered per triangle until an edit moves it."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from embryo_viewer.core.evaluate.quality import folded_triangles
from embryo_viewer.core.geometry.locate import SurfaceProjector

__all__ = ["Folds"]


class Folds:
    """The folds of the triangles ``F`` (m, 3) int64 of H on the target, whose closest
    points ``onto`` and unit normals ``target_normals`` (m_t, 3) are given;
    ``face_ring`` is the (m, m) adjacency of triangles sharing an edge."""

    def __init__(
        self,
        F: np.ndarray,
        face_ring: sp.csr_matrix,
        onto: SurfaceProjector,
        target_normals: np.ndarray,
    ) -> None:
        self.F = F
        self.face_ring = face_ring
        self.onto = onto
        self.target_normals = target_normals
        self._folds = np.full(len(F), -1, dtype=np.int8)  # folded under H: 1, 0, -1 unknown
        self._under = np.full((len(F), 3), np.nan)  # the target's normal under each, under H

    def of(self, H: np.ndarray, faces: np.ndarray) -> np.ndarray:
        """(j,) bool: the triangles ``faces`` folded against a neighbour under H (n, 3)
        (:meth:`folded`, remembered until :meth:`kept` says an edit moved them)."""
        todo = faces[self._folds[faces] < 0]
        if len(todo):
            self._folds[todo] = self.folded(H, H, todo)
        return self._folds[faces] > 0

    def folded(self, P: np.ndarray, H: np.ndarray, faces: np.ndarray) -> np.ndarray:
        """(j,) bool: the triangles ``faces`` folded against a triangle sharing an edge
        at the positions P (n, 3) (:func:`~embryo_viewer.core.evaluate.quality.folded_triangles`);
        the target's normal under a triangle whose corners are where H (n, 3) has them
        is remembered."""
        rows = self.face_ring[faces].tocoo()

        def along(asked: np.ndarray) -> np.ndarray:
            corners = P[self.F[asked]]
            same = np.all(corners == H[self.F[asked]], axis=(1, 2))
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

    def kept(self, around: np.ndarray, touched: np.ndarray, folds: np.ndarray) -> None:
        """An edit was kept: the triangles ``around`` (a,) its moved corners are new, and
        ``folds`` (b,) bool says which of ``touched`` (b,) (those with their neighbours)
        are folded now."""
        self._folds[touched] = folds
        self._under[around] = np.nan
