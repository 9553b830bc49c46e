"""The live partition check: topology per partition on both sides, unassigned faces."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.core.correspond.partition_spec import (
    PartitionSpec,
    check_partitions,
    partition_status,
)
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.errors import InputError
from tests.shapes import grid


def test_status_names_each_problem() -> None:
    m = grid(10)
    c = m.face_centroids
    labels = np.zeros(m.n_faces, dtype=np.int64)
    ring = (np.abs(c[:, 0] - 0.5) < 0.3) & (np.abs(c[:, 1] - 0.5) < 0.3)
    hole = (np.abs(c[:, 0] - 0.5) < 0.1) & (np.abs(c[:, 1] - 0.5) < 0.1)
    labels[ring & ~hole] = 1  # an annulus: two boundary loops
    labels[hole] = 2
    spec = PartitionSpec(labels, np.where(labels == 2, 0, labels), {0: "outer", 3: "empty"})
    status = {s.pid: s for s in partition_status(m, m, spec)}
    assert status[2].source is not None and status[2].source.is_disk
    assert status[2].target is None and "missing on the target" in status[2].describe()
    assert "2 boundary loops" in status[1].describe() and not status[1].ok
    assert status[3].source is None and status[3].target is None  # named, no faces yet
    disk = PartitionSpec(np.zeros(m.n_faces, dtype=np.int64), np.zeros(m.n_faces, dtype=np.int64))
    assert [s.describe() for s in partition_status(m, m, disk)] == ["a disk on both sides"]


def test_unassigned_faces_are_an_error_naming_the_side() -> None:
    m: Mesh = grid(4)
    labels = np.zeros(m.n_faces, dtype=np.int64)
    labels[5] = -1
    with pytest.raises(InputError, match="1 faces of the target have no partition.*face 5"):
        check_partitions(m, m, PartitionSpec(np.zeros(m.n_faces, dtype=np.int64), labels))


def test_all_labels_at_once_agree_with_each_partition_on_its_own() -> None:
    """partition_topology counts every label in one pass; each must be what the
    label's faces alone give: their own mesh's boundary loops and Euler
    characteristic, and their pieces by shared edges."""
    from scipy.sparse.csgraph import connected_components

    from embryo_viewer.core.correspond.partitions import partition_topology, submesh

    m = grid(12)
    c = m.face_centroids
    rng = np.random.default_rng(3)
    labelings = [
        rng.integers(-1, 4, m.n_faces),  # scattered: many pieces, holes, pinches
        (np.floor(c[:, 0] * 5) % 2).astype(np.int64),  # stripes: several pieces a label
        np.where(np.hypot(c[:, 0] - 0.5, c[:, 1] - 0.5) < 0.25, 7, 2),  # a disk, an annulus
    ]
    for labels in labelings:
        got = partition_topology(m, labels)
        assert sorted(got) == sorted(np.unique(labels).tolist())
        for lab, topo in got.items():
            mask = labels == lab
            own, _ = submesh(m, mask)
            idx = np.flatnonzero(mask)
            pieces = connected_components(m.face_neighbours[idx][:, idx], directed=False)[0]
            assert (topo.faces, topo.components) == (int(mask.sum()), pieces)
            report = own.report
            assert (topo.boundary_loops, topo.euler) == (report.boundary_loops, report.euler)
    assert got[7].is_disk and got[2].boundary_loops == 2
