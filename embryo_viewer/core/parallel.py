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
from collections.abc import Callable, Hashable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, replace
from typing import Any

__all__ = ["Task", "run_jobs", "run_named", "run_tasks", "workers"]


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


@dataclass(frozen=True)
class Task:
    """One job of :func:`run_tasks`: ``fn(*args)``, after the tasks ``after``.

    ``args`` is a tuple, or a callable given the results of the tasks ``after``
    (a list in that order, in this process) that returns the tuple, or None to
    skip the task (its result is then None).
    """

    fn: Callable[..., Any]
    args: tuple[Any, ...] | Callable[[list[Any]], tuple[Any, ...] | None]
    #: the tasks it comes after: indices (:func:`run_tasks`) or names (:func:`run_named`)
    after: tuple[Any, ...] = ()


def run_jobs(
    fn: Callable[..., Any],
    jobs: Sequence[tuple[Any, ...]],
    done: Callable[[int, Any], None] | None = None,
) -> list[Any]:
    """``[fn(*job) for job in jobs]``, on the worker processes when there are several
    (:func:`run_tasks` with no dependencies)."""
    return run_tasks([Task(fn, tuple(job)) for job in jobs], done)


def run_named(
    tasks: dict[Hashable, Task], done: Callable[[Hashable, Any], None] | None = None
) -> dict[Hashable, Any]:
    """:func:`run_tasks` with the tasks named: ``after`` holds the names of tasks listed
    before; the results by name, and ``done(name, result)``."""
    names = list(tasks)
    index = {name: i for i, name in enumerate(names)}
    plain = [replace(task, after=tuple(index[a] for a in task.after)) for task in tasks.values()]
    results = run_tasks(plain, None if done is None else lambda i, r: done(names[i], r))
    return dict(zip(names, results, strict=True))


def run_tasks(tasks: Sequence[Task], done: Callable[[int, Any], None] | None = None) -> list[Any]:
    """The results of ``tasks``, each run once the tasks it comes after have finished.

    A task may only come after tasks listed before it. Of the tasks ready to run,
    the one listed first starts first, so list the long ones early. ``fn`` must be
    a module-level function and the arguments picklable (numpy arrays and
    dataclasses are). An exception raised by a task is raised here (the first one
    in task order) once the running tasks have finished; no new task starts after
    it. ``done(i, result)`` is called in this process as each task finishes; an
    exception from it (a cancel) stops the tasks not started and is raised.
    """
    for i, task in enumerate(tasks):
        if any(not 0 <= j < i for j in task.after):
            raise ValueError(f"task {i} comes after {task.after}: only earlier tasks allowed")
    n = min(workers(), len(tasks))
    if n <= 1 or not _may_fork():
        out: list[Any] = []
        for i, task in enumerate(tasks):
            args = _arguments(task, out)
            out.append(None if args is None else task.fn(*args))
            if done is not None:
                done(i, out[-1])
        return out
    pool = ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context("fork"))
    try:
        results = _schedule(pool, n, tasks, done)
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)  # do not wait for running tasks
        raise
    pool.shutdown(wait=True)  # joins the pool's threads: the next call may fork again
    return results


def _arguments(task: Task, results: Sequence[Any] | dict[int, Any]) -> tuple[Any, ...] | None:
    if callable(task.args):
        return task.args([results[j] for j in task.after])
    return task.args


def _schedule(
    pool: ProcessPoolExecutor,
    n: int,
    tasks: Sequence[Task],
    done: Callable[[int, Any], None] | None,
) -> list[Any]:
    """Run ``tasks`` on ``pool``, at most ``n`` at a time (so that the order of
    submission is the order of start)."""
    results: dict[int, Any] = {}
    errors: dict[int, BaseException] = {}
    waiting = list(range(len(tasks)))  # not started, in task order
    running: dict[Future[Any], int] = {}

    def finish(i: int, result: Any) -> None:
        results[i] = result
        if done is not None:
            done(i, result)

    try:
        while waiting or running:
            # start ready tasks (a skipped task finishes at once and may free others)
            started = True
            while started and not errors:
                started = False
                for i in list(waiting):
                    if len(running) >= n:
                        break
                    if all(j in results for j in tasks[i].after):
                        waiting.remove(i)
                        args = _arguments(tasks[i], results)
                        if args is None:
                            finish(i, None)
                            started = True
                            break
                        running[pool.submit(tasks[i].fn, *args)] = i
            if errors:
                waiting.clear()
            if not running:  # every waiting task's dependencies are earlier: all started
                assert not waiting
                break
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for f in sorted(finished, key=lambda f: running[f]):
                i = running.pop(f)
                exc = f.exception()
                if exc is not None:
                    errors[i] = exc
                elif not errors:
                    finish(i, f.result())
    except BaseException:
        for f in running:
            f.cancel()
        raise
    if errors:
        raise errors[min(errors)]
    return [results[i] for i in range(len(tasks))]
