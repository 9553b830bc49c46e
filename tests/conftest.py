"""Shared fixtures: small meshes and the bundled demo project."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
DEMO = ROOT / "resources" / "demo" / "limb" / "limb.evp.json"


@pytest.fixture(autouse=True)
def _morph_caches(
    tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Morph caches are written to a folder of the test's own, never into resources/
    (the shipped caches beside the bundled projects are still read)."""
    folder = tmp_path_factory.mktemp("morph-cache")
    monkeypatch.setenv("EMBRYO_VIEWER_CACHE_DIR", str(folder))


@pytest.fixture
def demo_project_path() -> Path:
    return DEMO


def tetrahedron() -> tuple[np.ndarray, np.ndarray]:
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return V, F


def limb_landmarks(n: int = 18, seed: int = 0) -> np.ndarray:
    """Points spread like landmarks along a limb: (n, 3), mostly along +y."""
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.normal(0, 0.3, n), np.linspace(0, 4, n), rng.normal(0, 0.3, n)])


def limb_cloud(n: int = 400, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.normal(0, 0.3, n), rng.uniform(0, 4, n), rng.normal(0, 0.3, n)])


#: the files of the bundled stage pair 19 -> 20, whose partitions are read from files
PAIR_FILES = (
    "stage19.ply",
    "stage20.ply",
    "stage19_20.evp.json",
    "stage20.partitions.txt",
    "stage19_20.source-partitions.txt",
)
SERIES = Path(__file__).resolve().parents[1] / "resources" / "embryo"


def copy_pair(folder: Path) -> Path:
    """Copy the stage pair 19 -> 20 into ``folder``; returns its project file."""
    import shutil

    folder.mkdir(parents=True, exist_ok=True)
    for name in PAIR_FILES:
        shutil.copy(SERIES / name, folder / name)
    return folder / "stage19_20.evp.json"
