"""The corpus of bad inputs, generated small into a folder: each case writes its files
and returns the command line to run on them. Every case must end with exit status 2,
one line on stderr naming what is wrong, nothing on stdout, its input files unchanged
and no file left behind."""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
DEMO = ROOT / "resources" / "demo" / "limb"
SERIES = ROOT / "resources" / "embryo"

Case = Callable[[Path], list[str]]
CASES: dict[str, Case] = {}


def case(name: str) -> Callable[[Case], Case]:
    def register(fn: Case) -> Case:
        CASES[name] = fn
        return fn

    return register


def demo(tmp: Path) -> Path:
    """A copy of the bundled demo project in ``tmp``; returns the project file."""
    for f in DEMO.iterdir():
        shutil.copy(f, tmp / f.name)
    return tmp / "limb.evp.json"


def edit(project: Path, change: Callable[[dict[str, Any]], None]) -> Path:
    data = json.loads(project.read_text())
    change(data)
    project.write_text(json.dumps(data))
    return project


def with_source_mesh(tmp: Path, name: str, content: bytes | str) -> list[str]:
    """The demo project with its source mesh replaced by the file ``name``."""
    p = demo(tmp)
    f = tmp / name
    f.write_bytes(content.encode() if isinstance(content, str) else content)
    edit(p, lambda d: d["source"].__setitem__("mesh", name))
    return ["evaluate", str(p), "--steps", "5"]


