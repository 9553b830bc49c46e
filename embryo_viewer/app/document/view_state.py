"""How the document is shown: compare mode, the strip and the colouring (Qt-free).

Not part of the project and not undoable. Compare mode and the strip exclude each
other, and either turns the mouse tools off (they act on the three panes).
"""

from __future__ import annotations

from collections.abc import Callable

from embryo_viewer.app.document.events import Event

__all__ = ["COLOURS", "ViewState"]

#: how the intermediate pane is coloured
COLOURS = ("plain", "change rate", "non-monotone edges")


class ViewState:
    """Compare mode, the strip and the colouring of the intermediate pane.

    Events (each an :class:`~embryo_viewer.app.document.events.Event`):
        compare_changed(bool): linear W(t) shown beside the method's (or no longer).
        strip_changed(bool): the strip of four times shown instead of the three panes.
        colour_changed(str): one of :data:`COLOURS`.

    ``tools_off`` is called before compare mode or the strip comes on.
    """

    def __init__(self, tools_off: Callable[[], None]) -> None:
        self._tools_off = tools_off
        self.compare_changed = Event()
        self.strip_changed = Event()
        self.colour_changed = Event()
        self.compare = False
        self.strip = False
        self.colour = COLOURS[0]

    def set_compare(self, on: bool) -> None:
        """Compare mode: the source pane shows linear W(t) (tools off, strip off)."""
        on = bool(on)
        if on == self.compare:
            return
        if on:
            self._tools_off()
            self.set_strip(False)
        self.compare = on
        self.compare_changed.emit(on)

    def set_strip(self, on: bool) -> None:
        """The strip of four panes at fixed times (tools off, compare mode off)."""
        on = bool(on)
        if on == self.strip:
            return
        if on:
            self._tools_off()
            self.set_compare(False)
        self.strip = on
        self.strip_changed.emit(on)

    def set_colour(self, colour: str) -> None:
        if colour not in COLOURS:
            raise ValueError(f"unknown colouring {colour!r}")
        if colour != self.colour:
            self.colour = colour
            self.colour_changed.emit(colour)

    def shown_method(self, method: str) -> str:
        """The method of the intermediate pane when ``method`` is chosen: in compare
        mode (against linear) proposed when linear is chosen."""
        return "proposed" if self.compare and method == "linear" else method
