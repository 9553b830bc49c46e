"""File → Export video…: the project as edited, written by a child process, with progress."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def test_export_video_of_the_edited_project(qtbot, window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    import imageio.v2 as imageio

    out = tmp_path / "limb.gif"
    seen: list[tuple[int, int]] = []
    assert window.export_video(out, ["--fps", "4", "--seconds", "1", "--size", "160x120"])
    window.video.progress.connect(lambda d, t: seen.append((d, t)))
    assert not window.export_video(out)  # one at a time
    qtbot.waitUntil(lambda: window.video is None, timeout=120_000)
    assert "Wrote" in window.statusBar().currentMessage()
    frames = imageio.mimread(out)
    assert len(frames) == 4 and np.asarray(frames[0]).shape[:2] == (120, 160)
    assert seen and seen[-1] == (4, 4)
    assert not list(window.autosaves.folder.glob("video-*"))  # its copy of the project gone


def test_export_video_can_be_cancelled(qtbot, window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "long.mp4"
    assert window.export_video(out, ["--fps", "25", "--seconds", "60", "--size", "320x240"])
    window.cancel_fit()
    qtbot.waitUntil(lambda: window.video is None, timeout=30_000)
    assert "cancelled" in window.statusBar().currentMessage()
    assert not out.exists() and not list(tmp_path.glob(".*"))
