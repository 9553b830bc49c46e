"""Commands that draw: the paper's figures (``fig2`` to ``fig6``), the series
``strip`` and the panes' ``screenshot``."""

from __future__ import annotations

import argparse
import csv
import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from embryo_viewer.cli.common import (
    built_morphs,
    bundled_series,
    check_steps,
    open_project,
    parse_size,
)
from embryo_viewer.errors import InputError


def cmd_fig2(args: argparse.Namespace) -> int:
    from embryo_viewer.figures import fig2_figure, load_series_distances, save_figure

    folder = Path(args.dir) if args.dir else bundled_series()
    distances = load_series_distances(folder)
    save_figure(fig2_figure(distances), args.output)
    print(f"wrote {args.output}")
    if args.csv:
        from embryo_viewer.core.geometry.geodesic import FIG2_MEASURES
        from embryo_viewer.io.atomic import atomic_write_text

        names = list(FIG2_MEASURES)
        lines = ["stage," + ",".join(n.replace(" ", "_") for n in names)]
        for stage, row in sorted(distances.items()):
            lines.append(f"{stage}," + ",".join(repr(row[n]) if n in row else "" for n in names))
        atomic_write_text(args.csv, "\n".join(lines) + "\n")
        print(f"wrote {args.csv}")
    return 0


def cmd_fig3(args: argparse.Namespace) -> int:
    from embryo_viewer.figures import fig3_figure, save_figure

    save_figure(fig3_figure(), args.output)
    print(f"wrote {args.output}")
    return 0


def _parse_edges(values: Sequence[str], n_vertices: int) -> np.ndarray:
    out = []
    for text in values:
        parts = text.replace(",", "-").split("-")
        if len(parts) != 2 or not all(p.strip().isdigit() for p in parts):
            raise InputError(f"--edges: {text!r} is not of the form I-J (two vertex indices)")
        i, j = (int(p) for p in parts)
        for v in (i, j):
            if v >= n_vertices:
                raise InputError(
                    f"--edges {text}: vertex {v} is out of range (the source has {n_vertices} "
                    "vertices)"
                )
        if i == j:
            raise InputError(f"--edges {text}: joins a vertex to itself")
        out.append((i, j))
    return np.array(out, dtype=np.int64).reshape(-1, 2)


def cmd_fig4(args: argparse.Namespace) -> int:
    from embryo_viewer.core.evaluate.observed import choose_observed_edges
    from embryo_viewer.figures import edge_labels, fig4_figure, save_figure

    check_steps(args.steps)
    project = open_project(args.project, args)
    morphs = built_morphs(project, ["linear", "proposed"], args)
    if args.edges:
        pairs = _parse_edges(args.edges, project.source.n_vertices)
    elif len(project.observed_edges):
        pairs = project.observed_edges
    else:
        pairs = choose_observed_edges(morphs["linear"].evaluate, project.source, 4, args.steps)
    fig, rates = fig4_figure(project.source, morphs, pairs, args.steps)
    save_figure(fig, args.output)
    print(f"wrote {args.output}")
    if args.csv:
        from embryo_viewer.io.atomic import atomic_write_text

        labels = edge_labels(len(pairs))
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["step", "t"] + [f"{m}_{lab}" for m in ("linear", "proposed") for lab in labels])
        for k in range(args.steps):
            w.writerow(
                [k, k / args.steps]
                + [
                    repr(float(rates[m][k, j]))
                    for m in ("linear", "proposed")
                    for j in range(len(labels))
                ]
            )
        buf.write(
            "# edges: "
            + "; ".join(
                f"{lab}={i}-{j}" for lab, (i, j) in zip(labels, pairs.tolist(), strict=True)
            )
            + "\n"
        )
        atomic_write_text(args.csv, buf.getvalue())
        print(f"wrote {args.csv}")
    return 0


def _morph_view(project: Any) -> tuple[float, float, float]:
    """The one direction every frame of a project's morph is seen from: a limb (an open
    surface) as its target is seen face on (where the morph goes: the digits in
    profile); a whole embryo from the left."""
    from embryo_viewer.render import face_on

    if project.source.report.boundary_loops:
        return face_on(project.target.V, LIMB_VIEW)
    return STRIP_VIEWS["lateral"]


