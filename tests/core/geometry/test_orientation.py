"""The orientation of a mesh: faces wound against their neighbours turned, a surface
facing inwards turned outwards (closed, or open like a limb bud), and what was done
said when a mesh is read."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.core.geometry.orientation import orient
from embryo_viewer.io.meshes import read_mesh, write_ply
from embryo_viewer.validation.known import _body
from tests.shapes import tetrahedron

BODY = _body(3, 0.0)  # a limb-like rod open at its base


def _signed_volume(V: np.ndarray, F: np.ndarray) -> float:
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum())


def test_a_closed_surface_facing_outwards_is_left_as_it_is() -> None:
    V, F = tetrahedron()
    assert _signed_volume(V, F) > 0
    o = orient(V, F)
    assert o.turned == 0 and o.inward == 0
    np.testing.assert_array_equal(o.F, F)


@pytest.mark.parametrize("mesh", ["tetrahedron", "open rod"])
def test_every_face_reversed_is_turned_back_outwards(mesh: str) -> None:
    V, F = tetrahedron() if mesh == "tetrahedron" else (BODY.V, BODY.F)
    assert orient(V, F).inward == 0  # (both face outwards as made)
    o = orient(V, F[:, ::-1])
    assert o.inward == 1 and o.flipped_inward == len(F) and o.turned == 0
    np.testing.assert_array_equal(o.F, F)


def test_faces_wound_against_their_neighbours_are_turned_to_agree() -> None:
    rng = np.random.default_rng(0)
    F = BODY.F.copy()
    wrong = rng.random(len(F)) < 0.3
    F[wrong] = F[wrong][:, ::-1]
    o = orient(BODY.V, F)
    # each piece agrees with its first face, then the whole faces outwards
    np.testing.assert_array_equal(o.F, BODY.F)
    assert o.turned in (int(wrong.sum()), len(F) - int(wrong.sum()))


def test_reading_a_mesh_that_faces_inwards_turns_it_and_says_so(tmp_path: Path) -> None:
    write_ply(tmp_path / "in.ply", BODY.V, BODY.F[:, ::-1])
    m = read_mesh(tmp_path / "in.ply")
    np.testing.assert_array_equal(m.F, BODY.F)
    assert any("faced inwards" in n and "turned outwards" in n for n in m.notes)
    write_ply(tmp_path / "out.ply", BODY.V, BODY.F)
    assert read_mesh(tmp_path / "out.ply").notes == ()


def test_the_bundled_meshes_all_face_outwards() -> None:
    root = Path(__file__).resolve().parents[3] / "resources"
    for path in sorted(root.rglob("*.ply")):
        m = read_mesh(path)
        assert not any("turned" in n for n in m.notes), path
