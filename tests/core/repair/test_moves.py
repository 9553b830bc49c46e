"""The mending's moves on a flat target: a vertex pushed over its neighbours is placed
back where its triangles face up again; smoothing keeps the vertices on the target; the
rings around triangles."""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.evaluate.quality import triangle_quality, unit_normals
from embryo_viewer.core.geometry.locate import SurfaceProjector
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.repair.moves import Moves
from tests.shapes import grid


def _moves(mesh: Mesh) -> Moves:
    frames = np.stack([np.array(mesh.V)] * 5)  # W'(t): the source itself, t = 0 .. 1
    normals = np.tile([0.0, 0.0, 1.0], (mesh.n_faces, 1))
    onto = SurfaceProjector(mesh.V, mesh.F)
    return Moves(mesh.F, mesh.vertex_neighbours, mesh.face_neighbours, onto, normals, frames)


def _centre(mesh: Mesh) -> int:
    V = np.array(mesh.V)
    return int(np.argmin(np.linalg.norm(V[:, :2] - V[:, :2].mean(axis=0), axis=1)))


def test_a_vertex_pushed_over_its_neighbours_is_placed_where_its_fan_faces_up() -> None:
    mesh = grid(10)
    moves = _moves(mesh)
    v = _centre(mesh)
    step = float(np.ptp(np.array(mesh.V)[:, 0])) / 9
    fan = np.flatnonzero((mesh.F == v).any(axis=1))

    def turned(P: np.ndarray) -> int:
        return int((unit_normals(P, mesh.F[fan])[:, 2] < 0).sum())

    trial = np.array(mesh.V)
    trial[v, 0] += 1.5 * step  # past the next vertex: two of its triangles turned over
    assert turned(trial) == 2
    assert moves.place(trial, v)
    assert turned(trial) == 0 and abs(trial[v, 2]) < 1e-12  # facing up, on the target
    sliver = np.array(mesh.V)
    sliver[v, 0] += 0.9 * step  # nearly onto the next vertex: a sliver, none turned
    assert triangle_quality(sliver, mesh.F[fan]).min() < 1e-6
    assert moves.place(sliver, v)
    assert triangle_quality(sliver, mesh.F[fan]).min() > 0.5  # the best place found
    # a vertex already at its best stays
    flat = np.array(mesh.V)
    assert not moves.place(flat, v)


def test_smoothing_moves_vertices_to_their_neighbours_mean_on_the_target() -> None:
    mesh = grid(10)
    moves = _moves(mesh)
    v = _centre(mesh)
    trial = np.array(mesh.V)
    rest = trial[v].copy()
    trial[v, :2] += 0.3 * float(np.ptp(trial[:, 0])) / 9
    moves.relax(trial, np.array([v]), 3)
    assert np.linalg.norm(trial[v] - rest) < 0.3 * float(np.ptp(trial[:, 0])) / 9
    assert abs(trial[v, 2]) < 1e-12


def test_around_is_the_corners_and_the_rings_beyond() -> None:
    mesh = grid(10)
    moves = _moves(mesh)
    v = _centre(mesh)
    fan = np.flatnonzero((mesh.F == v).any(axis=1))[:1]
    corners = moves.around(fan, 0)
    assert corners.sum() == 3 and corners[mesh.F[fan[0]]].all()
    assert moves.around(fan, 1).sum() > corners.sum()
