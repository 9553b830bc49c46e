"""Partitions: checks with clear errors, the automatic cut, junction averaging."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.core.correspond.partition_spec import PartitionSpec, auto_split, check_partitions
from embryo_viewer.core.correspond.partitions import partition_topology
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.partitioned import build_partitioned_morphs
from embryo_viewer.core.morph.trajectory import TrajectoryEvaluator
from embryo_viewer.errors import InputError
from tests.shapes import grid, tube, tube_labels, tube_pair


def test_label_count_must_match_faces() -> None:
    m = tube()
    spec = PartitionSpec(
        np.zeros(m.n_faces - 1, dtype=np.int64), np.zeros(m.n_faces, dtype=np.int64)
    )
    with pytest.raises(
        InputError,
        match=f"source partitions have {m.n_faces - 1} labels but the "
        f"source mesh has {m.n_faces} faces",
    ):
        check_partitions(m, m, spec)


def test_label_on_one_side_only() -> None:
    m = tube()
    src = np.zeros(m.n_faces, dtype=np.int64)
    dst = src.copy()
    dst[:10] = 3
    with pytest.raises(InputError, match="partition 'hand' is on the target only"):
        check_partitions(m, m, PartitionSpec(src, dst, {3: "hand"}))


def test_partition_that_is_not_a_disk_is_named() -> None:
    m = tube()  # open at both ends: 2 boundary loops
    lab = np.zeros(m.n_faces, dtype=np.int64)
    with pytest.raises(
        InputError, match="partition 'trunk' on source is not a disk: it has 2 boundary loops"
    ):
        check_partitions(m, m, PartitionSpec(lab, lab, {0: "trunk"}))


def test_auto_split_of_a_closed_surface_gives_two_disks() -> None:
    m = tube(closed=True)
    assert m.report.euler == 2
    labels = auto_split(m, m.V[0])
    topo = partition_topology(m, labels)
    assert set(topo) == {0, 1} and all(t.is_disk for t in topo.values())


def _landmarks(m: Mesh) -> np.ndarray:
    idx = [0, 5, 40, 77, 120, 150, 181, 100]
    return m.V[idx]


def test_closed_mesh_morphs_with_junction_averaging() -> None:
    src = tube(closed=True)
    rot = np.array([[np.cos(0.4), 0, np.sin(0.4)], [0, 1, 0], [-np.sin(0.4), 0, np.cos(0.4)]])
    dst = Mesh(src.V @ rot.T * 1.1, src.F)  # same shape, other place: one more route
    morphs = build_partitioned_morphs(src, dst, _landmarks(src), _landmarks(dst))
    prop = morphs["proposed"]
    assert len(prop.pieces) == 2
    # a vertex on the cut belongs to both partitions and gets the average at every t
    shared = np.flatnonzero(prop.counts == 2)
    assert len(shared) > 0
    t = 0.37
    P = prop.evaluate(t)
    for v in shared[:5]:
        positions = []
        for p in prop.pieces:
            k = np.flatnonzero(p.verts == v)
            if len(k):
                own = TrajectoryEvaluator(p.trajectory, prop.V[p.verts], p.H, p.faces)
                pos = own(t)[k[0]]
                positions.append(pos)
        np.testing.assert_allclose(P[v], np.mean(positions, axis=0), atol=1e-12)
    np.testing.assert_array_equal(prop.evaluate(0.0), src.V)
    np.testing.assert_allclose(prop.evaluate(1.0), prop.H)


def test_landmark_in_different_partitions_is_an_error() -> None:
    m = tube(closed=True)
    lab = auto_split(m, m.V[0])
    other = 1 - lab
    lms = _landmarks(m)
    with pytest.raises(InputError, match="landmark '#1' is in partition"):
        build_partitioned_morphs(m, m, lms, lms, spec=PartitionSpec(lab, other))


def test_closest_faces_pick_the_brute_force_face_even_on_shared_vertices() -> None:
    from pathlib import Path

    from embryo_viewer.core.geometry.closest import closest_points
    from embryo_viewer.core.geometry.locate import closest_faces
    from embryo_viewer.io.meshes import read_mesh

    mesh = read_mesh(Path(__file__).resolve().parents[3] / "resources" / "embryo" / "stage18.ply")
    rng = np.random.default_rng(5)
    vi = rng.choice(mesh.n_vertices, 40, replace=False)
    on_vertices = mesh.V[vi]
    f = mesh.F[rng.choice(mesh.n_faces, 20, replace=False)]
    on_edges = 0.5 * (mesh.V[f[:, 0]] + mesh.V[f[:, 1]])
    off = mesh.V[rng.choice(mesh.n_vertices, 20)] + rng.normal(0, 0.02, (20, 3))
    points = np.vstack([on_vertices, on_edges, off])
    got = closest_faces(mesh.V, mesh.F, points)
    _, want, _ = closest_points(mesh.V, mesh.F, points)
    assert np.array_equal(got, want)
    # the ties are real: a point on a vertex is on all its faces; the lowest index wins
    lowest = [int(np.flatnonzero((mesh.F == v).any(axis=1)).min()) for v in vi]
    assert np.array_equal(got[:40], lowest)


@pytest.mark.slow
@pytest.mark.parametrize("workers", ["1", "2"])
def test_a_partition_with_landmarks_in_one_plane_falls_back_to_the_fit_of_all(
    workers: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Four landmarks at one height, one of them a quarter of a mesh edge above: in one
    plane to within how far snapping to a vertex moves a landmark (half an edge), so
    they fix no stretch across it; the top's five, spread about one edge from their
    best plane, are fitted on their own."""
    from embryo_viewer.core.geometry.closest import closest_points


    monkeypatch.setenv("EMBRYO_VIEWER_WORKERS", workers)
    src, dst = tube_pair()
    ls, lt = tube_labels(src), tube_labels(dst)
    cen = src.face_centroids
    A = src.face_neighbours.tocsr()
    same = np.array(
        [np.all(ls[A.indices[A.indptr[f] : A.indptr[f + 1]]] == ls[f]) for f in range(len(ls))]
    )
    points = []
    for pid in range(4):
        faces = np.flatnonzero((ls == pid) & same)
        if pid == 0:  # four faces' centroids at one height: coplanar, no 3D fit from them
            y = np.round(cen[faces, 1], 9)
            faces = faces[y == y[0]]
            assert len(faces) >= 4
            points.append(cen[faces[:4]])
        else:
            points.append(cen[faces[np.linspace(0, len(faces) - 1, 5).astype(int)]])
    lm_s = np.vstack(points)
    lm_t = closest_points(dst.V, dst.F, lm_s)[0]
    morph = build_partitioned_morphs(src, dst, lm_s, lm_t, spec=PartitionSpec(ls, lt))["proposed"]
    scope = {p.pid: p.fit_scope for p in morph.pieces}
    assert "lie in one plane, within half a mesh edge" in scope[0]
    assert scope[1] == "5 landmarks of the partition"
    # the app's method box says so too, partition by partition
    from embryo_viewer.app.document.summaries import trajectory_reasons

    lines = trajectory_reasons(morph).splitlines()
    assert len(lines) == len(morph.pieces)
    for p in morph.pieces:
        assert any(ln.startswith(f"{morph.name(p)} (fit: {p.fit_scope}): ") for ln in lines)
    assert any("(fit: all landmarks (the partition's 4 lie in one plane" in ln for ln in lines)
    end = morph.evaluate(1.0)
    _, _, d = closest_points(dst.V, dst.F, end)
    assert d.max() < 1e-9


