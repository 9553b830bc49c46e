"""The paper's basic deformations and their composition (METHOD.md §4).

Every deformation has ``apply(points, t) -> points``: ``points`` (n, 3)
float64 in model units, ``t`` in [0, 1] the time of the morph. ``apply(P, 0)``
returns an exact copy of ``P`` (W(0) is the identity exactly), ``apply(P, 1)``
is the fitted end deformation. All evaluation is vectorised over points.

- :class:`PolarAffine`: ``x -> p + t d + Q(t) S(t) (x - p)`` with ``Q(t)`` the
  rotation of ``Q`` with its angle scaled by ``t`` and ``S(t) = (1-t) I + t S``.
- :class:`Twist`: ``R^-1 ∘ A ∘ R``, ``A`` a twist about the local y axis by
  ``theta * t`` radians per unit of local y.
- :class:`Bend`: ``R^-1 ∘ B ∘ R``, ``B`` bends the local y axis onto a circle
  of curvature ``k * t`` in the local x-y plane (the stable curvature form).
- :class:`Composite`: several of them applied in order with the same ``t``.

The formulas live once, in :mod:`~embryo_viewer.core.warp.basic` (shared with the fit and
the fast evaluator). Every deformation also has ``invert(points, t)``, the closed-form
inverse of ``apply(., t)``, for the correction that moves with the body
(:mod:`~embryo_viewer.core.morph.trajectory`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Protocol

import numpy as np
from scipy.linalg import polar

from embryo_viewer.core.geometry.rotations import matrix_to_rotvec
from embryo_viewer.core.warp.basic import bend_xy, bend_xy_inverse, rodrigues, twist_xz
from embryo_viewer.errors import FitError

__all__ = [
    "Bend",
    "Composite",
    "Deformation",
    "Frame",
    "PolarAffine",
    "Twist",
    "deformation_from_dict",
]


def _vec3(value: Any) -> np.ndarray:
    arr = np.array(value, dtype=np.float64).reshape(3)
    arr.setflags(write=False)
    return arr


class Deformation(Protocol):
    """What every basic deformation provides."""

    @property
    def kind(self) -> str:
        """"affine", "twist" or "bend" (read only: the deformations are frozen)."""
        ...

    def apply(self, points: np.ndarray, t: float) -> np.ndarray:
        """Deform ``points`` (n, 3) float64 at time ``t``; returns a new (n, 3) array."""
        ...

    def invert(self, points: np.ndarray, t: float) -> np.ndarray:
        """The points (n, 3) that ``apply(., t)`` takes to ``points``."""
        ...

    def magnitude(self, scale: float) -> float:
        """Dimensionless size of the deformation for a model of size ``scale``."""
        ...

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable parameters."""
        ...


@dataclass(frozen=True, eq=False)
class Frame:
    """A rigid frame: ``local = M^T (x - origin)``, ``M = rot(rotvec)``.

    The columns of ``M`` are the local x, y, z axes in world coordinates.
    ``origin`` (3,) and ``rotvec`` (3,) float64, model units / radians.
    """

    origin: np.ndarray
    rotvec: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "origin", _vec3(self.origin))
        object.__setattr__(self, "rotvec", _vec3(self.rotvec))

    @cached_property
    def matrix(self) -> np.ndarray:
        """(3, 3) float64 rotation whose columns are the local axes."""
        return rodrigues(self.rotvec)

    def to_local(self, points: np.ndarray) -> np.ndarray:
        """World (n, 3) -> local (n, 3)."""
        return (points - self.origin) @ self.matrix

    def to_world(self, local: np.ndarray) -> np.ndarray:
        """Local (n, 3) -> world (n, 3)."""
        return local @ self.matrix.T + self.origin

    def to_dict(self) -> dict[str, Any]:
        return {"origin": self.origin.tolist(), "rotvec": self.rotvec.tolist()}


