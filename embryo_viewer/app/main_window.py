"""The main window: Source | Intermediate W(t) | Target, the timeline, the docks.

The window lays the widgets out and shows the document (:class:`~embryo_viewer.app.state.AppState`):
its panes, landmarks, partitions, observed edges and W(t). What happens lives in
controllers, each in its own module: the cameras (:mod:`~embryo_viewer.app.camera_link`),
the files (:mod:`~embryo_viewer.app.files`), the fit (:mod:`~embryo_viewer.app.fit_control`),
chains (:mod:`~embryo_viewer.app.chain_mode`), the slider and playback
(:mod:`~embryo_viewer.app.playback`), the tools (:mod:`~embryo_viewer.app.tool_control`),
true size (:mod:`~embryo_viewer.app.true_size`) and exports (:mod:`~embryo_viewer.app.exports`).
"""

from __future__ import annotations

import os

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QMainWindow, QSplitter, QStackedWidget, QVBoxLayout, QWidget

from embryo_viewer.app.camera_link import CameraLink
from embryo_viewer.app.chain_mode import ChainMode
from embryo_viewer.app.exports import Exports
from embryo_viewer.app.fig4_dock import Fig4Dock
from embryo_viewer.app.files import DocumentFiles
from embryo_viewer.app.fit_control import FitControl
from embryo_viewer.app.landmark_dock import LandmarkDock
from embryo_viewer.app.panes import MeshPane
from embryo_viewer.app.partition_dock import PartitionDock, partition_colours
from embryo_viewer.app.playback import Playback
from embryo_viewer.app.state import AppState
from embryo_viewer.app.status import StatusArea
from embryo_viewer.app.summaries import fit_summary, trajectory_reasons, trajectory_summary
from embryo_viewer.app.timeline_bar import TimelineBar
from embryo_viewer.app.tool_control import ToolControl
from embryo_viewer.app.true_size import TrueSize

__all__ = ["MainWindow"]

#: the times of the strip of four panes (Fig. 5, 6)
STRIP_TIMES = (0.0, 0.4, 0.6, 1.0)
TOOLS = (
    ("navigate", "Navigate", "N", "Rotate, pan and zoom only"),
    ("place", "Place landmarks", "L", "Click the source, then the target surface"),
    ("move", "Move landmark", "M", "Drag a landmark along its surface"),
    ("paint", "Brush", "B", "Paint partitions (drag on source or target)"),
    ("erase", "Eraser", "E", "Unassign faces (drag on source or target)"),
    ("fill", "Fill", "F", "Fill a connected region with the selected partition"),
    ("edges", "Observed edges", "G", "Click a source edge to add or remove it in Fig. 4"),
)


