"""Reading and writing meshes: PLY, OBJ, STL, OFF, VTK, VTP.

``read_mesh`` returns a validated :class:`~embryo_viewer.core.geometry.mesh.Mesh`
(polygons fan-triangulated; faces wound against their neighbours, or a surface facing
inwards, turned, with a note that says so). PLY is read with plyfile (any elements and properties
beside the vertices and faces, ``vertex_indices`` or ``vertex_index``), OBJ by
:func:`_read_obj` (relative indices, ``w`` coordinates), STL with meshio, OFF by
:func:`_read_off`, VTK and VTP with pyvista. ``write_ply`` writes binary
little-endian PLY with float64 coordinates, atomically.
"""

from __future__ import annotations

import contextlib
import os
import sys
import warnings
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import numpy as np

from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.geometry.orientation import orient
from embryo_viewer.errors import MeshError
from embryo_viewer.io.atomic import atomic_write_bytes
from embryo_viewer.io.mesh_headers import check_header

__all__ = ["MESH_SUFFIXES", "read_mesh", "write_ply"]

MESH_SUFFIXES = (".ply", ".obj", ".stl", ".off", ".vtk", ".vtp")


def _fan(cells: np.ndarray) -> np.ndarray:
    """(m, k) polygons -> (m * (k - 2), 3) triangles by fans from the first vertex."""
    k = cells.shape[1]
    if k == 3:
        return cells
    tris = [np.column_stack([cells[:, 0], cells[:, i], cells[:, i + 1]]) for i in range(1, k - 1)]
    return np.stack(tris, axis=1).reshape(-1, 3)


@contextlib.contextmanager
def _quiet() -> Iterator[None]:
    """Silence what the parsers print (meshio to stdout, VTK to stderr, from C++ too):
    a failure is reported as one line by :func:`read_mesh`, not as their noise."""
    import tempfile

    sys.stdout.flush()
    sys.stderr.flush()
    saved = []
    try:
        sink = tempfile.TemporaryFile()
        for fd in (1, 2):
            saved.append((fd, os.dup(fd)))
            os.dup2(sink.fileno(), fd)
    except OSError:  # no real descriptors (an embedded interpreter): leave them
        for fd, old in saved:
            os.dup2(old, fd)
            os.close(old)
        saved = []
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            yield
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        for fd, old in saved:
            os.dup2(old, fd)
            os.close(old)
        if saved:
            sink.close()


def _read_meshio(path: Path) -> tuple[np.ndarray, np.ndarray, int]:
    """Points, triangles, and how many polygons of more than 3 sides were split."""
    import meshio

    with _quiet():
        m = meshio.read(str(path))
    faces, split = [], 0
    for block in m.cells:
        data = np.asarray(block.data)
        if block.type in ("triangle", "quad") or block.type.startswith("polygon"):
            faces.append(_fan(data.astype(np.int64)))
            if data.ndim == 2 and data.shape[1] > 3:
                split += len(data)
    if not faces:
        return np.asarray(m.points, dtype=np.float64), np.zeros((0, 3), dtype=np.int64), 0
    return np.asarray(m.points, dtype=np.float64), np.concatenate(faces), split


#: names of a PLY face's list of vertex indices (both are written by common tools)
_PLY_FACE_LISTS = ("vertex_indices", "vertex_index")


def _read_ply(path: Path) -> tuple[np.ndarray, np.ndarray, int]:
    """Points, triangles and the polygons split, of a PLY file (ASCII or binary; any
    other elements and properties ignored), read with plyfile."""
    from plyfile import PlyData

    with path.open("rb") as fh:
        data = PlyData.read(fh)
    names = [e.name for e in data.elements]
    if "vertex" not in names:
        raise MeshError(f"{path}: the PLY file has no 'vertex' element")
    vertex = data["vertex"].data
    missing = [c for c in "xyz" if c not in (vertex.dtype.names or ())]
    if missing:
        raise MeshError(f"{path}: the PLY vertices have no {', '.join(missing)} property")
    V = np.column_stack([np.asarray(vertex[c], dtype=np.float64) for c in "xyz"])
    if "face" not in names:
        return V, np.zeros((0, 3), dtype=np.int64), 0
    face = data["face"].data
    key = next((k for k in _PLY_FACE_LISTS if k in (face.dtype.names or ())), None)
    if key is None:
        raise MeshError(f"{path}: the PLY faces have no vertex_indices (or vertex_index) list")
    F, split = _polygons(path, [np.asarray(f, dtype=np.int64) for f in face[key]])
    return V, F, split


def _polygons(path: Path, faces: list[np.ndarray]) -> tuple[np.ndarray, int]:
    """(m, 3) int64 triangles of polygons of any sizes (fans from each one's first
    vertex, in the polygons' order), and how many had more than 3 sides."""
    sizes = np.fromiter((len(f) for f in faces), dtype=np.int64, count=len(faces))
    if not len(sizes):
        return np.zeros((0, 3), dtype=np.int64), 0
    if sizes.min() < 3:
        j = int(np.flatnonzero(sizes < 3)[0])
        raise MeshError(f"{path}: face {j} has {sizes[j]} vertices (at least 3 needed)")
    split = int(np.count_nonzero(sizes > 3))
    if (sizes == sizes[0]).all():
        return _fan(np.stack(faces)), split
    tris = [(f[0], f[i], f[i + 1]) for f in faces for i in range(1, len(f) - 1)]
    return np.array(tris, dtype=np.int64).reshape(-1, 3), split


