"""Project files (``*.evp.json``): two meshes, landmark pairs, observed edges.

Format (version 1, documented in ``docs/project-format.md``)::

    {
      "format": "embryo-viewer-project",
      "version": 1,
      "source": {"mesh": "source.ply"},
      "target": {"mesh": "target.ply"},
      "landmarks": [{"name": "elbow_1", "source": [x, y, z], "target": [x, y, z]}],
      "observed_edges": [[12, 13], [40, 41]]
    }

Mesh paths are relative to the project file. Landmarks are snapped to the
nearest point of their surface; one farther than 5% of the bounding-box
diagonal is an error naming it. Keys the program does not know are kept on
save. Saving is atomic.
"""

from __future__ import annotations

import copy
import json
import os
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.geometry.closest import closest_points
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.trajectory import CORRECTIONS
from embryo_viewer.errors import InputError, ProjectError
from embryo_viewer.io.atomic import atomic_write_text
from embryo_viewer.io.jsonfile import read_json_object
from embryo_viewer.io.meshes import read_mesh
from embryo_viewer.io.partitions import (
    parse_partitions,
    partition_files,
    partitions_entry,
    relative_path,
)

__all__ = [
    "FORMAT",
    "SNAP_TOLERANCE",
    "VERSION",
    "Landmark",
    "Project",
    "load_project",
    "new_project",
    "save_project",
    "snap_landmarks",
]

FORMAT = "embryo-viewer-project"
VERSION = 1
#: a landmark farther than this fraction of the bounding-box diagonal from its surface is an error
SNAP_TOLERANCE = 0.05


@dataclass
class Landmark:
    """A named landmark: its positions (3,) float64 in model units on the source and on
    the target. One side may be missing (None): the landmark is then *unpaired*, shown
    and flagged, and left out of the fit until its other side is placed."""

    name: str
    source: np.ndarray | None
    target: np.ndarray | None

    @property
    def paired(self) -> bool:
        return self.source is not None and self.target is not None


@dataclass
class Project:
    """A loaded project.

    Attributes:
        path: the project file (None for a project not yet saved).
        source_path, target_path: the mesh files.
        source, target: the meshes.
        landmarks: landmark pairs, snapped to their surfaces.
        observed_edges: (q, 2) int64 source vertex pairs for Fig. 4.
        extra: keys of the file that this version does not use (kept on save).
        partitions: the partition labels and names, as edited.
        partition_files: per side, the labels file the partitions were read from and
            its labels as read; a side whose labels are unchanged is saved as a
            reference to that file (relative to where the project is saved), an
            edited side inline.
    """

    path: Path | None
    source_path: Path
    target_path: Path
    source: Mesh
    target: Mesh
    landmarks: list[Landmark] = field(default_factory=list)
    observed_edges: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), dtype=np.int64))
    extra: dict[str, Any] = field(default_factory=dict)
    partitions: PartitionSpec | None = None
    partition_files: dict[str, tuple[Path, np.ndarray]] = field(default_factory=dict)

    @property
    def landmark_names(self) -> list[str]:
        """The names of all landmarks, paired or not."""
        return [lm.name for lm in self.landmarks]

    @property
    def paired_names(self) -> list[str]:
        """The names of the paired landmarks, in the order of :meth:`landmark_arrays`."""
        return [lm.name for lm in self.landmarks if lm.paired]

    def landmark_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """Source and target positions of the paired landmarks, each (k, 3) float64."""
        pairs = [lm for lm in self.landmarks if lm.paired]
        if not pairs:
            return np.zeros((0, 3)), np.zeros((0, 3))
        src = np.array([lm.source for lm in pairs], dtype=np.float64)
        dst = np.array([lm.target for lm in pairs], dtype=np.float64)
        return src, dst

    @property
    def mend_folds(self) -> bool:
        """Whether the morphs mend pleats too (``"mending": {"folds": true}`` in the
        project file; slower)."""
        return bool(self.extra.get("mending", {}).get("folds", False))

    @mend_folds.setter
    def mend_folds(self, value: bool) -> None:
        self.extra["mending"] = {**self.extra.get("mending", {}), "folds": bool(value)}

    @property
    def correction(self) -> str:
        """The forms of the correction the proposed trajectory may take
        (``"trajectory": {"correction": "auto"}`` in the project file; "additive" is the
        paper's form, see :data:`~embryo_viewer.core.morph.trajectory.CORRECTIONS`)."""
        return str(self.extra.get("trajectory", {}).get("correction", "auto"))

    @correction.setter
    def correction(self, value: str) -> None:
        self.extra["trajectory"] = {**self.extra.get("trajectory", {}), "correction": value}

    def snapshot(self) -> Project:
        """A copy to build from while this one goes on being edited: its own
        landmarks, partitions, settings and observed edges (the meshes, never edited,
        are shared)."""
        spec = self.partitions
        return replace(
            self,
            landmarks=[
                Landmark(
                    lm.name,
                    None if lm.source is None else np.array(lm.source),
                    None if lm.target is None else np.array(lm.target),
                )
                for lm in self.landmarks
            ],
            observed_edges=np.array(self.observed_edges),
            extra=copy.deepcopy(self.extra),
            partitions=None
            if spec is None
            else PartitionSpec(spec.source.copy(), spec.target.copy(), dict(spec.names)),
            partition_files=dict(self.partition_files),
        )

    def side_points(self, side: str) -> tuple[np.ndarray, list[int]]:
        """The (p, 3) positions on ``side`` of the landmarks that have one there, and
        their indices in :attr:`landmarks`."""
        idx = [i for i, lm in enumerate(self.landmarks) if getattr(lm, side) is not None]
        pts = np.array([getattr(self.landmarks[i], side) for i in idx], dtype=np.float64)
        return pts.reshape(-1, 3), idx


