"""A scale bar for a VTK renderer: a bar of a round length (1, 2 or 5 times a power of
ten) in the lower-left corner, labelled in world units, kept right as the camera
moves (measured in the focal plane)."""

from __future__ import annotations

import numpy as np
import vtk

__all__ = ["ScaleBar", "nice_length"]


def nice_length(at_most: float) -> float:
    """The largest 1, 2 or 5 times a power of ten that is at most ``at_most`` (> 0)."""
    power = 10.0 ** np.floor(np.log10(at_most))
    for step in (5.0, 2.0, 1.0):
        if step * power <= at_most * (1 + 1e-12):
            return float(step * power)
    return float(power)


class ScaleBar:
    """A bar of a round length in the bottom-left corner of a renderer, with its length
    in ``unit``; it follows the camera (measured in the focal plane)."""

    def __init__(self, renderer: vtk.vtkRenderer, unit: str) -> None:
        self.renderer, self.unit = renderer, unit
        self.points = vtk.vtkPoints()
        self.points.SetNumberOfPoints(4)
        lines = vtk.vtkCellArray()
        for a, b in ((0, 1), (0, 2), (1, 3)):  # the bar and its two end ticks
            lines.InsertNextCell(2)
            lines.InsertCellPoint(a)
            lines.InsertCellPoint(b)
        poly = vtk.vtkPolyData()
        poly.SetPoints(self.points)
        poly.SetLines(lines)
        mapper = vtk.vtkPolyDataMapper2D()
        mapper.SetInputData(poly)
        self.bar = vtk.vtkActor2D()
        self.bar.SetMapper(mapper)
        self.bar.GetProperty().SetColor(0.0, 0.0, 0.0)
        self.bar.GetProperty().SetLineWidth(3)
        self.text = vtk.vtkTextActor()
        self.text.GetTextProperty().SetColor(0.0, 0.0, 0.0)
        self.text.GetTextProperty().SetFontSize(14)
        self.poly = poly
        self.label = ""
        renderer.AddViewProp(self.bar)
        renderer.AddViewProp(self.text)
        self._observer = renderer.AddObserver("StartEvent", self._update)

    def units_per_pixel(self) -> float:
        """World units per pixel in the camera's focal plane."""
        cam = self.renderer.GetActiveCamera()
        h = max(self.renderer.GetSize()[1], 1)
        if cam.GetParallelProjection():
            return 2.0 * cam.GetParallelScale() / h
        return 2.0 * cam.GetDistance() * np.tan(np.radians(cam.GetViewAngle()) / 2.0) / h

    def _update(self, *_: object) -> None:
        per_px = self.units_per_pixel()
        w = self.renderer.GetSize()[0]
        length = nice_length(max(0.3 * w, 20) * per_px)
        px = length / per_px
        x0, y0 = 16.0, 18.0
        for i, (x, y) in enumerate(((x0, y0), (x0 + px, y0), (x0, y0 + 6), (x0 + px, y0 + 6))):
            self.points.SetPoint(i, x, y, 0.0)
        self.points.Modified()
        self.poly.Modified()
        self.text.SetInput(f"{length:g} {self.unit}")
        self.text.SetPosition(x0, y0 + 8)
        self.label = f"{length:g} {self.unit}"

    def remove(self) -> None:
        self.renderer.RemoveObserver(self._observer)
        self.renderer.RemoveViewProp(self.bar)
        self.renderer.RemoveViewProp(self.text)
