"""Values no parser should pass, for the corpus (:mod:`tests.bad_inputs.corpus`):
integers of thousands of digits, labels beyond int64, a ``.npy`` header announcing
10^12 labels, NaN in JSON, a NUL byte or a lone surrogate in a string or a path, a
symbolic link loop; and series folders (``fig2``, ``strip``) with a FIFO, malformed
JSON or missing keys. Each must end with exit 2 and one line."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import numpy as np
from numpy.lib import format as npy

from tests.bad_inputs.corpus import (
    CASES,
    SERIES,
    _project_edit,
    _project_text,
    _with_labels,
    demo,
    edit,
)

DIGITS = "7" * 5000

_project_text(
    "a version of 5,000 digits", '{"format": "embryo-viewer-project", "version": ' + DIGITS + "}"
)
_project_text("NaN in the JSON", '{"format": "embryo-viewer-project", "version": NaN}')


def _replace_in_text(tmp: Path, old: str, new: str) -> list[str]:
    p = demo(tmp)
    text = p.read_text()
    assert old in text
    p.write_text(text.replace(old, new, 1))
    return ["evaluate", str(p)]


def _first_coordinate(tmp: Path) -> list[str]:
    p = demo(tmp)
    data = json.loads(p.read_text())
    first = json.dumps(data["landmarks"][0]["source"][0])
    return _replace_in_text(tmp, first, DIGITS)


CASES["project: a landmark coordinate of 5,000 digits"] = _first_coordinate
CASES["project: a NUL byte in the mesh's name"] = lambda tmp: _replace_in_text(
    tmp, '"source.ply"', '"source\\u0000.ply"'
)
CASES["project: a lone surrogate in a landmark's name"] = lambda tmp: _replace_in_text(
    tmp, '"name": "', '"name": "\\ud800'
)
_project_edit(
    "partition labels beyond int64",
    lambda d: d.__setitem__("partitions", {"source": [10**19], "target": [10**19]}),
)
CASES["project: a partition named with a lone surrogate"] = lambda tmp: _replace_in_text(
    tmp, '"landmarks"', '"partitions": {"source": "a.txt", "target": "a.txt", '
    '"names": {"0": "\\udc80"}}, "landmarks"'
)


def _huge_npy(path: Path) -> None:
    with path.open("wb") as fh:
        npy.write_array_header_1_0(
            fh, {"descr": "<i8", "fortran_order": False, "shape": (10**12,)}
        )
        fh.write(bytes(64))


CASES["project: labels .npy announcing 10^12 labels"] = lambda tmp: _with_labels(
    tmp, "labels.npy", _huge_npy
)
CASES["project: labels .npy beyond int64"] = lambda tmp: _with_labels(
    tmp, "labels.npy", lambda f: np.save(f, np.array([1e20, 0.0]))
)
CASES["project: labels text beyond int64"] = lambda tmp: _with_labels(
    tmp, "labels.txt", lambda f: f.write_text("0\n99999999999999999999\n")
)


def _mesh_loop(tmp: Path) -> list[str]:
    (tmp / "loop.ply").symlink_to(tmp / "loop.ply")
    p = edit(demo(tmp), lambda d: d["source"].__setitem__("mesh", "loop.ply"))
    return ["evaluate", str(p)]


CASES["mesh: a symbolic link loop"] = _mesh_loop
CASES["argument: a NUL byte in the project's path"] = lambda tmp: [
    "evaluate",
    str(demo(tmp)) + "\0x",
]


# ------------------------------------------------------------------ series folders
def _series(tmp: Path, change) -> Path:  # type: ignore[no-untyped-def]
    """A copy of the bundled series' index, its stage 13 and 14 models, changed."""
    out = tmp / "series"
    out.mkdir()
    index = json.loads((SERIES / "models.json").read_text())
    index["stages"] = {k: v for k, v in index["stages"].items() if k in ("13", "14")}
    for entry in index["stages"].values():
        for key in ("mesh", "landmarks"):
            shutil.copy(SERIES / entry[key], out / entry[key])
    change(out, index)
    if not (out / "models.json").exists():
        (out / "models.json").write_text(json.dumps(index))
    return out


def _series_case(name: str, change) -> None:  # type: ignore[no-untyped-def]
    for command in ("fig2", "strip"):
        CASES[f"series ({command}): {name}"] = lambda tmp, c=command: [
            c,
            str(_series(tmp, change)),
            "-o",
            str(tmp / "out.png"),
        ]


def _fifo_landmarks(out: Path, index: dict) -> None:  # type: ignore[type-arg]
    name = index["stages"]["14"]["landmarks"]
    (out / name).unlink()
    os.mkfifo(out / name)


def _malformed_index(out: Path, index: dict) -> None:  # type: ignore[type-arg]
    (out / "models.json").write_text('{"stages": {"13": ')


def _no_mesh_key(out: Path, index: dict) -> None:  # type: ignore[type-arg]
    del index["stages"]["13"]["mesh"]


def _landmarks_not_a_list(out: Path, index: dict) -> None:  # type: ignore[type-arg]
    (out / index["stages"]["13"]["landmarks"]).write_text('{"landmarks": 5}')


def _fifo_index(out: Path, index: dict) -> None:  # type: ignore[type-arg]
    os.mkfifo(out / "models.json")


_series_case("a FIFO for a landmarks file", _fifo_landmarks)
_series_case("a FIFO for the index", _fifo_index)
_series_case("a malformed index", _malformed_index)
_series_case("an entry without its mesh", _no_mesh_key)
_series_case("landmarks that are not a list", _landmarks_not_a_list)
