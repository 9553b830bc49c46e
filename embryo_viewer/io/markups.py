"""3D Slicer markups files (``*.mrk.json``): named points that open in Slicer.

Written as one "Fiducial" markups node in the LPS coordinate system (what
Slicer assumes for model files without coordinate information), with the
positions in the model's own units, so that points and mesh overlay.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from embryo_viewer.errors import InputError
from embryo_viewer.io.atomic import atomic_write_text
from embryo_viewer.io.jsonfile import read_json_object

__all__ = ["read_markups", "write_markups"]

SCHEMA = (
    "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/"
    "Resources/Schema/markups-schema-v1.0.3.json#"
)


def write_markups(path: str | os.PathLike[str], points: dict[str, np.ndarray], name: str) -> None:
    """Write ``points`` {label: (3,)} as a Slicer markups fiducial list."""
    control = [
        {
            "id": str(i + 1),
            "label": label,
            "description": "",
            "position": [float(v) for v in p],
            "selected": True,
            "locked": False,
            "visibility": True,
            "positionStatus": "defined",
        }
        for i, (label, p) in enumerate(points.items())
    ]
    data = {
        "@schema": SCHEMA,
        "markups": [
            {
                "type": "Fiducial",
                "name": name,
                "coordinateSystem": "LPS",
                "coordinateUnits": "mm",
                "locked": False,
                "labelFormat": "%N-%d",
                "controlPoints": control,
                "display": {"visibility": True, "pointLabelsVisibility": True, "textScale": 2.0},
            }
        ],
    }
    atomic_write_text(path, json.dumps(data, indent=2) + "\n")


def read_markups(path: str | os.PathLike[str]) -> dict[str, np.ndarray]:
    """Read the control points of every markups node in a ``.mrk.json`` file."""
    p = Path(path)
    data = read_json_object(p, "Slicer markups file")
    try:
        out: dict[str, np.ndarray] = {}
        for node in data["markups"]:
            flip = node.get("coordinateSystem", "LPS") == "RAS"
            for cp in node.get("controlPoints", []):
                pos = np.array(cp["position"], dtype=np.float64)
                if flip:  # RAS -> LPS
                    pos[:2] *= -1.0
                out[cp.get("label") or cp.get("id")] = pos
        return out
    except (ValueError, KeyError, TypeError) as exc:
        raise InputError(
            f"{p}: not a Slicer markups file (no markups with control point positions: "
            f"{type(exc).__name__})"
        ) from exc
