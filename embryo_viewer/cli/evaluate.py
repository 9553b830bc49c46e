"""Commands that judge the morphs: ``evaluate`` (one project, the criterion's
numbers) and ``validate`` (every method on real and known data)."""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from embryo_viewer.cli.common import (
    built_morphs,
    check_steps,
    open_project,
    progress_bar,
)
from embryo_viewer.core.morph.morph import METHODS
from embryo_viewer.errors import InputError


def evaluate_project(
    project: Any, steps: int, eps: float, args: argparse.Namespace | None = None
) -> dict[str, dict[str, Any]]:
    """The numbers of ``embryo-viewer evaluate`` for every method (with progress bars)."""
    from embryo_viewer.report import evaluate_report

    morphs = built_morphs(project, list(METHODS), args)
    with progress_bar((steps + 1) * len(morphs), "criterion") as bar:
        return evaluate_report(project, morphs, steps, eps, lambda k, n: bar.update())


def cmd_evaluate(args: argparse.Namespace) -> int:
    check_steps(args.steps)
    if not (np.isfinite(args.eps) and args.eps >= 0):
        raise InputError(f"--eps must be a finite number >= 0, got {args.eps}")
    project = open_project(args.project, args)
    result = evaluate_project(project, args.steps, args.eps, args)
    if args.json:
        from embryo_viewer.report import finite

        print(json.dumps(finite(result), allow_nan=False))
        return 0
    keys = [
        "monotone_edge_ratio",
        "robust_monotone_ratio",
        "edges",
        "non_monotone_edges",
        "max_sign_changes",
        "landmark_residual_rms",
        "max_distance_to_target",
        "hausdorff_target_to_result",
        "flipped_faces",
        "min_triangle_quality",
        "folded_faces",
    ]
    print(f"{'':28s}" + "".join(f"{m:>14s}" for m in METHODS))
    for key in keys:
        cells = []
        for method in METHODS:
            v = result[method][key]
            cells.append(f"{v:14.6f}" if isinstance(v, float) else f"{v:14d}")
        print(f"{key:28s}{''.join(cells)}")
    prop = result["proposed"]
    parts = prop.get("partitions") or {}
    # with partitions, the order and residuals below are those of the largest one's fit
    whose = f" (the fit of its largest partition, {prop['fit_of']})" if "fit_of" in prop else ""
    print(
        f"\nproposed{whose}: order {prop['order']} "
        f"(W' = {' then '.join(prop['order'].split('-'))}), "
        f"landmark fit RMS {prop['fit_residual_rms']:.6g}"
    )
    print("fit RMS of every order:")
    for name, v in sorted(prop["residuals"].items(), key=lambda kv: kv[1]):
        mark = "  <- fitted for H" if name == prop["order"] else ""
        print(f"  {name:20s}{v:14.6g}{mark}")
    if parts:
        print("fit of each partition (the landmarks it used):")
        for name, part in parts.items():
            print(f"  {name}: {part['fit']}, order {part['order']}")
    print("trajectory chosen by the criterion:")
    for name, c in prop["trajectory"].items():
        print(f"  {name}: {c['reason']}")
    moved = prop.get("projection")
    print(moved["text"] if moved else "monotone projection: not kept (it did not help)")
    return 0


def cmd_validate(args: argparse.Namespace) -> int:
    from embryo_viewer import validation as val

    cases = val.select_cases(args.cases, args.only)
    results = []
    with progress_bar(len(cases), "validation") as bar:
        for case in cases:
            bar.set_postfix_str(case.name, refresh=True)
            results.append(val.run_case(case))
            bar.update()
    print(val.table_markdown(results))
    for r in results:
        for method, label in r.chosen.items():
            print(f"{r.case}: {method} chose {label}")
    val.write_results(results, args.json, args.markdown, args.plot)
    return 0


def add_evaluate(
    sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser
) -> None:
    """The ``evaluate`` command's parser."""
    p = sub.add_parser(
        "evaluate",
        parents=[common, building],
        help="monotone-edge criterion for linear and proposed",
        description="Rates of every edge at N steps, the monotone edge ratio, "
        "sign changes and the landmark residuals, for both methods.",
    )
    p.add_argument("project", help="project file (*.evp.json)")
    p.add_argument("--steps", type=int, default=100, help="N (default 100)")
    p.add_argument("--eps", type=float, default=1e-6, help="rate tolerance (default 1e-6)")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")
    p.set_defaults(func=cmd_evaluate)


def add_validate(
    sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser
) -> None:
    """The ``validate`` command's parser."""
    p = sub.add_parser(
        "validate",
        parents=[common],
        help="every method on real limb-bud growth and on known trajectories",
        description="Builds linear, proposed and arap on the real limb-bud stages "
        "(252 -> 264, 264 -> 288, 252 -> 288) and on known trajectories (rotation, "
        "twist, bend, a composite, growth; with the same and with another "
        "connectivity) and on the bundled projects, and prints the table of methods x "
        "metrics: monotone ratio, "
        "distance of W(0.5) from the real middle stage or the truth, overshoot of "
        "size, flipped triangles, W(1) error, time.",
    )
    p.add_argument("--cases", choices=["all", "real", "known", "bundled"], default="all")
    p.add_argument("--only", nargs="+", help="only the cases whose name has one of these")
    p.add_argument("--json", help="write the rows as JSON here")
    p.add_argument("--markdown", help="write the table as Markdown here")
    p.add_argument("--plot", help="write a plot of the table here (PNG)")
    p.set_defaults(func=cmd_validate)
