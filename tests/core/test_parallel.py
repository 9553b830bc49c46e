"""Independent jobs on worker processes: the same results as in-process, errors and
cancels come back to the caller."""

from __future__ import annotations

import os

import numpy as np
import pytest

from embryo_viewer.core.parallel import run_jobs


def _job(k: int, a: np.ndarray) -> tuple[int, float, int]:
    if k < 0:
        raise ValueError(f"job {k} is bad (in process {os.getpid()})")
    return k, float(np.sum(a * k)), os.getpid()


def _in_a_fresh_process(code: str) -> str:
    """Run ``code`` in a new Python (no Qt application, one thread: the pool may fork
    there, while this test process may hold pytest-qt's application)."""
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    env = dict(os.environ, EMBRYO_VIEWER_WORKERS="2", PYTHONPATH=str(root))
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=root, env=env, capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_the_pool_gives_the_in_process_results_in_job_order(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    jobs = [(k, np.arange(10.0)) for k in range(6)]
    monkeypatch.setenv("EMBRYO_VIEWER_WORKERS", "1")
    serial = run_jobs(_job, jobs)
    assert {pid for *_, pid in serial} == {os.getpid()}
    out = _in_a_fresh_process(
        "import os, json, threading, numpy as np\n"
        "from embryo_viewer.core import parallel\n"
        "from tests.core.test_parallel import _job\n"
        "seen = []\n"
        "r = parallel.run_jobs(_job, [(k, np.arange(10.0)) for k in range(6)],"
        " lambda i, _: seen.append(i))\n"
        "threads = threading.active_count()\n"
        "again = parallel.run_jobs(_job, [(k, np.arange(10.0)) for k in range(6)])\n"
        "try:\n"
        "    parallel.run_jobs(_job, [(1, np.ones(3)), (-1, np.ones(3))])\n"
        "    err = ''\n"
        "except ValueError as exc:\n"
        "    err = str(exc)\n"
        "print(json.dumps({'r': [x[:2] for x in r], 'pids': [x[2] for x in r],"
        " 'again': [x[2] for x in again], 'threads': threads,"
        " 'me': os.getpid(), 'seen': sorted(seen), 'err': err}))\n"
    )
    import json

    got = json.loads(out.strip().splitlines()[-1])
    assert got["r"] == [list(r[:2]) for r in serial]
    assert got["seen"] == list(range(6))
    assert got["me"] not in set(got["pids"])  # the work ran in workers
    assert got["threads"] == 1  # the pool's threads are joined before run_jobs returns
    assert got["me"] not in set(got["again"])  # so a second call forks again
    assert got["err"].startswith("job -1 is bad")  # a worker's exception comes back
    assert f"in process {got['me']})" not in got["err"]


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


@pytest.mark.slow
def test_partitioned_morphs_are_the_same_on_one_or_two_processes() -> None:
    out = _in_a_fresh_process(
        "import os, numpy as np\n"
        "from embryo_viewer.core.geometry.closest import closest_points\n"
        "from embryo_viewer.core.correspond.partition_spec import PartitionSpec\n"
        "from embryo_viewer.core.morph.partitioned import build_partitioned_morphs\n"
        "from tests.shapes import tube_labels, tube_pair\n"
        "src, dst = tube_pair()\n"
        "lm_s = src.V[[0, 5, 40, 77, 120, 150, 181, 100]]\n"
        "lm_t = closest_points(dst.V, dst.F, lm_s)[0]\n"
        "spec = PartitionSpec(tube_labels(src), tube_labels(dst))\n"
        "res = []\n"
        "for n in ('1', '2'):\n"
        "    os.environ['EMBRYO_VIEWER_WORKERS'] = n\n"
        "    steps = []\n"
        "    m = build_partitioned_morphs(src, dst, lm_s, lm_t, spec=spec,"
        " progress=lambda d, t, w: steps.append((d, t)))['proposed']\n"
        "    assert steps[-1][0] == steps[-1][1] == len(steps)\n"
        "    res.append(m.evaluate(0.5))\n"
        "print('same' if np.array_equal(res[0], res[1]) else 'different')\n"
    )
    assert out.strip().splitlines()[-1] == "same"


def test_no_fork_from_another_thread(monkeypatch: pytest.MonkeyPatch) -> None:
    import threading

    monkeypatch.setenv("EMBRYO_VIEWER_WORKERS", "2")
    out: list[object] = []
    t = threading.Thread(
        target=lambda: out.append(run_jobs(_job, [(1, np.ones(2)), (2, np.ones(2))]))
    )
    t.start()
    t.join()
    assert {pid for *_, pid in out[0]} == {os.getpid()}  # type: ignore[attr-defined]


def _sum_job(values: list[float]) -> float:
    return float(sum(values))


_GRAPH = (
    "from embryo_viewer.core.parallel import Task, run_tasks\n"
    "from tests.core.test_parallel import _job, _sum_job\n"
    "import numpy as np, json, os\n"
    "tasks = [Task(_job, (1, np.ones(3))), Task(_job, (2, np.ones(3))),\n"
    "         Task(_sum_job, lambda r: ([x[1] for x in r],), (0, 1)),\n"
    "         Task(_job, lambda r: None, (2,)),\n"
    "         Task(_sum_job, lambda r: ([r[0], 10.0] if r[1] is None else [-1.0],), (2, 3))]\n"
    "seen = []\n"
    "out = run_tasks(tasks, lambda i, res: seen.append(i))\n"
    "print(json.dumps({'out': [out[0][1], out[1][1], out[2], out[3], out[4]],"
    " 'pooled': out[0][2] != os.getpid(), 'seen': seen}))\n"
)


@pytest.mark.parametrize("workers", ["1", "2"])
def test_tasks_get_the_results_they_come_after(workers: str) -> None:
    import json

    code = _GRAPH.replace(
        "import numpy", f"os.environ['EMBRYO_VIEWER_WORKERS'] = '{workers}'\nimport numpy"
    )
    code = "import os\n" + code
    got = json.loads(_in_a_fresh_process(code).strip().splitlines()[-1])
    # 3 + 6 = 9; the skipped task gives None; the last sees both
    assert got["out"] == [3.0, 6.0, 9.0, None, 19.0]
    assert got["pooled"] == (workers == "2")
    assert sorted(got["seen"]) == [0, 1, 2, 3, 4]
    assert got["seen"].index(2) > max(got["seen"].index(0), got["seen"].index(1))


def test_a_task_may_only_come_after_earlier_ones() -> None:
    from embryo_viewer.core.parallel import Task, run_tasks

    with pytest.raises(ValueError, match="only earlier tasks"):
        run_tasks([Task(_sum_job, ([1.0],), (1,)), Task(_sum_job, ([2.0],))])


def _plus(a: int, b: int) -> int:
    return a + b


def test_named_tasks_run_after_the_tasks_they_name() -> None:
    from embryo_viewer.core.parallel import Task, run_named

    seen: list[object] = []
    tasks = {
        ("fit", 1): Task(_plus, (1, 2)),
        ("fit", 2): Task(_plus, (10, 20)),
        ("H", 1): Task(_plus, lambda r: (r[0], r[1]), (("fit", 2), ("fit", 1))),
        ("skipped", 0): Task(_plus, lambda r: None, (("H", 1),)),
    }
    out = run_named(tasks, lambda name, result: seen.append(name))
    assert out == {("fit", 1): 3, ("fit", 2): 30, ("H", 1): 33, ("skipped", 0): None}
    assert sorted(seen) == sorted(tasks)
    with pytest.raises(KeyError):
        run_named({("a", 0): Task(_plus, lambda r: (r[0], 1), (("missing", 0),))})