def _read_obj(path: Path) -> tuple[np.ndarray, np.ndarray, int]:
    """Points, triangles and the polygons split, of a Wavefront OBJ file: ``v x y z
    [w]`` (a ``w`` ignored), ``f`` with ``i``, ``i/t``, ``i//n`` or ``i/t/n`` corners,
    indices from 1 or relative (negative: from the last vertex read so far); every
    other statement ignored. Raises MeshError naming the line."""
    points: list[list[float]] = []
    faces: list[np.ndarray] = []
    with path.open("rb") as fh:
        text = fh.read().decode("utf-8", "replace")
    for k, line in enumerate(text.splitlines(), start=1):
        words = line.split("#", 1)[0].split()
        if not words:
            continue
        if words[0] == "v":
            try:
                xyz = [float(w) for w in words[1:4]]
            except ValueError:
                xyz = []
            if len(xyz) != 3 or len(words) > 5:
                raise MeshError(f"{path}: line {k}: a vertex is 3 numbers (and an optional w)")
            points.append(xyz)
        elif words[0] == "f":
            faces.append(_obj_face(path, k, words[1:], len(points)))
    V = np.array(points, dtype=np.float64).reshape(-1, 3)
    F, split = _polygons(path, faces)
    return V, F, split


def _obj_face(path: Path, line: int, corners: list[str], seen: int) -> np.ndarray:
    """The 0-based vertex indices of one ``f`` statement; ``seen`` vertices read so far."""
    out = []
    for c in corners:
        head = c.split("/", 1)[0]
        try:
            i = int(head)
        except ValueError:
            raise MeshError(f"{path}: line {line}: {c[:20]!r} is not a vertex index") from None
        if i == 0 or i < -seen:
            raise MeshError(f"{path}: line {line}: vertex index {i} names no vertex read so far")
        out.append(i - 1 if i > 0 else seen + i)
    return np.array(out, dtype=np.int64)


def _read_off(path: Path, size: int) -> tuple[np.ndarray, np.ndarray, int]:
    """Points, triangles and the polygons split, of an OFF file of ``size`` bytes (also
    COFF, NOFF: the columns after x y z ignored; faces of any size, their colours
    ignored). Read here rather than by meshio, which refuses faces of mixed sizes and
    loops on some cut files. Raises MeshError naming the line."""
    lines: list[tuple[int, list[str]]] = []  # (line number, words), comments dropped
    with path.open("rb") as fh:
        text = fh.read().decode("ascii", "replace")
    for k, line in enumerate(text.splitlines(), start=1):
        words = line.split("#", 1)[0].split()
        if words:
            lines.append((k, words))
    if not lines or not lines[0][1][0].upper().endswith("OFF"):
        raise MeshError(f"{path}: not an OFF file (it does not start with 'OFF')")
    # the counts follow the keyword (OFF, COFF, NOFF...), on its line or the next ones
    counts, start = lines[0][1][1:], 1
    while len(counts) < 3 and start < len(lines):
        counts += lines[start][1]
        start += 1
    if len(counts) < 3 or not all(c.isdigit() for c in counts[:3]):
        raise MeshError(f"{path}: the OFF file is cut short (no vertex, face and edge counts)")
    n_v, n_f = int(counts[0]), int(counts[1])
    body = lines[start:]
    if 2 * (n_v + n_f) > size or len(body) < n_v + n_f:  # a line is at least 2 bytes
        raise MeshError(
            f"{path}: the OFF file announces {n_v:,} vertices and {n_f:,} faces but holds "
            f"{len(body):,} lines of them"
        )
    V = np.empty((n_v, 3))
    for i, (k, words) in enumerate(body[:n_v]):
        try:
            V[i] = [float(w) for w in words[:3]]
        except ValueError as exc:
            raise MeshError(f"{path}: line {k}: vertex {i} is not 3 numbers") from exc
        if len(words) < 3:
            raise MeshError(f"{path}: line {k}: vertex {i} is not 3 numbers")
    tris, split = [], 0
    for j, (k, words) in enumerate(body[n_v : n_v + n_f]):
        try:
            size_j = int(words[0])
            face = [int(w) for w in words[1 : 1 + size_j]]
        except ValueError as exc:
            raise MeshError(f"{path}: line {k}: face {j} is not a list of vertex indices") from exc
        if size_j < 3 or len(face) != size_j:
            raise MeshError(f"{path}: line {k}: face {j} does not have {size_j} >= 3 indices")
        split += size_j > 3
        tris += [(face[0], face[i], face[i + 1]) for i in range(1, size_j - 1)]
    F = np.array(tris, dtype=np.int64).reshape(-1, 3)
    return V, F, split


