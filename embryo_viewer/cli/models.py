"""Commands that write the bundled synthetic models: ``demo`` (the stage 13-23
series) and ``demo-limb``."""

from __future__ import annotations

import argparse
from typing import Any

from embryo_viewer.cli.common import (
    fit_progress,
    progress_bar,
)
from embryo_viewer.errors import InputError


def cmd_demo(args: argparse.Namespace) -> int:
    from embryo_viewer.models.series import write_series

    if not 2_000 <= args.faces <= 500_000:
        raise InputError(f"--faces must be between 2000 and 500000, got {args.faces}")
    with progress_bar(13, "generating models") as bar:
        index = write_series(args.out, faces=args.faces, progress=fit_progress(bar))
    print(f"wrote the stage 13-23 series to {index.parent} (synthetic models, not medical data)")
    return 0


def cmd_demo_limb(args: argparse.Namespace) -> int:
    from embryo_viewer.models.limb_demo import write_limb_demo

    path = write_limb_demo(args.out)
    print(f"wrote {path} (synthetic model, not medical data)")
    return 0


def add_demo(sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser) -> None:
    """The ``demo`` command's parser."""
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


def add_demo_limb(
    sub: Any, common: argparse.ArgumentParser, building: argparse.ArgumentParser
) -> None:
    """The ``demo-limb`` command's parser."""
    p = sub.add_parser(
        "demo-limb",
        parents=[common],
        help="write the synthetic same-connectivity limb project",
        description="Write source.ply, target.ply and limb.evp.json (synthetic "
        "model, not medical data).",
    )
    p.add_argument("--out", required=True, help="output directory")
    p.set_defaults(func=cmd_demo_limb)
