"""The app's document model: what is open, how it is edited and where the timeline is.

Qt-free: its events are :class:`~embryo_viewer.app.document.events.Event` objects and its undo
stack an :class:`~embryo_viewer.app.document.events.UndoStack`, so everything an edit does can
be tested without a window (``tests/app/test_document.py``). The widgets observe it
and call its methods; the tool handlers of the panes turn mouse events into its
``place``, ``stroke``, ``move_landmark`` and ``toggle_observed_edge``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from embryo_viewer.app.document.edits import (
    AddLandmark,
    MoveLandmark,
    PaintFaces,
    RemoveLandmark,
    RemovePartition,
    RenameLandmark,
    SetMendFolds,
    SetObservedEdges,
    SetPartitionName,
)
from embryo_viewer.app.document.events import Event, UndoStack
from embryo_viewer.app.document.measures import Judged
from embryo_viewer.app.document.view_state import ViewState
from embryo_viewer.builds import Built, StandIn
from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.evaluate.criterion import vertex_rates
from embryo_viewer.core.geometry.closest import closest_points
from embryo_viewer.core.geometry.select import brush_faces, fill_faces
from embryo_viewer.core.morph.morph import METHODS, Morph
from embryo_viewer.io.project import Landmark, Project

__all__ = ["TOOLS", "AppState"]

#: the mouse tools: camera only, landmark pairs, landmark dragging, partition
#: brush / eraser / fill, observed-edge picking
TOOLS = ("navigate", "place", "move", "paint", "erase", "fill", "edges")
#: the label of faces that belong to no partition (the eraser's)
UNASSIGNED = -1


class AppState:
    """Project, built morphs, time t in [0, 1] and the method shown.

    Events (each an :class:`~embryo_viewer.app.document.events.Event`):
        project_changed(): a project was opened (morphs are not built yet).
        morphs_changed(): the morphs were (re)built, or cleared.
        t_changed(float): the time moved.
        method_changed(str): "proposed", "linear" or "arap".
        stale_changed(bool): edits after a fit make it stale.
        landmarks_changed(): landmarks were added, moved, renamed or removed.
        partitions_changed(): labels or partition names changed (an undo step).
        partitions_painted(str): labels of one side changed during a stroke (live).
        observed_edges_changed(): the Fig. 4 edges changed.
        mend_folds_changed(bool): the morphs are to mend pleats too (or not).
        tool_changed(str): one of :data:`TOOLS`.
        pending_changed(): a placed source point waits for its target, or no longer.
        selection_changed(): the landmarks selected in the table changed.

    How it is shown (compare mode, the strip, the colouring) is ``view``, a
    :class:`~embryo_viewer.app.document.view_state.ViewState` with events of its own.
    """

    def __init__(self) -> None:
        self.project_changed = Event()
        self.morphs_changed = Event()
        self.t_changed = Event()
        self.method_changed = Event()
        self.stale_changed = Event()
        self.landmarks_changed = Event()
        self.pending_changed = Event()
        self.partitions_changed = Event()
        self.partitions_painted = Event()
        self.observed_edges_changed = Event()
        self.mend_folds_changed = Event()
        self.tool_changed = Event()
        self.selection_changed = Event()
        self.view = ViewState(lambda: self.set_tool("navigate"))
        self.project: Project | None = None
        self.morphs: dict[str, Morph] = {}
        #: what the slider drags for a large source (builds.stand_in_of; None)
        self.stand_in: StandIn | None = None
        #: where the morphs came from (None: set without a build, as a chain's pair)
        self.build: Built | None = None
        self.t = 0.0
        self.method = "proposed"
        self.stale = False
        self.observed_edges = np.zeros((0, 2), dtype=np.int64)
        self.undo_stack = UndoStack()
        #: the judged non-monotone edges by method, with the morph they are of
        self._judged: dict[str, tuple[Any, Judged]] = {}
        self.pending_source: np.ndarray | None = None  # a placed source point awaiting its target
        self.tool = "navigate"
        self.selected: list[int] = []  # landmark indices selected in the table
        self.dirty_recovered = False  # unsaved work the undo stack does not know (recovered, new)
        self.current_partition = 0
        self.brush_radius = 0.03  # fraction of the mesh's bounding-box diagonal
        self._stroke: dict[str, Any] | None = None

    def set_tool(self, tool: str) -> None:
        if tool not in TOOLS:
            raise ValueError(f"unknown tool {tool!r}")
        if tool != self.tool:
            self.tool = tool
            if tool != "place" and self.pending_source is not None:
                self.pending_source = None
                self.pending_changed.emit()
            self.tool_changed.emit(tool)

    def mesh(self, side: str):  # type: ignore[no-untyped-def]
        assert self.project is not None
        return self.project.source if side == "source" else self.project.target

    def set_mend_folds(self, value: bool) -> None:
        """Mend the pleats when the morphs are next built (slower), or not; undoable."""
        if self.project is not None and bool(value) != self.project.mend_folds:
            self.undo_stack.push(SetMendFolds(self, value))

    def edited(self) -> None:
        """Called by the undo commands after any edit that invalidates the fit."""
        self.stale = True
        self.stale_changed.emit(True)

    def partitions_edited(self) -> None:
        """Called by the undo commands after they change labels or partition names."""
        self.edited()
        self.partitions_changed.emit()

    def observed_edges_edited(self, edges: np.ndarray) -> None:
        """Called by the undo commands with the new Fig. 4 edges (q, 2)."""
        self.observed_edges = np.array(edges, dtype=np.int64).reshape(-1, 2)
        if self.project is not None:
            self.project.observed_edges = np.array(self.observed_edges)
        self.observed_edges_changed.emit()

    def mend_folds_edited(self, value: bool) -> None:
        """Called by the undo commands when the pleat setting changes."""
        assert self.project is not None
        self.project.mend_folds = value
        self.mend_folds_changed.emit(value)
        self.edited()

    # ------------------------------------------------------------------ partitions
    def ensure_partitions(self) -> PartitionSpec:
        """The project's partitions, created as one partition per side when it has none."""
        assert self.project is not None
        if self.project.partitions is None:
            p = self.project
            self.project.partitions = PartitionSpec(
                np.zeros(p.source.n_faces, dtype=np.int64),
                np.zeros(p.target.n_faces, dtype=np.int64),
                {0: "whole surface"},
            )
        return self.project.partitions

    def partition_ids(self) -> list[int]:
        """Ids in use or named, sorted (one implicit partition 0 without partitions)."""
        if self.project is None:
            return []
        spec = self.project.partitions
        if spec is None:
            return [0]
        used = set(np.unique(spec.source).tolist()) | set(np.unique(spec.target).tolist())
        return sorted(k for k in used | set(spec.names) if k >= 0)

    def stroke(self, kind: str, side: str, point: np.ndarray, face: int) -> None:
        """A partition tool event on the ``side`` surface (a Qt-free tool event).

        ``paint`` gives the faces under the brush the current partition, ``erase``
        unassigns them, ``fill`` gives the current partition to the connected region
        of the clicked face's label. Labels change live; the whole stroke (press to
        release) becomes one undo step.
        """
        if self.project is None or self.tool not in ("paint", "erase", "fill"):
            return
        spec = self.ensure_partitions()
        labels = spec.source if side == "source" else spec.target
        mesh = self.mesh(side)
        if kind == "press":
            self._stroke = {"side": side, "before": labels.copy()}
        if self._stroke is None or self._stroke["side"] != side:
            return
        if kind in ("press", "move"):
            if self.tool == "fill":
                faces = fill_faces(mesh, labels, face) if kind == "press" else None
            else:
                faces = brush_faces(mesh, face, point, self.brush_radius * mesh.bbox_diagonal)
            if faces is not None and len(faces):
                value = UNASSIGNED if self.tool == "erase" else self.current_partition
                labels[faces] = value
                if self.current_partition not in spec.names and value >= 0:
                    spec.names[value] = f"partition {value}"
                self.partitions_painted.emit(side)
        if kind == "release":
            self.end_stroke()

    def end_stroke(self) -> None:
        """Make the stroke in progress (if any) its undo step now: a save in the middle
        of a stroke saves what is painted, and the edit is on the undo stack."""
        if self._stroke is None or self.project is None or self.project.partitions is None:
            self._stroke = None
            return
        side, before = self._stroke["side"], self._stroke["before"]
        self._stroke = None
        labels = getattr(self.project.partitions, side)
        changed = np.flatnonzero(before != labels)
        if changed.size:
            self.undo_stack.push(
                PaintFaces(self, side, changed, before[changed], labels[changed].copy())
            )

    def add_partition(self, name: str | None = None) -> int:
        self.ensure_partitions()
        pid = max([*self.partition_ids(), -1]) + 1
        self.undo_stack.push(SetPartitionName(self, pid, name or f"partition {pid}"))
        self.current_partition = pid
        return pid

    def rename_partition(self, pid: int, name: str) -> None:
        spec = self.ensure_partitions()
        if name and name != spec.names.get(pid):
            self.undo_stack.push(SetPartitionName(self, pid, name))

    def remove_partition(self, pid: int) -> None:
        """Unassign the faces of partition ``pid`` on both sides and forget its name."""
        self.ensure_partitions()
        self.undo_stack.push(RemovePartition(self, pid))

    # ------------------------------------------------------------------ observed edges
    def shown_observed_edges(self) -> np.ndarray:
        """(k, 2) int64 the edges Fig. 4 shows: the user's, else (once the morphs are
        built) the 4 most non-monotone under linear, kept for the view but not saved
        with the project (they are no edit)."""
        if len(self.observed_edges) == 0 and self.morphs and self.project is not None:
            from embryo_viewer.core.evaluate.observed import choose_observed_edges

            linear = self.morphs["linear"].evaluate
            self.observed_edges = choose_observed_edges(linear, self.project.source, 4, 50)
        return self.observed_edges

    def toggle_observed_edge(self, i: int, j: int) -> None:
        """Add the source edge (i, j) to the Fig. 4 edges, or remove it when present."""
        pair = (min(i, j), max(i, j))
        cur = [tuple(sorted(map(int, e))) for e in self.observed_edges]
        new = [e for e in cur if e != pair] if pair in cur else [*cur, pair]
        self.undo_stack.push(
            SetObservedEdges(
                self,
                np.array(new, dtype=np.int64).reshape(-1, 2),
                f"{'remove' if pair in cur else 'add'} observed edge {pair[0]}-{pair[1]}",
            )
        )

    def move_landmark(self, index: int, side: str, point: np.ndarray) -> None:
        """Move one side of landmark ``index`` to ``point`` (snapped to that surface)."""
        mesh = self.mesh(side)
        snapped = closest_points(mesh.V, mesh.F, np.asarray(point, dtype=np.float64)[None])[0][0]
        self.undo_stack.push(MoveLandmark(self, index, side, snapped))

    def nearest_landmark(self, side: str, point: np.ndarray, within: float = 0.05) -> int | None:
        """The landmark whose ``side`` position is nearest ``point``, if within ``within``
        of the bounding-box diagonal."""
        if self.project is None or not self.project.landmarks:
            return None
        pts, idx = self.project.side_points(side)
        if not idx:
            return None
        d = np.linalg.norm(pts - np.asarray(point), axis=1)
        k = int(np.argmin(d))
        return idx[k] if d[k] <= within * self.mesh(side).bbox_diagonal else None

    def select_landmarks(self, indices: list[int]) -> None:
        if indices != self.selected:
            self.selected = list(indices)
            self.selection_changed.emit()

    # ------------------------------------------------------------------ landmarks
    def landmarks_edited(self) -> None:
        """Called by the undo commands after they change the landmarks."""
        self.edited()
        if self.project is not None and any(
            i >= len(self.project.landmarks) for i in self.selected
        ):
            self.selected = []
            self.selection_changed.emit()
        self.landmarks_changed.emit()

    def unique_name(self, stem: str = "landmark") -> str:
        names = set(self.project.landmark_names) if self.project else set()
        k = len(names) + 1
        while f"{stem}_{k}" in names:
            k += 1
        return f"{stem}_{k}"

    def place(self, side: str, point: np.ndarray) -> None:
        """A click on the ``side`` surface while placing landmarks (a Qt-free tool event).

        The point is snapped to the nearest point of that surface. When one unpaired
        landmark that lacks this side is selected, the click places its missing side.
        Otherwise a source point waits for its target point; the pair becomes one
        landmark (one undo step). A target click with no source point waiting is ignored.
        """
        if self.project is None:
            return
        mesh = self.project.source if side == "source" else self.project.target
        point = closest_points(mesh.V, mesh.F, np.asarray(point, dtype=np.float64)[None])[0][0]
        lms = self.project.landmarks
        if len(self.selected) == 1 and self.pending_source is None:
            k = self.selected[0]
            if k < len(lms) and getattr(lms[k], side) is None:  # pair an unpaired landmark
                self.undo_stack.push(MoveLandmark(self, k, side, point))
                return
        if side == "source":
            self.pending_source = np.asarray(point, dtype=np.float64)
            self.pending_changed.emit()
        elif side == "target" and self.pending_source is not None:
            lm = Landmark(
                self.unique_name(), self.pending_source, np.asarray(point, dtype=np.float64)
            )
            self.pending_source = None
            self.pending_changed.emit()
            self.undo_stack.push(AddLandmark(self, lm))

    def remove_landmark(self, index: int) -> None:
        self.undo_stack.push(RemoveLandmark(self, index))

    def rename_landmark(self, index: int, name: str) -> None:
        if self.project is None or not name or name in self.project.landmark_names:
            return
        self.undo_stack.push(RenameLandmark(self, index, name))

    def set_project(self, project: Project) -> None:
        self.project = project
        self.morphs = {}
        self._judged = {}
        self.stand_in = None
        self.build = None
        self.undo_stack.clear()
        self.pending_source = None
        self._stroke = None
        self.current_partition = 0
        self.dirty_recovered = False
        self.selected = []
        self.observed_edges = np.array(project.observed_edges, dtype=np.int64).reshape(-1, 2)
        self.project_changed.emit()
        self.morphs_changed.emit()

    def set_built(self, built: Built) -> None:
        """The project's build: its morphs, its stand-in, and where it came from."""
        self.build = built
        self.set_morphs(built.morphs, built.stand_in)

    def set_morphs(self, morphs: dict[str, Morph], stand_in: StandIn | None = None) -> None:
        """The built morphs by method; ``stand_in``: what the slider drags for a large
        source (None)."""
        self.morphs = morphs
        self.stand_in = stand_in
        self._judged = {}
        self.landmarks_changed.emit()  # residuals are new
        self.stale = False
        self.stale_changed.emit(False)
        self.morphs_changed.emit()

    def set_t(self, t: float) -> None:
        t = float(min(max(t, 0.0), 1.0))
        if t != self.t:
            self.t = t
            self.t_changed.emit(t)

    def set_method(self, method: str) -> None:
        if method not in METHODS:
            raise ValueError(method)
        if method != self.method:
            self.method = method
            self.method_changed.emit(method)

    def shown_method(self) -> str:
        """The method of the intermediate pane (:meth:`ViewState.shown_method`)."""
        return self.view.shown_method(self.method)

    def vertex_rates(self, method: str) -> np.ndarray:
        """(n,) per-vertex change rate of ``method``'s W(t) at the current t, over 1/100
        of t (:func:`~embryo_viewer.core.evaluate.criterion.vertex_rates`)."""
        assert self.project is not None
        t0 = min(self.t, 0.99)
        morph = self.morphs[method]
        return vertex_rates(
            morph.evaluate(t0), morph.evaluate(t0 + 0.01), self.project.source.edges
        )

    def judged(self, method: str) -> Judged | None:
        """The non-monotone edges of ``method``'s morph, once judged (:func:`judge_edges`,
        off the GUI thread; :meth:`store_judged`), else None."""
        morph = self.morphs.get(method)
        found = self._judged.get(method)
        return found[1] if found is not None and found[0] is morph else None

    def store_judged(self, morph: Any, method: str, judged: Judged) -> None:
        """Keep the judgement of ``morph`` (ignored when the morphs changed since)."""
        if self.morphs.get(method) is morph:
            self._judged[method] = (morph, judged)

    def proxy_positions(self, method: str | None = None) -> np.ndarray | None:
        """(k, 3) the stand-in's positions at the current t (None without one)."""
        if self.stand_in is None:
            return None
        return self.stand_in.positions(method or self.method, self.t)

    def positions(self, method: str | None = None, t: float | None = None) -> np.ndarray | None:
        """(n, 3) intermediate positions from the core (None before the morphs are built)."""
        morph = self.morphs.get(method or self.method)
        if morph is None:
            return None
        return morph.evaluate(self.t if t is None else t)
