"""The generator: determinism, regeneration of the bundled files, the demo and fig2 commands."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.cli import main
from embryo_viewer.io.meshes import read_mesh
from embryo_viewer.models.embryo import generate_stage
from embryo_viewer.models.sdf import Capsule, Ellipsoid, smooth_min

SERIES = Path(__file__).resolve().parents[2] / "resources" / "embryo"


def test_same_parameters_same_mesh() -> None:
    a, b = generate_stage(15, faces=8000), generate_stage(15, faces=8000)
    assert np.array_equal(a.mesh.V, b.mesh.V) and np.array_equal(a.mesh.F, b.mesh.F)
    assert np.array_equal(a.partitions, b.partitions)
    assert list(a.landmarks) == list(b.landmarks)
    assert all(np.array_equal(a.landmarks[k], b.landmarks[k]) for k in a.landmarks)
    assert a.metadata == b.metadata
    assert a.mesh.n_faces == 8000


def _same_numbers(a: object, b: object, where: str) -> None:
    """JSON values ``a`` and ``b`` equal, their floats to 1e-12 (the last bits of the
    floating point differ between processors: numpy and BLAS pick their kernels by the
    CPU)."""
    if isinstance(a, dict) and isinstance(b, dict):
        assert list(a) == list(b), where
        for k in a:
            _same_numbers(a[k], b[k], f"{where}/{k}")
    elif isinstance(a, list) and isinstance(b, list):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _same_numbers(x, y, f"{where}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(float(a) - float(b)) <= 1e-12 * max(1.0, abs(float(b))), where  # type: ignore[arg-type]
    else:
        assert a == b, where


@pytest.mark.slow
def test_regeneration_reproduces_the_bundled_series(tmp_path: Path) -> None:
    """The same files, the same meshes (faces exactly, vertices to 1e-12), the same
    landmarks and metadata; on one machine bit for bit (the test above)."""
    assert main(["demo", "--out", str(tmp_path)]) == 0
    # (the saved builds beside the projects come from `make caches`, not the generator)
    bundled = sorted(p.name for p in SERIES.iterdir() if not p.name.endswith(".morphs.npz"))
    assert sorted(p.name for p in tmp_path.iterdir()) == bundled
    for name in bundled:
        new, old = tmp_path / name, SERIES / name
        if name.endswith(".ply"):
            a, b = read_mesh(new), read_mesh(old)
            assert np.array_equal(a.F, b.F), name
            np.testing.assert_allclose(a.V, b.V, rtol=0, atol=1e-12, err_msg=name)
        elif name.endswith(".json"):
            _same_numbers(json.loads(new.read_text()), json.loads(old.read_text()), name)
        else:
            assert new.read_bytes() == old.read_bytes(), name


def test_fig2_command(tmp_path: Path) -> None:
    csv = tmp_path / "f2.csv"
    assert main(["fig2", "-o", str(tmp_path / "f2.png"), "--csv", str(csv)]) == 0
    assert (tmp_path / "f2.png").read_bytes()[:4] == b"\x89PNG"
    rows = csv.read_text().splitlines()
    assert rows[0] == "stage,hand,arm,forearm,upper_arm,tail"
    assert len(rows) == 12


def test_demo_bad_faces(capsys: pytest.CaptureFixture) -> None:
    assert main(["demo", "--out", "x", "--faces", "10"]) == 2
    assert "--faces must be between" in capsys.readouterr().err


def test_fig2_without_a_series(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["fig2", str(tmp_path)]) == 2
    assert "no models.json" in capsys.readouterr().err


def test_primitives() -> None:
    cap = Capsule("x", 0.0, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), 0.1, 0.1)
    np.testing.assert_allclose(
        cap.distance(np.array([[0.5, 0.3, 0.0], [2.0, 0.0, 0.0]])), [0.2, 0.9]
    )
    ell = Ellipsoid("x", 0.0, (0.0, 0.0, 0.0), (1.0, 2.0, 3.0))
    np.testing.assert_allclose(
        ell.distance(np.array([[0.0, 2.0, 0.0], [0.0, 0.0, 4.0]])), [0.0, 1.0], atol=1e-12
    )
    a, b = np.array([0.0, 1.0]), np.array([1.0, 1.0])
    assert np.all(smooth_min(a, b, 0.5) <= np.minimum(a, b))
    np.testing.assert_allclose(smooth_min(a, b, 0.0), np.minimum(a, b))