def _render_frames(args: argparse.Namespace, times: Sequence[float], methods: Sequence[str]) -> int:
    from embryo_viewer.core.geometry.mesh import Mesh
    from embryo_viewer.render import render_strip

    project = open_project(args.project, args)
    morphs = built_morphs(project, list(methods), args)
    meshes, labels = [], []
    for method in methods:
        for t in times:
            meshes.append(Mesh(morphs[method].evaluate(t), project.source.F))
            labels.append(f"{method}, t = {t:g}")
    view = _morph_view(project)
    render_strip(
        meshes,
        labels,
        args.output,
        view=view,
        columns=len(times),
        footer="synthetic models - not medical data",
    )
    print(f"wrote {args.output}")
    return 0


def cmd_fig5(args: argparse.Namespace) -> int:
    return _render_frames(args, (0.0, 0.4, 0.6, 1.0), ("linear", "proposed"))


def cmd_fig6(args: argparse.Namespace) -> int:
    return _render_frames(args, (0.0, 0.4, 1.0), ("proposed",))


#: the directions the series is seen from: its left side, its ventral side
STRIP_VIEWS = {"lateral": (1.0, 0.15, 0.1), "frontal": (0.1, 0.15, 1.0)}
#: the side the limbs are seen from (each face on: ``render.face_on``)
LIMB_VIEW = (0.2, 0.3, 1.0)


def _age_and_length(m: Any) -> str:
    """"30 d, 5 mm" of a series model (what it gives of them)."""
    parts = [f"{m.age_days:g} d" if m.age_days else "", f"{m.crl_mm:g} mm" if m.crl_mm else ""]
    return ", ".join(p for p in parts if p)


def cmd_strip(args: argparse.Namespace) -> int:

    from embryo_viewer.io.series_folder import read_series
    from embryo_viewer.render import face_on, render_strip

    folder = Path(args.dir) if args.dir else bundled_series()
    models = read_series(folder, "limbs" if args.limbs else "stages")
    meshes = [m.mesh for m in models]
    labels = [f"stage {m.stage}\n{_age_and_length(m)}" for m in models]
    points = [m.landmarks if args.landmarks else {} for m in models]
    # a limb face on, so that its elbow's bend and its digits are seen in profile
    view = [face_on(m.V, LIMB_VIEW) for m in meshes] if args.limbs else STRIP_VIEWS[args.view]
    render_strip(
        meshes,
        labels,
        args.output,
        view=view,
        points=points,
        footer="synthetic models - not medical data",
        columns=args.columns,
    )
    print(f"wrote {args.output}")
    return 0


