"""The ``embryo-viewer`` parser and entry point: every command's parser comes from its
group's module, in the order of ``--help``."""

from __future__ import annotations

import argparse
import os
import signal
import sys
import threading
import traceback
from collections.abc import Sequence
from pathlib import Path
from types import ModuleType

from embryo_viewer import __version__
from embryo_viewer.cli import app, build, evaluate, export, figures, models, video
from embryo_viewer.cli.common import PROG, parent_parsers
from embryo_viewer.errors import InputError, one_line

#: the modules of the command groups, by name
GROUPS: dict[str, ModuleType] = {
    "app": app,
    "build": build,
    "evaluate": evaluate,
    "export": export,
    "figures": figures,
    "models": models,
    "video": video,
}
#: the commands in the order of ``--help``, with the module of their group
ORDER = [
    ("open", "app"),
    ("tour", "app"),
    ("screenshot", "figures"),
    ("video", "video"),
    ("export", "export"),
    ("morph", "build"),
    ("precompute", "build"),
    ("check", "build"),
    ("evaluate", "evaluate"),
    ("fig3", "figures"),
    ("fig4", "figures"),
    ("demo", "models"),
    ("fig2", "figures"),
    ("strip", "figures"),
    ("fig5", "figures"),
    ("fig6", "figures"),
    ("demo-limb", "models"),
    ("validate", "evaluate"),
]


#: the arguments that name a file written, and those that name a folder written into
OUTPUT_FILES = ("output", "csv", "json", "markdown", "plot")
OUTPUT_DIRS = ("out",)
#: the arguments that name what a command reads (a project, a chain, a series folder)
INPUTS = ("project", "dir")


def build_parser() -> argparse.ArgumentParser:
    """The whole command line: every command of :data:`ORDER` with its options."""
    common, building = parent_parsers()
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Medically valid 3D morphing of human-embryo growth (Carnegie stages 13-23).",
        parents=[common],
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    parser.set_defaults(func=app.cmd_app)
    sub = parser.add_subparsers(
        title="commands (none: open the app on the bundled chain of stages 13 to 23)",
        metavar="COMMAND",
    )
    for command, module in ORDER:
        getattr(GROUPS[module], "add_" + command.replace("-", "_"))(sub, common, building)
    return parser


def _check_outputs(args: argparse.Namespace) -> None:
    """Every output the command names can be written, none of them is one of its inputs
    or another of its outputs (checked before any work: :mod:`embryo_viewer.io.outputs`)."""
    from embryo_viewer.io.frames import check_folder
    from embryo_viewer.io.outputs import check_outputs, inputs_of

    outputs = [
        (Path(value), name in OUTPUT_DIRS)
        for name in OUTPUT_FILES + OUTPUT_DIRS
        if isinstance(value := getattr(args, name, None), str) and value
    ]
    if not outputs:
        return
    named = [getattr(args, name, None) for name in INPUTS]
    check_outputs(outputs, inputs_of(p for p in named if isinstance(p, str) and p))
    if getattr(args, "frames_out", False):  # a folder of frames: new, empty, or an earlier run's
        for path, folder in outputs:
            if folder:
                check_folder(path)


def _check_text(args: argparse.Namespace) -> None:
    """No argument holds a NUL byte (no path or name can)."""
    for name, value in vars(args).items():
        values = value if isinstance(value, list) else [value]
        if any(isinstance(v, str) and "\0" in v for v in values):
            option = name.replace("_", "-")
            raise InputError(f"{option}: a NUL byte in an argument (no path or name holds one)")


def _exit_on_sigterm(signum: int, frame: object) -> None:
    """SIGTERM ends the command as Ctrl-C does: what it was writing is removed."""
    raise SystemExit(128 + signum)


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    batch = getattr(args.func, "__module__", "") != app.__name__  # the app has its own
    if batch and threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _exit_on_sigterm)
    try:
        _check_text(args)
        _check_outputs(args)
        return int(args.func(args))
    except InputError as exc:
        if args.debug:
            traceback.print_exc()
        print(f"{PROG}: error: {one_line(str(exc))}", file=sys.stderr)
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
        print(f"{PROG}: error: {one_line(f'{where}: {exc.strerror or exc}')}", file=sys.stderr)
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
