"""The trajectory of a morph, W(t), and its choice by the paper's own criterion.

A piece of the morph takes its source vertices ``V`` (n, 3) to their targets ``H``
(n, 3) along W'(t), the fitted basic deformations, with a correction that makes
W(1) = H exactly. Two forms of the correction (METHOD.md §3 step 3):

- ``additive`` (the paper's): ``W(t) v = W'(t) v + t (H(v) - W'(1) v)``, the
  correction added in world coordinates;
- ``body``: ``W(t) v = W'(t)(v + t d(v))``, ``d(v) = W'(1)^-1(H(v)) - v``, the
  correction made before W' and carried by it, so that it turns with a rotating or
  bending body (closed-form inverses of :mod:`~embryo_viewer.core.warp.basic`);
- ``arap``: ``W(t) = W'(t) ∘ A(t)``, ``A(t)`` the as-rigid-as-possible interpolation
  (:mod:`~embryo_viewer.core.morph.arap`) of V to ``W'(1)^-1 H`` in the body's frame: a
  correction that slides vertices along the surface (a remeshed target) keeps each
  triangle's edges growing or shrinking instead of taking them on straight lines.

With W' the identity the first two are the linear morph ``(1 - t) v + t H(v)`` and the
third is the ARAP morph.

The choice among the candidates is :mod:`~embryo_viewer.core.morph.choice`'s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from embryo_viewer.core.morph.arap import ArapInterpolator
from embryo_viewer.core.warp.deform import Composite
from embryo_viewer.core.warp.warp_eval import WarpEvaluator

__all__ = [
    "ARAP",
    "CORRECTIONS",
    "FORMS",
    "INVERSE_TOL",
    "LINEAR",
    "Trajectory",
    "TrajectoryEvaluator",
]

FORMS = ("additive", "body", "arap")
#: the project setting: which forms of the correction the choice may take ("auto", the
#: default, and "all": every form, the ARAP morph and ARAP composed with the fitted W'
#: among them; "fitted": the fitted W' with the additive or the body correction only)
CORRECTIONS = {
    "auto": FORMS,
    "all": FORMS,
    "fitted": ("additive", "body"),
    "additive": ("additive",),
    "body": ("body",),
    "arap": ("arap",),
}
#: the body form is refused where W'(1)^-1 does not bring H back (relative to the
#: piece's size): outside the inverse's domain
INVERSE_TOL = 1e-7


@dataclass(frozen=True, eq=False)
class Trajectory:
    """How W(t) moves a piece: ``warp`` (None: the identity, the linear morph) and
    the ``form`` of the correction; ``label`` names it ("linear", "affine-bend body")."""

    warp: Composite | None
    form: str = "additive"
    label: str = "linear"

    @property
    def is_linear(self) -> bool:
        """W(t) is the linear morph (the identity W', not the ARAP form)."""
        return self.warp is None and self.form != "arap"

    @property
    def is_arap(self) -> bool:
        """W(t) is the ARAP morph itself (the identity W' with the ARAP correction),
        wherever the trajectory was made (a copy from a worker process too)."""
        return self.warp is None and self.form == "arap"


LINEAR = Trajectory(None, "additive", "linear")
#: the identity W' with the ARAP correction: the ARAP morph itself
ARAP = Trajectory(None, "arap", "arap")


class TrajectoryEvaluator:
    """W(t) of fixed vertices ``V`` (n, 3) to their targets ``H`` (n, 3) along a
    :class:`Trajectory`; ``self(t)`` is (n, 3) float64, exactly V at 0 and H at 1."""

    def __init__(
        self,
        trajectory: Trajectory,
        V: np.ndarray,
        H: np.ndarray,
        faces: np.ndarray | None = None,
    ) -> None:
        self.trajectory = trajectory
        self.V = np.asarray(V, dtype=np.float64)
        self.H = np.asarray(H, dtype=np.float64)
        warp = trajectory.warp
        self._ev = WarpEvaluator(warp, self.V) if warp is not None else None
        self._arap: ArapInterpolator | None = None
        if trajectory.form in ("body", "arap") and warp is not None:
            self.correction = warp.invert(self.H, 1.0) - self.V
        elif warp is None:
            self.correction = self.H - self.V
        else:
            self.correction = self.H - warp.apply(self.V, 1.0)
        if trajectory.form == "arap":
            if faces is None:
                raise ValueError("the arap form needs the triangles")
            if np.isfinite(self.correction).all():
                self._arap = ArapInterpolator(self.V, self.V + self.correction, faces)

    def inverse_error(self) -> float:
        """max |W'(1)(V + d) - H| of the body form (0 for the other forms)."""
        warp = self.trajectory.warp
        if warp is None or self.trajectory.form == "additive":
            return 0.0
        back = warp.apply(self.V + self.correction, 1.0) - self.H
        err = np.sqrt(np.einsum("ij,ij->i", back, back))
        return float(err.max()) if err.size else 0.0

    def frames(self, ts: np.ndarray) -> np.ndarray:
        """(s, n, 3) float64 W(t) at each of ``ts`` (s,): the values of ``self(t)``
        (to rounding), each stage of W' evaluated for all t at once."""
        ts = np.asarray(ts, dtype=np.float64).reshape(-1)
        if self._arap is not None:
            return np.stack([self(t) for t in ts])
        step = ts[:, None, None] * self.correction
        if self._ev is None:
            out = step + self.V
        elif self.trajectory.form == "body":
            out = self._ev.frames(ts, self.V + step)
        else:
            out = self._ev.frames(ts) + step
        out[ts == 0.0] = self.V  # exact ends, as self(t) gives them
        out[ts == 1.0] = self.H
        return out

    def __call__(self, t: float) -> np.ndarray:
        t = float(t)
        if t == 0.0:
            return np.array(self.V)
        if t == 1.0:
            return np.array(self.H)
        if self._arap is not None:
            inner = self._arap(t)
            return inner if self._ev is None else self._ev(t, inner)
        if self._ev is None:
            out = self.correction * t
            out += self.V
            return out
        if self.trajectory.form == "body":
            return self._ev(t, self.V + t * self.correction)
        out = self._ev(t)
        out += t * self.correction
        return out
