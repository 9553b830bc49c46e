"""Where partitions meet: matching the boundaries of source and target partitions.

A partition's boundary loop is cut into *segments* at its *corners*, the
vertices where the partition on the other side changes (a segment borders one
neighbour partition, or the open edge of the mesh, :data:`OUTSIDE`). A source
segment and a target segment correspond when they belong to the same partition,
border the same neighbour and run between the same neighbours before and
after. Corners then map to corners, and each segment maps onto its counterpart
by arc length.

This makes the junctions consistent: a vertex on the border of partitions A
and B is sent to the same target point by A's map and by B's, on the target's
A|B border, so the averaged junction lands on the target surface. A loop with
no corner (a partition that borders one neighbour only, or the open edge) starts
at the target boundary vertex nearest the W'-moved first source vertex.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from embryo_viewer.core.correspond.harmonic import boundary_arc_lengths, boundary_loop
from embryo_viewer.core.correspond.partitions import submesh
from embryo_viewer.core.geometry.mesh import Mesh

__all__ = [
    "OUTSIDE",
    "BoundaryMatch",
    "JunctionPiece",
    "junction_mean",
    "match_boundaries",
    "partition_loop",
]

#: the neighbour "label" of a boundary edge on the open edge of the mesh
OUTSIDE = -2


@dataclass(frozen=True)
class BoundaryMatch:
    """Where each vertex of a source partition's boundary goes on the target's.

    Both loops are those of :func:`~embryo_viewer.core.correspond.harmonic.boundary_loop`
    on the partitions' sub-meshes (local vertex ids, same order). Source loop
    vertex ``i`` goes to ``(1 - lam[i]) * T[loop_t[pos[i]]] + lam[i] *
    T[loop_t[pos[i] + 1]]`` (the target loop edge ``pos[i]``).

    Attributes:
        pos: (k,) int64 target loop edge of each source loop vertex.
        lam: (k,) float64 position along that edge, in [0, 1].
        corners: number of corners matched (0 for a loop without corners).
    """

    pos: np.ndarray
    lam: np.ndarray
    corners: int


def partition_loop(mesh: Mesh, labels: np.ndarray, pid: int) -> tuple[np.ndarray, np.ndarray]:
    """The boundary loop of partition ``pid``: (k,) global vertex ids in the order of
    :func:`boundary_loop` on its sub-mesh, and the (k,) neighbour label across each
    loop edge ``loop[i] -> loop[i + 1]`` (:data:`OUTSIDE` on the open edge)."""
    sub, verts = submesh(mesh, labels == pid)
    loop = verts[boundary_loop(sub.F)]
    return loop, _neighbours(mesh, labels, pid, loop)


def _neighbours(mesh: Mesh, labels: np.ndarray, pid: int, loop: np.ndarray) -> np.ndarray:
    F = mesh.F
    n = mesh.n_vertices
    e = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    e.sort(axis=1)
    key = e[:, 0] * n + e[:, 1]
    face = np.tile(np.arange(len(F)), 3)
    order = np.argsort(key, kind="stable")
    key, face = key[order], face[order]
    a, b = loop, np.roll(loop, -1)
    k = np.minimum(a, b) * n + np.maximum(a, b)
    pos = np.searchsorted(key, k)
    f1 = face[pos]
    has2 = (pos + 1 < len(key)) & (key[np.minimum(pos + 1, len(key) - 1)] == k)
    f2 = np.where(has2, face[np.minimum(pos + 1, len(key) - 1)], -1)
    other = np.where(labels[f1] == pid, f2, f1)
    return np.where(other >= 0, labels[np.maximum(other, 0)], OUTSIDE).astype(np.int64)


def _segments(nbr: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Start edges (s,) of the segments of a loop and the neighbour of each (s,)."""
    starts = np.flatnonzero(nbr != np.roll(nbr, 1))
    if len(starts) == 0:
        return np.zeros(0, dtype=np.int64), nbr[:1]
    return starts, nbr[starts]


def _keys(nbrs: np.ndarray) -> list[tuple[int, int, int]]:
    s = len(nbrs)
    return [(int(nbrs[i]), int(nbrs[i - 1]), int(nbrs[(i + 1) % s])) for i in range(s)]


def _arc(V: np.ndarray, verts: np.ndarray) -> np.ndarray:
    """Normalised cumulative arc length (m,) along the polyline ``verts``, 0 to 1, of the
    curve it follows (:func:`~embryo_viewer.core.correspond.harmonic.boundary_arc_lengths`)."""
    seg = boundary_arc_lengths(V[verts], closed=False)
    c = np.concatenate([[0.0], np.cumsum(seg)])
    return c / c[-1] if c[-1] > 0 else np.linspace(0.0, 1.0, len(verts))


