"""``embryo-viewer strip``: the series side by side, from the side and from the front."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.cli import main


def _image(path: Path) -> np.ndarray:
    import imageio.v3 as iio

    return np.asarray(iio.imread(path))[..., :3].astype(np.int16)


def test_the_series_from_the_side_and_from_the_front(tmp_path: Path) -> None:
    side, front = tmp_path / "side.png", tmp_path / "front.png"
    assert main(["strip", "-o", str(side)]) == 0
    assert main(["strip", "--view", "frontal", "-o", str(front)]) == 0
    a, b = _image(side), _image(front)
    assert a.shape == b.shape and a.shape[0] > 300
    drawn = (a < 250).any(axis=2)  # not the white background
    assert 0.05 < drawn.mean() < 0.6  # the models are there, titled
    # another view: another picture, though the same tiles and titles
    assert np.mean(np.abs(a - b).max(axis=2) > 32) > 0.02


def test_an_unknown_view_is_refused(capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["strip", "--view", "dorsal"])
    assert exc.value.code == 2
    assert "invalid choice: 'dorsal'" in capsys.readouterr().err


def test_a_limb_is_seen_face_on_from_the_side_asked_for() -> None:
    """``strip --limbs`` shows each limb face on: along the normal of the plane its
    points lie closest to, on the side of the default direction."""
    from embryo_viewer.render import face_on

    rng = np.random.default_rng(0)
    flat = rng.normal(size=(400, 3)) * [1.0, 0.3, 0.02]  # a plate in the x-y plane
    turn = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    normal = turn @ [0.0, 0.0, 1.0]
    for towards in (normal, -normal):
        view = np.array(face_on(flat @ turn.T + 5.0, towards))
        assert view @ towards > 0.999
