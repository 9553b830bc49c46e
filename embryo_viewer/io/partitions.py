"""The partitions of a project file: reading the "partitions" entry (inline labels,
a .npy or a text file per side, and the names) and writing it back as edited.

A side read from a labels file and left unchanged is written as a reference to that
file, relative to where the project is saved (Save As, autosave); an edited side is
written inline, so that what was painted is what is saved.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from embryo_viewer.core.correspond.partition_spec import (
    PartitionSpec,
    check_label_counts,
    check_partitions,
)
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.errors import InputError, ProjectError
from embryo_viewer.io.jsonfile import check_regular

#: the files a side's labels may be read from (text: one integer per line or per field)
LABEL_SUFFIXES = (".txt", ".csv", ".npy")

__all__ = [
    "check_ready",
    "parse_partitions",
    "partition_files",
    "partitions_entry",
    "relative_path",
]


def _labels(value: Any, path: Path, side: str) -> np.ndarray:
    """One side of 'partitions': an inline list, a .npy file or a text file of integers."""
    where = f"{path}: partitions.{side}"
    if isinstance(value, list):
        if not all(isinstance(v, int) and not isinstance(v, bool) for v in value):
            raise ProjectError(f"{where} must be a list of integers (one per face)")
        if value and max(abs(min(value)), abs(max(value))) > LABEL_LIMIT:
            raise ProjectError(f"{where} holds a label beyond {LABEL_LIMIT:,}")
        return np.array(value, dtype=np.int64)
    if not isinstance(value, str):
        raise ProjectError(f"{where} must be a list of integers or a file name")
    f = Path(value) if Path(value).is_absolute() else path.parent / value
    if f.suffix.lower() not in LABEL_SUFFIXES:
        raise ProjectError(
            f"{where}: {f.name} is not a labels file (use one of {', '.join(LABEL_SUFFIXES)})"
        )
    try:
        check_regular(f, "labels file", ProjectError)
    except ProjectError as exc:
        raise ProjectError(f"{where}: {exc}") from exc
    if f.suffix.lower() == ".npy":
        _check_npy_size(f, where)
        try:
            arr = np.load(f, allow_pickle=False)
        except (ValueError, OSError, EOFError) as exc:
            raise ProjectError(f"{where}: {f} is not a numpy array file of labels") from exc
        if not isinstance(arr, np.ndarray):  # an .npz archive under the .npy name
            arr.close()
            raise ProjectError(f"{where}: {f} is not a numpy array file of labels")
        if arr.dtype.kind not in "biuf":
            raise ProjectError(f"{where}: {f} must hold integers (one partition id per face)")
    else:
        arr = _text_labels(f, where)
    arr = np.asarray(arr).ravel()
    if arr.size and not np.all(np.equal(np.mod(arr, 1), 0)):
        raise ProjectError(f"{where}: {f} must hold integers (one partition id per face)")
    if arr.size and np.abs(arr).max() > LABEL_LIMIT:
        raise ProjectError(f"{where}: {f} holds a label beyond {LABEL_LIMIT:,}")
    return arr.astype(np.int64)


#: the largest label read (a partition id; far more than any mesh has faces)
LABEL_LIMIT = 2**31 - 1


def _check_npy_size(f: Path, where: str) -> None:
    """Refuse a .npy file whose header announces more data than the file holds (loading
    it would allocate that much first)."""
    from numpy.lib import format as npy

    try:
        with f.open("rb") as fh:
            version = npy.read_magic(fh)
            read = npy.read_array_header_1_0 if version == (1, 0) else npy.read_array_header_2_0
            shape, _, dtype = read(fh)  # the header only
            offset = fh.tell()
    except (ValueError, OSError, EOFError, SyntaxError) as exc:
        raise ProjectError(f"{where}: {f} is not a numpy array file of labels") from exc
    need = int(np.prod(shape, dtype=object)) * dtype.itemsize
    if need > f.stat().st_size - offset:
        raise ProjectError(
            f"{where}: {f} announces {need:,} bytes of labels but holds "
            f"{f.stat().st_size - offset:,}"
        )


def _text_labels(f: Path, where: str) -> np.ndarray:
    """Integers separated by white space or commas; '#' starts a comment. The error
    names the line, never what it holds."""
    try:
        text = f.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ProjectError(f"{where}: {f} is not a text file of labels") from exc
    except OSError as exc:
        raise ProjectError(f"{where}: cannot read {f} ({exc.strerror})") from exc
    if "#" not in text:  # the usual file: one integer per face, read at once
        try:
            return np.array(text.replace(",", " ").split(), dtype=np.int64)
        except (ValueError, OverflowError):
            pass  # read again below, to name the line
    values: list[int] = []
    for k, line in enumerate(text.splitlines(), start=1):
        for token in line.split("#", 1)[0].replace(",", " ").split():
            try:
                number = float(token)
            except ValueError:
                number = float("nan")
            if not number.is_integer():
                raise ProjectError(
                    f"{where}: {f} line {k}: not an integer label (one partition id per face)"
                )
            if abs(number) > LABEL_LIMIT:
                raise ProjectError(f"{where}: {f} line {k}: a label beyond {LABEL_LIMIT:,}")
            values.append(int(number))
    return np.array(values, dtype=np.int64)


def parse_partitions(raw: Any, path: Path, source: Mesh, target: Mesh) -> PartitionSpec:
    """Validate the "partitions" entry -> PartitionSpec (ProjectError says what and where).

    Only what makes the labels unusable is refused: not one integer label per face, or
    a label below -1 (-1 is a face the eraser left unassigned). Partitions still being
    painted (a face unassigned, a partition on one side only, one that is not yet a
    disk) load as saved; the build refuses them (:func:`check_ready`)."""
    if not isinstance(raw, dict) or "source" not in raw or "target" not in raw:
        raise ProjectError(f"{path}: 'partitions' must be an object with 'source' and 'target'")
    names_raw = raw.get("names", {})
    if not isinstance(names_raw, dict):
        raise ProjectError(f"{path}: partitions.names must map ids to names")
    try:
        names = {int(k): str(v) for k, v in names_raw.items()}
    except ValueError as exc:
        raise ProjectError(f"{path}: partitions.names keys must be integer ids ({exc})") from exc
    spec = PartitionSpec(
        _labels(raw["source"], path, "source"), _labels(raw["target"], path, "target"), names
    )
    try:
        check_label_counts(source, target, spec, where=str(path))
    except InputError as exc:
        raise ProjectError(str(exc)) from exc
    for side, labels in (("source", spec.source), ("target", spec.target)):
        bad = np.flatnonzero(labels < -1)
        if bad.size:
            raise ProjectError(
                f"{path}: partitions.{side}: face {int(bad[0])} has label {int(labels[bad[0]])}"
                " (a partition id >= 0, or -1 for none)"
            )
    return spec


def check_ready(source: Mesh, target: Mesh, spec: PartitionSpec, path: Path | None) -> None:
    """Raise ProjectError, naming the project file, unless the partitions can be morphed
    (:func:`~embryo_viewer.core.correspond.partition_spec.check_partitions`)."""
    try:
        check_partitions(source, target, spec, where=str(path) if path else "")
    except InputError as exc:
        raise ProjectError(str(exc)) from exc


def partition_files(
    raw: dict[str, Any], path: Path, spec: PartitionSpec
) -> dict[str, tuple[Path, np.ndarray]]:
    """Per side read from a labels file: the file (absolute) and its labels as read."""
    files = {}
    for side in ("source", "target"):
        ref = raw[side]
        if isinstance(ref, str):
            f = Path(ref) if Path(ref).is_absolute() else path.parent / ref
            files[side] = (f.resolve(), getattr(spec, side).copy())
    return files


def partitions_entry(
    spec: PartitionSpec, files: dict[str, tuple[Path, np.ndarray]], path: Path
) -> dict[str, Any]:
    """The "partitions" entry of ``spec`` for a project saved at ``path``: an unchanged
    side as its labels file relative to ``path``, an edited one inline."""
    entry: dict[str, Any] = {}
    for side in ("source", "target"):
        labels = np.asarray(getattr(spec, side))
        read = files.get(side)
        if read is not None and read[0].is_file() and np.array_equal(labels, read[1]):
            entry[side] = relative_path(read[0], path.parent)
        else:
            entry[side] = [int(v) for v in labels]
    entry["names"] = {str(k): v for k, v in spec.names.items()}
    return entry


def relative_path(target: Path, base: Path) -> str:
    """``target`` relative to the folder ``base`` (absolute across drives)."""
    try:
        return os.path.relpath(target.resolve(), base.resolve())
    except ValueError:  # another drive on Windows
        return str(target.resolve())
