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

from embryo_viewer.core.mesh import Mesh
from embryo_viewer.core.partitioned import PartitionSpec, check_partitions
from embryo_viewer.errors import InputError, ProjectError

__all__ = ["parse_partitions", "partition_files", "partitions_entry", "relative_path"]


def _labels(value: Any, path: Path, side: str) -> np.ndarray:
    """One side of 'partitions': an inline list, a .npy file or a text file of integers."""
    where = f"{path}: partitions.{side}"
    if isinstance(value, list):
        if not all(isinstance(v, int) and not isinstance(v, bool) for v in value):
            raise ProjectError(f"{where} must be a list of integers (one per face)")
        return np.array(value, dtype=np.int64)
    if not isinstance(value, str):
        raise ProjectError(f"{where} must be a list of integers or a file name")
    f = Path(value) if Path(value).is_absolute() else path.parent / value
    if not f.exists():
        raise ProjectError(f"{where}: no such file {f}")
    try:
        if f.suffix == ".npy":
            arr = np.load(f, allow_pickle=False)
        else:
            arr = np.loadtxt(f, dtype=np.float64, ndmin=1)
    except (ValueError, OSError) as exc:
        raise ProjectError(f"{where}: cannot read {f} ({exc})") from exc
    arr = np.asarray(arr).ravel()
    if arr.size and not np.all(np.equal(np.mod(arr, 1), 0)):
        raise ProjectError(f"{where}: {f} must hold integers (one partition id per face)")
    return arr.astype(np.int64)


def parse_partitions(raw: Any, path: Path, source: Mesh, target: Mesh) -> PartitionSpec:
    """Validate the "partitions" entry -> PartitionSpec (ProjectError says what and where)."""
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
        check_partitions(source, target, spec, where=str(path))
    except InputError as exc:
        raise ProjectError(str(exc)) from exc
    return spec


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
