"""GUI tests: real widgets under Xvfb (pytest-xvfb starts it). In CI a missing screen fails."""

from __future__ import annotations

import os

import pytest


@pytest.fixture(autouse=True)
def _need_display() -> None:
    if not os.environ.get("DISPLAY"):
        if os.environ.get("CI") == "true":
            pytest.fail("no virtual screen (Xvfb) in CI: the GUI tests must run")
        pytest.skip("no display (install xvfb to run the GUI tests)")
