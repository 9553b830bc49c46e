"""A project's partitions: the labels of both sides and their names, and the checks
that make them usable by the method (one label per face, the same ids on both
sides, every partition a disk)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from embryo_viewer.core.correspond.partitions import (
    PartitionTopology,
    partition_topology,
)
from embryo_viewer.core.geometry.locate import closest_faces
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.errors import InputError

__all__ = [
    "PartitionSpec",
    "PartitionStatus",
    "auto_split",
    "check_label_counts",
    "check_partitions",
    "landmark_partitions",
    "partition_status",
]


@dataclass(eq=False)
class PartitionSpec:
    """Per-face labels of source (m_s,) int64 and target (m_t,) int64, and the names of
    the ids (-1: a face of no partition).

    Mutable: the document's commands paint the label arrays and edit the names in
    place (a brush stroke shows as it is painted), so a build works on a snapshot
    (:meth:`~embryo_viewer.io.project.Project.snapshot`). The morph's spec
    (``Morph.spec``) is the one it was built from, with the source's
    junction ears given across (``ears_moved`` of them; see :func:`smooth_junctions`).
    """

    source: np.ndarray
    target: np.ndarray
    names: dict[int, str] = field(default_factory=dict)
    #: source faces given across a junction by :func:`smooth_junctions` for the morph
    ears_moved: int = 0

    def name(self, pid: int) -> str:
        return self.names.get(pid, str(pid))


def check_label_counts(source: Mesh, target: Mesh, spec: PartitionSpec, where: str = "") -> None:
    """Raise a clear InputError unless each side has one label per face."""
    pre = f"{where}: " if where else ""
    for side, mesh, labels in (("source", source, spec.source), ("target", target, spec.target)):
        if labels.shape != (mesh.n_faces,):
            raise InputError(
                f"{pre}the {side} partitions have {labels.size} labels but the "
                f"{side} mesh has {mesh.n_faces} faces"
            )


def check_partitions(source: Mesh, target: Mesh, spec: PartitionSpec, where: str = "") -> None:
    """Raise a clear InputError unless the partitions are usable.

    Checks: one label per face on each side, the same ids on both sides, and
    every partition a topological disk on both sides.
    """
    pre = f"{where}: " if where else ""
    check_label_counts(source, target, spec, where)
    for side, labels in (("source", spec.source), ("target", spec.target)):
        bad = np.flatnonzero(labels < 0)
        if bad.size:
            raise InputError(
                f"{pre}{bad.size} faces of the {side} have no partition (face {int(bad[0])} is "
                "the first); paint them into a partition"
            )
    ids_s, ids_t = set(np.unique(spec.source).tolist()), set(np.unique(spec.target).tolist())
    for pid in sorted(ids_s ^ ids_t):
        side = "source" if pid in ids_s else "target"
        raise InputError(
            f"{pre}partition {spec.name(pid)!r} is on the {side} only; every "
            "partition needs a counterpart on the other side"
        )
    for side, mesh, labels in (("source", source, spec.source), ("target", target, spec.target)):
        for pid, topo in partition_topology(mesh, labels).items():
            if not topo.is_disk:
                raise InputError(
                    f"{pre}partition {spec.name(pid)!r} on {side} is not a disk: it "
                    f"has {topo.describe()}"
                )


@dataclass(frozen=True)
class PartitionStatus:
    """What one partition id looks like on both sides (None: no face on that side)."""

    pid: int
    source: PartitionTopology | None
    target: PartitionTopology | None

    @property
    def ok(self) -> bool:
        return all(t is not None and t.is_disk for t in (self.source, self.target))

    def describe(self) -> str:
        """ "a disk on both sides", or what is wrong, side by side."""
        if self.ok:
            return "a disk on both sides"
        out = []
        for side, topo in (("source", self.source), ("target", self.target)):
            if topo is None:
                out.append(f"missing on the {side}")
            elif not topo.is_disk:
                out.append(f"{side}: {topo.describe()}")
        return "; ".join(out)


def partition_status(source: Mesh, target: Mesh, spec: PartitionSpec) -> list[PartitionStatus]:
    """Topology of every partition id (named or used) on both sides, sorted by id.

    Faces labelled below 0 are unassigned and belong to no partition.
    """
    top_s = {k: v for k, v in partition_topology(source, spec.source).items() if k >= 0}
    top_t = {k: v for k, v in partition_topology(target, spec.target).items() if k >= 0}
    ids = sorted(set(top_s) | set(top_t) | {k for k in spec.names if k >= 0})
    return [PartitionStatus(i, top_s.get(i), top_t.get(i)) for i in ids]


def auto_split(mesh: Mesh, seed: np.ndarray) -> np.ndarray:
    """Cut a closed surface into two disks: the half of the area nearest ``seed`` (3,)
    along the surface (edge-graph distance), and the rest. Labels (m,) in {0, 1}."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    e = mesh.edges
    w = np.linalg.norm(mesh.V[e[:, 0]] - mesh.V[e[:, 1]], axis=1)
    n = mesh.n_vertices
    g = coo_matrix((np.r_[w, w], (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])), shape=(n, n))
    start = int(np.argmin(np.sum((mesh.V - seed) ** 2, axis=1)))
    dist = dijkstra(g.tocsr(), indices=start)
    fd = dist[mesh.F].mean(axis=1)
    order = np.argsort(fd)
    half = np.searchsorted(np.cumsum(mesh.face_areas[order]), 0.5 * mesh.face_areas.sum())
    labels = np.ones(mesh.n_faces, dtype=np.int64)
    labels[order[: half + 1]] = 0
    return labels


def landmark_partitions(mesh: Mesh, labels: np.ndarray, points: np.ndarray) -> np.ndarray:
    """The partition (p,) int64 of each point (p, 3): the label of the face it snaps to."""
    if len(points) == 0:
        return np.zeros(0, dtype=np.int64)
    # for a point on a vertex or edge shared by two partitions the lowest face index
    # wins on both sides alike, as in a brute-force search
    return labels[closest_faces(mesh.V, mesh.F, points)]
