"""The ``embryo-viewer`` command line.

Every command has ``--help``; long steps show a progress bar on a terminal;
exit status 0 on success, 2 on bad input with a one-line message on stderr
(the traceback only with ``--debug``).
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import os
import sys
import traceback
from collections.abc import Callable, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from embryo_viewer import __version__
from embryo_viewer.core.morph import METHODS
from embryo_viewer.core.trajectory import CORRECTIONS
from embryo_viewer.errors import InputError

PROG = "embryo-viewer"
#: the help of a command's argument that takes a project or a chain
PROJECT_OR_CHAIN = "project file (*.evp.json) or chain file (*.evc.json)"


def bundled_demo() -> Path:
    """The bundled same-connectivity limb project (resources/demo/limb)."""
    here = Path(__file__).resolve().parent
    for base in (here.parent / "resources", here / "resources"):
        p = base / "demo" / "limb" / "limb.evp.json"
        if p.exists():
            return p
    raise InputError(
        "the bundled demo (resources/demo/limb) is missing; run "
        f"'{PROG} demo-limb --out resources/demo/limb' from the source tree"
    )


@contextmanager
def _bar(total: int, desc: str):  # type: ignore[no-untyped-def]
    from tqdm import tqdm

    bar = tqdm(total=total, desc=desc, unit="step", leave=False, disable=None, file=sys.stderr)
    try:
        yield bar
    finally:
        bar.close()


def _fit_progress(bar: Any) -> Callable[[int, int, str], None]:
    def cb(done: int, total: int, name: str) -> None:
        bar.total = total
        bar.n = done
        bar.set_postfix_str(name, refresh=False)
        bar.refresh()

    return cb


def _load(path: str, args: argparse.Namespace | None = None):  # type: ignore[no-untyped-def]
    """The project at ``path``, with the command line's ``--mend-folds`` and
    ``--correction`` applied."""
    from embryo_viewer.io.project import load_project

    project = load_project(path)
    for note in project.source.warnings() + project.target.warnings():
        print(f"{PROG}: warning: {note}", file=sys.stderr)
    if args is not None and getattr(args, "mend_folds", False):
        project.mend_folds = True
    if args is not None and getattr(args, "correction", None):
        project.correction = args.correction
    return project


def _morphs(
    project: Any, methods: Sequence[str], args: argparse.Namespace | None = None
) -> dict[str, Any]:
    """The morphs of ``project``: from its cache when nothing changed since it was
    built (unless ``--no-cache``), else built with a progress bar and saved."""
    from embryo_viewer.io.morph_cache import cached_morphs

    use_cache = not getattr(args, "no_cache", False)
    with _bar(15, "fitting W'") as bar:
        built = cached_morphs(project, methods, _fit_progress(bar), use_cache=use_cache)
    if built.note:
        print(f"{PROG}: note: {built.note}", file=sys.stderr)
    return built.morphs


# --------------------------------------------------------------------------- commands


#: bounds on what the command line accepts (beyond them: a mistake, or days of work)
MAX_STEPS = 10_000
SIZE_RANGE = (16, 8192)


def _check_steps(steps: int) -> None:
    if not 1 <= steps <= MAX_STEPS:
        raise InputError(f"--steps must be between 1 and {MAX_STEPS:,}, got {steps}")


def cmd_morph(args: argparse.Namespace) -> int:
    from embryo_viewer.io.atomic import atomic_write_text
    from embryo_viewer.io.meshes import write_ply

    _check_steps(args.steps)
    project = _load(args.project, args)
    morph = _morphs(project, [args.method], args)[args.method]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    names = []
    with _bar(args.steps + 1, "writing frames") as bar:
        for k in range(args.steps + 1):
            name = f"frame_{k:04d}.ply"
            write_ply(out / name, morph.evaluate(k / args.steps), project.source.F)
            names.append(name)
            bar.update()
    info: dict[str, Any] = {
        "method": args.method,
        "steps": args.steps,
        "t": [k / args.steps for k in range(args.steps + 1)],
        "frames": names,
        "project": str(Path(args.project).resolve()),
    }
    if morph.fit is not None:
        info["order"] = list(morph.fit.order)
        info["residual_rms"] = morph.fit.residual_rms
        info["warp"] = morph.fit.deformation.to_dict()
    atomic_write_text(out / "frames.json", json.dumps(info, indent=2) + "\n")
    print(f"wrote {len(names)} frames ({args.method}) to {out}")
    return 0


def evaluate_project(
    project: Any, steps: int, eps: float, args: argparse.Namespace | None = None
) -> dict[str, dict[str, Any]]:
    """The numbers of ``embryo-viewer evaluate`` for every method (with progress bars)."""
    from embryo_viewer.report import evaluate_report

    morphs = _morphs(project, list(METHODS), args)
    with _bar((steps + 1) * len(morphs), "criterion") as bar:
        return evaluate_report(project, morphs, steps, eps, lambda k, n: bar.update())


def _projects_of(path: str) -> tuple[Any, list[Path]]:
    """A chain file's chain and projects, or (None, [the project file])."""
    from embryo_viewer.io.chain import load_chain

    if str(path).endswith(".evc.json"):
        chain = load_chain(path)
        return chain, list(chain.projects)
    return None, [Path(path)]


