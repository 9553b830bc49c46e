"""Reading the program's JSON files (projects, chains, markups) without surprises.

Only a regular file is read (never a pipe or a device, which could block or never
end), at most :data:`MAX_BYTES`; a malformed file is named with its line and column,
and nesting too deep to parse is an error like any other. Messages never echo what
the file holds.
"""

from __future__ import annotations

import json
import stat
from pathlib import Path
from typing import Any

from embryo_viewer.errors import InputError

__all__ = ["MAX_BYTES", "check_regular", "read_json_object"]

#: the largest JSON file read (inline partition labels of a few million faces fit)
MAX_BYTES = 1 << 30


def check_regular(path: Path, what: str, error: type[InputError] = InputError) -> None:
    """Raise ``error`` unless ``path`` is an existing regular file."""
    try:
        info = path.stat()
    except FileNotFoundError as exc:
        raise error(f"{path}: no such {what}") from exc
    except OSError as exc:
        raise error(f"{path}: cannot read the {what} ({exc.strerror})") from exc
    if stat.S_ISDIR(info.st_mode):
        raise error(f"{path}: is a directory, not a {what}")
    if not stat.S_ISREG(info.st_mode):
        raise error(f"{path}: not a regular file (a pipe or a device?); give a {what}")


def read_json_object(path: Path, what: str, error: type[InputError] = InputError) -> dict[str, Any]:
    """The JSON object in ``path`` (a ``what``: "project file", "chain file").

    Raises:
        error: not a regular file, too large, not UTF-8, malformed (line and column),
            nested too deeply, or not an object.
    """
    check_regular(path, what, error)
    try:
        if path.stat().st_size > MAX_BYTES:
            raise error(f"{path}: larger than {MAX_BYTES >> 20} MB; not a {what}")
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(f"{path}: not a {what} (not UTF-8 text at byte {exc.start})") from exc
    except OSError as exc:
        raise error(f"{path}: cannot read the {what} ({exc.strerror})") from exc
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise error(
            f"{path}: line {exc.lineno} column {exc.colno}: malformed JSON ({exc.msg})"
        ) from exc
    except RecursionError as exc:
        raise error(f"{path}: JSON nested too deeply to be a {what}") from exc
    if not isinstance(data, dict):
        raise error(f"{path}: a {what} must hold a JSON object")
    return data