def cmd_screenshot(args: argparse.Namespace) -> int:
    from embryo_viewer.core.geometry.mesh import Mesh
    from embryo_viewer.render import render_strip

    if not 0.0 <= args.t <= 1.0:
        raise InputError(f"--t must be within [0, 1], got {args.t}")
    w, h = parse_size(args.size)
    project = open_project(args.project, args)
    morphs = built_morphs(project, ["linear", "proposed"], args)
    if args.compare:
        meshes = [
            Mesh(morphs[m].evaluate(args.t), project.source.F) for m in ("linear", "proposed")
        ]
        labels = [f"linear, t = {args.t:g}", f"proposed, t = {args.t:g}"]
    else:
        every = {
            "source": (Mesh(project.source.V, project.source.F), "Source"),
            "intermediate": (
                Mesh(morphs["proposed"].evaluate(args.t), project.source.F),
                f"Intermediate W(t), t = {args.t:g}",
            ),
            "target": (Mesh(project.target.V, project.target.F), "Target"),
        }
        chosen = list(every) if args.pane == "all" else [args.pane]
        meshes = [every[k][0] for k in chosen]
        labels = [every[k][1] for k in chosen]
    view = _morph_view(project)
    render_strip(
        meshes,
        labels,
        args.output,
        tile=(w // len(meshes), h),
        view=view,
        footer="synthetic models - not medical data",
    )
    print(f"wrote {args.output}")
    return 0


def add_fig2(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``fig2`` command's parser."""
    p = sub.add_parser(
        "fig2",
        parents=[common],
        help="the paper's Fig. 2 (geodesic distances)",
        description="Geodesic distances along the surface between feature "
        "points over stages 13-23: hand, arm, forearm and upper arm (from 18), "
        "tail (up to 19).",
    )
    p.add_argument("dir", nargs="?", help="a series written by 'demo' (default: the bundled one)")
    p.add_argument("-o", "--output", default="fig2.png", help="PNG file (default fig2.png)")
    p.add_argument("--csv", help="also write the distances as CSV")
    p.set_defaults(func=cmd_fig2)


def add_fig3(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``fig3`` command's parser."""
    p = sub.add_parser(
        "fig3",
        parents=[common],
        help="the paper's Fig. 3 (rotated rectangle)",
        description="Two equal rectangles, the target rotated: intermediates "
        "by linear interpolation and the proposed method, and the rate plot.",
    )
    p.add_argument("-o", "--output", default="fig3.png", help="PNG file (default fig3.png)")
    p.set_defaults(func=cmd_fig3)


def add_fig4(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``fig4`` command's parser."""
    p = sub.add_parser(
        "fig4",
        parents=[common, building],
        help="the paper's Fig. 4 (rates of edges a-d)",
        description="(a) the source with the observed edges, (b) their change "
        "rates under linear interpolation, (c) under the proposed method.",
    )
    p.add_argument("project", help="project file (*.evp.json)")
    p.add_argument("-o", "--output", default="fig4.png", help="PNG file (default fig4.png)")
    p.add_argument("--csv", help="also write the rates as CSV")
    p.add_argument(
        "--edges",
        nargs="+",
        metavar="I-J",
        help="observed edges as source vertex pairs (default: the project's, "
        "else the 4 most non-monotone under linear)",
    )
    p.add_argument("--steps", type=int, default=100, help="N (default 100)")
    p.set_defaults(func=cmd_fig4)


def add_fig5(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``fig5`` command's parser."""
    p = sub.add_parser(
        "fig5",
        parents=[common, building],
        help="the paper's Fig. 5 (linear vs proposed)",
        description="Off-screen render of the morph at t = 0, 0.4, 0.6, 1: "
        "linear interpolation (top row) and the proposed method (bottom row).",
    )
    p.add_argument("project", help="project file (*.evp.json)")
    p.add_argument("-o", "--output", default="fig5.png", help="PNG file (default fig5.png)")
    p.set_defaults(func=cmd_fig5)


def add_fig6(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``fig6`` command's parser."""
    p = sub.add_parser(
        "fig6",
        parents=[common, building],
        help="the paper's Fig. 6 (t = 0, 0.4, 1)",
        description="Off-screen render of the proposed morph at t = 0, 0.4 and 1.",
    )
    p.add_argument("project", help="project file (*.evp.json)")
    p.add_argument("-o", "--output", default="fig6.png", help="PNG file (default fig6.png)")
    p.set_defaults(func=cmd_fig6)


def add_strip(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``strip`` command's parser."""
    p = sub.add_parser(
        "strip",
        parents=[common],
        help="render the series side by side (PNG)",
        description="Off-screen render of every stage (or the two limb models) "
        "side by side, with age and crown-rump length.",
    )
    p.add_argument("dir", nargs="?", help="a series written by 'demo' (default: the bundled one)")
    p.add_argument("-o", "--output", default="strip.png", help="PNG file (default strip.png)")
    p.add_argument("--limbs", action="store_true", help="the stage 18 and 23 upper limbs")
    p.add_argument("--landmarks", action="store_true", help="show the landmarks")
    p.add_argument("--columns", type=int, default=6, help="models per row (default 6)")
    p.add_argument(
        "--view",
        choices=sorted(STRIP_VIEWS),
        default="lateral",
        help="seen from the left side (lateral, the default) or from the front (frontal)",
    )
    p.set_defaults(func=cmd_strip)


def add_screenshot(
    sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser
) -> None:
    """The ``screenshot`` command's parser."""
    p = sub.add_parser(
        "screenshot",
        parents=[common, building],
        help="render the panes off-screen (PNG)",
        description="Render the source, W(t) and target (or one of them, or "
        "linear vs proposed) off-screen with a fixed camera, size and lighting.",
    )
    p.add_argument("project", help="project file (*.evp.json)")
    p.add_argument("--t", type=float, default=0.5, help="time in [0, 1] (default 0.5)")
    p.add_argument("-o", "--output", default="shot.png", help="PNG file (default shot.png)")
    p.add_argument("--size", default="1200x450", help="WxH in pixels (default 1200x450)")
    p.add_argument("--pane", choices=["all", "source", "intermediate", "target"], default="all")
    p.add_argument("--compare", action="store_true", help="linear and proposed side by side")
    p.set_defaults(func=cmd_screenshot)
