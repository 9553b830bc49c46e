"""The player's script in the package is the bundle of its sources at the pinned npm
versions: rebuilt here, it is the same byte for byte (else `make web-player`)."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "embryo_viewer" / "share" / "web"


def test_the_shipped_player_is_the_bundle_of_its_sources(tmp_path: Path) -> None:
    if not shutil.which("node") or not (ROOT / "web" / "node_modules" / "esbuild").exists():
        why = "the web player's build needs node and web/node_modules (make test installs them)"
        if os.environ.get("CI") == "true":
            pytest.fail(why)
        pytest.skip(why)
    subprocess.run(
        ["node", str(ROOT / "web" / "build-player.mjs"), str(tmp_path)],
        check=True,
        timeout=120,
        capture_output=True,
    )
    for name in ("player.js", "three-LICENSE.txt", "bundle.json"):
        assert (tmp_path / name).read_bytes() == (SHIPPED / name).read_bytes(), (
            f"{name} is stale: run `make web-player`"
        )
