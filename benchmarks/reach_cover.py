"""The cost of the mending judge's cover test, run by hand: the head's mending of stage
18 -> 19 (the bundled pair at 30,000 faces, and the same stages generated at 40,000)
with the judge measuring only the target vertices that the triangles near an edit may
reach (``core/geometry/locate.may_come_within``, ``core/repair/coverage.Coverage.within``)
and, as before them, all target vertices near the edit against all triangles;
alternately in one process (the machine's speed drifts; the ratio of runs side by side
is what counts)::

    .venv/bin/python benchmarks/reach_cover.py

Prints a Markdown table (docs/benchmarks.md shows one) and checks that both give the
same H bit for bit. Nothing of the product changes.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401
import numpy as np  # noqa: E402

# isort: on

import embryo_viewer.core.morph.partitioned as partitioned  # noqa: E402
import embryo_viewer.core.repair.editor as editor  # noqa: E402
from benchmarks.stage18_19 import first_call, whole_embryo_cases  # noqa: E402
from embryo_viewer.core.geometry.locate import closest_points_fast  # noqa: E402
from embryo_viewer.core.repair.across import mend_job  # noqa: E402
from embryo_viewer.core.repair.coverage import Coverage  # noqa: E402

PRUNED = (editor.may_come_within, Coverage.within)


def _all_near(V: np.ndarray, F: np.ndarray, points: np.ndarray, limit: np.ndarray) -> np.ndarray:
    return np.ones(len(points), dtype=bool)


def _all_triangles(
    self: Coverage, H: np.ndarray, trial: np.ndarray, points: np.ndarray, *_: Any
) -> np.ndarray:
    return closest_points_fast(trial, self.F, points)[1]


def use(pruned: bool) -> None:
    editor.may_come_within, Coverage.within = PRUNED if pruned else (_all_near, _all_triangles)


def head_mend_args(*case: Any) -> tuple[Any, ...]:
    """The arguments of the head's mending job in a build of ``case`` (in this process,
    stopped there)."""
    return first_call(case, partitioned, "mend_job", lambda *args: args[4] == 0)


def main(repeat: int = 2) -> None:
    cases = whole_embryo_cases()
    print("| stage 18 -> 19, head | cover test | seconds |")
    print("|---|---|---:|")
    for label, case in cases.items():
        use(True)
        args = head_mend_args(*case)
        results = {}
        for _ in range(repeat):
            for pruned in (False, True):
                use(pruned)
                start = time.perf_counter()
                results[pruned] = mend_job(*args)
                seconds = time.perf_counter() - start
                how = "near vertices only (default)" if pruned else "all near the edit"
                print(f"| {label} | {how} | {seconds:.1f} |", flush=True)
        same = all(np.array_equal(x, y) for x, y in zip(results[False], results[True], strict=True))
        print(f"\n{label}: the same H and faces left to mend: {same}\n")
    use(True)


if __name__ == "__main__":
    main()
