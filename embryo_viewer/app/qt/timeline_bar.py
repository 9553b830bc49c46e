"""The timeline under the panes: play, the t-slider (with the chain's stage ruler), the
t box and speed; then what is shown: method, colouring, compare mode, strip, stage."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSlider,
    QVBoxLayout,
    QWidget,
)

from embryo_viewer.app.document.view_state import COLOURS
from embryo_viewer.app.qt.chain_ruler import ChainRuler

__all__ = ["SLIDER_STEPS", "SPEEDS", "TimelineBar"]

#: slider positions per unit of t (per pair of a chain)
SLIDER_STEPS = 1000
SPEEDS = ("0.25x", "0.5x", "1x", "2x")


class TimelineBar(QWidget):
    """The timeline's widgets; the window connects them to the document and the
    playback (:mod:`~embryo_viewer.app.qt.playback`)."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.play_button = QPushButton("Play")
        self.play_button.setCheckable(True)
        self.slider = QSlider(Qt.Orientation.Horizontal)
        self.slider.setRange(0, SLIDER_STEPS)
        self.slider.setSingleStep(5)
        self.slider.setPageStep(100)
        self.ruler = ChainRuler(self.slider)
        self.ruler.hide()
        self.t_box = QDoubleSpinBox()
        self.t_box.setRange(0.0, 1.0)
        self.t_box.setDecimals(3)
        self.t_box.setSingleStep(0.01)
        self.t_box.setPrefix("t = ")
        self.method_box = QComboBox()
        self.method_box.addItems(["proposed", "linear", "arap"])
        self.speed_box = QComboBox()
        self.speed_box.addItems(list(SPEEDS))
        self.speed_box.setCurrentText("1x")
        self.colour_box = QComboBox()
        self.colour_box.addItems(list(COLOURS))
        self.compare_box = QCheckBox("compare with linear")
        self.strip_box = QCheckBox("strip t = 0, 0.4, 0.6, 1")
        self.strip_box.setToolTip("Four panes of the morph at t = 0, 0.4, 0.6 and 1 (Fig. 5, 6)")
        self.stage_label = QLabel("")
        # row 1: the timeline; row 2: what is shown
        rows = QVBoxLayout(self)
        rows.setContentsMargins(0, 0, 0, 0)
        rows.setSpacing(2)
        first, second = QHBoxLayout(), QHBoxLayout()
        column = QVBoxLayout()
        column.setSpacing(0)
        column.addWidget(self.slider)
        column.addWidget(self.ruler)
        first.addWidget(self.play_button)
        first.addLayout(column, 1)
        for w in (self.t_box, QLabel("speed"), self.speed_box):
            first.addWidget(w)
        for w in (
            QLabel("method"),
            self.method_box,
            QLabel("colour"),
            self.colour_box,
            self.compare_box,
            self.strip_box,
        ):
            second.addWidget(w)
        second.addStretch(1)
        second.addWidget(self.stage_label)
        rows.addLayout(first)
        rows.addLayout(second)

    def speed(self) -> float:
        """The playback speed (1: one pair, or t from 0 to 1, in 4 s)."""
        return float(self.speed_box.currentText().rstrip("x"))

    def set_slider_quietly(self, value: int, maximum: int | None = None) -> None:
        """Move the slider (and set its range) without announcing a new value."""
        self.slider.blockSignals(True)
        if maximum is not None:
            self.slider.setRange(0, maximum)
        self.slider.setValue(value)
        self.slider.blockSignals(False)

    def show_t(self, t: float) -> None:
        """The t box shows ``t`` (without announcing it)."""
        self.t_box.blockSignals(True)
        self.t_box.setValue(t)
        self.t_box.blockSignals(False)

    def show_view(self, compare: bool, strip: bool, colour: str) -> None:
        """The boxes show the document's view state (without announcing it)."""
        for box, on in ((self.compare_box, compare), (self.strip_box, strip)):
            box.blockSignals(True)
            box.setChecked(on)
            box.blockSignals(False)
        self.colour_box.blockSignals(True)
        self.colour_box.setCurrentText(colour)
        self.colour_box.blockSignals(False)
