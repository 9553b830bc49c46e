"""A build's record (JSON-ready values and named arrays) gives back the same morphs,
whole or partitioned, and a record that does not fit is refused with a RecordError
that says why."""

from __future__ import annotations

import json

import numpy as np
import pytest

from embryo_viewer.core.morph.morph_record import (
    RECORD_VERSION,
    RecordError,
    morphs_from_record,
    record_of,
)
from embryo_viewer.io.morph_cache import read_cache
from embryo_viewer.io.project import load_project
from tests.resources import DEMO, SERIES


def _round_trip(project_path):  # type: ignore[no-untyped-def]
    project = load_project(project_path)
    morphs = read_cache(project)[0]
    assert morphs is not None
    meta, arrays = record_of(morphs)  # type: ignore[misc]
    meta = json.loads(json.dumps(meta))  # as a file holds it
    again = morphs_from_record(meta, dict(arrays), project.source, project.target)
    return project, morphs, again, meta, dict(arrays)


@pytest.mark.parametrize(
    "path", [DEMO, SERIES / "stage13_14.evp.json"], ids=["whole", "partitioned"]
)
def test_a_record_gives_back_the_same_morphs(path) -> None:  # type: ignore[no-untyped-def]
    _, morphs, again, meta, _ = _round_trip(path)
    assert meta["version"] == RECORD_VERSION
    assert sorted(again) == sorted(morphs)
    for method in morphs:
        for t in (0.0, 0.37, 1.0):
            assert np.array_equal(again[method].evaluate(t), morphs[method].evaluate(t))


def test_a_record_that_does_not_fit_is_refused_with_the_reason() -> None:
    project, _, _, meta, arrays = _round_trip(SERIES / "stage13_14.evp.json")
    src, dst = project.source, project.target
    with pytest.raises(RecordError, match="another version"):
        morphs_from_record({**meta, "version": RECORD_VERSION + 1}, arrays, src, dst)
    with pytest.raises(RecordError, match="unknown kind"):
        morphs_from_record({**meta, "kind": "other"}, arrays, src, dst)
    broken = dict(arrays)
    broken["H0"] = broken["H0"].copy()
    broken["H0"][0, 0] = np.nan
    with pytest.raises(RecordError, match="'H0' has a non-finite value"):
        morphs_from_record(meta, broken, src, dst)
    del broken["H0"]
    with pytest.raises(RecordError, match="'H0' is missing"):
        morphs_from_record(meta, broken, src, dst)
    with pytest.raises(RecordError, match="unknown method"):
        morphs_from_record(meta, arrays, src, dst, methods=["nope"])
    # a record of one piece for meshes of their own connectivity
    whole = _round_trip(DEMO)[3]
    with pytest.raises(RecordError, match="own connectivity"):
        morphs_from_record(whole, {}, src, dst)
