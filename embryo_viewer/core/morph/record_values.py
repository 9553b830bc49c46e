"""The checked readers of a morph record's values: each raises :class:`RecordError`,
naming the value, for one that is not what a record of this version holds (so that a
record is never half used)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from embryo_viewer.core.correspond.correspondence import Correspondence
from embryo_viewer.core.morph.candidates import Choice, Scored
from embryo_viewer.core.morph.trajectory import FORMS, Trajectory
from embryo_viewer.core.warp.deform import Composite, deformation_from_dict
from embryo_viewer.core.warp.fit import FitResult, OrderFit

__all__ = [
    "RecordError",
    "array_of",
    "choice_of",
    "correspondence_of",
    "count_of",
    "fit_of",
    "number_of",
    "order_fit_of",
    "text_of",
    "trajectory_of",
    "warp_of",
]


class RecordError(ValueError):
    """A record that cannot be a morph of the given meshes (the message says why)."""


def number_of(value: Any, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise RecordError(f"{what} is not a number")
    return float(value)


def count_of(value: Any, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise RecordError(f"{what} is not a count")
    return value


def text_of(value: Any, what: str) -> str:
    if not isinstance(value, str):
        raise RecordError(f"{what} is not text")
    return value


def warp_of(value: Any, what: str) -> Composite | None:
    if value is None:
        return None
    try:
        warp = deformation_from_dict(value)
    except (KeyError, TypeError, ValueError) as exc:
        raise RecordError(f"{what}: not a deformation ({exc})") from None
    if not isinstance(warp, Composite):
        raise RecordError(f"{what}: not a sequence of deformations")
    for step in warp.steps:
        if not all(math.isfinite(x) for x in _floats(step.to_dict())):
            raise RecordError(f"{what}: a parameter is not finite")
    return warp


def _floats(value: Any) -> list[float]:
    """Every number in a deformation's dict."""
    if isinstance(value, dict):
        return [x for v in value.values() for x in _floats(v)]
    if isinstance(value, list):
        return [x for v in value for x in _floats(v)]
    return [float(value)] if isinstance(value, (int, float)) else []


def order_fit_of(d: Any, what: str) -> OrderFit:
    if not isinstance(d, dict):
        raise RecordError(f"{what} is not a fit")
    try:
        return OrderFit(
            tuple(text_of(k, what) for k in d["order"]),
            warp_of(d["deformation"], what),
            number_of(d["rms"], what),
            number_of(d["magnitude"], what),
            bool(d["valid"]),
            text_of(d["message"], what),
            tuple(text_of(k, what) for k in d["active"]),
        )
    except (KeyError, TypeError) as exc:
        raise RecordError(f"{what}: {exc}") from None


def fit_of(d: Any, what: str) -> FitResult:
    if not isinstance(d, dict):
        raise RecordError(f"{what} is not a fit")
    try:
        best = order_fit_of(d["best"], what)
        if best.deformation is None:
            raise RecordError(f"{what}: the chosen order has no deformation")
        return FitResult(
            best,
            tuple(order_fit_of(f, what) for f in d["fits"]),
            number_of(d["scale"], what),
            np.array([number_of(x, what) for x in d["landmark_residuals"]], dtype=np.float64),
            tuple(order_fit_of(f, what) for f in d["models"]),
        )
    except (KeyError, TypeError) as exc:
        raise RecordError(f"{what}: {exc}") from None


def trajectory_of(d: Any, what: str) -> Trajectory:
    if not isinstance(d, dict) or d.get("form") not in FORMS:
        raise RecordError(f"{what} is not a trajectory")
    return Trajectory(warp_of(d.get("warp"), what), d["form"], text_of(d.get("label"), what))


def choice_of(d: Any, what: str) -> Choice:
    if not isinstance(d, dict) or not isinstance(d.get("candidates"), list):
        raise RecordError(f"{what} is not a choice")
    try:
        candidates = tuple(
            Scored(
                trajectory_of(c["trajectory"], what),
                number_of(c["rms"], what),
                number_of(c["magnitude"], what),
                count_of(c["count"], what),
                count_of(c["judged"], what),
                text_of(c["refused"], what),
                count_of(c["paper"], what),
            )
            for c in d["candidates"]
        )
        return Choice(trajectory_of(d["chosen"], what), candidates, text_of(d["reason"], what))
    except (KeyError, TypeError) as exc:
        raise RecordError(f"{what}: {exc}") from None


def correspondence_of(d: Any, H: np.ndarray, what: str) -> Correspondence:
    if not isinstance(d, dict):
        raise RecordError(f"{what} is not a correspondence")
    try:
        rounds = tuple(count_of(x, what) for x in d["spread_rounds"])
        if len(rounds) != 2:
            raise RecordError(f"{what}: two spread rounds expected")
        empty = np.zeros((0, 2))
        return Correspondence(
            H,
            empty,
            empty,
            number_of(d["smoothing"], what),
            number_of(d["landmark_error_uv"], what),
            count_of(d["folds"], what),
            count_of(d["turned"], what),
            rounds,
        )
    except (KeyError, TypeError) as exc:
        raise RecordError(f"{what}: {exc}") from None


def array_of(
    arrays: dict[str, np.ndarray], name: str, dtype: Any, shape: tuple[int, ...]
) -> np.ndarray:
    a = arrays.get(name)
    if a is None:
        raise RecordError(f"array {name!r} is missing")
    if a.dtype != dtype or a.shape != shape:
        raise RecordError(f"array {name!r} is {a.dtype} {a.shape}, not {np.dtype(dtype)} {shape}")
    if a.dtype.kind == "f" and not np.isfinite(a).all():
        raise RecordError(f"array {name!r} has a non-finite value")
    return a
