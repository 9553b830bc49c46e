"""The fingers figure of docs/method.md: W(1) of a bundled late stage pair at one hand,
built with only the middle finger's tip as a landmark and with every fingertip, the
folded triangles in red, each target fingertip (blue) joined to where W(1) carries
the source's (yellow).

.venv/bin/python scripts/finger_figure.py [PROJECT] [-o docs/img/fingers.png] [--side r]
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401
import numpy as np  # noqa: E402

# isort: on

from embryo_viewer.builds import build_project  # noqa: E402
from embryo_viewer.core.evaluate.quality import folded_on  # noqa: E402
from embryo_viewer.core.geometry.closest import barycentric, closest_points  # noqa: E402
from embryo_viewer.io.project import load_project  # noqa: E402
from embryo_viewer.models.embryo import fingertip_name  # noqa: E402
from embryo_viewer.models.limbs import DIGITS  # noqa: E402
from scripts.pleat_figure import look_at, save  # noqa: E402

#: the landmarks that only the free fingers have (the middle one's is ``fingertip``)
OTHER_TIPS = {fingertip_name(s, d) for s in "lr" for d in DIGITS if d != "middle"}


def _run(path: Path, every: bool, side: str) -> tuple[np.ndarray, np.ndarray, dict, float]:
    """W(1) (n, 3), its (m,) bool folded triangles, the source's and target's fingertips
    of ``side`` (the carried ones first) and their mean distance (share of the
    target's diagonal), built with every fingertip a landmark or the middle one's alone."""
    p = load_project(path)
    full = {lm.name: lm for lm in p.landmarks}
    if not every:
        p = replace(p, landmarks=[lm for lm in p.landmarks if lm.name not in OTHER_TIPS])
    end = build_project(p, ("proposed",))["proposed"].evaluate(1.0)
    V, F = p.source.V, p.source.F
    names = [fingertip_name(side, d) for d in DIGITS]
    src = np.array([full[n].source for n in names])
    dst = np.array([full[n].target for n in names])
    pts, face, _ = closest_points(V, F, src)
    bary = barycentric(pts, *(V[F[face, i]] for i in range(3)))
    carried = np.einsum("ij,ijk->ik", bary, end[F[face]])
    off = float(np.mean(np.linalg.norm(carried - dst, axis=1)) / p.target.bbox_diagonal)
    return end, folded_on(p.source, end, p.target), {"carried": carried, "target": dst}, off


def main() -> None:
    import pyvista as pv

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default = ROOT / "resources" / "embryo" / "stage22_23.evp.json"
    ap.add_argument("project", nargs="?", default=str(default))
    ap.add_argument("-o", "--output", default=str(ROOT / "docs/img/fingers.png"))
    ap.add_argument("--side", choices=("l", "r"), default="r")
    args = ap.parse_args()
    path = Path(args.project)
    p = load_project(path)
    F = p.source.F
    faces = np.hstack([np.full((len(F), 1), 3), F]).ravel()
    diagonal = p.target.bbox_diagonal
    runs = [
        (title, *_run(path, every, args.side))
        for title, every in (
            ("the middle fingertip a landmark", False),
            ("every fingertip a landmark", True),
        )
    ]
    target_tips = runs[1][3]["target"]
    focus = target_tips.mean(axis=0)
    out = focus - p.target.V.mean(axis=0)
    out /= np.linalg.norm(out)
    pl = pv.Plotter(off_screen=True, window_size=(1100, 560), shape=(1, 2), border=False)
    pl.ren_win.SetMultiSamples(0)  # deterministic pixels
    for i, (title, end, folds, tips, off) in enumerate(runs):
        pl.subplot(0, i)
        pl.set_background("white")
        pl.add_mesh(pv.PolyData(end, faces), color="#e8c4a8")
        if folds.any():
            sub = np.hstack([np.full((int(folds.sum()), 1), 3), F[folds]]).ravel()
            pl.add_mesh(pv.PolyData(end, sub), color="red")
        r = 0.004 * diagonal
        for a, b in zip(tips["target"], tips["carried"], strict=True):
            pl.add_mesh(pv.Sphere(radius=r, center=a), color="#1f4e9c")
            pl.add_mesh(pv.Sphere(radius=0.8 * r, center=b), color="#f2c200")
            if np.linalg.norm(a - b) > r:
                pl.add_mesh(pv.Line(a, b), color="black", line_width=3)
        pl.add_text(
            f"{title}\n{int(folds.sum())} folded (whole embryo); fingertips {100 * off:.1f}% off",
            font_size=11,
            color="black",
        )
        look_at(pl, focus, focus + 0.28 * diagonal * out)
    save(pl, args.output)


if __name__ == "__main__":
    main()
