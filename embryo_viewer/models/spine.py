"""The body axis of the synthetic embryo: one curve in the median plane from the
forebrain's rostral end over the crown, down the back and into the tail.

The curve is made of arcs of constant curvature, one per region (forebrain, midbrain,
hindbrain, neck, thorax, abdomen, sacrum, tail), each with its length and the angle it
turns through; it always turns towards the ventral side, so that the head's flexures,
the C of the back and the tail's curl are one curve, as the neural tube is. Raw units:
x lateral (left +x), y cranial, z ventral.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["Region", "Spine"]

#: samples of the curve per raw unit of its length
SAMPLES_PER_UNIT = 400


@dataclass(frozen=True)
class Region:
    """One arc of the curve: its ``name``, ``length`` (raw units), the angle it turns
    through (degrees, towards ventral) and the body's radius at its start and end."""

    name: str
    length: float
    turn: float
    r0: float
    r1: float


class Spine:
    """The curve through ``regions`` (in order, rostral to caudal), starting at the
    origin heading ``start`` degrees from +y towards +z; ``mirror`` negates z (the
    curve then turns the other way).

    Attributes:
        s: (k,) arc length of the samples from the rostral end.
        points: (k, 3) the samples; tangents (k, 3) unit, caudal-ward; ventral (k, 3)
            the unit normal in the median plane on the ventral (inner) side.
        radius: (k,) the body's radius about the curve.
        bounds: {region: (s0, s1)} where each region starts and ends.
    """

    def __init__(self, regions: Sequence[Region], start: float, mirror: bool = False) -> None:
        self.regions = [r for r in regions if r.length > 0.0]
        total = sum(r.length for r in self.regions)
        k = max(int(total * SAMPLES_PER_UNIT), 8)
        s = np.linspace(0.0, total, k + 1)
        curvature = np.zeros(k + 1)
        radius = np.zeros(k + 1)
        self.bounds: dict[str, tuple[float, float]] = {}
        at = 0.0
        for i, r in enumerate(self.regions):
            end = at + r.length
            inside = (s >= at) & ((s < end) if i < len(self.regions) - 1 else (s <= end))
            curvature[inside] = np.radians(r.turn) / r.length
            w = (s[inside] - at) / r.length
            radius[inside] = r.r0 + (r.r1 - r.r0) * w
            self.bounds[r.name] = (at, end)
            at = end
        # the heading alpha from cranial (+y) towards ventral (+z); turning ventrally
        # along the curve raises it
        ds = np.diff(s)
        alpha = np.radians(start) + np.concatenate([[0.0], np.cumsum(curvature[:-1] * ds)])
        tangent = np.column_stack([np.zeros_like(alpha), np.cos(alpha), np.sin(alpha)])
        steps = 0.5 * (tangent[1:] + tangent[:-1]) * ds[:, None]
        points = np.vstack([np.zeros(3), np.cumsum(steps, axis=0)])
        self.s = s
        self.points = points
        # the body is traversed rostral to caudal: "tangents" point caudal-ward along it
        self.tangents = tangent
        self.ventral = np.column_stack([np.zeros_like(alpha), -np.sin(alpha), np.cos(alpha)])
        self.radius = radius
        if mirror:  # the same curve seen from the other side of the median plane
            for a in (self.points, self.tangents, self.ventral):
                a[:, 2] *= -1.0

    @property
    def length(self) -> float:
        return float(self.s[-1])

    def where(self, name: str, frac: float) -> float:
        """The arc length ``frac`` (0-1) of the way through region ``name``."""
        a, b = self.bounds[name]
        return a + frac * (b - a)

    def at(self, s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """Point (3,), tangent (3,), ventral normal (3,) and radius at arc length ``s``."""
        s = float(np.clip(s, 0.0, self.length))
        i = int(np.clip(np.searchsorted(self.s, s) - 1, 0, len(self.s) - 2))
        w = (s - self.s[i]) / (self.s[i + 1] - self.s[i])
        p = (1 - w) * self.points[i] + w * self.points[i + 1]
        t = (1 - w) * self.tangents[i] + w * self.tangents[i + 1]
        n = (1 - w) * self.ventral[i] + w * self.ventral[i + 1]
        r = (1 - w) * self.radius[i] + w * self.radius[i + 1]
        return p, t / np.linalg.norm(t), n / np.linalg.norm(n), float(r)

    def locate(
        self, points: np.ndarray, within: tuple[float, float] | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """For each of ``points`` (m, 3): the arc length (m,) of the nearest sample of the
        curve (only samples with s in ``within``, if given) and the signed offset (m,)
        along its ventral normal (> 0: ventral of the curve)."""
        from scipy.spatial import cKDTree

        keep = np.ones(len(self.s), dtype=bool)
        if within is not None:
            keep = (self.s >= within[0]) & (self.s <= within[1])
        idx = np.flatnonzero(keep)
        _, j = cKDTree(self.points[idx]).query(np.asarray(points, dtype=np.float64))
        j = idx[j]
        off = np.einsum("ij,ij->i", np.asarray(points) - self.points[j], self.ventral[j])
        return self.s[j], off
