"""Harmonic disk maps, point location and the harmonic-map correspondence."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.core.correspond.correspondence import harmonic_correspondence
from embryo_viewer.core.correspond.harmonic import (
    DiskMap,
    boundary_arc_lengths,
    boundary_curve,
    boundary_loop,
    circle_by_arc_length,
    cotangent_laplacian,
    signed_areas_2d,
)
from embryo_viewer.core.geometry.locate import TriangleLocator, closest_points_fast
from embryo_viewer.errors import InputError
from embryo_viewer.io.meshes import read_mesh
from tests.shapes import disk_patch, random_interior

SERIES = Path(__file__).resolve().parents[3] / "resources" / "embryo"


def test_laplacian_rows_sum_to_zero_and_symmetric() -> None:
    m = disk_patch(40, random_interior(200, 1))
    L = cotangent_laplacian(m.V, m.F)
    np.testing.assert_allclose(np.asarray(L.sum(axis=1)).ravel(), 0.0, atol=1e-12)
    assert abs(L - L.T).max() < 1e-12
    # linear functions are harmonic on a planar mesh (interior rows)
    loop = boundary_loop(m.F)
    inner = np.setdiff1d(np.arange(m.n_vertices), loop)
    np.testing.assert_allclose((L @ m.V[:, 0])[inner], 0.0, atol=1e-10)


@pytest.mark.parametrize("which", ["patch", "limb23"])
def test_disk_map_agrees_with_libigl(which: str) -> None:
    igl = pytest.importorskip("igl")
    m = (
        disk_patch(50, random_interior(400, 2))
        if which == "patch"
        else read_mesh(SERIES / "limb23.ply")
    )
    dm = DiskMap(m)
    bnd = dm.loop
    # the circle by the arc length of the curve the boundary follows (its staircase of
    # mesh edges smoothed out): libigl's circle of that curve
    curve = boundary_curve(m.V[bnd])
    bc = igl.map_vertices_to_circle(curve, np.arange(len(bnd)))
    ours_bc = circle_by_arc_length(m.V, bnd)
    np.testing.assert_allclose(ours_bc, bc, atol=1e-12)
    expected = igl.harmonic(m.V, m.F, bnd, bc, 1)
    np.testing.assert_allclose(dm.solve(bc), expected, atol=1e-8)


def test_arc_length_follows_the_curve_not_its_staircase() -> None:
    """A boundary of mesh edges zigzags round the curve it follows; measured raw, a
    zigzagging stretch takes more of the circle than its share of the curve."""
    k = 240
    ang = np.linspace(0.0, 2.0 * np.pi, k, endpoint=False)
    # the upper half zigzags (out and in by one edge length), the lower half is smooth
    r = 1.0 + np.where(ang < np.pi, 0.026 * (-1.0) ** np.arange(k), 0.0)
    P = np.column_stack([r * np.cos(ang), r * np.sin(ang), np.zeros(k)])
    raw = np.linalg.norm(np.roll(P, -1, axis=0) - P, axis=1)
    assert raw[: k // 2].sum() / raw.sum() > 0.6  # the staircase's share, raw
    seg = boundary_arc_lengths(P)
    assert seg.shape == (k,)
    np.testing.assert_allclose(seg[: k // 2].sum() / seg.sum(), 0.5, atol=0.01)
    # the vertex half-way round the curve goes half-way round the circle
    uv = circle_by_arc_length(P, np.arange(k))
    assert np.linalg.norm(uv[k // 2] - [-1.0, 0.0]) < 0.02  # within about a degree
    # an open polyline keeps its ends: steps up the diagonal to (10, 10) (20 edges),
    # then the diagonal itself to (20, 20) (20 edges): the curve is a straight line
    # and vertex 20 its middle, though the steps are 1.4x as long as their stretch
    steps = [[i // 2 + i % 2, i // 2, 0.0] for i in range(21)]
    line = [[10.0 + 0.5 * j, 10.0 + 0.5 * j, 0.0] for j in range(1, 21)]
    Q = np.array(steps + line, dtype=float)
    raw = np.linalg.norm(np.diff(Q, axis=0), axis=1)
    assert raw[:20].sum() / raw.sum() > 0.58
    seg = boundary_arc_lengths(Q, closed=False)
    assert seg.shape == (40,)
    np.testing.assert_array_equal(boundary_curve(Q, closed=False)[[0, -1]], Q[[0, -1]])
    np.testing.assert_allclose(seg[:20].sum() / seg.sum(), 0.5, atol=0.02)


def test_boundary_loop_errors() -> None:
    closed = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    with pytest.raises(InputError, match="no boundary"):
        boundary_loop(closed)
    two = np.array([[0, 1, 2], [4, 5, 6]])
    with pytest.raises(InputError, match="more than one boundary loop"):
        boundary_loop(two)


def test_locator_finds_containing_triangles() -> None:
    m = disk_patch(30, random_interior(150, 3))
    U = m.V[:, :2]
    P = random_interior(2000, 4) * 1.02
    face, bary = TriangleLocator(U, m.F).locate(P)
    back = np.einsum("ij,ijk->ik", bary, U[m.F[face]])
    inside = np.linalg.norm(P, axis=1) < np.cos(np.pi / 30) - 1e-9  # inside the polygon
    np.testing.assert_allclose(back[inside], P[inside], atol=1e-12)
    assert bary.min() >= -1e-9


def test_closest_points_fast_is_exact() -> None:
    m = read_mesh(SERIES / "limb23.ply")
    rng = np.random.default_rng(0)
    f = rng.integers(0, m.n_faces, 300)
    P = np.einsum("ij,ijk->ik", rng.dirichlet([1, 1, 1], 300), m.V[m.F[f]])
    _, d = closest_points_fast(m.V, m.F, P)
    assert d.max() < 1e-12
    from embryo_viewer.core.geometry.closest import closest_points

    Q = P[:30] + rng.normal(0, 0.02, (30, 3))
    _, d_fast = closest_points_fast(m.V, m.F, Q)
    _, _, d_exact = closest_points(m.V, m.F, Q)
    np.testing.assert_allclose(d_fast, d_exact, atol=1e-12)


def test_h_is_the_identity_between_two_tessellations_of_one_patch() -> None:
    a = disk_patch(64, random_interior(300, 5))
    b = disk_patch(64, random_interior(500, 6))
    corr = harmonic_correspondence(a, b)
    np.testing.assert_allclose(corr.H, a.V, atol=1e-9)
    assert corr.folds == 0
    assert not (signed_areas_2d(corr.source_uv, a.F) <= 0).any()
