"""The worker threads never collect Python's cyclic garbage: a closed window's VTK
objects destroyed from a worker thread would deadlock with the GUI thread."""

from __future__ import annotations

import gc

from embryo_viewer.app.qt.worker import Worker


class _Probe(Worker):
    def __init__(self) -> None:
        super().__init__()
        self.seen: list[bool] = []

    def run(self) -> None:
        self.seen.append(gc.isenabled())


def test_the_cyclic_collector_is_off_while_workers_run_and_on_after(qtbot) -> None:  # type: ignore[no-untyped-def]
    # on at the start once the workers of earlier tests have finished (the collector
    # comes back on in a queued call of the event loop)
    qtbot.waitUntil(gc.isenabled, timeout=30_000)
    first, second = _Probe(), _Probe()
    first.start()
    second.start()
    assert not gc.isenabled()  # from the start, on the GUI thread
    for w in (first, second):
        w.wait(10_000)
    qtbot.waitUntil(gc.isenabled, timeout=10_000)  # on again once both have finished
    assert first.seen == [False] and second.seen == [False]


def test_a_worker_dropped_by_its_owner_as_it_ends_still_counts_itself_out(qtbot) -> None:  # type: ignore[no-untyped-def]
    """An owner that waits for its worker and lets go of it at once (leaving a chain)."""
    qtbot.waitUntil(gc.isenabled, timeout=30_000)
    probe = _Probe()
    probe.start()
    probe.wait(10_000)
    del probe  # the GUI thread has not yet seen it finish
    qtbot.waitUntil(gc.isenabled, timeout=10_000)
