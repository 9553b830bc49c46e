"""The numerical kernels are pinned, so that a build gives the same bits on every x86-64
machine (embryo_viewer/reproducible.py): in this test process, in a fresh one, and
not against what the environment already says."""

from __future__ import annotations

import os
import subprocess
import sys

from embryo_viewer.reproducible import OPENBLAS_CORE, pinned

PROBE = (
    "import os, embryo_viewer; from embryo_viewer.reproducible import pinned; "
    "print(pinned(), os.environ.get('OPENBLAS_CORETYPE'))"
)


def _fresh(**env: str) -> list[str]:
    pins = ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES")
    clean = {k: v for k, v in os.environ.items() if k not in pins}
    clean.update(env)
    out = subprocess.run(
        [sys.executable, "-c", PROBE], env=clean, capture_output=True, text=True, check=True
    )
    return out.stdout.split()


def test_the_test_suite_runs_on_the_pinned_kernels() -> None:
    assert pinned()


def test_importing_the_package_pins_the_kernels_of_a_fresh_process() -> None:
    flag, core = _fresh()
    assert flag == "True"
    if core != "None":  # x86-64
        assert core == OPENBLAS_CORE


def test_a_kernel_the_environment_asks_for_is_kept() -> None:
    flag, core = _fresh(OPENBLAS_CORETYPE="Zen")
    if core != "None":
        assert core == "Zen"
        assert flag == "False"  # not the pinned kernels: said so
