"""The validation suite: the landmark rule on the real limb buds, the known
trajectories, the metrics and the command."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np

from embryo_viewer import validation as val
from embryo_viewer.io.meshes import read_mesh


def test_the_landmark_rule_gives_17_distinct_points_on_every_stage() -> None:
    for stage in (252, 258, 264, 276, 288):
        mesh = read_mesh(val.DATA / f"Limb-rec_{stage}.vtk")
        lm = val.limb_bud_landmarks(mesh)
        assert lm.shape == (17, 3)
        d = np.linalg.norm(lm[:, None] - lm[None], axis=2)
        d[np.diag_indices(17)] = np.inf
        assert d.min() > 1e-3 * mesh.bbox_diagonal, stage
        # the tip stands out of the loop's plane further than any other landmark
        loop = mesh.V[mesh.boundary_vertices]
        normal = np.linalg.svd(loop - loop.mean(axis=0))[2][2]
        height = np.abs((lm - loop.mean(axis=0)) @ normal)
        assert np.argmax(height) == 0


def test_known_cases_come_with_the_same_and_with_other_connectivity() -> None:
    cases = val.known_cases(level=3)
    names = [c.name for c in cases]
    assert len(cases) == 14 and len(set(names)) == 14
    for c in cases:
        assert c.truth is not None
        # the target is the truth's end, on either mesh
        same = "remeshed" not in c.name
        assert c.source.same_connectivity(c.target) == same
        np.testing.assert_allclose(c.truth.apply(c.landmarks_source, 1.0), c.landmarks_target)


def test_a_known_rotation_is_recovered_and_judged_against_the_truth() -> None:
    case = next(c for c in val.known_cases(level=3, names=["rotation"]) if "remeshed" not in c.name)
    res = val.run_case(case)
    prop, lin, truth = res.metrics["proposed"], res.metrics["linear"], res.metrics["truth"]
    assert truth["monotone"] == 1.0 and truth["mid_error"] == 0.0
    assert prop["monotone"] >= truth["monotone"] - 0.02
    assert prop["mid_error"] < 0.005
    # linear interpolation shrinks a rotating body halfway and comes back
    assert lin["overshoot"] > 0.05 and prop["overshoot"] < 0.005
    assert lin["monotone"] < 0.5
    assert res.chosen["proposed"] == "affine"


def test_the_validate_command_writes_its_table(tmp_path) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "v.json"
    md = tmp_path / "v.md"
    png = tmp_path / "v.png"
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "embryo_viewer.cli",
            "validate",
            "--cases",
            "known",
            "--only",
            "bend",
            "--json",
            str(out),
            "--markdown",
            str(md),
            "--plot",
            str(png),
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert res.returncode == 0, res.stderr
    rows = json.loads(out.read_text())["rows"]
    cases = {r["case"] for r in rows}
    assert cases == {"bend", "bend (remeshed)"}
    assert {r["method"] for r in rows} == {"linear", "proposed", "arap", "truth"}
    by = {(r["case"], r["method"]): r for r in rows}
    for case in cases:
        assert by[(case, "proposed")]["monotone"] >= by[(case, "linear")]["monotone"]
    assert "| bend | proposed |" in md.read_text()
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_a_case_with_nothing_to_judge_its_middle_against_prints_a_dash() -> None:
    metrics = {
        "monotone": 0.5,
        "robust": 0.6,
        "mid_error": None,
        "overshoot": 0.0,
        "flips": 2.0,
        "end_error": 0.0,
        "seconds": 1.0,
    }
    r = val.CaseResult("stage13_14", "bundled", {"linear": metrics})
    assert "| stage13_14 | linear | 0.500 | 0.600 | – | 0.000 | 2 |" in val.table_markdown([r])
    json.dumps(val.table_rows([r]), allow_nan=False)  # strict JSON
