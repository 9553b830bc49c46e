"""Atomic saving: write a temporary file beside the target, fsync, rename.

A crash at any moment leaves either the old file or the new one, never a
half-written file. Saving through a symbolic link replaces the file it points to
(the link stays); a path that names anything but a regular file (a device, a FIFO,
a socket, a folder) is refused, never replaced. A temporary file that a killed save left behind
(``.<name>.<random>.tmp``, untouched for :data:`STALE_TMP` seconds) is removed at the
next save of the same file.
"""

from __future__ import annotations

import glob
import os
import stat
import tempfile
import time
from pathlib import Path

from embryo_viewer.errors import InputError

__all__ = ["IsNotRegular", "atomic_write_bytes", "atomic_write_text", "mode_for", "named_for"]


class IsNotRegular(InputError):
    """An output path that names a device, FIFO, socket or folder."""


#: a temporary file of a save older than this (seconds) is a killed save's leftover
STALE_TMP = 600.0


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> None:
    """Replace ``path`` with ``data`` atomically (same directory temp file + rename)."""
    target = Path(path)
    if target.is_symlink():
        target = target.resolve()
    _refuse_special(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    _remove_stale(target)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    except OSError as exc:
        raise OSError(exc.errno, exc.strerror, str(target)) from exc
    try:
        os.chmod(tmp, mode_for(target))
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        if isinstance(exc, OSError) and exc.errno is not None:  # named by the file meant
            raise OSError(exc.errno, exc.strerror, str(target)) from exc
        raise
    try:  # make the rename itself durable
        dir_fd = os.open(target.parent, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(dir_fd)
    except OSError:
        pass
    finally:
        os.close(dir_fd)


def _refuse_special(target: Path) -> None:
    """A device, FIFO, socket or folder at ``target`` is never replaced (a rename onto
    it would put a regular file in its place)."""
    try:
        mode = os.stat(target).st_mode
    except FileNotFoundError:
        return
    except OSError as exc:
        raise OSError(exc.errno, exc.strerror, str(target)) from exc
    if not stat.S_ISREG(mode):
        raise IsNotRegular(f"{target}: is not a regular file; it is never replaced")


def _remove_stale(target: Path) -> None:
    now = time.time()
    for tmp in target.parent.glob(f".{glob.escape(target.name)}.*.tmp"):
        try:
            if now - tmp.stat().st_mtime > STALE_TMP:
                tmp.unlink()
        except OSError:
            pass  # gone already, or not ours to remove


def mode_for(target: Path, new: int = 0o666) -> int:
    """The existing file's (or folder's) mode, or what a new one of mode ``new`` gets
    under the current umask."""
    try:
        return target.stat().st_mode & 0o7777
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        return new & ~umask


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    """Replace ``path`` with UTF-8 ``text`` atomically."""
    atomic_write_bytes(path, text.encode("utf-8"))


def named_for(exc: OSError, tmp: Path, out: Path) -> OSError:
    """``exc`` naming the output ``out`` (or its file) where it names the temporary
    ``tmp`` written in its place, a file inside it, or nothing."""
    name = exc.filename
    if not isinstance(name, str) or Path(name).is_relative_to(tmp):
        inside = Path(name).relative_to(tmp) if isinstance(name, str) else Path()
        name = str(out / inside) if inside.parts else str(out)
    return OSError(exc.errno, exc.strerror, name)
