"""Built morphs saved, so that a project opens without fitting again.

A build (:func:`~embryo_viewer.builds.build_project`) is saved as a
compressed ``.npz`` of its record (:mod:`~embryo_viewer.core.morph.morph_record`): one
``meta`` entry (UTF-8 JSON: the format, its version, the key, the record) and the
record's arrays. No pickle: the file is read with ``allow_pickle=False``.

The **key** is a SHA-256 of everything the build's numbers depend on: the meshes
(vertices and triangles), the paired landmarks and their names, the partitions (labels
and names), the mending and correction settings, the record's layout, and the core's
:data:`~embryo_viewer.core.morph.build_version.BUILD_VERSION`, raised with every change that
alters a build's numbers (a test rebuilds every shipped project to hold it to that), so
that a refactor of the core keeps every saved build. A cache is used only
when its key is the key of the project as it is now; one that is stale (the project
changed since), truncated, corrupt, of another version or not a morph cache at all
is ignored with a one-line note, and the morph is built again.

**Where:** the build of a project as saved goes to ``<project>.morphs.npz`` beside
the project file (``stage13_14.evp.json`` → ``stage13_14.morphs.npz``); the build of
a project with unsaved edits, not yet saved, or in a folder that cannot be written
goes to ``<key>.npz`` in the user cache folder (``$XDG_CACHE_HOME/embryo-viewer/morphs``,
else ``~/.cache/embryo-viewer/morphs``; the :data:`KEEP` most recent are kept), so
that trying an edit never overwrites the saved project's build and undoing it finds
that build again. With ``$EMBRYO_VIEWER_CACHE_DIR`` set, every build is written
there instead. Builds are read from beside the project, then from the folder.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import re
import zipfile
import zlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from embryo_viewer.core.morph.build_version import BUILD_VERSION
from embryo_viewer.core.morph.morph import METHODS, Morph
from embryo_viewer.core.morph.morph_record import (
    RECORD_VERSION,
    RecordError,
    morphs_from_record,
    record_of,
)
from embryo_viewer.io.atomic import atomic_write_bytes
from embryo_viewer.io.project import Project
from embryo_viewer.reproducible import pinned

__all__ = [
    "CACHE_FORMAT",
    "CACHE_VERSION",
    "cache_folder",
    "morph_key",
    "read_cache",
    "write_cache",
]

CACHE_FORMAT = "embryo-viewer-morphs"
#: the file's layout (the record inside has its own version)
CACHE_VERSION = 1
#: the largest cache read, bytes (compressed and each array uncompressed)
MAX_BYTES = 1 << 31
SUFFIX = ".morphs.npz"
#: builds kept in the user cache folder (the oldest go first)
KEEP = 64


# ------------------------------------------------------------------ the key


def _add_array(h: Any, a: np.ndarray) -> None:
    a = np.ascontiguousarray(a)
    h.update(f"{a.dtype.str}{a.shape}".encode())
    h.update(a.tobytes())


def morph_key(project: Project) -> str:
    """SHA-256 (hex) of what the build of ``project``'s morphs depends on, as it is now."""
    h = hashlib.sha256()
    h.update(f"{CACHE_FORMAT}/{CACHE_VERSION}/{RECORD_VERSION}/build {BUILD_VERSION}".encode())
    for mesh in (project.source, project.target):
        _add_array(h, mesh.V)
        _add_array(h, mesh.F)
    src, dst = project.landmark_arrays()
    _add_array(h, src)
    _add_array(h, dst)
    spec = project.partitions
    settings: dict[str, Any] = {
        "names": project.paired_names,
        "mend_folds": project.mend_folds,
        "correction": project.correction,
        "partitions": None if spec is None else sorted(spec.names.items()),
    }
    h.update(json.dumps(settings, sort_keys=True).encode())
    if spec is not None:
        _add_array(h, np.asarray(spec.source, dtype=np.int64))
        _add_array(h, np.asarray(spec.target, dtype=np.int64))
    return h.hexdigest()


# ------------------------------------------------------------------ where


def cache_folder() -> Path:
    """The folder of caches that are not beside their project (created when written)."""
    base = os.environ.get("EMBRYO_VIEWER_CACHE_DIR")
    if base:
        return Path(base)
    cache = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(cache) / "embryo-viewer" / "morphs"


def beside(project_path: Path) -> Path:
    """``stage13_14.evp.json`` → ``stage13_14.morphs.npz`` (any other name: + suffix)."""
    name = project_path.name
    for ext in (".evp.json", ".json"):
        if name.endswith(ext):
            name = name[: -len(ext)]
            break
    return project_path.with_name(name + SUFFIX)


def _places(project: Project, key: str) -> list[Path]:
    """Where a cache of ``project`` may be, in the order they are read."""
    out = [beside(project.path)] if project.path is not None else []
    return [*out, cache_folder() / f"{key}.npz"]


def _write_place(project: Project, key: str, saved: bool) -> Path:
    if os.environ.get("EMBRYO_VIEWER_CACHE_DIR") or project.path is None or not saved:
        return cache_folder() / f"{key}.npz"
    folder = project.path.parent
    if os.access(folder, os.W_OK):
        return beside(project.path)
    return cache_folder() / f"{key}.npz"


def _prune(folder: Path, keep: int | None = None) -> None:
    """Remove all but the ``keep`` (:data:`KEEP`) most recent builds of ``folder`` (files
    named by a key; nothing else in the folder is touched)."""
    keep = KEEP if keep is None else keep
    try:
        ours = [p for p in folder.glob("*.npz") if re.fullmatch(r"[0-9a-f]{64}\.npz", p.name)]
        found = sorted(ours, key=lambda p: p.stat().st_mtime_ns, reverse=True)
        for old in found[keep:]:
            old.unlink()
    except OSError:
        pass  # another process pruning, or a folder we cannot list: no matter


