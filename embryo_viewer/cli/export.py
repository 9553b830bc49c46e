"""``export``: a project's morph, or a chain's pairs one after another, as a glTF 2.0
animation (morph targets) that a viewer, Blender or a web page plays, or as a one-file
offline web player (``.html``) that a student opens in a browser."""

from __future__ import annotations

import argparse
import time
from typing import Any

from embryo_viewer.cli.common import (
    PROJECT_OR_CHAIN,
    built_morphs,
    open_project,
    progress_bar,
    projects_of,
)
from embryo_viewer.core.morph.morph import METHODS


def cmd_export(args: argparse.Namespace) -> int:
    from embryo_viewer.share.export import Export

    chain, paths = projects_of(args.project)
    methods = ["proposed", "linear"] if args.compare else [args.method]
    job = Export(chain, methods, args.tolerance, args.true_size)
    suffix = job.check(args.output)  # before any work
    started = time.perf_counter()
    with progress_bar(len(paths), "sampling W(t)") as bar:
        for k, path in enumerate(paths):
            project = open_project(str(path), args)
            morphs = built_morphs(project, methods, args)
            job.add_pair(k, path, project, morphs)
            bar.update()
            if args.progress_lines:  # for the app, which runs this command
                print(f"progress {k + 1} {len(paths)}", flush=True)
    data = job.write(args.output, suffix)
    print(
        f"wrote {args.output} ({job.summary()}, {len(data) / 1e6:.1f} MB, "
        f"{time.perf_counter() - started:.1f} s)"
    )
    return 0


def add_export(
    sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser
) -> None:
    """The ``export`` command's parser."""
    p = sub.add_parser(
        "export",
        parents=[common, building],
        help="the morph as a glTF 2.0 animation (.glb, .gltf) or a one-file web player (.html)",
        description="Sample W(t) so that the straight blends between samples stay within "
        "the tolerance of it, and write the samples as morph targets with an animation "
        "of their weights (LINEAR), normals per target, float32, the landmarks as nodes "
        "that follow their vertex, and one camera framing all. A chain's pairs play one "
        "after another on one clock. An .html file is a self-contained offline player "
        "of that animation (three.js inlined), with a t or stage slider.",
    )
    p.add_argument("project", help=PROJECT_OR_CHAIN)
    p.add_argument("-o", "--output", default="morph.glb", help="out.glb, out.gltf or out.html")
    p.add_argument("--method", choices=list(METHODS), default="proposed")
    p.add_argument(
        "--compare",
        action="store_true",
        help="linear and proposed side by side (the player switches between them)",
    )
    p.add_argument(
        "--true-size",
        action="store_true",
        help="a chain's stages at their crown-rump lengths, in metres (glTF's unit)",
    )
    p.add_argument(
        "--tolerance",
        type=float,
        default=2e-3,
        help="how far the chords between samples may stray from W(t), over the diagonal "
        "(default 0.002; smaller: more samples, a larger file)",
    )
    p.add_argument("--progress-lines", action="store_true", help=argparse.SUPPRESS)
    p.set_defaults(func=cmd_export)