@dataclass(frozen=True, eq=False)
class PolarAffine:
    """Polar-decomposed affine map about a centre (METHOD.md §4.1).

    ``x -> centre + translation + Q S (x - centre)`` at ``t = 1``.

    Attributes:
        centre: (3,) the centroid of the landmarks as they enter this stage.
        translation: (3,) ``d = p' - p``; ``c(t) = t d``.
        rotvec: (3,) rotation vector of ``Q``; ``Q(t) = rot(t * rotvec)``.
        stretch: (3, 3) symmetric positive definite ``S``; ``S(t) = (1-t) I + t S``.
    """

    centre: np.ndarray
    translation: np.ndarray
    rotvec: np.ndarray
    stretch: np.ndarray
    kind: str = field(default="affine", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "centre", _vec3(self.centre))
        object.__setattr__(self, "translation", _vec3(self.translation))
        object.__setattr__(self, "rotvec", _vec3(self.rotvec))
        s = np.array(self.stretch, dtype=np.float64).reshape(3, 3)
        s = 0.5 * (s + s.T)
        s.setflags(write=False)
        object.__setattr__(self, "stretch", s)

    @classmethod
    def from_matrix(
        cls, centre: np.ndarray, translation: np.ndarray, linear: np.ndarray
    ) -> PolarAffine:
        """Polar-decompose ``linear`` (3, 3) = Q S.

        Raises:
            FitError: ``det(linear) <= 0`` (a reflection or a flat map).
        """
        lin = np.asarray(linear, dtype=np.float64).reshape(3, 3)
        det = float(np.linalg.det(lin))
        if not np.isfinite(det) or det <= 0.0:
            raise FitError(
                f"the fitted affine part has det = {det:.3g} <= 0 (a reflection or a flat "
                "map); check that the target landmarks are not mirrored or coplanar"
            )
        q, s = polar(lin, side="right")
        return cls(centre, translation, matrix_to_rotvec(q), s)

    @classmethod
    def identity(cls) -> PolarAffine:
        return cls(np.zeros(3), np.zeros(3), np.zeros(3), np.eye(3))

    def linear_at(self, t: float) -> np.ndarray:
        """(3, 3) float64 ``Q(t) S(t)``."""
        s_t = (1.0 - t) * np.eye(3) + t * self.stretch
        return rodrigues(t * self.rotvec) @ s_t

    @property
    def principal_stretches(self) -> np.ndarray:
        """(3,) float64 the eigenvalues of ``S``, ascending."""
        return np.linalg.eigvalsh(self.stretch)

    def apply(self, points: np.ndarray, t: float) -> np.ndarray:
        pts = np.asarray(points, dtype=np.float64)
        if t == 0.0:
            return pts.copy()
        lin = self.linear_at(t)
        offset = self.centre + t * self.translation - self.centre @ lin.T
        out = pts @ lin.T
        out += offset
        return out

    def invert(self, points: np.ndarray, t: float) -> np.ndarray:
        pts = np.asarray(points, dtype=np.float64)
        if t == 0.0:
            return pts.copy()
        lin = self.linear_at(t)
        return np.linalg.solve(lin, (pts - self.centre - t * self.translation).T).T + self.centre

    def magnitude(self, scale: float) -> float:
        """Rotation angle plus the norm of the log principal stretches (the translation
        moves the shape without deforming it: not counted)."""
        logs = np.log(np.maximum(self.principal_stretches, 1e-300))
        return float(np.linalg.norm(self.rotvec) + np.linalg.norm(logs))

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "centre": self.centre.tolist(),
            "translation": self.translation.tolist(),
            "rotvec": self.rotvec.tolist(),
            "stretch": self.stretch.tolist(),
        }


@dataclass(frozen=True, eq=False)
class Twist:
    """Twist about an arbitrary axis (METHOD.md §4.2): ``R^-1 ∘ A ∘ R``.

    In the local frame, ``A`` rotates about the y axis by ``y * theta * t``:
    ``x' = x cos(a) + z sin(a)``, ``y' = y``, ``z' = z cos(a) - x sin(a)``.

    Attributes:
        frame: the rigid frame ``R``; its local y axis is the twist axis.
        theta: twist rate in radians per model unit along the axis.
    """

    frame: Frame
    theta: float
    kind: str = field(default="twist", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "theta", float(self.theta))

    def apply(self, points: np.ndarray, t: float) -> np.ndarray:
        pts = np.asarray(points, dtype=np.float64)
        if t == 0.0 or self.theta == 0.0:
            return pts.copy()
        loc = self.frame.to_local(pts)
        loc[:, 0], loc[:, 2] = twist_xz(loc[:, 0], loc[:, 1], loc[:, 2], self.theta * t)
        return self.frame.to_world(loc)

    def invert(self, points: np.ndarray, t: float) -> np.ndarray:
        return self.apply(points, -t)

    def magnitude(self, scale: float) -> float:
        return abs(self.theta) * scale

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "frame": self.frame.to_dict(), "theta": self.theta}


