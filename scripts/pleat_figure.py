"""The pleats figure of docs/method.md: W(1) of a bundled stage pair where the disk
maps fold the most triangles, without and with the pleats mended, the folded
triangles in red.

.venv/bin/python scripts/pleat_figure.py [PROJECT] [-o docs/img/pleats.png]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401
import numpy as np  # noqa: E402

# isort: on
from scipy.spatial import cKDTree  # noqa: E402

from embryo_viewer.builds import build_project  # noqa: E402
from embryo_viewer.core.evaluate.quality import folded_on  # noqa: E402
from embryo_viewer.io.project import load_project  # noqa: E402


def _end_and_folds(project_path: Path, mend: bool) -> tuple[object, np.ndarray, np.ndarray]:
    """The project, W(1) (n, 3) and its (m,) bool folded triangles."""
    p = load_project(project_path)
    p.mend_folds = mend
    end = build_project(p, ("proposed",))["proposed"].evaluate(1.0)
    return p, end, folded_on(p.source, end, p.target)


def _poly(V: np.ndarray, F: np.ndarray):  # type: ignore[no-untyped-def]
    import pyvista as pv

    return pv.PolyData(V, np.hstack([np.full((len(F), 1), 3), F]).ravel())


def main() -> None:
    import pyvista as pv

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default = ROOT / "resources" / "embryo" / "stage14_15.evp.json"
    ap.add_argument("project", nargs="?", default=str(default))
    ap.add_argument("-o", "--output", default=str(ROOT / "docs/img/pleats.png"))
    args = ap.parse_args()
    runs = [_end_and_folds(Path(args.project), mend) for mend in (False, True)]
    p, end, folds = runs[0]
    F = p.source.F  # type: ignore[attr-defined]
    # the camera looks at the densest cluster of folded triangles, from outside
    centres = end[F[folds]].mean(axis=1)
    diagonal = p.target.bbox_diagonal  # type: ignore[attr-defined]
    crowd = [len(h) for h in cKDTree(centres).query_ball_point(centres, 0.03 * diagonal)]
    focus = centres[int(np.argmax(crowd))]
    out = focus - end.mean(axis=0)
    out /= np.linalg.norm(out)
    pl = pv.Plotter(off_screen=True, window_size=(1000, 500), shape=(1, 2), border=False)
    pl.ren_win.SetMultiSamples(0)  # deterministic pixels
    titles = ("default build", "pleats mended")
    for i, (title, (_, V, f)) in enumerate(zip(titles, runs, strict=True)):
        pl.subplot(0, i)
        pl.set_background("white")
        pl.add_mesh(_poly(V, F), color="#e8c4a8")
        if f.any():
            pl.add_mesh(_poly(V, F[f]), color="red")
        pl.add_text(f"{title}: {int(f.sum())} folded (whole embryo)", font_size=12, color="black")
        look_at(pl, focus, focus + 0.3 * diagonal * out)
    save(pl, args.output)


def look_at(pl, focus: np.ndarray, position: np.ndarray) -> None:  # type: ignore[no-untyped-def]
    """The current subplot's camera at ``position`` looking at ``focus`` (a 30° view)."""
    pl.camera.focal_point = focus
    pl.camera.position = position
    pl.camera.view_angle = 30


def save(pl, output: str) -> None:  # type: ignore[no-untyped-def]
    """The figure with the synthetic-data notice, written to ``output``."""
    pl.add_text("synthetic models - not medical data", position="lower_right", font_size=8)
    pl.screenshot(output)
    print(f"wrote {output}")


if __name__ == "__main__":
    main()
