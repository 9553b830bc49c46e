"""The upper-limb pair of the paper's experiment: the right upper limb of stages 18 and
23, cut at the shoulder, with the paper's 18 landmarks and four observed edges.

Synthetic models, not medical data (:mod:`~embryo_viewer.models.embryo`).
"""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.correspond.partitions import submesh
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.geometry.orientation import orient
from embryo_viewer.models.anatomy import Skeleton, build_skeleton
from embryo_viewer.models.embryo import (
    StageModel,
    grow_faces,
    normalisation,
    snap_landmarks,
    stage_metadata,
)
from embryo_viewer.models.mesher import clip_plane, decimate_open, drop_rim_ears, polygonise
from embryo_viewer.models.sdf import label_points

__all__ = ["LIMB_FACES", "LIMB_STAGES", "generate_limb", "limb_landmarks_18"]

LIMB_STAGES = (18, 23)
#: voxel size of the limb's implicit surface (raw units) and its faces after decimation
LIMB_SPACING = 0.007
LIMB_FACES = 20_000


def limb_landmarks_18(sk: Skeleton, tag: str = "r") -> dict[str, np.ndarray]:
    """The paper's 18-landmark upper-limb set (stages >= 18), raw units.

    Four around the shoulder, four around the elbow, four around the wrist
    (dorsal, ventral, and the two sides), the five fingertips (or digital-ray
    tips) and the back of the hand.
    """
    limb = sk.limbs[f"upper_limb_{tag}"]
    if limb.elbow is None or len(limb.tips) != 5:
        raise ValueError("the 18-landmark set needs an elbow and five digits (stage >= 18)")
    out: dict[str, np.ndarray] = {}
    from embryo_viewer.core.geometry.rotations import rotvec_to_matrix

    hinge = limb.directions["hinge"]
    flex = float(limb.directions["flex_angle"][0])
    for joint, centre, axis, turn in (
        ("shoulder", limb.shoulder, limb.directions["upper"], 0.0),
        ("elbow", limb.elbow, 0.5 * (limb.directions["upper"] + limb.directions["fore"]), 0.5),
        ("wrist", limb.wrist, limb.directions["fore"], 1.0),
    ):
        # the ring's frame is the shoulder's, carried round the elbow's hinge: no false twist
        rot = rotvec_to_matrix(hinge * (turn * flex))
        axis = axis / np.linalg.norm(axis)
        dorsal = rot @ limb.dorsal
        dorsal = dorsal - (dorsal @ axis) * axis
        dorsal /= np.linalg.norm(dorsal)
        side = np.cross(axis, dorsal)
        for name, vec in (
            ("dorsal", dorsal),
            ("ventral", -dorsal),
            ("radial", side),
            ("ulnar", -side),
        ):
            out[f"{joint}_{name}"] = centre + vec * (1.5 * limb.radius)
    for i, tip in enumerate(limb.tips):
        out[f"fingertip_{i + 1}"] = tip
    out["hand_dorsal"] = limb.palm + limb.dorsal * limb.radius
    return out


def generate_limb(stage: int, faces: int = LIMB_FACES) -> StageModel:
    """The right upper limb of ``stage`` (18 or 23) cut at the shoulder.

    An open surface with one boundary loop, the 18 landmarks, and four
    suggested observed edges: a across the elbow, b along the forearm, c at
    the wrist, d on the upper arm.
    """
    if stage not in LIMB_STAGES:
        raise ValueError(f"the limb model exists for stages {LIMB_STAGES}, got {stage}")
    sk = build_skeleton(float(stage))
    # mesh the limb's neighbourhood finely, cut the limb partition out, then decimate it
    limb_prims = [p for p in sk.primitives if p.label == "upper_limb_r"]
    lo = np.min([p.bounds()[0] for p in limb_prims], axis=0) - 0.25
    hi = np.max([p.bounds()[1] for p in limb_prims], axis=0) + 0.25
    local = polygonise(sk.primitives, LIMB_SPACING, 10**9, name=f"stage {stage}", box=(lo, hi))
    labels = label_points(sk.primitives, local.V[local.F].mean(axis=1))
    limb = sk.limbs["upper_limb_r"]
    region, _ = submesh(local, grow_faces(local, labels == "upper_limb_r", 3))
    cut = clip_plane(
        region,
        limb.root + limb.directions["upper"] * limb.cut,
        limb.directions["upper"],
        name=f"stage {stage} right upper limb",
    )
    cut = drop_rim_ears(decimate_open(cut, faces))
    centre, scale = normalisation(sk)
    V = (cut.V - centre) * scale
    mesh = Mesh(V, orient(V, cut.F).F, name=cut.name)  # facing outwards
    lms = snap_landmarks(mesh, {k: (v - centre) * scale for k, v in limb_landmarks_18(sk).items()})
    edges = _observed_edges(mesh, sk, centre, scale)
    meta = stage_metadata(stage, scale, centre) | {"part": "right upper limb, cut at the shoulder"}
    return StageModel(stage, mesh, lms, np.zeros(mesh.n_faces, dtype=np.int64), meta, edges)


def _observed_edges(mesh: Mesh, sk: Skeleton, centre: np.ndarray, scale: float) -> list[list[int]]:
    """Edges along the limb where the paper marks them: a elbow, b forearm, c wrist, d upper arm."""
    limb = sk.limbs["upper_limb_r"]
    assert limb.elbow is not None
    places = [
        (limb.elbow, 0.5 * (limb.directions["upper"] + limb.directions["fore"])),
        (0.5 * (limb.elbow + limb.wrist), limb.directions["fore"]),
        (limb.wrist, limb.directions["fore"]),
        (0.5 * (limb.shoulder + limb.elbow), limb.directions["upper"]),
    ]
    E = mesh.edges
    mid = 0.5 * (mesh.V[E[:, 0]] + mesh.V[E[:, 1]])
    vec = mesh.V[E[:, 1]] - mesh.V[E[:, 0]]
    vec /= np.linalg.norm(vec, axis=1)[:, None]
    out = []
    for point, axis in places:
        target = (point + limb.dorsal * limb.radius - centre) * scale
        axis = axis / np.linalg.norm(axis)
        d = np.linalg.norm(mid - target, axis=1)
        along = np.abs(vec @ axis)
        score = d - 0.02 * along  # near the place, and along the limb
        cand = np.argsort(score)[:20]
        best = cand[np.argmax(along[cand])]
        out.append([int(E[best, 0]), int(E[best, 1])])
    return out
