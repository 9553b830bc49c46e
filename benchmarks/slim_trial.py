"""Trial, run by hand: SLIM (libigl's symmetric-Dirichlet locally injective map) in place
of the guided disk map of the correspondence, on bundled projects.

The guided map (``core/correspond/guided.guided_map``, called by the correspondence) pulls
each source vertex
towards the disk image of its closest target point and lets the pulls go where the map
folds. The trial starts SLIM from the same injective map (the spread map after the
landmark warp), with the boundary and the landmarks as soft constraints, as issue 18
proposes, and compares the proposed morph's numbers (``evaluate``'s) with the current
map's, both built here in one process::

    EMBRYO_VIEWER_CACHE_DIR=/tmp/slim .venv/bin/python benchmarks/slim_trial.py \\
        stage13_14 stage16_17 stage19_20 stage22_23 limb_18_23

Prints a Markdown table (docs/method.md shows one). Nothing of the product changes.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401
import numpy as np  # noqa: E402

# isort: on

import embryo_viewer.core.correspond.correspondence as correspondence  # noqa: E402
from embryo_viewer.builds import build_project  # noqa: E402
from embryo_viewer.core.correspond.harmonic import signed_areas_2d  # noqa: E402
from embryo_viewer.io.project import load_project  # noqa: E402
from embryo_viewer.report import evaluate_report  # noqa: E402

SERIES = Path(__file__).resolve().parent.parent / "resources" / "embryo"
GUIDED = correspondence.guided_map
KEYS = (
    "monotone_edge_ratio",
    "flipped_faces",
    "folded_faces",
    "hausdorff_target_to_result",
    "min_triangle_quality",
)


def slim_map(source, loop, Us, L, target, Ut, anchor_verts, anchor_uv):  # type: ignore[no-untyped-def]
    """The guided map's signature and result, by SLIM (20 iterations, soft penalty 1e5)."""
    import igl

    F = source.F
    if (signed_areas_2d(Us, F) <= 0).any():  # SLIM needs an injective start
        return GUIDED(source, loop, Us, L, target, Ut, anchor_verts, anchor_uv)
    b = np.concatenate([loop, anchor_verts]).astype(np.int32)
    bc = np.vstack([Us[loop], anchor_uv]) if len(anchor_verts) else Us[loop]
    data = igl.slim_precompute(
        np.asfortranarray(source.V),
        np.asfortranarray(F.astype(np.int32)),
        np.asfortranarray(Us),
        igl.MappingEnergyType.SYMMETRIC_DIRICHLET,
        b,
        np.asfortranarray(bc),
        1e5,
    )
    U = np.array(igl.slim_solve(data, 20))[:, :2]
    U[loop] = Us[loop]
    return U, 0.0, int((signed_areas_2d(U, F) <= 0).sum())


def main(names: list[str]) -> None:
    print("| project | disk map | monotone | flipped | folded | Hausdorff | min quality | s |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for name in names:
        project = load_project(SERIES / f"{name}.evp.json")
        for label, fn in (("guided (current)", GUIDED), ("SLIM", slim_map)):
            correspondence.guided_map = fn
            try:
                start = time.perf_counter()
                morphs = build_project(project, ("linear", "proposed"))
                seconds = time.perf_counter() - start
            finally:
                correspondence.guided_map = GUIDED
            r = evaluate_report(project, morphs, 50, 1e-6, lambda k, n: None)["proposed"]
            print(
                f"| {name} | {label} | {r[KEYS[0]]:.3f} | {r[KEYS[1]]} | {r[KEYS[2]]} | "
                f"{r[KEYS[3]]:.4f} | {r[KEYS[4]]:.4f} | {seconds:.1f} |",
                flush=True,
            )


if __name__ == "__main__":
    main(sys.argv[1:] or ["stage19_20"])