def _map_polyline(
    s_V: np.ndarray, s_verts: np.ndarray, t_V: np.ndarray, t_verts: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """For each vertex of the source polyline, (edge index into t_verts, lam) by arc
    length; the first and last vertices go exactly to the target's ends."""
    ss, st = _arc(s_V, s_verts), _arc(t_V, t_verts)
    idx = np.clip(np.searchsorted(st, ss, side="right") - 1, 0, len(t_verts) - 2)
    span = st[idx + 1] - st[idx]
    lam = np.clip((ss - st[idx]) / np.where(span > 0, span, 1.0), 0.0, 1.0)
    lam[0], idx[0] = 0.0, 0
    lam[-1], idx[-1] = 1.0, len(t_verts) - 2
    return idx, lam


def match_boundaries(
    source: Mesh,
    target: Mesh,
    source_labels: np.ndarray,
    target_labels: np.ndarray,
    pid: int,
    moved_source: np.ndarray | None = None,
) -> BoundaryMatch | None:
    """Match the boundary of partition ``pid`` on the source to its boundary on the target.

    Args:
        moved_source: (n_s, 3) source vertices after W' (only used to start a loop
            without corners; default: the source positions).

    Returns None when the segments do not correspond (a different number of corners,
    or neighbours in another order): the caller then aligns the whole loop by arc
    length.
    """
    s_loop, s_nbr = partition_loop(source, source_labels, pid)
    t_loop, t_nbr = partition_loop(target, target_labels, pid)
    s_starts, s_n = _segments(s_nbr)
    t_starts, t_n = _segments(t_nbr)
    k_s, k_t = len(s_loop), len(t_loop)
    pos = np.zeros(k_s, dtype=np.int64)
    lam = np.zeros(k_s)
    if len(s_starts) == 0 or len(t_starts) == 0:
        if len(s_starts) != len(t_starts) or int(s_n[0]) != int(t_n[0]):
            return None
        moved = source.V if moved_source is None else moved_source
        first = moved[s_loop[0]]
        r = int(np.argmin(np.linalg.norm(target.V[t_loop] - first, axis=1)))
        s_path = np.r_[s_loop, s_loop[:1]]
        t_order = np.r_[np.arange(r, k_t), np.arange(0, r + 1)]  # loop positions from r round
        idx, lam_all = _map_polyline(source.V, s_path, target.V, t_loop[t_order])
        pos[:] = t_order[idx[:-1]]
        lam[:] = lam_all[:-1]
        return BoundaryMatch(pos, lam, 0)
    keys_s, keys_t = _keys(s_n), _keys(t_n)
    if len(keys_s) != len(keys_t):
        return None
    m = len(keys_s)
    shifts = [r for r in range(m) if all(keys_s[i] == keys_t[(i + r) % m] for i in range(m))]
    if not shifts:
        return None
    # several shifts fit when the neighbours repeat round the loop (a strip between two
    # open ends borders the same partition twice): the corners nearest after W' decide
    moved = source.V if moved_source is None else moved_source
    s_c = moved[s_loop[s_starts]]
    t_c = target.V[t_loop[t_starts]]
    r = min(shifts, key=lambda k: float(np.sum((s_c - np.roll(t_c, -k, axis=0)) ** 2)))
    for i in range(m):
        a, b = int(s_starts[i]), int(s_starts[(i + 1) % m])
        c, d = int(t_starts[(i + r) % m]), int(t_starts[(i + r + 1) % m])
        s_pos = np.arange(a, b + (k_s if b <= a else 0) + 1) % k_s  # segment incl. both corners
        t_pos = np.arange(c, d + (k_t if d <= c else 0) + 1) % k_t
        idx, lam_seg = _map_polyline(source.V, s_loop[s_pos], target.V, t_loop[t_pos])
        # the last vertex is the next segment's first corner: written there
        pos[s_pos[:-1]] = t_pos[idx[:-1]]
        lam[s_pos[:-1]] = lam_seg[:-1]
    return BoundaryMatch(pos, lam, m)


class JunctionPiece(Protocol):
    """A partition's part of a morph: its id and its source vertices (k,) int64."""

    pid: int
    verts: np.ndarray


def junction_mean(
    n: int, pieces: Sequence[JunctionPiece], H: dict[int, np.ndarray]
) -> tuple[np.ndarray, np.ndarray]:
    """(n, 3) H of every one of the n source vertices, a junction vertex's the mean of
    its partitions' (``H``: each piece's, by partition id); and (n,) how many
    partitions each vertex is in."""
    out = np.zeros((n, 3))
    count = np.zeros(n)
    for p in pieces:
        out[p.verts] += H[p.pid]
        count[p.verts] += 1
    return out / count[:, None], count
