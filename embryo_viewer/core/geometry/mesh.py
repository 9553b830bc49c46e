"""Triangle meshes as arrays: validation, edges, topology.

A :class:`Mesh` holds ``V`` (n, 3) float64 vertex positions (model units) and
``F`` (m, 3) int64 vertex indices per triangle. Derived quantities (the unique
undirected edge list, face areas, the quality report) are computed once and
cached; the arrays are read-only so the cache stays valid.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from embryo_viewer.errors import MeshError

__all__ = [
    "Mesh",
    "MeshReport",
    "VertexNormals",
    "face_adjacency",
    "unique_edges",
    "vertex_normals",
    "vertices_around",
]


def unique_edges(faces: np.ndarray) -> np.ndarray:
    """Unique undirected edges of triangles ``faces`` (m, 3) -> (e, 2) int64, i < j, sorted."""
    return _edges_counted(faces)[0]


def _edges_counted(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(e, 2) int64 unique undirected edges of ``faces`` (m, 3), i < j, sorted; and (e,)
    the number of faces of each."""
    f = np.asarray(faces, dtype=np.int64)
    if len(f) == 0:
        return np.zeros((0, 2), dtype=np.int64), np.zeros(0, dtype=np.int64)
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    e.sort(axis=1)
    base = int(f.max()) + 1
    # one int64 key per edge sorts like the rows (much faster than unique(axis=0))
    keys, counts = np.unique(e[:, 0] * base + e[:, 1], return_counts=True)
    return np.column_stack([keys // base, keys % base]), counts


def vertices_around(ring, marked: np.ndarray, rings: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(n,) bool: the ``marked`` vertices ((n,) bool) and those within ``rings`` edges
    of them, over the vertex adjacency ``ring`` (:attr:`Mesh.vertex_neighbours`)."""
    x = np.asarray(marked, dtype=np.float64)
    for _ in range(rings):
        x = ring @ x + x
    return x > 0


def edge_adjacency(edges: np.ndarray, n: int):  # type: ignore[no-untyped-def]
    """(n, n) symmetric sparse CSR 0/1 adjacency of the vertices joined by ``edges`` (e, 2)."""
    from scipy.sparse import coo_matrix

    e = np.asarray(edges, dtype=np.int64)
    return coo_matrix(
        (np.ones(2 * len(e)), (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])), shape=(n, n)
    ).tocsr()


class VertexNormals:
    """Area-weighted unit vertex normals of a fixed triangulation, for meshes that move.

    ``VertexNormals(F, n)(V)`` is :func:`vertex_normals` of (V, F); the vertex-face
    incidence is built once (a sparse (n, m) matrix), so each call is a cross product
    and one sparse product (about half the time of the one-off function).
    """

    def __init__(self, F: np.ndarray, n: int) -> None:
        from scipy.sparse import csr_matrix

        self.F = np.asarray(F, dtype=np.int64)
        m = len(self.F)
        self._incidence = csr_matrix(
            (np.ones(3 * m), (self.F.T.ravel(), np.tile(np.arange(m), 3))), shape=(n, m)
        )

    def __call__(self, V: np.ndarray) -> np.ndarray:
        """(n, 3) float64 unit normals (zero where a vertex has no area around it)."""
        F = self.F
        a = V[F[:, 0]]
        e1 = V[F[:, 1]] - a
        e2 = V[F[:, 2]] - a
        fn = np.empty((len(F), 3))
        fn[:, 0] = e1[:, 1] * e2[:, 2] - e1[:, 2] * e2[:, 1]
        fn[:, 1] = e1[:, 2] * e2[:, 0] - e1[:, 0] * e2[:, 2]
        fn[:, 2] = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
        vn = self._incidence @ fn
        norm = np.sqrt(np.einsum("ij,ij->i", vn, vn))[:, None]
        return vn / np.where(norm > 0, norm, 1.0)


def vertex_normals(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Area-weighted unit vertex normals (n, 3) of (V (n, 3), F (m, 3))."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    fn = np.cross(b - a, c - a)
    n = len(V)
    vn = np.empty_like(V)
    for d in range(3):
        w = fn[:, d]
        vn[:, d] = (
            np.bincount(F[:, 0], weights=w, minlength=n)
            + np.bincount(F[:, 1], weights=w, minlength=n)
            + np.bincount(F[:, 2], weights=w, minlength=n)
        )
    norm = np.linalg.norm(vn, axis=1, keepdims=True)
    return vn / np.where(norm > 0, norm, 1.0)


#: coordinates beyond this overflow once squared and summed (lengths, areas, volumes)
MAX_COORDINATE = 1e100


@dataclass(frozen=True)
class MeshReport:
    """Quality of a mesh: counts of problems that do not stop the program.

    Attributes:
        vertices, faces, edges: sizes.
        degenerate_faces: faces with (near) zero area or repeated vertices.
        duplicate_faces: faces on the same three vertices as an earlier face.
        non_manifold_edges: edges shared by more than two faces.
        boundary_edges: edges of exactly one face.
        boundary_loops: number of closed boundary loops.
        components: connected components (by faces).
        euler: V - E + F.
    """

    vertices: int
    faces: int
    edges: int
    degenerate_faces: int
    duplicate_faces: int
    non_manifold_edges: int
    boundary_edges: int
    boundary_loops: int
    components: int
    euler: int

    def warnings(self, name: str = "mesh") -> list[str]:
        """Readable warnings, one per problem found (empty when clean)."""
        out = []
        if self.degenerate_faces:
            out.append(f"{name}: {self.degenerate_faces} degenerate (zero-area) faces")
        if self.duplicate_faces:
            out.append(f"{name}: {self.duplicate_faces} duplicate faces (the same 3 vertices)")
        if self.non_manifold_edges:
            out.append(
                f"{name}: {self.non_manifold_edges} non-manifold edges (shared by > 2 faces)"
            )
        return out


@dataclass(frozen=True, eq=False)
class Mesh:
    """A triangle mesh.

    Attributes:
        V: (n, 3) float64 vertex positions.
        F: (m, 3) int64 triangles, indices into V.
        name: where it came from (a file name), used in messages.

    Raises:
        MeshError: wrong shapes, no vertices or faces, NaN/inf coordinates, or
            a face index out of range (the message names the face).
    """

    V: np.ndarray
    F: np.ndarray
    name: str = "mesh"
    #: what reading the file changed (polygons split, vertices of no face dropped)
    notes: tuple[str, ...] = field(default=(), compare=False)

    def __post_init__(self) -> None:
        v = np.array(self.V, dtype=np.float64, copy=True)
        f = np.array(self.F, copy=True)
        if v.ndim != 2 or v.shape[1] != 3:
            raise MeshError(f"{self.name}: vertices must be an (n, 3) array, got {v.shape}")
        if f.size == 0 or v.shape[0] == 0:
            raise MeshError(f"{self.name}: empty mesh ({v.shape[0]} vertices, {f.size // 3} faces)")
        if f.ndim != 2 or f.shape[1] != 3:
            raise MeshError(f"{self.name}: faces must be an (m, 3) array, got {f.shape}")
        if not np.issubdtype(f.dtype, np.integer):
            if not np.all(np.equal(np.mod(f, 1), 0)):
                raise MeshError(f"{self.name}: face indices must be integers")
        f = f.astype(np.int64)
        bad = np.flatnonzero(~np.isfinite(v).all(axis=1))
        if bad.size:
            raise MeshError(
                f"{self.name}: vertex {bad[0]} has a non-finite coordinate "
                f"({bad.size} such vertices)"
            )
        big = np.flatnonzero((np.abs(v) > MAX_COORDINATE).any(axis=1))
        if big.size:
            raise MeshError(
                f"{self.name}: vertex {big[0]} has a coordinate of "
                f"{float(np.abs(v[big[0]]).max()):.3g}, too large to measure with "
                f"({big.size} such vertices)"
            )
        out = np.flatnonzero(((f < 0) | (f >= v.shape[0])).any(axis=1))
        if out.size:
            row = f[out[0]]
            missing = int(row[(row < 0) | (row >= v.shape[0])][0])
            raise MeshError(
                f"{self.name}: face {out[0]} refers to vertex {missing}, but the mesh has "
                f"vertices 0 to {v.shape[0] - 1} ({out.size} faces out of range)"
            )
        v.setflags(write=False)
        f.setflags(write=False)
        object.__setattr__(self, "V", v)
        object.__setattr__(self, "F", f)

    @property
    def n_vertices(self) -> int:
        return int(self.V.shape[0])

    @property
    def n_faces(self) -> int:
        return int(self.F.shape[0])

    @cached_property
    def edges(self) -> np.ndarray:
        """(e, 2) int64 unique undirected edges, i < j."""
        e = self._edge_counts[0]  # the boundary's count comes with them
        e.setflags(write=False)
        return e

    @cached_property
    def mean_edge_length(self) -> float:
        """The mean length of the edges (model units)."""
        e = self.edges
        return float(np.linalg.norm(self.V[e[:, 0]] - self.V[e[:, 1]], axis=1).mean())

    @cached_property
    def face_areas(self) -> np.ndarray:
        """(m,) float64 triangle areas."""
        a, b, c = (self.V[self.F[:, i]] for i in range(3))
        return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)

    @cached_property
    def bbox_diagonal(self) -> float:
        """Length of the bounding-box diagonal (model units)."""
        return float(np.linalg.norm(self.V.max(axis=0) - self.V.min(axis=0)))

    @cached_property
    def greatest_extent(self) -> float:
        """The longest side of the bounding box (model units): what true size makes a
        stage's crown-rump length (:meth:`~embryo_viewer.io.chain.Chain.mm_per_unit`)."""
        return float(np.ptp(self.V, axis=0).max())

    @cached_property
    def face_centroids(self) -> np.ndarray:
        """(m, 3) float64 triangle centroids."""
        return self.V[self.F].mean(axis=1)

    @cached_property
    def face_neighbours(self):  # type: ignore[no-untyped-def]
        """(m, m) symmetric sparse CSR adjacency of faces that share an edge."""
        a = face_adjacency(self.F)
        return (a + a.T).tocsr()

    @cached_property
    def vertex_neighbours(self):  # type: ignore[no-untyped-def]
        """(n, n) symmetric sparse CSR 0/1 adjacency of vertices that share an edge."""
        return edge_adjacency(self.edges, self.n_vertices)

    def same_connectivity(self, other: Mesh) -> bool:
        """True when ``other`` has the same vertex count and the same faces."""
        return self.n_vertices == other.n_vertices and np.array_equal(self.F, other.F)

    @cached_property
    def _edge_counts(self) -> tuple[np.ndarray, np.ndarray]:
        """(e, 2) int64 unique edges (i < j) and (e,) the number of faces of each."""
        return _edges_counted(self.F)

    @cached_property
    def boundary_vertices(self) -> np.ndarray:
        """(b,) int64 sorted vertices on an edge of exactly one face."""
        uniq, counts = self._edge_counts
        return np.unique(uniq[counts == 1])

    def warnings(self) -> list[str]:
        """One line per thing to know about this mesh: what reading it changed
        (:attr:`notes`) and the problems :attr:`report` counts (degenerate, duplicate
        faces, non-manifold edges). Empty for a clean mesh."""
        return [*self.notes, *self.report.warnings(self.name)]

    @cached_property
    def report(self) -> MeshReport:
        """Counts of degenerate faces, non-manifold and boundary edges, topology."""
        f = self.F
        uniq, counts = self._edge_counts
        repeated = (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])
        tiny = self.face_areas <= 1e-14 * max(self.bbox_diagonal, 1e-300) ** 2
        boundary = uniq[counts == 1]
        return MeshReport(
            vertices=self.n_vertices,
            faces=self.n_faces,
            edges=len(uniq),
            degenerate_faces=int(np.count_nonzero(repeated | tiny)),
            duplicate_faces=int(len(f) - len(np.unique(np.sort(f, axis=1), axis=0))),
            non_manifold_edges=int(np.count_nonzero(counts > 2)),
            boundary_edges=len(boundary),
            boundary_loops=_count_loops(boundary),
            components=_count_components(f, self.n_vertices),
            euler=int(len(np.unique(f)) - len(uniq) + len(f)),
        )


def _count_components(faces: np.ndarray, n: int) -> int:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    rows = np.concatenate([faces[:, 0], faces[:, 1], faces[:, 2]])
    cols = np.concatenate([faces[:, 1], faces[:, 2], faces[:, 0]])
    graph = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    used = np.unique(faces)
    _, labels = connected_components(graph, directed=False)
    return len(np.unique(labels[used]))


def _count_loops(boundary: np.ndarray) -> int:
    """Connected components of the boundary-edge graph (each a loop on a manifold)."""
    return int(len(np.unique(_edge_pieces(boundary)[1])))


def _edge_pieces(edges: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The (v,) sorted vertices of ``edges`` (e, 2) and (v,) the connected piece of the
    edge graph each is in."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    verts, local = np.unique(edges, return_inverse=True)
    local = local.reshape(-1, 2)
    graph = coo_matrix(
        (np.ones(len(local)), (local[:, 0], local[:, 1])), shape=(len(verts), len(verts))
    )
    return verts, connected_components(graph, directed=False)[1]


def face_adjacency(F: np.ndarray):  # type: ignore[no-untyped-def]
    """(m, m) sparse COO adjacency of faces that share an edge (each pair once)."""
    from scipy.sparse import coo_matrix

    m = len(F)
    e = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    e.sort(axis=1)
    face = np.tile(np.arange(m), 3)
    order = np.lexsort((e[:, 1], e[:, 0]))
    e, face = e[order], face[order]
    same = np.all(e[1:] == e[:-1], axis=1)
    a, b = face[:-1][same], face[1:][same]
    return coo_matrix((np.ones(len(a)), (a, b)), shape=(m, m))
