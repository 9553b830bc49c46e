"""The cost and the gain of the pleat mending's effort, run by hand: builds of bundled
stage pairs with the pleats mended in two rounds of the first three proposals and in
the default four rounds of all five (``core/repair/mend._mend_folds``), alternately in
one process (the machine's speed drifts; the ratio of runs side by side is what
counts)::

    .venv/bin/python benchmarks/pleat_mending.py stage20_21 stage22_23

Prints a Markdown table (docs/benchmarks.md shows one). Nothing of the product changes.
"""

from __future__ import annotations

import sys
import time
from functools import partial
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import embryo_viewer.core.repair.mend as mend  # noqa: E402
from embryo_viewer.builds import build_project  # noqa: E402
from embryo_viewer.core.evaluate.quality import morph_quality  # noqa: E402
from embryo_viewer.io.project import load_project  # noqa: E402

SERIES = Path(__file__).resolve().parent.parent / "resources" / "embryo"
DEFAULT = mend._mend_folds
EFFORTS = {
    "2 rounds, 3 proposals": partial(DEFAULT, rounds=2, wider=False),
    "4 rounds, 5 proposals (default)": DEFAULT,
}


def main(names: list[str], repeat: int = 2) -> None:
    print("| pair | pleat mending | seconds | folded | flipped |")
    print("|---|---|---|---:|---:|")
    for name in names:
        for _ in range(repeat):
            for label, how in EFFORTS.items():
                mend._mend_folds = how
                project = load_project(SERIES / f"{name}.evp.json")
                start = time.perf_counter()
                morph = build_project(project, ("proposed",))["proposed"]
                seconds = time.perf_counter() - start
                q = morph_quality(project.source, project.target, morph.evaluate)
                print(
                    f"| {name} | {label} | {seconds:.1f} | {q.folded_faces} | {q.flipped_faces} |",
                    flush=True,
                )
    mend._mend_folds = DEFAULT


if __name__ == "__main__":
    main(sys.argv[1:] or ["stage20_21", "stage22_23"])
