"""Independent pieces of work (the per-partition fits and correspondences) on all cores.

The landmark fits are many small least-squares problems: Python-bound, so
threads do not help and worker processes do. Each call forks its own pool of
worker processes and shuts it down (joining the pool's threads) before it
returns, so the next call again starts from a single-threaded process and the
workers see the program's current state. Forking is only safe
from a process with a single thread, and the other start methods re-run an
unguarded script's ``__main__`` in every worker; so a call from another thread
than the main one, or from a program that runs other threads (the app, whose
fits run in a worker thread; a notebook kernel) or a Qt application, does the
work in the calling process, as does a machine with one core.

``EMBRYO_VIEWER_WORKERS`` sets the number of processes; 1 runs everything in
the calling process. Default: the usable cores, at most 4. Results are the same
either way (each job is deterministic and independent).
"""

from __future__ import annotations

import multiprocessing
import os
import sys
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import Any

__all__ = ["run_jobs", "workers"]

def workers() -> int:
    """The number of worker processes to use (1: none, work in this process)."""
    env = os.environ.get("EMBRYO_VIEWER_WORKERS", "").strip()
    if env:
        try:
            return max(1, int(env))
        except ValueError:
            return 1
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cores = os.cpu_count() or 1
    return max(1, min(4, cores))


def _may_fork() -> bool:
    """True when forking is safe: called on the main thread of a process with no other
    threads, and no Qt application running (its threads are not Python's)."""
    if "fork" not in multiprocessing.get_all_start_methods():
        return False
    if threading.current_thread() is not threading.main_thread():
        return False
    if threading.active_count() > 1:
        return False
    qt = sys.modules.get("PySide6.QtCore")  # looked up, never imported here
    return not (qt is not None and qt.QCoreApplication.instance() is not None)


def run_jobs(
    fn: Callable[..., Any],
    jobs: Sequence[tuple[Any, ...]],
    done: Callable[[int, Any], None] | None = None,
) -> list[Any]:
    """``[fn(*job) for job in jobs]``, on the worker processes when there are several.

    ``fn`` must be a module-level function and the jobs' arguments picklable (numpy
    arrays and dataclasses are). An exception raised by a job is raised here (the
    first one in job order). ``done(i, result)`` is called in this process as each
    job finishes; an exception from it (a cancel) cancels the jobs not started.
    """
    n = min(workers(), len(jobs))
    if n <= 1 or not _may_fork():
        out = []
        for i, job in enumerate(jobs):
            out.append(fn(*job))
            if done is not None:
                done(i, out[-1])
        return out
    pool = ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context("fork"))
    try:
        results = _collect(pool, fn, jobs, done)
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)  # do not wait for running jobs
        raise
    pool.shutdown(wait=True)  # joins the pool's threads: the next call may fork again
    return results


def _collect(
    pool: ProcessPoolExecutor,
    fn: Callable[..., Any],
    jobs: Sequence[tuple[Any, ...]],
    done: Callable[[int, Any], None] | None,
) -> list[Any]:
    futures: dict[Future[Any], int] = {pool.submit(fn, *job): i for i, job in enumerate(jobs)}
    results: dict[int, Any] = {}
    pending = set(futures)
    try:
        while pending:
            finished, pending = wait(pending, return_when=FIRST_COMPLETED)
            for f in sorted(finished, key=lambda f: futures[f]):
                i = futures[f]
                if f.exception() is None:
                    results[i] = f.result()
                    if done is not None:
                        done(i, results[i])
    except BaseException:
        for f in pending:
            f.cancel()
        raise
    for f, _i in sorted(futures.items(), key=lambda kv: kv[1]):
        if f.exception() is not None:
            raise f.exception()  # type: ignore[misc]
    return [results[i] for i in range(len(jobs))]
