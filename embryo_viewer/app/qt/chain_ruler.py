"""Tick labels under the t-slider for a chain: one per stage, where the slider reaches it."""

from __future__ import annotations

from PySide6.QtCore import QRect, Qt
from PySide6.QtGui import QPainter
from PySide6.QtWidgets import QSlider, QStyle, QStyleOptionSlider, QWidget

__all__ = ["ChainRuler"]


class ChainRuler(QWidget):
    """Evenly spaced labels aligned with the handle positions of ``slider``'s range."""

    def __init__(self, slider: QSlider) -> None:
        super().__init__()
        self.slider = slider
        self.ticks: list[str] = []
        self.setFixedHeight(self.fontMetrics().height() + 4)

    def set_ticks(self, labels: list[str]) -> None:
        self.ticks = list(labels)
        self.update()

    def tick_x(self, i: int) -> int:
        """The x of label ``i`` in this widget: the centre of the slider's handle there."""
        opt = QStyleOptionSlider()
        self.slider.initStyleOption(opt)
        style = self.slider.style()
        handle = style.subControlRect(
            QStyle.ComplexControl.CC_Slider, opt, QStyle.SubControl.SC_SliderHandle, self.slider
        )
        span = self.slider.width() - handle.width()
        n = max(len(self.ticks) - 1, 1)
        value = self.slider.minimum() + (self.slider.maximum() - self.slider.minimum()) * i / n
        pos = QStyle.sliderPositionFromValue(
            self.slider.minimum(), self.slider.maximum(), round(value), span
        )
        return (
            self.slider.mapTo(self.window(), self.slider.rect().topLeft()).x()
            - self.mapTo(self.window(), self.rect().topLeft()).x()
            + pos
            + handle.width() // 2
        )

    def paintEvent(self, _event) -> None:  # type: ignore[no-untyped-def]  # noqa: N802
        if not self.ticks:
            return
        painter = QPainter(self)
        fm = self.fontMetrics()
        for i, text in enumerate(self.ticks):
            x = self.tick_x(i)
            w = fm.horizontalAdvance(text) + 4
            left = min(max(x - w // 2, 0), self.width() - w)
            painter.drawText(QRect(left, 0, w, self.height()), Qt.AlignmentFlag.AlignCenter, text)
        painter.end()