class MainWindow(QMainWindow):
    """The embryo-viewer window. ``state`` is the document; the widgets observe it."""

    def __init__(self, project_path: str | os.PathLike[str] | None = None) -> None:
        super().__init__()
        self.setWindowTitle("embryo-viewer")
        self.resize(1500, 900)
        self.state = AppState()
        self._build_panes()
        self.timeline = TimelineBar()
        self._central.layout().addWidget(self.timeline)
        t = self.timeline
        self.play_button, self.slider, self.ruler = t.play_button, t.slider, t.ruler
        self.t_box, self.speed_box, self.stage_label = t.t_box, t.speed_box, t.stage_label
        self.method_box, self.colour_box = t.method_box, t.colour_box
        self.compare_box, self.strip_box = t.compare_box, t.strip_box
        self._build_docks()
        self.status = StatusArea(self)
        self.true_size_action = QAction("&True size (chain)", self, checkable=True)
        self.true_size = TrueSize(
            self.true_size_action, self.panes, self.state, self.reset_view, self._true_size_changed
        )
        self.fits = FitControl(self, self.state, self.status)
        self.chain_mode = ChainMode(
            self.state,
            self.status,
            self.timeline,
            self.fits,
            self.true_size,
            moved=lambda: self.playback.on_t(self.state.t),
        )
        self.true_size.chains = self.chain_mode
        self.playback = Playback(self.state, self.timeline, self.chain_mode, self)
        self.files = DocumentFiles(self, self.state, self.status, self.fits, self.chain_mode)
        self.exports = Exports(
            self,
            self.state,
            self.status,
            self.chain_mode,
            self.files.autosaves,
            self._widget_of,
            self._every_pane,
        )
        self._build_menus()
        self.tools = ToolControl(
            self.state,
            self.panes,
            self.tool_actions,
            self.landmark_dock.place_button,
            self.partition_dock,
            self.partition_dock.show_box,
            self.status,
            self._show_landmarks,
        )
        self.landmark_dock.placing_toggled.connect(self.tools.set_placing)
        self.status.cancel_button.clicked.connect(self.cancel_fit)
        self._connect_state()
        if not self.files.offer_recovery() and project_path is not None:
            self.open_path(project_path)

    # ------------------------------------------------------------------ layout
    def _build_panes(self) -> None:
        self.panes = {
            "source": MeshPane("Source"),
            "intermediate": MeshPane("Intermediate W(t)"),
            "target": MeshPane("Target"),
        }
        split = QSplitter(Qt.Orientation.Horizontal)
        for pane in self.panes.values():
            split.addWidget(pane)
        self._central = QWidget()
        layout = QVBoxLayout(self._central)
        layout.setContentsMargins(4, 4, 4, 4)
        self.views = QStackedWidget()
        self.views.addWidget(split)
        layout.addWidget(self.views, 1)
        self.setCentralWidget(self._central)
        self.strip_panes: list[MeshPane] = []  # built when strip mode is first shown
        self.cameras = CameraLink(self._shown_panes)
        self.cameras.watch(list(self.panes.values()))

    def _build_docks(self) -> None:
        self.fig4 = Fig4Dock(self)
        self.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, self.fig4)
        self.landmark_dock = LandmarkDock(self.state, self)
        self.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.landmark_dock)
        self.partition_dock = PartitionDock(self.state, self)
        self.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.partition_dock)
        self.tabifyDockWidget(self.landmark_dock, self.partition_dock)
        self.landmark_dock.raise_()
        self.partition_dock.show_box.toggled.connect(lambda _on: self._show_partitions())

    def _action(self, text: str, slot, key=None, tip: str = "") -> QAction:  # type: ignore[no-untyped-def]
        act = QAction(text, self)
        if key is not None:
            act.setShortcut(key)
        if tip:
            act.setToolTip(tip)
        act.triggered.connect(slot)
        return act

    def _build_menus(self) -> None:
        keys = QKeySequence.StandardKey
        file_menu = self.menuBar().addMenu("&File")
        file_menu.addAction(self._action("&New from two meshes…", self.files.new_dialog, keys.New))
        file_menu.addAction(self._action("&Open project…", self.files.open_dialog, keys.Open))
        self.recent_menu = file_menu.addMenu("Open &recent")
        self.recent_menu.aboutToShow.connect(lambda: self.files.fill_recent(self.recent_menu))
        file_menu.addAction(self._action("&Save project", self.save, keys.Save))
        file_menu.addAction(
            self._action("Save project &as…", self.files.save_as_dialog, keys.SaveAs)
        )
        file_menu.addAction(self._action("Export &screenshot…", self.exports.screenshot_dialog))
        file_menu.addAction(self._action("Export &video…", self.exports.video_dialog))
        file_menu.addAction(self._action("&Quit", self.close, keys.Quit))
        view = self.menuBar().addMenu("&View")
        view.addAction(self._action("&Reset view", self.reset_view, "R"))
        self.link_action = QAction("&Link cameras", self, checkable=True, checked=True)
        self.link_action.toggled.connect(self.cameras.set_linked)
        view.addAction(self.link_action)
        self.true_size_action.setShortcut("T")
        self.true_size_action.setToolTip(
            "One camera for the whole chain: the embryo grows in it, each stage at its "
            "crown-rump length, with a millimetre scale bar"
        )
        view.addAction(self.true_size_action)
        edit = self.menuBar().addMenu("&Edit")
        self.undo_action = self._action("&Undo", self.state.undo_stack.undo, keys.Undo)
        self.redo_action = self._action("&Redo", self.state.undo_stack.redo, keys.Redo)
        edit.addAction(self.undo_action)
        edit.addAction(self.redo_action)
        self._show_undo()
        tools = self.addToolBar("Tools")
        tools.setObjectName("tools")
        self.tool_actions: dict[str, QAction] = {}
        group = QActionGroup(self)
        group.setExclusive(True)
        for tool, text, key, tip in TOOLS:
            act = QAction(text, self, checkable=True)
            act.setShortcut(key)
            act.setToolTip(f"{tip} ({key})")
            act.triggered.connect(lambda _c=False, tool=tool: self.state.set_tool(tool))
            group.addAction(act)
            tools.addAction(act)
            self.tool_actions[tool] = act
        self.tool_actions["navigate"].setChecked(True)
        fit_menu = self.menuBar().addMenu("F&it")
        refit = self._action(
            "&Fit again",
            self.start_fit,
            "Ctrl+F",
            "Fit W' in all 6 orders and rebuild the morph (in the background)",
        )
        fit_menu.addAction(refit)
        self.mend_folds_action = QAction("Mend &pleats too (slower)", self)
        self.mend_folds_action.setCheckable(True)
        self.mend_folds_action.setToolTip(
            "Also mend the triangles that W(1) folds against a neighbour (dark creases); "
            "takes effect at the next fit"
        )
        self.mend_folds_action.toggled.connect(self.state.set_mend_folds)
        fit_menu.addAction(self.mend_folds_action)
        tools.addSeparator()
        tools.addAction(self._action("Fit", self.start_fit, tip=refit.toolTip()))

    def _connect_state(self) -> None:
        s = self.state
        self.method_box.currentTextChanged.connect(s.set_method)
        self.colour_box.currentTextChanged.connect(s.set_colour)
        self.compare_box.toggled.connect(s.set_compare)
        self.strip_box.toggled.connect(s.set_strip)
        s.method_changed.connect(lambda _m: self._recolour())
        s.method_changed.connect(lambda _m: self._refresh_strip())
        s.colour_changed.connect(lambda _c: self._recolour())
        s.compare_changed.connect(self._on_compare)
        s.strip_changed.connect(self._on_strip)
        s.morphs_changed.connect(self._on_morphs)
        s.project_changed.connect(self._on_project)
        s.landmarks_changed.connect(self._show_landmarks)
        s.pending_changed.connect(self._show_landmarks)
        s.selection_changed.connect(self._show_landmarks)
        s.stale_changed.connect(self._on_stale)
        s.undo_stack.index_changed.connect(self._on_undo_index)
        s.partitions_painted.connect(self._on_painted)
        s.partitions_changed.connect(self._show_partitions)
        s.observed_edges_changed.connect(self._on_observed_edges)
        s.mend_folds_changed.connect(self._show_mend_folds)
        s.project_changed.connect(lambda: self._show_mend_folds(self._project_mends_folds()))

    def _project_mends_folds(self) -> bool:
        return self.state.project is not None and self.state.project.mend_folds

    def _show_mend_folds(self, value: bool) -> None:
        """The Fit menu's check mark follows the project (without pushing an edit)."""
        if self.mend_folds_action.isChecked() != value:
            self.mend_folds_action.blockSignals(True)
            self.mend_folds_action.setChecked(value)
            self.mend_folds_action.blockSignals(False)

    def _on_undo_index(self, _index: int) -> None:
        self._show_undo()

    def _show_undo(self) -> None:
        """The Undo and Redo items name the edit they take back or make again."""
        stack = self.state.undo_stack
        for action, verb, can, text in (
            (self.undo_action, "&Undo", stack.can_undo(), stack.undo_text()),
            (self.redo_action, "&Redo", stack.can_redo(), stack.redo_text()),
        ):
            action.setEnabled(can)
            action.setText(f"{verb} {text}" if can else verb)

    # ------------------------------------------------------------------ what others call
    def _shown_panes(self) -> list[MeshPane]:
        return self.strip_panes if self.views.currentIndex() == 1 else list(self.panes.values())

    def _every_pane(self) -> list[MeshPane]:
        return [*self.panes.values(), *self.strip_panes]

    def _widget_of(self, what: str) -> QWidget:
        """The widget of a screenshot (:data:`~embryo_viewer.app.exports.SCREENSHOTS`)."""
        if what == "whole window":
            return self
        if what == "all panes":
            return self.views.currentWidget()
        return self.panes[what]

    def reset_view(self, view: np.ndarray | None = None, up: np.ndarray | None = None) -> None:
        """Every pane shown looks at its own mesh, at one common zoom (*View → Reset view*)."""
        self.cameras.reset_view(view, up)

    def open_path(self, path: str | os.PathLike[str]) -> bool:
        return self.files.open_path(path)

    def open_project(self, path: str | os.PathLike[str]) -> bool:
        return self.files.open_project(path)

    def open_chain(self, path: str | os.PathLike[str]) -> bool:
        return self.files.open_chain(path)

    def new_project(self, source: str | os.PathLike[str], target: str | os.PathLike[str]) -> bool:
        return self.files.new_project(source, target)

    def save(self) -> bool:
        return self.files.save()

    def save_as(self, path: str | os.PathLike[str]) -> bool:
        return self.files.save_as(path)

    def autosave(self) -> None:
        self.files.autosave()

    def start_fit(self) -> None:
        self.fits.start()

    def cancel_fit(self) -> None:
        """*Cancel*: the video being written, the fit, the chain's reading."""
        self.exports.cancel()
        self.fits.cancel()
        self.chain_mode.cancel()

    def export_video(self, path: str | os.PathLike[str], options: list[str] | None = None) -> bool:
        return self.exports.export_video(path, options)

    def export_screenshot(self, path: str | os.PathLike[str], what: str = "all panes") -> None:
        self.exports.screenshot(path, what)

    def chain_time(self) -> float:
        return self.chain_mode.time()

    def set_chain_time(self, T: float) -> None:
        self.chain_mode.set_time(T)

    def set_strip(self, on: bool) -> None:
        self.state.set_strip(on)

    @property
    def worker(self):  # type: ignore[no-untyped-def]
        """The last fit's worker thread."""
        return self.fits.worker

    @property
    def chain(self):  # type: ignore[no-untyped-def]
        return self.chain_mode.chain

    @property
    def chain_pairs(self) -> dict:
        return self.chain_mode.pairs

    @property
    def chain_index(self) -> int:
        return self.chain_mode.index

    @property
    def chain_worker(self):  # type: ignore[no-untyped-def]
        return self.chain_mode.worker

    @property
    def video(self):  # type: ignore[no-untyped-def]
        return self.exports.video

    @property
    def autosaves(self):  # type: ignore[no-untyped-def]
        return self.files.autosaves

    # ------------------------------------------------------------------ showing the document
    def _on_project(self) -> None:
        p = self.state.project
        assert p is not None
        self.setWindowTitle(f"embryo-viewer — {p.path.name if p.path else 'new project'}")
        self.panes["source"].set_mesh(p.source.V, p.source.F, reset_camera=False)
        self.panes["intermediate"].set_mesh(p.source.V, p.source.F, reset_camera=False)
        self.panes["target"].set_mesh(p.target.V, p.target.F, reset_camera=False)
        sides = p.extra.get("_side_extra", {})
        s0, s1 = sides.get("source", {}), sides.get("target", {})
        chain = self.chain_mode.chain
        if chain is not None:
            self.setWindowTitle(f"embryo-viewer — {chain.path.name} ({p.path.name})")
            self.stage_label.setText(chain.label(self.chain_mode.time()))
        elif "stage" in s0 and "stage" in s1:
            self.stage_label.setText(f"Carnegie stage {s0['stage']} → {s1['stage']}")
        else:
            self.stage_label.setText("")
        self._refresh_strip(new_mesh=True)
        self.true_size.apply()
        if self.true_size.on:
            self.true_size.frame()
        elif self.chain_mode.keep_camera:  # the next pair of a chain: same view, re-framed
            self.reset_view(*self.cameras.current_view(self.panes["source"]))
        else:
            self.reset_view()
        self._show_landmarks()
        self._show_partitions()

    def _on_morphs(self) -> None:
        morphs = self.state.morphs
        if not morphs:
            return
        if self.state.proxy is not None:
            stand_in = self.state.proxy[0]
            self.panes["intermediate"].set_proxy(
                self.state.proxy_positions(self.state.shown_method()), stand_in.faces
            )
        fit = getattr(morphs["proposed"], "fit", None)
        if fit is not None:
            chosen = trajectory_summary(morphs["proposed"])
            origin = " (the saved build)" if self.fits.from_saved_build() else ""
            note = self.fits.take_note()
            message = f"{fit_summary(fit)}{origin}. {chosen}" + (f" — {note}" if note else "")
            self.status.say(message, 15000)
            self.method_box.setToolTip(trajectory_reasons(morphs["proposed"]))
        pairs = self.state.observed_edges
        if len(pairs) == 0:
            from embryo_viewer.figures import choose_observed_edges

            assert self.state.project is not None
            pairs = choose_observed_edges(morphs["linear"], self.state.project.source, 4, 50)
            self.state.observed_edges = pairs
        self.fig4.set_data(morphs, pairs)
        self.fig4.set_cursor(self.state.t)
        self.refresh_intermediate()
        self._show_edges()
        self._refresh_strip(new_mesh=True)

    def _on_painted(self, side: str) -> None:
        spec = self.state.project.partitions if self.state.project else None
        if spec is not None and self.partition_dock.show_box.isChecked():
            self.panes[side].set_face_colours(partition_colours(getattr(spec, side)))

    def _show_partitions(self) -> None:
        p = self.state.project
        on = self.partition_dock.show_box.isChecked() and p is not None
        for side in ("source", "target"):
            if not on:
                self.panes[side].set_face_colours(None)
                continue
            assert p is not None
            spec = p.partitions
            labels = np.zeros(p.source.n_faces if side == "source" else p.target.n_faces)
            if spec is not None:
                labels = getattr(spec, side)
            self.panes[side].set_face_colours(partition_colours(labels))

    def _on_observed_edges(self) -> None:
        pairs = self.state.observed_edges
        if self.state.morphs:
            self.fig4.set_data(self.state.morphs, pairs)
            self.fig4.set_cursor(self.state.t)
        self._show_edges()

    def _show_edges(self) -> None:
        """The observed edges in all three panes: on the source, following W(t), and at
        their W(1) position on the target."""
        pairs = self.state.observed_edges
        self.panes["source"].show_edges(pairs)
        morph = self.state.morphs.get(self.state.method)
        if morph is not None:
            self.panes["intermediate"].show_edges(pairs)
            self.panes["target"].show_edges(pairs, P=morph.evaluate(1.0))

    def _show_landmarks(self) -> None:
        """Each side shows the landmarks it has, coloured by landmark (a pair shares its
        colour), the selected ones larger; none at true size."""
        p = self.state.project
        if p is None:
            return
        drag = self.tools.drag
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
            if (side == "source" and self.state.compare) or self.true_size.on:
                pts, idx, names = np.zeros((0, 3)), [], []
            self.panes[side].show_landmarks(pts, names, idx, self.state.selected)

    def _true_size_changed(self) -> None:
        self._show_landmarks()
        self.refresh_labels()

    def _on_stale(self, stale: bool) -> None:
        if stale:
            self.status.say("Landmarks edited: the fit is stale (Fit → Fit again)")

    def refresh_labels(self) -> None:
        """The numbers shown for t: the t box, the panes' titles, the stage label."""
        t = self.state.t
        chain = self.chain_mode.chain
        if chain is not None:
            T = self.chain_mode.time()
            self.stage_label.setText(chain.label(T))
            if self.true_size.on:
                # the stage on one line, age and length on the next (narrow panes)
                self.panes["intermediate"].set_caption(chain.plain_label(T).replace(", ", "\n", 1))
        self.timeline.show_t(t)
        if not self.state.morphs:
            return
        if self.state.compare:
            self.panes["source"].title.setText(f"Linear W(t), t = {t:.3f}")
        method = self.state.shown_method()
        self.panes["intermediate"].title.setText(f"Intermediate W(t), {method}, t = {t:.3f}")

    def refresh_intermediate(self) -> None:
        """The intermediate pane (and in compare mode the linear one) at the current t."""
        if not self.state.morphs:
            return
        pane = self.panes["intermediate"]
        method = self.state.shown_method()
        if self.true_size.on:
            self.true_size.apply()
        if pane.proxy_shown:
            pane.update_proxy_points(self.state.proxy_positions(method))
            return
        if self.state.colour == "change rate":
            pane.update_scalars(self.state.vertex_rates(method))
        pane.update_points(self.state.positions(method))
        if self.state.compare:
            self.panes["source"].update_points(self.state.positions("linear"))
        if not self.slider.isSliderDown():
            self.refresh_labels()

    def _recolour(self) -> None:
        mode = self.state.colour
        pane = self.panes["intermediate"]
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
            flags, bad, edges = self.state.non_monotone(method)
            pane.set_colouring(
                flags.astype(float),
                "coolwarm",
                (0.0, 1.0),
                f"non-monotone edges ({bad} of {edges})",
            )
        self.refresh_intermediate()

    def _on_compare(self, on: bool) -> None:
        s = self.state
        self.timeline.show_view(s.compare, s.strip, s.colour)
        p = s.project
        if p is None:
            return
        if on:  # the source pane shows linear W(t): its landmarks would float
            self.panes["source"].show_landmarks(np.zeros((0, 3)), [])
        else:
            self.panes["source"].update_points(p.source.V)
            self.panes["source"].title.setText("Source")
            self._show_landmarks()
        self._recolour()

    def _on_strip(self, on: bool) -> None:
        """Show the strip of four panes at :data:`STRIP_TIMES` (current method) or the
        three panes."""
        s = self.state
        self.timeline.show_view(s.compare, s.strip, s.colour)
        if on and not self.strip_panes:
            row = QSplitter(Qt.Orientation.Horizontal)
            self.strip_panes = [MeshPane(f"t = {t:g}") for t in STRIP_TIMES]
            for pane in self.strip_panes:
                row.addWidget(pane)
            self.views.addWidget(row)
            self.cameras.watch(self.strip_panes)
        self.views.setCurrentIndex(1 if on else 0)
        if on:
            self._refresh_strip(new_mesh=True)
        self.reset_view()

    def _refresh_strip(self, new_mesh: bool = False) -> None:
        if self.views.currentIndex() != 1 or self.state.project is None:
            return
        p = self.state.project
        morph = self.state.morphs.get(self.state.method)
        for pane, t in zip(self.strip_panes, STRIP_TIMES, strict=True):
            if new_mesh or pane.mesh is None or pane.mesh.n_points != p.source.n_vertices:
                pane.set_mesh(p.source.V, p.source.F, reset_camera=False)
            if morph is not None:
                pane.update_points(morph.evaluate(t))
                pane.title.setText(f"{self.state.method}, t = {t:g}")
            else:
                pane.title.setText(f"t = {t:g} (not fitted yet)")

    def closeEvent(self, event) -> None:  # type: ignore[no-untyped-def]  # noqa: N802
        if not self.files.close():
            event.ignore()
            return
        self.playback.stop()
        try:
            self.state.undo_stack.index_changed.disconnect(self._on_undo_index)
        except ValueError:  # a second close
            pass
        self.fits.stop()
        self.exports.stop()
        self.chain_mode.leave()
        for pane in self._every_pane():
            pane.close()
        super().closeEvent(event)