def cmd_check(args: argparse.Namespace) -> int:
    """Read a project or a chain (every project of it) as the app would, without
    fitting: mesh warnings on stderr, one summary line per project on stdout."""
    from embryo_viewer.io.partitions import check_ready

    chain, paths = _projects_of(args.project)
    if chain is not None:
        print(f"{args.project}: a chain of {len(chain.stages)} stages")
    for path in paths:
        p = _load(str(path))
        if p.partitions is not None:
            check_ready(p.source, p.target, p.partitions, p.path)
        pairs = len(p.landmark_arrays()[0])
        parts = "no partitions" if p.partitions is None else (
            f"{len(set(p.partitions.source.tolist()))} partitions"
        )
        print(
            f"{path}: {p.source.n_faces:,} / {p.target.n_faces:,} faces, {pairs} landmark "
            f"pairs, {parts}: ready to fit" if pairs >= 4 else
            f"{path}: {pairs} landmark pairs; the fit needs at least 4"
        )
    return 0


def cmd_evaluate(args: argparse.Namespace) -> int:
    _check_steps(args.steps)
    if not (np.isfinite(args.eps) and args.eps >= 0):
        raise InputError(f"--eps must be a finite number >= 0, got {args.eps}")
    project = _load(args.project, args)
    result = evaluate_project(project, args.steps, args.eps, args)
    if args.json:
        from embryo_viewer.report import finite

        print(json.dumps(finite(result), allow_nan=False))
        return 0
    keys = [
        "monotone_edge_ratio",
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
    print(
        f"\nproposed: order {prop['order']} (W' = {' then '.join(prop['order'].split('-'))}), "
        f"landmark fit RMS {prop['fit_residual_rms']:.6g}"
    )
    print("fit RMS of every order:")
    for name, v in sorted(prop["residuals"].items(), key=lambda kv: kv[1]):
        mark = "  <- fitted for H" if name == prop["order"] else ""
        print(f"  {name:20s}{v:14.6g}{mark}")
    print("trajectory chosen by the criterion:")
    for name, c in prop["trajectory"].items():
        print(f"  {name}: {c['reason']}")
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
    from embryo_viewer.figures import choose_observed_edges, edge_labels, fig4_figure, save_figure

    _check_steps(args.steps)
    project = _load(args.project, args)
    morphs = _morphs(project, ["linear", "proposed"], args)
    if args.edges:
        pairs = _parse_edges(args.edges, project.source.n_vertices)
    elif len(project.observed_edges):
        pairs = project.observed_edges
    else:
        pairs = choose_observed_edges(morphs["linear"], project.source, 4, args.steps)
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


def cmd_demo_limb(args: argparse.Namespace) -> int:
    from embryo_viewer.models.limb_demo import write_limb_demo

    path = write_limb_demo(args.out)
    print(f"wrote {path} (synthetic model, not medical data)")
    return 0


def cmd_validate(args: argparse.Namespace) -> int:
    from embryo_viewer import validation as val

    cases = val.select_cases(args.cases, args.only)
    results = []
    with _bar(len(cases), "validation") as bar:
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


def bundled_series() -> Path:
    """The bundled Carnegie-stage series (resources/embryo)."""
    here = Path(__file__).resolve().parent
    for base in (here.parent / "resources", here / "resources"):
        if (base / "embryo" / "models.json").exists():
            return base / "embryo"
    raise InputError(
        f"the bundled series (resources/embryo) is missing; run '{PROG} demo --out "
        "resources/embryo' from the source tree"
    )


def cmd_demo(args: argparse.Namespace) -> int:
    from embryo_viewer.models.series import write_series

    if not 2_000 <= args.faces <= 500_000:
        raise InputError(f"--faces must be between 2000 and 500000, got {args.faces}")
    with _bar(13, "generating models") as bar:
        index = write_series(args.out, faces=args.faces, progress=_fit_progress(bar))
    print(f"wrote the stage 13-23 series to {index.parent} (synthetic models, not medical data)")
    return 0


def cmd_fig2(args: argparse.Namespace) -> int:
    from embryo_viewer.figures import fig2_figure, load_series_distances, save_figure

    folder = Path(args.dir) if args.dir else bundled_series()
    distances = load_series_distances(folder)
    save_figure(fig2_figure(distances), args.output)
    print(f"wrote {args.output}")
    if args.csv:
        from embryo_viewer.core.geodesic import FIG2_MEASURES
        from embryo_viewer.io.atomic import atomic_write_text

        names = list(FIG2_MEASURES)
        lines = ["stage," + ",".join(n.replace(" ", "_") for n in names)]
        for stage, row in sorted(distances.items()):
            lines.append(f"{stage}," + ",".join(repr(row[n]) if n in row else "" for n in names))
        atomic_write_text(args.csv, "\n".join(lines) + "\n")
        print(f"wrote {args.csv}")
    return 0


def cmd_strip(args: argparse.Namespace) -> int:
    import json

    from embryo_viewer.io.meshes import read_mesh
    from embryo_viewer.render import render_strip

    folder = Path(args.dir) if args.dir else bundled_series()
    index_path = folder / "models.json"
    if not index_path.exists():
        raise InputError(f"{folder}: no models.json here; write a series with '{PROG} demo'")
    index = json.loads(index_path.read_text())
    group = index["limbs"] if args.limbs else index["stages"]
    meshes, labels, points = [], [], []
    for stage, entry in sorted(group.items(), key=lambda kv: int(kv[0])):
        meshes.append(read_mesh(folder / entry["mesh"]))
        meta = entry["metadata"]
        labels.append(f"stage {stage}\n{meta['age_days']:g} d, {meta['crown_rump_length_mm']:g} mm")
        lms = json.loads((folder / entry["landmarks"]).read_text())["landmarks"]
        points.append({d["name"]: np.array(d["position"]) for d in lms} if args.landmarks else {})
    view = (0.2, 0.3, 1.0) if args.limbs else (1.0, 0.15, 0.1)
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


def _render_frames(args: argparse.Namespace, times: Sequence[float], methods: Sequence[str]) -> int:
    from embryo_viewer.core.mesh import Mesh
    from embryo_viewer.render import render_strip

    project = _load(args.project, args)
    morphs = _morphs(project, list(methods), args)
    meshes, labels = [], []
    for method in methods:
        for t in times:
            meshes.append(Mesh(morphs[method].evaluate(t), project.source.F))
            labels.append(f"{method}, t = {t:g}")
    view = (0.2, 0.3, 1.0) if project.source.report.boundary_loops else (1.0, 0.15, 0.1)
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


def default_project() -> Path:
    """What the app opens by default: the bundled chain of stages 13 -> 23 (its pairs
    read from their saved builds, scrubbable at once)."""
    return bundled_series() / "chain_13_23.evc.json"


def _start_app(project: Path) -> int:
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY")
        or os.environ.get("WAYLAND_DISPLAY")
        or os.environ.get("QT_QPA_PLATFORM")
    ):
        raise InputError(
            "no display to open the app on (DISPLAY is not set); run it in a desktop "
            f"session or under xvfb-run, or try '{PROG} tour'"
        )
    try:
        from embryo_viewer.app.run import run
    except ImportError as exc:
        raise InputError(
            f"the desktop app needs PySide6 and pyvistaqt ({exc}); install them "
            "with 'make run' or pip"
        ) from exc
    return run(project)


