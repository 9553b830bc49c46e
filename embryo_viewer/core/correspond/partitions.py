"""Partitions: per-face integer labels, sub-meshes and their topology.

A partition used by the method must be a topological disk: one connected
piece, one boundary loop, Euler characteristic 1.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from embryo_viewer.core.geometry.mesh import Mesh, _edge_pieces, _edges_counted

__all__ = [
    "PartitionTopology",
    "partition_topology",
    "smooth_junctions",
    "submesh",
]


def submesh(mesh: Mesh, faces: np.ndarray, name: str | None = None) -> tuple[Mesh, np.ndarray]:
    """The faces selected by ``faces`` (bool mask (m,) or indices) as a new mesh.

    Returns the mesh and the (k,) int64 original index of each of its vertices.
    """
    F = mesh.F[faces]
    used, inverse = np.unique(F, return_inverse=True)
    return Mesh(mesh.V[used], inverse.reshape(-1, 3), name=name or mesh.name), used


@dataclass(frozen=True)
class PartitionTopology:
    """Topology of the faces of one label.

    Attributes:
        faces: number of faces.
        components: connected pieces (by shared edges).
        boundary_loops: closed boundary curves.
        euler: V - E + F of the piece.
    """

    faces: int
    components: int
    boundary_loops: int
    euler: int

    @property
    def is_disk(self) -> bool:
        return self.components == 1 and self.boundary_loops == 1 and self.euler == 1

    def describe(self) -> str:
        if self.is_disk:
            return "a disk"
        parts = []
        if self.components != 1:
            parts.append(f"{self.components} separate pieces")
        if self.boundary_loops != 1:
            parts.append(f"{self.boundary_loops} boundary loops")
        if self.euler != 1:
            parts.append(f"Euler characteristic {self.euler}")
        return ", ".join(parts)


def partition_topology(mesh: Mesh, labels: np.ndarray) -> dict[int, PartitionTopology]:
    """Topology of every label in ``labels`` (m,) int: all labels at once, each as its
    faces alone would have it (a vertex or edge two labels share counts for both)."""
    labels = np.asarray(labels)
    if len(labels) == 0:
        return {}
    ids, lab = np.unique(labels, return_inverse=True)
    lab = lab.astype(np.int64).ravel()
    k, n = len(ids), mesh.n_vertices
    # each label's faces on its own copy of the vertices (label * n + vertex): their
    # vertices, edges and edges of one face are the label's own
    own = mesh.F + (lab * n)[:, None]
    edges, counts = _edges_counted(own)
    n_faces = np.bincount(lab, minlength=k)
    n_verts = np.bincount(np.unique(own) // n, minlength=k)
    euler = n_verts - np.bincount(edges[:, 0] // n, minlength=k) + n_faces
    # boundary loops: the connected pieces of each label's edges of one face
    nodes, piece = _edge_pieces(edges[counts == 1])
    loops = _pieces_per_label(nodes // n, piece, k)
    # connected pieces by shared edges within a label
    adj = mesh.face_neighbours.tocoo()
    same = lab[adj.row] == lab[adj.col]
    within = coo_matrix((np.ones(int(same.sum())), (adj.row[same], adj.col[same])), shape=adj.shape)
    comps = _pieces_per_label(lab, connected_components(within, directed=False)[1], k)
    return {
        int(ids[i]): PartitionTopology(int(n_faces[i]), int(comps[i]), int(loops[i]), int(euler[i]))
        for i in range(k)
    }


def _pieces_per_label(owner: np.ndarray, piece: np.ndarray, k: int) -> np.ndarray:
    """(k,) how many distinct ``piece`` labels the items of each owner 0 .. k-1 have."""
    base = int(piece.max(initial=0)) + 1
    pairs = np.unique(owner.astype(np.int64) * base + piece)
    return np.bincount(pairs // base, minlength=k)


def smooth_junctions(mesh: Mesh, labels: np.ndarray, rounds: int = 20) -> tuple[np.ndarray, int]:
    """Labels (m,) int64 with the *ears* of the junctions given across; and how many moved.

    An ear is a face whose three corners lie on junctions (vertices shared by two or
    more partitions) and two of whose edges are shared with one other partition: it
    sticks out into that partition. At t = 1 its three corners lie on the target's
    junction curve, so it would end flattened onto the curve or turned over. Giving
    it to the partition across removes the corner it sticks out with and fills that
    partition's notch; both stay disks. Faces at a corner of three partitions, and
    faces that join two parts of their partition (one junction edge), are left
    alone. Adjacent ears are moved in different rounds.
    """
    lab = np.asarray(labels, dtype=np.int64).copy()
    F = mesh.F
    A = mesh.face_neighbours.tocoo()
    moved = 0
    corner_lab = np.empty(F.size, dtype=np.int64)
    for _ in range(rounds):
        # a junction vertex has faces of two or more labels around it
        corner_lab[:] = np.repeat(lab, 3)
        vlo = np.full(mesh.n_vertices, np.iinfo(np.int64).max)
        vhi = np.full(mesh.n_vertices, np.iinfo(np.int64).min)
        np.minimum.at(vlo, F.ravel(), corner_lab)
        np.maximum.at(vhi, F.ravel(), corner_lab)
        junction = vlo < vhi
        ear = junction[F].all(axis=1)
        other = lab[A.row] != lab[A.col]
        n_other = np.bincount(A.row[other], minlength=len(F))
        # the partition across: the same on both junction edges when min == max
        big = np.iinfo(np.int64).max
        lo = np.full(len(F), big)
        hi = np.full(len(F), -1)
        np.minimum.at(lo, A.row[other], lab[A.col[other]])
        np.maximum.at(hi, A.row[other], lab[A.col[other]])
        cand = ear & (n_other == 2) & (lo == hi)
        if not cand.any():
            break
        # not two neighbouring ears in one round (they could swap into each other)
        rows, cols = A.row, A.col
        clash = cand[rows] & cand[cols] & (rows > cols)
        cand[rows[clash]] = False
        lab[cand] = lo[cand]
        moved += int(cand.sum())
    return lab, moved
