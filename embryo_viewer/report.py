"""The numbers of ``embryo-viewer evaluate``: the criterion, where W(1) lands, the
triangles on the way, the fit and the trajectory chosen, per method.

Kept apart from the command line (which adds progress bars and prints) so that a
script, the tests or the app can ask for the same report.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict
from typing import Any

import numpy as np

from embryo_viewer.core.evaluate.quality import morph_quality
from embryo_viewer.core.geometry.closest import barycentric, closest_points
from embryo_viewer.core.morph.morph import Morph

__all__ = ["evaluate_report", "finite", "landmark_residual_rms", "quality_report"]


def landmark_residual_rms(project: Any, morph: Any) -> float:
    """RMS distance between the source landmarks carried by W(1) and the target
    landmarks, model units (nan without landmarks)."""
    src, dst = project.landmark_arrays()
    if len(src) == 0:
        return float("nan")
    V, F = project.source.V, project.source.F
    pts, face, _ = closest_points(V, F, src)
    a, b, c = (V[F[face, i]] for i in range(3))
    bary = barycentric(pts, a, b, c)
    end = morph.evaluate(1.0)
    carried = sum(bary[:, i : i + 1] * end[F[face, i]] for i in range(3))
    return float(np.sqrt(np.mean(np.sum((carried - dst) ** 2, axis=1))))


def quality_report(source: Any, target: Any, morph: Any, steps: int) -> dict[str, Any]:
    """Where W(1) lies, how it covers the target, and the triangles on the way
    (:func:`embryo_viewer.core.evaluate.quality.morph_quality`)."""
    return asdict(morph_quality(source, target, morph.evaluate, steps))


def evaluate_report(
    project: Any,
    morphs: dict[str, Morph],
    steps: int,
    eps: float,
    progress: Callable[[int, int], None] | None = None,
) -> dict[str, dict[str, Any]]:
    """The report of every morph of ``project`` by method; ``progress(k, n)`` after
    each step of each criterion."""
    result: dict[str, dict[str, Any]] = {}
    for method, morph in morphs.items():
        crit = morph.evaluate_criterion(project.source.edges, steps, eps, progress=progress)
        row: dict[str, Any] = dict(crit.summary())
        row["landmark_residual_rms"] = landmark_residual_rms(project, morph)
        row.update(quality_report(project.source, project.target, morph, steps))
        if morph.spec is not None:
            row["partitions"] = {
                morph.name(p): {
                    "vertices": len(p.verts),
                    "fit": p.fit_scope,
                    "order": "-".join(p.fit.order) if p.fit is not None else None,
                    "fit_residual_rms": p.fit.residual_rms if p.fit is not None else None,
                    "folded_in_disk": p.correspondence.folds if p.correspondence else 0,
                    "landing_turned_over": p.correspondence.turned if p.correspondence else 0,
                }
                for p in morph.pieces
            }
            row["junction_ears_moved"] = morph.spec.ears_moved
        if morph.fit is not None:
            if morph.spec is not None:
                row["fit_of"] = morph.name(morph.largest)  # whose the order below is
            row["order"] = "-".join(morph.fit.order)
            row["fit_residual_rms"] = morph.fit.residual_rms
            row["residuals"] = morph.fit.residuals
        if method == "proposed":
            p = morph.projection
            row["projection"] = None if p is None else {
                "vertices": len(p.verts),
                "keyframes": p.keyframes,
                "robust_monotone_before": p.before,
                "robust_monotone_after": p.after,
                "largest_move_over_diagonal": p.largest,
                "text": p.describe(),
            }
            row["trajectory"] = {
                name: c.to_dict() for name, c in morph.choices.items() if c is not None
            }
        result[method] = row
    return result


def finite(value: Any) -> Any:
    """``value`` with every non-finite float as None (JSON has no NaN)."""
    if isinstance(value, float):
        return value if np.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite(v) for v in value]
    return value
