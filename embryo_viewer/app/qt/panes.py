"""One VTK pane per mesh: source, intermediate W(t), target.

The intermediate pane's actor is created once; moving the slider writes the
new positions into its points in place and recomputes the vertex normals
(vectorised, by the core), then renders. The mesh is Gouraud-shaded with those
normals: no VTK normals filter runs in the pipeline (pyvista's ``smooth_shading``
would recompute them on every move). No geometry is computed here.

Tools (landmarks, partition brush, observed edges) get the pane's left-button
events through :meth:`MeshPane.set_mouse_handler` (:mod:`~embryo_viewer.app.qt.tool_style`).
"""

from __future__ import annotations

import numpy as np
import pyvista as pv
import vtk
from PySide6.QtCore import Qt, QTimer
from PySide6.QtWidgets import QLabel, QVBoxLayout, QWidget
from pyvistaqt import QtInteractor

from embryo_viewer.app.qt.overlays import draw_edges, draw_landmarks, edge_ends
from embryo_viewer.app.qt.scale_bar import ScaleBar
from embryo_viewer.app.qt.tool_style import MouseHandler, ToolStyle
from embryo_viewer.core.geometry.mesh import VertexNormals

__all__ = ["MeshPane", "MouseHandler"]

SKIN = (0.93, 0.80, 0.72)
#: the vtkCornerAnnotation slot of a caption centred at the top
UPPER_EDGE = 7
#: smooth shading from the mesh's own "Normals" (kept up to date by update_points)
SHADING = {"smooth_shading": False, "interpolation": "gouraud"}


def _shaded_surface(V: np.ndarray, F: np.ndarray) -> tuple[pv.PolyData, VertexNormals]:
    """The surface (V (n, 3), F (m, 3) int64) to show, with its "Normals" for the
    shading, and the normals' evaluator to keep them up to date as it moves."""
    mesh = pv.PolyData(
        np.array(V, dtype=np.float64), np.column_stack([np.full(len(F), 3), F]).ravel()
    )
    normals = VertexNormals(F, mesh.n_points)
    mesh.point_data["Normals"] = normals(np.asarray(mesh.points))
    mesh.point_data.active_normals_name = "Normals"
    return mesh, normals


