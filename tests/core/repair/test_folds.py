"""Folds: a triangle turned against the one it shares an edge with is found, on a trial
and under H, and what was found under H is remembered until an edit is kept."""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.geometry.locate import SurfaceProjector
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.repair.folds import Folds
from tests.shapes import grid


def _folds(mesh: Mesh) -> Folds:
    normals = np.tile([0.0, 0.0, 1.0], (mesh.n_faces, 1))  # the target: the flat grid
    return Folds(mesh.F, mesh.face_neighbours, SurfaceProjector(mesh.V, mesh.F), normals)


def _folded_over(mesh: Mesh) -> tuple[np.ndarray, int]:
    """The grid with one interior vertex pushed far across its neighbours, and it."""
    H = np.array(mesh.V)
    centre = int(np.argmin(np.linalg.norm(H[:, :2] - H[:, :2].mean(axis=0), axis=1)))
    step = float(np.ptp(H[:, 0])) / 9
    H[centre, 0] += 1.5 * step  # past the next vertex: its triangles turn over
    return H, centre


def test_a_flat_grid_has_no_fold_and_a_vertex_pushed_over_its_neighbour_makes_some() -> None:
    mesh = grid(10)
    folds = _folds(mesh)
    every = np.arange(mesh.n_faces)
    assert not folds.of(np.array(mesh.V), every).any()
    H, v = _folded_over(mesh)
    found = folds.folded(H, H, every)
    fan = np.flatnonzero((mesh.F == v).any(axis=1))
    assert found.any() and found[fan].any()
    far = np.setdiff1d(every, np.flatnonzero(mesh.face_neighbours[fan].sum(axis=0)))
    far = np.setdiff1d(far, fan)
    assert not found[far].any()  # none away from the pushed vertex


def test_what_was_found_under_h_is_kept_until_an_edit_says_it_changed() -> None:
    mesh = grid(10)
    folds = _folds(mesh)
    every = np.arange(mesh.n_faces)
    H, v = _folded_over(mesh)
    first = folds.of(H, every)
    assert first.any()
    # asked again, under H as it was: remembered (the flat grid is not looked at)
    assert np.array_equal(folds.of(np.array(mesh.V), every), first)
    # an edit kept that unfolds them: the triangles it touched are what it says
    folds.kept(every, every, np.zeros(len(every), dtype=bool))
    assert not folds.of(np.array(mesh.V), every).any()
