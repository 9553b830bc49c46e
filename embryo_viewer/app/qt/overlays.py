"""What the panes draw over a mesh: landmarks as numbered spheres with labels, and the
observed edges as thick coloured lines (pyvista actors; no geometry beyond placing them)."""

from __future__ import annotations

import numpy as np
import pyvista as pv

from embryo_viewer.figures import EDGE_COLOURS

__all__ = ["draw_edges", "draw_landmarks", "edge_ends"]


def edge_ends(pairs: np.ndarray, P: np.ndarray) -> np.ndarray:
    """(2q, 3) ends of the vertex pairs ``pairs`` (q, 2) of positions ``P`` (n, 3), drawn
    8x their length about the midpoint (a mesh edge alone is a few pixels long)."""
    seg = P[pairs]  # (q, 2, 3)
    mid = seg.mean(axis=1, keepdims=True)
    return (mid + 8.0 * (seg - mid)).reshape(-1, 3)


def draw_edges(plotter: pv.Plotter, pairs: np.ndarray, P: np.ndarray) -> pv.PolyData:
    """The vertex pairs (q, 2) of positions ``P`` (n, 3) as lines coloured a, b, ... (the
    actor "observed_edges"); the lines' PolyData, whose points follow the mesh."""
    q = len(pairs)
    lines = np.column_stack([np.full(q, 2), 2 * np.arange(q), 2 * np.arange(q) + 1])
    poly = pv.PolyData(edge_ends(pairs, P), lines=lines.ravel())
    colours = np.array(
        [pv.Color(EDGE_COLOURS[j % len(EDGE_COLOURS)]).int_rgb for j in range(q)],
        dtype=np.uint8,
    )
    poly.cell_data["edge_rgb"] = colours
    plotter.add_mesh(
        poly,
        scalars="edge_rgb",
        rgb=True,
        line_width=7,
        name="observed_edges",
        show_scalar_bar=False,
    )
    return poly


def draw_landmarks(
    plotter: pv.Plotter,
    points: np.ndarray,
    labels: list[str],
    ids: list[int] | None = None,
    selected: list[int] | None = None,
) -> list[int]:
    """Landmarks (p, 3) as labelled spheres in place of those drawn before. ``ids`` (p)
    numbers them (the colour of landmark k is the same on both sides); the ``selected``
    ids are drawn larger, with a yellow label. Returns the ids drawn."""
    for name in ("landmarks", "landmark_labels", "landmarks_selected", "selected_labels"):
        plotter.remove_actor(name, render=False)
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    ids = list(range(len(pts))) if ids is None else list(ids)
    if len(pts):
        cloud = pv.PolyData(pts)
        cloud.point_data["pair"] = np.asarray(ids) % len(EDGE_COLOURS)
        plotter.add_points(
            cloud,
            scalars="pair",
            cmap=list(EDGE_COLOURS),
            clim=(0, len(EDGE_COLOURS) - 1),
            point_size=12,
            render_points_as_spheres=True,
            show_scalar_bar=False,
            name="landmarks",
        )
        plotter.add_point_labels(
            pts,
            labels,
            font_size=11,
            point_size=1,
            shape_opacity=0.5,
            name="landmark_labels",
            always_visible=True,
        )
        chosen = [j for j, i in enumerate(ids) if selected and i in selected]
        if chosen:  # selected: a larger sphere and a yellow label
            plotter.add_points(
                pts[chosen],
                color="yellow",
                point_size=20,
                render_points_as_spheres=True,
                name="landmarks_selected",
            )
            plotter.add_point_labels(
                pts[chosen],
                [labels[j] for j in chosen],
                font_size=13,
                bold=True,
                point_size=1,
                shape_color="yellow",
                shape_opacity=0.9,
                name="selected_labels",
                always_visible=True,
            )
    return ids
