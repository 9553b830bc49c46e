"""``export``: a project's morph, or a chain's pairs one after another, as a glTF 2.0
animation (morph targets) that a viewer, Blender or a web page plays."""

from __future__ import annotations

import argparse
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
    from embryo_viewer.gltf import (
        Part,
        chain_parts,
        check_suffix,
        check_tolerance,
        gltf_bytes,
        samples,
    )
    from embryo_viewer.io.atomic import atomic_write_bytes

    check_suffix(args.output)  # before any work
    check_tolerance(args.tolerance)
    chain, paths = projects_of(args.project)
    sampled, names, extras = [], [], []
    with progress_bar(len(paths), "sampling W(t)") as bar:
        for k, path in enumerate(paths):
            project = open_project(str(path), args)
            morph = built_morphs(project, [args.method], args)[args.method]
            diagonal = project.source.bbox_diagonal
            sampled.append(samples(morph.evaluate, project.source.F, diagonal, args.tolerance))
            names.append(path.name.removesuffix(".evp.json"))
            extras.append(_pair_extras(chain, k, args.method, sampled[-1].error))
            bar.update()
    if chain is None:
        parts = [Part(sampled[0], names[0], extras[0])]
        notice = {}
    else:
        parts = chain_parts(sampled, names, extras)
        notice = {"chain": str(chain.description)}
    data = gltf_bytes(parts, args.output, extras=notice)
    atomic_write_bytes(args.output, data)
    count = sum(len(s.t) for s in sampled)
    worst = max(s.error for s in sampled)
    print(
        f"wrote {args.output} ({len(parts)} morph{'s' if len(parts) > 1 else ''}, {count} "
        f"samples of W(t), chords within {worst:.2%} of the diagonal, {len(data) / 1e6:.1f} MB)"
    )
    return 0


def _pair_extras(chain: Any, k: int, method: str, error: float) -> dict[str, Any]:
    """What a pair's node says: the method, how close its chords are, and for a chain
    the stages with their ages and crown-rump lengths."""
    out: dict[str, Any] = {"method": method, "chord_error": error}
    if chain is not None:
        for side, stage in (("source", chain.stages[k]), ("target", chain.stages[k + 1])):
            out[side] = {
                "stage": stage.stage,
                "age_days": stage.age_days,
                "crown_rump_length_mm": stage.crl_mm,
            }
    return out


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
    p.add_argument("project", help=PROJECT_OR_CHAIN)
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
