"""The t-slider and playback: what a move of the slider, a drag and *Play* do.

A drag's values coalesce (only the latest is drawn, once the window has drawn the one
before); the numbers that follow t (t box, titles, stage label) and the Fig. 4 cursor
are repainted 5 times a second while dragging and exactly on release. A large mesh is
dragged as its stand-in.
"""

from __future__ import annotations

from typing import Protocol

from PySide6.QtCore import QObject, QTimer

from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.qt.chain_mode import ChainMode
from embryo_viewer.app.qt.fig4_dock import Fig4Dock
from embryo_viewer.app.qt.panes import MeshPane
from embryo_viewer.app.qt.timeline_bar import SLIDER_STEPS, TimelineBar

__all__ = ["Playback"]

#: playback: frames per second, and seconds per pair (or per t from 0 to 1) at 1x
FRAME_MS = 33
SECONDS_PER_PAIR = 4.0


class Shown(Protocol):
    """What playback redraws (the window)."""

    panes: dict[str, MeshPane]
    fig4: Fig4Dock

    def refresh_intermediate(self) -> None: ...

    def refresh_labels(self) -> None: ...


class Playback(QObject):
    """Connects the timeline bar to the document's t (or the chain's time)."""

    def __init__(self, state: AppState, bar: TimelineBar, chains: ChainMode, shown: Shown) -> None:
        super().__init__(bar)
        self.state, self.bar, self.chains, self.shown = state, bar, chains, shown
        self._value: int | None = None
        self._coalesce = self._timer(0, self._apply)
        # while the slider is dragged the numbers follow a few times a second: each
        # repaint of the window costs as much as the pane's render
        self._labels = self._timer(200, self._drag_tick)
        self._cursor = self._timer(100, lambda: shown.fig4.set_cursor(state.t))
        self._play = QTimer(self)
        self._play.setInterval(FRAME_MS)
        self._play.timeout.connect(self._tick)
        bar.slider.valueChanged.connect(self._on_slider)
        bar.slider.sliderPressed.connect(self._drag_started)
        bar.slider.sliderReleased.connect(self._drag_ended)
        bar.play_button.toggled.connect(self._toggle_play)
        bar.t_box.valueChanged.connect(state.set_t)
        state.t_changed.connect(self.on_t)

    def _timer(self, ms: int, slot) -> QTimer:  # type: ignore[no-untyped-def]
        timer = QTimer(self)
        timer.setSingleShot(True)
        timer.setInterval(ms)
        timer.timeout.connect(slot)
        return timer

    def _on_slider(self, value: int) -> None:
        """A new slider value. While the slider is dragged the values coalesce: the
        latest is shown once the window has drawn the one before (none queue up behind
        a slow render); a click, a key or a program moves the view at once."""
        self._value = value
        if self.bar.slider.isSliderDown():
            if not self._coalesce.isActive():
                self._coalesce.start()
            return
        self._apply()

    def _drag_started(self) -> None:
        """A large mesh is dragged as its stand-in (plain colours, one method shown)."""
        pane = self.shown.panes["intermediate"]
        s = self.state
        if s.stand_in is not None and s.view.colour == "plain" and not s.view.compare:
            pane.update_proxy_points(s.proxy_positions(s.shown_method()))
            pane.show_proxy(True)

    def _drag_ended(self) -> None:
        """The last dragged value, on the whole mesh, with its numbers."""
        self._apply()
        pane = self.shown.panes["intermediate"]
        if pane.proxy_shown:
            pane.show_proxy(False)
            self.shown.refresh_intermediate()
        self.shown.refresh_labels()
        self.shown.fig4.set_cursor(self.state.t)

    def _apply(self) -> None:
        value = self._value
        if value is None:
            return
        self._value = None
        if self.chains.chain is not None:
            self.chains.set_time(value / SLIDER_STEPS)
        else:
            self.state.set_t(value / SLIDER_STEPS)

    def on_t(self, t: float) -> None:
        """The time moved: the slider, the intermediate pane, the numbers, the cursor."""
        T = self.chains.time() if self.chains.chain is not None else t
        self.bar.set_slider_quietly(round(T * SLIDER_STEPS))
        self.shown.refresh_intermediate()  # with the labels, unless the slider is dragged
        if self.bar.slider.isSliderDown():
            if not self._labels.isActive():
                self._labels.start()
        # the plot's cursor follows at most 10 times a second (5 while dragging): even
        # blitted, a repaint of the plot costs a good part of a pane's render
        elif not self._cursor.isActive():
            self._cursor.start()

    def _drag_tick(self) -> None:
        """While the slider is dragged: the numbers and the plot's cursor, 5 times a second."""
        self.shown.refresh_labels()
        self.shown.fig4.set_cursor(self.state.t)

    def _toggle_play(self, on: bool) -> None:
        self.bar.play_button.setText("Pause" if on else "Play")
        if on:
            self._play.start()
        else:
            self._play.stop()

    def stop(self) -> None:
        self._play.stop()

    def _tick(self) -> None:
        step = self.bar.speed() * (FRAME_MS / 1000.0) / SECONDS_PER_PAIR
        if self.chains.chain is not None:
            self.chains.step(step)
            return
        t = self.state.t + step
        self.state.set_t(t if t <= 1.0 else 0.0)  # loop
