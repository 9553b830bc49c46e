"""Commands that open the desktop app (``open``, and no command at all) and the
command-line ``tour``."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any

from embryo_viewer import __version__
from embryo_viewer.cli.common import (
    PROG,
    PROJECT_OR_CHAIN,
    built_morphs,
    bundled_demo,
    default_project,
    open_project,
)
from embryo_viewer.cli.evaluate import cmd_evaluate
from embryo_viewer.errors import InputError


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
        from embryo_viewer.app.qt.run import run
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
    project = open_project(str(demo))
    morphs = built_morphs(project, ["linear", "proposed"], args)
    out.mkdir(parents=True, exist_ok=True)
    save_figure(fig3_figure(), out / "fig3.png")
    fig, _ = fig4_figure(project.source, morphs, project.observed_edges)
    save_figure(fig, out / "fig4.png")
    print(f"\nwrote {out / 'fig3.png'} and {out / 'fig4.png'}")
    return 0


def add_open(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``open`` command's parser."""
    p = sub.add_parser(
        "open",
        parents=[common],
        help="open a project (or a chain of stages) in the app",
        description="Open PROJECT (*.evp.json) or a chain of stage projects (*.evc.json, "
        "one timeline across the stages) in the desktop app.",
    )
    p.add_argument("project", help=PROJECT_OR_CHAIN)
    p.set_defaults(func=cmd_open)


def add_tour(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``tour`` command's parser."""
    p = sub.add_parser(
        "tour",
        parents=[common],
        help="a command-line tour of the bundled demo",
        description="Print the evaluate table of the bundled limb demo and write "
        "fig3.png and fig4.png.",
    )
    p.add_argument("--out", default="embryo-viewer-out", help="where the figures go")
    p.set_defaults(func=cmd_default)
