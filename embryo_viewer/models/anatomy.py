"""The synthetic embryo's anatomy as a function of the Carnegie stage.

Synthetic, anatomically inspired geometry; not medical data. The staging criteria of
O'Rahilly & Müller (Developmental Stages in Human Embryos) and Moore & Persaud's stage
descriptions say what appears when; the numbers only have to be plausible and
consistent. Every schedule is monotone in the stage except the tail, which grows
until stage 17 and then regresses (gone by 20).

The body is one curve (:mod:`~embryo_viewer.models.spine`) from the forebrain over the
crown (the midbrain at 13) down the back into the tail, with the brain's vesicles,
the face, the pharyngeal arches, the heart, the liver, the umbilical cord and the
limbs placed along it. Coordinates before normalisation ("raw units"): x lateral
(left +x), y cranial, z ventral.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from embryo_viewer.models.features import place_eyes, surface_features
from embryo_viewer.models.limbs import LimbAxes, limb
from embryo_viewer.models.schedule import sched
from embryo_viewer.models.sdf import Capsule, Ellipsoid, Primitive, Squashed
from embryo_viewer.models.spine import Region, Spine

__all__ = ["AGE_DAYS", "CRL_MM", "STAGES", "Skeleton", "build_skeleton", "sched"]

STAGES = tuple(range(13, 24))
#: approximate age (days after fertilisation) and greatest length (mm) per stage, within
#: the ranges O'Rahilly & Müller give
AGE_DAYS = {
    13: 30.0,
    14: 33.0,
    15: 36.0,
    16: 39.0,
    17: 41.0,
    18: 44.0,
    19: 47.5,
    20: 50.5,
    21: 52.0,
    22: 54.0,
    23: 56.5,
}
CRL_MM = {
    13: 5.0,
    14: 6.0,
    15: 8.0,
    16: 10.0,
    17: 12.5,
    18: 15.0,
    19: 17.0,
    20: 20.0,
    21: 23.0,
    22: 26.0,
    23: 30.0,
}
#: the published range of the greatest length per stage, mm (O'Rahilly & Müller)
GL_RANGE_MM = {
    13: (4.0, 6.0),
    14: (5.0, 7.0),
    15: (7.0, 9.0),
    16: (8.0, 11.0),
    17: (10.0, 13.0),
    18: (13.0, 17.0),
    19: (16.0, 18.0),
    20: (18.0, 22.0),
    21: (22.0, 24.0),
    22: (23.0, 28.0),
    23: (27.0, 31.0),
}


# --- the body axis, region by region: length, turn (degrees), radius at start and end.
# From 18 the body fills out towards a fetus's proportions: by 23 the head about a third
# of the greatest length wide and the abdomen about as wide as deep (first-trimester
# biparietal and abdominal diameters); the thorax only from 20, when the face has
# risen off the chest (before, a wider chest would fill the mouth)
REGIONS: dict[str, dict[str, dict[float, float]]] = {
    "forebrain": {
        "length": {13: 0.32, 18: 0.30, 23: 0.25},
        # the face rises off the chest by 19, its mouth clear of it (20 on the line 18-23)
        "turn": {13: 70.0, 18: 65.0, 19: 57.0, 20: 52.6, 23: 34.0},
        "r0": {13: 0.21, 18: 0.28, 23: 0.38},
        "r1": {13: 0.26, 18: 0.33, 23: 0.445},
    },
    "midbrain": {
        "length": {13: 0.42, 18: 0.36, 23: 0.30},
        "turn": {13: 95.0, 18: 80.0, 23: 49.0},
        "r0": {13: 0.27, 18: 0.34, 23: 0.455},
        "r1": {13: 0.27, 18: 0.33, 23: 0.435},
    },
    "hindbrain": {
        "length": {13: 0.42, 18: 0.36, 23: 0.30},
        "turn": {13: 25.0, 18: 25.0, 23: 25.0},
        "r0": {13: 0.25, 18: 0.30, 23: 0.38},
        "r1": {13: 0.21, 18: 0.24, 23: 0.285},
    },
    "neck": {
        "length": {13: 0.25, 18: 0.27, 23: 0.28},
        "turn": {13: 40.0, 18: 28.0, 23: 0.0},
        "r0": {13: 0.20, 18: 0.21, 23: 0.22},
        "r1": {13: 0.21, 18: 0.23, 23: 0.26},
    },
    "thorax": {
        "length": {13: 0.55, 18: 0.62, 23: 0.70},
        "turn": {13: 40.0, 18: 28.0, 23: 17.0},
        "r0": {13: 0.22, 18: 0.25, 20: 0.266, 23: 0.35},
        "r1": {13: 0.23, 18: 0.27, 20: 0.29, 23: 0.385},
    },
    "abdomen": {
        "length": {13: 0.50, 18: 0.60, 23: 0.66},
        "turn": {13: 40.0, 18: 32.0, 23: 25.0},
        "r0": {13: 0.23, 18: 0.27, 23: 0.385},
        "r1": {13: 0.20, 18: 0.25, 23: 0.36},
    },
    "sacrum": {
        "length": {13: 0.34, 18: 0.34, 23: 0.34},
        "turn": {13: 55.0, 18: 55.0, 23: 55.0},
        "r0": {13: 0.19, 18: 0.23, 23: 0.28},
        "r1": {13: 0.12, 18: 0.15, 23: 0.18},
    },
}
#: the tail's length (raw units): grows until 17, regresses, gone by 20; it curls
#: ventrally through TAIL_TURN degrees per unit of length
TAIL = {13: 0.40, 14: 0.44, 15: 0.48, 16: 0.52, 17: 0.60, 18: 0.40, 19: 0.20, 20: 0.0}
TAIL_TURN = 150.0
#: the body's tilt beyond crown-over-rump, degrees (towards ventral)
START = {13: 0.0, 18: 0.0, 23: 0.0}
#: the body's width over its depth, head and trunk: compressed sideways in the early
#: embryo, rounder from 18
HEAD_WIDTH = {13: 0.88, 18: 0.88, 23: 0.97}
TRUNK_WIDTH = {13: 0.72, 18: 0.76, 23: 0.95}
HEAD_REGIONS = ("forebrain", "midbrain", "hindbrain")
TRUNK_REGIONS = ("neck", "thorax", "abdomen", "sacrum")
#: the heart's semi-axes (lateral, cranio-caudal, ventral) as a share of the thorax's
#: radius: largest 13-16, smaller relative to the body after
HEART = {13: (1.1, 1.2, 1.2), 16: (1.05, 1.15, 1.1), 18: (0.9, 1.0, 0.8), 23: (0.6, 0.7, 0.45)}
#: where along the thorax the heart lies (it descends as the neck forms)
HEART_AT = {13: 0.35, 17: 0.3, 18: 0.2, 23: 0.4}
#: how far its centre lies ventral of the body axis, in body radii, and how smoothly
#: it joins the body (a groove round it while it is large)
HEART_OFFSET = {13: 1.66, 17: 1.5, 18: 1.38, 23: 1.17}
HEART_BLEND = {13: 0.05, 17: 0.05, 18: 0.12}
LIVER_BLEND = {15: 0.07, 17: 0.07, 18: 0.12}
#: the liver's (from 15)
LIVER = {14: (0.0, 0.0, 0.0), 15: (0.65, 0.7, 0.45), 18: (0.78, 0.95, 0.6), 23: (0.8, 1.0, 0.65)}
#: the umbilical cord's radius and length (raw units); the herniation's size (from 17)
CORD_RADIUS = {13: 0.075, 23: 0.11}
CORD_LENGTH = {13: 0.16, 23: 0.2}
HERNIA = {16: 0.0, 17: 0.05, 19: 0.10, 23: 0.13}
#: the pharyngeal arches: how far they stand out (raw units), gone into the face by 18
ARCH = {13: 0.045, 15: 0.04, 17: 0.02, 18: 0.0}
#: the face (the frontonasal, maxillary and mandibular prominences as one): how far it
#: stands out of the forebrain's rostral end and how far it reaches down towards the
#: neck, in forebrain radii; it grows out from under the brain as the jaws form
FACE_OUT = {13: 0.1, 17: 0.15, 20: 0.3, 23: 0.4}
FACE_DOWN = {13: 0.55, 18: 0.6, 23: 0.7}


@dataclass
class Skeleton:
    """Everything the mesher, the landmarks and the partitions need for one stage."""

    stage: float
    primitives: list[Primitive]
    limbs: dict[str, LimbAxes]
    spine: Spine
    tail_root: np.ndarray | None
    tail_tip: np.ndarray | None
    tail_base: np.ndarray | None = None  # where the tail partition starts
    tail_dir: np.ndarray | None = None
    #: the head: "centre", "dir" (crown-ward), "face" (ventral), "radius" (as a 1-array),
    #: the points its landmarks are snapped from: "crown", "front", "occiput", and the
    #: eyes' centres "eye_l", "eye_r"
    head: dict[str, np.ndarray] = field(default_factory=dict)
    #: named points of the body (raw units): the heart's and the liver's centres, ...
    marks: dict[str, np.ndarray] = field(default_factory=dict)
    #: the small surface features of the stage (:mod:`~embryo_viewer.models.features`),
    #: each one's primitives (also in ``primitives``) by name
    features: dict[str, list[Primitive]] = field(default_factory=dict)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _spine(stage: float) -> Spine:
    regions = []
    for name, s in REGIONS.items():
        regions.append(
            Region(
                name,
                sched(stage, s["length"]),
                sched(stage, s["turn"]),
                sched(stage, s["r0"]),
                sched(stage, s["r1"]),
            )
        )
    tail = sched(stage, TAIL)
    if tail > 0.02:
        r_end = regions[-1].r1
        regions.append(Region("tail", tail, TAIL_TURN * tail, r_end, 0.025))
    # the crown above the rump and the body's ventral side towards +z: the curve turned
    # about x so that their line is vertical, seen from the side where it opens to +z
    first = Spine(regions, 0.0, mirror=True)
    v = _rump(first) - _crown(first)
    tilt = np.degrees(np.arctan2(v[2], -v[1]))
    turned = [Spine(regions, a, mirror=True) for a in (tilt, -tilt)]
    best = min(turned, key=lambda sp: abs((_rump(sp) - _crown(sp))[2]))
    return Spine(regions, (tilt if best is turned[0] else -tilt) + sched(stage, START), mirror=True)


def _crown(spine: Spine) -> np.ndarray:
    """The top of the head: the dorsal side of the midbrain (3,)."""
    p, _, n, r = spine.at(spine.where("midbrain", 0.45))
    return p - n * r


def _rump(spine: Spine) -> np.ndarray:
    """The caudal end of the body: the dorsal side of the sacrum's end (3,)."""
    p, _, n, r = spine.at(spine.where("sacrum", 0.6))
    return p - n * r


