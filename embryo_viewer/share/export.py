"""One export of a project or a chain, pair by pair: sampled, laid out, written.

:class:`Export` gathers each pair's morphs (:meth:`Export.add_pair`, as the command line
or the app's worker builds them) and writes the whole as ``.glb``, ``.gltf`` or a
one-file web player ``.html`` (:meth:`Export.write`), whole or not at all.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from embryo_viewer.errors import InputError
from embryo_viewer.share.gltf import check_suffix, gltf_bytes
from embryo_viewer.share.sampling import TOLERANCE, check_tolerance, samples
from embryo_viewer.share.scene import DURATION, Part, camera_for, on_clock, side_by_side

__all__ = ["SYNTHETIC_NOTE", "Export"]

#: what the player says over the bundled (synthetic) series
SYNTHETIC_NOTE = "synthetic models — not medical data"


def _stage(stage: Any) -> dict[str, Any]:
    return {
        "stage": stage.stage,
        "age_days": stage.age_days,
        "crown_rump_length_mm": stage.crl_mm,
    }


class Export:
    """An export in the making.

    ``chain``: the chain whose pairs these are (None: one project); ``methods``: the
    methods exported (two stand side by side); ``tolerance``: of the chords, over each
    pair's diagonal; ``true_size``: each stage at its crown-rump length, in metres.
    """

    def __init__(
        self,
        chain: Any,
        methods: Sequence[str],
        tolerance: float = TOLERANCE,
        true_size: bool = False,
    ) -> None:
        self.chain, self.methods = chain, list(methods)
        self.tolerance, self.true_size = tolerance, true_size
        self.parts: list[Part] = []
        self.names: list[str] = []
        self.extents: dict[int, float] = {}
        self.descriptions: list[str] = []

    def check(self, output: str | os.PathLike[str]) -> str:
        """The suffix of ``output`` (``.glb``, ``.gltf`` or ``.html``); InputError when
        the export cannot be made as asked (before any work): another suffix, a
        tolerance that is not a positive number, true size without a chain's CRLs."""
        suffix = check_suffix(output, more=(".html",))
        check_tolerance(self.tolerance)
        if not self.true_size:
            return suffix
        if self.chain is None:
            raise InputError("--true-size needs a chain (its stages' crown-rump lengths)")
        for stage in self.chain.stages:
            if stage.crl_mm is None:
                raise InputError(
                    f"{self.chain.path}: stage {stage.stage} has no crown_rump_length_mm, "
                    "which --true-size needs"
                )
        return suffix

    def add_pair(self, k: int, path: Path, project: Any, morphs: Mapping[str, Any]) -> None:
        """Pair ``k`` (its project file ``path``, the project, its built morphs by method)
        sampled for every method."""
        from scipy.spatial import cKDTree

        name = Path(path).name.removesuffix(".evp.json")
        points, idx = project.side_points("source")
        vertices = cKDTree(project.source.V).query(points)[1] if len(points) else []
        landmarks = tuple(
            (project.landmarks[i].name, int(v)) for i, v in zip(idx, vertices, strict=True)
        )
        diagonal = project.source.bbox_diagonal
        for method in self.methods:
            sampled = samples(morphs[method].evaluate, project.source.F, diagonal, self.tolerance)
            extras: dict[str, Any] = {"pair": k, "chord_error": sampled.error}
            if self.chain is not None:
                extras["source"] = _stage(self.chain.stages[k])
                extras["target"] = _stage(self.chain.stages[k + 1])
            self.parts.append(Part(sampled, name, method, extras, landmarks=landmarks))
        self.names.append(name)
        self.extents[k] = project.source.greatest_extent
        self.extents[k + 1] = project.target.greatest_extent
        text = project.extra.get("description", "")  # the project file's own words
        self.descriptions.append(text if isinstance(text, str) else "")

    def _scaled(self, parts: list[Part]) -> list[Part]:
        """Each part at its stages' true sizes (metres), linear along t."""
        from dataclasses import replace

        extents = [self.extents.get(k) for k in range(len(self.chain.stages))]
        mm = self.chain.mm_per_unit(extents)
        out = []
        for part in parts:
            k = part.extras["pair"]
            out.append(replace(part, scale=(mm[k] / 1000.0, mm[k + 1] / 1000.0)))
        return out

    def laid_out(self) -> tuple[list[Part], Any]:
        """The parts on the clock, at their sizes and places, and the camera."""
        parts = on_clock(self.parts, len(self.names))
        if self.true_size:
            parts = self._scaled(parts)
        view = up = None
        if len(self.methods) > 1:
            parts, view, up = side_by_side(parts, self.methods)
        return parts, camera_for(parts, view, up)

    def extras(self) -> dict[str, Any]:
        """What a player reads of the file (``asset.extras["embryo_viewer"]``)."""
        description = (
            str(self.chain.description) if self.chain is not None else self.descriptions[0]
        )
        synthetic = "synthetic" in description.lower() or "not medical data" in description
        return {
            "kind": "pair" if self.chain is None else "chain",
            "title": self.chain.path.name.removesuffix(".evc.json")
            if self.chain is not None
            else self.names[0],
            "description": description,
            "notice": SYNTHETIC_NOTE if synthetic else "",
            "duration": DURATION,
            "pairs": self.names,
            "methods": self.methods,
            "stages": [] if self.chain is None else [_stage(s) for s in self.chain.stages],
            "units": "m" if self.true_size else "model units",
        }

    def summary(self) -> str:
        """One line of what was sampled: morphs, samples, the worst chord."""
        count = sum(len(p.sampled.t) for p in self.parts)
        worst = max(p.sampled.error for p in self.parts)
        n = len(self.parts)
        return (
            f"{n} morph{'s' if n > 1 else ''}, {count} samples of W(t), chords within "
            f"{worst:.2%} of the diagonal"
        )

    def data(self, suffix: str) -> bytes:
        """The file's bytes for ``suffix`` (``.glb``, ``.gltf`` or ``.html``)."""
        parts, camera = self.laid_out()
        if suffix != ".html":
            return gltf_bytes(parts, camera, suffix, self.extras())
        from embryo_viewer.share.player import player_html

        extras = self.extras()
        return player_html(gltf_bytes(parts, camera, ".glb", extras), extras)

    def write(self, path: str | os.PathLike[str], suffix: str) -> bytes:
        """Write the file at ``path`` atomically; its bytes."""
        from embryo_viewer.io.atomic import atomic_write_bytes

        data = self.data(suffix)
        atomic_write_bytes(path, data)
        return data
