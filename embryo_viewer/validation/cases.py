"""A validation case and its result."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.warp.deform import Composite

__all__ = ["Case", "CaseResult"]


@dataclass
class Case:
    """One validation case: source and target meshes, landmark pairs (k, 3) each, and
    what the middle is judged against: ``middle`` (a mesh), or ``truth`` (a known
    trajectory of the source's vertices)."""

    name: str
    kind: str  # "real" or "known"
    source: Mesh
    target: Mesh
    landmarks_source: np.ndarray
    landmarks_target: np.ndarray
    middle: Mesh | None = None
    truth: Composite | None = None
    partitions: PartitionSpec | None = None
    mend_folds: bool = False


@dataclass
class CaseResult:
    """Metrics by method (and "truth" for a known trajectory)."""

    case: str
    kind: str
    metrics: dict[str, dict[str, float | None]] = field(default_factory=dict)
    chosen: dict[str, str] = field(default_factory=dict)
