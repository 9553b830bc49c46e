"""The fit's starts and penalty, run by hand: the whole-embryo build of stage 18 -> 19
(the bundled pair at 30,000 faces, and the same stages generated at 40,000; linear and
proposed, the build's 2 workers), alternately with the fit as it is and with the
staged starts alone, the affine's rotation penalised, the frames free and no limit on a
path's length (``fit.REST_START``, ``fit_problem.FRAMES_COUNTED``,
``candidates.TRAVEL_LIMIT``), in one process::

    .venv/bin/python benchmarks/fit_frames.py

Prints a Markdown table (docs/benchmarks.md shows one). Nothing of the product changes.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401
import numpy as np  # noqa: E402

# isort: on

import embryo_viewer.core.morph.candidates as candidates  # noqa: E402
import embryo_viewer.core.warp.fit as fit  # noqa: E402
import embryo_viewer.core.warp.fit_problem as fit_problem  # noqa: E402
from benchmarks.stage18_19 import alternating_builds  # noqa: E402
from embryo_viewer.core.evaluate.criterion import evaluate_trajectory  # noqa: E402

RUNS = 3


def _set(now: bool) -> None:
    fit.REST_START = now
    fit_problem.FRAMES_COUNTED = now
    candidates.TRAVEL_LIMIT = np.pi / 2 if now else np.inf


def main() -> None:
    print("| stage 18 -> 19 | fit | seconds | proposed monotone |")
    print("|---|---|---:|---:|")
    variants = [
        ("staged starts, rotation penalised", lambda: _set(False)),
        ("as it is", lambda: _set(True)),
    ]
    for label, _, name, seconds, case, morphs in alternating_builds(variants, RUNS):
        ratio = evaluate_trajectory(
            morphs["proposed"].evaluate, case[0].edges, 100
        ).monotone_edge_ratio
        print(f"| {label} | {name} | {seconds:.2f} | {ratio:.3f} |", flush=True)
    _set(True)


if __name__ == "__main__":
    main()
