"""Every bad input of the corpus: exit status 2, one line on stderr naming what is wrong,
nothing on stdout, the inputs unchanged, no file left behind, and no hang (each case
has a time limit)."""

from __future__ import annotations

import hashlib
import signal
from pathlib import Path

import pytest

from embryo_viewer.cli import main
from tests.bad_inputs.corpus import CASES

#: seconds a case may take (the slowest read a few 30,000-face meshes)
LIMIT = 60


class Hang(Exception):
    pass


def _files(folder: Path) -> dict[str, str]:
    """Every file under ``folder`` with a digest of its content (FIFOs by name only)."""
    out = {}
    for f in sorted(folder.rglob("*")):
        if f.is_file():
            out[str(f.relative_to(folder))] = hashlib.sha256(f.read_bytes()).hexdigest()
        else:
            out[str(f.relative_to(folder))] = "dir" if f.is_dir() else "other"
    return out


def _alarm(signum, frame):  # type: ignore[no-untyped-def]
    raise Hang(f"no answer within {LIMIT} s")


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_input(name: str, tmp_path: Path, capfd, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    work = tmp_path / "case"
    work.mkdir()
    argv = CASES[name](work)
    monkeypatch.chdir(work)  # a default output would land here
    before = _files(work)
    capfd.readouterr()
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(LIMIT)
    try:
        code = main(argv)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    out, err = capfd.readouterr()
    lines = err.strip().splitlines()
    assert code == 2, f"exit {code}; stderr: {err[-500:]}"
    assert len(lines) == 1, f"{len(lines)} lines on stderr: {err[-800:]}"
    assert lines[0].startswith("embryo-viewer: error: ")
    assert "Traceback" not in err
    assert out == ""
    assert _files(work) == before  # inputs unchanged, nothing written


def test_no_message_echoes_what_a_file_holds(tmp_path: Path, capfd) -> None:  # type: ignore[no-untyped-def]
    CASES["project: labels file holding text"](tmp_path)
    main(["evaluate", str(tmp_path / "limb.evp.json")])
    err = capfd.readouterr().err
    assert "secret" not in err and "labels.txt" in err and "line 3" in err


def test_a_full_disk_is_exit_2_with_the_path(tmp_path: Path, capfd, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import errno

    from embryo_viewer.io import atomic
    from tests.bad_inputs.corpus import demo

    project = demo(tmp_path)

    def full(fd: int) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(atomic.os, "fsync", full)
    out = tmp_path / "frames"
    code = main(["morph", str(project), "--steps", "2", "--out", str(out)])
    err = capfd.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and "No space left on device" in err[0] and str(out) in err[0]
    assert not list(out.glob("*.tmp")) and not list(out.glob(".*.tmp"))


def test_an_output_folder_without_write_permission(tmp_path: Path, capfd, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Checked before any work (the tests may run as root, for whom every folder is
    writable: the permission is what ``os.access`` says)."""
    import os

    from tests.bad_inputs.corpus import demo

    project = demo(tmp_path)
    locked = tmp_path / "locked"
    locked.mkdir()
    real = os.access
    monkeypatch.setattr(os, "access", lambda p, mode: False if Path(p) == locked else real(p, mode))
    code = main(["fig4", str(project), "-o", str(locked / "fig4.png")])
    err = capfd.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and f"{locked} is not writable" in err[0]
    assert list(locked.iterdir()) == []
