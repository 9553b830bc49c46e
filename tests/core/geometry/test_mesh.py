"""Mesh validation, topology and closest points."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.core.geometry.closest import closest_points
from embryo_viewer.core.geometry.mesh import Mesh, unique_edges, vertices_around
from embryo_viewer.errors import MeshError
from tests.shapes import tetrahedron


def test_tetrahedron_topology() -> None:
    V, F = tetrahedron()
    m = Mesh(V, F)
    assert m.edges.shape == (6, 2)
    assert (m.edges[:, 0] < m.edges[:, 1]).all()
    rep = m.report
    assert (rep.euler, rep.boundary_edges, rep.boundary_loops, rep.components) == (2, 0, 0, 1)
    assert rep.degenerate_faces == 0 and rep.non_manifold_edges == 0
    assert rep.warnings() == []


def test_open_surface_has_one_loop() -> None:
    V, F = tetrahedron()
    rep = Mesh(V, F[:3]).report
    assert rep.boundary_loops == 1 and rep.boundary_edges == 3 and rep.euler == 1


def test_degenerate_and_non_manifold_are_counted() -> None:
    V, F = tetrahedron()
    V = np.vstack([V, [[2.0, 0, 0], [5.0, 5, 5]]])
    F = np.vstack([F, [[0, 1, 4]], [[0, 1, 5]]])  # (0,1,4) is flat: zero area
    rep = Mesh(V, F).report
    assert rep.degenerate_faces == 1
    assert rep.non_manifold_edges == 1  # edge 0-1 now has 4 faces
    text = " ".join(rep.warnings("x.ply"))
    assert "1 degenerate" in text and "1 non-manifold" in text


@pytest.mark.parametrize(
    ("V", "F", "match"),
    [
        (np.zeros((0, 3)), np.zeros((0, 3), int), "empty mesh"),
        (
            np.array([[0.0, 0, 0], [1, 0, 0], [np.nan, 1, 0]]),
            np.array([[0, 1, 2]]),
            "vertex 2 has a non-finite",
        ),
        (
            np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]),
            np.array([[0, 1, 2], [0, 1, 7]]),
            "face 1 refers to vertex 7",
        ),
        (np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, -1]]), "face 0"),
        (np.zeros((3, 2)), np.array([[0, 1, 2]]), r"\(n, 3\)"),
    ],
)
def test_validation_errors(V: np.ndarray, F: np.ndarray, match: str) -> None:
    with pytest.raises(MeshError, match=match):
        Mesh(V, F, name="bad.ply")


def test_unique_edges_of_two_triangles() -> None:
    e = unique_edges(np.array([[0, 1, 2], [2, 1, 3]]))
    np.testing.assert_array_equal(e, [[0, 1], [0, 2], [1, 2], [1, 3], [2, 3]])


def test_closest_points_regions() -> None:
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    F = np.array([[0, 1, 2]])
    q = np.array(
        [[0.2, 0.2, 1.0], [-1.0, -1.0, 0.0], [2.0, -0.5, 0.0], [0.5, -1.0, 0.3], [1.0, 1.0, 0.0]]
    )
    pts, face, dist = closest_points(V, F, q)
    np.testing.assert_allclose(
        pts, [[0.2, 0.2, 0], [0, 0, 0], [1, 0, 0], [0.5, 0, 0], [0.5, 0.5, 0]], atol=1e-12
    )
    np.testing.assert_allclose(dist[0], 1.0)
    assert (face == 0).all()


def test_closest_points_agree_with_dense_sampling() -> None:
    V, F = tetrahedron()
    rng = np.random.default_rng(2)
    q = rng.normal(0.3, 1.0, size=(20, 3))
    _, _, dist = closest_points(V, F, q)
    # sample each face densely: the exact distance is never above the sampled one
    u, v = np.meshgrid(np.linspace(0, 1, 60), np.linspace(0, 1, 60))
    keep = (u + v) <= 1
    u, v = u[keep], v[keep]
    samples = np.concatenate(
        [V[f[0]] + np.outer(u, V[f[1]] - V[f[0]]) + np.outer(v, V[f[2]] - V[f[0]]) for f in F]
    )
    dense = np.min(np.linalg.norm(q[:, None] - samples[None], axis=2), axis=1)
    assert (dist <= dense + 1e-12).all()
    np.testing.assert_allclose(dist, dense, atol=0.02)


def test_boundary_vertices_and_rings_around() -> None:
    # a strip of 3 squares (8 vertices, all on the boundary) and a closed tetrahedron
    V = np.array([[x, y, 0.0] for y in (0, 1) for x in range(4)])
    F = np.array([[0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6]])
    strip = Mesh(V, F)
    np.testing.assert_array_equal(strip.boundary_vertices, np.arange(8))
    assert len(Mesh(*tetrahedron()).boundary_vertices) == 0
    marked = np.zeros(8, dtype=bool)
    marked[0] = True
    ring = strip.vertex_neighbours
    np.testing.assert_array_equal(vertices_around(ring, marked, 0), marked)
    np.testing.assert_array_equal(np.flatnonzero(vertices_around(ring, marked, 1)), [0, 1, 4, 5])
    np.testing.assert_array_equal(
        np.flatnonzero(vertices_around(ring, marked, 2)), [0, 1, 2, 4, 5, 6]
    )


def test_vertex_normals_of_a_fixed_triangulation_are_the_one_off_normals() -> None:
    from embryo_viewer.core.geometry.mesh import VertexNormals, vertex_normals

    rng = np.random.default_rng(3)
    V, F = tetrahedron()
    normals = VertexNormals(F, len(V))
    for _ in range(5):
        W = V + rng.normal(0, 0.1, V.shape)
        np.testing.assert_allclose(normals(W), vertex_normals(W, F), atol=1e-14)
