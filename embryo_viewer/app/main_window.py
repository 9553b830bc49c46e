"""The main window: Source | Intermediate W(t) | Target, the t-slider, the Fig. 4 dock."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from PySide6.QtCore import Qt, QTimer
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFileDialog,
    QHBoxLayout,
    QLabel,
    QMainWindow,
    QMessageBox,
    QProgressBar,
    QPushButton,
    QSlider,
    QSplitter,
    QStackedWidget,
    QVBoxLayout,
    QWidget,
)

from embryo_viewer.app.chain_ruler import ChainRuler
from embryo_viewer.app.fig4_dock import Fig4Dock
from embryo_viewer.app.landmark_dock import LandmarkDock
from embryo_viewer.app.panes import MeshPane
from embryo_viewer.app.partition_dock import PartitionDock, partition_colours
from embryo_viewer.app.recent import add_recent, read_recent
from embryo_viewer.app.state import AppState
from embryo_viewer.app.summaries import fit_summary, trajectory_reasons, trajectory_summary
from embryo_viewer.app.true_size import TrueSize
from embryo_viewer.app.video_export import VideoExport
from embryo_viewer.app.worker import ChainWorker, FitWorker, ProjectLoader
from embryo_viewer.errors import InputError
from embryo_viewer.io.chain import Chain, load_chain
from embryo_viewer.io.project import Project, new_project, save_project
from embryo_viewer.io.recovery import AutosaveSession, Orphan, orphans

__all__ = ["MainWindow"]


SLIDER_STEPS = 1000
SYNTHETIC_NOTE = "synthetic models — not medical data"


class MainWindow(QMainWindow):
    """The embryo-viewer window. ``state`` is the model; the widgets observe it."""

    def __init__(self, project_path: str | os.PathLike[str] | None = None) -> None:
        super().__init__()
        self.true_size = TrueSize(self)  # View → True size, for chains
        self.setWindowTitle("embryo-viewer")
        self.resize(1500, 900)
        self.state = AppState()
        self.worker: FitWorker | None = None
        self._cache_note = ""
        self._build_panes()
        self._build_timeline()
        self._build_docks_and_status()
        self._build_menus()
        self._connect_state()
        self._play = QTimer(self)
        self._play.setInterval(33)
        self._play.timeout.connect(self._tick)
        self._cursor_timer = QTimer(self)
        self._cursor_timer.setSingleShot(True)
        self._cursor_timer.setInterval(100)
        self._cursor_timer.timeout.connect(lambda: self.fig4.set_cursor(self.state.t))
        self.loader: ProjectLoader | None = None
        self.video: VideoExport | None = None
        self.autosaves = AutosaveSession()  # this window's own, locked while it lives
        self._autosave_timer = QTimer(self)
        self._autosave_timer.setInterval(60_000)
        self._autosave_timer.timeout.connect(self.autosave)
        self._autosave_timer.start()
        self.chain: Chain | None = None
        self.chain_pairs: dict[int, tuple[Project, dict]] = {}
        self.chain_index = -1
        self.chain_worker: ChainWorker | None = None
        #: each stage's greatest extent (model units), known once one of its pairs is read
        if not self._offer_recovery() and project_path is not None:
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
        self._linked = True
        self._link_cameras(list(self.panes.values()))

    def _build_timeline(self) -> None:
        bar = QWidget()
        row = QHBoxLayout(bar)
        row.setContentsMargins(0, 0, 0, 0)
        self.play_button = QPushButton("Play")
        self.play_button.setCheckable(True)
        self.play_button.toggled.connect(self._toggle_play)
        self.slider = QSlider(Qt.Orientation.Horizontal)
        self.slider.setRange(0, SLIDER_STEPS)
        self.slider.setSingleStep(5)
        self.slider.setPageStep(100)
        self.slider.valueChanged.connect(self._on_slider)
        self.slider.sliderPressed.connect(self._drag_started)
        self.slider.sliderReleased.connect(self._drag_ended)
        self._slider_value: int | None = None
        self._slider_timer = QTimer(self)  # coalesces the values of a drag
        self._slider_timer.setSingleShot(True)
        self._slider_timer.setInterval(0)
        self._slider_timer.timeout.connect(self._apply_slider)
        # while the slider is dragged the numbers (t box, titles, stage label) follow a few
        # times a second: each repaint of the window costs as much as the pane's render
        self._labels_timer = QTimer(self)
        self._labels_timer.setSingleShot(True)
        self._labels_timer.setInterval(200)
        self._labels_timer.timeout.connect(self._drag_tick)
        self.ruler = ChainRuler(self.slider)
        self.ruler.hide()
        self.t_box = QDoubleSpinBox()
        self.t_box.setRange(0.0, 1.0)
        self.t_box.setDecimals(3)
        self.t_box.setSingleStep(0.01)
        self.t_box.setPrefix("t = ")
        self.t_box.valueChanged.connect(self.state.set_t)
        self.method_box = QComboBox()
        self.method_box.addItems(["proposed", "linear", "arap"])
        self.method_box.currentTextChanged.connect(self.state.set_method)
        self.speed_box = QComboBox()
        self.speed_box.addItems(["0.25x", "0.5x", "1x", "2x"])
        self.speed_box.setCurrentText("1x")
        self.colour_box = QComboBox()
        self.colour_box.addItems(["plain", "change rate", "non-monotone edges"])
        self.colour_box.currentTextChanged.connect(lambda _t: self._recolour())
        self.compare_box = QCheckBox("compare with linear")
        self.compare_box.toggled.connect(self._set_compare)
        self.strip_box = QCheckBox("strip t = 0, 0.4, 0.6, 1")
        self.strip_box.setToolTip("Four panes of the morph at t = 0, 0.4, 0.6 and 1 (Fig. 5, 6)")
        self.strip_box.toggled.connect(self.set_strip)
        self.stage_label = QLabel("")
        # row 1: the timeline; row 2: what is shown
        rows = QVBoxLayout()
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
        row.addLayout(rows, 1)
        self._central.layout().addWidget(bar)

    def _build_docks_and_status(self) -> None:
        self.fig4 = Fig4Dock(self)
        self.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, self.fig4)
        self.landmark_dock = LandmarkDock(self.state, self)
        self.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.landmark_dock)
        self.landmark_dock.placing_toggled.connect(self._set_placing)
        self.partition_dock = PartitionDock(self.state, self)
        self.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.partition_dock)
        self.tabifyDockWidget(self.landmark_dock, self.partition_dock)
        self.landmark_dock.raise_()
        self.partition_dock.show_box.toggled.connect(lambda _on: self._show_partitions())
        self.progress = QProgressBar()
        self.progress.setMaximumWidth(260)
        self.progress.hide()
        self.cancel_button = QPushButton("Cancel")
        self.cancel_button.hide()
        self.cancel_button.clicked.connect(self.cancel_fit)
        sb = self.statusBar()
        sb.addPermanentWidget(self.progress)
        sb.addPermanentWidget(self.cancel_button)
        sb.addPermanentWidget(QLabel(SYNTHETIC_NOTE))

    def _build_menus(self) -> None:
        file_menu = self.menuBar().addMenu("&File")
        for text, key, slot in (
            ("&New from two meshes…", QKeySequence.StandardKey.New, self._new_dialog),
            ("&Open project…", QKeySequence.StandardKey.Open, self._open_dialog),
            ("&Save project", QKeySequence.StandardKey.Save, self.save),
            ("Save project &as…", QKeySequence.StandardKey.SaveAs, self._save_as_dialog),
            ("Export &screenshot…", None, self._screenshot_dialog),
            ("Export &video…", None, self._video_dialog),
            ("&Quit", QKeySequence.StandardKey.Quit, self.close),
        ):
            act = QAction(text, self)
            if key is not None:
                act.setShortcut(key)
            act.triggered.connect(slot)
            file_menu.addAction(act)
            if text.startswith("&Open"):
                self.recent_menu = file_menu.addMenu("Open &recent")
                self.recent_menu.aboutToShow.connect(self._fill_recent)
        view = self.menuBar().addMenu("&View")
        reset = QAction("&Reset view", self)
        reset.setShortcut("R")
        reset.triggered.connect(self.reset_view)
        view.addAction(reset)
        self.link_action = QAction("&Link cameras", self, checkable=True, checked=True)
        self.link_action.toggled.connect(self._set_linked)
        view.addAction(self.link_action)
        self.true_size_action = QAction("&True size (chain)", self, checkable=True)
        self.true_size_action.setShortcut("T")
        self.true_size_action.setToolTip(
            "One camera for the whole chain: the embryo grows in it, each stage at its "
            "crown-rump length, with a millimetre scale bar"
        )
        self.true_size_action.setEnabled(False)
        self.true_size_action.toggled.connect(self.true_size.toggled)
        view.addAction(self.true_size_action)
        edit = self.menuBar().addMenu("&Edit")
        self.undo_action = QAction("&Undo", self)
        self.undo_action.setShortcut(QKeySequence.StandardKey.Undo)
        self.undo_action.triggered.connect(self.state.undo_stack.undo)
        self.redo_action = QAction("&Redo", self)
        self.redo_action.setShortcut(QKeySequence.StandardKey.Redo)
        self.redo_action.triggered.connect(self.state.undo_stack.redo)
        edit.addAction(self.undo_action)
        edit.addAction(self.redo_action)
        self._show_undo()
        tools = self.addToolBar("Tools")
        tools.setObjectName("tools")
        self.tool_actions: dict[str, QAction] = {}
        group = QActionGroup(self)
        group.setExclusive(True)
        for tool, text, key, tip in (
            ("navigate", "Navigate", "N", "Rotate, pan and zoom only"),
            ("place", "Place landmarks", "L", "Click the source, then the target surface"),
            ("move", "Move landmark", "M", "Drag a landmark along its surface"),
            ("paint", "Brush", "B", "Paint partitions (drag on source or target)"),
            ("erase", "Eraser", "E", "Unassign faces (drag on source or target)"),
            ("fill", "Fill", "F", "Fill a connected region with the selected partition"),
            ("edges", "Observed edges", "G", "Click a source edge to add or remove it in Fig. 4"),
        ):
            act = QAction(text, self, checkable=True)
            act.setShortcut(key)
            act.setToolTip(f"{tip} ({key})")
            act.triggered.connect(lambda _c=False, tool=tool: self.state.set_tool(tool))
            group.addAction(act)
            tools.addAction(act)
            self.tool_actions[tool] = act
        self.tool_actions["navigate"].setChecked(True)
        fit_menu = self.menuBar().addMenu("F&it")
        refit = QAction("&Fit again", self)
        refit.setShortcut("Ctrl+F")
        refit.setToolTip("Fit W' in all 6 orders and rebuild the morph (in the background)")
        refit.triggered.connect(self.start_fit)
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
        fit_button = QAction("Fit", self)
        fit_button.setToolTip(refit.toolTip())
        fit_button.triggered.connect(self.start_fit)
        tools.addAction(fit_button)

    def _connect_state(self) -> None:
        s = self.state
        s.t_changed.connect(self._on_t)
        s.method_changed.connect(lambda _m: self._recolour())
        s.method_changed.connect(lambda _m: self._refresh_strip())
        s.morphs_changed.connect(self._on_morphs)
        s.project_changed.connect(self._on_project)
        s.landmarks_changed.connect(self._show_landmarks)
        s.pending_changed.connect(self._show_landmarks)
        s.selection_changed.connect(self._show_landmarks)
        s.stale_changed.connect(self._on_stale)
        s.undo_stack.index_changed.connect(self._on_undo_index)
        self._undo_wired = True  # disconnected once, on close
        s.tool_changed.connect(self._on_tool)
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

    # ------------------------------------------------------------------ cameras
    def _link_cameras(self, panes: list[MeshPane]) -> None:
        """Each pane keeps its own focal point (its mesh's centre); rotation, zoom and view-up
        follow the pane being moved."""
        for pane in panes:
            pane.plotter.iren.add_observer("InteractionEvent", self._sync_from)

    def _shown_panes(self) -> list[MeshPane]:
        return self.strip_panes if self.views.currentIndex() == 1 else list(self.panes.values())

    def _sync_from(self, caller: object = None, _event: object = None) -> None:
        if not self._linked:
            return
        group = self._shown_panes()
        src = next((p for p in group if p.plotter.iren.interactor is caller), group[0])
        self._copy_view(src, group)

    def _copy_view(self, src: MeshPane, group: list[MeshPane] | None = None) -> None:
        cam = src.plotter.camera
        direction = np.array(cam.position) - np.array(cam.focal_point)
        for pane in group or list(self.panes.values()):
            if pane is src:
                continue
            other = pane.plotter.camera
            focal = np.array(other.focal_point)
            other.position = tuple(focal + direction)
            other.up = cam.up
            other.view_angle = cam.view_angle
            other.parallel_scale = cam.parallel_scale
            pane.plotter.renderer.ResetCameraClippingRange()
            pane.plotter.render()
        src.plotter.render()

    def _set_linked(self, on: bool) -> None:
        self._linked = on
        if on:
            self.reset_view()

    def reset_view(self, view: np.ndarray | None = None, up: np.ndarray | None = None) -> None:
        """Every pane looks at its own mesh across the thinnest direction of all three, the
        longest direction upright, at one common zoom (or along ``view`` with ``up``)."""
        meshes = [p for p in self._shown_panes() if p.mesh is not None]
        if not meshes:
            return
        allp = np.vstack([np.asarray(p.mesh.points) for p in meshes])
        centred = allp - allp.mean(axis=0)
        _, _, vt = np.linalg.svd(centred[:: max(len(centred) // 20000, 1)], full_matrices=False)
        if view is None or up is None:
            up = vt[0] if vt[0] @ [0.0, 1.0, 0.0] >= 0 else -vt[0]
            view = vt[2] if vt[2] @ [1.0, 0.0, 0.0] >= 0 else -vt[2]
        radius = max(
            float(np.linalg.norm(np.ptp(np.asarray(p.mesh.points), axis=0))) for p in meshes
        )
        for pane in meshes:
            pts = np.asarray(pane.mesh.points)
            centre = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
            cam = pane.plotter.camera
            cam.focal_point = tuple(centre)
            cam.up = tuple(up)
            cam.view_angle = 30.0
            cam.position = tuple(centre + view * (1.9 * radius))
            pane.plotter.renderer.ResetCameraClippingRange()
            pane.request_render()

    # ------------------------------------------------------------------ project
    def open_path(self, path: str | os.PathLike[str]) -> bool:
        """Open a chain (``*.evc.json``) or a project (anything else)."""
        if str(path).endswith(".evc.json"):
            return self.open_chain(path)
        return self.open_project(path)

    def open_project(self, path: str | os.PathLike[str]) -> bool:
        """Start reading the project at ``path`` in a worker thread (the window stays
        live, with a busy indicator); it replaces the current one once read, and its
        fit starts. False when the user kept the current project's unsaved edits."""
        if not self._may_discard():
            return False
        if self.loader is not None and self.loader.isRunning():
            self.loader.loaded.disconnect()  # the newer request wins
            self.loader.failed.disconnect()
            self.loader.wait()  # (reading is bounded by the file sizes)
        self.loader = ProjectLoader(str(path))
        self.loader.loaded.connect(lambda project, path=path: self._opened(project, path))
        self.loader.failed.connect(self._open_failed)
        self.progress.setRange(0, 0)
        self.progress.show()
        self.statusBar().showMessage(f"Opening {Path(path).name}…")
        self.loader.start()
        return True

    def _opened(self, project: Project, path: str | os.PathLike[str]) -> None:
        self.progress.hide()
        self._leave_chain()
        self.state.set_project(project)
        self.setWindowTitle(f"embryo-viewer — {Path(path).name}")
        add_recent(path)
        self.start_fit()
        notes = project.source.warnings() + project.target.warnings()
        if notes:  # after the fit's own message, so that it stays readable
            self.statusBar().showMessage(
                f"{len(notes)} mesh warning(s): " + "; ".join(notes), 20_000
            )

    def _open_failed(self, message: str) -> None:
        self.progress.hide()
        self.statusBar().showMessage("Cannot open the project: " + message)
        QMessageBox.critical(self, "Cannot open the project", message)

    # ------------------------------------------------------------------ chains
    def open_chain(self, path: str | os.PathLike[str]) -> bool:
        """Open a chain: one timeline across all its stages; the pairs are fitted in turn
        in a worker thread and become scrubbable as they are ready."""
        if not self._may_discard():
            return False
        try:
            chain = load_chain(path)
        except InputError as exc:
            QMessageBox.critical(self, "Cannot open the chain", str(exc))
            return False
        self._leave_chain()
        self.chain = chain
        self.chain_pairs = {}
        self.chain_index = -1
        self.true_size.start(chain)
        self.slider.blockSignals(True)
        self.slider.setRange(0, round(chain.span * SLIDER_STEPS))
        self.slider.setValue(0)
        self.slider.blockSignals(False)
        self.ruler.set_ticks([str(s.stage) for s in chain.stages])
        self.ruler.show()
        self.stage_label.setText(chain.label(0.0) + " — fitting the pairs…")
        add_recent(path)
        self.chain_worker = ChainWorker(chain)
        self.chain_worker.progress.connect(self._on_chain_progress)
        self.chain_worker.pair_ready.connect(self._on_pair_ready)
        self.chain_worker.failed.connect(self._on_fit_failed)
        self.chain_worker.note.connect(self._on_cache_note)
        self.chain_worker.finished.connect(self._fit_done)
        self._show_busy(len(chain.projects))
        self.chain_worker.start()
        return True

    def _leave_chain(self) -> None:
        if self.chain_worker is not None and self.chain_worker.isRunning():
            self.chain_worker.cancel()
            self.chain_worker.wait(60_000)
        self.chain_worker = None
        if self.chain is not None:
            self.chain = None
            self.chain_pairs = {}
            self.true_size_action.setChecked(False)  # (back to per-pane framing)
            self.true_size_action.setEnabled(False)
            self.ruler.hide()
            self.slider.blockSignals(True)
            self.slider.setRange(0, SLIDER_STEPS)
            self.slider.blockSignals(False)

    def _on_chain_progress(self, done: int, total: int, what: str) -> None:
        self.progress.setRange(0, total)
        self.progress.setValue(done)
        if done < total:
            self.statusBar().showMessage(f"Fitting the chain: {what} ({done + 1}/{total})")
        else:
            self.statusBar().showMessage("Every pair of the chain is fitted", 10000)

    def _on_pair_ready(self, k: int, project: Project, morphs: dict) -> None:
        self.chain_pairs[k] = (project, morphs)
        self.true_size.pair_read(k, project)
        if self.chain_index < 0 or k == self.chain_index:
            self._show_pair(k)
        elif self.true_size.on:
            self.true_size.frame()  # the chain's frame grows with the pairs read
        self._on_t(self.state.t)

    def _show_pair(self, k: int) -> None:
        """Show pair ``k`` of the chain (its meshes and its fitted morphs)."""
        project, morphs = self.chain_pairs[k]
        first = self.chain_index < 0
        self.chain_index = k
        self._keep_camera = not first
        self.state.set_project(project)
        self.state.set_morphs(morphs)
        self._keep_camera = False

    _keep_camera = False

    def chain_time(self) -> float:
        """The chain's time T in [0, number of pairs] (the pair shown plus its t)."""
        return max(self.chain_index, 0) + self.state.t

    def set_chain_time(self, T: float) -> None:
        """Move the chain's timeline to T (switching pairs when one is ready)."""
        assert self.chain is not None
        k, t = self.chain.locate(T)
        if k != self.chain_index:
            if k not in self.chain_pairs:
                self.statusBar().showMessage(
                    f"Stages {self.chain.stages[k].stage} → {self.chain.stages[k + 1].stage} "
                    "are still being fitted",
                    3000,
                )
                self._on_t(self.state.t)  # the slider goes back to where the view is
                return
            self._show_pair(k)
        if t != self.state.t:
            self.state.set_t(t)
        else:
            self._on_t(t)

    def new_project(self, source: str | os.PathLike[str], target: str | os.PathLike[str]) -> bool:
        """A new project of two mesh files; place landmarks, then fit."""
        if not self._may_discard():
            return False
        try:
            project = new_project(source, target)
        except InputError as exc:
            QMessageBox.critical(self, "Cannot read the mesh", str(exc))
            return False
        self.state.set_project(project)
        self.state.edited()  # unsaved
        self.state.dirty_recovered = True
        self.statusBar().showMessage(
            "New project: place at least 4 landmark pairs (Place landmarks), then Fit → Fit again"
        )
        return True

    def _may_discard(self) -> bool:
        """Ask to save unsaved edits before another project replaces this one."""
        if not self._dirty():
            return True
        answer = QMessageBox.question(
            self,
            "Unsaved changes",
            "Save the changes to the current project first?",
            QMessageBox.StandardButton.Save
            | QMessageBox.StandardButton.Discard
            | QMessageBox.StandardButton.Cancel,
        )
        if answer == QMessageBox.StandardButton.Cancel:
            return False
        if answer == QMessageBox.StandardButton.Save:
            return self.save()
        self.autosaves.clear()  # discarded
        return True

    def _dirty(self) -> bool:
        return self.state.project is not None and (
            not self.state.undo_stack.is_clean() or self.state.dirty_recovered
        )

    def _new_dialog(self) -> None:
        from embryo_viewer.app.new_dialog import NewProjectDialog

        dialog = NewProjectDialog(self)
        if dialog.exec():
            self.new_project(*dialog.paths())

    def _fill_recent(self) -> None:
        self.recent_menu.clear()
        items = read_recent()
        if not items:
            self.recent_menu.addAction("(none)").setEnabled(False)
        for path in items:
            act = self.recent_menu.addAction(str(path))
            act.triggered.connect(lambda _c=False, path=path: self.open_path(path))

    def _on_project(self) -> None:
        p = self.state.project
        assert p is not None
        self.setWindowTitle(f"embryo-viewer — {p.path.name if p.path else 'new project'}")
        self.panes["source"].set_mesh(p.source.V, p.source.F, reset_camera=False)
        self.panes["intermediate"].set_mesh(p.source.V, p.source.F, reset_camera=False)
        self.panes["target"].set_mesh(p.target.V, p.target.F, reset_camera=False)
        s0, s1 = (
            p.extra.get("_side_extra", {}).get("source", {}),
            p.extra.get("_side_extra", {}).get("target", {}),
        )
        if self.chain is not None:
            self.setWindowTitle(f"embryo-viewer — {self.chain.path.name} ({p.path.name})")
            self.stage_label.setText(self.chain.label(self.chain_time()))
        elif "stage" in s0 and "stage" in s1:
            self.stage_label.setText(f"Carnegie stage {s0['stage']} → {s1['stage']}")
        else:
            self.stage_label.setText("")
        self._refresh_strip(new_mesh=True)
        self.true_size.apply()
        if self.true_size.on:
            self.true_size.frame()
        elif self._keep_camera:  # the next pair of a chain: same view direction, re-framed
            cam = self.panes["source"].plotter.camera
            view = np.array(cam.position) - np.array(cam.focal_point)
            self.reset_view(view=view / np.linalg.norm(view), up=np.array(cam.up))
        else:
            self.reset_view()
        self._show_landmarks()
        self._show_partitions()

    def start_fit(self) -> None:
        if self.state.project is None or (self.worker is not None and self.worker.isRunning()):
            return
        n = len(self.state.project.landmarks)
        if n < 4:
            self.statusBar().showMessage(
                f"The fit needs at least 4 landmark pairs; the project has {n}. "
                "Use Place landmarks: click the source, then the target."
            )
            return
        saved = self.state.undo_stack.is_clean() and not self.state.dirty_recovered
        self.worker = FitWorker(self.state.project, saved=saved)
        self.worker.progress.connect(self._on_progress)
        self.worker.finished_ok.connect(self._on_fitted)
        self.worker.failed.connect(self._on_fit_failed)
        self.worker.note.connect(self._on_cache_note)
        self.worker.cancelled.connect(self._on_fit_cancelled)
        self.worker.finished.connect(self._fit_done)
        self._show_busy(0)
        self.statusBar().showMessage("Fitting W' in all 6 orders and building the morph…")
        self.worker.start()

    def _on_fitted(self, morphs: dict) -> None:
        assert self.worker is not None
        self.state.set_morphs(morphs, self.worker.proxy)

    def cancel_fit(self) -> None:
        if self.video is not None:
            self.video.cancel()
        if self.worker is not None:
            self.worker.cancel()
        if self.chain_worker is not None:
            self.chain_worker.cancel()

    def _on_progress(self, done: int, total: int, what: str) -> None:
        self.progress.setRange(0, total)
        self.progress.setValue(done)
        self.statusBar().showMessage(f"Fitting: {what} ({done}/{total})")

    def _on_fit_failed(self, message: str) -> None:
        QMessageBox.warning(self, "The fit failed", message)
        self.statusBar().showMessage("The fit failed: " + message)

    def _on_cache_note(self, message: str) -> None:
        """A saved build that could not be used (or a new one not saved): said in the
        status bar with the fit's summary."""
        self._cache_note = message
        self.statusBar().showMessage(message, 15000)

    def _on_fit_cancelled(self) -> None:
        self.statusBar().showMessage("Fit cancelled")

    def _show_busy(self, total: int) -> None:
        """The progress bar (``total`` steps; 0: busy, without steps) and *Cancel*."""
        self.progress.setRange(0, total)
        self.progress.show()
        self.cancel_button.show()

    def _fit_done(self) -> None:
        self.progress.hide()
        self.cancel_button.hide()

    def _on_morphs(self) -> None:
        morphs = self.state.morphs
        if not morphs:
            return
        if self.state.proxy is not None:
            stand_in = self.state.proxy[0]
            self.panes["intermediate"].set_proxy(
                self.state.proxy_positions(self._shown_method()), stand_in.faces
            )
        fit = getattr(morphs["proposed"], "fit", None)
        if fit is not None:
            chosen = trajectory_summary(morphs["proposed"])
            worker = self.worker
            origin = " (the saved build)" if worker is not None and worker.cached else ""
            note, self._cache_note = self._cache_note, ""
            message = f"{fit_summary(fit)}{origin}. {chosen}" + (f" — {note}" if note else "")
            self.statusBar().showMessage(message, 15000)
            self.method_box.setToolTip(trajectory_reasons(morphs["proposed"]))
        pairs = self.state.observed_edges
        if len(pairs) == 0:
            from embryo_viewer.figures import choose_observed_edges

            assert self.state.project is not None
            pairs = choose_observed_edges(morphs["linear"], self.state.project.source, 4, 50)
            self.state.observed_edges = pairs
        self.fig4.set_data(morphs, pairs)
        self.fig4.set_cursor(self.state.t)
        self._refresh_intermediate()
        self._show_edges()
        self._refresh_strip(new_mesh=True)

    # ------------------------------------------------------------------ landmarks
    def _set_placing(self, on: bool) -> None:
        if on:
            self.state.set_tool("place")
        elif self.state.tool == "place":
            self.state.set_tool("navigate")

    _TOOL_HINTS = {
        "navigate": "",
        "place": "Placing landmarks: click the source surface, then the target surface",
        "move": "Moving landmarks: drag a landmark along its surface",
        "paint": "Brush: drag on the source or target to paint the selected partition",
        "erase": "Eraser: drag on the source or target to unassign faces",
        "fill": "Fill: click a region of the source or target",
        "edges": "Observed edges: click near an edge of the source to add or remove it",
    }

    def _on_tool(self, tool: str) -> None:
        self.tool_actions[tool].setChecked(True)
        lb = self.landmark_dock.place_button
        lb.blockSignals(True)
        lb.setChecked(tool == "place")
        lb.blockSignals(False)
        on = tool != "navigate"
        for side in ("source", "target"):
            self.panes[side].set_mouse_handler(self._handler(side) if on else None)
        if tool in ("paint", "erase", "fill"):
            self.partition_dock.show_box.setChecked(True)
            self.partition_dock.raise_()
        self.statusBar().showMessage(self._TOOL_HINTS[tool])

    def _handler(self, side: str):  # type: ignore[no-untyped-def]
        def handle(kind: str, point: np.ndarray, face: int) -> None:
            tool = self.state.tool
            if tool == "place" and kind == "press":
                self.state.place(side, point)
            elif tool in ("paint", "erase", "fill"):
                self.state.stroke(kind, side, point, face)
            elif tool == "move":
                self._drag_landmark(side, kind, point)
            elif tool == "edges" and kind == "press" and side == "source":
                from embryo_viewer.core.select import nearest_edge

                assert self.state.project is not None
                self.state.toggle_observed_edge(
                    *nearest_edge(self.state.project.source, face, point)
                )

        return handle

    def _drag_landmark(self, side: str, kind: str, point: np.ndarray) -> None:
        if kind == "press":
            k = self.state.nearest_landmark(side, point)
            self._drag = None if k is None else (k, side, point)
        elif self._drag is not None and self._drag[1] == side:
            k = self._drag[0]
            self._drag = (k, side, point)
            if kind == "release":
                self._drag = None
                self.state.move_landmark(k, side, point)
        self._show_landmarks()

    _drag: tuple[int, str, np.ndarray] | None = None

    # ------------------------------------------------------------------ partitions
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

    # ------------------------------------------------------------------ observed edges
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
        for side in ("source", "target"):
            pts, idx = p.side_points(side)
            names = [p.landmarks[i].name for i in idx]
            if self._drag is not None and self._drag[1] == side and self._drag[0] in idx:
                pts[idx.index(self._drag[0])] = self._drag[2]  # where the drag is now
            if side == "source" and self.state.pending_source is not None:
                pts = np.vstack([pts, self.state.pending_source[None]])
                idx = [*idx, len(p.landmarks)]
                names = [*names, "(new)"]
            # (true size: a picture of growth; the labels would not follow the scale)
            if (side == "source" and self.compare_box.isChecked()) or self.true_size.on:
                pts, idx, names = np.zeros((0, 3)), [], []
            self.panes[side].show_landmarks(pts, names, idx, self.state.selected)

    def _on_stale(self, stale: bool) -> None:
        if stale:
            self.statusBar().showMessage("Landmarks edited: the fit is stale (Fit → Fit again)")

    # ------------------------------------------------------------------ timeline
    def _on_slider(self, value: int) -> None:
        """A new slider value. While the slider is dragged the values coalesce: the
        latest is shown once the window has drawn the one before (none queue up behind
        a slow render); a click, a key or a program moves the view at once."""
        self._slider_value = value
        if self.slider.isSliderDown():
            if not self._slider_timer.isActive():
                self._slider_timer.start()
            return
        self._apply_slider()

    def _drag_started(self) -> None:
        """A large mesh is dragged as its stand-in (plain colours, one method shown)."""
        pane = self.panes["intermediate"]
        if (
            self.state.proxy is not None
            and self.colour_box.currentText() == "plain"
            and not self.compare_box.isChecked()
        ):
            pane.update_proxy_points(self.state.proxy_positions(self._shown_method()))
            pane.show_proxy(True)

    def _drag_ended(self) -> None:
        """The last dragged value, on the whole mesh, with its numbers."""
        self._apply_slider()
        pane = self.panes["intermediate"]
        if pane.proxy_shown:
            pane.show_proxy(False)
            self._refresh_intermediate()
        self._refresh_labels()
        self.fig4.set_cursor(self.state.t)

    def _apply_slider(self) -> None:
        value = self._slider_value
        if value is None:
            return
        self._slider_value = None
        if self.chain is not None:
            self.set_chain_time(value / SLIDER_STEPS)
        else:
            self.state.set_t(value / SLIDER_STEPS)

    def _on_t(self, t: float) -> None:
        self.slider.blockSignals(True)
        self.slider.setValue(round((self.chain_time() if self.chain else t) * SLIDER_STEPS))
        self.slider.blockSignals(False)
        self._refresh_intermediate()  # with the labels, unless the slider is dragged
        if self.slider.isSliderDown():
            if not self._labels_timer.isActive():
                self._labels_timer.start()
        # the plot's cursor follows at most 10 times a second (5 while dragging): even
        # blitted, a repaint of the plot costs a good part of a pane's render
        elif not self._cursor_timer.isActive():
            self._cursor_timer.start()

    def _drag_tick(self) -> None:
        """While the slider is dragged: the numbers and the plot's cursor, 5 times a second."""
        self._refresh_labels()
        self.fig4.set_cursor(self.state.t)

    def _refresh_labels(self) -> None:
        """The numbers shown for t: the t box, the panes' titles, the stage label."""
        t = self.state.t
        if self.chain is not None:
            self.stage_label.setText(self.chain.label(self.chain_time()))
            if self.true_size.on:
                # the stage on one line, age and length on the next (narrow panes)
                label = self.chain.plain_label(self.chain_time()).replace(", ", "\n", 1)
                self.panes["intermediate"].set_caption(label)
        self.t_box.blockSignals(True)
        self.t_box.setValue(t)
        self.t_box.blockSignals(False)
        if not self.state.morphs:
            return
        if self.compare_box.isChecked():
            self.panes["source"].title.setText(f"Linear W(t), t = {t:.3f}")
        method = self._shown_method()
        self.panes["intermediate"].title.setText(f"Intermediate W(t), {method}, t = {t:.3f}")

    def _refresh_intermediate(self) -> None:
        """The intermediate pane (and in compare mode the linear one) at the current t."""
        if not self.state.morphs:
            return
        pane = self.panes["intermediate"]
        method = self._shown_method()
        if self.true_size.on:
            self.true_size.apply()
        if pane.proxy_shown:
            pane.update_proxy_points(self.state.proxy_positions(method))
            return
        if self.colour_box.currentText() == "change rate":
            pane.update_scalars(self._rates(method))
        pane.update_points(self.state.positions(method))
        if self.compare_box.isChecked():
            self.panes["source"].update_points(self.state.positions("linear"))
        if not self.slider.isSliderDown():
            self._refresh_labels()

    def _shown_method(self) -> str:
        """The method of the intermediate pane: the method box's, and in compare mode
        (against linear) proposed when the box says linear."""
        if self.compare_box.isChecked() and self.state.method == "linear":
            return "proposed"
        return self.state.method

    def _rates(self, method: str) -> np.ndarray:
        """Per-vertex change rate of the intermediate at the current t (from the core)."""
        from embryo_viewer.core.criterion import vertex_rates

        p = self.state.project
        assert p is not None
        t0 = min(self.state.t, 0.99)
        morph = self.state.morphs[method]
        return vertex_rates(morph.evaluate(t0), morph.evaluate(t0 + 0.01), p.source.edges)

    def _recolour(self) -> None:
        mode = self.colour_box.currentText()
        pane = self.panes["intermediate"]
        if not self.state.morphs or self.state.project is None:
            return
        method = self._shown_method()
        if mode == "plain":
            pane.set_colouring(None)
        elif mode == "change rate":
            r = self._rates(method)
            lim = float(np.percentile(np.abs(r), 99)) or 1e-6
            pane.set_colouring(r, "RdBu_r", (-lim, lim), "change rate per 1/100 of t")
        else:
            from embryo_viewer.core.criterion import vertex_flags

            p = self.state.project
            crit = self.state.morphs[method].evaluate_criterion(p.source.edges, steps=50)
            flags = vertex_flags(~crit.monotone, p.source.edges, p.source.n_vertices)
            pane.set_colouring(
                flags.astype(float),
                "coolwarm",
                (0.0, 1.0),
                f"non-monotone edges ({crit.non_monotone_edges} of {crit.edges})",
            )
        self._refresh_intermediate()

    def _set_compare(self, on: bool) -> None:
        p = self.state.project
        if p is None:
            return
        if on:  # the source pane shows linear W(t): its landmarks would float, tools are off
            self.state.set_tool("navigate")
            self.strip_box.setChecked(False)
            self.panes["source"].show_landmarks(np.zeros((0, 3)), [])
        else:
            self.panes["source"].update_points(p.source.V)
            self.panes["source"].title.setText("Source")
            self._show_landmarks()
        self._recolour()

    STRIP_TIMES = (0.0, 0.4, 0.6, 1.0)

    def set_strip(self, on: bool) -> None:
        """Show the strip of four panes at :data:`STRIP_TIMES` (current method) or the
        three panes."""
        if on:
            self.compare_box.setChecked(False)
            self.state.set_tool("navigate")
            if not self.strip_panes:
                row = QSplitter(Qt.Orientation.Horizontal)
                self.strip_panes = [MeshPane(f"t = {t:g}") for t in self.STRIP_TIMES]
                for pane in self.strip_panes:
                    row.addWidget(pane)
                self.views.addWidget(row)
                self._link_cameras(self.strip_panes)
        self.views.setCurrentIndex(1 if on else 0)
        if on:
            self._refresh_strip(new_mesh=True)
        self.reset_view()

    def _refresh_strip(self, new_mesh: bool = False) -> None:
        if self.views.currentIndex() != 1 or self.state.project is None:
            return
        p = self.state.project
        morph = self.state.morphs.get(self.state.method)
        for pane, t in zip(self.strip_panes, self.STRIP_TIMES, strict=True):
            if new_mesh or pane.mesh is None or pane.mesh.n_points != p.source.n_vertices:
                pane.set_mesh(p.source.V, p.source.F, reset_camera=False)
            if morph is not None:
                pane.update_points(morph.evaluate(t))
                pane.title.setText(f"{self.state.method}, t = {t:g}")
            else:
                pane.title.setText(f"t = {t:g} (not fitted yet)")

    def _toggle_play(self, on: bool) -> None:
        self.play_button.setText("Pause" if on else "Play")
        if on:
            self._play.start()
        else:
            self._play.stop()

    def _tick(self) -> None:
        speed = float(self.speed_box.currentText().rstrip("x"))
        step = speed * 0.033 / 4.0  # one pair in 4 s at 1x
        if self.chain is not None:
            T = self.chain_time() + step
            ready = max(self.chain_pairs, default=0) + 1  # play on as far as pairs are fitted
            self.set_chain_time(T if T <= min(self.chain.span, ready) else 0.0)  # loop
            return
        t = self.state.t + step
        self.state.set_t(t if t <= 1.0 else 0.0)  # loop

    # ------------------------------------------------------------------ files
    def _open_dialog(self) -> None:
        path, _ = QFileDialog.getOpenFileName(
            self, "Open project", "", "Projects and chains (*.evp.json *.evc.json *.json)"
        )
        if path:
            self.open_path(path)

    def _save_as_dialog(self) -> None:
        if self.state.project is None:
            return
        path, _ = QFileDialog.getSaveFileName(self, "Save project as", "", "Projects (*.evp.json)")
        if path:
            self.save_as(path)

    def save_as(self, path: str | os.PathLike[str]) -> bool:
        """Save under a new name (atomic); the project then belongs to that file."""
        self.state.end_stroke()  # a stroke in progress is saved as painted so far
        p = self.state.project
        if p is None:
            return False
        try:
            save_project(p, path)
        except (InputError, OSError) as exc:
            QMessageBox.critical(self, "Cannot save", str(exc))
            return False
        self._saved(p.path)
        return True

    def _saved(self, path) -> None:  # type: ignore[no-untyped-def]
        self.state.undo_stack.set_clean()
        self.state.dirty_recovered = False
        self.autosaves.clear()
        add_recent(path)
        self.setWindowTitle(f"embryo-viewer — {path.name}")
        self.statusBar().showMessage(f"Saved {path}", 5000)

    def save(self) -> bool:
        """Save to the project's own file (atomic); Save As when it has none."""
        self.state.end_stroke()  # a stroke in progress is saved as painted so far
        p = self.state.project
        if p is None:
            return False
        if p.path is None:
            self._save_as_dialog()
            return self.state.undo_stack.is_clean()
        try:
            save_project(p)
        except (InputError, OSError) as exc:
            QMessageBox.critical(self, "Cannot save", str(exc))
            return False
        self._saved(p.path)
        return True

    def _on_undo_index(self, _index: int) -> None:
        self._show_undo()
        self.autosave()

    def _show_undo(self) -> None:
        """The Undo and Redo items name the edit they take back or make again."""
        stack = self.state.undo_stack
        for action, verb, can, text in (
            (self.undo_action, "&Undo", stack.can_undo(), stack.undo_text()),
            (self.redo_action, "&Redo", stack.can_redo(), stack.redo_text()),
        ):
            action.setEnabled(can)
            action.setText(f"{verb} {text}" if can else verb)

    def autosave(self) -> None:
        """Write the unsaved edits to this window's autosave
        (:mod:`~embryo_viewer.io.recovery`)."""
        if not self._dirty():  # saved, or every edit undone: nothing to recover
            self.autosaves.clear()
            return
        try:
            self.autosaves.write(self.state.project)
        except (OSError, InputError) as exc:
            self.statusBar().showMessage(f"Autosave failed: {exc}", 10000)

    def _offer_recovery(self) -> bool:
        """Offer back the unsaved work windows that did not close cleanly left behind,
        newest first; recover the first one accepted. What cannot be loaded is moved
        aside (never deleted) and the message says where; what is neither recovered
        nor declined stays for the next start."""
        found = orphans(self.autosaves.folder)
        recovered = False
        for k, orphan in enumerate(found):
            if recovered:
                orphan.release()  # offered at the next start
                continue
            answer = QMessageBox.question(
                self,
                "Recover unsaved work?",
                f"A window of embryo-viewer did not close cleanly. Recover {orphan.describe()}?"
                + (f"\n({len(found) - k - 1} more after this one.)" if k + 1 < len(found) else ""),
                QMessageBox.StandardButton.Yes
                | QMessageBox.StandardButton.No
                | QMessageBox.StandardButton.Cancel,
            )
            if answer == QMessageBox.StandardButton.No:
                orphan.discard()
            elif answer == QMessageBox.StandardButton.Yes:
                recovered = self._recover(orphan)
            else:
                orphan.release()
        return recovered

    def _recover(self, orphan: Orphan) -> bool:
        try:
            project = orphan.load()
        except InputError as exc:
            kept = orphan.set_aside()
            QMessageBox.critical(
                self, "Cannot recover", f"{exc}\n\nThe autosave is kept at {kept}."
            )
            return False
        self.state.set_project(project)
        self.state.landmarks_edited()
        self.state.dirty_recovered = True
        try:  # this window's autosave holds the work before the old one goes
            self.autosaves.write(project)
        except (OSError, InputError) as exc:
            orphan.release()
            self.statusBar().showMessage(f"Autosave failed: {exc}", 10000)
        else:
            orphan.discard()
        self.start_fit()
        return True

    def _screenshot_dialog(self) -> None:
        from PySide6.QtWidgets import QInputDialog

        what, ok = QInputDialog.getItem(
            self,
            "Export screenshot",
            "What to export:",
            ["all panes", "source", "intermediate", "target", "whole window"],
            0,
            False,
        )
        if not ok:
            return
        path, _ = QFileDialog.getSaveFileName(self, "Export screenshot", "", "PNG (*.png)")
        if path:
            self.export_screenshot(path, what)

    def _video_dialog(self) -> None:
        if self.state.project is None and self.chain is None:
            return
        path, _ = QFileDialog.getSaveFileName(self, "Export video", "", "Video (*.mp4 *.gif)")
        if path:
            self.export_video(path)

    def export_video(self, path: str | os.PathLike[str], options: list[str] | None = None) -> bool:
        """Write a video of the chain, or of the project as it is now (its unsaved edits
        too: a copy of it is written beside this window's autosave), to ``path`` in a
        child process, with progress and cancel. ``options``: more of the video
        command's options (default: the method shown, and compare mode)."""
        if self.video is not None:
            self.statusBar().showMessage("A video is being written already", 5000)
            return False
        source: str | Project | None = self.state.project
        if self.chain is not None:
            source = str(self.chain.path)
        if source is None:
            return False
        if options is None:
            compare = self.compare_box.isChecked()
            options = ["--compare"] if compare else ["--method", self.state.method]
        # not *.evp.json: never taken for an autosave to recover
        copy = self.autosaves.folder / f"video-{self.autosaves.id}.project.json"
        try:
            self.video = VideoExport(source, str(path), options, copy_to=copy)
        except OSError as exc:
            QMessageBox.critical(self, "Cannot export the video", str(exc))
            return False
        self.video.progress.connect(self._on_video_progress)
        self.video.finished_ok.connect(self._video_done)
        self.video.failed.connect(self._video_failed)
        self._show_busy(0)
        self.statusBar().showMessage(f"Writing the video {Path(path).name}: fitting…")
        self.video.start()
        return True

    def _on_video_progress(self, done: int, total: int) -> None:
        self.progress.setRange(0, total)
        self.progress.setValue(done)
        self.statusBar().showMessage(f"Writing the video: frame {done} of {total}")

    def _video_finished(self) -> None:
        self.progress.hide()
        self.cancel_button.hide()
        self.video = None

    def _video_done(self, path: str) -> None:
        self._video_finished()
        self.statusBar().showMessage(f"Wrote {path}", 10_000)

    def _video_failed(self, message: str) -> None:
        self._video_finished()
        if message == "cancelled":
            self.statusBar().showMessage("Video cancelled", 5000)
            return
        self.statusBar().showMessage("The video failed: " + message)
        QMessageBox.warning(self, "The video failed", message)

    def export_screenshot(self, path: str | os.PathLike[str], what: str = "all panes") -> None:
        """Save the panes shown ("all panes"), one pane, or the whole window as a PNG."""
        if what == "whole window":
            widget: QWidget = self
        elif what == "all panes":
            widget = self.views.currentWidget()
        else:
            widget = self.panes[what]
        for pane in [*self.panes.values(), *self.strip_panes]:
            pane.flush()  # what is waiting to be drawn is in the picture
        if not widget.grab().save(str(Path(path))):
            QMessageBox.critical(self, "Cannot save the screenshot", f"{path}: not written")

    def closeEvent(self, event) -> None:  # type: ignore[no-untyped-def]  # noqa: N802
        if self._dirty():
            answer = QMessageBox.question(
                self,
                "Unsaved changes",
                "Save the changes to the project before closing?",
                QMessageBox.StandardButton.Save
                | QMessageBox.StandardButton.Discard
                | QMessageBox.StandardButton.Cancel,
            )
            if answer == QMessageBox.StandardButton.Cancel:
                event.ignore()
                return
            if answer == QMessageBox.StandardButton.Save and not self.save():
                event.ignore()
                return
        self.autosaves.close()
        self._play.stop()
        self._autosave_timer.stop()
        if getattr(self, "_undo_wired", False):  # a second close has nothing to undo
            self._undo_wired = False
            self.state.undo_stack.index_changed.disconnect(self._on_undo_index)
        if self.worker is not None and self.worker.isRunning():
            self.worker.cancel()
            self.worker.wait(30000)
        if self.video is not None:
            self.video.cancel()
            self.video.wait()
        if self.loader is not None and self.loader.isRunning():
            self.loader.loaded.disconnect()
            self.loader.wait(60_000)  # reading is bounded by the file sizes
        self._leave_chain()
        for pane in [*self.panes.values(), *self.strip_panes]:
            pane.close()
        super().closeEvent(event)