def _where(path: Path, key: str) -> str:
    return f"{path}: {key}"


def _vector(value: Any, path: Path, key: str) -> np.ndarray:
    ok = isinstance(value, list) and len(value) == 3
    ok = ok and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
    if not ok:
        raise ProjectError(f"{_where(path, key)} must be a list of 3 numbers, got {value!r}")
    arr = np.array(value, dtype=np.float64)
    if not np.isfinite(arr).all():
        raise ProjectError(f"{_where(path, key)} has a non-finite coordinate")
    return arr


def snap_landmarks(
    mesh: Mesh, points: np.ndarray, names: list[str], side: str, where: str
) -> np.ndarray:
    """Snap ``points`` (k, 3) to the nearest surface points of ``mesh``.

    Raises:
        ProjectError: a landmark farther than :data:`SNAP_TOLERANCE` of the
            bounding-box diagonal from the surface.
    """
    if len(points) == 0:
        return np.zeros((0, 3))
    snapped, _, dist = closest_points(mesh.V, mesh.F, points)
    limit = SNAP_TOLERANCE * mesh.bbox_diagonal
    far = np.flatnonzero(dist > limit)
    if far.size:
        i = int(far[0])
        raise ProjectError(
            f"{where}: landmark {names[i]!r} is {dist[i]:.4g} from the {side} surface, more "
            f"than {SNAP_TOLERANCE:.0%} of its bounding-box diagonal ({limit:.4g}); is it on "
            "the right mesh?"
        )
    return snapped


def _read_json(path: Path) -> dict[str, Any]:
    return read_json_object(path, "project file", ProjectError)


def _mesh_entry(data: dict[str, Any], side: str, path: Path) -> Path:
    entry = data.get(side)
    if not isinstance(entry, dict) or not isinstance(entry.get("mesh"), str):
        raise ProjectError(f"{path}: '{side}' must be an object with a 'mesh' file name")
    mesh_path = Path(entry["mesh"])
    return mesh_path if mesh_path.is_absolute() else (path.parent / mesh_path)


def _read_mesh_once(path: Path, meshes: dict[tuple[Path, int, int], Mesh] | None) -> Mesh:
    if meshes is None:
        return read_mesh(path)
    try:
        info = path.stat()
        key = (path.resolve(), info.st_size, info.st_mtime_ns)
    except OSError:
        return read_mesh(path)  # (names the file)
    if key not in meshes:
        meshes[key] = read_mesh(path)
    return meshes[key]


