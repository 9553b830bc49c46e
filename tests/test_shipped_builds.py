"""Every shipped build is what the core builds now, number for number.

Saved builds are keyed by the core's BUILD_VERSION, not its code
(embryo_viewer/core/morph/build_version.py): this test holds that version to the numbers. It
builds each project shipped with a saved build from scratch and compares every array and
every value of its record with the shipped one. A change that alters them must raise
BUILD_VERSION and rebuild the shipped builds (`make caches`); a refactor that changes no
number passes and changes no file.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.builds import build_project
from embryo_viewer.core.morph.morph_record import record_of
from embryo_viewer.io.morph_cache import SUFFIX, _entries, morph_key
from embryo_viewer.io.project import load_project

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted((ROOT / "resources").rglob(f"*{SUFFIX}"))


def test_the_shipped_builds_are_found() -> None:
    assert len(SHIPPED) >= 12  # the demo limb, the limb pair, the chain's ten pairs


@pytest.mark.parametrize("cache", SHIPPED, ids=[p.name for p in SHIPPED])
def test_a_shipped_build_is_what_the_core_builds_now(cache: Path) -> None:
    project = load_project(cache.with_name(cache.name.removesuffix(SUFFIX) + ".evp.json"))
    meta, arrays = _entries(cache)
    assert meta["key"] == morph_key(project), f"{cache.name}: its key is stale (make caches)"
    record = record_of(build_project(project))
    assert record is not None
    fresh_meta, fresh_arrays = record
    assert json.loads(json.dumps(fresh_meta)) == meta["record"], (
        f"{cache.name}: the build's record differs: raise BUILD_VERSION and run make caches"
    )
    assert sorted(fresh_arrays) == sorted(arrays)
    for name, array in fresh_arrays.items():
        assert np.array_equal(np.asarray(array), arrays[name]), (
            f"{cache.name}: {name} differs: raise BUILD_VERSION and run make caches"
        )