def _body(stage: float, spine: Spine) -> list[Primitive]:
    """The body along the axis: capsules about 0.06 long, squashed sideways."""
    out: list[Primitive] = []
    head_w, trunk_w = sched(stage, HEAD_WIDTH), sched(stage, TRUNK_WIDTH)
    for region in spine.regions:
        a, b = spine.bounds[region.name]
        n = max(int(np.ceil((b - a) / 0.06)), 1)
        label = "head" if region.name in HEAD_REGIONS else region.name
        if region.name in TRUNK_REGIONS:
            label = "trunk"
        width = head_w if region.name in HEAD_REGIONS else trunk_w
        if region.name == "tail":
            width = 1.0
        for k in range(n):
            s0, s1 = a + (b - a) * k / n, a + (b - a) * (k + 1) / n
            p0, _, _, r0 = spine.at(s0)
            p1, _, _, r1 = spine.at(s1)
            cap = Capsule(label, 0.04, tuple(p0), tuple(p1), r0, r1)
            out.append(cap if width == 1.0 else Squashed(label, 0.04, cap, width))
    return out


def _brain(stage: float, spine: Spine) -> tuple[list[Primitive], dict[str, np.ndarray]]:
    """The brain's outline (forebrain, midbrain and hindbrain vesicles bulging the head,
    the isthmus a groove between the last two), the face, the eyes and the arches."""
    out: list[Primitive] = []
    head_w = sched(stage, HEAD_WIDTH)
    x = np.array([1.0, 0.0, 0.0])
    for name, frac, grow in (
        ("forebrain", 0.62, 1.06),
        ("midbrain", 0.45, 1.07),
        ("hindbrain", 0.3, 1.02),
    ):
        p, t, n, r = spine.at(spine.where(name, frac))
        centre = p - n * (0.05 * r)
        out.append(
            Ellipsoid(
                "head",
                0.06,
                tuple(centre),
                (head_w * grow * r, 1.05 * r, grow * r),
                (tuple(x), tuple(t), tuple(n)),
            )
        )
    # the face: the frontonasal prominence at the forebrain's rostral end
    p, t, n, r = spine.at(spine.where("forebrain", 0.12))
    face = p + n * (0.45 * r) - t * (sched(stage, FACE_OUT) * r)
    front = face + n * (0.55 * r + 0.05)  # the face's surface, for its landmark
    out.append(
        Ellipsoid(
            "head",
            0.06,
            tuple(face),
            (0.75 * head_w * r, 0.6 * r, sched(stage, FACE_DOWN) * r),
            (tuple(x), tuple(t), tuple(n)),
        )
    )
    # the pharyngeal region: the solid neck between the face, the hindbrain and the
    # heart, on which the arches stand
    p, t, n, r = spine.at(spine.where("hindbrain", 0.75))
    floor = p + n * (0.9 * r)
    centre = 0.5 * (floor + face)
    span = float(np.linalg.norm(floor - face))
    down = _unit(floor - face)
    side = np.cross(down, x)
    out.append(
        Ellipsoid(
            "head",
            0.08,
            tuple(centre),
            (0.7 * head_w * r, 0.5 * span + 0.2 * r, 0.75 * r),
            (tuple(x), tuple(down), tuple(_unit(side))),
        )
    )
    # the pharyngeal arches: bars down the sides of the neck below the hindbrain,
    # one behind the other (four at 13), standing out as ridges with grooves between
    ra = sched(stage, ARCH)
    if ra > 0.005:
        for i in range(4):
            p, t, n, r = spine.at(spine.where("hindbrain", 0.55 + 0.16 * i))
            size = 1.0 - 0.18 * i
            for side in (1.0, -1.0):
                top = p + x * side * (0.8 * head_w * r) + n * (0.2 * r)
                bottom = p + x * side * (0.45 * head_w * r) + n * (1.05 * r)
                out.append(
                    Capsule(
                        "head", 0.015, tuple(top), tuple(bottom), ra * size + 0.02, ra * size + 0.03
                    )
                )
    p, t, n, r = spine.at(spine.where("midbrain", 0.45))
    centre = p
    return out, {"crown": p - n * r, "face": face, "front": front, "centre": centre}


