"""Checking, before any work, that an output path can be written."""

from __future__ import annotations

import os
from pathlib import Path

from embryo_viewer.errors import InputError

__all__ = ["check_output"]

#: the longest name of one path component most file systems take (bytes)
NAME_MAX = 255


def _nearest_existing(path: Path) -> Path:
    cur = path
    while not cur.exists() and cur != cur.parent:
        cur = cur.parent
    return cur


def check_output(path: Path, folder: bool) -> None:
    """Raise InputError, naming ``path``, when it cannot be written: a folder where a
    file goes (or, with ``folder``, the reverse), a place not writable, a name too
    long."""
    for part in path.parts:
        if len(os.fsencode(part)) > NAME_MAX:
            raise InputError(f"{path}: a name in the path is longer than {NAME_MAX} bytes")
    if folder and path.exists() and not path.is_dir():
        raise InputError(f"{path}: exists and is not a folder")
    if not folder and path.is_dir():
        raise InputError(f"{path}: is a folder; give a file name")
    base = _nearest_existing(path if folder else path.parent)
    if not base.is_dir():
        raise InputError(f"{path}: {base} is not a folder")
    if not os.access(base, os.W_OK | os.X_OK):
        raise InputError(f"{path}: {base} is not writable")
