"""The joint choice's settling of the pieces' options (``core/morph/joint_choice.settle``),
run by hand: on the options, paths and junctions of the whole-embryo builds of stage
18 -> 19 (the bundled pair at 30,000 faces, and the same stages generated at
40,000), the incremental settle against the same rule computed on the whole mean
paths at every trial, alternately in one process (the machine's speed drifts; the
ratio of runs side by side is what counts)::

    .venv/bin/python benchmarks/joint_settle.py

Prints a Markdown table (docs/benchmarks.md shows one) and checks that both settle
the same way. Nothing of the product changes.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401
import numpy as np  # noqa: E402

# isort: on

import embryo_viewer.core.morph.joint_choice as joint_choice  # noqa: E402
from benchmarks.stage18_19 import first_call, whole_embryo_cases  # noqa: E402
from embryo_viewer.core.morph.build import build_morphs  # noqa: E402
from embryo_viewer.core.morph.candidates import Scored  # noqa: E402
from embryo_viewer.core.morph.joint_choice import (  # noqa: E402
    Junctions,
    best_end,
    settle,
    settle_starts,
)


def settle_on_whole_paths(
    options: Sequence[Sequence[Scored]],
    paths: Sequence[Sequence[np.ndarray]],
    junctions: Junctions,
) -> list[int]:
    """The baseline: the rule of ``settle`` (its walk, from the same starts, the same
    end kept) with every trial judged on the whole mean paths (all junction edges and
    triangles); the tests check ``settle`` against it."""

    def judged(assign: list[int]) -> tuple[float, np.ndarray]:
        acc = junctions.mean_paths([p[a] for p, a in zip(paths, assign, strict=True)])
        ratios = [c[a].ratio for c, a in zip(options, assign, strict=True)]
        return junctions.monotone(acc, ratios), acc

    def walk(assign: list[int]) -> tuple[list[int], float, int]:
        best, acc = judged(assign)
        worst = junctions.flips(acc)
        for _ in range(2):
            changed = False
            for i, cands in enumerate(options):
                for j in range(len(cands)):
                    if j == assign[i]:
                        continue
                    trial = assign.copy()
                    trial[i] = j
                    value, acc = judged(trial)
                    if value > best + 0.5 or worst:
                        turned = junctions.flips(acc)
                        if turned < worst or (turned == worst and value > best + 0.5):
                            best, worst, assign, changed = value, turned, trial, True
            if not changed:
                break
        return assign, best, worst

    return best_end([walk(start) for start in settle_starts(options)])


def inputs_of(case: tuple[Any, ...]) -> tuple[Any, ...]:
    """The arguments ``settle`` is called with in the build of ``case``."""
    return first_call(case, joint_choice, "settle")


def main() -> None:
    rows = []
    for label, case in whole_embryo_cases().items():
        args = inputs_of(case)
        options, _, junctions = args
        size = (
            f"{len(options)} pieces, {sum(len(o) for o in options)} options, "
            f"{len(junctions.edges)} junction edges, {len(junctions.faces)} triangles"
        )
        for _ in range(2):
            for name, fn in (("whole mean paths", settle_on_whole_paths), ("incremental", settle)):
                t0 = time.perf_counter()
                chosen = fn(*args)
                rows.append((label, size, name, chosen, time.perf_counter() - t0))
        assert len({tuple(r[3]) for r in rows if r[0] == label}) == 1, "they settle differently"
    print("| stage 18 -> 19 | settled on | assignment | seconds |")
    print("|---|---|---|---:|")
    for label, size, name, chosen, dt in rows:
        print(f"| {label} ({size}) | {name} | {chosen} | {dt:.3f} |")
    # the whole build at 40,000 faces (2 workers), with either settle (it runs in this
    # process, after the workers' jobs)
    case = whole_embryo_cases()["40,000 faces"]
    print("\n| stage 18 -> 19, 40,000 faces | settled on | build, s |")
    print("|---|---|---:|")
    for _ in range(2):
        for name, fn in (("whole mean paths", settle_on_whole_paths), ("incremental", settle)):
            joint_choice.settle = fn  # type: ignore[assignment]
            try:
                t0 = time.perf_counter()
                build_morphs(*case[:5], partitions=case[5])
                dt = time.perf_counter() - t0
            finally:
                joint_choice.settle = settle
            print(f"| whole embryo | {name} | {dt:.2f} |")


if __name__ == "__main__":
    main()
