"""Reading every promised mesh format, writing PLY, and the errors."""

from __future__ import annotations

from pathlib import Path

import meshio
import numpy as np
import pytest
import pyvista as pv

from embryo_viewer.errors import MeshError
from embryo_viewer.io.meshes import read_mesh, write_ply
from tests.shapes import tetrahedron

V, F = tetrahedron()


def test_ply_round_trip_is_exact(tmp_path: Path) -> None:
    Vr = V + np.pi * 1e-7  # float64 digits survive
    write_ply(tmp_path / "t.ply", Vr, F)
    m = read_mesh(tmp_path / "t.ply")
    assert np.array_equal(m.V, Vr)
    assert np.array_equal(m.F, F)
    # other readers agree
    other = pv.read(str(tmp_path / "t.ply"))
    np.testing.assert_allclose(np.asarray(other.points), Vr, atol=1e-6)


@pytest.mark.parametrize("suffix", [".obj", ".stl", ".off", ".vtk"])
def test_meshio_formats(tmp_path: Path, suffix: str) -> None:
    path = tmp_path / f"t{suffix}"
    meshio.write(str(path), meshio.Mesh(V, [("triangle", F)]))
    m = read_mesh(path)
    assert m.n_faces == 4
    assert m.report.euler == 2
    np.testing.assert_allclose(np.sort(m.V, axis=0), np.sort(V, axis=0), atol=1e-6)


def test_vtp_and_polygons_are_triangulated(tmp_path: Path) -> None:
    cube = pv.Cube()  # 6 quads
    cube.save(str(tmp_path / "c.vtp"))
    m = read_mesh(tmp_path / "c.vtp")
    assert m.n_faces == 12
    path = tmp_path / "quad.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    m = read_mesh(path)
    assert m.n_faces == 2


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(MeshError, match="no such file"):
        read_mesh(tmp_path / "nope.ply")


def test_unknown_suffix(tmp_path: Path) -> None:
    (tmp_path / "a.xyz").write_text("1 2 3\n")
    with pytest.raises(MeshError, match="unknown mesh format '.xyz'"):
        read_mesh(tmp_path / "a.xyz")


def test_garbage_file(tmp_path: Path) -> None:
    (tmp_path / "g.ply").write_bytes(b"this is not a ply file\x00\x01")
    with pytest.raises(MeshError, match="g.ply: not a PLY file"):
        read_mesh(tmp_path / "g.ply")


def test_face_index_out_of_range_names_the_face(tmp_path: Path) -> None:
    path = tmp_path / "bad.off"
    path.write_text("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 9\n")
    with pytest.raises(MeshError, match=r"bad.off: face 1 refers to vertex 9"):
        read_mesh(path)


def test_nan_coordinates(tmp_path: Path) -> None:
    path = tmp_path / "nan.obj"
    path.write_text("v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n")
    with pytest.raises(MeshError, match="vertex 1 has a non-finite"):
        read_mesh(path)


def test_empty_mesh(tmp_path: Path) -> None:
    path = tmp_path / "empty.obj"
    path.write_text("v 0 0 0\nv 1 0 0\n")
    with pytest.raises(MeshError, match="empty mesh"):
        read_mesh(path)