@dataclass(frozen=True, eq=False)
class Bend:
    """Bend about an arbitrary axis (METHOD.md §4.3): ``R^-1 ∘ B ∘ R``.

    In the local frame, with ``k_t = curvature * t`` and ``phi = k_t y``::

        x' = x cos(phi) + (k_t y^2 / 2) sinc^2(phi / 2)
        y' = y sinc(phi) - x sin(phi)
        z' = z

    which is the paper's ``x' = r/t + (x - r/t) cos(y t / r)``,
    ``y' = -(x - r/t) sin(y t / r)`` with ``k = 1/r``, written so that it is
    exact and stable as ``k_t -> 0`` (``sinc(u) = sin(u) / u``).

    Attributes:
        frame: the rigid frame ``R``; local y is bent towards local +x about
            an axis parallel to local z.
        curvature: ``k = 1 / r`` in 1 / model units; 0 means no bend.
    """

    frame: Frame
    curvature: float
    kind: str = field(default="bend", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "curvature", float(self.curvature))

    def _in_frame(self, points: np.ndarray, t: float, kernel: Any) -> np.ndarray:
        pts = np.asarray(points, dtype=np.float64)
        kt = self.curvature * t
        if kt == 0.0:
            return pts.copy()
        loc = self.frame.to_local(pts)
        loc[:, 0], loc[:, 1] = kernel(loc[:, 0], loc[:, 1], kt)
        return self.frame.to_world(loc)

    def apply(self, points: np.ndarray, t: float) -> np.ndarray:
        return self._in_frame(points, t, bend_xy)

    def invert(self, points: np.ndarray, t: float) -> np.ndarray:
        return self._in_frame(points, t, bend_xy_inverse)

    def magnitude(self, scale: float) -> float:
        return abs(self.curvature) * scale

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "frame": self.frame.to_dict(), "curvature": self.curvature}


@dataclass(frozen=True, eq=False)
class Composite:
    """Basic deformations applied one after the other with the same ``t``."""

    steps: tuple[Deformation, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "steps", tuple(self.steps))

    @property
    def order(self) -> tuple[str, ...]:
        return tuple(step.kind for step in self.steps)

    def apply(self, points: np.ndarray, t: float) -> np.ndarray:
        out = np.array(points, dtype=np.float64, copy=True)
        if t == 0.0:
            return out
        for step in self.steps:
            out = step.apply(out, t)
        return out

    def invert(self, points: np.ndarray, t: float) -> np.ndarray:
        """The points (n, 3) that ``apply(., t)`` takes to ``points`` (steps undone in
        reverse order)."""
        out = np.array(points, dtype=np.float64, copy=True)
        if t == 0.0:
            return out
        for step in reversed(self.steps):
            out = step.invert(out, t)
        return out

    def magnitude(self, scale: float) -> float:
        return float(sum(step.magnitude(scale) for step in self.steps))

    def to_dict(self) -> dict[str, Any]:
        return {"kind": "composite", "steps": [step.to_dict() for step in self.steps]}


def deformation_from_dict(data: dict[str, Any]) -> Deformation | Composite:
    """Inverse of ``to_dict`` for every deformation kind."""
    kind = data.get("kind")
    if kind == "affine":
        return PolarAffine(data["centre"], data["translation"], data["rotvec"], data["stretch"])
    if kind == "twist":
        return Twist(Frame(**data["frame"]), data["theta"])
    if kind == "bend":
        return Bend(Frame(**data["frame"]), data["curvature"])
    if kind == "composite":
        return Composite(tuple(deformation_from_dict(s) for s in data["steps"]))  # type: ignore[misc]
    raise ValueError(f"unknown deformation kind {kind!r}")
