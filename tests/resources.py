"""Where the bundled resources are, and copies of them to edit in a test."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


DEMO = ROOT / "resources" / "demo" / "limb" / "limb.evp.json"


#: the files of the bundled stage pair 19 -> 20, whose partitions are read from files
PAIR_FILES = (
    "stage19.ply",
    "stage20.ply",
    "stage19_20.evp.json",
    "stage20.partitions.txt",
    "stage19_20.source-partitions.txt",
)


SERIES = Path(__file__).resolve().parents[1] / "resources" / "embryo"
#: the bundled chain of stages 13 -> 23
CHAIN = SERIES / "chain_13_23.evc.json"


def series_landmarks(name: str) -> dict[str, np.ndarray]:
    """A bundled model's landmarks (``name``: its ``*.landmarks.json`` in the series),
    name -> (3,) float64."""
    data = json.loads((SERIES / name).read_text())
    return {d["name"]: np.array(d["position"]) for d in data["landmarks"]}


def copy_pair(folder: Path) -> Path:
    """Copy the stage pair 19 -> 20 into ``folder``; returns its project file."""
    import shutil

    folder.mkdir(parents=True, exist_ok=True)
    for name in PAIR_FILES:
        shutil.copy(SERIES / name, folder / name)
    return folder / "stage19_20.evp.json"


def short_chain(folder: Path, stages: int) -> Path:
    """The bundled chain's first ``stages`` stages (13, 14, ...) with their pairs'
    projects, meshes, partitions and saved builds copied into ``folder``; returns the
    chain file."""
    import json
    import shutil

    chain = json.loads((SERIES / "chain_13_23.evc.json").read_text())
    chain["stages"], chain["projects"] = chain["stages"][:stages], chain["projects"][:stages - 1]
    numbers = [s["stage"] for s in chain["stages"]]
    names = [f"stage{n}.ply" for n in numbers] + [f"stage{n}.partitions.txt" for n in numbers]
    for project in chain["projects"]:
        names += [project, project.replace(".evp.json", ".morphs.npz")]
    for name in names:
        shutil.copy(SERIES / name, folder / name)
    path = folder / "chain.evc.json"
    path.write_text(json.dumps(chain))
    return path
