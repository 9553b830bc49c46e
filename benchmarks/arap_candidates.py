"""The ARAP candidates in the default's choice, run by hand: the whole-embryo build of
stage 18 -> 19 (the bundled pair at 30,000 faces, and the same stages generated at
40,000; linear and proposed, the build's 2 workers), alternately with the fitted forms
only (additive and body, as the default was) and with every form (the ARAP morph and
ARAP composed with the fitted W' too, as the product builds), in one process; and the
slider's cost: one frame of the proposed morph against one of the linear morph::

    .venv/bin/python benchmarks/arap_candidates.py

Prints a Markdown table (docs/benchmarks.md shows one). Nothing of the product changes.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401

# isort: on

import embryo_viewer.core.morph.trajectory as trajectory  # noqa: E402
from benchmarks.stage18_19 import alternating_builds  # noqa: E402
from embryo_viewer.core.evaluate.criterion import evaluate_trajectory  # noqa: E402

RUNS = 2
AS_BUILT = trajectory.CORRECTIONS["auto"]


def _forms(forms: tuple[str, ...]) -> Callable[[], None]:
    def switch() -> None:
        trajectory.CORRECTIONS["auto"] = forms

    return switch


def _frame_ms(evaluate: Callable[[float], object], frames: int = 30) -> float:
    """The best milliseconds of one W(t) over ``frames`` slider positions."""
    evaluate(0.5)  # evaluators built (the ARAP forms factorise once)
    best = float("inf")
    for k in range(frames):
        t0 = time.perf_counter()
        evaluate((k + 0.5) / frames)
        best = min(best, time.perf_counter() - t0)
    return 1e3 * best


def main() -> None:
    print(
        "| stage 18 -> 19 | forms | seconds | proposed monotone (robust) |"
        " pieces on an ARAP form | frame ms (linear) |"
    )
    print("|---|---|---:|---:|---:|---:|")
    variants = [
        ("additive, body", _forms(("additive", "body"))),
        ("every form (as built)", _forms(AS_BUILT)),
    ]
    for label, _run, name, seconds, case, morphs in alternating_builds(variants, RUNS):
        prop, lin = morphs["proposed"], morphs["linear"]
        crit = evaluate_trajectory(prop.evaluate, case[0].edges, 100)
        arap = sum(1 for p in prop.pieces if p.trajectory.form == "arap")
        frame = f"{_frame_ms(prop.evaluate):.1f} ({_frame_ms(lin.evaluate):.1f})"
        print(
            f"| {label} | {name} | {seconds:.2f} | {crit.monotone_edge_ratio:.3f}"
            f" ({crit.robust_monotone_ratio:.3f}) | {arap} of {len(prop.pieces)} | {frame} |",
            flush=True,
        )
    trajectory.CORRECTIONS["auto"] = AS_BUILT


if __name__ == "__main__":
    main()
