"""Chain files (``*.evc.json``): consecutive stage projects strung into one timeline.

Format (version 1, documented in ``docs/project-format.md``)::

    {
      "format": "embryo-viewer-chain",
      "version": 1,
      "stages": [{"stage": 13, "mesh": "stage13.ply", "age_days": 30.0,
                  "crown_rump_length_mm": 5.0}, ...],
      "projects": ["stage13_14.evp.json", ...]
    }

``projects[i]`` morphs ``stages[i]`` into ``stages[i + 1]``; paths are relative
to the chain file. The chain's time ``T`` runs from 0 (the first stage) to
``n - 1`` (the last of ``n`` stages): pair ``k = floor(T)`` at local time
``t = T - k``.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from embryo_viewer.errors import ProjectError
from embryo_viewer.io.jsonfile import positive_number, read_json_object

__all__ = ["CHAIN_FORMAT", "Chain", "ChainStage", "load_chain"]

CHAIN_FORMAT = "embryo-viewer-chain"
CHAIN_VERSION = 1


@dataclass(frozen=True)
class ChainStage:
    """One stage: Carnegie stage number, mesh file, approximate age (days) and
    crown-rump length (mm); the last two may be unknown (None)."""

    stage: int
    mesh: Path
    age_days: float | None
    crl_mm: float | None


@dataclass(frozen=True)
class Chain:
    """A loaded chain: its stages and the project of each consecutive pair."""

    path: Path
    stages: list[ChainStage]
    projects: list[Path]
    description: str = ""

    @property
    def span(self) -> float:
        """The largest chain time T (the number of pairs)."""
        return float(len(self.projects))

    def locate(self, T: float) -> tuple[int, float]:
        """Pair index k and local time t in [0, 1] of chain time T in [0, span]."""
        T = min(max(float(T), 0.0), self.span)
        k = min(int(math.floor(T)), len(self.projects) - 1)
        return k, T - k

    def label(self, T: float) -> str:
        """What the timeline says at chain time T: the stages, age and crown-rump length
        (interpolated linearly between the stages; approximate)."""
        k, t = self.locate(T)
        a, b = self.stages[k], self.stages[k + 1]
        if t <= 1e-9:
            where = f"Carnegie stage {a.stage}"
        elif t >= 1 - 1e-9:
            where = f"Carnegie stage {b.stage}"
        else:
            where = f"Carnegie stage {a.stage} → {b.stage} (t = {t:.2f})"
        parts = [where]
        if a.age_days is not None and b.age_days is not None:
            parts.append(f"≈ {a.age_days + t * (b.age_days - a.age_days):.1f} days")
        if a.crl_mm is not None and b.crl_mm is not None:
            parts.append(f"CRL ≈ {a.crl_mm + t * (b.crl_mm - a.crl_mm):.1f} mm")
        return " · ".join(parts)

    def plain_label(self, T: float) -> str:
        """:meth:`label` in the characters every font has (for text drawn in a 3D view
        or a video, whose fonts lack arrows and ≈)."""
        return self.label(T).replace("→", "->").replace("≈ ", "~").replace(" · ", ", ")

    def mm_per_unit(self, extents: list[float | None]) -> list[float | None]:
        """For true size: each stage's scale, in mm per model unit, that makes its greatest
        extent (``extents[k]``, model units; None where not known yet) its crown-rump
        length. None for a stage without either. Along a pair the scale goes linearly
        from one stage's to the next, as the label's length does."""
        out: list[float | None] = []
        for stage, extent in zip(self.stages, extents, strict=True):
            ok = stage.crl_mm is not None and extent is not None and extent > 0
            out.append(float(stage.crl_mm) / float(extent) if ok else None)  # type: ignore[arg-type]
        return out


def _number(value: Any, where: str) -> float | None:
    """A positive finite number (an age or a length), or None when not given."""
    return positive_number(value, where, ProjectError)


def _check_increasing(p: Path, stages: list[ChainStage]) -> None:
    """Ages and crown-rump lengths, where two consecutive stages give them, increase."""
    for i in range(1, len(stages)):
        a, b = stages[i - 1], stages[i]
        for what, x, y in (
            ("age_days", a.age_days, b.age_days),
            ("crown_rump_length_mm", a.crl_mm, b.crl_mm),
        ):
            if x is not None and y is not None and y <= x:
                raise ProjectError(
                    f"{p}: stages[{i}].{what}: {y:g} is not more than stage {a.stage}'s {x:g}; "
                    "an embryo grows older and longer from stage to stage"
                )


def load_chain(path: str | os.PathLike[str]) -> Chain:
    """Read and check a chain file (the projects themselves are loaded when used).

    Raises:
        ProjectError: malformed file, wrong format or version, a missing project
            file, or a count of projects that does not match the stages.
    """
    p = Path(path)
    data = read_json_object(p, "chain file", ProjectError)
    if not isinstance(data, dict) or data.get("format") != CHAIN_FORMAT:
        raise ProjectError(f"{p}: not a chain file ('format' must be {CHAIN_FORMAT!r})")
    version = data.get("version")
    if not isinstance(version, int) or isinstance(version, bool) or version < 1:
        raise ProjectError(f"{p}: 'version' must be a positive integer, got {version!r}")
    if version > CHAIN_VERSION:
        raise ProjectError(f"{p}: chain version {version} is newer than this program supports")
    raw_stages, raw_projects = data.get("stages"), data.get("projects")
    if not isinstance(raw_stages, list) or len(raw_stages) < 2:
        raise ProjectError(f"{p}: 'stages' must be a list of at least 2 stages")
    stages = []
    for i, st in enumerate(raw_stages):
        where = f"{p}: stages[{i}]"
        if not isinstance(st, dict) or not isinstance(st.get("stage"), int):
            raise ProjectError(f"{where} must be an object with an integer 'stage'")
        mesh = st.get("mesh", "")
        stages.append(
            ChainStage(
                st["stage"],
                p.parent / str(mesh),
                _number(st.get("age_days"), f"{where}.age_days"),
                _number(st.get("crown_rump_length_mm"), f"{where}.crown_rump_length_mm"),
            )
        )
    if not isinstance(raw_projects, list) or len(raw_projects) != len(stages) - 1:
        raise ProjectError(
            f"{p}: 'projects' must list one project per consecutive pair of stages "
            f"({len(stages) - 1} for {len(stages)} stages)"
        )
    for i in range(1, len(stages)):
        prev, cur = stages[i - 1].stage, stages[i].stage
        if cur == prev or cur in [s.stage for s in stages[: i - 1]]:
            raise ProjectError(f"{p}: stages[{i}]: stage {cur} is listed twice")
        if cur < prev:
            raise ProjectError(
                f"{p}: stages[{i}]: stage {cur} comes after stage {prev}; list the stages "
                "in increasing order"
            )
    _check_increasing(p, stages)
    projects: list[Path] = []
    for i, name in enumerate(raw_projects):
        where = f"{p}: projects[{i}] ({stages[i].stage} → {stages[i + 1].stage})"
        if not isinstance(name, str):
            raise ProjectError(f"{p}: projects[{i}] must be a file name")
        f = Path(name) if Path(name).is_absolute() else p.parent / name
        if not f.exists():
            raise ProjectError(f"{where}: no such file {f}")
        if f.resolve() in [q.resolve() for q in projects]:
            raise ProjectError(f"{where}: {f.name} is listed twice")
        _check_pair(f, stages[i], stages[i + 1], where)
        projects.append(f)
    return Chain(p, stages, projects, str(data.get("description", "")))


def _check_pair(f: Path, first: ChainStage, second: ChainStage, where: str) -> None:
    """The project ``f`` must morph ``first`` into ``second``: the stage numbers and mesh
    files it names (when it names them) are the chain's."""
    data = read_json_object(f, "project file", ProjectError)
    for side, stage in (("source", first), ("target", second)):
        entry = data.get(side)
        if not isinstance(entry, dict):
            continue  # loading the project says what is wrong with it
        number = entry.get("stage")
        if isinstance(number, int) and not isinstance(number, bool) and number != stage.stage:
            raise ProjectError(
                f"{where}: {f.name} has stage {number} as its {side}, the chain stage "
                f"{stage.stage}"
            )
        mesh = entry.get("mesh")
        if isinstance(mesh, str) and not stage.mesh.is_dir():  # the chain names one
            own = Path(mesh) if Path(mesh).is_absolute() else f.parent / mesh
            if own.resolve() != stage.mesh.resolve():
                raise ProjectError(
                    f"{where}: {f.name}'s {side} mesh is {own.name}, the chain's stage "
                    f"{stage.stage} mesh is {stage.mesh.name}"
                )
