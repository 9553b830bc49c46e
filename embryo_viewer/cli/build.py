"""Commands that build a project's morphs and write or check them: ``morph``,
``precompute``, ``check``."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from embryo_viewer.cli.common import (
    PROG,
    PROJECT_OR_CHAIN,
    built_morphs,
    check_steps,
    fit_progress,
    open_project,
    progress_bar,
    projects_of,
)
from embryo_viewer.core.morph.morph import METHODS


def cmd_morph(args: argparse.Namespace) -> int:
    from embryo_viewer.io.frames import frames_folder
    from embryo_viewer.io.meshes import write_ply

    check_steps(args.steps)
    project = open_project(args.project, args)
    morph = built_morphs(project, [args.method], args)[args.method]
    out = Path(args.out)
    names = []
    with frames_folder(out) as tmp, progress_bar(args.steps + 1, "writing frames") as bar:
        for k in range(args.steps + 1):
            name = f"frame_{k:04d}.ply"
            write_ply(tmp / name, morph.evaluate(k / args.steps), project.source.F)
            names.append(name)
            bar.update()
        _write_index(tmp, args, morph, names)
    print(f"wrote {len(names)} frames ({args.method}) to {out}")
    return 0


def _write_index(tmp: Path, args: argparse.Namespace, morph: Any, names: list[str]) -> None:
    """The folder's ``frames.json``: the method, the times and names of the frames, the
    project and the fitted W'."""
    from embryo_viewer.io.atomic import atomic_write_text
    from embryo_viewer.io.frames import INDEX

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
    atomic_write_text(tmp / INDEX, json.dumps(info, indent=2) + "\n")


def cmd_precompute(args: argparse.Namespace) -> int:
    """Build and save the morphs of a project, or of every pair of a chain, so that the
    app and the other commands open them without fitting."""
    import time

    from embryo_viewer.builds import build_project
    from embryo_viewer.io.morph_cache import morph_key, read_cache, write_cache

    _, paths = projects_of(args.project)
    for k, path in enumerate(paths):
        project = open_project(str(path))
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
        with progress_bar(15, f"fitting {path.name}") as bar:
            built = build_project(project, progress=fit_progress(bar))
        written = write_cache(project, built, key)
        print(f"{where}: built in {time.perf_counter() - start:.1f} s, saved to {written}")
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    """Read a project or a chain (every project of it) as the app would, without
    fitting: mesh warnings on stderr, one summary line per project on stdout."""
    from embryo_viewer.io.partitions import check_ready

    chain, paths = projects_of(args.project)
    if chain is not None:
        print(f"{args.project}: a chain of {len(chain.stages)} stages")
    for path in paths:
        p = open_project(str(path))
        if p.partitions is not None:
            check_ready(p.source, p.target, p.partitions, p.path)
        pairs = len(p.landmark_arrays()[0])
        parts = (
            "no partitions"
            if p.partitions is None
            else (f"{len(set(p.partitions.source.tolist()))} partitions")
        )
        print(
            f"{path}: {p.source.n_faces:,} / {p.target.n_faces:,} faces, {pairs} landmark "
            f"pairs, {parts}: ready to fit"
            if pairs >= 4
            else f"{path}: {pairs} landmark pairs; the fit needs at least 4"
        )
    return 0


def add_morph(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``morph`` command's parser."""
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
    p.set_defaults(func=cmd_morph, frames_out=True)  # --out is a folder of frames


def add_precompute(
    sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser
) -> None:
    """The ``precompute`` command's parser."""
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


def add_check(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``check`` command's parser."""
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
