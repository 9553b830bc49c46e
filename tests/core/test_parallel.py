"""Independent jobs on worker processes: the same results as in-process, errors and
cancels come back to the caller."""

from __future__ import annotations

import os

import numpy as np
import pytest

from embryo_viewer.core import parallel
from embryo_viewer.core.parallel import run_jobs


def _job(k: int, a: np.ndarray) -> tuple[int, float, int]:
    if k < 0:
        raise ValueError(f"job {k} is bad")
    return k, float(np.sum(a * k)), os.getpid()


def test_the_pool_gives_the_in_process_results_in_job_order(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    jobs = [(k, np.arange(10.0)) for k in range(6)]
    monkeypatch.setenv("EMBRYO_VIEWER_WORKERS", "1")
    serial = run_jobs(_job, jobs)
    assert {pid for *_, pid in serial} == {os.getpid()}
    monkeypatch.setenv("EMBRYO_VIEWER_WORKERS", "2")
    seen: list[int] = []
    pooled = run_jobs(_job, jobs, lambda i, r: seen.append(i))
    assert [r[:2] for r in pooled] == [r[:2] for r in serial]
    assert sorted(seen) == list(range(6))
    if parallel._pool is not None:  # forked (the test process has one thread)
        assert os.getpid() not in {pid for *_, pid in pooled}


def test_a_failing_job_raises_in_the_caller(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("EMBRYO_VIEWER_WORKERS", "2")
    with pytest.raises(ValueError, match="job -1 is bad"):
        run_jobs(_job, [(1, np.ones(3)), (-1, np.ones(3)), (2, np.ones(3))])


def test_a_cancel_from_the_progress_callback_stops_the_rest(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    class Cancelled(Exception):
        pass

    def done(i: int, result: object) -> None:
        raise Cancelled()

    for n in ("1", "2"):
        monkeypatch.setenv("EMBRYO_VIEWER_WORKERS", n)
        with pytest.raises(Cancelled):
            run_jobs(_job, [(k, np.ones(3)) for k in range(8)], done)


def test_partitioned_morphs_are_the_same_on_one_or_two_processes(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from embryo_viewer.core.closest import closest_points
    from embryo_viewer.core.partitioned import PartitionSpec, build_partitioned_morphs
    from tests.core.test_junctions import _labels, _pair

    src, dst = _pair()
    idx = [0, 5, 40, 77, 120, 150, 181, 100]
    lm_s = src.V[idx]
    lm_t = closest_points(dst.V, dst.F, lm_s)[0]
    spec = PartitionSpec(_labels(src), _labels(dst))
    out = []
    for n in ("1", "2"):
        monkeypatch.setenv("EMBRYO_VIEWER_WORKERS", n)
        steps: list[tuple[int, int]] = []
        m = build_partitioned_morphs(
            src, dst, lm_s, lm_t, spec=spec, progress=lambda d, t, w, s=steps: s.append((d, t))
        )["proposed"]
        assert steps[-1][0] == steps[-1][1] and len(steps) == steps[-1][1]
        out.append(m.evaluate(0.5))
    np.testing.assert_array_equal(out[0], out[1])


def test_no_fork_from_another_thread(monkeypatch: pytest.MonkeyPatch) -> None:
    import threading

    monkeypatch.setenv("EMBRYO_VIEWER_WORKERS", "2")
    monkeypatch.setattr(parallel, "_pool", None)
    out: list[object] = []
    t = threading.Thread(
        target=lambda: out.append(run_jobs(_job, [(1, np.ones(2)), (2, np.ones(2))]))
    )
    t.start()
    t.join()
    assert {pid for *_, pid in out[0]} == {os.getpid()}  # type: ignore[attr-defined]
    assert parallel._pool is None