def cmd_app(args: argparse.Namespace) -> int:
    """No command: the main job, the app on the bundled chain 13 -> 23."""
    return _start_app(default_project())


def cmd_open(args: argparse.Namespace) -> int:
    path = Path(args.project)
    if not path.exists():
        raise InputError(f"{path}: no such project file")
    return _start_app(path)


def _size(text: str) -> tuple[int, int]:
    """``WxH`` -> (w, h), each within :data:`SIZE_RANGE`."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError as exc:
        raise InputError(f"--size must be WxH (e.g. 1200x500), got {text!r}") from exc
    lo, hi = SIZE_RANGE
    if not (lo <= w <= hi and lo <= h <= hi):
        raise InputError(f"--size: width and height must be between {lo} and {hi}, got {w}x{h}")
    return w, h


def cmd_video(args: argparse.Namespace) -> int:
    import signal

    # asked to stop (the app's Cancel): unwind, so that the unfinished file is removed
    old = signal.signal(signal.SIGTERM, lambda *_: sys.exit(128 + signal.SIGTERM))
    try:
        return _video(args)
    finally:
        signal.signal(signal.SIGTERM, old)


def _video(args: argparse.Namespace) -> int:
    from embryo_viewer.video import check_video_output, clip_of, write_video

    size = _size(args.size)
    check_video_output(args.output, size)
    if not (1 <= args.fps <= 120):
        raise InputError(f"--fps must be between 1 and 120, got {args.fps}")
    if not (0.1 <= args.seconds <= 600):
        raise InputError(f"--seconds must be between 0.1 and 600, got {args.seconds:g}")
    methods = ["linear", "proposed"] if args.compare else [args.method]
    chain, paths = _projects_of(args.project)
    pairs = []
    for k, path in enumerate(paths):
        project = _load(str(path), args)
        if len(paths) > 1:
            print(f"pair {k + 1} of {len(paths)}: {path.name}", file=sys.stderr)
        pairs.append((project, _morphs(project, methods, args)))
    clip, view = clip_of(pairs, chain, args.true_size)

    def lines(done: int, total: int) -> None:  # for the app, which runs this command
        print(f"progress {done} {total}", flush=True)

    with _bar(round(args.fps * args.seconds), "frames") as bar:
        n = write_video(
            clip,
            args.output,
            fps=args.fps,
            seconds=args.seconds,
            size=size,
            methods=methods,
            true_size=args.true_size,
            view=view,
            progress=lines if args.progress_lines else lambda d, t: bar.update(d - bar.n),
        )
    print(f"wrote {args.output} ({n} frames, {size[0]}x{size[1]}, {args.fps} per second)")
    return 0


def cmd_precompute(args: argparse.Namespace) -> int:
    """Build and save the morphs of a project, or of every pair of a chain, so that the
    app and the other commands open them without fitting."""
    import time

    from embryo_viewer.io.morph_cache import morph_key, read_cache, write_cache

    _, paths = _projects_of(args.project)
    for k, path in enumerate(paths):
        project = _load(str(path))
        where = f"{path} ({k + 1} of {len(paths)})" if len(paths) > 1 else str(path)
        key = morph_key(project)
        if not args.force:
            morphs, found, note = read_cache(project, key, ())
            if morphs is not None:
                print(f"{where}: up to date ({found})")
                continue
            if note:
                print(f"{PROG}: note: {note}", file=sys.stderr)
        start = time.perf_counter()
        with _bar(15, f"fitting {path.name}") as bar:
            built = project.build_morphs(progress=_fit_progress(bar))
        written = write_cache(project, built, key)
        print(f"{where}: built in {time.perf_counter() - start:.1f} s, saved to {written}")
    return 0


def cmd_screenshot(args: argparse.Namespace) -> int:
    from embryo_viewer.core.mesh import Mesh
    from embryo_viewer.render import render_strip

    if not 0.0 <= args.t <= 1.0:
        raise InputError(f"--t must be within [0, 1], got {args.t}")
    w, h = _size(args.size)
    project = _load(args.project, args)
    morphs = _morphs(project, ["linear", "proposed"], args)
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
    view = (0.2, 0.3, 1.0) if project.source.report.boundary_loops else (1.0, 0.15, 0.1)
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


def cmd_default(args: argparse.Namespace) -> int:
    """A command-line tour of the bundled demo: the evaluate table and Fig. 3 and 4."""
    from embryo_viewer.figures import fig3_figure, fig4_figure, save_figure

    demo = bundled_demo()
    out = Path(args.out)
    print(
        f"embryo-viewer {__version__}: a command-line tour of the bundled demo {demo}\n"
        "(a synthetic model, not medical data); the app itself: embryo-viewer open\n"
    )
    eval_args = argparse.Namespace(project=str(demo), steps=100, eps=1e-6, json=False)
    cmd_evaluate(eval_args)
    project = _load(str(demo))
    morphs = _morphs(project, ["linear", "proposed"], args)
    out.mkdir(parents=True, exist_ok=True)
    save_figure(fig3_figure(), out / "fig3.png")
    fig, _ = fig4_figure(project.source, morphs, project.observed_edges)
    save_figure(fig, out / "fig4.png")
    print(f"\nwrote {out / 'fig3.png'} and {out / 'fig4.png'}")
    return 0


# --------------------------------------------------------------------------- parser


def build_parser() -> argparse.ArgumentParser:
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--debug", action="store_true", help="show the traceback on errors")
    # for the commands that build a project's morphs
    building = argparse.ArgumentParser(add_help=False)
    building.add_argument(
        "--mend-folds",
        action="store_true",
        help="mend the pleats too (triangles of W(1) folded against a neighbour; "
        'slower); the project\'s "mending": {"folds": true} does the same',
    )
    building.add_argument(
        "--correction",
        choices=sorted(CORRECTIONS),
        default=None,
        help="the forms of the correction the proposed trajectory may take: auto (the "
        "criterion chooses among additive, body and arap), or one of them; additive is "
        'the paper\'s. The project\'s "trajectory": {"correction": ...} does the same',
    )
    building.add_argument(
        "--no-cache",
        action="store_true",
        help="fit again even when the project's saved build (PROJECT.morphs.npz) is up "
        "to date, and do not save one",
    )
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Medically valid 3D morphing of human-embryo growth (Carnegie stages 13-23).",
        parents=[common],
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    parser.set_defaults(func=cmd_app)
    sub = parser.add_subparsers(
        title="commands (none: open the app on the bundled chain of stages 13 to 23)",
        metavar="COMMAND",
    )

    p = sub.add_parser(
        "open",
        parents=[common],
        help="open a project (or a chain of stages) in the app",
        description="Open PROJECT (*.evp.json) or a chain of stage projects (*.evc.json, "
        "one timeline across the stages) in the desktop app.",
    )
    p.add_argument("project", help=PROJECT_OR_CHAIN)
    p.set_defaults(func=cmd_open)

    p = sub.add_parser(
        "tour",
        parents=[common],
        help="a command-line tour of the bundled demo",
        description="Print the evaluate table of the bundled limb demo and write "
        "fig3.png and fig4.png.",
    )
    p.add_argument("--out", default="embryo-viewer-out", help="where the figures go")
    p.set_defaults(func=cmd_default)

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

    p = sub.add_parser(
        "video",
        parents=[common, building],
        help="a video of the morph or of a chain (mp4 or gif)",
        description="Render the morph of a project (t from 0 to 1) or a chain (every pair "
        "in turn) to an mp4 (H.264) or a GIF, with the stage, age and crown-rump length "
        "(chains) or t overlaid. The same frames on every run.",
    )
    p.add_argument("project", help=PROJECT_OR_CHAIN)
    p.add_argument("-o", "--output", default="morph.mp4", help="out.mp4 or out.gif")
    p.add_argument("--fps", type=int, default=25, help="frames per second (default 25)")
    p.add_argument("--seconds", type=float, default=6.0, help="length (default 6)")
    p.add_argument("--size", default="960x540", help="WxH in pixels (default 960x540)")
    p.add_argument("--method", choices=list(METHODS), default="proposed")
    p.add_argument("--compare", action="store_true", help="linear and proposed side by side")
    p.add_argument(
        "--true-size",
        action="store_true",
        help="one camera for the whole video: the embryo grows in the frame",
    )
    p.add_argument("--progress-lines", action="store_true", help=argparse.SUPPRESS)
    p.set_defaults(func=cmd_video)

    p = sub.add_parser(
        "morph",
        parents=[common, building],
        help="write the intermediate meshes as PLY",
        description="Write DIR/frame_0000.ply ... DIR/frame_{N:04d}.ply for "
        "t = k/N (binary PLY, the source's faces) and DIR/frames.json.",
    )
    p.add_argument("project", help="project file (*.evp.json)")
    p.add_argument("--method", choices=list(METHODS), default="proposed")
    p.add_argument("--steps", type=int, default=10, help="N: frames at t = k/N (default 10)")
    p.add_argument("--out", required=True, help="output directory")
    p.set_defaults(func=cmd_morph)

    p = sub.add_parser(
        "precompute",
        parents=[common],
        help="fit and save the morphs of a project or chain, for instant opening",
        description="Build the morphs of PROJECT (or of every pair of a chain) and save "
        "them beside it as NAME.morphs.npz (or in the user cache folder when that folder "
        "cannot be written); the app and the commands then read them instead of fitting, "
        "as long as nothing they depend on has changed. Up-to-date caches are kept.",
    )
    p.add_argument("project", help=PROJECT_OR_CHAIN)
    p.add_argument("--force", action="store_true", help="rebuild even the up-to-date ones")
    p.set_defaults(func=cmd_precompute)

    p = sub.add_parser(
        "check",
        parents=[common],
        help="read a project or chain and say what is wrong, without fitting",
        description="Read the meshes, landmarks and partitions of a project (or of every "
        "project of a chain, and check the chain's stages) as the app would; warnings on "
        "stderr, exit status 2 on the first error.",
    )
    p.add_argument("project", help=PROJECT_OR_CHAIN)
    p.set_defaults(func=cmd_check)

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

    p = sub.add_parser(
        "fig3",
        parents=[common],
        help="the paper's Fig. 3 (rotated rectangle)",
        description="Two equal rectangles, the target rotated: intermediates "
        "by linear interpolation and the proposed method, and the rate plot.",
    )
    p.add_argument("-o", "--output", default="fig3.png", help="PNG file (default fig3.png)")
    p.set_defaults(func=cmd_fig3)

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

    p = sub.add_parser(
        "demo",
        parents=[common],
        help="write the bundled Carnegie stage 13-23 series",
        description="Generate the synthetic stage 13-23 series: meshes (PLY), "
        "landmarks (JSON and 3D Slicer .mrk.json), partitions, the stage 18/23 "
        "upper-limb models, one project per consecutive stage pair, "
        "limb_18_23.evp.json and the chain file chain_13_23.evc.json. "
        "Synthetic models, not medical data.",
    )
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument(
        "--faces", type=int, default=30_000, help="triangles per whole-embryo mesh (default 30000)"
    )
    p.set_defaults(func=cmd_demo)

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
    p.set_defaults(func=cmd_strip)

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

    p = sub.add_parser(
        "fig6",
        parents=[common, building],
        help="the paper's Fig. 6 (t = 0, 0.4, 1)",
        description="Off-screen render of the proposed morph at t = 0, 0.4 and 1.",
    )
    p.add_argument("project", help="project file (*.evp.json)")
    p.add_argument("-o", "--output", default="fig6.png", help="PNG file (default fig6.png)")
    p.set_defaults(func=cmd_fig6)

    p = sub.add_parser(
        "demo-limb",
        parents=[common],
        help="write the synthetic same-connectivity limb project",
        description="Write source.ply, target.ply and limb.evp.json (synthetic "
        "model, not medical data).",
    )
    p.add_argument("--out", required=True, help="output directory")
    p.set_defaults(func=cmd_demo_limb)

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
    return parser


#: the arguments that name a file written, and those that name a folder written into
OUTPUT_FILES = ("output", "csv", "json", "markdown", "plot")
OUTPUT_DIRS = ("out",)


def _check_outputs(args: argparse.Namespace) -> None:
    """Every output the command names can be written (checked before any work)."""
    from embryo_viewer.io.outputs import check_output

    for name in OUTPUT_FILES + OUTPUT_DIRS:
        value = getattr(args, name, None)
        if isinstance(value, str) and value:
            check_output(Path(value), folder=name in OUTPUT_DIRS)


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        _check_outputs(args)
        return int(args.func(args))
    except InputError as exc:
        if args.debug:
            traceback.print_exc()
        print(f"{PROG}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader of our output went away (e.g. `| head`)
        try:
            sys.stdout = open(os.devnull, "w")  # noqa: SIM115
        except OSError:
            pass
        return 0
    except OSError as exc:  # writing an output: disk full, permissions, a name too long
        if args.debug:
            traceback.print_exc()
        where = exc.filename if exc.filename else "output"
        print(f"{PROG}: error: {where}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except Exception as exc:  # a bug: say so in one line unless --debug
        if args.debug:
            traceback.print_exc()
        else:
            print(
                f"{PROG}: internal error: {type(exc).__name__}: {exc} (run with --debug "
                "for the traceback)",
                file=sys.stderr,
            )
        return 1


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
