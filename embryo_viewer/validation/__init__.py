"""The validation suite: every method on real growth and on known trajectories.

Three kinds of case, each a source and a target mesh with landmark pairs:

- **Real growth**: surfaces of one mouse limb bud at five stages (limblab, MIT;
  ``resources/validation/limb-bud``), each with its own connectivity. The pairs
  252 -> 264 and 264 -> 288 have a real middle stage (258, 276); 252 -> 288 is the
  longest span. Landmarks come from one rule applied to every stage
  (:func:`limb_bud_landmarks`).
- **Bundled projects**: the synthetic stage pairs and the limb, judged by the
  criterion and the flips only (nothing to compare their middle with).
- **Known trajectories**: a limb-like body moved by a known composition of the basic
  deformations, ``T(t)``; the target is ``T(1)`` of the body, with the source's
  connectivity or remeshed (another mesh of the same surface). The truth at every t
  is known, so the middle of a morph can be judged against ``T(0.5)``.

Metrics, per method (:func:`run_case`):

- ``monotone``: the monotone edge ratio over the source's edges (100 steps);
- ``robust``: the same with give-backs up to a thousandth of an edge's length ignored
  (:data:`~embryo_viewer.core.evaluate.criterion.GIVE_BACK`);
- ``mid_error``: the symmetric mean surface distance between W(0.5) and the real
  middle stage or the truth ``T(0.5)``, over the latter's bounding-box diagonal;
- ``overshoot``: how far the size (RMS radius about the centroid) leaves the range
  of its two ends on the way, over the larger end;
- ``flips``: the most triangles turned over at any step;
- ``end_error``: the largest distance of W(1) from the target surface, over its
  diagonal;
- ``seconds``: the time to build all the methods' morphs.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from embryo_viewer.core.evaluate.quality import path_triangles
from embryo_viewer.core.geometry.locate import closest_points_fast
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.build import build_morphs
from embryo_viewer.core.morph.morph import METHODS
from embryo_viewer.errors import InputError
from embryo_viewer.validation.cases import Case, CaseResult
from embryo_viewer.validation.known import known_cases
from embryo_viewer.validation.real import DATA, limb_bud_cases, limb_bud_landmarks

__all__ = [
    "CASES",
    "DATA",
    "Case",
    "CaseResult",
    "bundled_cases",
    "known_cases",
    "limb_bud_cases",
    "limb_bud_landmarks",
    "run_case",
    "select_cases",
    "table_markdown",
    "table_rows",
    "write_results",
]

STEPS = 100


def bundled_cases() -> list[Case]:
    """The bundled projects (synthetic stage pairs and the limb): no truth to judge the
    middle against, the criterion and the flips only."""
    from embryo_viewer.io.project import load_project

    series = Path(__file__).resolve().parents[2] / "resources" / "embryo"
    out = []
    for path in sorted(series.glob("*.evp.json")):
        p = load_project(path)
        src, dst = p.landmark_arrays()
        out.append(
            Case(
                path.name.removesuffix(".evp.json"),
                "bundled",
                p.source,
                p.target,
                src,
                dst,
                partitions=p.partitions,
                mend_folds=p.mend_folds,
            )
        )
    return out


CASES: dict[str, Callable[[], list[Case]]] = {
    "real": limb_bud_cases,
    "known": known_cases,
    "bundled": bundled_cases,
}


# --------------------------------------------------------------------------- metrics


def _surface_distance(a: Mesh, b: Mesh) -> float:
    """Symmetric mean surface distance of two meshes (vertices to the other surface)."""
    _, d_ab = closest_points_fast(b.V, b.F, a.V)
    _, d_ba = closest_points_fast(a.V, a.F, b.V)
    return 0.5 * (float(d_ab.mean()) + float(d_ba.mean()))


def _size(P: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.sum((P - P.mean(axis=0)) ** 2, axis=1))))


def path_metrics(
    evaluate: Callable[[float], np.ndarray],
    case: Case,
) -> dict[str, float | None]:
    """The metrics of one path ``evaluate(t)`` (n, 3) of the case's source vertices."""
    from embryo_viewer.core.evaluate.criterion import evaluate_trajectory

    src = case.source
    crit = evaluate_trajectory(evaluate, src.edges, STEPS)
    sizes = np.array([_size(evaluate(k / 20)) for k in range(21)])
    lo, hi = min(sizes[0], sizes[-1]), max(sizes[0], sizes[-1])
    over = float(max(sizes.max() - hi, lo - sizes.min(), 0.0) / hi)
    mid = Mesh(evaluate(0.5), src.F)
    ref = case.middle
    if ref is None and case.truth is not None:
        ref = Mesh(case.truth.apply(src.V, 0.5), src.F)
    mid_error = _surface_distance(mid, ref) / ref.bbox_diagonal if ref is not None else None
    end = evaluate(1.0)
    _, d_end = closest_points_fast(case.target.V, case.target.F, end)
    flips = path_triangles(evaluate, src.F, STEPS, quality=False)[0]
    return {
        "monotone": crit.monotone_edge_ratio,
        "robust": crit.robust_monotone_ratio,
        "mid_error": None if mid_error is None else float(mid_error),
        "overshoot": over,
        "flips": float(flips),
        "end_error": float(d_end.max() / case.target.bbox_diagonal),
    }


