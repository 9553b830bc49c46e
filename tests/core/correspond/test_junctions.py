"""Matching partition boundaries: corners to corners, shared borders to one target curve,
so the averaged junctions of W(1) lie on the target surface."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from embryo_viewer.core.correspond.junctions import OUTSIDE, match_boundaries, partition_loop
from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.evaluate.quality import morph_quality, path_triangles
from embryo_viewer.core.geometry.closest import closest_points
from embryo_viewer.core.morph.partitioned import build_partitioned_morphs
from embryo_viewer.io.project import load_project
from tests.shapes import grid, tube, tube_labels, tube_pair


def test_partition_loop_neighbours() -> None:
    src, _ = tube_pair()
    lab = tube_labels(src)
    loop, nbr = partition_loop(src, lab, 2)
    assert set(nbr.tolist()) == {0, 1, 3}
    assert len(set(loop.tolist())) == len(loop)
    cut = tube(12, 16)  # an open tube cut lengthwise is a disk whose border is all outside
    lab = (cut.face_centroids[:, 0] < 0).astype(np.int64)
    loop, nbr = partition_loop(cut, lab, 0)
    assert set(nbr.tolist()) == {1, OUTSIDE}


def test_corners_go_to_corners_and_borders_to_the_same_target_points() -> None:
    src, dst = tube_pair()
    ls, lt = tube_labels(src), tube_labels(dst)
    targets: dict[int, dict[int, np.ndarray]] = {}
    for pid in range(4):
        match = match_boundaries(src, dst, ls, lt, pid)
        assert match is not None and match.corners >= 2
        s_loop, s_nbr = partition_loop(src, ls, pid)
        t_loop, t_nbr = partition_loop(dst, lt, pid)
        a = dst.V[t_loop[match.pos]]
        b = dst.V[t_loop[(match.pos + 1) % len(t_loop)]]
        pts = (1 - match.lam)[:, None] * a + match.lam[:, None] * b
        targets[pid] = dict(zip(s_loop.tolist(), pts, strict=True))
        # a corner of the source (the neighbour changes there) lands on a target corner
        corners = np.flatnonzero(s_nbr != np.roll(s_nbr, 1))
        t_corners = t_loop[np.flatnonzero(t_nbr != np.roll(t_nbr, 1))]
        for i in corners:
            assert np.min(np.linalg.norm(dst.V[t_corners] - pts[i], axis=1)) == 0.0
        # every boundary point lies on the target's boundary of the same partition
        assert np.all(np.isin(t_loop[match.pos], t_loop))
        # and goes round in order
        order = match.pos + match.lam
        assert np.count_nonzero(np.diff(order) < 0) <= 1  # one wrap-around at most
    # a vertex on the border of two partitions goes to the same point from both
    shared = 0
    for p in range(4):
        for q in range(p + 1, 4):
            for v in set(targets[p]) & set(targets[q]):
                np.testing.assert_allclose(targets[p][v], targets[q][v], atol=1e-12)
                shared += 1
    assert shared > 20
    assert OUTSIDE not in partition_loop(src, ls, 0)[1]


def test_w1_lies_on_the_target_at_the_junctions_too() -> None:
    src, dst = tube_pair()
    idx = [0, 5, 40, 77, 120, 150, 181, 100]
    lm_s = src.V[idx]
    lm_t = closest_points(dst.V, dst.F, lm_s)[0]
    spec = PartitionSpec(tube_labels(src), tube_labels(dst), {0: "bottom", 1: "top"})
    morphs = build_partitioned_morphs(src, dst, lm_s, lm_t, spec=spec)
    for morph in morphs.values():
        q = morph_quality(src, dst, morph.evaluate)
        assert q.max_distance_to_target <= 1e-9
        assert q.flipped_faces == 0
        assert q.hausdorff_target_to_result < 0.02
    assert np.count_nonzero(morphs["proposed"].counts > 1) > 20  # there are junctions


def test_flips_are_tracked_along_the_path() -> None:
    m = tube(6, 8)

    def rotate(t: float) -> np.ndarray:  # half a turn: a smooth motion flips nothing
        a = np.pi * t
        R = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
        return m.V @ R.T

    worst, qmin, flipped = path_triangles(rotate, m.F, 100)
    assert worst == 0 and not flipped.any() and qmin > 0.1



    g = grid(4)  # a flat grid in z = 0, spacing 0.25
    centre = int(np.argmin(np.linalg.norm(g.V - [0.5, 0.5, 0], axis=1)))

    def push(t: float) -> np.ndarray:  # the centre vertex slides over its neighbours
        P = np.array(g.V)
        P[centre, 0] += 0.4 * t
        return P

    worst, qmin, flipped = path_triangles(push, g.F, 100)
    a, b, c = (push(1.0)[g.F[:, i]] for i in range(3))
    upside_down = np.cross(b - a, c - a)[:, 2] < 0  # in a plane: flipped is facing down
    assert flipped.any()
    np.testing.assert_array_equal(flipped, upside_down)
    assert worst >= int(upside_down.sum()) and qmin < 0.05


def test_the_boundary_match_keeps_the_midline_of_the_bundled_series_on_its_midline() -> None:
    """The bundled bodies are mirror images about x = 0 at every stage; the boundaries
    of head and ventral trunk cross the midline under the chin and on the back. A
    point of a source boundary on the midline goes to the target's midline: its
    staircase of mesh edges does not pull it aside (by arc length of the raw edges it
    went up to 0.12 aside, a sixth of the head's width; see boundary_arc_lengths)."""
    series = Path(__file__).resolve().parents[3] / "resources" / "embryo"
    worst = 0.0
    for stage in range(13, 23):
        p = load_project(series / f"stage{stage}_{stage + 1}.evp.json")
        assert p.partitions is not None
        ls, lt = p.partitions.source, p.partitions.target
        for pid in (0, 2):  # the head, the ventral trunk
            match = match_boundaries(p.source, p.target, ls, lt, pid)
            assert match is not None
            s_loop, _ = partition_loop(p.source, ls, pid)
            t_loop, _ = partition_loop(p.target, lt, pid)
            a = p.target.V[t_loop[match.pos]]
            b = p.target.V[t_loop[(match.pos + 1) % len(t_loop)]]
            image = (1 - match.lam)[:, None] * a + match.lam[:, None] * b
            on_midline = np.abs(p.source.V[s_loop, 0]) < 0.01
            assert on_midline.any()
            worst = max(worst, float(np.abs(image[on_midline, 0]).max()))
    assert worst < 0.035
