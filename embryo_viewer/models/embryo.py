"""The synthetic embryo series, Carnegie stages 13-23: meshes, landmarks, partitions.

Synthetic models, not medical data. Each stage is generated on its own from
the implicit anatomy of :mod:`anatomy` (so meshes have their own
connectivity, as real models would), normalised so that the roots of the upper
and lower limbs are 1 unit apart (as in the paper), with the real crown-rump
length and age kept as metadata.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from embryo_viewer.core.geometry.closest import closest_points
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.models.anatomy import AGE_DAYS, CRL_MM, STAGES, Skeleton, build_skeleton
from embryo_viewer.models.limbs import DIGITS, FREE_DIGITS
from embryo_viewer.models.mesher import polygonise
from embryo_viewer.models.sdf import label_points

__all__ = [
    "DEFAULT_FACES",
    "PARTITION_NAMES",
    "StageModel",
    "fingertip_name",
    "generate_stage",
    "grow_faces",
    "normalisation",
    "snap_landmarks",
    "stage_metadata",
]

DEFAULT_FACES = 30_000
#: partition ids, the same at every stage (the tail is absent from stage 20 on)
PARTITION_NAMES = {
    0: "head",
    1: "trunk (dorsal)",
    2: "trunk (ventral)",
    3: "left upper limb",
    4: "right upper limb",
    5: "left lower limb",
    6: "right lower limb",
    7: "tail",
}
_PART_OF_LABEL = {
    "head": 0,
    "upper_limb_l": 3,
    "upper_limb_r": 4,
    "lower_limb_l": 5,
    "lower_limb_r": 6,
    "tail": 7,
}
#: voxel size of the implicit surface (raw units): resolves the fingers of stage 23
SPACING = 0.015


@dataclass
class StageModel:
    """One generated model.

    Attributes:
        stage: Carnegie stage.
        mesh: the normalised surface (1 unit between the upper and lower limb roots).
        landmarks: name -> (3,) point on the surface.
        partitions: (m,) int64 partition id per face (see PARTITION_NAMES).
        metadata: stage, age in days, crown-rump length in mm, scale, ...
        observed_edges: suggested Fig. 4 edges (limb models only), vertex pairs.
    """

    stage: int
    mesh: Mesh
    landmarks: dict[str, np.ndarray]
    partitions: np.ndarray
    metadata: dict[str, object]
    observed_edges: list[list[int]] = field(default_factory=list)


def normalisation(sk: Skeleton) -> tuple[np.ndarray, float]:
    """Centre (3,) and scale: the limb roots 1 unit apart, centred between them."""
    roots = [
        sk.limbs[k].root for k in ("upper_limb_l", "lower_limb_l", "upper_limb_r", "lower_limb_r")
    ]
    dist = 0.5 * (np.linalg.norm(roots[0] - roots[1]) + np.linalg.norm(roots[2] - roots[3]))
    return np.mean(roots, axis=0), 1.0 / float(dist)


def fingertip_name(side: str, digit: str) -> str:
    """The landmark on the tip of ``digit`` (of :data:`~embryo_viewer.models.limbs.DIGITS`)
    of the ``side`` ("l" or "r") hand: the middle finger's is ``fingertip``, the hand's
    tip before the digits form."""
    return f"{side}_fingertip" if digit == "middle" else f"{side}_{digit}_tip"


def _raw_landmarks(sk: Skeleton) -> dict[str, np.ndarray]:
    """Named points near the surface (raw units), before snapping."""
    out: dict[str, np.ndarray] = {}
    for tag in ("l", "r"):
        limb = sk.limbs[f"upper_limb_{tag}"]
        off = limb.dorsal * limb.radius
        out[f"{tag}_shoulder"] = limb.shoulder + off
        if limb.elbow is not None:
            out[f"{tag}_elbow"] = limb.elbow + off
        out[f"{tag}_wrist"] = limb.wrist + limb.dorsal * (0.7 * limb.radius)
        mid = limb.tips[len(limb.tips) // 2]
        out[fingertip_name(tag, "middle")] = mid  # the hand tip before the digits form
        if sk.stage >= FREE_DIGITS and len(limb.tips) == len(DIGITS):
            # each free finger's tip: a finger without its own landmark is left to the
            # disk maps, which crowd the fingers and wrap a few long triangles round it
            for name, tip in zip(DIGITS, limb.tips, strict=True):
                out[fingertip_name(tag, name)] = tip
    if sk.tail_root is not None and sk.tail_tip is not None:
        out["tail_root"] = sk.tail_root
        out["tail_tip"] = sk.tail_tip
    out.update(_body_landmarks(sk))
    return out


#: the landmarks on the median plane, and how far from it (model units) they may lie
MIDLINE = ("crown", "face", "occiput")
MIDLINE_BAND = 0.03
#: the partition each landmark is snapped into (see PARTITION_NAMES)
BODY_LANDMARK_PARTS = {
    **{k: 0 for k in ("crown", "face", "l_head", "r_head", "occiput")},
    **{
        f"{side}_{k}": pid
        for side, pid in (("l", 3), ("r", 4))
        for k in ("shoulder", "elbow", "wrist", "fingertip")
    },
    **{fingertip_name(side, name): pid for side, pid in (("l", 3), ("r", 4)) for name in DIGITS},
    "l_ankle": 5,
    "l_toetip": 5,
    "r_ankle": 6,
    "r_toetip": 6,
}


def _body_landmarks(sk: Skeleton) -> dict[str, np.ndarray]:
    """Landmarks on the head, the trunk (dorsal and ventral midlines) and the lower limbs,
    each well inside its partition, so that W' is fitted over the whole body and not
    extrapolated from the upper limbs and the tail (raw units, before snapping)."""
    out: dict[str, np.ndarray] = {}
    h = sk.head
    if h:
        c, up, face, r = h["centre"], h["dir"], h["face"], float(h["radius"][0])
        x = np.array([1.0, 0.0, 0.0])
        out["crown"] = h["crown"] + up * (0.3 * r)
        out["face"] = h["front"]
        out["l_head"] = c + x * (1.6 * r) - up * (0.2 * r)
        out["r_head"] = c - x * (1.6 * r) - up * (0.2 * r)
        out["occiput"] = h["occiput"] - face * (0.3 * r)
    for tag in ("l", "r"):
        limb = sk.limbs[f"lower_limb_{tag}"]
        out[f"{tag}_ankle"] = limb.wrist + limb.dorsal * (0.7 * limb.radius)
        out[f"{tag}_toetip"] = limb.tips[len(limb.tips) // 2]
    return out


#: trunk landmarks: name -> (partition, position along the trunk from neck to rump)
TRUNK_LANDMARKS = {
    "back_upper": (1, 0.3),
    "back_mid": (1, 0.5),
    "back_lower": (1, 0.7),
    "chest": (2, 0.3),
    "belly": (2, 0.5),
    "pelvis": (2, 0.7),
}


def _trunk_landmarks(
    mesh: Mesh, parts: np.ndarray, sk: Skeleton, centre: np.ndarray, scale: float
) -> dict[str, np.ndarray]:
    """Midline points of the trunk: on the dorsal partition the face centroid most dorsal
    of the body axis at a given share of the trunk's length, on the ventral one the most
    ventral. Chosen from the partitions themselves (3 face rings inside), so they stay in
    their partition however the head and tail curl over them."""
    adj = mesh.face_neighbours
    cen = mesh.V[mesh.F].mean(axis=1)
    raw = cen / scale + centre
    lo, hi = _trunk_span(sk)
    s, off = sk.spine.locate(raw, (lo, hi))
    out: dict[str, np.ndarray] = {}
    for name, (pid, u) in TRUNK_LANDMARKS.items():
        inside = _interior(adj, parts == pid, 3)
        target = lo + u * (hi - lo)
        ok = inside & (np.abs(s - target) < 0.03) & (np.abs(raw[:, 0]) < 0.08)
        if not ok.any():
            continue
        idx = np.flatnonzero(ok)
        pick = idx[np.argmin(off[idx])] if pid == 1 else idx[np.argmax(off[idx])]
        out[name] = cen[pick]
    return out


def _trunk_span(sk: Skeleton) -> tuple[float, float]:
    """The arc lengths of the body axis from the neck to the rump."""
    return sk.spine.bounds["neck"][0], sk.spine.bounds["sacrum"][1]


def _interior(adj, faces: np.ndarray, rings: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The faces (m,) bool of ``faces`` at least ``rings`` face rings from any other face
    (``adj``: the symmetric face adjacency)."""
    inside = faces.copy()
    for _ in range(rings):
        inside = inside & ~(adj @ (~inside).astype(np.float64) > 0)
    return inside


