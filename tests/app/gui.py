"""Helpers of the GUI tests: a window on a project, screen positions in a pane."""

from __future__ import annotations

import numpy as np


def open_window(qtbot, path):  # type: ignore[no-untyped-def]
    from embryo_viewer.app.qt.main_window import MainWindow

    w = MainWindow(path)
    qtbot.addWidget(w)
    w.show()
    qtbot.waitUntil(
        lambda: w.state.project is not None
        and (bool(w.state.morphs) or w.worker is None or w.worker.isFinished()),
        timeout=60_000,
    )
    return w


def screen_position(pane, point: np.ndarray) -> tuple[int, int]:  # type: ignore[no-untyped-def]
    ren = pane.plotter.renderer
    ren.SetWorldPoint(*point, 1.0)
    ren.WorldToDisplay()
    x, y, _ = ren.GetDisplayPoint()
    return round(x), round(y)


def facing_vertex(pane, mesh) -> np.ndarray:  # type: ignore[no-untyped-def]
    """A vertex in the middle of the mesh that faces the camera."""
    from embryo_viewer.core.geometry.mesh import vertex_normals

    cam = np.array(pane.plotter.camera.position)
    n = vertex_normals(mesh.V, mesh.F)
    to_cam = cam - mesh.V
    to_cam /= np.linalg.norm(to_cam, axis=1)[:, None]
    facing = np.einsum("ij,ij->i", n, to_cam)
    middle = np.linalg.norm(mesh.V - mesh.V.mean(axis=0), axis=1)
    score = facing - 0.5 * middle / middle.max()
    return mesh.V[int(np.argmax(score))]
