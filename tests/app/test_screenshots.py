"""Screenshot regression: off-screen renders against committed baselines.

Refresh the baselines (after a deliberate change of the look) with::

    EMBRYO_VIEWER_REFRESH_BASELINES=1 .venv/bin/python -m pytest tests/app/test_screenshots.py

and look at the new PNGs in tests/app/baseline/ before committing them.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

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
#: mean colour difference allowed (pyvista.compare_images, 0-255 per channel)
THRESHOLD = 2.0


@pytest.mark.parametrize("case", sorted(CASES))
def test_screenshot_matches_the_baseline(case: str, tmp_path: Path) -> None:
    import pyvista as pv

    args = CASES[case]
    out = tmp_path / f"{case}.png"
    assert main(["screenshot", str(ROOT / args[0]), *args[1:], "-o", str(out)]) == 0
    ref = BASELINE / f"{case}.png"
    if os.environ.get("EMBRYO_VIEWER_REFRESH_BASELINES") == "1":
        shutil.copy(out, ref)
        pytest.skip(f"baseline {ref.name} written: look at it before committing it")
    assert ref.exists(), f"no baseline {ref.name}: refresh the baselines (see above) and commit"
    error = pv.compare_images(pv.read(str(out)), pv.read(str(ref)))
    assert error < THRESHOLD, f"{case}: differs from its baseline by {error:.2f}"
