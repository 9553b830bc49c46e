"""The bundled synthetic series: topology, quality, landmarks, partitions, Fig. 2, determinism."""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.core.correspond.partitions import partition_topology
from embryo_viewer.core.geometry.closest import closest_points
from embryo_viewer.core.geometry.intersect import self_intersecting_pairs
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.io.markups import read_markups
from embryo_viewer.io.meshes import read_mesh
from embryo_viewer.models.anatomy import STAGES
from tests.resources import series_landmarks

SERIES = Path(__file__).resolve().parents[2] / "resources" / "embryo"
INDEX = json.loads((SERIES / "models.json").read_text())


@cache
def stage_mesh(stage: int) -> Mesh:
    return read_mesh(SERIES / INDEX["stages"][str(stage)]["mesh"])


def landmarks(entry: dict) -> dict[str, np.ndarray]:
    return series_landmarks(entry["landmarks"])


def partitions(name: str) -> np.ndarray:
    return np.loadtxt(SERIES / name, dtype=np.int64)


@pytest.mark.parametrize("stage", STAGES)
def test_stage_mesh_is_a_clean_closed_genus_0_surface(stage: int) -> None:
    m = stage_mesh(stage)
    rep = m.report
    assert rep.boundary_edges == 0 and rep.non_manifold_edges == 0
    assert rep.components == 1 and rep.euler == 2
    assert rep.degenerate_faces == 0
    assert 20_000 <= m.n_faces <= 40_000
    assert len(self_intersecting_pairs(m.V, m.F)) == 0
    # outward orientation
    a, b, c = (m.V[m.F[:, i]] for i in range(3))
    assert np.einsum("ij,ij->i", a, np.cross(b, c)).sum() > 0


@pytest.mark.parametrize("stage", STAGES)
def test_landmark_presence_rules_and_on_surface(stage: int) -> None:
    entry = INDEX["stages"][str(stage)]
    lms = landmarks(entry)
    for side in ("l", "r"):
        for name in ("shoulder", "wrist", "fingertip"):
            assert f"{side}_{name}" in lms
        assert (f"{side}_elbow" in lms) == (stage >= 18)
    assert ("tail_root" in lms) == (stage <= 19)
    assert ("tail_tip" in lms) == (stage <= 19)
    m = stage_mesh(stage)
    _, _, dist = closest_points(m.V, m.F, np.array(list(lms.values())))
    assert dist.max() < 1e-9
    # the Slicer markups hold the same points
    mk = read_markups(SERIES / entry["markups"])
    assert set(mk) == set(lms)
    for k in lms:
        np.testing.assert_allclose(mk[k], lms[k], atol=1e-9)


@pytest.mark.parametrize("stage", STAGES)
def test_each_free_finger_has_its_tip_on_its_own_limb(stage: int) -> None:
    """From stage 21, when the fingers stand free, every fingertip is a landmark (the
    middle finger's is ``fingertip``): on the upper limb's partition, one per finger."""
    entry = INDEX["stages"][str(stage)]
    lms = landmarks(entry)
    m, labels = stage_mesh(stage), partitions(entry["partitions"])
    for side, pid in (("l", 3), ("r", 4)):
        names = [f"{side}_{d}_tip" for d in ("thumb", "index", "ring", "little")]
        assert all((n in lms) == (stage >= 21) for n in names), stage
        if stage < 21:
            continue
        tips = np.array([lms[n] for n in [*names, f"{side}_fingertip"]])
        _, face, _ = closest_points(m.V, m.F, tips)
        assert (labels[face] == pid).all()
        gaps = np.linalg.norm(tips[:, None] - tips[None], axis=2) + np.eye(len(tips))
        assert gaps.min() > 0.03  # five tips, each on its own finger


