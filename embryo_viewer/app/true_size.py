"""True size: a chain shown with each stage at its crown-rump length, in one camera.

Each stage's scale (mm per model unit, :meth:`~embryo_viewer.io.chain.Chain.mm_per_unit`)
makes its greatest extent its CRL; along a pair it goes linearly from one stage's to
the next, as the label's length does. Every pane looks at the whole chain (every pair
read, at true size) along the current direction, so no stage boundary moves the
camera; the intermediate pane has a millimetre scale bar and the stage label.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from embryo_viewer.app.main_window import MainWindow
    from embryo_viewer.io.chain import Chain
    from embryo_viewer.io.project import Project

__all__ = ["TrueSize"]


class TrueSize:
    """The window's true-size mode (*View → True size*, for chains).

    Attributes:
        extents: each stage's greatest extent (model units), known once one of its
            pairs is read (None before).
    """

    def __init__(self, window: MainWindow) -> None:
        self.window = window
        self.extents: list[float | None] = []

    def start(self, chain: Chain) -> None:
        """A chain opened: its stages' extents to come, the mode available."""
        self.extents = [None] * len(chain.stages)
        self.window.true_size_action.setEnabled(True)

    def pair_read(self, k: int, project: Project) -> None:
        """Pair ``k`` read: the extents of its two stages."""
        self.extents[k] = float(np.ptp(project.source.V, axis=0).max())
        self.extents[k + 1] = float(np.ptp(project.target.V, axis=0).max())

    @property
    def on(self) -> bool:
        """The chain shown at true size."""
        w = self.window
        return w.chain is not None and w.true_size_action.isChecked()

    def scales(self) -> tuple[float, float, float]:
        """Source, intermediate and target panes' scales, mm per model unit under true
        size (1 otherwise): the pair's stages' and, in between, as the label's CRL."""
        w = self.window
        if not self.on or w.chain_index < 0:
            return 1.0, 1.0, 1.0
        assert w.chain is not None
        mm = w.chain.mm_per_unit(self.extents)
        k, t = w.chain_index, w.state.t
        a, b = mm[k], mm[k + 1]
        if a is None or b is None:
            return 1.0, 1.0, 1.0
        return a, (1.0 - t) * a + t * b, b

    def apply(self) -> None:
        """The panes drawn at their scales (the source pane shows W(t) in compare mode)."""
        w = self.window
        a, mid, b = self.scales()
        w.panes["source"].set_scale(mid if w.compare_box.isChecked() else a)
        w.panes["intermediate"].set_scale(mid)
        w.panes["target"].set_scale(b)

    def frame(self) -> None:
        """Every pane looks at the whole chain along the current direction."""
        w = self.window
        assert w.chain is not None
        mm = w.chain.mm_per_unit(self.extents)
        boxes = []
        for k, (p, _) in w.chain_pairs.items():
            for mesh, scale in ((p.source, mm[k]), (p.target, mm[k + 1])):
                if scale is not None:
                    boxes.append(mesh.V.min(axis=0) * scale)
                    boxes.append(mesh.V.max(axis=0) * scale)
        if not boxes:
            return
        lo, hi = np.min(boxes, axis=0), np.max(boxes, axis=0)
        bounds = (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
        for pane in w.panes.values():
            pane.plotter.reset_camera(bounds=bounds, render=False)
            pane.request_render()

    def toggled(self, on: bool) -> None:
        """The mode turned on (scale bar, scales, one camera) or off (per-pane framing)."""
        w = self.window
        w.panes["intermediate"].show_scale_bar("mm" if on and w.chain else None)
        self.apply()
        if on and w.chain is not None:
            self.frame()
        else:
            for pane in w.panes.values():
                pane.set_caption(None)
            w.reset_view()
        w._show_landmarks()
        w._refresh_labels()
