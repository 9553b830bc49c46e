"""The morph cache: a hit gives the morphs the build gives, bit for bit; a change to
any input misses; a stale, truncated, corrupt or foreign file is never used."""

from __future__ import annotations

import json
import shutil
import struct
import zipfile
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.builds import build_project, cached_morphs
from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.io import morph_cache
from embryo_viewer.io.chain import load_chain
from embryo_viewer.io.morph_cache import beside, morph_key, read_cache, write_cache
from embryo_viewer.io.project import load_project
from embryo_viewer.report import evaluate_report
from tests.resources import DEMO, ROOT, SERIES, copy_pair

TIMES = (0.0, 0.1, 0.37, 0.5, 0.81, 1.0)


def _copy_demo(folder: Path) -> Path:
    """The demo project copied with its shipped cache."""
    folder.mkdir(parents=True, exist_ok=True)
    for name in ("limb.evp.json", "source.ply", "target.ply", "limb.morphs.npz"):
        shutil.copy(DEMO.parent / name, folder / name)
    return folder / "limb.evp.json"


@pytest.fixture
def beside_project(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A copy of the demo whose caches go beside it (no cache folder set)."""
    monkeypatch.delenv("EMBRYO_VIEWER_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    return _copy_demo(tmp_path / "demo")


def _same(a: dict, b: dict) -> None:
    assert a.keys() == b.keys()
    for method in a:
        for t in TIMES:
            assert np.array_equal(a[method].evaluate(t), b[method].evaluate(t)), (method, t)


def test_a_hit_gives_the_morphs_of_the_build(beside_project: Path) -> None:
    project = load_project(beside_project)
    beside(beside_project).unlink()
    first = cached_morphs(project)
    assert not first.cached and first.path == beside(beside_project) and first.path.exists()
    again = cached_morphs(load_project(beside_project))
    assert again.cached and again.path == first.path and again.note == ""
    _same(first.morphs, again.morphs)
    one = evaluate_report(project, first.morphs, 10, 1e-6)
    other = evaluate_report(project, again.morphs, 10, 1e-6)
    assert json.dumps(one, default=str) == json.dumps(other, default=str)


def _shipped_pair(folder: Path) -> Path:
    """The bundled stage pair 19 -> 20 copied with its shipped cache."""
    path = copy_pair(folder)
    shutil.copy(SERIES / "stage19_20.morphs.npz", folder / "stage19_20.morphs.npz")
    return path


@pytest.mark.slow
def test_a_partitioned_build_comes_back_bit_identical(tmp_path: Path) -> None:
    """The whole method (pieces, fits, choices, junction averaging) through the file:
    the shipped cache of a stage pair is what the code builds now, bit for bit."""
    project = load_project(_shipped_pair(tmp_path / "pair"))
    read, path, note = read_cache(project)
    assert path == tmp_path / "pair" / "stage19_20.morphs.npz" and note == ""
    built = cached_morphs(project, use_cache=False)
    _same(built.morphs, read)
    for name, choice in built.morphs["proposed"].choices.items():
        assert read["proposed"].choices[name].to_dict() == choice.to_dict()
    one = evaluate_report(project, built.morphs, 10, 1e-6)
    other = evaluate_report(project, read, 10, 1e-6)
    assert json.dumps(one, default=str) == json.dumps(other, default=str)


def _moved_landmark(p):  # type: ignore[no-untyped-def]
    lm = p.landmarks[0]
    lm.target = lm.target + 1e-9


def _renamed_landmark(p):  # type: ignore[no-untyped-def]
    p.landmarks[0].name += "x"


def _one_more_partition(p):  # type: ignore[no-untyped-def]
    src = np.zeros(p.source.n_faces, dtype=np.int64)
    p.partitions = PartitionSpec(src, np.zeros(p.target.n_faces, dtype=np.int64), {0: "all"})


def _moved_vertex(p):  # type: ignore[no-untyped-def]
    V = np.array(p.source.V)
    V[5, 1] += 1e-9
    p.source = type(p.source)(V, p.source.F, name=p.source.name)


def _mend_folds(p):  # type: ignore[no-untyped-def]
    p.mend_folds = True


def _correction(p):  # type: ignore[no-untyped-def]
    p.correction = "additive"


@pytest.mark.parametrize(
    "edit",
    [
        _moved_landmark,
        _renamed_landmark,
        _one_more_partition,
        _moved_vertex,
        _mend_folds,
        _correction,
    ],
)
def test_every_input_of_the_build_is_in_the_key(edit) -> None:  # type: ignore[no-untyped-def]
    project = load_project(DEMO)
    before = morph_key(project)
    edit(project)
    assert morph_key(project) != before


def test_a_build_serves_a_process_on_either_kernels_and_says_which_built_it(
    beside_project: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Unpinned kernels give other last bits (embryo_viewer/reproducible.py), but a build
    is its arrays: a process on the processor's kernels reads the shipped build, whose
    meta says the kernels that computed it, instead of building and writing over it."""
    project = load_project(beside_project)
    before = morph_key(project)
    monkeypatch.setattr(morph_cache, "pinned", lambda: False)
    assert morph_key(project) == before
    shipped = beside(beside_project).read_bytes()
    found = cached_morphs(load_project(beside_project))
    assert found.cached and beside(beside_project).read_bytes() == shipped
    with np.load(beside(beside_project)) as npz:
        assert json.loads(npz["meta"].tobytes())["kernels"] == "pinned"


def test_a_build_declaring_more_than_its_project_holds_is_not_inflated(
    beside_project: Path,
) -> None:
    """A small file whose entries inflate far beyond any build of the project (a zip
    bomb with the right key) is refused by the sizes it declares, before reading."""
    path = beside(beside_project)

    def bomb(meta, arrays) -> None:  # type: ignore[no-untyped-def]
        arrays["pad"] = np.zeros(64 << 20, dtype=np.uint8)  # 64 MB of zeros: 64 kB packed
        meta["arrays"] = sorted([*meta["arrays"], "pad"])

    _rewrite(path, bomb)
    assert path.stat().st_size < 1 << 20
    morphs, found, note = read_cache(load_project(beside_project))
    assert morphs is None and "declare" in note and str(path) in note


def test_what_the_build_does_not_read_keeps_the_key() -> None:
    project = load_project(DEMO)
    before = morph_key(project)
    project.observed_edges = np.array([[0, 1]])
    project.extra["note"] = "a key of the file this version does not use"
    assert morph_key(project) == before


def test_the_key_follows_the_build_version_not_the_code(monkeypatch: pytest.MonkeyPatch) -> None:
    """A refactor keeps every saved build; a change of the numbers (its version raised)
    makes them all stale."""
    project = load_project(DEMO)
    before = morph_key(project)
    monkeypatch.setattr(morph_cache, "BUILD_VERSION", morph_cache.BUILD_VERSION + 1)
    assert morph_key(project) != before


def test_a_stale_cache_is_noted_and_rebuilt(beside_project: Path) -> None:
    project = load_project(beside_project)
    _moved_landmark(project)
    built = cached_morphs(project)
    assert not built.cached
    assert "out of date" in built.note and str(beside(beside_project)) in built.note
    assert cached_morphs(project).cached  # the new build is the one kept


def _corrupt_ways(path: Path) -> dict[str, bytes]:
    data = path.read_bytes()
    flipped = bytearray(data)
    flipped[len(data) // 2] ^= 0xFF
    # the first block of the largest entry's deflate stream made of the reserved type,
    # which zlib reports as its own error (not as a bad zip file)
    with zipfile.ZipFile(path) as z:
        info = max(z.infolist(), key=lambda i: i.compress_size)
    assert info.compress_type == zipfile.ZIP_DEFLATED
    name_len, extra_len = struct.unpack_from("<HH", data, info.header_offset + 26)
    deflated = bytearray(data)
    deflated[info.header_offset + 30 + name_len + extra_len] |= 0b110
    return {
        "truncated": data[: len(data) // 2],
        "empty": b"",
        "flipped": bytes(flipped),
        "deflate": bytes(deflated),
        "text": b"not a zip file at all\n",
    }


@pytest.mark.parametrize("how", ["truncated", "empty", "flipped", "deflate", "text"])
def test_a_corrupt_cache_is_noted_and_rebuilt(beside_project: Path, how: str) -> None:
    first = cached_morphs(load_project(beside_project))
    assert first.cached and first.path is not None
    first.path.write_bytes(_corrupt_ways(first.path)[how])
    built = cached_morphs(load_project(beside_project))
    assert not built.cached and str(first.path) in built.note
    _same(first.morphs, built.morphs)
    assert cached_morphs(load_project(beside_project)).cached  # and saved anew


def _rewrite(path: Path, change) -> None:  # type: ignore[no-untyped-def]
    """Rewrite the cache at ``path`` with ``change(meta, arrays)`` applied."""
    with np.load(path) as npz:
        arrays = {k: npz[k] for k in npz.files}
    meta = json.loads(arrays.pop("meta").tobytes())
    change(meta, arrays)
    text = json.dumps(meta).encode()
    np.savez_compressed(path, meta=np.frombuffer(text, dtype=np.uint8), **arrays)


def _foreign(meta, arrays) -> None:  # type: ignore[no-untyped-def]
    meta["format"] = "something-else"


def _other_version(meta, arrays) -> None:  # type: ignore[no-untyped-def]
    meta["version"] = 99


def _wrong_shape(meta, arrays) -> None:  # type: ignore[no-untyped-def]
    arrays["H0"] = arrays["H0"][:-1]


def _nan(meta, arrays) -> None:  # type: ignore[no-untyped-def]
    arrays["H0"][0, 0] = np.nan


def _bad_fit(meta, arrays) -> None:  # type: ignore[no-untyped-def]
    meta["record"]["fits"][0]["best"]["deformation"] = {"kind": "spiral"}


def _missing_array(meta, arrays) -> None:  # type: ignore[no-untyped-def]
    del arrays["spec_target"]


@pytest.mark.parametrize(
    "change, said",
    [
        (_foreign, "not a morph cache"),
        (_other_version, "version 99"),
        (_wrong_shape, "not a morph of this project"),
        (_nan, "non-finite"),
        (_bad_fit, "not a deformation"),
        (_missing_array, "missing"),
    ],
)
def test_a_cache_that_is_not_this_projects_is_never_used(
    tmp_path: Path,
    change,
    said: str,  # type: ignore[no-untyped-def]
) -> None:
    """Even with the right key, a record that does not fit the meshes is refused."""
    project = load_project(_shipped_pair(tmp_path / "pair"))
    cache = tmp_path / "pair" / "stage19_20.morphs.npz"
    assert read_cache(project)[1] == cache
    _rewrite(cache, change)
    morphs, path, note = read_cache(project)
    assert morphs is None and path is None
    assert said in note and str(cache) in note


def test_a_file_without_meta_is_foreign(beside_project: Path) -> None:
    project = load_project(beside_project)
    beside(beside_project).unlink()
    np.savez(beside(beside_project), H0=np.zeros((3, 3)))
    morphs, _, note = read_cache(project)
    assert morphs is None and "not a morph cache" in note


def test_a_zip_of_something_else_is_foreign(beside_project: Path) -> None:
    project = load_project(beside_project)
    beside(beside_project).unlink()
    with zipfile.ZipFile(beside(beside_project), "w") as zf:
        zf.writestr("readme.txt", "hello")
    morphs, _, note = read_cache(project)
    assert morphs is None and "not a morph cache" in note


def test_a_folder_that_cannot_be_written_sends_the_cache_to_the_user_folder(
    beside_project: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    folder = beside_project.parent
    real = morph_cache.os.access
    monkeypatch.setattr(
        morph_cache.os, "access", lambda p, mode: False if Path(p) == folder else real(p, mode)
    )
    project = load_project(beside_project)
    beside(beside_project).unlink()
    built = cached_morphs(project)
    assert built.path == morph_cache.cache_folder() / f"{morph_key(project)}.npz"
    assert not beside(beside_project).exists()
    assert cached_morphs(load_project(beside_project)).cached


def test_an_unsaved_project_is_cached_by_its_key(beside_project: Path) -> None:
    project = load_project(beside_project)
    project.path = None
    built = cached_morphs(project)
    assert built.path is not None and built.path.name == f"{morph_key(project)}.npz"
    assert cached_morphs(project).cached


def test_a_cache_that_cannot_be_saved_is_a_note_not_an_error(
    beside_project: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def refuse(path, data):  # type: ignore[no-untyped-def]
        raise OSError(28, "No space left on device", str(path))

    monkeypatch.setattr(morph_cache, "atomic_write_bytes", refuse)
    beside(beside_project).unlink()
    built = cached_morphs(load_project(beside_project))
    assert built.morphs["proposed"] is not None and built.path is None
    assert "could not be saved" in built.note and "No space left" in built.note


def test_no_cache_neither_reads_nor_writes(beside_project: Path) -> None:
    project = load_project(beside_project)
    beside(beside_project).unlink()
    built = cached_morphs(project, use_cache=False)
    assert not built.cached and built.path is None and not beside(beside_project).exists()


def test_a_build_without_the_proposed_morph_is_not_kept(beside_project: Path) -> None:
    project = load_project(beside_project)
    assert write_cache(project, build_project(project, ("linear",))) is None


def _bundled() -> list[Path]:
    chain = load_chain(SERIES / "chain_13_23.evc.json")
    return [DEMO, SERIES / "limb_18_23.evp.json", *chain.projects]


def test_the_bundled_projects_ship_up_to_date_caches() -> None:
    """A fresh clone opens every bundled project without fitting; after a change to the
    core, run ``make caches``."""
    stale = []
    for path in _bundled():
        project = load_project(path)
        morphs, found, note = read_cache(project, methods=())
        if morphs is None or found != beside(path):
            stale.append(f"{path.relative_to(ROOT)}: {note or 'no cache'}")
    assert not stale, "run `make caches`:\n" + "\n".join(stale)


def test_editing_one_pair_of_a_chain_misses_that_pair_only() -> None:
    chain = load_chain(SERIES / "chain_13_23.evc.json")
    projects = [load_project(p) for p in chain.projects]
    _moved_landmark(projects[3])
    hits = [read_cache(p, methods=())[0] is not None for p in projects]
    assert hits == [k != 3 for k in range(len(projects))]


def test_the_build_of_an_unsaved_edit_never_replaces_the_saved_projects(
    beside_project: Path,
) -> None:
    """Trying an edit in the app: its build goes to the user folder, the one beside the
    project stays the saved project's, and going back to the saved state finds it."""
    saved_build = beside(beside_project)
    before = saved_build.read_bytes()
    project = load_project(beside_project)
    _moved_landmark(project)
    built = cached_morphs(project, saved=False)
    assert not built.cached and built.path.parent == morph_cache.cache_folder()
    assert saved_build.read_bytes() == before
    assert cached_morphs(project, saved=False).cached  # the edit's build, found again
    assert cached_morphs(load_project(beside_project)).path == saved_build


def test_the_user_folder_keeps_the_most_recent_builds(
    beside_project: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import os

    monkeypatch.setattr(morph_cache, "KEEP", 2)
    folder = morph_cache.cache_folder()
    folder.mkdir(parents=True)
    old = [f"{i:064x}.npz" for i in range(4)]
    for i, name in enumerate(old):
        (folder / name).write_bytes(b"x")
        os.utime(folder / name, ns=(i * 10**9, i * 10**9))
    (folder / "mine.npz").write_bytes(b"someone else's file")
    project = load_project(beside_project)
    project.path = None
    built = cached_morphs(project)
    kept = sorted(p.name for p in folder.glob("*.npz"))
    assert kept == sorted([built.path.name, old[3], "mine.npz"])


def _pieces_shuffled(meta, arrays) -> None:  # type: ignore[no-untyped-def]
    meta["record"]["pieces"][0]["choice"]["candidates"] = "not a list"
    meta["record"]["pieces"][1]["pid"] = "one"


def test_a_record_made_to_break_the_reader_is_refused_not_raised(tmp_path: Path) -> None:
    project = load_project(_shipped_pair(tmp_path / "pair"))
    _rewrite(tmp_path / "pair" / "stage19_20.morphs.npz", _pieces_shuffled)
    morphs, _, note = read_cache(project)
    assert morphs is None and "not a morph of this project" in note


def test_an_npy_in_place_of_the_npz_is_refused(beside_project: Path) -> None:
    project = load_project(beside_project)
    np.save(beside(beside_project).with_suffix(""), np.zeros(3))  # writes limb.morphs.npy
    beside(beside_project).with_suffix(".npy").replace(beside(beside_project))
    morphs, _, note = read_cache(project)
    assert morphs is None and "unreadable" in note
