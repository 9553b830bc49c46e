"""The stand-in of a large mesh: made of the mesh's own vertices, about the size
asked, and its morph is the whole morph at those vertices."""

from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

from embryo_viewer.core.geometry.proxy import cluster_proxy
from embryo_viewer.io.morph_cache import read_cache
from embryo_viewer.io.project import load_project
from tests.resources import DEMO, SERIES


def _sphere(faces: int) -> tuple[np.ndarray, np.ndarray]:
    phi = int(np.sqrt(faces / 4)) + 2
    s = pv.Sphere(theta_resolution=2 * (phi - 2), phi_resolution=phi)
    return np.array(s.points) * [1.0, 3.0, 0.7], s.faces.reshape(-1, 4)[:, 1:]


@pytest.mark.parametrize("asked", [500, 2000, 8000])
def test_the_stand_in_has_about_the_faces_asked_and_the_meshes_vertices(asked: int) -> None:
    V, F = _sphere(40_000)
    proxy = cluster_proxy(V, F, asked)
    assert 0.5 * asked <= len(proxy.faces) <= 2.0 * asked
    assert len(np.unique(proxy.keep)) == len(proxy.keep)
    assert proxy.faces.min() == 0 and proxy.faces.max() == len(proxy.keep) - 1
    # no triangle with a repeated corner, none twice
    f = proxy.faces
    assert np.all((f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2]))
    assert len(np.unique(np.sort(f, axis=1), axis=0)) == len(f)
    # it keeps the orientation: the enclosed volume has the sign of the mesh's
    def volume(P: np.ndarray, T: np.ndarray) -> float:
        return float(np.einsum("ij,ij->i", P[T[:, 0]], np.cross(P[T[:, 1]], P[T[:, 2]])).sum())

    assert np.sign(volume(V[proxy.keep], f)) == np.sign(volume(V, F))
    assert abs(volume(V[proxy.keep], f) / volume(V, F) - 1) < 0.1


@pytest.mark.parametrize("path", [DEMO, SERIES / "stage19_20.evp.json"])
def test_the_stand_ins_morph_is_the_morph_at_its_vertices(path) -> None:  # type: ignore[no-untyped-def]
    project = load_project(path)
    morphs = read_cache(project)[0]
    assert morphs is not None
    proxy = cluster_proxy(project.source.V, project.source.F, 2000)
    for method in ("linear", "proposed"):
        whole, part = morphs[method], morphs[method].restricted(proxy.keep, proxy.faces)
        # a piece on an ARAP form is solved on the stand-in's triangles: the others'
        # vertices are exactly the morph's
        exact = np.ones(project.source.n_vertices, dtype=bool)
        for p in whole.pieces:
            if p.trajectory.form == "arap":
                exact[p.verts] = False
        exact = exact[proxy.keep]
        for t in (0.0, 0.25, 0.5, 0.9, 1.0):
            np.testing.assert_allclose(
                part.evaluate(t)[exact], whole.evaluate(t)[proxy.keep][exact], rtol=0, atol=1e-12
            )
    arap = morphs["arap"].restricted(proxy.keep, proxy.faces)  # solved on the stand-in
    np.testing.assert_array_equal(arap.evaluate(1.0), morphs["arap"].evaluate(1.0)[proxy.keep])
