"""The recent-files list: the last projects opened or saved, newest first.

Kept in ``recent.json`` in the user's config folder (``$EMBRYO_VIEWER_CONFIG_DIR``,
else ``$XDG_CONFIG_HOME/embryo-viewer``, else ``~/.config/embryo-viewer``),
written atomically. A missing or unreadable list is an empty one.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from embryo_viewer.io.atomic import atomic_write_text

__all__ = ["MAX_RECENT", "add_recent", "read_recent", "recent_path"]

MAX_RECENT = 8


def recent_path() -> Path:
    base = os.environ.get("EMBRYO_VIEWER_CONFIG_DIR")
    if base:
        return Path(base) / "recent.json"
    config = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(config) / "embryo-viewer" / "recent.json"


def read_recent() -> list[Path]:
    """The recent project files that still exist, newest first."""
    try:
        data = json.loads(recent_path().read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return []
    if not isinstance(data, list):
        return []
    return [Path(p) for p in data if isinstance(p, str) and Path(p).exists()]


def add_recent(path: str | os.PathLike[str]) -> list[Path]:
    """Put ``path`` first in the list (once) and save the list; returns it."""
    p = Path(path).resolve()
    items = [p, *[q for q in read_recent() if q.resolve() != p]][:MAX_RECENT]
    try:
        atomic_write_text(recent_path(), json.dumps([str(q) for q in items], indent=2) + "\n")
    except OSError:
        pass  # a read-only home: the list is a convenience, never an error
    return items
