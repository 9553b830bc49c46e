"""`embryo-viewer export`: a morph as glTF 2.0 morph targets and an animation of their
weights, read back and checked against W(t), and passed by the Khronos validator."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.cli import main
from embryo_viewer.io.morph_cache import read_cache
from embryo_viewer.io.project import load_project
from embryo_viewer.share.gltf import weights_at
from embryo_viewer.share.scene import DURATION
from tests.resources import short_chain

ROOT = Path(__file__).resolve().parents[2]
DEMO = ROOT / "resources" / "demo" / "limb"
VALIDATOR = ROOT / "web" / "validate-gltf.js"


def _demo(tmp_path: Path) -> Path:
    for f in DEMO.iterdir():
        shutil.copy(f, tmp_path / f.name)
    return tmp_path / "limb.evp.json"


def _array(doc, blob: bytes, index: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    acc = doc.accessors[index]
    view = doc.bufferViews[acc.bufferView]
    dtype = {5126: np.float32, 5125: np.uint32}[acc.componentType]
    width = {"SCALAR": 1, "VEC3": 3}[acc.type]
    start = view.byteOffset + (acc.byteOffset or 0)
    data = np.frombuffer(blob, dtype=dtype, count=acc.count * width, offset=start)
    return data.reshape(acc.count, width)


def _played(doc, blob: bytes, seconds: float) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The positions a glTF player shows at ``seconds``: the base plus the targets by
    the animation's weights (LINEAR)."""
    prim = doc.meshes[0].primitives[0]
    base = _array(doc, blob, prim.attributes.POSITION).astype(np.float64)
    sampler = _sampler(doc, _mesh_node(doc, 0), "weights")
    times = _array(doc, blob, sampler.input)[:, 0].astype(np.float64)
    k = len(prim.targets)
    weights = _array(doc, blob, sampler.output).reshape(len(times), k).astype(np.float64)
    w = weights_at(times, weights, seconds)
    out = base.copy()
    for j, target in enumerate(prim.targets):
        out += w[j] * _array(doc, blob, _attribute(target, "POSITION"))
    return out


def _mesh_node(doc, mesh: int) -> int:  # type: ignore[no-untyped-def]
    return next(i for i, n in enumerate(doc.nodes) if n.mesh == mesh)


def _sampler(doc, node: int, path: str):  # type: ignore[no-untyped-def]
    """The animation sampler of ``node``'s ``path``."""
    anim = doc.animations[0]
    channel = next(c for c in anim.channels if c.target.node == node and c.target.path == path)
    return anim.samplers[channel.sampler]


def _attribute(target, name: str) -> int:  # type: ignore[no-untyped-def]
    """A morph target's accessor (pygltflib reads targets back as plain dicts)."""
    return target[name] if isinstance(target, dict) else getattr(target, name)


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_the_file_plays_w_of_t_at_its_samples_and_within_the_tolerance_between(
    tmp_path: Path, suffix: str
) -> None:
    import pygltflib

    project = _demo(tmp_path)
    out = tmp_path / f"limb{suffix}"
    assert main(["export", str(project), "-o", str(out), "--tolerance", "0.002"]) == 0
    doc = pygltflib.GLTF2().load(str(out))
    blob = (
        doc.binary_blob() if suffix == ".glb" else doc.get_data_from_buffer_uri(doc.buffers[0].uri)
    )
    morph = read_cache(load_project(project))[0]["proposed"]
    diagonal = load_project(project).source.bbox_diagonal
    ts = doc.meshes[0].extras["t"]
    assert ts[0] == 0.0 and ts[-1] == 1.0 and len(ts) >= 3  # a bent limb: more than its ends
    assert doc.meshes[0].extras["targetNames"] == [f"t={t:.4f}" for t in ts[1:]]
    for t in ts:  # at the samples: W(t), to float32
        np.testing.assert_allclose(
            _played(doc, blob, t * DURATION), morph.evaluate(t), atol=4e-6 * diagonal
        )
    for t in np.linspace(0.013, 0.987, 23):  # between them: within the tolerance
        gap = np.linalg.norm(_played(doc, blob, t * DURATION) - morph.evaluate(t), axis=1)
        assert gap.max() <= 0.002 * diagonal * 1.05
    # every target carries its normals, and the mesh is float32
    prim = doc.meshes[0].primitives[0]
    assert all(_attribute(target, "NORMAL") is not None for target in prim.targets)
    assert doc.accessors[prim.attributes.POSITION].componentType == 5126


