"""``export``: a project's morph as a glTF 2.0 animation (morph targets) a viewer,
Blender or a web page plays."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from embryo_viewer.cli.common import built_morphs, open_project
from embryo_viewer.core.morph.morph import METHODS
from embryo_viewer.errors import InputError


def cmd_export(args: argparse.Namespace) -> int:
    from embryo_viewer.gltf import gltf_bytes, samples
    from embryo_viewer.io.atomic import atomic_write_bytes

    if not args.output.lower().endswith((".glb", ".gltf")):
        raise InputError(f"{args.output}: the 3D animation is written as .glb or .gltf")
    if not (np.isfinite(args.tolerance) and args.tolerance > 0):
        raise InputError(f"--tolerance must be a positive number, got {args.tolerance:g}")
    project = open_project(args.project, args)
    morph = built_morphs(project, [args.method], args)[args.method]
    diagonal = project.source.bbox_diagonal
    sampled = samples(morph.evaluate, project.source.F, diagonal, args.tolerance)
    extras = {"method": args.method, "t": sampled.t.tolist(), "chord_error": sampled.error}
    data = gltf_bytes(sampled, args.output, name=project.path.stem if project.path else "morph",
                      extras=extras)
    atomic_write_bytes(args.output, data)
    print(
        f"wrote {args.output} ({len(sampled.t)} samples of W(t), chords within "
        f"{sampled.error:.2%} of the diagonal, {len(data) / 1e6:.1f} MB)"
    )
    return 0


def add_export(
    sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser
) -> None:
    """The ``export`` command's parser."""
    p = sub.add_parser(
        "export",
        parents=[common, building],
        help="the morph as a glTF 2.0 animation (.glb or .gltf)",
        description="Sample W(t) so that the straight blends between samples stay within "
        "the tolerance of it, and write the samples as morph targets with an animation "
        "of their weights (LINEAR), normals per target, float32.",
    )
    p.add_argument("project", help="project file (*.evp.json)")
    p.add_argument("-o", "--output", default="morph.glb", help="out.glb or out.gltf")
    p.add_argument("--method", choices=list(METHODS), default="proposed")
    p.add_argument(
        "--tolerance",
        type=float,
        default=2e-3,
        help="how far the chords between samples may stray from W(t), over the diagonal "
        "(default 0.002; smaller: more samples, a larger file)",
    )
    p.set_defaults(func=cmd_export)
