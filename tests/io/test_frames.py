"""A folder of frames is written whole or not at all: an earlier run's frames are
replaced whole, a run that fails or is stopped leaves the folder as it was, and two
runs never write one folder at once."""

from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from embryo_viewer.cli import main
from embryo_viewer.io import frames
from tests.bad_inputs.corpus import demo


def _listing(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def test_an_earlier_runs_frames_are_replaced_whole(tmp_path: Path) -> None:
    project = demo(tmp_path)
    out = tmp_path / "frames"
    assert main(["morph", str(project), "--steps", "4", "--out", str(out)]) == 0
    assert len(list(out.glob("frame_*.ply"))) == 5
    assert main(["morph", str(project), "--steps", "2", "--out", str(out)]) == 0
    # the second run's 3 frames and index, none of the first run's left beside them
    assert sorted(p.name for p in out.iterdir()) == [
        "frame_0000.ply",
        "frame_0001.ply",
        "frame_0002.ply",
        "frames.json",
    ]
    assert json.loads((out / "frames.json").read_text())["steps"] == 2
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_a_run_that_fails_half_way_leaves_the_folder_as_it_was(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capfd: pytest.CaptureFixture[str]
) -> None:
    from embryo_viewer.io import meshes

    project = demo(tmp_path)
    out = tmp_path / "frames"
    assert main(["morph", str(project), "--steps", "2", "--out", str(out)]) == 0
    before = _listing(out)
    written = []
    real = meshes.write_ply

    def full_after_two(path, V, F):  # type: ignore[no-untyped-def]
        if len(written) == 2:
            raise OSError(28, "No space left on device", str(path))
        written.append(path)
        real(path, V, F)

    monkeypatch.setattr(meshes, "write_ply", full_after_two)
    capfd.readouterr()
    assert main(["morph", str(project), "--steps", "5", "--out", str(out)]) == 2
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "No space left on device" in err[0]
    assert _listing(out) == before  # the earlier run's frames, untouched
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_a_new_folder_is_absent_after_a_failed_run(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from embryo_viewer.io import meshes

    def full(path, V, F):  # type: ignore[no-untyped-def]
        raise OSError(28, "No space left on device", str(path))

    monkeypatch.setattr(meshes, "write_ply", full)
    project = demo(tmp_path)
    assert main(["morph", str(project), "--steps", "3", "--out", str(tmp_path / "new")]) == 2
    assert not (tmp_path / "new").exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_a_folder_another_run_writes_is_refused(
    tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    project = demo(tmp_path)
    out = tmp_path / "frames"
    with frames.frames_folder(out) as tmp:
        (tmp / "frame_0000.ply").write_text("another run's\n")
        capfd.readouterr()
        assert main(["morph", str(project), "--steps", "2", "--out", str(out)]) == 2
        err = capfd.readouterr().err
        assert "another run is writing" in err
    assert sorted(p.name for p in out.iterdir()) == ["frame_0000.ply"]  # the first run's


def _morph_in_a_child(project: Path, out: Path, limit: int | None = None) -> subprocess.Popen:
    def limited() -> None:
        if limit is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "embryo_viewer.cli",
            "morph",
            str(project),
            "--steps",
            "400",
            "--out",
            str(out),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=limited,
    )


def test_a_full_disk_leaves_nothing_and_says_so_in_one_line(tmp_path: Path) -> None:
    """RLIMIT_FSIZE stands for a full disk: the child's writes past it fail (EFBIG)."""
    project = demo(tmp_path)
    out = tmp_path / "frames"
    child = _morph_in_a_child(project, out, limit=150_000)
    _, err = child.communicate(timeout=300)
    assert child.returncode == 2, err
    lines = [ln for ln in err.strip().splitlines() if "error" in ln]
    assert len(lines) == 1 and "Traceback" not in err
    assert f"{out / 'frame_0000.ply'}: File too large" in lines[0]  # the file meant
    assert not out.exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_sigterm_while_writing_leaves_nothing(tmp_path: Path) -> None:
    project = demo(tmp_path)
    out = tmp_path / "frames"
    child = _morph_in_a_child(project, out)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:  # until it writes frames
        if any(p.is_dir() and any(p.iterdir()) for p in tmp_path.glob(".frames.*.tmp")):
            break
        time.sleep(0.05)
    else:
        pytest.fail("the child wrote no frame")
    child.send_signal(signal.SIGTERM)
    child.communicate(timeout=60)
    assert child.returncode == 128 + signal.SIGTERM
    assert not out.exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_a_leftover_of_a_killed_run_is_removed_by_the_next(tmp_path: Path) -> None:
    project = demo(tmp_path)
    left = tmp_path / ".frames.abc.tmp"
    left.mkdir()
    (left / "frame_0000.ply").write_text("x\n")
    old = time.time() - 2 * frames.STALE
    os.utime(left, (old, old))
    assert main(["morph", str(project), "--steps", "1", "--out", str(tmp_path / "frames")]) == 0
    assert not left.exists()


def test_only_a_folder_of_frames_must_be_new_empty_or_an_earlier_runs(tmp_path: Path) -> None:
    """`demo --out` writes a series into a folder that holds one already (to write it
    anew); `morph --out` into such a folder is refused."""
    import argparse

    from embryo_viewer.cli.parser import _check_outputs
    from embryo_viewer.errors import InputError

    (tmp_path / "series").mkdir()
    (tmp_path / "series" / "models.json").write_text("{}\n")
    series = argparse.Namespace(out=str(tmp_path / "series"))
    _check_outputs(series)  # a series folder written anew: allowed
    frames_out = argparse.Namespace(out=str(tmp_path / "series"), frames_out=True)
    with pytest.raises(InputError, match="not an earlier run's frames"):
        _check_outputs(frames_out)
