"""The ``video`` command: a morph or a chain to mp4 or GIF."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from embryo_viewer.cli.common import (
    PROJECT_OR_CHAIN,
    built_morphs,
    open_project,
    parse_size,
    progress_bar,
    projects_of,
)
from embryo_viewer.core.morph.morph import METHODS
from embryo_viewer.errors import InputError


def cmd_video(args: argparse.Namespace) -> int:
    """Asked to stop (SIGTERM: the app's Cancel), the command unwinds
    (:func:`embryo_viewer.cli.parser.main`), so that the unfinished file is removed."""
    from embryo_viewer.video import check_video_output, clip_of, write_video

    size = parse_size(args.size)
    check_video_output(args.output, size)
    if not (1 <= args.fps <= 120):
        raise InputError(f"--fps must be between 1 and 120, got {args.fps}")
    if not (0.1 <= args.seconds <= 600):
        raise InputError(f"--seconds must be between 0.1 and 600, got {args.seconds:g}")
    methods = ["linear", "proposed"] if args.compare else [args.method]
    chain, paths = projects_of(args.project)
    pairs = []
    for k, path in enumerate(paths):
        project = open_project(str(path), args)
        if len(paths) > 1:
            print(f"pair {k + 1} of {len(paths)}: {path.name}", file=sys.stderr)
        pairs.append((project, built_morphs(project, methods, args)))
    clip, view = clip_of(pairs, chain, args.true_size)

    def lines(done: int, total: int) -> None:  # for the app, which runs this command
        print(f"progress {done} {total}", flush=True)

    with progress_bar(round(args.fps * args.seconds), "frames") as bar:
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


def add_video(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``video`` command's parser."""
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