def test_a_tighter_tolerance_takes_more_samples_and_a_linear_morph_two(tmp_path: Path) -> None:
    import pygltflib

    project = _demo(tmp_path)
    counts = {}
    for name, extra in (
        ("loose", ["--tolerance", "0.01"]),
        ("tight", ["--tolerance", "0.0005"]),
        ("linear", ["--method", "linear"]),
    ):
        out = tmp_path / f"{name}.glb"
        assert main(["export", str(project), "-o", str(out), *extra]) == 0
        counts[name] = len(pygltflib.GLTF2().load(str(out)).meshes[0].extras["t"])
    assert counts["tight"] > counts["loose"]
    assert counts["linear"] == 2  # straight lines: its ends are the whole path


def test_the_khronos_validator_finds_no_error(tmp_path: Path) -> None:
    have = shutil.which("node") and (ROOT / "web" / "node_modules" / "gltf-validator").exists()
    if not have:
        if os.environ.get("CI") == "true":
            pytest.fail("the glTF validator is not installed (make test installs it)")
        pytest.skip("the glTF validator is not installed (make test installs it)")
    project = _demo(tmp_path)
    for suffix in (".glb", ".gltf"):
        out = tmp_path / f"limb{suffix}"
        assert main(["export", str(project), "-o", str(out)]) == 0
        run = subprocess.run(
            ["node", str(VALIDATOR), str(out)], capture_output=True, text=True, timeout=120
        )
        assert run.returncode == 0, run.stderr
        report = json.loads(run.stdout)
        assert report["numErrors"] == 0, report["messages"]


