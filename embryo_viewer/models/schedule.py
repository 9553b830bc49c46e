"""Schedules by Carnegie stage: a value given at a few stages, piecewise linear between
them and held beyond the first and the last."""

from __future__ import annotations

import numpy as np

__all__ = ["sched"]


def sched(stage: float, anchors: dict[float, float]) -> float:
    """Piecewise-linear schedule through ``anchors`` {stage: value}."""
    keys = sorted(anchors)
    return float(np.interp(stage, keys, [anchors[k] for k in keys]))
