"""A folder of frames written whole or not at all.

:func:`frames_folder` gives a fresh temporary folder beside the one asked for; the
frames and their ``frames.json`` go there, and only when all are written is it moved
into place in one rename (an earlier run's frames, if the folder held them, are
removed then). A failure, a full disk, Ctrl-C or SIGTERM removes the temporary folder
and leaves the folder as it was. A folder that holds anything but an earlier run's
frames is refused, and so is a folder another run is writing (a lock beside it).
"""

from __future__ import annotations

import fcntl
import os
import re
import shutil
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from embryo_viewer.errors import InputError
from embryo_viewer.io.atomic import mode_for, named_for

__all__ = ["FRAME_NAME", "INDEX", "check_folder", "frames_folder", "is_earlier_run"]

#: the index of a folder of frames, and the names of its frames
INDEX = "frames.json"
FRAME_NAME = re.compile(r"frame_\d{4,}\.(ply|png)")

#: a temporary folder of a killed run older than this (seconds) is removed
STALE = 600.0


def is_earlier_run(folder: Path) -> bool:
    """``folder`` holds only what a run wrote: ``frames.json`` and frames."""
    names = [p.name for p in folder.iterdir()]
    return INDEX in names and all(n == INDEX or FRAME_NAME.fullmatch(n) for n in names)


def check_folder(out: Path) -> None:
    """Raise InputError when ``out`` is not a folder or holds files that are not an
    earlier run's frames."""
    if not out.exists():
        return
    if not out.is_dir():
        raise InputError(f"{out}: exists and is not a folder")
    if any(out.iterdir()) and not is_earlier_run(out):
        raise InputError(
            f"{out}: holds files that are not an earlier run's frames; give an empty or new folder"
        )


@contextmanager
def _locked(out: Path) -> Iterator[None]:
    lock = out.parent / f".{out.name}.lock"
    fd = os.open(lock, os.O_CREAT | os.O_RDWR, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise InputError(f"{out}: another run is writing frames into it") from None
        try:
            yield
        finally:
            try:
                lock.unlink()
            except OSError:
                pass
    finally:
        os.close(fd)


def _remove_stale(out: Path) -> None:
    now = time.time()
    for tmp in out.parent.glob(f".{out.name}.*.tmp"):
        try:
            if tmp.is_dir() and now - tmp.stat().st_mtime > STALE:
                shutil.rmtree(tmp)
        except OSError:
            pass


@contextmanager
def frames_folder(out: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a fresh folder to write the frames of ``out`` into; moved into place as
    ``out`` when the block ends without an error, removed when it raises.

    Raises:
        InputError: ``out`` holds other files, or another run is writing it.
    """
    out = Path(out)
    check_folder(out)
    with _locked(out):
        check_folder(out)  # as it is now that no other run writes it
        _remove_stale(out)
        tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent))
        try:
            os.chmod(tmp, mode_for(out, new=0o777))
            yield tmp
            _move_into_place(tmp, out)
        except OSError as exc:
            shutil.rmtree(tmp, ignore_errors=True)
            raise named_for(exc, tmp, out) from exc
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise


def _move_into_place(tmp: Path, out: Path) -> None:
    old = None
    if out.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".old", dir=out.parent))
        os.replace(out, old / "frames")
    try:
        os.replace(tmp, out)
    except BaseException:
        if old is not None:
            os.replace(old / "frames", out)  # the earlier run's frames back
        raise
    finally:
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
