"""The main window: Source | Intermediate W(t) | Target, the timeline, the docks.

The window lays the widgets out and shows the document
(:class:`~embryo_viewer.app.document.state.AppState`): its panes, landmarks,
partitions, observed edges and W(t). What happens lives in controllers, each in its
own module of this package: the cameras (:mod:`.camera_link`), the files
(:mod:`.files`), the fit (:mod:`.fit_control`), chains (:mod:`.chain_mode`), the
slider and playback (:mod:`.playback`), the tools (:mod:`.tool_control`), true size
(:mod:`.true_size`) and exports (:mod:`.exports`).
"""

from __future__ import annotations

import os

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QMainWindow, QSplitter, QStackedWidget, QVBoxLayout, QWidget

from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.qt.camera_link import CameraLink
from embryo_viewer.app.qt.chain_mode import ChainMode
from embryo_viewer.app.qt.document_view import DocumentView
from embryo_viewer.app.qt.exports import Exports
from embryo_viewer.app.qt.fig4_dock import Fig4Dock
from embryo_viewer.app.qt.files import DocumentFiles
from embryo_viewer.app.qt.fit_control import FitControl
from embryo_viewer.app.qt.landmark_dock import LandmarkDock
from embryo_viewer.app.qt.panes import MeshPane
from embryo_viewer.app.qt.partition_dock import PartitionDock
from embryo_viewer.app.qt.playback import Playback
from embryo_viewer.app.qt.status import StatusArea
from embryo_viewer.app.qt.timeline_bar import TimelineBar
from embryo_viewer.app.qt.tool_control import ToolControl
from embryo_viewer.app.qt.true_size import TrueSize

__all__ = ["MainWindow"]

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
        self.view = DocumentView(self, self.state)
        self.true_size_action = QAction("&True size (chain)", self, checkable=True)
        self.true_size = TrueSize(
            self.true_size_action,
            self.panes,
            self.state,
            self.reset_view,
            self.view.true_size_changed,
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
        self.playback = Playback(self.state, self.timeline, self.chain_mode, self.view)
        self.files = DocumentFiles(self, self.state, self.status, self.fits, self.chain_mode)
        self.exports = Exports(
            self,
            self.state,
            self.status,
            self.chain_mode,
            self.files.autosaves,
            self._widget_of,
            self._every_pane,
            true_size=lambda: self.true_size.on,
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
            self.view.show_landmarks,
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
        export = file_menu.addMenu("&Export")
        export.addAction(self._action("&Screenshot…", self.exports.screenshot_dialog))
        export.addAction(self._action("&Video…", self.exports.video_dialog))
        export.addAction(
            self._action("3D &animation (web page, glTF)…", self.exports.animation_dialog)
        )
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
        self.colour_box.currentTextChanged.connect(s.view.set_colour)
        self.compare_box.toggled.connect(s.view.set_compare)
        self.strip_box.toggled.connect(s.view.set_strip)
        s.undo_stack.index_changed.connect(self._on_undo_index)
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
        """The widget of a screenshot (:data:`~embryo_viewer.app.qt.exports.SCREENSHOTS`)."""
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

    def export_animation(
        self, path: str | os.PathLike[str], options: list[str] | None = None
    ) -> bool:
        return self.exports.export_animation(path, options)

    def export_screenshot(self, path: str | os.PathLike[str], what: str = "all panes") -> bool:
        return self.exports.screenshot(path, what)

    def chain_time(self) -> float:
        return self.chain_mode.time()

    def set_chain_time(self, T: float) -> None:
        self.chain_mode.set_time(T)

    def set_strip(self, on: bool) -> None:
        self.state.view.set_strip(on)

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
        self.view.stop()
        self.exports.stop()
        self.chain_mode.leave()
        for pane in self._every_pane():
            pane.close()
        super().closeEvent(event)
