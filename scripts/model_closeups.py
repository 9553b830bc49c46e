"""Close-ups of the bundled series for docs/models.md: the head from the side, the right
hand and the right foot at stages 13, 17 and 23 (each seen from the back of its plate),
and the face from where it looks at 21, 22 and 23 (each partition cut out of its stage
and rendered from the side it is best seen from).

    .venv/bin/python scripts/model_closeups.py docs/img/closeups.png
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: F401
import numpy as np

# isort: on
from embryo_viewer.core.correspond.partitions import submesh
from embryo_viewer.io.meshes import read_mesh
from embryo_viewer.models.anatomy import build_skeleton
from embryo_viewer.models.features import face_frame
from embryo_viewer.render import render_strip

SERIES = Path(__file__).resolve().parents[1] / "resources" / "embryo"
STAGES = (13, 17, 23)
#: the face looks at the chest before 20 (hidden by the heart at 13): seen once it has lifted
FACE_STAGES = (21, 22, 23)
#: partition, title, view direction (a direction; "face": from where the face looks; a
#: limb's name: from the back of its hand or foot plate, stage by stage), the landmark the
#: close-up is centred on (None: the whole partition) and how far around it (of the
#: partition's extent)
PARTS = (
    (0, "head", (1.0, 0.1, 0.35), None, 1.0),
    (0, "face", "face", None, 1.0),
    (4, "right hand", "upper_limb_r", "r_fingertip", 0.45),
    (6, "right foot", "lower_limb_r", "r_toetip", 0.4),
)
#: before the hand or foot plate forms (the limb's stage 16), the bud from the side
BUD_VIEW = {"upper_limb_r": (-1.0, 0.1, 0.25), "lower_limb_r": (-1.0, 0.0, 0.0)}
#: how far ahead of the digits a plate is seen from (the toes are short: from their tips)
AHEAD = {"upper_limb_r": 0.0, "lower_limb_r": 0.7}


def _seen_from(view: str, stage: int) -> tuple[float, ...]:
    """The direction a close-up of ``stage`` is seen from, for a per-stage ``view``."""
    sk = build_skeleton(float(stage))
    if view == "face":
        return tuple(face_frame(sk.spine)[1])
    if stage - (0 if view.startswith("upper") else 1) < 16:
        return BUD_VIEW[view]
    axes = sk.limbs[view]
    hand = axes.directions["hand"]
    back = np.cross(axes.directions["width"], hand)
    back *= np.sign(back @ axes.dorsal) or 1.0  # the dorsal side of the plate
    # a little from the side of the body and from above, so that the digits stand clear
    side = 0.3 * np.sign(axes.root[0]) * np.array([1.0, 0.0, 0.0])
    return tuple(back + side + AHEAD[view] * hand + [0.0, 0.2, 0.0])


def _strip(meshes: list, labels: list[str], view: tuple[float, ...], path: Path) -> np.ndarray:
    """One row of tiles (h, w, 4) float, rendered through ``path`` (removed after)."""
    from matplotlib.image import imread

    render_strip(meshes, labels, path, tile=(300, 300), view=view)
    image = imread(str(path))
    path.unlink()
    return image


def main(out: str) -> None:
    index = json.loads((SERIES / "models.json").read_text())
    meshes, labels = [], []
    for pid, title, _view, centre, share in PARTS:
        for stage in FACE_STAGES if title == "face" else STAGES:
            entry = index["stages"][str(stage)]
            mesh = read_mesh(SERIES / entry["mesh"])
            parts = np.loadtxt(SERIES / entry["partitions"], dtype=np.int64)
            faces = parts == pid
            if centre is not None:  # the distal part: the hand or the foot
                marks = json.loads((SERIES / entry["landmarks"]).read_text())["landmarks"]
                tip = np.array(next(m["position"] for m in marks if m["name"] == centre))
                mid = mesh.face_centroids
                extent = float(np.ptp(mid[faces], axis=0).max())
                faces &= np.linalg.norm(mid - tip, axis=1) < share * extent
            piece, _ = submesh(mesh, faces)
            meshes.append(piece)
            labels.append(f"{title}, stage {stage}")
    # one strip per row: each row has its own view (the face's: one per stage)
    from matplotlib.image import imsave

    rows = []
    for r, (_, title, view, _, _) in enumerate(PARTS):
        sl = slice(r * len(STAGES), (r + 1) * len(STAGES))
        if not isinstance(view, str):
            rows.append(_strip(meshes[sl], labels[sl], view, Path(out).with_suffix(f".row{r}.png")))
            continue
        tiles = []
        for k, stage in enumerate(FACE_STAGES if title == "face" else STAGES):
            path = Path(out).with_suffix(f".row{r}.{k}.png")
            tiles.append(_strip([meshes[sl][k]], [labels[sl][k]], _seen_from(view, stage), path))
        rows.append(np.concatenate(tiles, axis=1))
    imsave(out, np.concatenate(rows, axis=0))
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "closeups.png")