def run_case(
    case: Case,
    methods: Sequence[str] = METHODS,
    progress: Callable[[int, int, str], None] | None = None,
) -> CaseResult:
    """Build the case's morphs and measure every method (and the truth when known)."""
    t0 = time.perf_counter()
    morphs = build_morphs(
        case.source,
        case.target,
        case.landmarks_source,
        case.landmarks_target,
        methods=methods,
        progress=progress,
        partitions=case.partitions,
        mend_folds=case.mend_folds,
    )
    seconds = time.perf_counter() - t0
    out = CaseResult(case.name, case.kind)
    for method in methods:
        m = morphs[method]
        metrics = path_metrics(m.evaluate, case)
        metrics["seconds"] = seconds
        out.metrics[method] = metrics
        if method == "proposed" and m.spec is not None:
            out.chosen[method] = "; ".join(
                f"{k}: {c.label}" for k, c in m.choices.items() if c is not None
            )
        elif method == "proposed" and m.choice is not None:
            out.chosen[method] = m.choice.label
    if case.truth is not None:
        truth = case.truth
        V = case.source.V
        out.metrics["truth"] = path_metrics(lambda t: truth.apply(V, t), case)
        out.metrics["truth"]["seconds"] = 0.0
    return out


COLUMNS = ("monotone", "robust", "mid_error", "overshoot", "flips", "end_error", "seconds")


def table_rows(results: Sequence[CaseResult]) -> list[dict[str, object]]:
    """One row per case and method: the metrics, flat."""
    rows = []
    for r in results:
        for method, m in r.metrics.items():
            rows.append({"case": r.case, "kind": r.kind, "method": method, **m})
    return rows


def table_markdown(results: Sequence[CaseResult]) -> str:
    """The table of methods x metrics as Markdown."""
    head = "| case | method | " + " | ".join(COLUMNS) + " |"
    lines = [head, "|" + "---|" * (len(COLUMNS) + 2)]
    for row in table_rows(results):
        cells = []
        for c in COLUMNS:
            if row.get(c) is None:  # nothing to judge the middle against (or not measured)
                cells.append("–")
                continue
            v = float(row[c])  # type: ignore[arg-type]
            cells.append(
                f"{int(v)}" if c == "flips" else f"{v:.3f}" if c != "end_error" else f"{v:.1e}"
            )
        lines.append(f"| {row['case']} | {row['method']} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def select_cases(which: str = "all", only: Sequence[str] | None = None) -> list[Case]:
    """The cases of one kind ("real", "known", "bundled") or of all, and with ``only``
    those whose name has one of its words.

    Raises:
        InputError: ``only`` leaves no case.
    """
    kinds = tuple(CASES) if which == "all" else (which,)
    cases = [c for kind in kinds for c in CASES[kind]()]
    if only:
        cases = [c for c in cases if any(word in c.name for word in only)]
        if not cases:
            raise InputError(f"--only {' '.join(only)}: no case has that in its name")
    return cases


def write_results(
    results: Sequence[CaseResult],
    json_path: str | None = None,
    markdown_path: str | None = None,
    plot_path: str | None = None,
) -> None:
    """The rows and what the proposed method chose as JSON, the table as Markdown, the
    plot as PNG, each where asked for (atomically)."""
    from embryo_viewer.io.atomic import atomic_write_text

    if json_path:
        payload = {"rows": table_rows(results), "chosen": {r.case: r.chosen for r in results}}
        atomic_write_text(json_path, json.dumps(payload, indent=1) + "\n")
    if markdown_path:
        atomic_write_text(markdown_path, table_markdown(results) + "\n")
    if plot_path:
        from embryo_viewer.figures import save_figure, validation_figure

        save_figure(validation_figure(results), plot_path)
