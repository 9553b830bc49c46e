"""The whole-embryo cases the build benchmarks share: stage 18 -> 19 as bundled
(30,000 faces) and the same stages generated at 40,000 faces; a switch that runs a
build in this process (so that hooks set here see its jobs); and a build run in this
process with one function replaced by a hook, until the hook has what it needs."""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.morph.build import build_morphs
from embryo_viewer.io.project import load_project
from embryo_viewer.models.embryo import PARTITION_NAMES, generate_stage

SERIES = Path(__file__).resolve().parent.parent / "resources" / "embryo"


def whole_embryo_cases() -> dict[str, tuple[Any, ...]]:
    """By label, the arguments of ``build_morphs`` for stage 18 -> 19: (source, target,
    source landmarks, target landmarks, names, partitions)."""
    p = load_project(SERIES / "stage18_19.evp.json")
    src, dst = p.landmark_arrays()
    cases = {"30,000 faces (bundled)": (p.source, p.target, src, dst, p.paired_names, p.partitions)}
    a, b = generate_stage(18, faces=40_000), generate_stage(19, faces=40_000)
    names = sorted(set(a.landmarks) & set(b.landmarks))
    la = np.array([a.landmarks[n] for n in names])
    lb = np.array([b.landmarks[n] for n in names])
    spec = PartitionSpec(a.partitions, b.partitions, dict(PARTITION_NAMES))
    cases["40,000 faces"] = (a.mesh, b.mesh, la, lb, names, spec)
    return cases


def alternating_builds(
    variants: Sequence[tuple[str, Callable[[], None]]], runs: int
) -> Iterator[tuple[str, int, str, float, Any, dict[str, Any]]]:
    """Linear and proposed built on each case of :func:`whole_embryo_cases`, ``runs``
    times, each time once per variant (its switch called first, so that the variants
    alternate in this process): (case label, run, variant name, seconds, case, morphs)."""
    for label, case in whole_embryo_cases().items():
        for run in range(runs):
            for name, switch in variants:
                switch()
                t0 = time.perf_counter()
                morphs = build_morphs(*case[:5], ("linear", "proposed"), partitions=case[5])
                yield label, run, name, time.perf_counter() - t0, case, morphs


@contextmanager
def in_this_process() -> Iterator[None]:
    """Builds inside run every job in this process (``EMBRYO_VIEWER_WORKERS=1``)."""
    workers = os.environ.get("EMBRYO_VIEWER_WORKERS")
    os.environ["EMBRYO_VIEWER_WORKERS"] = "1"
    try:
        yield
    finally:
        if workers is None:
            del os.environ["EMBRYO_VIEWER_WORKERS"]
        else:
            os.environ["EMBRYO_VIEWER_WORKERS"] = workers


class Stop(Exception):
    """Raised by a hook of :func:`build_until_stopped` once it has what it needs."""


def build_until_stopped(
    case: tuple[Any, ...], module: Any, name: str, hook: Callable[..., Any]
) -> None:
    """Build ``case`` (from :func:`whole_embryo_cases`) in this process with
    ``module.name`` replaced by ``hook``, until the hook raises :class:`Stop` (or the
    build ends); ``module.name`` is put back."""
    original = getattr(module, name)
    setattr(module, name, hook)
    try:
        with in_this_process():
            build_morphs(*case[:5], partitions=case[5])
    except Stop:
        pass
    finally:
        setattr(module, name, original)


def first_call(
    case: tuple[Any, ...],
    module: Any,
    name: str,
    when: Callable[..., bool] = lambda *args: True,
) -> tuple[Any, ...]:
    """The arguments of the first call of ``module.name`` for which ``when(*args)``
    holds, in a build of ``case`` in this process (the calls before it run as usual;
    the build stops there)."""
    original = getattr(module, name)
    seen: list[tuple[Any, ...]] = []

    def hook(*args: Any) -> Any:
        if when(*args):
            seen.append(args)
            raise Stop
        return original(*args)

    build_until_stopped(case, module, name, hook)
    if not seen:
        raise RuntimeError(f"the build of the case made no such call of {name}")
    return seen[0]
