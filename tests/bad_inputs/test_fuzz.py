"""Fuzzing the readers: a mesh file of every format, a project file and a chain file,
each a valid seed cut, overwritten or spliced with random bytes. Every example either
reads or raises the reader's InputError; none raises anything else or hangs (each
example has a time limit)."""

from __future__ import annotations

import json
import shutil
import signal
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from embryo_viewer.errors import InputError
from embryo_viewer.io.chain import load_chain
from embryo_viewer.io.meshes import read_mesh
from embryo_viewer.io.project import load_project
from tests.bad_inputs.corpus import DEMO, SERIES

#: seconds one example may take
LIMIT = 10
FUZZ = settings(
    max_examples=100,
    deadline=None,  # the alarm below is the limit
    derandomize=True,  # the same examples on every run (CI)
    suppress_health_check=[HealthCheck.too_slow],
)

TETRA = {
    ".off": "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
    ".obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n",
    ".ply": "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
    ".stl": "solid t\n"
    + "".join(
        f"facet normal 0 0 0\nouter loop\n{a}\n{b}\n{c}\nendloop\nendfacet\n"
        for a, b, c in [
            ("vertex 0 0 0", "vertex 0 1 0", "vertex 1 0 0"),
            ("vertex 0 0 0", "vertex 1 0 0", "vertex 0 0 1"),
            ("vertex 0 0 0", "vertex 0 0 1", "vertex 0 1 0"),
            ("vertex 1 0 0", "vertex 0 1 0", "vertex 0 0 1"),
        ]
    )
    + "endsolid t\n",
    ".vtk": "# vtk DataFile Version 3.0\ntetra\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\nPOLYGONS 4 16\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
}


class Hang(Exception):
    pass


@contextmanager
def time_limit() -> Iterator[None]:
    def alarm(signum, frame):  # type: ignore[no-untyped-def]
        raise Hang(f"no answer within {LIMIT} s")

    old = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(LIMIT)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


@st.composite
def mutated(draw: st.DrawFn, seed: bytes) -> bytes:
    """``seed`` cut short, with a stretch overwritten, or with random bytes spliced in."""
    out = bytearray(seed)
    for _ in range(draw(st.integers(1, 3))):
        how = draw(st.sampled_from(["cut", "overwrite", "splice", "digit"]))
        at = draw(st.integers(0, max(len(out) - 1, 0)))
        if how == "cut":
            del out[at:]
        elif how == "overwrite":
            junk = draw(st.binary(min_size=1, max_size=8))
            out[at : at + len(junk)] = junk
        elif how == "splice":
            out[at:at] = draw(st.binary(min_size=1, max_size=16))
        else:  # a number changed: counts, indices, coordinates
            out[at:at] = draw(st.sampled_from([b"9", b"-1", b"1e308", b"nan", b"99999999"]))
    return bytes(out)


def _check_mesh(path: Path) -> None:
    try:
        with time_limit():
            mesh = read_mesh(path)
    except InputError as exc:
        assert str(path) in str(exc) and "\n" not in str(exc)
        return
    assert np.isfinite(mesh.V).all()
    assert mesh.F.min() >= 0 and mesh.F.max() < mesh.n_vertices


@pytest.mark.parametrize("suffix", sorted(TETRA))
def test_mesh_readers(suffix: str) -> None:
    folder = Path(tempfile.mkdtemp())
    seed = TETRA[suffix].encode()
    read_mesh_ok = folder / f"seed{suffix}"
    read_mesh_ok.write_bytes(seed)
    assert read_mesh(read_mesh_ok).n_faces == 4  # the seed itself reads

    @FUZZ
    @given(data=mutated(seed))
    def fuzz(data: bytes) -> None:
        path = folder / f"m{suffix}"
        path.write_bytes(data)
        _check_mesh(path)

    try:
        fuzz()
    finally:
        shutil.rmtree(folder)


def _fuzz_json(files: list[Path], seed_file: Path, name: str, load) -> None:  # type: ignore[no-untyped-def]
    """Fuzz ``load`` on mutations of the JSON ``seed_file``, beside copies of ``files``."""
    folder = Path(tempfile.mkdtemp())
    for f in files:
        shutil.copy(f, folder / f.name)
    seed = json.dumps(json.loads(seed_file.read_text())).encode()

    @FUZZ
    @given(data=mutated(seed))
    def fuzz(data: bytes) -> None:
        path = folder / name
        path.write_bytes(data)
        try:
            with time_limit():
                load(path)
        except InputError as exc:
            assert "\n" not in str(exc)

    try:
        fuzz()
    finally:
        shutil.rmtree(folder)


def test_project_reader() -> None:
    _fuzz_json(list(DEMO.iterdir()), DEMO / "limb.evp.json", "fuzz.evp.json", load_project)


def test_chain_reader() -> None:
    chain = SERIES / "chain_13_23.evc.json"
    _fuzz_json(list(SERIES.glob("*.evp.json")), chain, "fuzz.evc.json", load_chain)
