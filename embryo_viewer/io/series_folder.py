"""Reading a written series folder (``models.json`` and what it names), checked: every
file a regular file, every entry of the index of the kind it must be, each error one
line naming the file and the key."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.errors import InputError
from embryo_viewer.io.jsonfile import positive_number, read_json_object
from embryo_viewer.io.meshes import read_mesh

__all__ = ["SeriesModel", "read_series"]

INDEX = "models.json"


@dataclass(frozen=True)
class SeriesModel:
    """One model of a series: its stage, mesh, landmarks by name ((3,) float64 each)
    and its age and crown-rump length (None where not given)."""

    stage: int
    mesh: Mesh
    landmarks: dict[str, np.ndarray]
    age_days: float | None
    crl_mm: float | None


def _text(value: Any, where: str) -> str:
    if not isinstance(value, str) or not value or "\0" in value:
        raise InputError(f"{where} must be a file name")
    return value


def _landmarks(path: Path) -> dict[str, np.ndarray]:
    data = read_json_object(path, "landmarks file")
    raw = data.get("landmarks")
    if not isinstance(raw, list):
        raise InputError(f"{path}: 'landmarks' must be a list of {{name, position}}")
    out = {}
    for i, d in enumerate(raw):
        where = f"{path}: landmarks[{i}]"
        if not isinstance(d, dict) or not isinstance(d.get("name"), str):
            raise InputError(f"{where} must be an object with a 'name'")
        pos = d.get("position")
        if (
            not isinstance(pos, list)
            or len(pos) != 3
            or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in pos)
            or not all(abs(x) < 1e100 for x in pos)
        ):
            raise InputError(f"{where} ({d['name'][:40]!r}): 'position' must be 3 finite numbers")
        out[d["name"]] = np.array(pos, dtype=np.float64)
    return out


def read_series(folder: Path, group: str = "stages") -> list[SeriesModel]:
    """The models of ``group`` ("stages" or "limbs") of the series in ``folder``, by
    stage.

    Raises:
        InputError: no index, or an index, mesh or landmarks file that cannot be used
            (named, with the key).
    """
    index_path = folder / INDEX
    if not index_path.exists():
        raise InputError(f"{folder}: no {INDEX} here; write a series with 'embryo-viewer demo'")
    index = read_json_object(index_path, "series index")
    models = index.get(group)
    if not isinstance(models, dict) or not models:
        raise InputError(f"{index_path}: '{group}' must be an object of models by stage")
    out = []
    for key, entry in models.items():
        where = f"{index_path}: {group}[{key!r}]"
        if not key.isdigit() or len(key) > 3 or not isinstance(entry, dict):
            raise InputError(f"{where} must be a model under its stage number")
        meta = entry.get("metadata", {})
        if not isinstance(meta, dict):
            raise InputError(f"{where}.metadata must be an object")
        mesh = read_mesh(folder / _text(entry.get("mesh"), f"{where}.mesh"))
        points = _landmarks(folder / _text(entry.get("landmarks"), f"{where}.landmarks"))
        age = positive_number(meta.get("age_days"), f"{where}.metadata.age_days")
        crl = meta.get("crown_rump_length_mm")
        crl = positive_number(crl, f"{where}.metadata.crown_rump_length_mm")
        out.append(SeriesModel(int(key), mesh, points, age, crl))
    return sorted(out, key=lambda m: m.stage)
