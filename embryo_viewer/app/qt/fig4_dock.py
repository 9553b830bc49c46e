"""The Fig. 4 dock: rates of the observed edges, linear and proposed, with a cursor at t."""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg
from matplotlib.figure import Figure
from PySide6.QtWidgets import QDockWidget, QWidget

from embryo_viewer.figures import common_ylim, edge_labels, observed_rates, plot_rates

__all__ = ["Fig4Dock"]


class Fig4Dock(QDockWidget):
    """Two rate plots (linear | proposed), drawn by the same code as `embryo-viewer fig4`."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__("Edge-length change rate (Fig. 4)", parent)
        self.figure = Figure(figsize=(8, 2.6), layout="constrained")
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.setWidget(self.canvas)
        self.rates: dict[str, np.ndarray] = {}
        self._cursors: list = []
        self._background = None
        self.pairs = np.zeros((0, 2), dtype=np.int64)
        # the cursor moves by blitting over a saved background: a full redraw per slider
        # step would cost about 100 ms
        self.canvas.mpl_connect("draw_event", self._save_background)

    def set_data(self, morphs: dict, pairs: np.ndarray, steps: int = 100) -> None:
        """Compute the rates of ``pairs`` under both morphs and redraw."""
        self.pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
        self.figure.clear()
        self._cursors = []
        if not morphs or len(self.pairs) == 0:
            self.canvas.draw_idle()
            return
        self.rates = {
            m: observed_rates(morphs[m], self.pairs, steps) for m in ("linear", "proposed")
        }
        ylim = common_ylim(*self.rates.values())
        labels = edge_labels(len(self.pairs))
        axes = self.figure.subplots(1, 2, sharey=True)
        for ax, method in zip(axes, ("linear", "proposed"), strict=True):
            plot_rates(ax, self.rates[method], labels, method, ylim, cursor=0.0)
            line = ax.lines[-1]
            line.set_animated(True)
            self._cursors.append(line)
        self.canvas.draw()

    def _save_background(self, _event: object = None) -> None:
        self._background = self.canvas.copy_from_bbox(self.figure.bbox)
        self._draw_cursors()

    def _draw_cursors(self) -> None:
        for line in self._cursors:
            line.axes.draw_artist(line)

    def set_cursor(self, t: float) -> None:
        steps = next(iter(self.rates.values())).shape[0] if self.rates else 100
        for line in self._cursors:
            line.set_xdata([t * steps, t * steps])
        if self._background is None:
            self.canvas.draw_idle()
            return
        self.canvas.restore_region(self._background)
        self._draw_cursors()
        self.canvas.blit(self.figure.bbox)
