"""Geodesic distances along a surface between feature points (Fig. 2).

True surface geodesics with potpourri3d's edge-flip solver (Sharp & Crane,
"You can find geodesic paths in triangle meshes by just flipping edges", 2020):
the path starts as Dijkstra's along edges and is straightened by edge flips
into an exact geodesic polyline.
"""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.geometry.mesh import Mesh

__all__ = ["GeodesicSolver"]


class GeodesicSolver:
    """Geodesic paths on one mesh; build once, query many pairs."""

    def __init__(self, mesh: Mesh) -> None:
        import potpourri3d as pp3d

        self.mesh = mesh
        self._solver = pp3d.EdgeFlipGeodesicSolver(np.asarray(mesh.V), np.asarray(mesh.F))

    def nearest_vertex(self, point: np.ndarray) -> int:
        """Index of the vertex nearest to ``point`` (3,)."""
        return int(np.argmin(np.sum((self.mesh.V - point) ** 2, axis=1)))

    def path(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Geodesic polyline (k, 3) between the vertices nearest to points ``a`` and ``b``."""
        i, j = self.nearest_vertex(a), self.nearest_vertex(b)
        if i == j:
            return self.mesh.V[[i]]
        return np.asarray(self._solver.find_geodesic_path(i, j))

    def distance(self, a: np.ndarray, b: np.ndarray) -> float:
        """Length of the geodesic between the vertices nearest to ``a`` and ``b``."""
        p = self.path(a, b)
        return float(np.sum(np.linalg.norm(np.diff(p, axis=0), axis=1)))


#: Fig. 2 measures: name -> the landmark paths whose geodesic lengths add up
FIG2_MEASURES = {
    "hand": (("wrist", "fingertip"),),
    "arm": (("shoulder", "wrist"),),
    "forearm": (("elbow", "wrist"),),
    "upper arm": (("shoulder", "elbow"),),
    "tail": (("tail_root", "tail_tip"),),
}


def feature_distances(mesh: Mesh, landmarks: dict[str, np.ndarray]) -> dict[str, float]:
    """The Fig. 2 geodesic distances of one model, averaged over the left and right side.

    ``landmarks`` uses the bundled names (``l_wrist``, ``r_fingertip``,
    ``tail_root``, ...). From the stage where the elbow exists, the arm is the
    sum of upper arm and forearm. Measures whose landmarks are missing are
    left out.
    """
    solver = GeodesicSolver(mesh)
    out: dict[str, float] = {}

    def pair(a: str, b: str) -> float | None:
        vals = []
        for side in ("l_", "r_") if not a.startswith("tail") else ("",):
            if side + a in landmarks and side + b in landmarks:
                vals.append(solver.distance(landmarks[side + a], landmarks[side + b]))
        return float(np.mean(vals)) if vals else None

    for name, paths in FIG2_MEASURES.items():
        parts = [pair(a, b) for a, b in paths]
        if all(p is not None for p in parts):
            out[name] = float(sum(parts))  # type: ignore[arg-type]
    if "forearm" in out and "upper arm" in out:
        out["arm"] = out["forearm"] + out["upper arm"]
    return out
