"""Writing the bundled series: meshes, landmarks, partitions, projects, the chain.

Synthetic models, not medical data. Layout of the output folder::

    models.json                 index: every model with its files and metadata
    stage13.ply ... stage23.ply whole-embryo meshes (normalised units)
    stageNN.landmarks.json      {"landmarks": [{"name", "position"}], "metadata": {...}}
    stageNN.mrk.json            the same points as a 3D Slicer markups file
    stageNN.partitions.txt      one partition id per face (see PARTITION_NAMES)
    limb18.ply, limb23.ply      the right upper limb cut at the shoulder (+ landmarks, markups)
    limb_18_23.evp.json         the paper's Fig. 4 / 5 experiment
    stage13_14.evp.json ...     one project per consecutive stage pair
    chain_13_23.evc.json        the chain 13 -> 23: the ordered list of those projects

Every file is written deterministically (same parameters, same bytes).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from embryo_viewer.io.atomic import atomic_write_text
from embryo_viewer.io.markups import write_markups
from embryo_viewer.io.meshes import write_ply
from embryo_viewer.models.anatomy import STAGES
from embryo_viewer.models.embryo import (
    DEFAULT_FACES,
    PARTITION_NAMES,
    StageModel,
    generate_stage,
)
from embryo_viewer.models.limb_pair import LIMB_FACES, LIMB_STAGES, generate_limb

__all__ = ["CHAIN_FORMAT", "write_series"]

CHAIN_FORMAT = "embryo-viewer-chain"
NOTE = "synthetic model, not medical data"
TRUNK_DORSAL, TAIL = 1, 7


def _json(path: Path, data: Any) -> None:
    atomic_write_text(path, json.dumps(data, indent=2) + "\n")


def _round(p: np.ndarray) -> list[float]:
    return [round(float(v), 12) for v in p]


def _write_model(out: Path, stem: str, model: StageModel) -> dict[str, Any]:
    write_ply(out / f"{stem}.ply", model.mesh.V, model.mesh.F)
    _json(
        out / f"{stem}.landmarks.json",
        {
            "landmarks": [{"name": k, "position": _round(v)} for k, v in model.landmarks.items()],
            "metadata": model.metadata,
        },
    )
    write_markups(out / f"{stem}.mrk.json", model.landmarks, f"{stem} landmarks ({NOTE})")
    entry: dict[str, Any] = {
        "mesh": f"{stem}.ply",
        "landmarks": f"{stem}.landmarks.json",
        "markups": f"{stem}.mrk.json",
        "vertices": model.mesh.n_vertices,
        "faces": model.mesh.n_faces,
        "metadata": model.metadata,
    }
    if stem.startswith("stage"):
        atomic_write_text(
            out / f"{stem}.partitions.txt", "\n".join(map(str, model.partitions)) + "\n"
        )
        entry["partitions"] = f"{stem}.partitions.txt"
    return entry


def _project(
    out: Path,
    name: str,
    src_stem: str,
    dst_stem: str,
    src: StageModel,
    dst: StageModel,
    description: str,
    partitions: dict[str, Any] | None = None,
    observed: list[list[int]] | None = None,
    mending: dict[str, Any] | None = None,
) -> None:
    common = [k for k in src.landmarks if k in dst.landmarks]
    data: dict[str, Any] = {
        "format": "embryo-viewer-project",
        "version": 1,
        "description": f"{description} ({NOTE})",
        "source": {"mesh": f"{src_stem}.ply", "stage": src.stage},
        "target": {"mesh": f"{dst_stem}.ply", "stage": dst.stage},
        "landmarks": [
            {"name": k, "source": _round(src.landmarks[k]), "target": _round(dst.landmarks[k])}
            for k in common
        ],
    }
    if observed:
        data["observed_edges"] = observed
    if partitions:
        data["partitions"] = partitions
    if mending:
        data["mending"] = mending
    _json(out / name, data)


def _pair_partitions(out: Path, a: StageModel, b: StageModel) -> dict[str, Any]:
    """Partition files for the pair a -> b: a tail that is gone in b joins the dorsal trunk."""
    src = f"stage{a.stage}.partitions.txt"
    dst = f"stage{b.stage}.partitions.txt"
    if (a.partitions == TAIL).any() and not (b.partitions == TAIL).any():
        merged = np.where(a.partitions == TAIL, TRUNK_DORSAL, a.partitions)
        src = f"stage{a.stage}_{b.stage}.source-partitions.txt"
        atomic_write_text(out / src, "\n".join(map(str, merged)) + "\n")
    present = set(np.unique(b.partitions).tolist())
    names = {str(k): v for k, v in PARTITION_NAMES.items() if k in present}
    return {"source": src, "target": dst, "names": names}


def _limb_project(out: Path, limbs: dict[int, StageModel]) -> None:
    """The limb pair's project (the paper's Fig. 4 and 5)."""
    a, b = LIMB_STAGES
    _project(
        out,
        f"limb_{a}_{b}.evp.json",
        f"limb{a}",
        f"limb{b}",
        limbs[a],
        limbs[b],
        f"right upper limb, stage {a} to {b}, 18 landmarks (the paper's Fig. 4 and 5)",
        observed=limbs[a].observed_edges,
    )


def _stage_projects(out: Path, models: dict[int, StageModel]) -> None:
    """A project per consecutive pair of stages, and the chain of them all."""
    pairs = []
    for s0, s1 in zip(STAGES[:-1], STAGES[1:], strict=True):
        name = f"stage{s0}_{s1}.evp.json"
        _project(
            out,
            name,
            f"stage{s0}",
            f"stage{s1}",
            models[s0],
            models[s1],
            f"whole embryo, stage {s0} to {s1}",
            partitions=_pair_partitions(out, models[s0], models[s1]),
            # pleat-free W(1) (about 1 s more a pair at 30,000 faces); not on the limb
            # pair, whose pleats are between digits thinner than a source edge
            mending={"folds": True},
        )
        pairs.append(name)
    stages = [
        {
            "stage": s,
            "mesh": f"stage{s}.ply",
            "age_days": models[s].metadata["age_days"],
            "crown_rump_length_mm": models[s].metadata["crown_rump_length_mm"],
        }
        for s in STAGES
    ]
    _json(
        out / f"chain_{STAGES[0]}_{STAGES[-1]}.evc.json",
        {
            "format": CHAIN_FORMAT,
            "version": 1,
            "description": f"whole embryo, stages {STAGES[0]} to {STAGES[-1]} ({NOTE})",
            "stages": stages,
            "projects": pairs,
        },
    )


def _generated(
    out: Path,
    stages: Sequence[int],
    make: Callable[[int], StageModel],
    stem: str,
    entries: dict[str, Any],
    step: Callable[[str], None],
) -> dict[int, StageModel]:
    """Each of ``stages`` generated by ``make`` and written as ``{stem}{stage}``, its
    index entry in ``entries``; ``step(what)`` after each."""
    models: dict[int, StageModel] = {}
    for stage in stages:
        models[stage] = make(stage)
        entries[str(stage)] = _write_model(out, f"{stem}{stage}", models[stage])
        step(f"{stem} {stage}")
    return models


def write_series(
    out_dir: str | Path,
    faces: int = DEFAULT_FACES,
    limb_faces: int = LIMB_FACES,
    progress: Callable[[int, int, str], None] | None = None,
) -> Path:
    """Generate and write the whole series into ``out_dir``; returns ``models.json``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    total = len(STAGES) + len(LIMB_STAGES)
    index: dict[str, Any] = {
        "format": "embryo-viewer-series",
        "version": 1,
        "description": f"Carnegie stages 13-23, synthetic and anatomically inspired ({NOTE})",
        "faces": faces,
        "partition_names": {str(k): v for k, v in PARTITION_NAMES.items()},
        "stages": {},
        "limbs": {},
    }
    made = 0

    def step(what: str) -> None:
        nonlocal made
        made += 1
        if progress is not None:
            progress(made, total, what)

    models = _generated(
        out, STAGES, lambda s: generate_stage(s, faces), "stage", index["stages"], step
    )
    limbs = _generated(
        out, LIMB_STAGES, lambda s: generate_limb(s, limb_faces), "limb", index["limbs"], step
    )
    _limb_project(out, limbs)
    _stage_projects(out, models)
    atomic_write_text(
        out / "README.txt",
        "embryo-viewer bundled series: Carnegie stages 13-23.\n"
        "SYNTHETIC MODELS - NOT MEDICAL DATA. Anatomically inspired shapes generated by\n"
        "embryo_viewer.models (implicit primitives).\nRegenerate: `embryo-viewer demo --out DIR`.\n"
        "Units: 1 = the distance between the roots of the upper and lower limbs.\n",
    )
    index_path = out / "models.json"
    _json(index_path, index)
    return index_path
