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


def test_a_process_that_loaded_numpy_first_reads_the_shipped_builds(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """A notebook imports numpy before the package: its kernels are the processor's, and
    it still reads a project's saved build (built on the pinned kernels), so it neither
    rebuilds the pair nor writes over the shipped build."""
    import shutil
    from pathlib import Path

    demo = Path(__file__).resolve().parents[1] / "resources" / "demo" / "limb"
    for f in demo.iterdir():
        shutil.copy(f, tmp_path / f.name)
    shipped = (tmp_path / "limb.morphs.npz").read_bytes()
    script = (
        "import numpy, sys; import embryo_viewer; "
        "from embryo_viewer.reproducible import pinned; "
        "from embryo_viewer.io.project import load_project; "
        f"p = load_project({str(tmp_path / 'limb.evp.json')!r}); "
        "from embryo_viewer.io.morph_cache import read_cache; "
        "m, path, note = read_cache(p); print(pinned(), path is not None, repr(note))"
    )
    env = {k: v for k, v in os.environ.items() if not k.startswith("OPENBLAS_CORETYPE")}
    env["EMBRYO_VIEWER_CACHE_DIR"] = str(tmp_path / "cache")
    out = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True)
    flag, found, note = out.stdout.split(maxsplit=2)
    if sys.platform == "linux" and os.uname().machine == "x86_64":
        assert flag == "False"  # numpy came first: the processor's kernels
    assert found == "True", note
    assert (tmp_path / "limb.morphs.npz").read_bytes() == shipped