def _ventral_organs(stage: float, spine: Spine) -> tuple[list[Primitive], dict[str, np.ndarray]]:
    """The heart and liver prominences, the umbilical cord and its herniation."""
    out: list[Primitive] = []
    marks: dict[str, np.ndarray] = {}
    x = np.array([1.0, 0.0, 0.0])
    trunk_w = sched(stage, TRUNK_WIDTH)
    keys = sorted(HEART)
    heart = [float(np.interp(stage, keys, [HEART[k][i] for k in keys])) for i in range(3)]
    p, t, n, r = spine.at(spine.where("thorax", sched(stage, HEART_AT)))
    # in the hollow of the C under the face, standing out of the ventral body wall
    c = p + n * (sched(stage, HEART_OFFSET) * r)
    out.append(
        Ellipsoid(
            "trunk",
            sched(stage, HEART_BLEND),
            tuple(c),
            tuple(v * r for v in heart),
            (tuple(x), tuple(t), tuple(n)),
        )
    )
    marks["heart"] = c
    keys = sorted(LIVER)
    liver = [float(np.interp(stage, keys, [LIVER[k][i] for k in keys])) for i in range(3)]
    if liver[0] > 0:
        p, t, n, r = spine.at(spine.where("thorax", 0.85))
        c = p + n * (0.6 * r + 0.5 * liver[2] * r)
        out.append(
            Ellipsoid(
                "trunk",
                sched(stage, LIVER_BLEND),
                tuple(c),
                tuple(v * r for v in liver),
                (tuple(x), tuple(t), tuple(n)),
            )
        )
        marks["liver"] = c
    p, t, n, r = spine.at(spine.where("abdomen", 0.6))
    rc, lc = sched(stage, CORD_RADIUS), sched(stage, CORD_LENGTH)
    d = _unit(n + 0.45 * t)
    base = p + n * (0.6 * r)
    tip = base + d * (0.4 * r + lc)
    out.append(Capsule("trunk", 0.06, tuple(base), tuple(tip), 1.1 * rc, rc))
    hernia = sched(stage, HERNIA)
    if hernia > 0:
        c = base + d * (0.4 * r + 0.5 * lc)
        out.append(
            Ellipsoid(
                "trunk",
                0.04,
                tuple(c),
                (hernia * 1.1, hernia, hernia * 1.2),
                (tuple(x), tuple(t), tuple(d)),
            )
        )
    marks["cord"] = tip
    del trunk_w
    return out, marks


