"""`embryo-viewer video`: a GIF of the limb, an mp4 of a chain; decoded and checked."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.cli import main
from tests.resources import short_chain

ROOT = Path(__file__).resolve().parents[2]
DEMO = ROOT / "resources" / "demo" / "limb" / "limb.evp.json"
SERIES = ROOT / "resources" / "embryo"


def _frames(path: Path) -> list[np.ndarray]:
    import imageio.v2 as imageio

    return [np.asarray(f)[..., :3] for f in imageio.mimread(path, memtest=False)]


def test_a_gif_of_the_limb_has_its_frames_and_is_the_same_every_run(tmp_path: Path) -> None:
    a, b = tmp_path / "a.gif", tmp_path / "b.gif"
    for out in (a, b):
        argv = ["video", str(DEMO), "-o", str(out), "--fps", "6", "--seconds", "1"]
        assert main([*argv, "--size", "160x120"]) == 0
    frames = _frames(a)
    assert len(frames) == 6
    assert frames[0].shape == (120, 160, 3)
    assert all(np.array_equal(x, y) for x, y in zip(frames, _frames(b), strict=True))
    assert not np.array_equal(frames[0], frames[-1])  # the limb moves
    assert frames[2].std() > 5  # not blank
    assert not list(tmp_path.glob(".*"))  # no temporary file left


@pytest.mark.slow
def test_an_mp4_of_a_chain_of_two_stages(tmp_path: Path) -> None:
    import imageio.v2 as imageio

    path = short_chain(tmp_path, 2)
    out = tmp_path / "two.mp4"
    argv = ["video", str(path), "-o", str(out), "--fps", "5", "--seconds", "2", "--true-size"]
    assert main([*argv, "--size", "320x240"]) == 0
    reader = imageio.get_reader(out, format="FFMPEG")
    frames = [np.asarray(f) for f in reader]
    reader.close()
    assert len(frames) == 10
    assert frames[0].shape == (240, 320, 3)
    # true size: the embryo grows in the frame with its crown-rump length, 5 -> 6 mm
    area = [int(np.count_nonzero(f.min(axis=2) < 200)) for f in (frames[0], frames[-1])]
    assert area[1] > 1.25 * area[0]


@pytest.mark.parametrize(
    ("extra", "match"),
    [
        (["-o", "x.avi"], "a video is .mp4 or .gif"),
        (["-o", "x.mp4", "--size", "321x240"], "even width and height"),
        (["-o", "x.gif", "--fps", "0"], "--fps must be between 1 and 120"),
        (["-o", "x.gif", "--seconds", "1e9"], "--seconds must be between"),
    ],
)
def test_bad_video_arguments(tmp_path: Path, capfd, extra: list[str], match: str) -> None:  # type: ignore[no-untyped-def]
    argv = ["video", str(DEMO), *[str(tmp_path / a) if a.startswith("x.") else a for a in extra]]
    assert main(argv) == 2
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 1 and match in err[0]
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("suffix", [".mp4", ".gif"])
def test_a_video_cut_short_by_a_full_disk_is_an_error_and_no_file(
    tmp_path: Path, suffix: str
) -> None:
    """RLIMIT_FSIZE in a child stands for a full disk: the encoder stops, and the video
    must not be left as if written (it was 'wrote x.mp4', exit 0, a 4 kB file)."""
    import os
    import resource
    import subprocess
    import sys

    for f in DEMO.parent.iterdir():
        shutil.copy(f, tmp_path / f.name)
    out = tmp_path / f"x{suffix}"

    def limited() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))

    argv = [
        "video",
        str(tmp_path / "limb.evp.json"),
        "-o",
        str(out),
        "--fps",
        "8",
        "--seconds",
        "1",
        "--size",
        "160x120",
    ]
    child = subprocess.run(
        [sys.executable, "-m", "embryo_viewer.cli", *argv],
        capture_output=True,
        text=True,
        preexec_fn=limited,
        timeout=300,
        env={**os.environ, "EMBRYO_VIEWER_CACHE_DIR": str(tmp_path / "cache")},
    )
    errors = [ln for ln in child.stderr.splitlines() if "embryo-viewer: error" in ln]
    assert child.returncode == 2, child.stderr[-500:]
    assert len(errors) == 1 and str(out) in errors[0] and "Traceback" not in child.stderr
    assert not out.exists()
    assert not [p.name for p in tmp_path.iterdir() if p.name.startswith(".x")]
