"""The limbs of the synthetic embryo, stage by stage: a flat ridge on the flank (13-15),
a paddle with a hand or foot plate (16-17) directed ventro-caudally, digital rays then
free digits with an elbow or knee (18-23); the lower limb about one stage behind, with
short toes close together. Raw units, as :mod:`~embryo_viewer.models.anatomy`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from embryo_viewer.models.schedule import sched
from embryo_viewer.models.sdf import Capsule, Ellipsoid, Pit, Primitive
from embryo_viewer.models.spine import Spine

__all__ = ["LimbAxes", "limb"]


# the upper limb's schedules (the lower limb follows one stage behind)
ARM = {
    12: 0.04,
    13: 0.06,
    14: 0.10,
    15: 0.15,
    16: 0.24,
    17: 0.32,
    18: 0.42,
    19: 0.48,
    20: 0.54,
    21: 0.60,
    22: 0.66,
    23: 0.72,
}  # shoulder to wrist
HAND = {
    12: 0.03,
    13: 0.04,
    14: 0.06,
    15: 0.09,
    16: 0.12,
    17: 0.15,
    18: 0.18,
    19: 0.21,
    20: 0.23,
    21: 0.25,
    22: 0.27,
    23: 0.29,
}  # wrist to fingertip
LIMB_RADIUS = {12: 0.05, 13: 0.06, 16: 0.09, 18: 0.10, 23: 0.115}
HAND_WIDTH = {12: 0.05, 13: 0.065, 16: 0.11, 18: 0.13, 23: 0.15}  # half width of the plate
#: the bud's half length along the body (a ridge elongated cranio-caudally) and its
#: half thickness (dorso-ventral), 13-15
RIDGE_LENGTH = {12: 0.15, 13: 0.19, 15: 0.2, 16: 0.16}
RIDGE_THICKNESS = {12: 0.05, 13: 0.06, 15: 0.08, 16: 0.09}
ELBOW = {17: 0.0, 18: 35.0, 20: 55.0, 23: 85.0}  # flexion, degrees
#: the limb's direction from its root, in the limb's stage: out of the flank (13-15),
#: then ventro-caudally (16 on), so that the hands come to lie over the heart
LIMB_VENTRAL = {13: 5.0, 15: 15.0, 16: 44.0, 17: 44.0, 18: 40.0, 19: 40.0, 23: 42.0}  # degrees
LIMB_CAUDAL = {13: 0.0, 16: 30.0, 23: 30.0}  # towards caudal, degrees
#: how far the plane in which the elbow (the knee) flexes leans lateral (> 0) or medial
#: (< 0) of ventral, in the limb's stage: lateral while the limbs stand out (the
#: elbow's lean keeps the hands off the chest), the knee's turning medial so that the
#: feet approach each other by 23, as the hands do
FLEX_LATERAL = {17: 0.55, 19: 0.4, 23: 0.3}
KNEE_LATERAL = {17: 0.55, 19: 0.2, 22: -0.4}
#: palm length / hand length: the web regresses, the fingers stay short (the middle
#: finger stands free by 0.28 of the hand's length at 23)
PALM = {19: 0.5, 21: 0.46, 23: 0.38}
#: ... and the sole's against the foot, the toes' shorter still
SOLE = {19: 0.5, 21: 0.42, 23: 0.30}
FINGER_RADIUS = 0.022
#: a free finger's radius at its base (in the palm) and at its tip, against
#: FINGER_RADIUS: thick, tapering slightly along its free part (the radius is
#: interpolated along the whole finger, most of it inside the plate); a steeper taper
#: of the free part alone cost the limb pair's morph and 22 -> 23's fingertips
#: (docs/validation.md)
FINGER_TAPER = (1.25, 1.0)
DIGIT_SPREAD = (-36.0, -14.0, 0.0, 13.0, 26.0)  # thumb first
#: the digits by name, in the order of DIGIT_SPREAD (and of ``LimbAxes.tips``)
DIGITS = ("thumb", "index", "middle", "ring", "little")
#: the limb stage from which the digits stand free of the plate (the upper limb's; the
#: lower limb follows one stage behind)
FREE_DIGITS = 21.0
DIGIT_OFFSET = (-0.9, -0.45, 0.0, 0.45, 0.9)
#: the toes against the fingers: length, spread, and the foot's width
TOE_LENGTH, TOE_SPREAD, FOOT_WIDTH = 0.45, 0.25, 0.85
#: how far the toes stand free of the foot plate (raw units; rays inside it before)
TOE_FREE = {17.5: -0.01, 19.0: 0.0, 20.0: 0.005, 22.0: 0.015}
#: the toes' radius against the fingers', and how far apart they stand (of the plate)
TOE_RADIUS, TOE_OFFSET = 1.3, 0.8
#: the notches between the digital rays at the plate's rim (their size; 0: none):
#: on the hand before the fingers are free, on the foot until the end of the series
NOTCH = {18.0: 0.0, 18.5: 0.018, 20.0: 0.025, 21.0: 0.0}
TOE_NOTCH = {18.5: 0.0, 19.0: 0.018, 20.0: 0.025, 22.0: 0.025}


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


@dataclass
class LimbAxes:
    """Key points of one limb (raw units)."""

    root: np.ndarray
    shoulder: np.ndarray
    elbow: np.ndarray | None
    wrist: np.ndarray
    tips: list[np.ndarray]  # fingertips (5) or the hand tip (1)
    palm: np.ndarray
    dorsal: np.ndarray  # unit vector to the dorsal side of the limb
    directions: dict[str, np.ndarray] = field(default_factory=dict)
    radius: float = 0.1
    cut: float = 0.0  # the limb partition starts this far from the root along "upper"
    rim: float = 0.0  # how far the hand or foot plate reaches from the palm along "hand"


def limb(
    stage: float,
    spine: Spine,
    where: float,
    side: float,
    label: str,
    upper: bool,
    trunk: list[Primitive],
    width: float,
) -> tuple[list[Primitive], LimbAxes]:
    """The primitives and key points of one limb, its root at arc length ``where`` of
    the body axis on the ``side`` (+1 left, -1 right) of a body ``width`` times as wide
    as deep; ``trunk``: the trunk's primitives (where the limb leaves them)."""
    s = stage if upper else stage - 1.0
    c, tan, n_in, rb = spine.at(where)
    rt = width * rb
    x = np.array([side, 0.0, 0.0])
    ventral = np.radians(sched(s, LIMB_VENTRAL))
    caudal = np.radians(sched(s, LIMB_CAUDAL))
    d = _unit(np.cos(ventral) * x + np.sin(ventral) * n_in + np.tan(caudal) * tan)
    root = c + x * (0.85 * rt) - n_in * (0.25 * rb if upper else 0.1 * rb)
    arm, hand = sched(s, ARM), sched(s, HAND)
    r0 = sched(s, LIMB_RADIUS)
    # the plane in which the elbow flexes: the limb direction and ventral
    b = n_in - (n_in @ d) * d
    lean = sched(s, FLEX_LATERAL if upper else KNEE_LATERAL) * x
    b = _unit(_unit(b) + lean - (lean @ d) * d)
    flex = np.radians(sched(s, ELBOW))
    if s < 16.0:
        along = _unit(tan - (tan @ d) * d)  # the body's axis across the limb
        part = _ridge(s, label, root, d, along, arm, hand)
    else:
        part = _arm_and_hand(s, label, upper, side, root, d, b, flex, arm, hand, r0)
    prims, elbow, d2, wrist, palm, hand_dir, tips, rim, thick_dir = part
    dorsal = _unit(-n_in + (n_in @ d) * d) if abs(n_in @ d) < 0.999 else thick_dir
    cut, shoulder = _limb_cut(trunk, root, d, arm, hand, r0, tips)
    directions = {
        "upper": d,
        "fore": d2,
        "hand": hand_dir,
        "width": side * _unit(np.cross(hand_dir, b)),
        "flex": b,
        "hinge": _unit(np.cross(d, b)),
        "flex_angle": np.array([flex if s >= 18 else 0.0]),
    }
    axes = LimbAxes(root, shoulder, elbow, wrist, tips, palm, dorsal, directions, r0, cut, rim)
    return prims, axes