def build_skeleton(stage: float) -> Skeleton:
    """The primitives and key points of the synthetic embryo at ``stage`` (13-23)."""
    if not 13.0 <= stage <= 23.0:
        raise ValueError(f"stage must be within 13-23, got {stage}")
    spine = _spine(stage)
    prims = _body(stage, spine)
    brain, head_marks = _brain(stage, spine)
    organs, marks = _ventral_organs(stage, spine)
    prims += brain + organs
    eyes, eye_marks = place_eyes(stage, spine, prims)
    prims += eyes
    head_marks.update(eye_marks)
    trunk = [p for p in prims if p.label == "trunk"]
    trunk_w = sched(stage, TRUNK_WIDTH)
    limbs: dict[str, LimbAxes] = {}
    for side, tag in ((1.0, "l"), (-1.0, "r")):
        for upper, where in (
            (True, spine.where("thorax", 0.45)),
            (False, spine.where("sacrum", 0.15)),
        ):
            label = f"{'upper' if upper else 'lower'}_limb_{tag}"
            p, axes = limb(stage, spine, where, side, label, upper, trunk, trunk_w)
            prims += p
            limbs[label] = axes
    # the small features last: the limbs are placed on the trunk without them
    features = surface_features(stage, spine, list(prims), head_marks)
    prims += [prim for group in features.values() for prim in group]
    tail_root = tail_tip = tail_base = tail_dir = None
    if "tail" in spine.bounds:
        a, b = spine.bounds["tail"]
        p, t, n, r = spine.at(a)
        tail_base, tail_dir = p, t
        tail_root = p - n * r  # on its dorsal side
        q, tq, _, rq = spine.at(b)
        tail_tip = q + tq * rq
    centre = head_marks["centre"]
    up = _unit(head_marks["crown"] - centre)
    face = spine.at(spine.where("forebrain", 0.3))[2]
    face = _unit(face - (face @ up) * up)
    rh = float(np.linalg.norm(head_marks["crown"] - centre))
    p, _, n, r = spine.at(spine.where("hindbrain", 0.45))
    head = {
        "centre": centre,
        "dir": up,
        "face": face,
        "radius": np.array([rh]),
        "crown": head_marks["crown"],
        "front": head_marks["front"],
        "occiput": p - n * r,
        "eye_l": head_marks["eye_l"],
        "eye_r": head_marks["eye_r"],
    }
    return Skeleton(
        stage, prims, limbs, spine, tail_root, tail_tip, tail_base, tail_dir, head, marks, features
    )
