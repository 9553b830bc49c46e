"""Screenshot regression: off-screen renders against committed baselines.

Refresh the baselines (after a deliberate change of the look) with::

    EMBRYO_VIEWER_REFRESH_BASELINES=1 .venv/bin/python -m pytest tests/app/test_screenshots.py

and look at the new PNGs in tests/app/baseline/ before committing them.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.cli import main

ROOT = Path(__file__).resolve().parents[2]
BASELINE = Path(__file__).resolve().parent / "baseline"
CASES = {
    "demo_t050_all": ["resources/demo/limb/limb.evp.json", "--t", "0.5", "--size", "900x300"],
    "demo_t040_compare": [
        "resources/demo/limb/limb.evp.json",
        "--t",
        "0.4",
        "--compare",
        "--size",
        "600x300",
    ],
}
#: the share of pixels allowed to differ from the baseline (see :func:`differing`)
THRESHOLD = 0.005
#: a pixel differs when no pixel within this many of it in the baseline has all its
#: channels within LEVEL of it (0-255): an edge moved by a pixel or a glyph drawn a
#: little otherwise, as another processor's rasteriser does, is not a difference
SHIFT, LEVEL = 1, 32


def differing(image: np.ndarray, baseline: np.ndarray) -> float:
    """The share of the pixels of ``image`` (h, w, 3) that differ from ``baseline``."""
    a, b = image.astype(np.int16), baseline.astype(np.int16)
    if a.shape != b.shape:
        return 1.0
    h, w = a.shape[:2]
    padded = np.pad(b, ((SHIFT, SHIFT), (SHIFT, SHIFT), (0, 0)), mode="edge")
    best = np.full((h, w), 255, dtype=np.int16)
    for dy in range(2 * SHIFT + 1):
        for dx in range(2 * SHIFT + 1):
            near = np.abs(a - padded[dy : dy + h, dx : dx + w]).max(axis=2)
            np.minimum(best, near, out=best)
    return float(np.mean(best > LEVEL))


def _rgb(path: Path) -> np.ndarray:
    import imageio.v3 as iio

    return np.asarray(iio.imread(path))[..., :3]


@pytest.mark.parametrize("case", sorted(CASES))
def test_screenshot_matches_the_baseline(case: str, tmp_path: Path) -> None:
    args = CASES[case]
    out = tmp_path / f"{case}.png"
    assert main(["screenshot", str(ROOT / args[0]), *args[1:], "-o", str(out)]) == 0
    ref = BASELINE / f"{case}.png"
    if os.environ.get("EMBRYO_VIEWER_REFRESH_BASELINES") == "1":
        shutil.copy(out, ref)
        pytest.skip(f"baseline {ref.name} written: look at it before committing it")
    assert ref.exists(), f"no baseline {ref.name}: refresh the baselines (see above) and commit"
    share = differing(_rgb(out), _rgb(ref))
    assert share < THRESHOLD, f"{case}: {share:.2%} of the pixels differ from its baseline"


def test_a_screenshot_at_another_time_differs_from_the_baseline(tmp_path: Path) -> None:
    """The comparison sees a wrong t (0.6 for 0.5) and a missing pane."""
    args = CASES["demo_t050_all"]
    out = tmp_path / "later.png"
    later = [*args[1:]]
    later[later.index("--t") + 1] = "0.6"
    assert main(["screenshot", str(ROOT / args[0]), *later, "-o", str(out)]) == 0
    ref = _rgb(BASELINE / "demo_t050_all.png")
    assert differing(_rgb(out), ref) > THRESHOLD
    blank = ref.copy()
    blank[:, : ref.shape[1] // 3] = 255  # the source pane gone
    assert differing(blank, ref) > THRESHOLD
    assert differing(ref, ref) == 0.0
