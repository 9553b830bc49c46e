"""The orientation of a triangle mesh: every face wound like its neighbours, and the
whole facing outwards.

Two faces that share an edge agree when they run along it in opposite directions.
:func:`orient` turns the faces that disagree with the first face of their connected
piece (a breadth-first walk over the edges shared by exactly two faces), then turns a
whole piece over when it faces inwards: when its signed volume is negative, the
volume of an open piece taken with its boundary loops closed by a cone from the mean
of its boundary vertices (so that an open limb bud is judged like a closed one).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import breadth_first_order, connected_components

__all__ = ["Orientation", "orient"]


@dataclass(frozen=True)
class Orientation:
    """The faces ``F`` (m, 3) int64 oriented; ``turned`` faces that disagreed with their
    piece, ``inward`` pieces turned over whole (their faces in ``flipped_inward``)."""

    F: np.ndarray
    turned: int
    inward: int
    flipped_inward: int


def _face_pairs(F: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pairs of faces (a, b) that share an edge held by exactly two faces, and
    whether they run along it in the same direction (disagree)."""
    m = len(F)
    tail = F.reshape(-1)
    head = F[:, [1, 2, 0]].reshape(-1)
    face = np.repeat(np.arange(m), 3)
    lo, hi = np.minimum(tail, head), np.maximum(tail, head)
    order = np.lexsort((hi, lo))
    lo, hi, face, forward = lo[order], hi[order], face[order], (tail < head)[order]
    same = (lo[1:] == lo[:-1]) & (hi[1:] == hi[:-1])
    start = np.flatnonzero(same)
    # an edge of exactly two faces: the pair is not part of a run of three or more
    before = np.r_[False, same[:-1]][start]
    after = np.r_[same[1:], False][start]
    two = start[~before & ~after]
    return face[two], face[two + 1], forward[two] == forward[two + 1]


def _signed_volume(V: np.ndarray, F: np.ndarray) -> float:
    """Six times the volume F encloses, open loops closed by a cone from the mean of
    the boundary vertices (the vertices' mean when there are none)."""
    tail, head = F.reshape(-1), F[:, [1, 2, 0]].reshape(-1)
    key = np.minimum(tail, head) * (len(V) + 1) + np.maximum(tail, head)
    _, inverse, counts = np.unique(key, return_inverse=True, return_counts=True)
    boundary = counts[inverse] == 1
    used = np.unique(np.r_[tail[boundary], head[boundary]]) if boundary.any() else np.unique(F)
    P = V - V[used].mean(axis=0)
    a, b, c = P[F[:, 0]], P[F[:, 1]], P[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum())


#: pieces of fewer faces are not judged inward or outward (no volume to speak of)
MIN_PIECE = 4


def _flips(
    graph: sp.csr_matrix, piece: np.ndarray, a: np.ndarray, b: np.ndarray, disagree: np.ndarray
) -> np.ndarray:
    """(m,) bool: the faces to turn so that each agrees with the first face of its
    piece, walked breadth first over the face pairs (a, b) that share an edge."""
    m = graph.shape[0]
    key = np.minimum(a, b) * m + np.maximum(a, b)
    order_key = np.argsort(key)
    sorted_key, sorted_flag = key[order_key], disagree[order_key]
    flip = np.zeros(m, dtype=bool)
    for seed in np.unique(piece, return_index=True)[1]:
        order, pred = breadth_first_order(graph, seed, directed=False)
        child = order[1:].astype(np.int64)  # (scipy's are int32: the keys need more)
        parent = pred[child].astype(np.int64)
        k = np.minimum(parent, child) * m + np.maximum(parent, child)
        step = sorted_flag[np.searchsorted(sorted_key, k)].tolist()
        flips = flip.tolist()
        for f, p, d in zip(child.tolist(), parent.tolist(), step, strict=True):
            flips[f] = flips[p] ^ d  # a parent comes before its children
        flip = np.array(flips, dtype=bool)
    return flip


def orient(V: np.ndarray, F: np.ndarray) -> Orientation:
    """``F`` (m, 3) of the vertices ``V`` (n, 3) float64 oriented (see the module)."""
    F = np.asarray(F, dtype=np.int64).reshape(-1, 3)
    m = len(F)
    if m == 0:
        return Orientation(F, 0, 0, 0)
    a, b, disagree = _face_pairs(F)
    graph = sp.coo_matrix((np.ones(len(a)), (a, b)), shape=(m, m)).tocsr()
    graph = graph + graph.T
    n_pieces, piece = connected_components(graph, directed=False)
    flip = _flips(graph, piece, a, b, disagree) if disagree.any() else np.zeros(m, dtype=bool)
    turned = int(np.count_nonzero(flip))
    out = np.where(flip[:, None], F[:, ::-1], F)
    inward = 0
    flipped_inward = 0
    sizes = np.bincount(piece, minlength=n_pieces)
    for k in np.flatnonzero(sizes >= MIN_PIECE):
        mine = piece == k
        if _signed_volume(V, out[mine]) < 0:
            out[mine] = out[mine][:, ::-1]
            inward += 1
            flipped_inward += int(np.count_nonzero(mine))
    return Orientation(out, turned, inward, flipped_inward)
