"""Chain mode: one timeline across the stages of a chain (``*.evc.json``).

The pairs are fitted (or read from their saved builds) in turn in a worker thread and
become scrubbable as they are ready. The slider runs over the chain's time T in
[0, number of pairs]; T = k + t shows pair k at its time t.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

from embryo_viewer.app.document.chain_time import ChainTime
from embryo_viewer.app.document.state import AppState
from embryo_viewer.app.qt.fit_control import FitControl
from embryo_viewer.app.qt.status import StatusArea
from embryo_viewer.app.qt.timeline_bar import SLIDER_STEPS, TimelineBar
from embryo_viewer.app.qt.true_size import TrueSize
from embryo_viewer.app.qt.worker import ChainWorker
from embryo_viewer.io.chain import Chain, load_chain
from embryo_viewer.io.project import Project

__all__ = ["ChainMode"]


class ChainMode:
    """The chain open in the window, if any.

    Attributes:
        timeline_at: where the chain's timeline is (None: a single project is open).
        worker: the thread reading the pairs.
        keep_camera: the pair shown is the next of a chain: the panes keep their view
            direction (read by the window while it shows the new meshes).
        moved: called when the time shown may have changed (a pair became ready).
    """

    def __init__(
        self,
        state: AppState,
        status: StatusArea,
        timeline: TimelineBar,
        fits: FitControl,
        true_size: TrueSize,
        moved: Callable[[], None],
    ) -> None:
        self.state, self.status, self.timeline = state, status, timeline
        self.fits, self.true_size, self.moved = fits, true_size, moved
        self.timeline_at: ChainTime | None = None
        self.worker: ChainWorker | None = None
        self.keep_camera = False

    def open(self, path: str | os.PathLike[str]) -> Chain:
        """Read the chain at ``path`` (InputError when it is wrong) and start reading
        its pairs."""
        chain = load_chain(path)
        self.leave()
        self.timeline_at = ChainTime(chain)
        self.true_size.start(chain)
        self.timeline.set_slider_quietly(0, round(chain.span * SLIDER_STEPS))
        self.timeline.ruler.set_ticks([str(s.stage) for s in chain.stages])
        self.timeline.ruler.show()
        self.timeline.stage_label.setText(chain.label(0.0) + " — fitting the pairs…")
        self.worker = ChainWorker(chain)
        self.worker.progress.connect(self._on_progress)
        self.worker.pair_ready.connect(self._on_pair_ready)
        self.worker.failed.connect(self.fits.failed)
        self.worker.note.connect(lambda message: self.status.say(message, 15000))
        self.worker.finished.connect(self.status.idle)
        self.status.busy(len(chain.projects))
        self.worker.start()
        return chain

    def leave(self) -> None:
        """Back to a single project: the chain's reading stopped, its ruler hidden."""
        if self.worker is not None and self.worker.isRunning():
            self.worker.cancel()
            self.worker.wait(60_000)
        self.worker = None
        if self.timeline_at is not None:
            self.timeline_at = None
            self.true_size.stop()
            self.timeline.ruler.hide()
            self.timeline.set_slider_quietly(self.timeline.slider.value(), SLIDER_STEPS)

    def _ours(self, k: int, project: Project) -> bool:
        """The pair ``k`` read is of the chain shown (a worker's signals are queued: one
        of a chain left, or of the one before, can arrive after it)."""
        at = self.timeline_at
        if at is None or project.path is None or not 0 <= k < len(at.chain.projects):
            return False
        return Path(project.path).resolve() == Path(at.chain.projects[k]).resolve()

    def cancel(self) -> None:
        if self.worker is not None:
            self.worker.cancel()

    def _on_progress(self, done: int, total: int, what: str) -> None:
        self.status.step(done, total)
        if done < total:
            self.status.say(f"Fitting the chain: {what} ({done + 1}/{total})")
        else:
            self.status.say("Every pair of the chain is fitted", 10000)

    def _on_pair_ready(self, k: int, project: Project, morphs: dict) -> None:
        if not self._ours(k, project):
            return  # posted by a chain's worker before the chain was left: not this one's
        assert self.timeline_at is not None
        show = self.timeline_at.read(k, project, morphs)
        self.true_size.pair_read(k, project)
        if show:
            self.show_pair(k)
        elif self.true_size.on:
            self.true_size.frame()  # the chain's frame grows with the pairs read
        self.moved()

    def show_pair(self, k: int) -> None:
        """Show pair ``k`` of the chain (its meshes and its fitted morphs)."""
        assert self.timeline_at is not None
        project, morphs = self.timeline_at.pairs[k]
        first = self.timeline_at.index < 0
        self.timeline_at.index = k
        self.keep_camera = not first
        self.state.set_project(project)
        self.state.set_morphs(morphs)
        self.keep_camera = False

    @property
    def chain(self) -> Chain | None:
        """The chain open (None: a single project)."""
        return None if self.timeline_at is None else self.timeline_at.chain

    @property
    def pairs(self) -> dict[int, tuple[Project, dict]]:
        """The pairs read so far, by index: (project, morphs by method)."""
        return {} if self.timeline_at is None else self.timeline_at.pairs

    @property
    def index(self) -> int:
        """The pair shown (-1 before the first is ready, or without a chain)."""
        return -1 if self.timeline_at is None else self.timeline_at.index

    def time(self) -> float:
        """The chain's time T in [0, number of pairs] (the pair shown plus its t)."""
        assert self.timeline_at is not None
        return self.timeline_at.time(self.state.t)

    def set_time(self, T: float) -> None:
        """Move the chain's timeline to T (switching pairs when one is ready)."""
        assert self.timeline_at is not None
        found = self.timeline_at.locate(T)
        if found is None:
            self.status.say(self.timeline_at.waiting(T), 3000)
            self.moved()  # the slider goes back to where the view is
            return
        k, t = found
        if k != self.timeline_at.index:
            self.show_pair(k)
        if t != self.state.t:
            self.state.set_t(t)
        else:
            self.moved()

    def step(self, dt: float) -> None:
        """Play on by ``dt`` of chain time, as far as pairs are ready, looping."""
        assert self.timeline_at is not None
        self.set_time(self.timeline_at.played(self.state.t, dt))
