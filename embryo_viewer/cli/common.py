"""What the commands share: the program's name, the bundled resources, progress bars,
opening a project with the building options and reading or building its morphs."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from embryo_viewer.core.morph.morph import Morph
from embryo_viewer.core.morph.trajectory import CORRECTIONS
from embryo_viewer.errors import InputError

PROG = "embryo-viewer"


#: the help of a command's argument that takes a project or a chain
PROJECT_OR_CHAIN = "project file (*.evp.json) or chain file (*.evc.json)"


#: bounds on what the command line accepts (beyond them: a mistake, or days of work)
MAX_STEPS = 10_000


SIZE_RANGE = (16, 8192)


def _bundled(relative: str) -> Path | None:
    """``resources/<relative>`` of the source tree, or of an installed package; None
    when neither has it."""
    here = Path(__file__).resolve().parent  # embryo_viewer/cli
    for base in (here.parent.parent / "resources", here.parent / "resources"):
        if (base / relative).exists():
            return base / relative
    return None


def bundled_demo() -> Path:
    """The bundled same-connectivity limb project (resources/demo/limb)."""
    found = _bundled("demo/limb/limb.evp.json")
    if found is None:
        raise InputError(
            "the bundled demo (resources/demo/limb) is missing; run "
            f"'{PROG} demo-limb --out resources/demo/limb' from the source tree"
        )
    return found


def bundled_series() -> Path:
    """The bundled Carnegie-stage series (resources/embryo)."""
    found = _bundled("embryo/models.json")
    if found is None:
        raise InputError(
            f"the bundled series (resources/embryo) is missing; run '{PROG} demo --out "
            "resources/embryo' from the source tree"
        )
    return found.parent


def default_project() -> Path:
    """What the app opens by default: the bundled chain of stages 13 -> 23 (its pairs
    read from their saved builds, scrubbable at once)."""
    return bundled_series() / "chain_13_23.evc.json"


@contextmanager
def progress_bar(total: int, desc: str):  # type: ignore[no-untyped-def]
    from tqdm import tqdm

    bar = tqdm(total=total, desc=desc, unit="step", leave=False, disable=None, file=sys.stderr)
    try:
        yield bar
    finally:
        bar.close()


def fit_progress(bar: Any) -> Callable[[int, int, str], None]:
    def cb(done: int, total: int, name: str) -> None:
        bar.total = total
        bar.n = done
        bar.set_postfix_str(name, refresh=False)
        bar.refresh()

    return cb


def open_project(path: str, args: argparse.Namespace | None = None):  # type: ignore[no-untyped-def]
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


def built_morphs(
    project: Any, methods: Sequence[str], args: argparse.Namespace | None = None
) -> dict[str, Morph]:
    """The morphs of ``project``: from its cache when nothing changed since it was
    built (unless ``--no-cache``), else built with a progress bar and saved."""
    from embryo_viewer.builds import cached_morphs

    use_cache = not getattr(args, "no_cache", False)
    with progress_bar(15, "fitting W'") as bar:
        built = cached_morphs(project, methods, fit_progress(bar), use_cache=use_cache)
    if built.note:
        print(f"{PROG}: note: {built.note}", file=sys.stderr)
    return built.morphs


def check_steps(steps: int) -> None:
    if not 1 <= steps <= MAX_STEPS:
        raise InputError(f"--steps must be between 1 and {MAX_STEPS:,}, got {steps}")


def parse_size(text: str) -> tuple[int, int]:
    """``WxH`` -> (w, h), each within :data:`SIZE_RANGE`."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError as exc:
        raise InputError(f"--size must be WxH (e.g. 1200x500), got {text!r}") from exc
    lo, hi = SIZE_RANGE
    if not (lo <= w <= hi and lo <= h <= hi):
        raise InputError(f"--size: width and height must be between {lo} and {hi}, got {w}x{h}")
    return w, h


def projects_of(path: str) -> tuple[Any, list[Path]]:
    """A chain file's chain and projects, or (None, [the project file])."""
    from embryo_viewer.io.chain import load_chain

    if str(path).endswith(".evc.json"):
        chain = load_chain(path)
        return chain, list(chain.projects)
    return None, [Path(path)]


def parent_parsers() -> tuple[argparse.ArgumentParser, argparse.ArgumentParser]:
    """The options every command takes (``--debug``), and those of the commands that
    build a project's morphs."""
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
    return common, building
