"""Close-ups of the bundled series for docs/models.md: the head, the right hand and the
right foot at stages 13, 17 and 23 (each partition cut out of its stage and rendered
from the side it is best seen from).

    .venv/bin/python scripts/model_closeups.py docs/img/closeups.png
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from embryo_viewer.core.correspond.partitions import submesh
from embryo_viewer.io.meshes import read_mesh
from embryo_viewer.render import render_strip

SERIES = Path(__file__).resolve().parents[1] / "resources" / "embryo"
STAGES = (13, 17, 23)
#: partition, title, view direction, the landmark the close-up is centred on (None:
#: the whole partition) and how far around it (of the partition's extent)
PARTS = (
    (0, "head", (1.0, 0.1, 0.35), None, 1.0),
    (4, "right hand", (-1.0, 0.1, 0.25), "r_fingertip", 0.45),
    (6, "right foot", (-1.0, 0.0, 0.0), "r_toetip", 0.4),
)


def main(out: str) -> None:
    index = json.loads((SERIES / "models.json").read_text())
    meshes, labels = [], []
    views = []
    for pid, title, view, centre, share in PARTS:
        for stage in STAGES:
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
            views.append(view)
    # one strip per row: each row has its own view
    rows = []
    for r in range(len(PARTS)):
        path = Path(out).with_suffix(f".row{r}.png")
        sl = slice(r * len(STAGES), (r + 1) * len(STAGES))
        render_strip(meshes[sl], labels[sl], path, tile=(300, 300), view=views[sl][0])
        rows.append(path)
    from matplotlib.image import imread, imsave

    stacked = np.concatenate([imread(str(p)) for p in rows], axis=0)
    imsave(out, stacked)
    for p in rows:
        p.unlink()
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "closeups.png")
