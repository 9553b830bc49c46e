"""One VTK pane per mesh: source, intermediate W(t), target.

The intermediate pane's actor is created once; moving the slider writes the
new positions into its points in place and recomputes the vertex normals
(vectorised), then renders. No geometry is computed here beyond normals.
"""

from __future__ import annotations

import numpy as np
import pyvista as pv
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLabel, QVBoxLayout, QWidget
from pyvistaqt import QtInteractor

from embryo_viewer.core.mesh import vertex_normals
from embryo_viewer.figures import EDGE_COLOURS

__all__ = ["MeshPane"]

SKIN = (0.93, 0.80, 0.72)


class MeshPane(QWidget):
    """A titled VTK view of one mesh."""

    def __init__(self, title: str, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.setSpacing(2)
        self.title = QLabel(title)
        self.title.setAlignment(Qt.AlignmentFlag.AlignCenter)
        self.title.setStyleSheet("font-weight: bold; padding: 2px;")
        layout.addWidget(self.title)
        self.plotter = QtInteractor(self, multi_samples=1, auto_update=False)
        self.plotter.set_background("white")
        layout.addWidget(self.plotter.interactor, 1)
        self.mesh: pv.PolyData | None = None
        self._F: np.ndarray | None = None
        self._edge_actors: list = []

    def set_mesh(self, V: np.ndarray, F: np.ndarray, reset_camera: bool = True) -> None:
        """Show a new mesh (replaces the previous one)."""
        for name in ["mesh", *self._edge_actors]:
            self.plotter.remove_actor(name, render=False)
        self._F = np.asarray(F, dtype=np.int64)
        self.mesh = pv.PolyData(
            np.array(V, dtype=np.float64), np.column_stack([np.full(len(F), 3), F]).ravel()
        )
        self.mesh.point_data["Normals"] = vertex_normals(self.mesh.points, self._F)
        self.plotter.add_mesh(
            self.mesh, color=SKIN, smooth_shading=True, specular=0.15, name="mesh"
        )
        self._edge_actors = []
        if reset_camera:
            self.plotter.view_vector((1.0, 0.15, 0.1), viewup=(0.0, 1.0, 0.0))
            self.plotter.reset_camera()
        self.plotter.render()

    def set_colouring(
        self,
        values: np.ndarray | None,
        cmap: str = "RdBu_r",
        clim: tuple[float, float] | None = None,
        title: str = "",
    ) -> None:
        """Colour the mesh by per-vertex ``values`` (n,) with a colour bar, or plain (None)."""
        if self.mesh is None:
            return
        self.plotter.remove_actor("mesh", render=False)
        self.plotter.remove_scalar_bar() if self.plotter.scalar_bars else None
        if values is None:
            self.plotter.add_mesh(
                self.mesh, color=SKIN, smooth_shading=True, specular=0.15, name="mesh"
            )
        else:
            self.mesh.point_data["colour"] = np.asarray(values, dtype=np.float64)
            self.plotter.add_mesh(
                self.mesh,
                scalars="colour",
                cmap=cmap,
                clim=clim,
                smooth_shading=True,
                name="mesh",
                scalar_bar_args={
                    "title": title,
                    "vertical": False,
                    "position_x": 0.15,
                    "position_y": 0.03,
                    "width": 0.7,
                    "height": 0.05,
                    "fmt": "%.2g",
                    "n_labels": 3,
                    "title_font_size": 12,
                    "label_font_size": 11,
                    "color": "black",
                },
            )
        self.plotter.render()

    def update_scalars(self, values: np.ndarray) -> None:
        if self.mesh is not None and "colour" in self.mesh.point_data:
            self.mesh.point_data["colour"][:] = values

    def update_points(self, P: np.ndarray) -> None:
        """Move the shown mesh to positions ``P`` (n, 3) in place."""
        if self.mesh is None or self._F is None:
            return
        self.mesh.points[:] = P
        self.mesh.point_data["Normals"][:] = vertex_normals(self.mesh.points, self._F)
        self.mesh.Modified()
        self.plotter.render()

    def points(self) -> np.ndarray | None:
        return None if self.mesh is None else np.array(self.mesh.points)

    def show_edges(self, pairs: np.ndarray, P: np.ndarray | None = None) -> None:
        """Highlight vertex pairs (q, 2) as thick coloured lines (observed edges a, b, ...)."""
        for name in self._edge_actors:
            self.plotter.remove_actor(name)
        self._edge_actors = []
        if self.mesh is None:
            return
        pts = self.mesh.points if P is None else P
        for j, (i, k) in enumerate(pairs):
            name = f"edge{j}"
            seg = pts[[i, k]]
            mid = seg.mean(axis=0)
            line = pv.Line(mid + 4.0 * (seg[0] - mid), mid + 4.0 * (seg[1] - mid))
            self.plotter.add_mesh(
                line, color=EDGE_COLOURS[j % len(EDGE_COLOURS)], line_width=5, name=name
            )
            self._edge_actors.append(name)
        self.plotter.render()

    def show_landmarks(self, points: np.ndarray, labels: list[str]) -> None:
        """Landmarks as labelled spheres (one colour per pair, the same on both sides)."""
        for name in ("landmarks", "landmark_labels"):
            self.plotter.remove_actor(name, render=False)
        if len(points):
            pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
            colours = np.array([EDGE_COLOURS[i % len(EDGE_COLOURS)] for i in range(len(pts))])
            cloud = pv.PolyData(pts)
            cloud.point_data["pair"] = np.arange(len(pts)) % len(EDGE_COLOURS)
            self.plotter.add_points(
                cloud,
                scalars="pair",
                cmap=list(EDGE_COLOURS),
                clim=(0, len(EDGE_COLOURS) - 1),
                point_size=12,
                render_points_as_spheres=True,
                show_scalar_bar=False,
                name="landmarks",
            )
            self.plotter.add_point_labels(
                pts,
                labels,
                font_size=11,
                point_size=1,
                shape_opacity=0.5,
                name="landmark_labels",
                always_visible=True,
            )
            del colours
        self.plotter.render()

    def set_picking(self, on: bool, callback) -> None:  # type: ignore[no-untyped-def]
        """Left clicks on the surface call ``callback(point (3,))`` while ``on``."""
        self.plotter.disable_picking()
        if on:
            self.plotter.enable_surface_point_picking(
                callback=lambda p: callback(np.asarray(p, dtype=np.float64)),
                show_message=False,
                show_point=False,
                left_clicking=True,
            )

    def close(self) -> bool:  # QtInteractor must be closed explicitly (VTK teardown)
        self.plotter.close()
        return super().close()
