"""Signed distance primitives and their smooth union on a voxel grid.

Distances are in model units, negative inside. :class:`Primitive` objects
know their bounding box, so :func:`evaluate_field` evaluates each one only on
the voxels it can influence (its box grown by the blend radius).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "Capsule",
    "Ellipsoid",
    "Pit",
    "Primitive",
    "Squashed",
    "Torus",
    "evaluate_field",
    "field_at",
    "label_points",
    "smooth_min",
]


def smooth_min(a: np.ndarray, b: np.ndarray, k: float) -> np.ndarray:
    """Polynomial smooth minimum (blend radius ``k`` >= 0; ``k = 0`` is the plain min)."""
    if k <= 0.0:
        return np.minimum(a, b)
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0.0, 1.0)
    return b + (a - b) * h - k * h * (1.0 - h)


@dataclass(frozen=True)
class Primitive:
    """Base: a labelled shape with a blend radius.

    Attributes:
        label: the part it belongs to (head, trunk, upper_limb_l, ...).
        blend: smooth-union radius with what is already there.
    """

    label: str
    blend: float

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        raise NotImplementedError

    def distance(self, p: np.ndarray) -> np.ndarray:
        """(..., 3) points -> (...) signed distances."""
        raise NotImplementedError


@dataclass(frozen=True)
class Capsule(Primitive):
    """A segment a-b swept by a radius that varies linearly from ``ra`` to ``rb``."""

    a: tuple[float, float, float] = (0.0, 0.0, 0.0)
    b: tuple[float, float, float] = (0.0, 0.0, 0.0)
    ra: float = 0.1
    rb: float = 0.1

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        a, b = np.array(self.a), np.array(self.b)
        r = max(self.ra, self.rb)
        return np.minimum(a, b) - r, np.maximum(a, b) + r

    def distance(self, p: np.ndarray) -> np.ndarray:
        a, b = np.array(self.a), np.array(self.b)
        ab = b - a
        denom = float(ab @ ab)
        pa = p - a
        h = np.clip((pa @ ab) / denom, 0.0, 1.0) if denom > 0 else np.zeros(p.shape[:-1])
        d = np.linalg.norm(pa - h[..., None] * ab, axis=-1)
        return d - (self.ra + (self.rb - self.ra) * h)


@dataclass(frozen=True)
class Ellipsoid(Primitive):
    """An ellipsoid with semi-axes ``radii`` along the columns of ``axes`` (approximate SDF)."""

    centre: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radii: tuple[float, float, float] = (0.1, 0.1, 0.1)
    axes: tuple[tuple[float, float, float], ...] = (
        (1.0, 0.0, 0.0),
        (0.0, 1.0, 0.0),
        (0.0, 0.0, 1.0),
    )

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        c = np.array(self.centre)
        r = max(self.radii)
        return c - r, c + r

    def distance(self, p: np.ndarray) -> np.ndarray:
        m = np.array(self.axes, dtype=np.float64)  # rows: axis directions
        r = np.array(self.radii)
        q = (p - np.array(self.centre)) @ m.T
        k0 = np.linalg.norm(q / r, axis=-1)
        k1 = np.linalg.norm(q / (r * r), axis=-1)
        with np.errstate(invalid="ignore", divide="ignore"):
            d = np.where(k1 > 0, k0 * (k0 - 1.0) / k1, -min(self.radii))
        return d


@dataclass(frozen=True)
class Torus(Primitive):
    """A ring: the circle of radius ``ring`` about ``centre`` in the plane normal to
    ``axis`` (a unit vector), swept by a tube of radius ``tube`` (exact SDF)."""

    centre: tuple[float, float, float] = (0.0, 0.0, 0.0)
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0)
    ring: float = 0.1
    tube: float = 0.02

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        c = np.array(self.centre)
        r = self.ring + self.tube
        return c - r, c + r

    def distance(self, p: np.ndarray) -> np.ndarray:
        q = p - np.array(self.centre)
        a = np.array(self.axis)
        h = q @ a
        rho = np.linalg.norm(q - h[..., None] * a, axis=-1)
        return np.sqrt((rho - self.ring) ** 2 + h**2) - self.tube


def evaluate_field(
    primitives: list[Primitive], origin: np.ndarray, spacing: float, shape: tuple[int, int, int]
) -> np.ndarray:
    """Smooth union of ``primitives`` on a grid -> (nx, ny, nz) float64 field.

    Voxel (i, j, k) is at ``origin + spacing * (i, j, k)``. Far from every
    primitive the field holds a positive placeholder; only its sign and its
    values near the surface matter for contouring.
    """
    field = np.full(shape, 1.0e3)
    axes = [origin[d] + spacing * np.arange(shape[d]) for d in range(3)]
    for prim in _union_then_pits(primitives):
        lo, hi = prim.bounds()
        lo = lo - prim.blend - 2 * spacing
        hi = hi + prim.blend + 2 * spacing
        idx = []
        for d in range(3):
            i0 = max(int(np.floor((lo[d] - origin[d]) / spacing)), 0)
            i1 = min(int(np.ceil((hi[d] - origin[d]) / spacing)) + 1, shape[d])
            idx.append(slice(i0, i1))
        if any(s.start >= s.stop for s in idx):
            continue
        gx, gy, gz = np.meshgrid(axes[0][idx[0]], axes[1][idx[1]], axes[2][idx[2]], indexing="ij")
        p = np.stack([gx, gy, gz], axis=-1)
        block = field[idx[0], idx[1], idx[2]]
        field[idx[0], idx[1], idx[2]] = _combine(block, prim, p)
    return field


def field_at(primitives: list[Primitive], points: np.ndarray) -> np.ndarray:
    """The field of :func:`evaluate_field` at ``points`` (m, 3) -> (m,) (the same smooth
    union, then the pits carved)."""
    field = np.full(len(points), 1.0e3)
    for prim in _union_then_pits(primitives):
        field = _combine(field, prim, points)
    return field


def _union_then_pits(primitives: list[Primitive]) -> list[Primitive]:
    """The primitives of the union first, then the pits carved out of it."""
    return [p for p in primitives if not isinstance(p, Pit)] + [
        p for p in primitives if isinstance(p, Pit)
    ]


def _combine(field: np.ndarray, prim: Primitive, points: np.ndarray) -> np.ndarray:
    """``field`` with ``prim`` at ``points`` joined (smooth union) or, a pit, carved
    out (smooth subtraction: max(field, -d))."""
    if isinstance(prim, Pit):
        return -smooth_min(-field, prim.distance(points), prim.blend)
    return smooth_min(field, prim.distance(points), prim.blend)


def label_points(
    primitives: list[Primitive], points: np.ndarray, reach: dict[str, float] | None = None
) -> np.ndarray:
    """For each point (m, 3), the label of the nearest primitive (smallest distance);
    a label's primitives count ``reach[label]`` nearer than they are."""
    primitives = [p for p in primitives if not isinstance(p, Pit)]  # they add no surface
    labels = sorted({p.label for p in primitives})
    best = np.full((len(labels), len(points)), np.inf)
    for prim in primitives:
        j = labels.index(prim.label)
        best[j] = np.minimum(best[j], prim.distance(points))
    for label, extra in (reach or {}).items():
        if label in labels:
            best[labels.index(label)] -= extra
    return np.array(labels)[np.argmin(best, axis=0)]


@dataclass(frozen=True)
class Squashed(Primitive):
    """``inner`` narrowed across the median plane: x scaled by ``width`` (< 1) about
    x = 0 (approximate SDF: distances are at most ``width`` times too short, which
    only thickens the blends a little)."""

    inner: Primitive | None = None
    width: float = 1.0

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        assert self.inner is not None
        lo, hi = self.inner.bounds()
        scale = np.array([self.width, 1.0, 1.0])
        return lo * scale, hi * scale

    def distance(self, p: np.ndarray) -> np.ndarray:
        assert self.inner is not None
        q = np.array(p, dtype=np.float64, copy=True)
        q[..., 0] /= self.width
        return self.inner.distance(q) * self.width


@dataclass(frozen=True)
class Pit(Primitive):
    """``inner`` carved out of the smooth union of the other primitives (a smooth
    subtraction with blend radius ``blend``): a dent in the surface where ``inner``
    crosses it. :func:`evaluate_field` carves the pits after the union;
    :func:`label_points` does not count them."""

    inner: Primitive | None = None

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        assert self.inner is not None
        return self.inner.bounds()

    def distance(self, p: np.ndarray) -> np.ndarray:
        assert self.inner is not None
        return self.inner.distance(p)
