"""Boundary arc length of the raw staircase of mesh edges against the curve it follows
(``core/correspond/harmonic.boundary_arc_lengths``), run by hand: the whole-embryo
build of stage 18 -> 19 (the bundled pair at 30,000 faces, and the same stages
generated at 40,000), alternately in one process (the machine's speed drifts; the
ratio of runs side by side is what counts)::

    .venv/bin/python benchmarks/boundary_arc.py

``ARC_SMOOTHING = 0`` measures the raw edges. Prints a Markdown table (docs/benchmarks.md
shows one): the build's seconds and the target vertices of the head left further than
0.8% of the head's diagonal from H before the mending (what the mending's reach has to
fetch). Nothing of the product changes.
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

import embryo_viewer.core.correspond.harmonic as harmonic  # noqa: E402
import embryo_viewer.core.morph.partitioned as partitioned  # noqa: E402
from benchmarks.stage18_19 import Stop, build_until_stopped, whole_embryo_cases  # noqa: E402
from embryo_viewer.core.geometry.closest import closest_points  # noqa: E402
from embryo_viewer.core.geometry.mesh import Mesh  # noqa: E402
from embryo_viewer.core.morph.build import build_morphs  # noqa: E402

CURVE = harmonic.ARC_SMOOTHING


def head_far(*case: Any) -> int:
    """Target vertices of the head beyond 0.8% of its diagonal from H, before mending
    (one process, the build stopped once the head's H is in: it comes first)."""
    seen: list[int] = []
    correspond = partitioned.harmonic_correspondence

    def record(moved: Mesh, sub_t: Mesh, *rest: Any) -> Any:
        corr = correspond(moved, sub_t, *rest)
        q = closest_points(corr.H, moved.F, sub_t.V)[0]
        diag = float(np.linalg.norm(np.ptp(sub_t.V, axis=0)))
        seen.append(int(np.count_nonzero(np.linalg.norm(q - sub_t.V, axis=1) > 0.008 * diag)))
        raise Stop

    build_until_stopped(case, partitioned, "harmonic_correspondence", record)
    return seen[0]


def main(repeat: int = 2) -> None:
    cases = whole_embryo_cases()
    print("| stage 18 -> 19 | arc length | head's far target vertices | build, s |")
    print("|---|---|---:|---:|")
    try:
        for label, case in cases.items():
            for _ in range(repeat):
                for rounds in (0, CURVE):
                    harmonic.ARC_SMOOTHING = rounds
                    far = head_far(*case)
                    fresh = [Mesh(m.V.copy(), m.F.copy()) for m in case[:2]]
                    start = time.perf_counter()
                    build_morphs(*fresh, *case[2:5], partitions=case[5])
                    seconds = time.perf_counter() - start
                    how = "of the curve (default)" if rounds else "of the raw edges"
                    print(f"| {label} | {how} | {far} | {seconds:.1f} |", flush=True)
    finally:
        harmonic.ARC_SMOOTHING = CURVE


if __name__ == "__main__":
    main()
