"""A partition's landmarks in one plane, run by hand: the whole-embryo build of stage
18 -> 19 (the bundled pair at 30,000 faces, and the same stages generated at 40,000;
linear and proposed, the build's 2 workers), alternately with such partitions fitted
on their own landmarks (``partitioned.FLAT_EDGES = 0``) and with the fit over all
landmarks for them (as the product builds), in one process::

    .venv/bin/python benchmarks/flat_fits.py

Prints a Markdown table (docs/benchmarks.md shows one). Nothing of the product changes.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401

# isort: on

import embryo_viewer.core.morph.partitioned as partitioned  # noqa: E402
from benchmarks.stage18_19 import alternating_builds  # noqa: E402
from embryo_viewer.core.evaluate.criterion import evaluate_trajectory  # noqa: E402
from embryo_viewer.core.evaluate.quality import morph_quality  # noqa: E402

RUNS = 3
AS_BUILT = partitioned.FLAT_EDGES


def _flat(edges: float) -> Callable[[], None]:
    def switch() -> None:
        partitioned.FLAT_EDGES = edges

    return switch


def main() -> None:
    print(
        "| stage 18 -> 19 | partitions with flat landmarks | seconds | proposed monotone |"
        " flipped on the way |"
    )
    print("|---|---|---:|---:|---:|")
    variants = [("fitted on their own", _flat(0.0)), ("fit over all (as built)", _flat(AS_BUILT))]
    for label, run, name, seconds, case, morphs in alternating_builds(variants, RUNS):
        src, dst = case[0], case[1]
        proposed = morphs["proposed"].evaluate
        ratio = evaluate_trajectory(proposed, src.edges, 100).monotone_edge_ratio
        # the flips once a label (they do not change between runs)
        flips = morph_quality(src, dst, proposed).flipped_faces if run == 0 else "″"
        print(f"| {label} | {name} | {seconds:.2f} | {ratio:.3f} | {flips} |", flush=True)
    partitioned.FLAT_EDGES = AS_BUILT


if __name__ == "__main__":
    main()