# --------------------------------------------------------------------------- meshes
MESHES: dict[str, tuple[str, bytes | str]] = {
    "empty ply": ("m.ply", b""),
    "OFF with nothing after it": ("m.off", "OFF\n"),
    "PLY cut in its header": ("m.ply", "ply\nformat ascii 1.0\n"),
    "PLY header without data": (
        "m.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
        "end_header\n",
    ),
    "PLY of random bytes after a header": (
        "m.ply",
        b"ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\n"
        b"end_header\n" + bytes(range(256)),
    ),
    "binary garbage as PLY": ("m.ply", bytes(range(256)) * 4),
    "garbage STL": ("m.stl", b"solid x\nfacet normal nonsense\n" * 3),
    "OBJ face out of range": ("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"),
    "OBJ face with index 0": ("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
    "OFF with a NaN coordinate": ("m.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"),
    "OFF with an overflowing coordinate": (
        "m.off",
        "OFF\n3 1 0\n0 0 0\n1e308 0 0\n0 1 0\n3 0 1 2\n",
    ),
    "OFF with points only": ("m.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"),
    "OFF cut in its body": ("m.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n"),
    "OFF with a negative index": ("m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n"),
    "PLY announcing 10^12 vertices": (
        "m.ply",
        b"ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\n"
        b"property float x\nproperty float y\nproperty float z\nend_header\n" + bytes(12),
    ),
    "OFF announcing 10^9 faces": ("m.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n"),
    "garbage VTK": ("m.vtk", "# vtk DataFile Version 2.0\nnonsense\nASCII\n"),
    "binary VTK announcing 10^9 points": (
        "m.vtk",
        b"# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\nPOINTS 1000000000 float\n"
        + bytes(64),
    ),
    "VTP announcing 10^9 points": (
        "m.vtp",
        '<?xml version="1.0"?><VTKFile type="PolyData"><PolyData><Piece '
        'NumberOfPoints="1000000000" NumberOfPolys="1"></Piece></PolyData></VTKFile>\n',
    ),
    "unknown mesh suffix": ("m.xyz", "0 0 0\n"),
}


def _mesh_case(name: str, file: str, content: bytes | str) -> None:
    CASES[f"mesh: {name}"] = lambda tmp: with_source_mesh(tmp, file, content)


for _name, (_file, _content) in MESHES.items():
    _mesh_case(_name, _file, _content)


@case("mesh: missing")
def _(tmp: Path) -> list[str]:
    p = edit(demo(tmp), lambda d: d["source"].__setitem__("mesh", "nowhere.ply"))
    return ["evaluate", str(p)]


@case("mesh: a folder")
def _(tmp: Path) -> list[str]:
    (tmp / "dir.ply").mkdir()
    p = edit(demo(tmp), lambda d: d["source"].__setitem__("mesh", "dir.ply"))
    return ["evaluate", str(p)]


@case("mesh: a FIFO")
def _(tmp: Path) -> list[str]:
    os.mkfifo(tmp / "fifo.ply")
    p = edit(demo(tmp), lambda d: d["source"].__setitem__("mesh", "fifo.ply"))
    return ["evaluate", str(p)]


# --------------------------------------------------------------------------- projects
def _project_text(name: str, text: bytes | str) -> None:
    def make(tmp: Path) -> list[str]:
        demo(tmp)
        f = tmp / "bad.evp.json"
        f.write_bytes(text.encode() if isinstance(text, str) else text)
        return ["evaluate", str(f)]

    CASES[f"project: {name}"] = make


_project_text("empty file", "")
_project_text("malformed JSON", '{"format": "embryo-viewer-project", "version": 1,')
_project_text("JSON nested 100,000 deep", "[" * 100_000 + "]" * 100_000)
_project_text("a JSON array", "[1, 2, 3]")
_project_text("not UTF-8", b'{"format": "\xe9\xff"}')
_project_text("wrong format", '{"format": "something else", "version": 1}')
_project_text("newer version", '{"format": "embryo-viewer-project", "version": 99}')
_project_text("version a string", '{"format": "embryo-viewer-project", "version": "1"}')


def _project_edit(name: str, change: Callable[[dict[str, Any]], None], *extra: str) -> None:
    def make(tmp: Path) -> list[str]:
        return ["evaluate", str(edit(demo(tmp), change)), *extra]

    CASES[f"project: {name}"] = make


_project_edit("landmarks not a list", lambda d: d.__setitem__("landmarks", {"a": 1}))
_project_edit(
    "a landmark at infinity",
    lambda d: d["landmarks"][2].__setitem__("source", [float("inf"), 0.0, 0.0]),
)
_project_edit(
    "a landmark far off the surface",
    lambda d: d["landmarks"][2].__setitem__("source", [50.0, 50.0, 50.0]),
)
_project_edit(
    "two landmarks of one name",
    lambda d: d["landmarks"][3].__setitem__("name", d["landmarks"][2]["name"]),
)
_project_edit("three landmarks", lambda d: d.__setitem__("landmarks", d["landmarks"][:3]))
_project_edit("source not an object", lambda d: d.__setitem__("source", "source.ply"))
_project_edit(
    "partitions from a file that is not labels",
    lambda d: d.__setitem__(
        "partitions", {"source": "/etc/hostname", "target": "/etc/hostname", "names": {}}
    ),
)
_project_edit(
    "partitions missing their file",
    lambda d: d.__setitem__("partitions", {"source": "gone.txt", "target": "gone.txt"}),
)
_project_edit(
    "partitions of the wrong count",
    lambda d: d.__setitem__("partitions", {"source": [0, 0], "target": [0, 0]}),
)
_project_edit(
    "observed edges out of range",
    lambda d: d.__setitem__("observed_edges", [[0, 10**9]]),
)


def _with_labels(tmp: Path, name: str, write: Callable[[Path], object]) -> list[str]:
    """``evaluate`` on the demo project with both partitions read from the labels file
    ``name``, which ``write`` makes."""
    p = demo(tmp)
    write(tmp / name)
    p = edit(p, lambda d: d.__setitem__("partitions", {"source": name, "target": name}))
    return ["evaluate", str(p)]


def _npz_as_npy(path: Path) -> None:
    np.savez(path.with_suffix(".npz"), labels=np.zeros(10))
    path.with_suffix(".npz").rename(path)


@case("project: labels file holding text")
def _(tmp: Path) -> list[str]:
    return _with_labels(tmp, "labels.txt", lambda f: f.write_text("0\n0\nsecret words here\n"))


@case("project: labels .npy that is an .npz archive")
def _(tmp: Path) -> list[str]:
    return _with_labels(tmp, "labels.npy", _npz_as_npy)


@case("project: labels .npy of text")
def _(tmp: Path) -> list[str]:
    return _with_labels(tmp, "labels.npy", lambda f: np.save(f, np.array(["head", "trunk"])))


@case("project: a folder")
def _(tmp: Path) -> list[str]:
    (tmp / "dir.evp.json").mkdir()
    return ["evaluate", str(tmp / "dir.evp.json")]


@case("project: missing")
def _(tmp: Path) -> list[str]:
    return ["evaluate", str(tmp / "nowhere.evp.json")]


@case("project: a name too long")
def _(tmp: Path) -> list[str]:
    return ["evaluate", str(tmp / ("x" * 300 + ".evp.json"))]


# --------------------------------------------------------------------------- chains
def _chain(tmp: Path, change: Callable[[dict[str, Any]], None]) -> list[str]:
    for f in SERIES.glob("*.evp.json"):
        shutil.copy(f, tmp / f.name)
    chain = json.loads((SERIES / "chain_13_23.evc.json").read_text())
    change(chain)
    path = tmp / "chain.evc.json"
    path.write_text(json.dumps(chain))
    return ["check", str(path)]


def _chain_case(name: str, change: Callable[[dict[str, Any]], None]) -> None:
    CASES[f"chain: {name}"] = lambda tmp: _chain(tmp, change)


def _repeat_stage(d: dict[str, Any]) -> None:
    d["stages"][3] = dict(d["stages"][2])


def _reverse(d: dict[str, Any]) -> None:
    d["stages"].reverse()
    d["projects"].reverse()


def _repeat_project(d: dict[str, Any]) -> None:
    d["projects"][4] = d["projects"][3]


def _shifted(d: dict[str, Any]) -> None:
    d["projects"] = d["projects"][1:] + d["projects"][:1]


_chain_case("a stage listed twice", _repeat_stage)
_chain_case("stages reversed", _reverse)
_chain_case("a pair listed twice", _repeat_project)
_chain_case("pairs that are not the stages'", _shifted)
_chain_case("one stage", lambda d: d.__setitem__("stages", d["stages"][:1]))


def _stage_value(i: int, key: str, value: Any) -> Callable[[dict[str, Any]], None]:
    return lambda d: d["stages"][i].__setitem__(key, value)


_chain_case("a negative crown-rump length", _stage_value(4, "crown_rump_length_mm", -3.0))
_chain_case("a zero crown-rump length", _stage_value(0, "crown_rump_length_mm", 0))
_chain_case("a crown-rump length that shrinks", _stage_value(5, "crown_rump_length_mm", 9.0))
_chain_case("an age that goes back", _stage_value(7, "age_days", 40.0))
_chain_case("an age of a thousand digits", _stage_value(2, "age_days", 10**1000))


# --------------------------------------------------------------------------- arguments
def _args(name: str, make: Callable[[Path], list[str]]) -> None:
    CASES[f"argument: {name}"] = make


_args("--steps 0", lambda tmp: ["evaluate", str(demo(tmp)), "--steps", "0"])
_args(
    "--steps 10^9",
    lambda tmp: ["morph", str(demo(tmp)), "--steps", "1000000000", "--out", str(tmp / "frames")],
)
_args("--eps nan", lambda tmp: ["evaluate", str(demo(tmp)), "--eps", "nan"])
_args(
    "--size 0x0",
    lambda tmp: ["screenshot", str(demo(tmp)), "--size", "0x0", "-o", str(tmp / "s.png")],
)
_args(
    "--size 60000x60000",
    lambda tmp: ["screenshot", str(demo(tmp)), "--size", "60000x60000", "-o", str(tmp / "s.png")],
)


def _out_is_a_file(tmp: Path) -> list[str]:
    p = demo(tmp)
    (tmp / "frames").write_text("a file, not a folder\n")
    return ["morph", str(p), "--out", str(tmp / "frames")]


def _output_is_a_folder(tmp: Path) -> list[str]:
    p = demo(tmp)
    (tmp / "shot.png").mkdir()
    return ["screenshot", str(p), "-o", str(tmp / "shot.png")]


def _output_under_a_file(tmp: Path) -> list[str]:
    p = demo(tmp)
    (tmp / "plain").write_text("x\n")
    return ["fig4", str(p), "-o", str(tmp / "plain" / "fig4.png")]


_args("--out names a file", _out_is_a_file)
_args("-o names a folder", _output_is_a_folder)
_args("-o inside a file", _output_under_a_file)
_args(
    "-o a name too long",
    lambda tmp: ["fig4", str(demo(tmp)), "-o", str(tmp / ("y" * 300 + ".png"))],
)


# the output policy's cases
from tests.bad_inputs import outputs as _outputs  # noqa: E402, F401
from tests.bad_inputs import values as _values  # noqa: E402, F401