def snap_landmarks(
    mesh: Mesh, points: dict[str, np.ndarray], parts: np.ndarray | None = None
) -> dict[str, np.ndarray]:
    """Snap to the nearest surface point; the landmarks of :data:`BODY_LANDMARK_PARTS` to
    the nearest point of their own partition, at least 3 face rings inside it (in a C-shaped
    early embryo the head lies over the belly, and the nearest point could be the wrong
    part), those of :data:`MIDLINE` on the median plane."""
    if not points:
        return {}
    names = list(points)
    snapped, _, _ = closest_points(mesh.V, mesh.F, np.array([points[n] for n in names]))
    out = {n: snapped[i] for i, n in enumerate(names)}
    if parts is None:
        return out
    adj = mesh.face_neighbours
    for n in names:
        pid = BODY_LANDMARK_PARTS.get(n)
        if pid is None:
            continue
        inside = _interior(adj, parts == pid, 3)
        if n in MIDLINE:  # on the median plane (a mirror-symmetric body has two nearest)
            middle = inside & (np.abs(mesh.face_centroids[:, 0]) < MIDLINE_BAND)
            inside = middle if middle.any() else inside
        faces = np.flatnonzero(inside if inside.any() else parts == pid)
        q, _, _ = closest_points(mesh.V, mesh.F[faces], points[n][None])
        out[n] = q[0]
    return out


