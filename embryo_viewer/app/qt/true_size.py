"""True size: a chain shown with each stage at its crown-rump length, in one camera.

Each stage's scale (mm per model unit, :meth:`~embryo_viewer.io.chain.Chain.mm_per_unit`)
makes its greatest extent its CRL; along a pair it goes linearly from one stage's to
the next, as the label's length does. Every pane looks at the whole chain (every pair
read, at true size) along the current direction, so no stage boundary moves the
camera; the intermediate pane has a millimetre scale bar and the stage label.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np
from PySide6.QtGui import QAction

from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.qt.panes import MeshPane
from embryo_viewer.io.chain import Chain
from embryo_viewer.io.project import Project

__all__ = ["TrueSize"]


class Chains(Protocol):
    """What the mode reads of the chain open
    (:class:`~embryo_viewer.app.qt.chain_mode.ChainMode`)."""

    chain: Chain | None
    index: int
    pairs: dict[int, tuple[Project, dict]]


class TrueSize:
    """The window's true-size mode (*View → True size*, for chains).

    Attributes:
        extents: each stage's greatest extent (model units), known once one of its
            pairs is read (None before).
    """

    def __init__(
        self,
        action: QAction,
        panes: dict[str, MeshPane],
        state: AppState,
        reset_view: Callable[[], None],
        refresh: Callable[[], None],
    ) -> None:
        """``action``: *View → True size*; ``reset_view`` frames the panes one by one
        (the mode off); ``refresh`` redraws the landmarks and labels, which the mode
        changes. ``chains`` is set once the chain mode exists."""
        self.action, self.panes, self.state = action, panes, state
        self.reset_view, self.refresh = reset_view, refresh
        self.chains: Chains | None = None
        self.extents: list[float | None] = []
        action.setEnabled(False)
        action.toggled.connect(self.toggled)

    def start(self, chain: Chain) -> None:
        """A chain opened: its stages' extents to come, the mode available."""
        self.extents = [None] * len(chain.stages)
        self.action.setEnabled(True)

    def stop(self) -> None:
        """The chain closed: back to per-pane framing, the mode unavailable."""
        self.action.setChecked(False)
        self.action.setEnabled(False)

    def pair_read(self, k: int, project: Project) -> None:
        """Pair ``k`` read: the extents of its two stages."""
        self.extents[k] = project.source.greatest_extent
        self.extents[k + 1] = project.target.greatest_extent

    @property
    def on(self) -> bool:
        """The chain shown at true size."""
        return self.chains is not None and self.chains.chain is not None and self.action.isChecked()

    def scales(self) -> tuple[float, float, float]:
        """Source, intermediate and target panes' scales, mm per model unit under true
        size (1 otherwise): the pair's stages' and, in between, as the label's CRL."""
        c = self.chains
        if c is None or c.chain is None or not self.on or c.index < 0:
            return 1.0, 1.0, 1.0
        mm = c.chain.mm_per_unit(self.extents)
        k, t = c.index, self.state.t
        a, b = mm[k], mm[k + 1]
        if a is None or b is None:
            return 1.0, 1.0, 1.0
        return a, (1.0 - t) * a + t * b, b

    def apply(self) -> None:
        """The panes drawn at their scales (the source pane shows W(t) in compare mode)."""
        a, mid, b = self.scales()
        self.panes["source"].set_scale(mid if self.state.view.compare else a)
        self.panes["intermediate"].set_scale(mid)
        self.panes["target"].set_scale(b)

    def frame(self) -> None:
        """Every pane looks at the whole chain along the current direction."""
        c = self.chains
        assert c is not None and c.chain is not None
        mm = c.chain.mm_per_unit(self.extents)
        boxes = []
        for k, (p, _) in c.pairs.items():
            for mesh, scale in ((p.source, mm[k]), (p.target, mm[k + 1])):
                if scale is not None:
                    boxes.append(mesh.V.min(axis=0) * scale)
                    boxes.append(mesh.V.max(axis=0) * scale)
        if not boxes:
            return
        lo, hi = np.min(boxes, axis=0), np.max(boxes, axis=0)
        bounds = (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
        for pane in self.panes.values():
            pane.plotter.reset_camera(bounds=bounds, render=False)
            pane.request_render()

    def toggled(self, on: bool) -> None:
        """The mode turned on (scale bar, scales, one camera) or off (per-pane framing)."""
        chain = None if self.chains is None else self.chains.chain
        self.panes["intermediate"].show_scale_bar("mm" if on and chain else None)
        self.apply()
        if on and chain is not None:
            self.frame()
        else:
            for pane in self.panes.values():
                pane.set_caption(None)
            self.reset_view()
        self.refresh()
