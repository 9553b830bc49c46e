"""Fuzzing the readers the first fuzzers left out: a series folder's index and
landmarks (``fig2``, ``strip``), a saved build (under a memory limit per example, so
that one that would inflate to gigabytes fails the test instead of the machine), and
the output paths every command checks. Every example reads, or is refused with the
project's own one-line error; none raises anything else or hangs."""

from __future__ import annotations

import json
import resource
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from hypothesis import given
from hypothesis import strategies as st

from embryo_viewer.errors import InputError
from embryo_viewer.io.morph_cache import beside, morph_key, read_cache
from embryo_viewer.io.outputs import check_outputs
from embryo_viewer.io.project import load_project
from embryo_viewer.io.series_folder import read_series
from tests.bad_inputs.corpus import DEMO, SERIES
from tests.bad_inputs.test_fuzz import FUZZ, _fuzz_json, mutated, time_limit

#: bytes of address space an example may take beyond what the process holds already
HEADROOM = 1 << 30


def _address_space() -> int:
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmSize:"):
                return int(line.split()[1]) * 1024
    return 0


@contextmanager
def memory_limit() -> Iterator[None]:
    """RLIMIT_AS at what the process holds now plus :data:`HEADROOM`, for one example
    (the soft limit only, so that it is raised again after)."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    limit = _address_space() + HEADROOM
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


def _small_series(folder: Path) -> None:
    index = json.loads((SERIES / "models.json").read_text())
    index["stages"] = {"13": index["stages"]["13"]}
    for key in ("mesh", "landmarks"):
        shutil.copy(SERIES / index["stages"]["13"][key], folder / index["stages"]["13"][key])
    (folder / "models.json").write_text(json.dumps(index))


def _fuzz_series_file(name: str) -> None:
    """Mutations of one file of a one-stage series, read as the series."""
    folder = Path(tempfile.mkdtemp())
    try:
        _small_series(folder)
        files = [p for p in folder.iterdir() if p.name != name]
        _fuzz_json(files, folder / name, name, lambda path: read_series(path.parent))
    finally:
        shutil.rmtree(folder)


def test_series_index_reader() -> None:
    _fuzz_series_file("models.json")


def test_series_landmarks_reader() -> None:
    _fuzz_series_file("stage13.landmarks.json")


def test_saved_build_reader() -> None:
    folder = Path(tempfile.mkdtemp())
    try:
        for f in DEMO.iterdir():
            shutil.copy(f, folder / f.name)
        project = load_project(folder / "limb.evp.json")
        key = morph_key(project)
        path = beside(project.path)
        seed = path.read_bytes()
        assert read_cache(project, key)[0] is not None  # the seed itself reads

        @FUZZ
        @given(data=mutated(seed))
        def fuzz(data: bytes) -> None:
            path.write_bytes(data)
            with time_limit(), memory_limit():
                morphs, found, note = read_cache(project, key)
            if morphs is None:
                assert str(path) in note and "\n" not in note

        fuzz()
    finally:
        shutil.rmtree(folder)


#: names with separators, dots, a NUL byte, lone surrogates and lengths past 255 bytes
names = st.text(
    alphabet=st.characters(codec="utf-8", exclude_categories=["Cs"])
    | st.sampled_from(["/", "\0", ".", "\ud800"]),
    max_size=300,
)


def test_output_paths() -> None:
    folder = Path(tempfile.mkdtemp())
    try:
        (folder / "in.ply").write_text("ply\n")

        @FUZZ
        @given(first=names, second=names)
        def fuzz(first: str, second: str) -> None:
            outputs = [(folder / first, False), (folder / second, False)]
            try:
                with time_limit():
                    check_outputs(outputs, [folder / "in.ply"])
            except InputError as exc:
                assert "\n" not in str(exc)

        fuzz()
    finally:
        shutil.rmtree(folder)
