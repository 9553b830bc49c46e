"""The generator: determinism, regeneration of the bundled files, the demo and fig2 commands."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.cli import main
from embryo_viewer.models.embryo import generate_stage
from embryo_viewer.models.sdf import Capsule, Ellipsoid, smooth_min

SERIES = Path(__file__).resolve().parents[2] / "resources" / "embryo"


def test_same_parameters_same_mesh() -> None:
    a, b = generate_stage(15, faces=8000), generate_stage(15, faces=8000)
    assert np.array_equal(a.mesh.V, b.mesh.V) and np.array_equal(a.mesh.F, b.mesh.F)
    assert np.array_equal(a.partitions, b.partitions)
    assert a.mesh.n_faces == 8000


@pytest.mark.slow
def test_regeneration_reproduces_the_bundled_series(tmp_path: Path) -> None:
    assert main(["demo", "--out", str(tmp_path)]) == 0
    # (the saved builds beside the projects come from `make caches`, not the generator)
    bundled = sorted(p.name for p in SERIES.iterdir() if not p.name.endswith(".morphs.npz"))
    assert sorted(p.name for p in tmp_path.iterdir()) == bundled
    for name in bundled:
        assert (tmp_path / name).read_bytes() == (SERIES / name).read_bytes(), name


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