def load_project(
    path: str | os.PathLike[str], meshes: dict[tuple[Path, int, int], Mesh] | None = None
) -> Project:
    """Read, validate and load a project file and its meshes.

    ``meshes``: meshes already read, by (resolved path, size, modification time), shared
    with the projects read before (a chain's stage is one pair's target and the next
    one's source); the meshes this call reads are added.

    Raises:
        ProjectError: wrong format, newer version, malformed file or entries.
        MeshError: a mesh that cannot be read.
    """
    p = Path(path)
    data = _read_json(p)
    _check_version(data, p)
    src_path = _mesh_entry(data, "source", p)
    dst_path = _mesh_entry(data, "target", p)
    source = _read_mesh_once(src_path, meshes)
    target = _read_mesh_once(dst_path, meshes)
    landmarks = _landmarks(data, p, source, target)
    _check_settings(data, p)
    edges = parse_observed_edges(data.get("observed_edges", []), source, str(p))
    spec = None
    files: dict[str, tuple[Path, np.ndarray]] = {}
    if "partitions" in data:
        spec = parse_partitions(data["partitions"], p, source, target)
        files = partition_files(data["partitions"], p, spec)
    # "partitions" is the project's own: saved from what was edited, never kept as read
    known = {"format", "version", "source", "target", "landmarks", "observed_edges", "partitions"}
    extra = {k: v for k, v in data.items() if k not in known}
    # keep unknown keys inside the known objects too
    for side in ("source", "target"):
        rest = {k: v for k, v in data[side].items() if k != "mesh"}
        if rest:
            extra.setdefault("_side_extra", {})[side] = rest
    return Project(p, src_path, dst_path, source, target, landmarks, edges, extra, spec, files)


def _check_version(data: dict[str, Any], p: Path) -> None:
    """Raise ProjectError unless ``data`` is a project of a version this program reads."""
    fmt = data.get("format")
    if fmt != FORMAT:
        raise ProjectError(f"{p}: 'format' is {fmt!r}, expected {FORMAT!r}")
    version = data.get("version")
    if not isinstance(version, int) or isinstance(version, bool) or version < 1:
        raise ProjectError(f"{p}: 'version' must be a positive integer, got {version!r}")
    if version > VERSION:
        raise ProjectError(
            f"{p}: project version {version} is newer than this program supports "
            f"(version {VERSION}); update embryo-viewer"
        )


def _landmarks(data: dict[str, Any], p: Path, source: Mesh, target: Mesh) -> list[Landmark]:
    """The project's landmarks, each side snapped to its surface (one side may be
    missing: an unpaired landmark)."""
    raw = data.get("landmarks", [])
    if not isinstance(raw, list):
        raise ProjectError(f"{p}: 'landmarks' must be a list")
    names: list[str] = []
    points: dict[str, list[tuple[int, np.ndarray]]] = {"source": [], "target": []}
    for i, item in enumerate(raw):
        key = f"landmarks[{i}]"
        if not isinstance(item, dict):
            raise ProjectError(f"{_where(p, key)} must be an object")
        name = item.get("name", f"landmark_{i + 1}")
        if not isinstance(name, str) or not name:
            raise ProjectError(f"{_where(p, key)}: 'name' must be a non-empty string")
        if name in names:
            raise ProjectError(f"{_where(p, key)}: landmark name {name!r} is used twice")
        if item.get("source") is None and item.get("target") is None:
            raise ProjectError(
                f"{_where(p, key)} ({name!r}) has neither a 'source' nor a 'target' position"
            )
        names.append(name)
        for side in ("source", "target"):
            if item.get(side) is not None:
                points[side].append((i, _vector(item[side], p, f"{key}.{side} ({name!r})")))
    placed: dict[str, list[np.ndarray | None]] = {}
    for side, mesh in (("source", source), ("target", target)):
        idx = [i for i, _ in points[side]]
        arr = np.array([v for _, v in points[side]]).reshape(-1, 3)
        snapped = snap_landmarks(mesh, arr, [names[i] for i in idx], side, str(p))
        placed[side] = [None] * len(names)
        for i, v in zip(idx, snapped, strict=True):
            placed[side][i] = v
    return [Landmark(n, placed["source"][i], placed["target"][i]) for i, n in enumerate(names)]


