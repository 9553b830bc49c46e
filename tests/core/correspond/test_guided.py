"""The guided map: the source's disk map pulled towards the target's disk where the
surfaces lie close, fold-free, with the landmarks held; and the unguided map back where
nothing can be kept."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from embryo_viewer.core.correspond.guided import guided_map
from embryo_viewer.core.correspond.harmonic import (
    boundary_loop,
    circle_by_arc_length,
    signed_areas_2d,
)
from embryo_viewer.core.correspond.spread import spread_disk_map
from embryo_viewer.core.geometry.closest import barycentric
from embryo_viewer.core.geometry.locate import closest_points_fast
from embryo_viewer.core.geometry.mesh import Mesh
from tests.shapes import grid


def _pair() -> tuple[Mesh, Mesh]:
    """A flat square grid, and the same square with its inside slid sideways (the
    boundary kept): the closest target point of a source vertex is elsewhere in the
    target's own disk map than the source's disk map puts it."""
    source = grid(14)
    V = np.array(source.V)
    lo, hi = V[:, :2].min(axis=0), V[:, :2].max(axis=0)
    u = (V[:, :2] - lo) / (hi - lo)
    bump = np.sin(np.pi * u[:, 0]) * np.sin(np.pi * u[:, 1])
    W = V.copy()
    W[:, 0] += 0.12 * (hi - lo)[0] * bump
    return source, Mesh(W, source.F)


def _disk(mesh: Mesh):  # type: ignore[no-untyped-def]
    loop = boundary_loop(mesh.F)
    return loop, spread_disk_map(mesh, loop, circle_by_arc_length(mesh.V, loop))


def _images(source: Mesh, target: Mesh, Ut: np.ndarray) -> np.ndarray:
    """(n, 2) the disk image of each source vertex's closest target point."""
    q, _, face = closest_points_fast(target.V, target.F, source.V, return_face=True)
    bary = barycentric(q, *(target.V[target.F[face, i]] for i in range(3)))
    return np.einsum("ij,ijk->ik", bary, Ut[target.F[face]])


def test_the_guided_map_follows_the_target_where_it_is_close_and_stays_fold_free() -> None:
    source, target = _pair()
    loop, ss = _disk(source)
    _, ts = _disk(target)
    none = np.zeros(0, dtype=np.int64)
    U, lam, folds = guided_map(source, loop, ss.U, ss.L, target, ts.U, none, np.zeros((0, 2)))
    assert folds == 0 and np.isfinite(lam)
    assert (signed_areas_2d(U, source.F) > 0).all()
    np.testing.assert_array_equal(U[loop], ss.U[loop])  # the boundary fixed
    want = _images(source, target, ts.U)
    inner = np.setdiff1d(np.arange(source.n_vertices), loop)
    before = np.linalg.norm(ss.U[inner] - want[inner], axis=1).mean()
    after = np.linalg.norm(U[inner] - want[inner], axis=1).mean()
    assert after < 0.75 * before  # pulled most of the way (two rings at the rim are free)


def test_a_landmark_is_held_at_its_image() -> None:
    source, target = _pair()
    loop, ss = _disk(source)
    _, ts = _disk(target)
    inner = np.setdiff1d(np.arange(source.n_vertices), loop)
    v = np.array([inner[len(inner) // 2]])
    uv = ss.U[v] + [[0.05, 0.02]]
    U, _, folds = guided_map(source, loop, ss.U, ss.L, target, ts.U, v, uv)
    assert folds == 0
    assert np.linalg.norm(U[v] - uv) < np.linalg.norm(ss.U[v] - uv)


def test_with_every_vertex_on_the_boundary_the_map_is_the_one_given() -> None:
    tri = Mesh(np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]]))
    Us = np.array([[1.0, 0.0], [-0.5, 0.8], [-0.5, -0.8]])
    loop = np.arange(3)
    L = sp.csr_matrix((3, 3))
    U, lam, folds = guided_map(tri, loop, Us, L, tri, Us, np.zeros(0, int), np.zeros((0, 2)))
    assert U is Us and lam == 0.0 and folds == 0