@pytest.mark.parametrize(
    ("name", "content", "match"),
    [
        ("cut.off", b"OFF\n", "cut short"),
        ("cut.ply", b"ply\nformat ascii 1.0\n", "header is cut short"),
        ("empty.ply", b"", "empty"),
        ("notply.ply", b"solid x\n", "not a PLY file"),
    ],
)
def test_files_the_parsers_would_hang_on_are_refused_at_once(
    tmp_path: Path, name: str, content: bytes, match: str
) -> None:
    """meshio loops forever on a bare 'OFF' line and on a PLY cut in its header."""
    import subprocess
    import sys

    path = tmp_path / name
    path.write_bytes(content)
    code = (
        "import sys\nfrom embryo_viewer.io.meshes import read_mesh\n"
        "from embryo_viewer.errors import MeshError\n"
        f"try:\n    read_mesh({str(path)!r})\nexcept MeshError as e:\n    print(e)\n"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert match in res.stdout, res.stdout + res.stderr
    assert str(path) in res.stdout


def test_a_fifo_is_refused(tmp_path: Path) -> None:
    import os

    fifo = tmp_path / "pipe.ply"
    os.mkfifo(fifo)
    with pytest.raises(MeshError, match="not a regular file"):
        read_mesh(fifo)


def test_what_reading_changes_is_said_and_problems_are_warned(tmp_path: Path) -> None:
    """Vertices of no face are dropped (they have no correspondence), polygons split,
    duplicate and degenerate faces warned about; each note names the file."""
    path = tmp_path / "m.obj"
    path.write_text(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\nv 2 0 0\n"
        "f 1 2 3 4\nf 1 2 3\nf 1 2 3\nf 2 6 2\n"
    )
    mesh = read_mesh(path)
    assert mesh.n_vertices == 5  # vertex 4 dropped
    assert mesh.n_faces == 5  # the quad as two triangles
    notes = mesh.warnings()
    assert any("1 vertices belong to no face (vertex 4" in n for n in notes)
    assert any("1 polygons of more than 3 sides split" in n for n in notes)
    assert any("duplicate faces" in n for n in notes)
    assert any("degenerate" in n for n in notes)
    assert all(str(path) in n for n in notes)
    # the faces are renumbered onto the vertices kept
    assert mesh.F.max() == 4 and np.allclose(mesh.V[4], [2, 0, 0])


def test_overflowing_coordinates_and_negative_indices_are_named(tmp_path: Path) -> None:
    big = tmp_path / "big.off"
    big.write_text("OFF\n3 1 0\n0 0 0\n1e200 0 0\n0 1 0\n3 0 1 2\n")
    with pytest.raises(MeshError, match=r"big.off: vertex 1 has a coordinate of 1e\+200"):
        read_mesh(big)
    neg = tmp_path / "neg.off"
    neg.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n")
    with pytest.raises(MeshError, match=r"neg.off: face 0 refers to vertex -1"):
        read_mesh(neg)


def test_an_off_file_mixing_triangles_and_quads_reads(tmp_path: Path) -> None:
    """Legal OFF (meshio refuses it): faces of several sizes, colours after a face, a
    comment, the counts on the header line, extra vertex columns (COFF)."""
    path = tmp_path / "mixed.off"
    path.write_text(
        "COFF 5 2 0  # counts on the first line\n"
        "0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n1 1 0 9 9 9 9\n0 1 0 1 1 1 1\n2 0 0 1 1 1 1\n"
        "4 0 1 2 3 255 0 0\n3 1 4 2\n"
    )
    mesh = read_mesh(path)
    assert mesh.n_vertices == 5 and mesh.n_faces == 3
    assert any("1 polygons of more than 3 sides split" in n for n in mesh.warnings())
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n1 0 x\n0 1 0\n3 0 1 2\n")
    with pytest.raises(MeshError, match=r"bad.off: line 4: vertex 1 is not 3 numbers"):
        read_mesh(bad)


def test_a_ply_with_vertex_index_an_extra_element_and_a_long_header_reads(
    tmp_path: Path,
) -> None:
    """What other tools write: the face list named ``vertex_index``, elements besides
    the vertices and faces (edges, a material), float32 coordinates with colours, and
    a header over 64 kB of comments (written with plyfile)."""
    from plyfile import PlyData, PlyElement

    vert = np.array(
        [(*p, 200, 10, 10) for p in V],
        dtype=[
            ("x", "f4"),
            ("y", "f4"),
            ("z", "f4"),
            ("red", "u1"),
            ("green", "u1"),
            ("blue", "u1"),
        ],
    )
    face = np.array([(list(f),) for f in F], dtype=[("vertex_index", "i4", (3,))])
    edge = np.array([(0, 1), (1, 2)], dtype=[("vertex1", "i4"), ("vertex2", "i4")])
    for text in (True, False):
        data = PlyData(
            [
                PlyElement.describe(vert, "vertex"),
                PlyElement.describe(edge, "edge"),
                PlyElement.describe(face, "face"),
            ],
            text=text,
            comments=["x" * 70 for _ in range(1200)],  # 85 kB of header
        )
        path = tmp_path / f"other_{text}.ply"
        data.write(str(path))
        m = read_mesh(path)
        np.testing.assert_allclose(m.V, V.astype(np.float32))
        np.testing.assert_array_equal(m.F, F)
        # and VTK reads the same file alike
        np.testing.assert_allclose(np.asarray(pv.read(str(path)).points), m.V)


def test_an_obj_with_relative_indices_and_w_reads_as_meshio_reads_its_own(
    tmp_path: Path,
) -> None:
    meshio.write(str(tmp_path / "own.obj"), meshio.Mesh(V, [("triangle", F)]))
    own = read_mesh(tmp_path / "own.obj")
    lines = ["# relative indices, a w coordinate, texture and normal corners"]
    lines += [f"v {float(x)!r} {float(y)!r} {float(z)!r} 1.0" for x, y, z in V]
    lines += ["vt 0 0", "vn 0 0 1", "g part", "usemtl skin"]
    n = len(V)
    lines += [" ".join(["f"] + [f"{i - n}/1/1" for i in f]) for f in F]
    (tmp_path / "rel.obj").write_text("\n".join(lines) + "\n")
    rel = read_mesh(tmp_path / "rel.obj")
    np.testing.assert_array_equal(rel.V, own.V)
    np.testing.assert_array_equal(rel.F, own.F)
    # a relative index before that many vertices is named with its line
    (tmp_path / "bad.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n")
    with pytest.raises(MeshError, match="line 4: vertex index -4"):
        read_mesh(tmp_path / "bad.obj")
