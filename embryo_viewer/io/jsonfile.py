"""Reading the program's JSON files (projects, chains, markups) without surprises.

Only a regular file is read (never a pipe or a device, which could block or never
end), at most :data:`MAX_BYTES`; a malformed file is named with its line and column,
and nesting too deep to parse is an error like any other. Messages never echo what
the file holds.
"""

from __future__ import annotations

import json
import math
import stat
from pathlib import Path
from typing import Any

from embryo_viewer.errors import InputError

__all__ = ["MAX_BYTES", "check_regular", "positive_number", "read_json_object"]

#: the largest JSON file read (inline partition labels of a few million faces fit)
MAX_BYTES = 1 << 30


def check_regular(path: Path, what: str, error: type[InputError] = InputError) -> None:
    """Raise ``error`` unless ``path`` is an existing regular file."""
    if "\0" in str(path):
        raise error(f"{str(path)!r}: a path may not hold a NUL byte")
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
        data = json.loads(
            text, parse_int=_integer, parse_float=_real, parse_constant=_not_a_number
        )
    except json.JSONDecodeError as exc:
        raise error(
            f"{path}: line {exc.lineno} column {exc.colno}: malformed JSON ({exc.msg})"
        ) from exc
    except _Unusable as exc:
        raise error(f"{path}: {exc}") from None
    except RecursionError as exc:
        raise error(f"{path}: JSON nested too deeply to be a {what}") from exc
    if not isinstance(data, dict):
        raise error(f"{path}: a {what} must hold a JSON object")
    bad = _bad_text(data)
    if bad:
        raise error(f"{path}: a string holds {bad}; not a {what}")
    return data


#: the most digits of an integer in a file we read (every such integer fits an int64)
MAX_DIGITS = 18


class _Unusable(ValueError):
    """A number no file of ours holds (the message says which)."""


def _integer(text: str) -> int:
    if len(text.lstrip("-")) > MAX_DIGITS:
        raise _Unusable(f"an integer of {len(text.lstrip('-'))} digits is out of range")
    return int(text)


def _real(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise _Unusable("a number is out of range (beyond a float's)")
    return value


def _not_a_number(text: str) -> float:
    raise _Unusable(f"{text} is not a number JSON allows")


def _bad_text(data: Any) -> str:
    """What no string of ours may hold ("a NUL byte", "a lone surrogate"), or ""."""
    stack = [data]
    while stack:
        item = stack.pop()
        if isinstance(item, str):
            if "\0" in item:
                return "a NUL byte"
            try:
                item.encode("utf-8")
            except UnicodeEncodeError:
                return "a lone surrogate (an unpaired \\ud800-\\udfff escape)"
        elif isinstance(item, dict):
            stack.extend(item.keys())
            stack.extend(item.values())
        elif isinstance(item, list):
            stack.extend(item)
    return ""


def positive_number(
    value: Any, where: str, error: type[InputError] = InputError
) -> float | None:
    """``value`` as a positive finite float (an age, a length), None when not given.

    Raises:
        error: not a number, or not positive and finite (named by ``where``).
    """
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise error(f"{where} must be a number, got {value!r:.40}")
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number) or number <= 0:
        raise error(f"{where} must be a positive finite number, got {value!r:.40}")
    return number