def _ridge(
    s: float,
    label: str,
    root: np.ndarray,
    d: np.ndarray,
    along: np.ndarray,
    arm: float,
    hand: float,
) -> tuple:  # type: ignore[type-arg]
    """Before stage 16: a flat ridge on the flank, elongated along the body, that grows
    out (its primitive, no elbow, its wrist, palm, hand direction, tip, rim, thickness
    direction)."""
    half = sched(s, RIDGE_LENGTH)
    thick = sched(s, RIDGE_THICKNESS)
    reach = 0.5 * (arm + hand) + 0.5 * thick
    wrist = root + d * (0.65 * (arm + hand))
    palm = root + d * (0.5 * (arm + hand))
    thick_dir = _unit(np.cross(d, along))
    prims: list[Primitive] = [
        Ellipsoid(
            label,
            0.06,
            tuple(root + d * (0.5 * (arm + hand))),
            (reach, half, thick),
            (tuple(d), tuple(along), tuple(thick_dir)),
        )
    ]
    tips = [root + d * (0.5 * (arm + hand) + reach)]
    return prims, None, d, wrist, palm, d, tips, reach, thick_dir


def _arm_and_hand(
    s: float,
    label: str,
    upper: bool,
    side: float,
    root: np.ndarray,
    d: np.ndarray,
    b: np.ndarray,
    flex: float,
    arm: float,
    hand: float,
    r0: float,
) -> tuple:  # type: ignore[type-arg]
    """From stage 16: the arm (bent at the elbow from 18), the hand or foot plate and,
    from 17.5, the digits (the same tuple as :func:`_ridge`)."""
    prims: list[Primitive] = []
    if s >= 18:
        elbow = root + d * (0.5 * arm)
        d2 = _unit(np.cos(flex) * d + np.sin(flex) * b)
        wrist = elbow + d2 * (0.5 * arm)
        prims.append(Capsule(label, 0.06, tuple(root), tuple(elbow), r0, 0.85 * r0))
        prims.append(Capsule(label, 0.05, tuple(elbow), tuple(wrist), 0.85 * r0, 0.7 * r0))
    else:
        elbow = None
        d2 = d
        wrist = root + d * arm
        prims.append(Capsule(label, 0.06, tuple(root), tuple(wrist), r0, 0.8 * r0))
    hand_dir = d2
    # across the plate towards its preaxial (cranial, radial or tibial) border, where
    # the thumb and the big toe are: a mirror image on the right, not a left hand
    w_dir = side * _unit(np.cross(hand_dir, b))
    thick_dir = np.cross(w_dir, hand_dir)
    palm_frac = sched(s, PALM if upper else SOLE) if s >= 19 else 0.5
    plen = palm_frac * hand
    palm = wrist + hand_dir * plen
    rim = plen + 0.02
    thickness = max(0.6 * r0, 0.04)
    plate = sched(s, HAND_WIDTH) * (1.0 if upper else FOOT_WIDTH)
    prims.append(
        Ellipsoid(
            label,
            0.05,
            tuple(palm),
            (rim, plate, thickness),
            (tuple(hand_dir), tuple(w_dir), tuple(thick_dir)),
        )
    )
    if s >= 17.5:
        frame = (palm, hand_dir, w_dir)
        digits, tips = _digits(s, label, upper, frame, plate, plen, hand, thickness)
        prims += digits
    else:
        tips = [palm + hand_dir * (plen + 0.02)]
    return prims, elbow, d2, wrist, palm, hand_dir, tips, rim, thick_dir