def _partitions(mesh_raw: Mesh, sk: Skeleton) -> np.ndarray:
    """Per-face partition ids from the nearest anatomical part; trunk split dorsal / ventral."""
    cen = mesh_raw.V[mesh_raw.F].mean(axis=1)
    labels = _anatomical_labels(sk, cen)
    parts = np.full(len(cen), -1, dtype=np.int64)
    for name, pid in _PART_OF_LABEL.items():
        parts[labels == name] = pid
    trunk = labels == "trunk"
    # dorsal / ventral: either side of the trunk's axis
    p = cen[trunk]
    radial = _radial(sk, p)
    # near a limb, move the split so that it runs through the middle of the limb's root
    # (each limb's hole then straddles the split and both halves stay disks)
    for limb in sk.limbs.values():
        hole = limb.root + limb.directions["upper"] * limb.cut
        sigma = 2.5 * limb.radius
        w = np.exp(-np.sum((p - hole) ** 2, axis=1) / sigma**2)
        radial -= w * _radial(sk, hole[None])[0]
    parts[np.flatnonzero(trunk)] = np.where(radial < 0.0, 2, 1)
    return _clean_islands(mesh_raw, parts)


def _radial(sk: Skeleton, points: np.ndarray) -> np.ndarray:
    """Signed distance (m,) of ``points`` (m, 3) from the trunk's axis along its ventral
    normal, in the median view (< 0: ventral)."""
    return -sk.spine.locate(points, _trunk_span(sk))[1]


