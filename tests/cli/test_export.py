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
from embryo_viewer.gltf import DURATION, weights_at
from embryo_viewer.io.morph_cache import read_cache
from embryo_viewer.io.project import load_project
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
    sampler = doc.animations[0].samplers[0]
    times = _array(doc, blob, sampler.input)[:, 0].astype(np.float64)
    k = len(prim.targets)
    weights = _array(doc, blob, sampler.output).reshape(len(times), k).astype(np.float64)
    w = weights_at(times, weights, seconds)
    out = base.copy()
    for j, target in enumerate(prim.targets):
        out += w[j] * _array(doc, blob, _attribute(target, "POSITION"))
    return out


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
        (["-o", "{t}/x.obj"], "written as .glb or .gltf"),
        (["-o", "{t}/x.glb", "--tolerance", "0"], "--tolerance must be a positive number"),
        (["-o", "{t}/x.glb", "--tolerance", "nan"], "--tolerance must be a positive number"),
        (["-o", "{t}/limb.evp.json"], "is an input of this command"),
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


def test_a_chain_plays_its_pairs_one_after_another(tmp_path: Path) -> None:
    """Stages 13, 14, 15: two nodes, each its own mesh and connectivity, pair k playing
    from k x DURATION and shown only then (scale by STEP), the stages in its extras."""
    import pygltflib

    path = short_chain(tmp_path, 3)
    out = tmp_path / "three.glb"
    assert main(["export", str(path), "-o", str(out)]) == 0
    doc = pygltflib.GLTF2().load(str(out))
    blob = doc.binary_blob()
    assert [n.name for n in doc.nodes] == ["stage13_14", "stage14_15"]
    assert doc.nodes[1].extras["source"]["stage"] == 14
    assert doc.nodes[1].extras["target"]["crown_rump_length_mm"] == 8.0
    assert doc.nodes[0].scale is None and doc.nodes[1].scale == [0.0, 0.0, 0.0]
    channels = doc.animations[0].channels
    assert [(c.target.node, c.target.path) for c in channels] == [
        (0, "weights"),
        (0, "scale"),
        (1, "weights"),
        (1, "scale"),
    ]
    step = doc.animations[0].samplers[channels[3].sampler]
    assert step.interpolation == "STEP"
    np.testing.assert_allclose(_array(doc, blob, step.input)[:, 0], [0.0, DURATION])
    np.testing.assert_allclose(_array(doc, blob, step.output)[:, 0], [0.0, 1.0])
    # pair 1 at its middle plays W(0.5) of 14 -> 15 (its own samplers, on the clock)
    weights = doc.animations[0].samplers[channels[2].sampler]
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
    if shutil.which("node") and (ROOT / "web" / "node_modules" / "gltf-validator").exists():
        run = subprocess.run(
            ["node", str(VALIDATOR), str(out)], capture_output=True, text=True, timeout=120
        )
        assert json.loads(run.stdout)["numErrors"] == 0, run.stdout