@pytest.mark.parametrize(
    ("extra", "match"),
    [
        (["-o", "{t}/x.obj"], "written as .glb, .gltf or .html"),
        (["-o", "{t}/x.glb", "--tolerance", "0"], "--tolerance must be a positive number"),
        (["-o", "{t}/x.glb", "--tolerance", "nan"], "--tolerance must be a positive number"),
        (["-o", "{t}/limb.evp.json"], "is an input of this command"),
        (["-o", "{t}/none/lesson.html"], "does not exist"),
        (["-o", "{t}/limb.evp.json/lesson.html"], "is not a folder"),
        (["-o", "{t}/x.html", "--tolerance", "-1"], "--tolerance must be a positive number"),
    ],
)
def test_bad_export_arguments_are_one_line_and_write_nothing(
    tmp_path: Path, capfd: pytest.CaptureFixture, extra: list[str], match: str
) -> None:
    project = _demo(tmp_path)
    before = sorted(p.name for p in tmp_path.iterdir())
    capfd.readouterr()
    argv = ["export", str(project), *[a.format(t=tmp_path) for a in extra]]
    assert main(argv) == 2
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 1 and match in err[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def _chain_doc(tmp_path: Path, *extra: str):  # type: ignore[no-untyped-def]
    import pygltflib

    path = short_chain(tmp_path, 3)
    out = tmp_path / "three.glb"
    assert main(["export", str(path), "-o", str(out), *extra]) == 0
    return out, pygltflib.GLTF2().load(str(out))


def test_a_chain_plays_its_pairs_one_after_another(tmp_path: Path) -> None:
    """Stages 13, 14, 15: two groups, each its own mesh and connectivity, pair k playing
    from k x DURATION and shown only then (scale by STEP), the stages in its extras."""
    out, doc = _chain_doc(tmp_path)
    blob = doc.binary_blob()
    groups = [doc.nodes[i] for i in doc.scenes[0].nodes if doc.nodes[i].camera is None]
    assert [g.name for g in groups] == ["stage13_14", "stage14_15"]
    assert groups[1].extras["source"]["stage"] == 14
    assert groups[1].extras["target"]["crown_rump_length_mm"] == 8.0
    assert groups[0].scale is None and groups[1].scale == [0.0, 0.0, 0.0]
    second = doc.scenes[0].nodes[1]
    step = _sampler(doc, second, "scale")
    assert step.interpolation == "STEP"
    np.testing.assert_allclose(_array(doc, blob, step.input)[:, 0], [0.0, DURATION])
    np.testing.assert_allclose(_array(doc, blob, step.output)[:, 0], [0.0, 1.0])
    # pair 1 at its middle plays W(0.5) of 14 -> 15 (its own samplers, on the clock)
    weights = _sampler(doc, _mesh_node(doc, 1), "weights")
    times = _array(doc, blob, weights.input)[:, 0]
    assert times[0] == DURATION and times[-1] == 2 * DURATION
    prim = doc.meshes[1].primitives[0]
    base = _array(doc, blob, prim.attributes.POSITION).astype(np.float64)
    k = len(prim.targets)
    w = weights_at(times, _array(doc, blob, weights.output).reshape(len(times), k), 1.5 * DURATION)
    shown = base + sum(
        w[j] * _array(doc, blob, _attribute(t, "POSITION")) for j, t in enumerate(prim.targets)
    )
    morph = read_cache(load_project(tmp_path / "stage14_15.evp.json"))[0]["proposed"]
    diagonal = load_project(tmp_path / "stage14_15.evp.json").source.bbox_diagonal
    gap = np.linalg.norm(shown - morph.evaluate(0.5), axis=1)
    assert gap.max() <= 0.002 * diagonal * 1.05
    info = doc.asset.extras["embryo_viewer"]
    assert info["kind"] == "chain" and info["pairs"] == ["stage13_14", "stage14_15"]
    assert [s["stage"] for s in info["stages"]] == [13, 14, 15]
    if shutil.which("node") and (ROOT / "web" / "node_modules" / "gltf-validator").exists():
        run = subprocess.run(
            ["node", str(VALIDATOR), str(out)], capture_output=True, text=True, timeout=120
        )
        assert json.loads(run.stdout)["numErrors"] == 0, run.stdout


def test_landmarks_are_nodes_that_follow_their_vertex(tmp_path: Path) -> None:
    """Each landmark a child of its pair's mesh node, named for it, its translation at
    every sample the position of its source vertex under W(t)."""
    import pygltflib

    project = _demo(tmp_path)
    out = tmp_path / "limb.glb"
    assert main(["export", str(project), "-o", str(out)]) == 0
    doc = pygltflib.GLTF2().load(str(out))
    blob = doc.binary_blob()
    mesh_node = _mesh_node(doc, 0)
    loaded = load_project(project)
    names = [doc.nodes[c].name for c in doc.nodes[mesh_node].children]
    assert names == [lm.name for lm in loaded.landmarks if lm.source is not None]
    morph = read_cache(loaded)[0]["proposed"]
    ts = doc.meshes[0].extras["t"]
    for child in doc.nodes[mesh_node].children:
        node = doc.nodes[child]
        v = node.extras["vertex"]
        assert (
            np.linalg.norm(loaded.source.V[v] - loaded.landmarks[names.index(node.name)].source)
            < 0.05 * loaded.source.bbox_diagonal
        )
        sampler = _sampler(doc, child, "translation")
        assert sampler.interpolation == "LINEAR"
        track = _array(doc, blob, sampler.output)
        expected = np.stack([morph.evaluate(t)[v] for t in ts])
        np.testing.assert_allclose(track, expected, atol=4e-6 * loaded.source.bbox_diagonal)


def test_true_size_scales_each_stage_to_its_crown_rump_length_in_metres(tmp_path: Path) -> None:
    out, doc = _chain_doc(tmp_path, "--true-size")
    blob = doc.binary_blob()
    assert doc.asset.extras["embryo_viewer"]["units"] == "m"
    for k, name in enumerate(["stage13_14", "stage14_15"]):
        project = load_project(tmp_path / f"{name}.evp.json")
        node = _mesh_node(doc, k)
        sampler = _sampler(doc, node, "scale")
        scales = _array(doc, blob, sampler.output)[:, 0]
        group = doc.nodes[doc.scenes[0].nodes[k]]
        for side, mesh, s in (
            ("source", project.source, scales[0]),
            ("target", project.target, scales[1]),
        ):
            size_m = float(np.ptp(mesh.V, axis=0).max()) * s
            assert size_m == pytest.approx(
                group.extras[side]["crown_rump_length_mm"] / 1000.0, rel=1e-6
            )
    # the camera frames metres, not model units
    camera = next(n for n in doc.nodes if n.camera is not None)
    assert np.linalg.norm(np.subtract(camera.translation, camera.extras["target"])) < 1.0


def test_compare_stands_linear_and_proposed_side_by_side(tmp_path: Path) -> None:
    import pygltflib

    project = _demo(tmp_path)
    out = tmp_path / "both.glb"
    assert main(["export", str(project), "-o", str(out), "--compare"]) == 0
    doc = pygltflib.GLTF2().load(str(out))
    groups = [doc.nodes[i] for i in doc.scenes[0].nodes if doc.nodes[i].camera is None]
    assert [g.extras["method"] for g in groups] == ["proposed", "linear"]
    apart = np.subtract(groups[0].translation, groups[1].translation)
    width = np.ptp(load_project(project).source.V, axis=0).max()
    assert np.linalg.norm(apart) > 0.5 * width  # not on top of each other
    assert doc.asset.extras["embryo_viewer"]["methods"] == ["proposed", "linear"]
    assert [m.name for m in doc.materials] == ["proposed", "linear"]


def test_a_chain_with_a_broken_pair_writes_nothing(
    tmp_path: Path, capfd: pytest.CaptureFixture
) -> None:
    path = short_chain(tmp_path, 3)
    (tmp_path / "stage15.ply").write_text("ply\nformat ascii 1.0\nelement vertex 3\n")
    capfd.readouterr()
    for name in ("chain.glb", "chain.html"):
        assert main(["export", str(path), "-o", str(tmp_path / name)]) == 2
        err = capfd.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "stage15.ply" in err[0]
        assert not (tmp_path / name).exists()


def test_true_size_without_a_chain_is_one_line(
    tmp_path: Path, capfd: pytest.CaptureFixture
) -> None:
    project = _demo(tmp_path)
    capfd.readouterr()
    assert main(["export", str(project), "-o", str(tmp_path / "x.html"), "--true-size"]) == 2
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--true-size needs a chain" in err[0]
    assert not (tmp_path / "x.html").exists()


def test_the_page_holds_the_model_the_player_and_its_licence(tmp_path: Path) -> None:
    """One file: the glTF inside (the same as the .glb export), the bundled player
    inline, three.js's licence, and no address of anything outside."""
    import base64
    import re

    project = _demo(tmp_path)
    assert main(["export", str(project), "-o", str(tmp_path / "limb.html")]) == 0
    assert main(["export", str(project), "-o", str(tmp_path / "limb.glb")]) == 0
    text = (tmp_path / "limb.html").read_text(encoding="utf-8")
    model = re.search(r'id="model">([^<]*)<', text).group(1)
    assert base64.b64decode(model) == (tmp_path / "limb.glb").read_bytes()
    assert "Permission is hereby granted" in text and "three.js 0." in text
    assert not re.search(r"<script[^>]+src=|<link[^>]+href=|https?://(?!www\.w3\.org)", text[:5000])


@pytest.mark.parametrize("kind", ["device", "fifo"])
def test_an_export_onto_a_device_or_a_fifo_is_refused_and_the_node_kept(
    tmp_path: Path, capfd: pytest.CaptureFixture, kind: str
) -> None:
    """The output is checked before any work: a node in its place (the test's own: a
    character device with /dev/null's numbers, or a FIFO) stays as it was."""
    import stat

    from tests.bad_inputs.outputs import _own_null

    project = _demo(tmp_path)
    if kind == "device":
        node = _own_null(tmp_path).rename(tmp_path / "lesson.html")
    else:
        node = tmp_path / "lesson.html"
        os.mkfifo(node)
    before = node.stat()
    capfd.readouterr()
    assert main(["export", str(project), "-o", str(node)]) == 2
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 1 and ("a character device" in err[0] or "a FIFO" in err[0])
    after = node.stat()
    assert (after.st_ino, after.st_mode, after.st_rdev) == (
        before.st_ino,
        before.st_mode,
        before.st_rdev,
    )
    assert stat.S_ISCHR(after.st_mode) or stat.S_ISFIFO(after.st_mode)
