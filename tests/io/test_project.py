"""Project files: loading, snapping, errors, unknown keys, atomic saving."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.builds import build_project
from embryo_viewer.errors import ProjectError
from embryo_viewer.io import atomic
from embryo_viewer.io.project import load_project, save_project
from tests.resources import copy_pair


@pytest.fixture
def project_dir(tmp_path: Path, demo_project_path: Path) -> Path:
    for f in demo_project_path.parent.iterdir():
        shutil.copy(f, tmp_path / f.name)
    return tmp_path


def _edit(path: Path, change) -> None:  # type: ignore[no-untyped-def]
    data = json.loads(path.read_text())
    change(data)
    path.write_text(json.dumps(data))


def test_load_demo(demo_project_path: Path) -> None:
    p = load_project(demo_project_path)
    assert p.source.same_connectivity(p.target)
    assert len(p.landmarks) == 18
    assert p.observed_edges.shape == (4, 2)
    src, dst = p.landmark_arrays()
    assert src.shape == dst.shape == (18, 3)


def test_landmarks_are_snapped(project_dir: Path) -> None:
    path = project_dir / "limb.evp.json"
    original = load_project(path).landmarks[0].source
    _edit(
        path,
        lambda d: d["landmarks"][0].__setitem__(
            "source", (np.array(d["landmarks"][0]["source"]) * 1.02).tolist()
        ),
    )
    snapped = load_project(path).landmarks[0].source
    assert np.linalg.norm(snapped - original) < 0.02


def test_far_landmark_is_an_error_naming_it(project_dir: Path) -> None:
    path = project_dir / "limb.evp.json"
    _edit(path, lambda d: d["landmarks"][3].__setitem__("target", [50.0, 0.0, 0.0]))
    name = json.loads(path.read_text())["landmarks"][3]["name"]
    with pytest.raises(ProjectError, match=f"landmark '{name}' is .* from the target surface"):
        load_project(path)


@pytest.mark.parametrize(
    ("change", "match"),
    [
        (lambda d: d.__setitem__("version", 99), "version 99 is newer"),
        (lambda d: d.__setitem__("format", "something-else"), "'format' is 'something-else'"),
        (lambda d: d.__setitem__("landmarks", {}), "'landmarks' must be a list"),
        (
            lambda d: d["landmarks"][1].__setitem__("source", [1, 2]),
            r"landmarks\[1\].source .* 3 numbers",
        ),
        (
            lambda d: (d["landmarks"][1].pop("target"), d["landmarks"][1].pop("source")),
            r"landmarks\[1\] .* has neither a 'source' nor a 'target'",
        ),
        (
            lambda d: d.__setitem__("observed_edges", [[0, 99999]]),
            r"observed_edges\[0\].*out of range",
        ),
        (lambda d: d.__setitem__("source", {"mesh": "missing.ply"}), "missing.ply: no such file"),
        (lambda d: d["landmarks"][2].__setitem__("name", d["landmarks"][0]["name"]), "used twice"),
        (lambda d: d.__setitem__("mending", {"folds": "yes"}), "'mending' must be an object"),
        (lambda d: d.__setitem__("mending", True), "'mending' must be an object"),
    ],
)
def test_bad_project_files(project_dir: Path, change, match: str) -> None:  # type: ignore[no-untyped-def]
    path = project_dir / "limb.evp.json"
    _edit(path, change)
    with pytest.raises(ProjectError if "missing" not in match else Exception, match=match):
        load_project(path)


def test_mending_pleats_is_a_project_setting_that_is_saved(
    project_dir: Path, tmp_path: Path
) -> None:
    path = project_dir / "limb.evp.json"
    p = load_project(path)
    assert not p.mend_folds  # off unless asked for
    p.mend_folds = True
    out = save_project(p, tmp_path / "saved.evp.json")
    assert json.loads(out.read_text())["mending"] == {"folds": True}
    assert load_project(out).mend_folds


def test_malformed_json_says_where(project_dir: Path) -> None:
    path = project_dir / "limb.evp.json"
    path.write_text('{\n  "format": "embryo-viewer-project",\n  "version": 1,,\n}')
    with pytest.raises(ProjectError, match="line 3 column"):
        load_project(path)


def test_unknown_keys_are_kept_and_paths_stay_relative(project_dir: Path, tmp_path: Path) -> None:
    path = project_dir / "limb.evp.json"
    _edit(
        path,
        lambda d: (
            d.__setitem__("my_notes", {"a": [1, 2]}),
            d["source"].__setitem__("colour", "red"),
        ),
    )
    p = load_project(path)
    out = project_dir / "sub" / "again.evp.json"
    save_project(p, out)
    data = json.loads(out.read_text())
    assert data["my_notes"] == {"a": [1, 2]}
    assert data["source"]["colour"] == "red"
    assert data["source"]["mesh"] == "../source.ply"
    again = load_project(out)
    np.testing.assert_allclose(again.landmark_arrays()[0], p.landmark_arrays()[0], atol=1e-12)
    np.testing.assert_array_equal(again.observed_edges, p.observed_edges)


def test_save_is_atomic(project_dir: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = project_dir / "limb.evp.json"
    p = load_project(path)
    before = path.read_bytes()

    def boom(src: str, dst: str) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(atomic.os, "replace", boom)
    with pytest.raises(OSError):
        save_project(p, path)
    assert path.read_bytes() == before  # the old file is intact
    assert not [f for f in os.listdir(project_dir) if f.endswith(".tmp")]  # no leftovers




@pytest.fixture
def pair_dir(tmp_path: Path) -> Path:
    copy_pair(tmp_path)
    return tmp_path


def test_pair_project_partitions_load(pair_dir: Path) -> None:
    p = load_project(pair_dir / "stage19_20.evp.json")
    assert p.partitions is not None
    assert p.partitions.source.shape == (p.source.n_faces,)
    assert p.partitions.name(0) == "head"


def test_partitions_from_npy_and_inline(pair_dir: Path) -> None:
    path = pair_dir / "stage19_20.evp.json"
    labels = np.loadtxt(pair_dir / "stage20.partitions.txt", dtype=np.int64)
    np.save(pair_dir / "t.npy", labels)
    _edit(path, lambda d: d["partitions"].__setitem__("target", "t.npy"))
    assert load_project(path).partitions is not None
    src = np.loadtxt(pair_dir / "stage19_20.source-partitions.txt", dtype=np.int64)
    _edit(path, lambda d: d["partitions"].__setitem__("source", src.tolist()))
    assert load_project(path).partitions.source.tolist() == src.tolist()


@pytest.mark.parametrize(
    ("change", "match"),
    [
        (lambda lab: lab[:-1], "target partitions have .* labels but the target mesh has"),
        (lambda lab: np.where(np.arange(len(lab)) == 7, -3, lab), "face 7 has label -3"),
    ],
)
def test_unusable_partitions_are_named(pair_dir: Path, change, match: str) -> None:  # type: ignore[no-untyped-def]
    f = pair_dir / "stage20.partitions.txt"
    lab = np.loadtxt(f, dtype=np.int64)
    f.write_text("\n".join(map(str, change(lab))) + "\n")
    with pytest.raises(ProjectError, match=f"stage19_20.evp.json.*{match}"):
        load_project(pair_dir / "stage19_20.evp.json")


def _not_a_disk(lab: np.ndarray) -> np.ndarray:
    # give the right upper limb's faces to the dorsal trunk, except a ring of them: the
    # trunk then surrounds an island and has 2 boundary loops, or the limb is cut in two
    lab = lab.copy()
    lab[lab == 4] = 1
    lab[np.flatnonzero(lab == 1)[:3]] = 4
    return lab


@pytest.mark.parametrize(
    ("change", "match"),
    [
        (
            lambda lab: np.where(np.arange(len(lab)) < 5, 9, lab),
            "partition '9' is on the target only",
        ),
        (lambda lab: np.where(lab == 0, 6, lab), "partition 'head' is on the source only"),
        (lambda lab: np.where(np.arange(len(lab)) == 5, -1, lab), "face 5 is the first"),
        (_not_a_disk, "partition '.*' on target is not a disk"),
    ],
)
def test_partitions_being_painted_load_and_the_build_names_what_is_missing(
    pair_dir: Path, tmp_path: Path, change, match: str  # type: ignore[no-untyped-def]
) -> None:
    """Work in progress (a partition on one side only, faces erased, not yet a disk) is
    saved and loads as painted; morphing it says what is missing, naming the file."""
    f = pair_dir / "stage20.partitions.txt"
    lab = change(np.loadtxt(f, dtype=np.int64))
    f.write_text("\n".join(map(str, lab)) + "\n")
    p = load_project(pair_dir / "stage19_20.evp.json")
    np.testing.assert_array_equal(p.partitions.target, lab)
    out = save_project(p, tmp_path / "again.evp.json")
    np.testing.assert_array_equal(load_project(out).partitions.target, lab)
    with pytest.raises(ProjectError, match=f"again.evp.json: .*{match}"):  # saved there
        build_project(p)


def test_unpaired_landmarks_load_save_and_stay_out_of_the_fit(project_dir: Path) -> None:
    path = project_dir / "limb.evp.json"
    data = json.loads(path.read_text())
    data["landmarks"][1].pop("target")
    data["landmarks"][2].pop("source")
    path.write_text(json.dumps(data))
    p = load_project(path)
    assert not p.landmarks[1].paired and p.landmarks[1].target is None
    assert not p.landmarks[2].paired and p.landmarks[2].source is None
    n = len(p.landmarks)
    src, dst = p.landmark_arrays()
    assert len(src) == len(dst) == n - 2 == len(p.paired_names)
    assert p.landmarks[1].name not in p.paired_names
    pts, idx = p.side_points("source")
    assert 2 not in idx and 1 in idx and len(pts) == n - 1
    save_project(p)
    again = load_project(path)
    assert again.landmarks[1].target is None and again.landmarks[2].source is None
    np.testing.assert_allclose(again.landmarks[1].source, p.landmarks[1].source)


def _repaint(p) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """Move a corner of each side's first partition into its neighbour, as the brush
    does (the labels edited in place); the new labels of both sides."""
    from embryo_viewer.core.correspond.partition_spec import check_partitions

    spec = p.partitions
    for labels, mesh in ((spec.source, p.source), (spec.target, p.target)):
        # one face of partition 0 next to another partition joins it
        e2f = {}
        for f, tri in enumerate(mesh.F):
            for a, b in ((0, 1), (1, 2), (2, 0)):
                e2f.setdefault(tuple(sorted((tri[a], tri[b]))), []).append(f)
        for faces in e2f.values():
            if len(faces) == 2 and labels[faces[0]] != labels[faces[1]]:
                f0, f1 = faces
                labels[f0] = labels[f1]
                break
    spec.names[0] = "head (repainted)"
    check_partitions(p.source, p.target, spec)
    return spec.source.copy(), spec.target.copy()


def test_painted_partitions_are_saved_as_painted(pair_dir: Path, tmp_path: Path) -> None:
    p = load_project(pair_dir / "stage19_20.evp.json")
    src, dst = _repaint(p)
    save_project(p)
    back = load_project(pair_dir / "stage19_20.evp.json")
    assert back.partitions is not None
    np.testing.assert_array_equal(back.partitions.source, src)
    np.testing.assert_array_equal(back.partitions.target, dst)
    assert back.partitions.name(0) == "head (repainted)"


def test_save_as_elsewhere_keeps_the_partitions(pair_dir: Path, tmp_path: Path) -> None:
    p = load_project(pair_dir / "stage19_20.evp.json")
    before = p.partitions.source.copy(), p.partitions.target.copy()
    other = tmp_path / "elsewhere" / "deeper"
    other.mkdir(parents=True)
    out = save_project(p, other / "copy.evp.json")
    data = json.loads(out.read_text())
    # unchanged sides stay references to their files, relative to the new place
    assert isinstance(data["partitions"]["target"], str)
    assert (other / data["partitions"]["target"]).resolve() == (
        pair_dir / "stage20.partitions.txt"
    ).resolve()
    back = load_project(out)
    np.testing.assert_array_equal(back.partitions.source, before[0])
    np.testing.assert_array_equal(back.partitions.target, before[1])
    # and painted after the move, saved again: inline, as painted
    src, _ = _repaint(back)
    save_project(back)
    assert isinstance(json.loads(out.read_text())["partitions"]["source"], list)
    np.testing.assert_array_equal(load_project(out).partitions.source, src)


def test_the_trajectory_correction_is_a_project_setting(project_dir: Path, tmp_path: Path) -> None:
    p = load_project(project_dir / "limb.evp.json")
    assert p.correction == "auto"
    p.correction = "additive"
    out = save_project(p, tmp_path / "saved.evp.json")
    assert json.loads(out.read_text())["trajectory"] == {"correction": "additive"}
    assert load_project(out).correction == "additive"
    data = json.loads(out.read_text())
    data["trajectory"] = {"correction": "sideways"}
    out.write_text(json.dumps(data))
    with pytest.raises(ProjectError, match="correction one of"):
        load_project(out)


def test_the_autosave_of_painted_partitions_loads(
    pair_dir: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from embryo_viewer.io.recovery import AutosaveSession

    p = load_project(pair_dir / "stage19_20.evp.json")
    src, dst = _repaint(p)
    session = AutosaveSession(tmp_path / "cache")
    path = session.write(p)
    back = load_project(path)  # the meshes and the unchanged labels file found from there
    np.testing.assert_array_equal(back.partitions.source, src)
    np.testing.assert_array_equal(back.partitions.target, dst)
    assert back.partitions.name(0) == "head (repainted)"