def test_a_junction_vertex_is_mended_across_the_junction_alike_in_both_partitions() -> None:
    from embryo_viewer.core.correspond.harmonic import boundary_loop
    from embryo_viewer.core.correspond.partitions import submesh
    from embryo_viewer.core.morph.morph import Piece
    from embryo_viewer.core.repair.across import mend_across
    from embryo_viewer.core.repair.mend import mend_on_surface
    from embryo_viewer.core.repair.path import PATH_STEPS, triangles_to_mend
    from embryo_viewer.core.warp.deform import Composite


    source, target = grid(8), grid(21)  # one square, two tessellations
    labels = (source.face_centroids[:, 0] > 0.5).astype(np.int64)  # the junction: x = 0.5
    j = int(np.argmin(np.linalg.norm(source.V - [0.5, 0.5, 0.0], axis=1)))
    H_all = source.V.copy()
    H_all[j] += [0.2, 0.14, 0.0]  # the junction vertex pushed past its neighbours
    frames = np.repeat(source.V[None], PATH_STEPS + 1, axis=0)  # W'(t): the identity
    left = triangles_to_mend(frames, H_all, source.F)
    assert left.any() and np.all(np.any(source.F[left] == j, axis=1))
    pieces, H = [], {}
    for pid in (0, 1):
        sub, verts = submesh(source, labels == pid)
        pieces.append(Piece(pid, verts, H_all[verts], Composite(()), None, "", None))
        H[pid] = H_all[verts]
        # a partition on its own keeps its junction vertices, and cannot mend this
        _, still = mend_on_surface(sub, boundary_loop(sub.F), H[pid], target, frames[:, verts])
        assert still.any() == left[labels == pid].any()
    out, still = mend_across(source, target, labels, pieces, H, left)
    assert not still.any()
    mended = np.zeros_like(source.V)
    for p in pieces:
        mended[p.verts] = out[p.pid]
    for p in pieces:  # the partitions agree on every vertex they share
        np.testing.assert_array_equal(out[p.pid], mended[p.verts])
    assert not triangles_to_mend(frames, mended, source.F).any()
    assert np.abs(mended[:, 2]).max() < 1e-12
    rim = source.boundary_vertices
    np.testing.assert_array_equal(mended[rim], source.V[rim])
