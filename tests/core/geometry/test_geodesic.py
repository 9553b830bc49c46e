"""Geodesic distances on the surface: straight across a flat sheet, round a sphere."""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.geometry.geodesic import GeodesicSolver, feature_distances
from embryo_viewer.core.geometry.mesh import Mesh


def _sheet(n: int = 21) -> Mesh:
    u, v = np.meshgrid(np.linspace(0, 2, n), np.linspace(0, 1, n), indexing="ij")
    V = np.column_stack([u.ravel(), v.ravel(), np.zeros(n * n)])
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    F = np.vstack(
        [
            np.column_stack([a.ravel(), b.ravel(), c.ravel()]),
            np.column_stack([a.ravel(), c.ravel(), d.ravel()]),
        ]
    )
    return Mesh(V, F)


def test_on_a_flat_sheet_the_geodesic_is_the_straight_line() -> None:
    solver = GeodesicSolver(_sheet())
    a, b = np.array([0.0, 0.0, 0.0]), np.array([2.0, 1.0, 0.0])
    assert abs(solver.distance(a, b) - np.sqrt(5.0)) < 1e-9
    assert solver.distance(a, a) == 0.0
    path = solver.path(a, b)
    np.testing.assert_allclose(path[[0, -1]], [a, b])


def _sphere(rings: int = 40, seg: int = 80) -> Mesh:
    """A unit UV sphere with a vertex at each pole."""
    theta = np.linspace(0, np.pi, rings + 1)[1:-1]
    phi = np.linspace(0, 2 * np.pi, seg, endpoint=False)
    t, f = np.meshgrid(theta, phi, indexing="ij")
    ring = np.column_stack(
        [
            np.sin(t).ravel() * np.cos(f).ravel(),
            np.sin(t).ravel() * np.sin(f).ravel(),
            np.cos(t).ravel(),
        ]
    )
    V = np.vstack([[0, 0, 1], ring, [0, 0, -1]])
    n = len(V)
    idx = 1 + np.arange((rings - 1) * seg).reshape(rings - 1, seg)
    nxt = np.roll(idx, -1, axis=1)
    F = [np.column_stack([np.zeros(seg, int), idx[0], nxt[0]])]
    F.append(np.column_stack([idx[:-1].ravel(), idx[1:].ravel(), nxt[1:].ravel()]))
    F.append(np.column_stack([idx[:-1].ravel(), nxt[1:].ravel(), nxt[:-1].ravel()]))
    F.append(np.column_stack([np.full(seg, n - 1), nxt[-1], idx[-1]]))
    return Mesh(V, np.vstack(F))


def test_round_a_sphere_the_geodesic_is_half_a_great_circle() -> None:
    solver = GeodesicSolver(_sphere())
    north, south = np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, -1.0])
    assert abs(solver.distance(north, south) - np.pi) < 0.005 * np.pi


def test_the_fig2_measures_average_both_sides_and_add_the_arm() -> None:
    mesh = _sheet()
    marks = {
        "l_shoulder": np.array([0.0, 0.0, 0.0]),
        "l_elbow": np.array([1.0, 0.0, 0.0]),
        "l_wrist": np.array([2.0, 0.0, 0.0]),
        "r_shoulder": np.array([0.0, 1.0, 0.0]),
        "r_elbow": np.array([1.0, 1.0, 0.0]),
        "r_wrist": np.array([2.0, 1.0, 0.0]),
    }
    d = feature_distances(mesh, marks)
    assert abs(d["upper arm"] - 1.0) < 1e-9 and abs(d["forearm"] - 1.0) < 1e-9
    assert abs(d["arm"] - 2.0) < 1e-9
    assert "hand" not in d and "tail" not in d  # their landmarks are missing