# ------------------------------------------------------------------ reading and writing


class CacheUnusable(Exception):
    """A cache file that cannot be used (the message, one line, says why)."""


#: a build holds about half as many bytes as its two meshes; one that declares more than
#: this many times as many, plus :data:`SLACK`, is refused before anything is inflated
PER_MESH_BYTE = 16
SLACK = 16 << 20


def budget(project: Project) -> int:
    """The most bytes, uncompressed, that a build of ``project`` may declare."""
    mesh = sum(m.V.nbytes + m.F.nbytes for m in (project.source, project.target))
    return min(MAX_BYTES, PER_MESH_BYTE * mesh + SLACK)


def _entries(path: Path, limit: int = MAX_BYTES) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    """The ``meta`` and the arrays of a cache file (checked to be one of ours, its
    entries declaring at most ``limit`` bytes in all before any is inflated)."""
    try:
        if not path.is_file():
            raise CacheUnusable(f"{path}: not a regular file")
        if path.stat().st_size > MAX_BYTES:
            raise CacheUnusable(f"{path}: larger than {MAX_BYTES >> 20} MB")
        if not zipfile.is_zipfile(path):  # (np.load would take an .npy or a pickle too)
            raise CacheUnusable(f"{path}: unreadable (not an .npz file)")
        with np.load(path, allow_pickle=False) as npz:
            declared = sum(info.file_size for info in npz.zip.infolist())  # before reading
            if declared > limit:
                raise CacheUnusable(
                    f"{path}: its entries declare {declared:,} bytes, more than a build of "
                    f"this project holds (at most {limit:,})"
                )
            if "meta" not in npz.files:
                raise CacheUnusable(f"{path}: not a morph cache (no meta entry)")
            raw = npz["meta"]
            if raw.dtype != np.uint8 or raw.ndim != 1:
                raise CacheUnusable(f"{path}: not a morph cache (its meta is not text)")
            meta = json.loads(raw.tobytes().decode("utf-8"))
            if not isinstance(meta, dict) or meta.get("format") != CACHE_FORMAT:
                raise CacheUnusable(f"{path}: not a morph cache")
            if meta.get("version") != CACHE_VERSION:
                raise CacheUnusable(
                    f"{path}: a morph cache of version {meta.get('version')!r}, this version "
                    f"reads {CACHE_VERSION}"
                )
            names = meta.get("arrays")
            if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
                raise CacheUnusable(f"{path}: its list of arrays is malformed")
            missing = sorted(set(names) - set(npz.files))
            if missing:
                raise CacheUnusable(f"{path}: the array {missing[0]!r} is missing")
            return meta, {n: npz[n] for n in names}
    except CacheUnusable:
        raise
    except (
        OSError,
        EOFError,
        ValueError,
        KeyError,
        zipfile.BadZipFile,
        zlib.error,  # a compressed entry damaged inside
        MemoryError,
        RecursionError,
    ) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
        raise CacheUnusable(f"{path}: unreadable ({reason or type(exc).__name__})") from None


def read_cache(
    project: Project, key: str | None = None, methods: Sequence[str] = METHODS
) -> tuple[dict[str, Morph] | None, Path | None, str]:
    """The morphs ``methods`` of ``project`` from a cache whose key is the project's.

    Returns (morphs, the file read, "") on a hit; (None, None, note) on a miss, the
    note a line on why a cache found was not used ("" when there was none).
    """
    key = key or morph_key(project)
    notes = []
    for path in _places(project, key):
        if not path.exists():
            continue
        try:
            meta, arrays = _entries(path, budget(project))
            if meta.get("key") != key:
                raise CacheUnusable(f"{path}: out of date (the project changed since it was built)")
            try:
                morphs = morphs_from_record(
                    meta.get("record"), arrays, project.source, project.target, methods
                )
            except RecordError as exc:
                raise CacheUnusable(f"{path}: not a morph of this project ({exc})") from None
            except Exception as exc:  # a record made to break the reader: still not used
                raise CacheUnusable(
                    f"{path}: not a morph of this project ({type(exc).__name__}: {exc})"
                ) from None
        except CacheUnusable as exc:
            notes.append(str(exc))
            continue
        return morphs, path, ""
    return None, None, "; ".join(notes)


def write_cache(
    project: Project, morphs: dict[str, Any], key: str | None = None, saved: bool = True
) -> Path | None:
    """Save the build ``morphs`` of ``project``; the file written (None: a build
    without a proposed morph, which is not kept). ``saved``: the project is as its
    file says (no unsaved edits), so its build may go beside it.

    Raises:
        OSError: the file could not be written (named).
    """
    record = record_of(morphs)
    if record is None:
        return None
    key = key or morph_key(project)
    meta, arrays = record
    head = {
        "format": CACHE_FORMAT,
        "version": CACHE_VERSION,
        "key": key,
        # the kernels' last bits are the build's (embryo_viewer.reproducible); a build
        # serves a process on either kernels, so they are said here and not in the key
        "kernels": "pinned" if pinned() else "chosen by the processor",
        "arrays": sorted(arrays),
        "record": meta,
    }
    text = json.dumps(head, separators=(",", ":")).encode("utf-8")
    buffer = io.BytesIO()
    np.savez_compressed(buffer, meta=np.frombuffer(text, dtype=np.uint8), **arrays)
    path = _write_place(project, key, saved)
    atomic_write_bytes(path, buffer.getvalue())
    if path.parent == cache_folder():
        _prune(path.parent)
    return path
