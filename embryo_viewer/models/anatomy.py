"""The synthetic embryo's anatomy as a function of the Carnegie stage.

Synthetic, anatomically inspired geometry; not medical data. Moore & Persaud's
stage descriptions are the reference for what appears when; the numbers only
have to be plausible and consistent. Every schedule is monotone in the stage
except the tail, which grows until stage 17 and then regresses (gone by 20).

Coordinates before normalisation ("raw units"): x lateral (left +x), y
cranial, z ventral; the trunk is a C-shaped arc in the y-z plane.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from embryo_viewer.models.sdf import Capsule, Ellipsoid, Primitive

__all__ = ["AGE_DAYS", "CRL_MM", "STAGES", "Skeleton", "build_skeleton"]

STAGES = tuple(range(13, 24))
#: approximate age (days after fertilisation) and crown-rump length (mm) per stage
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

TRUNK_LENGTH = 2.0
U_UPPER, U_LOWER = 0.22, 0.80


def sched(stage: float, anchors: dict[float, float]) -> float:
    """Piecewise-linear schedule through ``anchors`` {stage: value}."""
    keys = sorted(anchors)
    return float(np.interp(stage, keys, [anchors[k] for k in keys]))


# --- the schedules (raw units; about 1 raw unit between the limb roots) ----------------
TRUNK_ANGLE = {13: 215.0, 16: 190.0, 18: 165.0, 20: 135.0, 23: 100.0}  # degrees of the C
TRUNK_RADIUS = {13: 0.22, 18: 0.28, 23: 0.34}
HEAD_RADIUS = {13: 0.40, 18: 0.50, 23: 0.58}
HEAD_FLEXION = {13: 75.0, 18: 55.0, 23: 30.0}  # degrees towards ventral
EYE_RADIUS = {13: 0.06, 18: 0.09, 23: 0.11}
ARCH_RADIUS = {13: 0.05, 15: 0.045, 17: 0.025, 18: 0.0}  # pharyngeal arches, fade by 18
HEART = {13: 1.0, 17: 0.8, 23: 0.55}  # heart/liver prominence, relative
# limbs (upper; the lower limb follows one stage behind)
ARM = {
    12: 0.05,
    13: 0.10,
    14: 0.15,
    15: 0.20,
    16: 0.27,
    17: 0.34,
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
LIMB_RADIUS = {12: 0.05, 13: 0.075, 16: 0.095, 18: 0.105, 23: 0.12}
HAND_WIDTH = {12: 0.05, 13: 0.065, 16: 0.11, 18: 0.13, 23: 0.15}  # half width of the plate
ELBOW = {17: 0.0, 18: 35.0, 20: 55.0, 23: 85.0}  # flexion, degrees
LIMB_VENTRAL = {13: 10.0, 18: 20.0, 23: 30.0}  # tilt of the upper segment towards ventral
LIMB_CAUDAL = {13: 15.0, 23: 30.0}
PALM = {19: 0.5, 21: 0.42, 23: 0.30}  # palm length / hand length: the web regresses
TAIL = {13: 0.30, 14: 0.36, 15: 0.41, 16: 0.45, 17: 0.48, 18: 0.36, 19: 0.20, 20: 0.0}
FINGER_RADIUS = 0.021
DIGIT_SPREAD = (-36.0, -14.0, 0.0, 13.0, 26.0)  # thumb first
DIGIT_OFFSET = (-0.9, -0.45, 0.0, 0.45, 0.9)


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


@dataclass
class Skeleton:
    """Everything the mesher, the landmarks and the partitions need for one stage."""

    stage: float
    primitives: list[Primitive]
    limbs: dict[str, LimbAxes]
    tail_root: np.ndarray | None
    tail_tip: np.ndarray | None
    arc_centre: np.ndarray
    arc_radius: float
    arc_range: tuple[float, float]  # phi at neck and rump (radians)
    tail_base: np.ndarray | None = None  # where the tail partition starts
    tail_dir: np.ndarray | None = None
    #: the head: "centre", "dir" (crown-ward), "face" (ventral), "radius" (as a 1-array)
    head: dict[str, np.ndarray] = field(default_factory=dict)

    def centreline(self, phi: np.ndarray) -> np.ndarray:
        """Trunk centreline points (m, 3) at angles ``phi`` (m,)."""
        return self.arc_centre + self.arc_radius * np.column_stack(
            [np.zeros_like(phi), np.cos(phi), -np.sin(phi)]
        )


class _Arc:
    def __init__(self, stage: float) -> None:
        self.theta = np.radians(sched(stage, TRUNK_ANGLE))
        self.R = TRUNK_LENGTH / self.theta
        self.phi_a = np.pi / 2 - self.theta / 2
        self.phi_b = np.pi / 2 + self.theta / 2

    def phi(self, u: float) -> float:
        return self.phi_a + u * self.theta

    def point(self, phi: float, radius: float | None = None) -> np.ndarray:
        r = self.R if radius is None else radius
        return r * np.array([0.0, np.cos(phi), -np.sin(phi)])

    def tangent(self, phi: float) -> np.ndarray:
        """Unit tangent towards caudal (increasing phi)."""
        return np.array([0.0, -np.sin(phi), -np.cos(phi)])

    def inward(self, phi: float) -> np.ndarray:
        """Unit normal towards the centre of the C: ventral."""
        return -self.point(phi) / self.R


def _trunk_radius(stage: float, u: float) -> float:
    return sched(stage, TRUNK_RADIUS) * (0.78 + 0.42 * np.sin(np.pi * np.clip(u, 0.0, 1.0)))


def _limb(
    stage: float,
    arc: _Arc,
    u: float,
    side: float,
    label: str,
    upper: bool,
    trunk: list[Primitive],
) -> tuple[list[Primitive], LimbAxes]:
    s = stage if upper else stage - 1.0
    phi = arc.phi(u)
    c = arc.point(phi)
    rt = _trunk_radius(stage, u)
    x = np.array([side, 0.0, 0.0])
    n_in = arc.inward(phi)
    tan = arc.tangent(phi)
    ventral = np.radians(sched(stage, LIMB_VENTRAL))
    caudal = np.radians(sched(stage, LIMB_CAUDAL))
    d = _unit(np.cos(ventral) * x + np.sin(ventral) * n_in + np.tan(caudal) * tan)
    root = c + x * (0.85 * rt)
    arm = sched(s, ARM)
    hand = sched(s, HAND)
    r0 = sched(s, LIMB_RADIUS)
    width = sched(s, HAND_WIDTH)
    # the plane in which the elbow flexes: the limb direction and ventral
    b = n_in - (n_in @ d) * d
    b = _unit(_unit(b) + 0.55 * x - (0.55 * x @ d) * d)  # ventral, kept lateral
    prims: list[Primitive] = []
    flex = np.radians(sched(s, ELBOW))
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
    w_dir = _unit(np.cross(hand_dir, b))
    thick_dir = np.cross(w_dir, hand_dir)
    tips: list[np.ndarray] = []
    # the hand: a rounded bud that flattens into a plate, then digital rays, then fingers
    palm_frac = sched(s, PALM) if s >= 19 else 0.5
    plen = palm_frac * hand
    palm = wrist + hand_dir * plen
    thickness = float(np.interp(s, [13.0, 16.0], [0.8 * width, max(0.6 * r0, 0.04)]))
    prims.append(
        Ellipsoid(
            label,
            0.05,
            tuple(palm),
            (plen + 0.02, width, thickness),
            (tuple(hand_dir), tuple(w_dir), tuple(thick_dir)),
        )
    )
    if s >= 17.5:
        for spread, off in zip(DIGIT_SPREAD, DIGIT_OFFSET, strict=True):
            a = np.radians(spread if s >= 21 else 0.45 * spread)
            ddir = _unit(np.cos(a) * hand_dir + np.sin(a) * w_dir)
            base = palm + w_dir * (off * 0.65 * width)
            length = max(hand - plen - FINGER_RADIUS, 0.02) + 0.4 * plen
            if spread == DIGIT_SPREAD[0]:
                length *= 0.8  # the thumb is shorter
            rr = FINGER_RADIUS if s >= 21 else min(FINGER_RADIUS, 0.9 * thickness)
            tip = base + ddir * length
            prims.append(
                Capsule(label, 0.012 if s >= 21 else 0.03, tuple(base), tuple(tip), rr, rr)
            )
            tips.append(tip + ddir * rr)
    else:
        tips.append(palm + hand_dir * (plen + 0.02))
    dorsal = _unit(-n_in + (n_in @ d) * d) if abs(n_in @ d) < 0.999 else thick_dir
    # the limb partition starts a little beyond where the axis leaves the trunk
    ts = np.linspace(0.0, arm + hand, 200)
    inside = np.min([p.distance(root + ts[:, None] * d) for p in trunk], axis=0) < 0.0
    exit_at = float(ts[np.argmin(inside)]) if not inside.all() else arm
    cut = min(exit_at + 0.3 * r0, 0.5 * (exit_at + arm + hand))
    shoulder = root + d * (cut + 0.1 * max(arm - cut, 0.0))
    axes = LimbAxes(
        root,
        shoulder,
        elbow,
        wrist,
        tips,
        palm,
        dorsal,
        {
            "upper": d,
            "fore": d2,
            "hand": hand_dir,
            "width": w_dir,
            "flex": b,
            "hinge": _unit(np.cross(d, b)),
            "flex_angle": np.array([flex if s >= 18 else 0.0]),
        },
        r0,
        cut,
    )
    return prims, axes


def build_skeleton(stage: float) -> Skeleton:
    """The primitives and key points of the synthetic embryo at ``stage`` (13-23)."""
    if not 13.0 <= stage <= 23.0:
        raise ValueError(f"stage must be within 13-23, got {stage}")
    arc = _Arc(stage)
    prims: list[Primitive] = []
    # trunk: a chain of capsules along the C
    n = 14
    us = np.linspace(0.0, 1.0, n + 1)
    for u0, u1 in zip(us[:-1], us[1:], strict=True):
        prims.append(
            Capsule(
                "trunk",
                0.05,
                tuple(arc.point(arc.phi(u0))),
                tuple(arc.point(arc.phi(u1))),
                _trunk_radius(stage, u0),
                _trunk_radius(stage, u1),
            )
        )
    # heart and liver prominence
    ph = arc.phi(0.36)
    rt = _trunk_radius(stage, 0.36)
    k = sched(stage, HEART)
    prims.append(
        Ellipsoid(
            "trunk",
            0.15,
            tuple(arc.point(ph) + arc.inward(ph) * (0.55 * rt)),
            (0.8 * rt, 0.75 * rt * k + 0.2 * rt, 0.65 * rt * k + 0.1 * rt),
            ((1.0, 0.0, 0.0), tuple(arc.tangent(ph)), tuple(arc.inward(ph))),
        )
    )
    # head, flexed ventrally over the heart
    neck = arc.point(arc.phi_a)
    t_n = -arc.tangent(arc.phi_a)
    n_in = arc.inward(arc.phi_a)
    beta = np.radians(sched(stage, HEAD_FLEXION))
    hdir = _unit(np.cos(beta) * t_n + np.sin(beta) * n_in)
    face = _unit(np.cross(np.array([1.0, 0.0, 0.0]), hdir))  # ventral side of the head
    if face @ n_in < 0:
        face = -face
    rh = sched(stage, HEAD_RADIUS)
    hc = neck + hdir * (0.8 * rh)
    prims.append(
        Ellipsoid(
            "head",
            0.12,
            tuple(hc),
            (0.88 * rh, rh, 0.9 * rh),
            ((1.0, 0.0, 0.0), tuple(hdir), tuple(face)),
        )
    )
    prims.append(
        Ellipsoid(
            "head",
            0.1,
            tuple(hc + face * (0.35 * rh) + hdir * (0.15 * rh)),
            (0.62 * rh, 0.6 * rh, 0.55 * rh),
            ((1.0, 0.0, 0.0), tuple(hdir), tuple(face)),
        )
    )
    re = sched(stage, EYE_RADIUS)
    for side in (1.0, -1.0):
        eye = hc + np.array([side, 0.0, 0.0]) * (0.78 * rh) + face * (0.3 * rh) + hdir * (0.1 * rh)
        prims.append(Ellipsoid("head", 0.04, tuple(eye), (re, re, re)))
    ra = sched(stage, ARCH_RADIUS)
    if ra > 0.012:  # pharyngeal arches: ridges across the ventral neck
        for i in range(3):
            centre = neck + t_n * (0.05 + 0.09 * i) + n_in * (0.8 * _trunk_radius(stage, 0.0))
            half = np.array([0.14 + 0.02 * i, 0.0, 0.0])
            prims.append(Capsule("head", 0.03, tuple(centre - half), tuple(centre + half), ra, ra))
    limbs: dict[str, LimbAxes] = {}
    trunk = [p for p in prims if p.label == "trunk"]
    for side, tag in ((1.0, "l"), (-1.0, "r")):
        p, axes = _limb(stage, arc, U_UPPER, side, f"upper_limb_{tag}", upper=True, trunk=trunk)
        prims += p
        limbs[f"upper_limb_{tag}"] = axes
        p, axes = _limb(stage, arc, U_LOWER, side, f"lower_limb_{tag}", upper=False, trunk=trunk)
        prims += p
        limbs[f"lower_limb_{tag}"] = axes
    tail_len = sched(stage, TAIL)
    tail_root = tail_tip = None
    rump = _trunk_radius(stage, 1.0)
    if tail_len > 0.02:
        # the tail continues the C with a tighter curl
        r_tail = 0.75 * arc.R
        start = arc.point(arc.phi_b)
        centre = start - arc.point(arc.phi_b) / arc.R * r_tail
        m = 6
        pts = [
            centre + arc.point(arc.phi_b + tail_len / r_tail * i / m, r_tail) for i in range(m + 1)
        ]
        radii = np.linspace(0.7 * rump, 0.03, m + 1)
        for i in range(m):
            prims.append(
                Capsule("tail", 0.03, tuple(pts[i]), tuple(pts[i + 1]), radii[i], radii[i + 1])
            )
        tail_root = pts[0] - arc.inward(arc.phi_b) * (0.7 * rump)
        tail_tip = pts[-1] + arc.tangent(arc.phi_b + tail_len / r_tail) * 0.03
        tail_base, tail_dir = pts[0], arc.tangent(arc.phi_b)
    else:
        tail_base = tail_dir = None
    return Skeleton(
        stage,
        prims,
        limbs,
        tail_root,
        tail_tip,
        np.zeros(3),
        arc.R,
        (arc.phi_a, arc.phi_b),
        tail_base,
        tail_dir,
        {"centre": hc, "dir": hdir, "face": face, "radius": np.array([rh])},
    )
