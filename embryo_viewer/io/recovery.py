"""Autosave and crash recovery: one autosave per running window, never lost.

Each window is an :class:`AutosaveSession`. While it lives it holds an exclusive lock
(``flock``) on ``<folder>/<id>.lock`` and writes its unsaved edits, atomically and
self-contained (paths relative to the folder, painted labels inline), to
``<folder>/<id>.evp.json`` with the path of the project they belong to. The operating
system releases the lock when the process ends, however it ends (a crash, SIGKILL),
so an autosave whose lock nobody holds is one a window left behind: :func:`orphans`
lists those, and only those. A live window's autosave is never offered to another
window, and never touched by it.

Recovery never deletes what it cannot load: :meth:`Orphan.set_aside` moves such a
file to ``<folder>/unrecoverable/`` and returns where it went. The folder is
``$EMBRYO_VIEWER_AUTOSAVE_DIR``, else ``$XDG_CACHE_HOME/embryo-viewer``, else
``~/.cache/embryo-viewer``.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import time
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from embryo_viewer.io.atomic import atomic_write_text
from embryo_viewer.io.project import Project, load_project, project_dict

try:  # POSIX; elsewhere a session's lock is the open file itself (see _try_lock)
    import fcntl
except ImportError:  # pragma: no cover - not on Linux
    fcntl = None  # type: ignore[assignment]

__all__ = ["AutosaveSession", "Orphan", "autosave_folder", "orphans"]

#: the key of an autosave that names the project file it belongs to ("" if none)
KEY = "autosave_of"
SUFFIX = ".evp.json"


def autosave_folder() -> Path:
    """The folder of every window's autosave (created when first written)."""
    base = os.environ.get("EMBRYO_VIEWER_AUTOSAVE_DIR")
    if base:
        return Path(base)
    cache = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(cache) / "embryo-viewer"


def _lock_of(autosave: Path) -> Path:
    """The lock file of an autosave: ``<id>.lock`` beside ``<id>.evp.json``."""
    return autosave.with_name(autosave.name.removesuffix(SUFFIX) + ".lock")


def _try_lock(path: Path) -> IO[str] | None:
    """The open lock file ``path``, locked exclusively; None when another process
    holds it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    f = open(path, "a+")  # noqa: SIM115 - held open for as long as the lock
    if fcntl is None:  # pragma: no cover
        return f
    try:
        fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        f.close()
        return None
    return f


class AutosaveSession:
    """The autosave of one running window, locked for as long as the window lives."""

    def __init__(self, folder: Path | None = None) -> None:
        self.folder = Path(folder) if folder is not None else autosave_folder()
        self.id = f"{os.getpid()}-{secrets.token_hex(4)}"
        self.path = self.folder / f"{self.id}{SUFFIX}"
        self._lock_path = _lock_of(self.path)
        self._lock = _try_lock(self._lock_path)

    def write(self, project: Project) -> Path:
        """Write ``project``'s current state (atomic) and return the file."""
        data = project_dict(project, self.path)
        data[KEY] = str(project.path.resolve()) if project.path else ""
        atomic_write_text(self.path, json.dumps(data, indent=2) + "\n")
        return self.path

    def clear(self) -> None:
        """No unsaved edits any more (saved or discarded): remove the autosave."""
        self.path.unlink(missing_ok=True)

    def close(self) -> None:
        """The window closed cleanly: remove the autosave and give up the lock."""
        self.clear()
        if self._lock is not None:
            self._lock_path.unlink(missing_ok=True)
            self._lock.close()
            self._lock = None


@dataclass
class Orphan:
    """An autosave that no running window holds: unsaved work to offer back.

    While an Orphan exists this process holds its lock, so that two windows starting
    at once never both take it; :meth:`release` gives it up.
    """

    path: Path
    #: the project file the edits belong to ("" for a project never saved)
    origin: str
    #: when it was last written (seconds since the epoch)
    saved: float
    _lock: IO[str] | None = None

    @property
    def _lock_path(self) -> Path:
        return _lock_of(self.path)

    def describe(self) -> str:
        """'the changes to <file> (autosaved 14:03, 15 Dec)'."""
        what = self.origin or "an unsaved project"
        when = time.strftime("%H:%M, %d %b", time.localtime(self.saved))
        return f"the changes to {what} (autosaved {when})"

    def load(self) -> Project:
        """The project as autosaved, belonging to its original file again.

        Raises:
            InputError: it cannot be loaded (then :meth:`set_aside` it).
        """
        project = load_project(self.path)
        project.path = Path(self.origin) if self.origin else None
        project.extra.pop(KEY, None)
        return project

    def discard(self) -> None:
        """The user chose not to recover it: remove it."""
        self.path.unlink(missing_ok=True)
        self.release()

    def set_aside(self) -> Path:
        """Move the autosave (which could not be loaded) out of the way, never deleted;
        returns where it is now."""
        folder = self.path.parent / "unrecoverable"
        folder.mkdir(parents=True, exist_ok=True)
        dest = folder / self.path.name
        k = 1
        while dest.exists():
            dest = folder / f"{self.path.name.removesuffix(SUFFIX)}-{k}{SUFFIX}"
            k += 1
        shutil.move(str(self.path), dest)
        self.release()
        return dest

    def release(self) -> None:
        if self._lock is not None:
            if not self.path.exists():
                self._lock_path.unlink(missing_ok=True)
            self._lock.close()
            self._lock = None


def _origin(path: Path) -> str:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError):
        return ""
    return str(data.get(KEY, "")) if isinstance(data, dict) else ""


def orphans(folder: Path | None = None) -> list[Orphan]:
    """The autosaves in ``folder`` that no running window holds, newest first, each
    locked by this process until released (recovered, discarded or set aside)."""
    base = Path(folder) if folder is not None else autosave_folder()
    if not base.is_dir():
        return []
    for lock_path in base.glob("*.lock"):  # a window that crashed with nothing unsaved
        if not lock_path.with_name(lock_path.name.removesuffix(".lock") + SUFFIX).exists():
            lock = _try_lock(lock_path)
            if lock is not None:
                lock_path.unlink(missing_ok=True)
                lock.close()
    out = []
    for path in base.glob(f"*{SUFFIX}"):
        if not path.is_file():
            continue
        lock = _try_lock(_lock_of(path))
        if lock is None:  # a running window's
            continue
        try:
            saved = path.stat().st_mtime
        except OSError:
            lock.close()
            continue
        out.append(Orphan(path, _origin(path), saved, lock))
    return sorted(out, key=lambda o: -o.saved)