def _move(mesh: pv.PolyData, normals: VertexNormals, P: np.ndarray) -> None:
    """``mesh``'s points to ``P`` (n, 3) and its normals with them, in place (no new VTK
    object: the slider's path)."""
    mesh.points[:] = P
    mesh.point_data["Normals"][:] = normals(np.asarray(P, dtype=np.float64))
    mesh.Modified()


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
        self._normals: VertexNormals | None = None
        self._proxy: pv.PolyData | None = None
        self._proxy_normals: VertexNormals | None = None
        self.proxy_shown = False
        self.scale = 1.0
        self.scale_bar: ScaleBar | None = None
        self._render_timer = QTimer(self)
        self._render_timer.setSingleShot(True)
        self._render_timer.setInterval(0)
        self._render_timer.timeout.connect(self.render_now)
        self._edge_pairs = np.zeros((0, 2), dtype=np.int64)
        self._edge_lines: pv.PolyData | None = None
        self._edges_follow = True
        self._face_rgb: np.ndarray | None = None
        self._tool_style: ToolStyle | None = None
        self._default_style = None
        self._picker = vtk.vtkCellPicker()
        self._picker.SetTolerance(0.0005)

    def set_mesh(self, V: np.ndarray, F: np.ndarray, reset_camera: bool = True) -> None:
        """Show a new mesh (replaces the previous one)."""
        for name in ("mesh", "observed_edges", "proxy"):
            self.plotter.remove_actor(name, render=False)
        self._proxy, self._proxy_normals, self.proxy_shown = None, None, False
        self._F = np.asarray(F, dtype=np.int64)
        self.mesh, self._normals = _shaded_surface(V, self._F)
        self._face_rgb = None
        self._add_plain()
        self._edge_pairs = np.zeros((0, 2), dtype=np.int64)
        self._edge_lines = None
        if reset_camera:
            self.plotter.view_vector((1.0, 0.15, 0.1), viewup=(0.0, 1.0, 0.0))
            self.plotter.reset_camera()
        self.request_render()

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
            self._add_plain()
        else:
            self.mesh.point_data["colour"] = np.asarray(values, dtype=np.float64)
            self.plotter.add_mesh(
                self.mesh,
                scalars="colour",
                cmap=cmap,
                clim=clim,
                **SHADING,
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
        self.request_render()

    def _add_plain(self) -> None:
        """The mesh in skin colour, or in its face colours when they are set."""
        assert self.mesh is not None
        if self._face_rgb is None:
            self.plotter.add_mesh(self.mesh, color=SKIN, specular=0.15, name="mesh", **SHADING)
        else:
            self.mesh.cell_data["face_rgb"] = self._face_rgb
            self.plotter.add_mesh(
                self.mesh,
                scalars="face_rgb",
                rgb=True,
                **SHADING,
                specular=0.1,
                name="mesh",
                show_scalar_bar=False,
            )

    def set_face_colours(self, rgb: np.ndarray | None) -> None:
        """Colour each face (m, 3) uint8 (partitions), or back to plain skin (None)."""
        if self.mesh is None:
            return
        if rgb is not None and self._face_rgb is not None and "face_rgb" in self.mesh.cell_data:
            self._face_rgb[:] = rgb  # a brush stroke: update in place
            self.mesh.cell_data["face_rgb"][:] = rgb
            self.mesh.Modified()
            self.request_render()
            return
        self._face_rgb = None if rgb is None else np.array(rgb, dtype=np.uint8)
        self.plotter.remove_actor("mesh", render=False)
        if self._face_rgb is None and "face_rgb" in self.mesh.cell_data:
            del self.mesh.cell_data["face_rgb"]
        self._add_plain()
        self.request_render()

    def face_colours(self) -> np.ndarray | None:
        """The face colours shown (m, 3) uint8, or None."""
        return None if self._face_rgb is None else np.array(self._face_rgb)

    def update_scalars(self, values: np.ndarray) -> None:
        if self.mesh is not None and "colour" in self.mesh.point_data:
            self.mesh.point_data["colour"][:] = values

    def update_points(self, P: np.ndarray) -> None:
        """Move the shown mesh to positions ``P`` (n, 3) in place."""
        if self.mesh is None or self._normals is None:
            return
        _move(self.mesh, self._normals, P)
        if self._edge_lines is not None and self._edges_follow:
            self._edge_lines.points[:] = edge_ends(self._edge_pairs, np.asarray(P))
            self._edge_lines.Modified()
        self.render_now()

    def set_proxy(self, V: np.ndarray, F: np.ndarray) -> None:
        """A coarse stand-in (V (k, 3), F (f, 3)) of the mesh, shown instead of it by
        :meth:`show_proxy` while the slider is dragged (its actor made once, hidden)."""
        self.plotter.remove_actor("proxy", render=False)
        self._proxy, self._proxy_normals = _shaded_surface(V, np.asarray(F, dtype=np.int64))
        actor = self.plotter.add_mesh(
            self._proxy, color=SKIN, specular=0.15, name="proxy", **SHADING
        )
        actor.SetVisibility(False)
        self.proxy_shown = False

    def show_proxy(self, on: bool) -> None:
        """Show the stand-in (and hide the mesh and its observed edges), or the mesh."""
        if self._proxy is None or on == self.proxy_shown:
            return
        self.proxy_shown = on
        for name, visible in (("proxy", on), ("mesh", not on), ("observed_edges", not on)):
            actor = self.plotter.actors.get(name)
            if actor is not None:
                actor.SetVisibility(visible)
        self.request_render()

    def update_proxy_points(self, P: np.ndarray) -> None:
        """Move the stand-in to ``P`` (k, 3) in place and render."""
        if self._proxy is None or self._proxy_normals is None:
            return
        _move(self._proxy, self._proxy_normals, P)
        self.render_now()

    def set_scale(self, scale: float) -> None:
        """Draw everything ``scale`` times its size about the origin (true size: model
        units to mm); the data, the picks and :meth:`points` stay in model units."""
        self.scale = float(scale)
        self._apply_scale()

    def request_render(self) -> None:
        """Render once the current event is handled: the changes of one step (a new
        pair's mesh, landmarks, partitions, edges, camera) are drawn together."""
        if not self._render_timer.isActive():
            self._render_timer.start()

    def render_now(self) -> None:
        """Draw now (and drop a render that was waiting)."""
        self._render_timer.stop()
        self._apply_scale()  # actors added since are drawn at the same scale
        self.plotter.render()

    def flush(self) -> None:
        """Draw what is waiting to be drawn, if anything."""
        if self._render_timer.isActive():
            self.render_now()

    def _apply_scale(self) -> None:
        for actor in self.plotter.actors.values():
            if hasattr(actor, "SetScale"):
                actor.SetScale(self.scale, self.scale, self.scale)

    def show_scale_bar(self, unit: str | None) -> None:
        """A scale bar in ``unit`` (world units shown, e.g. mm under true size), or none."""
        if self.scale_bar is not None:
            self.scale_bar.remove()
            self.scale_bar = None
        if unit is not None:
            self.scale_bar = ScaleBar(self.plotter.renderer, unit)
        self.request_render()

    def set_caption(self, text: str | None) -> None:
        """A line of text at the top of the pane (None: none)."""
        actor = self.plotter.actors.get("caption")
        if text is None:
            if actor is not None:
                self.plotter.remove_actor("caption", render=False)
                self.request_render()
            return
        if actor is None:
            actor = self.plotter.add_text(
                text, position="upper_edge", font_size=10, color="black", name="caption"
            )
            actor.SetMaximumFontSize(13)
        else:
            actor.SetText(UPPER_EDGE, text)
        self.request_render()

    def caption(self) -> str:
        """The caption shown ('' when none)."""
        actor = self.plotter.actors.get("caption")
        return "" if actor is None else str(actor.GetText(UPPER_EDGE))

    def points(self) -> np.ndarray | None:
        return None if self.mesh is None else np.array(self.mesh.points)

    def show_edges(self, pairs: np.ndarray, P: np.ndarray | None = None) -> None:
        """Highlight vertex pairs (q, 2) as thick coloured lines (observed edges a, b, ...).

        ``P`` (n, 3) gives the end positions (default: the shown mesh's points, and the
        lines then follow :meth:`update_points`)."""
        self.plotter.remove_actor("observed_edges", render=False)
        self._edge_lines = None
        self._edge_pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
        if self.mesh is None or len(self._edge_pairs) == 0:
            self.request_render()
            return
        self._edges_follow = P is None
        P = np.asarray(self.mesh.points if P is None else P)
        self._edge_lines = draw_edges(self.plotter, self._edge_pairs, P)
        self.request_render()

    def edges_shown(self) -> np.ndarray:
        """The vertex pairs (q, 2) highlighted now."""
        return np.array(self._edge_pairs)

    def show_landmarks(
        self,
        points: np.ndarray,
        labels: list[str],
        ids: list[int] | None = None,
        selected: list[int] | None = None,
    ) -> None:
        """Landmarks (p, 3) as labelled spheres. ``ids`` (p) numbers them (the colour of
        landmark k is the same on both sides); the ``selected`` ids are drawn larger."""
        self._landmark_ids = draw_landmarks(self.plotter, points, labels, ids, selected)
        self.request_render()

    def landmarks_shown(self) -> list[int]:
        """The ids of the landmarks shown."""
        return list(getattr(self, "_landmark_ids", []))

    def pick(self, x: int, y: int) -> tuple[np.ndarray, int] | None:
        """The surface point (3,) and face under display position (x, y), or None."""
        actor = self.plotter.actors.get("mesh")
        if actor is None:
            return None
        self.flush()
        self._picker.InitializePickList()
        self._picker.AddPickList(actor)
        self._picker.PickFromListOn()
        if not self._picker.Pick(x, y, 0, self.plotter.renderer):
            return None
        face = int(self._picker.GetCellId())
        if face < 0:
            return None
        return np.array(self._picker.GetPickPosition(), dtype=np.float64) / self.scale, face

    def set_mouse_handler(self, handler: MouseHandler | None) -> None:
        """Send left-button strokes on the surface to ``handler`` (None: camera only)."""
        iren = self.plotter.iren
        if self._default_style is None:
            self._default_style = iren.style
        if handler is None:
            iren.style = self._default_style
            return
        if self._tool_style is None:
            self._tool_style = ToolStyle(self, handler)
        self._tool_style.handler = handler
        # through pyvista's setter: pyvista restores its own style after each click
        iren.style = self._tool_style

    def close(self) -> bool:  # QtInteractor must be closed explicitly (VTK teardown)
        self._render_timer.stop()
        self.plotter.close()
        return super().close()
