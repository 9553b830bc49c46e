"""What the window shows of the document: the meshes in the panes, the landmarks,
partitions and observed edges, W(t) at the current time with its colouring, the
labels that follow t, compare mode and the strip of four times.

The window (:class:`~embryo_viewer.app.qt.main_window.MainWindow`) lays the widgets out;
this view fills them from the document (:class:`~embryo_viewer.app.document.state.AppState`)
whenever it changes. Geometry comes from the core and the document, never from here.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QComboBox, QLabel, QSlider, QSplitter, QStackedWidget

from embryo_viewer.app.document.measures import Judged
from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.document.summaries import fit_summary, trajectory_reasons, trajectory_summary
from embryo_viewer.app.qt.camera_link import CameraLink
from embryo_viewer.app.qt.chain_mode import ChainMode
from embryo_viewer.app.qt.fig4_dock import Fig4Dock
from embryo_viewer.app.qt.fit_control import FitControl
from embryo_viewer.app.qt.panes import MeshPane
from embryo_viewer.app.qt.partition_dock import PartitionDock, partition_colours
from embryo_viewer.app.qt.status import StatusArea
from embryo_viewer.app.qt.timeline_bar import TimelineBar
from embryo_viewer.app.qt.tool_control import ToolControl
from embryo_viewer.app.qt.true_size import TrueSize
from embryo_viewer.app.qt.worker import EdgeJudge

__all__ = ["STRIP_TIMES", "DocumentView"]

#: the times of the strip of four panes (Fig. 5, 6)
STRIP_TIMES = (0.0, 0.4, 0.6, 1.0)


class Window(Protocol):
    """The parts of the window the view fills
    (:class:`~embryo_viewer.app.qt.main_window.MainWindow`)."""

    panes: dict[str, MeshPane]
    strip_panes: list[MeshPane]
    views: QStackedWidget
    timeline: TimelineBar
    slider: QSlider
    stage_label: QLabel
    method_box: QComboBox
    fig4: Fig4Dock
    partition_dock: PartitionDock
    status: StatusArea
    fits: FitControl
    chain_mode: ChainMode
    true_size: TrueSize
    tools: ToolControl
    cameras: CameraLink

    def setWindowTitle(self, title: str) -> None: ...  # noqa: N802

    def reset_view(self, view: np.ndarray | None = None, up: np.ndarray | None = None) -> None: ...


class DocumentView:
    """Fills the window's widgets from the document (connected to its events)."""

    def __init__(self, window: Window, state: AppState) -> None:
        self.w, self.state = window, state
        #: the thread judging the edges for the non-monotone colouring (None before)
        self.judge: EdgeJudge | None = None
        self._pending: str | None = None
        s = state
        s.method_changed.connect(lambda _m: self.recolour())
        s.method_changed.connect(lambda _m: self.refresh_strip())
        s.view.colour_changed.connect(lambda _c: self.recolour())
        s.view.compare_changed.connect(self._on_compare)
        s.view.strip_changed.connect(self._on_strip)
        s.morphs_changed.connect(self._on_morphs)
        s.project_changed.connect(self._on_project)
        s.landmarks_changed.connect(self.show_landmarks)
        s.pending_changed.connect(self.show_landmarks)
        s.selection_changed.connect(self.show_landmarks)
        s.stale_changed.connect(self._on_stale)
        s.partitions_painted.connect(self._on_painted)
        s.partitions_changed.connect(self.show_partitions)
        s.observed_edges_changed.connect(self._on_observed_edges)
        window.partition_dock.show_box.toggled.connect(lambda _on: self.show_partitions())

    @property
    def panes(self) -> dict[str, MeshPane]:
        return self.w.panes

    @property
    def fig4(self) -> Fig4Dock:
        return self.w.fig4

    # ------------------------------------------------------------------ showing the document
    def _on_project(self) -> None:
        p = self.state.project
        assert p is not None
        self.w.setWindowTitle(f"embryo-viewer — {p.path.name if p.path else 'new project'}")
        self.w.panes["source"].set_mesh(p.source.V, p.source.F, reset_camera=False)
        self.w.panes["intermediate"].set_mesh(p.source.V, p.source.F, reset_camera=False)
        self.w.panes["target"].set_mesh(p.target.V, p.target.F, reset_camera=False)
        sides = p.extra.get("_side_extra", {})
        s0, s1 = sides.get("source", {}), sides.get("target", {})
        chain = self.w.chain_mode.chain
        if chain is not None:
            self.w.setWindowTitle(f"embryo-viewer — {chain.path.name} ({p.path.name})")
            self.w.stage_label.setText(chain.label(self.w.chain_mode.time()))
        elif "stage" in s0 and "stage" in s1:
            self.w.stage_label.setText(f"Carnegie stage {s0['stage']} → {s1['stage']}")
        else:
            self.w.stage_label.setText("")
        self.refresh_strip(new_mesh=True)
        self.w.true_size.apply()
        if self.w.true_size.on:
            self.w.true_size.frame()
        elif self.w.chain_mode.keep_camera:  # the next pair of a chain: same view, re-framed
            self.w.reset_view(*self.w.cameras.current_view(self.w.panes["source"]))
        else:
            self.w.reset_view()
        self.show_landmarks()
        self.show_partitions()

    def _on_morphs(self) -> None:
        morphs = self.state.morphs
        if not morphs:
            return
        if self.state.stand_in is not None:
            self.w.panes["intermediate"].set_proxy(
                self.state.proxy_positions(self.state.shown_method()),
                self.state.stand_in.mesh.faces,
            )
        fit = morphs["proposed"].fit
        if fit is not None:
            chosen = trajectory_summary(morphs["proposed"])
            build = self.state.build
            origin = " (the saved build)" if build is not None and build.cached else ""
            note = build.note if build is not None else ""
            message = f"{fit_summary(fit)}{origin}. {chosen}" + (f" — {note}" if note else "")
            self.w.status.say(message, 15000)
            self.w.method_box.setToolTip(trajectory_reasons(morphs["proposed"]))
        pairs = self.state.shown_observed_edges()
        self.w.fig4.set_data(morphs, pairs)
        self.w.fig4.set_cursor(self.state.t)
        self.refresh_intermediate()
        self._show_edges()
        self.refresh_strip(new_mesh=True)

    def _on_painted(self, side: str) -> None:
        spec = self.state.project.partitions if self.state.project else None
        if spec is not None and self.w.partition_dock.show_box.isChecked():
            self.w.panes[side].set_face_colours(partition_colours(getattr(spec, side)))

    def show_partitions(self) -> None:
        p = self.state.project
        on = self.w.partition_dock.show_box.isChecked() and p is not None
        for side in ("source", "target"):
            if not on:
                self.w.panes[side].set_face_colours(None)
                continue
            assert p is not None
            spec = p.partitions
            labels = np.zeros(p.source.n_faces if side == "source" else p.target.n_faces)
            if spec is not None:
                labels = getattr(spec, side)
            self.w.panes[side].set_face_colours(partition_colours(labels))

    def _on_observed_edges(self) -> None:
        pairs = self.state.observed_edges
        if self.state.morphs:
            self.w.fig4.set_data(self.state.morphs, pairs)
            self.w.fig4.set_cursor(self.state.t)
        self._show_edges()

    def _show_edges(self) -> None:
        """The observed edges in all three panes: on the source, following W(t), and at
        their W(1) position on the target."""
        pairs = self.state.observed_edges
        self.w.panes["source"].show_edges(pairs)
        morph = self.state.morphs.get(self.state.method)
        if morph is not None:
            self.w.panes["intermediate"].show_edges(pairs)
            self.w.panes["target"].show_edges(pairs, P=morph.evaluate(1.0))

    def show_landmarks(self) -> None:
        """Each side shows the landmarks it has, coloured by landmark (a pair shares its
        colour), the selected ones larger; none at true size."""
        p = self.state.project
        if p is None:
            return
        drag = self.w.tools.drag
        for side in ("source", "target"):
            pts, idx = p.side_points(side)
            names = [p.landmarks[i].name for i in idx]
            if drag is not None and drag[1] == side and drag[0] in idx:
                pts[idx.index(drag[0])] = drag[2]  # where the drag is now
            if side == "source" and self.state.pending_source is not None:
                pts = np.vstack([pts, self.state.pending_source[None]])
                idx = [*idx, len(p.landmarks)]
                names = [*names, "(new)"]
            # (true size: a picture of growth; the labels would not follow the scale)
            if (side == "source" and self.state.view.compare) or self.w.true_size.on:
                pts, idx, names = np.zeros((0, 3)), [], []
            self.w.panes[side].show_landmarks(pts, names, idx, self.state.selected)

    def true_size_changed(self) -> None:
        self.show_landmarks()
        self.refresh_labels()

    def _on_stale(self, stale: bool) -> None:
        if stale:
            self.w.status.say("Landmarks edited: the fit is stale (Fit → Fit again)")

    def refresh_labels(self) -> None:
        """The numbers shown for t: the t box, the panes' titles, the stage label."""
        t = self.state.t
        chain = self.w.chain_mode.chain
        if chain is not None:
            T = self.w.chain_mode.time()
            self.w.stage_label.setText(chain.label(T))
            if self.w.true_size.on:
                # the stage on one line, age and length on the next (narrow panes)
                self.w.panes["intermediate"].set_caption(
                    chain.plain_label(T).replace(", ", "\n", 1)
                )
        self.w.timeline.show_t(t)
        if not self.state.morphs:
            return
        if self.state.view.compare:
            self.w.panes["source"].title.setText(f"Linear W(t), t = {t:.3f}")
        method = self.state.shown_method()
        self.w.panes["intermediate"].title.setText(f"Intermediate W(t), {method}, t = {t:.3f}")

    def refresh_intermediate(self) -> None:
        """The intermediate pane (and in compare mode the linear one) at the current t."""
        if not self.state.morphs:
            return
        pane = self.w.panes["intermediate"]
        method = self.state.shown_method()
        if self.w.true_size.on:
            self.w.true_size.apply()
        if pane.proxy_shown:
            pane.update_proxy_points(self.state.proxy_positions(method))
            return
        if self.state.view.colour == "change rate":
            pane.update_scalars(self.state.vertex_rates(method))
        pane.update_points(self.state.positions(method))
        if self.state.view.compare:
            self.w.panes["source"].update_points(self.state.positions("linear"))
        if not self.w.slider.isSliderDown():
            self.refresh_labels()

    def recolour(self) -> None:
        mode = self.state.view.colour
        pane = self.w.panes["intermediate"]
        if not self.state.morphs or self.state.project is None:
            return
        method = self.state.shown_method()
        if mode == "plain":
            pane.set_colouring(None)
        elif mode == "change rate":
            r = self.state.vertex_rates(method)
            lim = float(np.percentile(np.abs(r), 99)) or 1e-6
            pane.set_colouring(r, "RdBu_r", (-lim, lim), "change rate per 1/100 of t")
        else:
            judged = self.state.judged(method)
            if judged is None:  # judged off the GUI thread; coloured when it is done
                self._judge(method)
                return
            pane.set_colouring(
                judged.flags.astype(float),
                "coolwarm",
                (0.0, 1.0),
                f"non-monotone edges ({judged.bad} of {judged.edges})",
            )
        self.refresh_intermediate()

    def _judge(self, method: str) -> None:
        """Judge every edge of ``method``'s W(t) in a worker thread (one at a time)."""
        morph = self.state.morphs[method]
        if self.judge is not None and self.judge.isRunning():
            if self.judge.morph is morph and self.judge.method == method:
                return  # already being judged
            self._pending = method  # judged next
            return
        assert self.state.project is not None
        self.judge = EdgeJudge(morph, method, self.state.project.source)
        self.judge.judged.connect(self._judged)
        self.w.status.say(f"Judging every edge of W(t) ({method})…")
        self.judge.start()

    def _judged(self, morph: object, method: str, judged: Judged | None) -> None:
        if judged is None:
            self.w.status.say("The edges could not be judged (see the log)", 10000)
        else:
            self.state.store_judged(morph, method, judged)
            self.w.status.say(f"{judged.bad} of {judged.edges} edges are not monotone", 5000)
        pending, self._pending = self._pending, None
        if self.judge is not None:
            self.judge.wait()
        if self.state.view.colour == "non-monotone edges" and self.state.morphs:
            if pending is not None or judged is not None:
                self.recolour()

    def stop(self) -> None:
        """Wait for the judging in progress (the window closes)."""
        if self.judge is not None:
            self.judge.wait()

    def _on_compare(self, on: bool) -> None:
        s = self.state
        self.w.timeline.show_view(s.view.compare, s.view.strip, s.view.colour)
        p = s.project
        if p is None:
            return
        if on:  # the source pane shows linear W(t): its landmarks would float
            self.w.panes["source"].show_landmarks(np.zeros((0, 3)), [])
        else:
            self.w.panes["source"].update_points(p.source.V)
            self.w.panes["source"].title.setText("Source")
            self.show_landmarks()
        self.recolour()

    def _on_strip(self, on: bool) -> None:
        """Show the strip of four panes at :data:`STRIP_TIMES` (current method) or the
        three panes."""
        s = self.state
        self.w.timeline.show_view(s.view.compare, s.view.strip, s.view.colour)
        if on and not self.w.strip_panes:
            row = QSplitter(Qt.Orientation.Horizontal)
            self.w.strip_panes = [MeshPane(f"t = {t:g}") for t in STRIP_TIMES]
            for pane in self.w.strip_panes:
                row.addWidget(pane)
            self.w.views.addWidget(row)
            self.w.cameras.watch(self.w.strip_panes)
        self.w.views.setCurrentIndex(1 if on else 0)
        if on:
            self.refresh_strip(new_mesh=True)
        self.w.reset_view()

    def refresh_strip(self, new_mesh: bool = False) -> None:
        if self.w.views.currentIndex() != 1 or self.state.project is None:
            return
        p = self.state.project
        morph = self.state.morphs.get(self.state.method)
        for pane, t in zip(self.w.strip_panes, STRIP_TIMES, strict=True):
            if new_mesh or pane.mesh is None or pane.mesh.n_points != p.source.n_vertices:
                pane.set_mesh(p.source.V, p.source.F, reset_camera=False)
            if morph is not None:
                pane.update_points(morph.evaluate(t))
                pane.title.setText(f"{self.state.method}, t = {t:g}")
            else:
                pane.title.setText(f"t = {t:g} (not fitted yet)")
