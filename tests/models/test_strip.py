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