@pytest.mark.parametrize("stage", STAGES)
def test_default_partitions_are_disks(stage: int) -> None:
    entry = INDEX["stages"][str(stage)]
    labels = partitions(entry["partitions"])
    m = stage_mesh(stage)
    assert labels.shape == (m.n_faces,)
    topo = partition_topology(m, labels)
    expected = {0, 1, 2, 3, 4, 5, 6} | ({7} if stage <= 19 else set())
    assert set(topo) == expected
    bad = {INDEX["partition_names"][str(k)]: t.describe() for k, t in topo.items() if not t.is_disk}
    assert not bad


def test_pair_projects_have_matching_disk_partitions() -> None:
    for s0, s1 in zip(STAGES[:-1], STAGES[1:], strict=True):
        proj = json.loads((SERIES / f"stage{s0}_{s1}.evp.json").read_text())
        parts = proj["partitions"]
        src, dst = partitions(parts["source"]), partitions(parts["target"])
        assert set(np.unique(src)) == set(np.unique(dst)) == {int(k) for k in parts["names"]}
        for labels, stage in ((src, s0), (dst, s1)):
            topo = partition_topology(stage_mesh(stage), labels)
            assert all(t.is_disk for t in topo.values()), (s0, s1, stage)
        assert len(proj["landmarks"]) >= 4


def test_limb_models() -> None:
    for stage in ("18", "23"):
        entry = INDEX["limbs"][stage]
        m = read_mesh(SERIES / entry["mesh"])
        rep = m.report
        assert rep.boundary_loops == 1 and rep.euler == 1 and rep.components == 1
        assert rep.non_manifold_edges == 0 and rep.degenerate_faces == 0
        assert len(self_intersecting_pairs(m.V, m.F)) == 0
        lms = landmarks(entry)
        assert len(lms) == 18
        assert sum(k.startswith("fingertip") for k in lms) == 5
        _, _, dist = closest_points(m.V, m.F, np.array(list(lms.values())))
        assert dist.max() < 1e-9
    proj = json.loads((SERIES / "limb_18_23.evp.json").read_text())
    assert len(proj["landmarks"]) == 18
    src = read_mesh(SERIES / "limb18.ply")
    edges = {tuple(e) for e in src.edges.tolist()}
    assert len(proj["observed_edges"]) == 4
    assert all(tuple(sorted(e)) in edges for e in proj["observed_edges"])


def test_normalised_and_metadata() -> None:
    crl = [INDEX["stages"][str(s)]["metadata"]["crown_rump_length_mm"] for s in STAGES]
    age = [INDEX["stages"][str(s)]["metadata"]["age_days"] for s in STAGES]
    assert crl[0] == pytest.approx(5.0, abs=1.5) and crl[-1] == pytest.approx(30.0, abs=3)
    assert np.all(np.diff(crl) > 0) and np.all(np.diff(age) > 0)
    chain = json.loads((SERIES / "chain_13_23.evc.json").read_text())
    assert chain["format"] == "embryo-viewer-chain"
    assert chain["projects"] == [f"stage{a}_{a + 1}.evp.json" for a in STAGES[:-1]]
    for p in chain["projects"]:
        assert (SERIES / p).exists()


def test_fig2_monotone_and_tail_rise_and_fall() -> None:
    from embryo_viewer.figures import load_series_distances

    d = load_series_distances(SERIES)
    for name, first in (("hand", 13), ("arm", 13), ("forearm", 18), ("upper arm", 18)):
        values = [d[s][name] for s in STAGES if s >= first]
        assert all(name in d[s] for s in STAGES if s >= first)
        assert np.all(np.diff(values) > 0), (name, values)
    tail = [d[s]["tail"] for s in STAGES if s <= 19]
    assert all("tail" not in d[s] for s in STAGES if s > 19)
    peak = int(np.argmax(tail)) + 13
    assert peak == 17
    assert np.all(np.diff(tail[: peak - 13 + 1]) > 0) and np.all(np.diff(tail[peak - 13 :]) < 0)