def _check_settings(data: dict[str, Any], p: Path) -> None:
    """Raise ProjectError unless the mending and trajectory settings are well formed."""
    mending = data.get("mending", {})
    if not isinstance(mending, dict) or not isinstance(mending.get("folds", False), bool):
        raise ProjectError(f"{p}: 'mending' must be an object like {{\"folds\": true}}")
    trajectory = data.get("trajectory", {})
    if not isinstance(trajectory, dict) or trajectory.get("correction", "auto") not in CORRECTIONS:
        raise ProjectError(
            f"{p}: 'trajectory' must be an object like {{\"correction\": \"auto\"}} with "
            f"correction one of {', '.join(CORRECTIONS)}"
        )


def new_project(
    source_path: str | os.PathLike[str], target_path: str | os.PathLike[str]
) -> Project:
    """A new, unsaved project of two mesh files (no landmarks, no partitions yet).

    Raises:
        MeshError: a mesh that cannot be read (the message names the file).
    """
    src, dst = Path(source_path).resolve(), Path(target_path).resolve()
    return Project(None, src, dst, read_mesh(src), read_mesh(dst))


def parse_observed_edges(raw: Any, source: Mesh, where: str) -> np.ndarray:
    """Validate observed edges: a list of [i, j] source vertex index pairs -> (q, 2) int64."""
    if not isinstance(raw, list):
        raise ProjectError(f"{where}: 'observed_edges' must be a list of [i, j] pairs")
    out = []
    for k, pair in enumerate(raw):
        ok = isinstance(pair, list) and len(pair) == 2
        ok = ok and all(isinstance(v, int) and not isinstance(v, bool) for v in pair)
        if not ok:
            raise ProjectError(
                f"{where}: observed_edges[{k}] must be [i, j] integers, got {pair!r}"
            )
        i, j = pair
        for v in (i, j):
            if not 0 <= v < source.n_vertices:
                raise ProjectError(
                    f"{where}: observed_edges[{k}] = {pair}: vertex {v} is out of range (the "
                    f"source has {source.n_vertices} vertices)"
                )
        if i == j:
            raise ProjectError(f"{where}: observed_edges[{k}] = {pair} joins a vertex to itself")
        out.append((i, j))
    return np.array(out, dtype=np.int64).reshape(-1, 2)


def project_dict(project: Project, path: Path) -> dict[str, Any]:
    """The JSON object for ``project`` saved at ``path`` (mesh paths relative to it)."""
    extra = dict(project.extra)
    side_extra = extra.pop("_side_extra", {})
    data: dict[str, Any] = {"format": FORMAT, "version": VERSION}
    for side, mesh_path in (("source", project.source_path), ("target", project.target_path)):
        data[side] = {"mesh": relative_path(mesh_path, path.parent), **side_extra.get(side, {})}
    data["landmarks"] = [
        {"name": lm.name}
        | {
            side: [float(v) for v in getattr(lm, side)]
            for side in ("source", "target")
            if getattr(lm, side) is not None
        }
        for lm in project.landmarks
    ]
    data["observed_edges"] = [[int(i), int(j)] for i, j in project.observed_edges]
    if project.partitions is not None:
        data["partitions"] = partitions_entry(project.partitions, project.partition_files, path)
    for k, v in extra.items():
        data.setdefault(k, v)
    return data


def save_project(project: Project, path: str | os.PathLike[str] | None = None) -> Path:
    """Save ``project`` (to ``path`` or its own path) atomically; returns the path."""
    if path is None and project.path is None:
        raise InputError("the project has no file name yet; give one to save it")
    p = Path(path) if path is not None else project.path
    assert p is not None
    atomic_write_text(p, json.dumps(project_dict(project, p), indent=2) + "\n")
    project.path = p
    return p
