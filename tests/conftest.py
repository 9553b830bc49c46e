"""Shared fixtures: small meshes and the bundled demo project."""

from __future__ import annotations

from pathlib import Path

import pytest

# first, before any test module imports numpy: the package pins numpy's and OpenBLAS's
# kernels, so that the builds tested are those of every machine (reproducible.py)
import embryo_viewer  # noqa: F401
from tests.resources import DEMO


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
