"""Spread disk maps (no crowded region, never folded) and the correspondence built on them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.core.correspond.correspondence import harmonic_correspondence
from embryo_viewer.core.correspond.harmonic import (
    DiskMap,
    boundary_loop,
    circle_by_arc_length,
    signed_areas_2d,
)
from embryo_viewer.core.correspond.partitions import partition_topology, smooth_junctions
from embryo_viewer.core.correspond.spread import spread_disk_map
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.io.meshes import read_mesh
from tests.shapes import disk_patch, random_interior, tube

SERIES = Path(__file__).resolve().parents[3] / "resources" / "embryo"


def _low_density(log_rho: np.ndarray, area: np.ndarray) -> float:
    """The log density below which 1% of the surface area lies."""
    order = np.argsort(log_rho)
    share = area[order] / area.sum()
    return float(log_rho[order][np.searchsorted(np.cumsum(share), 0.01)])


def test_the_limb_is_crowded_by_the_harmonic_map_and_spread_without_folds() -> None:
    limb = read_mesh(SERIES / "limb23.ply")
    loop = boundary_loop(limb.F)
    circle = circle_by_arc_length(limb.V, loop)
    harmonic = DiskMap.fold_free(limb)[1]
    area = limb.face_areas
    uv = np.maximum(signed_areas_2d(harmonic, limb.F), 1e-300)
    log_rho = np.log(uv / uv.sum()) - np.log(area / area.sum())
    assert _low_density(log_rho, area) < -15  # the hand: 1e-7 of its share and less
    spread = spread_disk_map(limb, loop, circle)
    assert spread.rounds > 0
    assert not (signed_areas_2d(spread.U, limb.F) <= 0).any()
    np.testing.assert_array_equal(spread.U[loop], circle)
    assert _low_density(spread.log_density, area) > -3.5
    # the smoothing returned is the one the map minimises: L U = 0 inside
    inner = np.setdiff1d(np.arange(limb.n_vertices), loop)
    assert np.abs((spread.L @ spread.U)[inner]).max() < 1e-8 * np.abs(spread.L.data).max()


def test_an_uncrowded_flat_patch_keeps_its_harmonic_map() -> None:
    m = disk_patch(48, random_interior(200, 7))
    loop = boundary_loop(m.F)
    spread = spread_disk_map(m, loop, m.V[loop, :2])
    assert spread.rounds == 0
    np.testing.assert_allclose(spread.U, m.V[:, :2], atol=1e-10)


@pytest.mark.slow
def test_the_limb_correspondence_covers_the_digits() -> None:
    """Stage-18 limb (a hand plate) onto stage 23 (five digits): every target point is
    near W(1) (within 1.5% of the diagonal; a digit is about 10% long), which a
    harmonic-map correspondence missed by a digit's length. The reach of the mending
    brings the last of it within 1% (tests/core/evaluate/test_bundled_quality.py)."""
    from embryo_viewer.core.geometry.locate import closest_points_fast
    from embryo_viewer.io.project import load_project

    p = load_project(SERIES / "limb_18_23.evp.json")
    src, dst = p.landmark_arrays()
    from embryo_viewer.core.warp.fit import fit_landmarks

    fit = fit_landmarks(src, dst, p.landmark_names)
    moved = Mesh(fit.deformation.apply(p.source.V, 1.0), p.source.F)
    corr = harmonic_correspondence(moved, p.target, fit.deformation.apply(src, 1.0), dst)
    assert corr.folds == 0
    assert not (signed_areas_2d(corr.source_uv, p.source.F) <= 0).any()
    _, d = closest_points_fast(corr.H, p.source.F, p.target.V)
    assert d.max() < 0.015 * p.target.bbox_diagonal


def _zigzag_pair() -> tuple[Mesh, np.ndarray]:
    """A fine open tube split lengthwise along a wavy line by face centroids: the
    junction zigzags through the triangles, with ears."""


    m = tube(40, 48)
    c = m.face_centroids
    lab = (c[:, 0] + 0.08 * np.sin(9.0 * c[:, 1]) < 0.0).astype(np.int64)
    return m, lab


def test_junction_ears_are_given_across_and_partitions_stay_disks() -> None:
    m, lab = _zigzag_pair()
    pairs = np.unique(np.column_stack([m.F.ravel(), np.repeat(lab, 3)]), axis=0)
    junction = np.bincount(pairs[:, 0], minlength=m.n_vertices) > 1
    ears_before = int(junction[m.F].all(axis=1).sum())
    new, moved = smooth_junctions(m, lab)
    assert moved > 0
    pairs = np.unique(np.column_stack([m.F.ravel(), np.repeat(new, 3)]), axis=0)
    junction = np.bincount(pairs[:, 0], minlength=m.n_vertices) > 1
    assert int(junction[m.F].all(axis=1).sum()) < ears_before
    assert all(t.is_disk for t in partition_topology(m, new).values())
    # nothing to do on the result
    assert smooth_junctions(m, new)[1] == 0


def test_the_morph_moves_the_ears_and_no_junction_triangle_ends_flat() -> None:
    from embryo_viewer.core.correspond.partition_spec import PartitionSpec
    from embryo_viewer.core.evaluate.quality import morph_quality
    from embryo_viewer.core.morph.partitioned import build_partitioned_morphs


    src, lab_s = _zigzag_pair()
    dst = tube(31, 37)
    c = dst.face_centroids
    lab_t = (c[:, 0] + 0.08 * np.sin(9.0 * c[:, 1]) < 0.0).astype(np.int64)
    pts = np.array([[0.3, 0.5, 0.3], [0.3, 2.5, 0.3], [-0.3, 1.5, 0.3], [0.3, 1.5, -0.3]])
    ends = np.array([[0.3, 0.55, 0.3], [0.3, 2.45, 0.3], [-0.3, 1.5, 0.32], [0.3, 1.5, -0.3]])
    spec = PartitionSpec(lab_s, lab_t, {0: "right", 1: "left"})
    morph = build_partitioned_morphs(src, dst, pts, ends, spec=spec, methods=("proposed",))[
        "proposed"
    ]
    assert morph.spec.ears_moved > 0
    np.testing.assert_array_equal(spec.source, lab_s)  # the project's labels are untouched
    q = morph_quality(src, dst, morph.evaluate)
    assert q.max_distance_to_target < 1e-6
    assert q.flipped_faces == 0
    assert q.min_triangle_quality > 1e-3
