"""Off-screen rendering of meshes to PNG with pyvista (for docs and figures).

Imported lazily by the commands that need it: the core and the rest of the
command line never load VTK's rendering.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np

from embryo_viewer.core.geometry.axes import principal_axes
from embryo_viewer.core.geometry.mesh import Mesh

__all__ = ["SKIN_RGB", "face_on", "render_strip"]

SKIN_RGB = (0.93, 0.80, 0.72)


def _polydata(mesh: Mesh):  # type: ignore[no-untyped-def]
    import pyvista as pv

    return pv.PolyData(
        np.asarray(mesh.V), np.column_stack([np.full(mesh.n_faces, 3), mesh.F]).ravel()
    )


def face_on(points: np.ndarray, towards: Sequence[float]) -> tuple[float, float, float]:
    """The direction to see ``points`` (n, 3) face on from: their least principal axis
    (the normal of the plane they lie closest to), on the side of ``towards`` (3,)."""
    axis = principal_axes(points)[1][-1]
    axis = axis if axis @ np.asarray(towards, dtype=float) >= 0.0 else -axis
    return (float(axis[0]), float(axis[1]), float(axis[2]))


def render_strip(
    meshes: Sequence[Mesh],
    labels: Sequence[str],
    path: str | os.PathLike[str],
    tile: tuple[int, int] = (300, 340),
    view: tuple[float, float, float] | Sequence[tuple[float, float, float]] = (1.0, 0.15, 0.1),
    points: Sequence[dict[str, np.ndarray]] | None = None,
    footer: str = "",
    columns: int | None = None,
) -> None:
    """Render ``meshes`` side by side, each titled, to a PNG: all from the direction
    ``view`` (3,), or each from its own (one direction per mesh).

    Deterministic: fixed window size, camera direction, lighting and one
    sample per pixel.
    """
    import pyvista as pv

    n = len(meshes)
    views = [tuple(view)] * n if np.ndim(view) == 1 else [tuple(v) for v in view]
    cols = min(columns or n, n)
    rows = -(-n // cols)
    pl = pv.Plotter(
        off_screen=True,
        window_size=(tile[0] * cols, tile[1] * rows),
        shape=(rows, cols),
        border=False,
        lighting="light kit",
    )
    pl.ren_win.SetMultiSamples(0)  # deterministic pixels, fast on software OpenGL
    pl.set_background("white")
    for i, (mesh, label) in enumerate(zip(meshes, labels, strict=True)):
        pl.subplot(i // cols, i % cols)
        pl.add_mesh(_polydata(mesh), color=SKIN_RGB, smooth_shading=True, specular=0.15)
        if points is not None and points[i]:
            pts = np.array(list(points[i].values()))
            pl.add_points(pts, color="#0072B2", point_size=9, render_points_as_spheres=True)
        pl.add_text(label, position="upper_edge", font_size=11, color="black")
        pl.view_vector(views[i], viewup=(0.0, 1.0, 0.0))
        pl.reset_camera()
        pl.camera.zoom(0.85)
    if footer:
        pl.subplot(rows - 1, cols - 1)
        pl.add_text(footer, position="lower_left", font_size=8, color="dimgray")
    from embryo_viewer.io.atomic import atomic_write_bytes

    img = pl.screenshot(return_img=True)
    pl.close()
    import io

    from matplotlib.image import imsave

    buf = io.BytesIO()
    imsave(buf, img, format="png")
    atomic_write_bytes(path, buf.getvalue())
