"""Autosave and crash recovery.

While the project has unsaved edits, it is written (atomically) to
``autosave.evp.json`` in the user's cache folder (``$EMBRYO_VIEWER_AUTOSAVE_DIR``,
else ``$XDG_CACHE_HOME/embryo-viewer``, else ``~/.cache/embryo-viewer``), with the
path of the project it belongs to. A clean exit removes it; if it is still
there at the next start, the app offers to recover it.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from embryo_viewer.io.atomic import atomic_write_text
from embryo_viewer.io.project import Project, project_dict

__all__ = ["autosave_path", "clear_autosave", "read_autosave_origin", "write_autosave"]

KEY = "autosave_of"


def autosave_path() -> Path:
    base = os.environ.get("EMBRYO_VIEWER_AUTOSAVE_DIR")
    if base:
        return Path(base) / "autosave.evp.json"
    cache = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(cache) / "embryo-viewer" / "autosave.evp.json"


def write_autosave(project: Project) -> Path:
    path = autosave_path()
    data = project_dict(project, path)
    data[KEY] = str(project.path.resolve()) if project.path else ""
    atomic_write_text(path, json.dumps(data, indent=2) + "\n")
    return path


def read_autosave_origin(path: Path) -> str:
    """The project file an autosave belongs to ('' for a project never saved)."""
    try:
        return str(json.loads(path.read_text()).get(KEY, ""))
    except (OSError, ValueError):
        return ""


def clear_autosave() -> None:
    try:
        autosave_path().unlink()
    except FileNotFoundError:
        pass