def _read_pyvista(path: Path) -> tuple[np.ndarray, np.ndarray, int]:
    import pyvista as pv

    with _quiet():
        data = pv.read(str(path))
        surf = data.extract_surface(algorithm=None) if not isinstance(data, pv.PolyData) else data
        offsets = pv.convert_array(surf.GetPolys().GetOffsetsArray())
        split = int(np.count_nonzero(np.diff(offsets) > 3)) if offsets is not None else 0
        surf = surf.triangulate()
    if surf.n_cells == 0 or surf.n_points == 0:
        return np.asarray(surf.points, dtype=np.float64), np.zeros((0, 3), dtype=np.int64), 0
    faces = np.asarray(surf.faces).reshape(-1, 4)
    faces = faces[faces[:, 0] == 3][:, 1:]
    return np.asarray(surf.points, dtype=np.float64), faces.astype(np.int64), split


def read_mesh(path: str | os.PathLike[str]) -> Mesh:
    """Read a triangle mesh from ``path``.

    Raises:
        MeshError: missing or unreadable file, unknown format, no faces,
            non-finite coordinates or face indices out of range.
    """
    p = Path(path)
    if "\0" in str(p):
        raise MeshError(f"{str(p)!r}: a path may not hold a NUL byte")
    try:
        os.stat(p)
    except FileNotFoundError:
        raise MeshError(f"{p}: no such file") from None
    except OSError as exc:  # a symbolic link loop, a part of the path that is a file
        raise MeshError(f"{p}: cannot read ({exc.strerror})") from None
    if p.is_dir():
        raise MeshError(f"{p}: is a directory, not a mesh file")
    suffix = p.suffix.lower()
    if suffix not in MESH_SUFFIXES:
        raise MeshError(
            f"{p}: unknown mesh format {suffix or '(no suffix)'!r}; use one of "
            + ", ".join(MESH_SUFFIXES)
        )
    size = check_header(p, suffix)
    try:
        if suffix in (".vtk", ".vtp"):
            V, F, split = _read_pyvista(p)
        elif suffix == ".off":
            V, F, split = _read_off(p, size)
        elif suffix == ".ply":
            V, F, split = _read_ply(p)
        elif suffix == ".obj":
            V, F, split = _read_obj(p)
        else:
            V, F, split = _read_meshio(p)
    except MeshError:
        raise
    except SystemExit as exc:  # meshio exits on some unreadable files
        raise MeshError(
            f"{p}: cannot read the mesh (not a valid {suffix[1:].upper()} file)"
        ) from exc
    except Exception as exc:  # any parser failure is a bad file for the user
        detail = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise MeshError(f"{p}: cannot read the mesh ({detail})") from exc
    notes = []
    if split:
        notes.append(f"{p}: {split} polygons of more than 3 sides split into triangles")
    mesh = Mesh(V, F, name=str(p))  # checks the indices before they are used below
    used = np.zeros(mesh.n_vertices, dtype=bool)
    used[mesh.F.ravel()] = True
    if not used.all():
        # a vertex of no face has no place on the other surface (no correspondence):
        # dropped, the faces renumbered
        first = int(np.flatnonzero(~used)[0])
        notes.append(
            f"{p}: {int(np.count_nonzero(~used))} vertices belong to no face (vertex "
            f"{first} is the first); dropped"
        )
        index = np.cumsum(used) - 1
        mesh = Mesh(mesh.V[used], index[mesh.F], name=str(p))
    mesh, said = _oriented(mesh, p)
    return replace(mesh, notes=tuple(notes + said))


def _oriented(mesh: Mesh, p: Path) -> tuple[Mesh, list[str]]:
    """The mesh with every face wound like its neighbours and facing outwards
    (:func:`~embryo_viewer.core.geometry.orientation.orient`), and what was turned."""
    o = orient(mesh.V, mesh.F)
    said = []
    if o.turned:
        said.append(f"{p}: {o.turned} faces were wound against their neighbours; turned")
    if o.inward:
        said.append(f"{p}: the surface faced inwards ({o.flipped_inward} faces); turned outwards")
    if not said:
        return mesh, said
    return Mesh(mesh.V, o.F, name=mesh.name), said


def ply_bytes(V: np.ndarray, F: np.ndarray) -> bytes:
    """Binary little-endian PLY: float64 x, y, z and uchar-counted int32 faces."""
    V = np.ascontiguousarray(V, dtype="<f8")
    F = np.asarray(F, dtype=np.int64)
    header = (
        "ply\nformat binary_little_endian 1.0\ncomment written by embryo-viewer\n"
        f"element vertex {len(V)}\nproperty double x\nproperty double y\nproperty double z\n"
        f"element face {len(F)}\nproperty list uchar int vertex_indices\nend_header\n"
    ).encode("ascii")
    faces = np.empty(len(F), dtype=[("n", "u1"), ("i", "<i4", (3,))])
    faces["n"] = 3
    faces["i"] = F
    return header + V.tobytes() + faces.tobytes()


def write_ply(path: str | os.PathLike[str], V: np.ndarray, F: np.ndarray) -> None:
    """Write V (n, 3) and F (m, 3) as binary PLY at ``path`` atomically."""
    atomic_write_bytes(path, ply_bytes(V, F))