def _digits(
    s: float,
    label: str,
    upper: bool,
    frame: tuple[np.ndarray, np.ndarray, np.ndarray],
    plate: float,
    plen: float,
    hand: float,
    thickness: float,
) -> tuple[list[Primitive], list[np.ndarray]]:
    """The fingers or toes from the plate (``frame``: the palm, the hand's direction and
    the plate's width direction), with the notches between their rays; and their tips."""
    palm, hand_dir, w_dir = frame
    prims: list[Primitive] = []
    tips: list[np.ndarray] = []
    spread_k = 1.0 if upper else TOE_SPREAD
    for spread, off in zip(DIGIT_SPREAD, DIGIT_OFFSET, strict=True):
        a = np.radians(spread_k * (spread if s >= FREE_DIGITS else 0.45 * spread))
        ddir = _unit(np.cos(a) * hand_dir + np.sin(a) * w_dir)
        base = palm + w_dir * (off * 0.65 * plate)
        length = max(hand - plen - FINGER_RADIUS, 0.02) + 0.4 * plen
        if not upper:
            # short toes from the plate's distal half, just free of its rim
            base = palm + w_dir * (off * TOE_OFFSET * plate) + hand_dir * (0.35 * plen)
            length = 0.65 * plen + 0.02 + sched(s, TOE_FREE)
            length = max(length, TOE_LENGTH * 0.5 * plen)
        if spread == DIGIT_SPREAD[0]:
            length *= 0.8 if upper else 1.1  # a short thumb, a big toe
        rr = FINGER_RADIUS if s >= FREE_DIGITS else min(FINGER_RADIUS, 0.9 * thickness)
        if not upper:
            rr *= TOE_RADIUS * (1.25 if spread == DIGIT_SPREAD[0] else 1.0)
        ra, rb = rr, rr
        if upper and s >= FREE_DIGITS:
            ra, rb = rr * FINGER_TAPER[0], rr * FINGER_TAPER[1]
        tip = base + ddir * length
        blend = 0.012 if s >= FREE_DIGITS else 0.03
        prims.append(Capsule(label, blend, tuple(base), tuple(tip), ra, rb))
        tips.append(tip + ddir * rr)
    notch = sched(s, NOTCH if upper else TOE_NOTCH)
    if notch > 0:  # between the rays, at the plate's rim
        for a, b in zip(tips[:-1], tips[1:], strict=True):
            at = 0.5 * (a + b) - hand_dir * (0.3 * notch)
            prims.append(Pit(label, 0.008, Ellipsoid(label, 0.0, tuple(at), (notch,) * 3)))
    return prims, tips


def _limb_cut(
    trunk: list[Primitive],
    root: np.ndarray,
    d: np.ndarray,
    arm: float,
    hand: float,
    r0: float,
    tips: list[np.ndarray],
) -> tuple[float, np.ndarray]:
    """Where the limb partition starts (a little beyond where the axis leaves the
    trunk, along ``d`` from the root) and the shoulder there."""
    ts = np.linspace(0.0, arm + hand + 0.3, 240)
    inside = np.min([p.distance(root + ts[:, None] * d) for p in trunk], axis=0) < 0.0
    exit_at = float(ts[np.argmin(inside)]) if not inside.all() else arm
    reach_all = float(np.max([(t - root) @ d for t in tips]))
    cut = min(exit_at + 0.3 * r0, 0.5 * (exit_at + reach_all))
    shoulder = root + d * (cut + 0.1 * max(arm - cut, 0.0))
    return cut, shoulder