#: how much nearer than they are the head's parts count when the surface is divided
#: into partitions (of the head's radius)
HEAD_REACH = 0.25


def _anatomical_labels(sk: Skeleton, points: np.ndarray) -> np.ndarray:
    """Nearest anatomical part of each point; limbs and tail cut by a plane at their root."""
    # the head reaches a little past the crease under the chin, so that its junction
    # with the trunk runs down the front of the neck, not along the crease
    reach = {"head": HEAD_REACH * float(sk.head["radius"][0])} if sk.head else None
    labels = label_points(sk.primitives, points, reach)
    for name, limb in sk.limbs.items():
        start = limb.root + limb.directions["upper"] * limb.cut
        behind = (points - start) @ limb.directions["upper"] < 0.0
        labels[(labels == name) & behind] = "trunk"
    if sk.tail_base is not None and sk.tail_dir is not None:
        behind = (points - sk.tail_base) @ sk.tail_dir < 0.0
        labels[(labels == "tail") & behind] = "trunk"
    return labels


def grow_faces(mesh: Mesh, faces: np.ndarray, rings: int) -> np.ndarray:
    """The face mask grown by ``rings`` rings of edge-adjacent faces."""
    adj = mesh.face_neighbours
    mask = faces.copy()
    for _ in range(rings):
        mask = mask | (adj @ mask.astype(np.float64) > 0)
    return mask


def _clean_islands(mesh: Mesh, parts: np.ndarray, rounds: int = 10) -> np.ndarray:
    """Give every piece of a partition but its largest to the neighbours around it."""
    from scipy.sparse.csgraph import connected_components

    adj = mesh.face_neighbours
    parts = parts.copy()
    for _ in range(rounds):
        changed = False
        for pid in np.unique(parts):
            idx = np.flatnonzero(parts == pid)
            n, lab = connected_components(adj[idx][:, idx], directed=False)
            if n <= 1:
                continue
            keep = np.bincount(lab).argmax()
            for comp in range(n):
                if comp == keep:
                    continue
                faces = idx[lab == comp]
                nb = adj[faces].indices
                nb_parts = parts[nb]
                nb_parts = nb_parts[nb_parts != pid]
                if len(nb_parts):
                    parts[faces] = np.bincount(nb_parts).argmax()
                    changed = True
        if not changed:
            break
    return parts


def generate_stage(stage: int, faces: int = DEFAULT_FACES) -> StageModel:
    """Generate the whole-embryo model of ``stage`` (13-23) with ``faces`` triangles."""
    if stage not in STAGES:
        raise ValueError(f"stage must be one of {STAGES[0]}-{STAGES[-1]}, got {stage}")
    sk = build_skeleton(float(stage))
    raw = polygonise(sk.primitives, SPACING, faces, name=f"stage {stage}")
    parts = _partitions(raw, sk)
    centre, scale = normalisation(sk)
    mesh = Mesh((raw.V - centre) * scale, raw.F, name=f"stage {stage}")
    raw_lms = _raw_landmarks(sk)
    landmarks = snap_landmarks(mesh, {k: (v - centre) * scale for k, v in raw_lms.items()}, parts)
    landmarks.update(_trunk_landmarks(mesh, parts, sk, centre, scale))
    meta = stage_metadata(stage, scale, centre)
    return StageModel(stage, mesh, landmarks, parts, meta)


def stage_metadata(stage: int, scale: float, centre: np.ndarray) -> dict[str, object]:
    return {
        "carnegie_stage": stage,
        "age_days": AGE_DAYS[stage],
        "crown_rump_length_mm": CRL_MM[stage],
        "units": "normalised: 1 = distance between the roots of the upper and lower limbs",
        "scale_from_generator_units": scale,
        "centre_in_generator_units": [float(c) for c in centre],
        "synthetic": "synthetic model, not medical data",
    }
