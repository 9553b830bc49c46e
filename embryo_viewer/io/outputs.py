"""The output policy: every path a command writes is checked before any work.

An output is refused (:class:`~embryo_viewer.errors.InputError`, naming the path) when

- it holds a NUL byte or a name longer than the file system takes;
- it is one of the command's inputs (the same file, symbolic links followed);
- it exists and is not a regular file (a device, a FIFO, a socket; or a folder where
  a file goes), or its parent is missing, not a folder, not writable, or a symbolic
  link loop;
- two outputs of one command are the same file.

Files are then written atomically (:mod:`~embryo_viewer.io.atomic`); a folder of
frames is written whole or not at all (:mod:`~embryo_viewer.io.frames`).
"""

from __future__ import annotations

import errno
import json
import os
import stat
from collections.abc import Iterable, Sequence
from pathlib import Path

from embryo_viewer.errors import InputError, one_line

__all__ = ["check_output", "check_outputs", "inputs_of"]

#: the longest name of one path component most file systems take (bytes)
NAME_MAX = 255

#: the kinds of file an output may never replace, by their ``stat`` test
SPECIAL = (
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISFIFO, "a FIFO"),
    (stat.S_ISSOCK, "a socket"),
)

#: how deep the files a project or chain names are followed (a chain names its pairs'
#: projects, which name their meshes)
DEPTH = 2


def _shown(path: Path | str) -> str:
    return one_line(os.fspath(path))


def _stat(path: Path) -> os.stat_result | None:
    """``os.stat`` of ``path`` (links followed); None when nothing is there.

    Raises:
        InputError: a symbolic link loop, or a path that cannot be looked at.
    """
    try:
        return os.stat(path)
    except FileNotFoundError:  # nothing there, or a dangling link (its file is created)
        return None
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise InputError(f"{_shown(path)}: a symbolic link loop") from None
        if exc.errno == errno.ENAMETOOLONG:
            raise InputError(f"{_shown(path)}: a name in the path is too long") from None
        if exc.errno == errno.ENOTDIR:
            raise InputError(f"{_shown(path)}: a part of the path is not a folder") from None
        raise InputError(f"{_shown(path)}: {exc.strerror}") from None


def _check_name(path: Path) -> None:
    text = os.fspath(path)
    if "\0" in text:
        raise InputError(f"{_shown(text)}: a path may not hold a NUL byte")
    try:
        os.fsencode(text)
    except UnicodeEncodeError:
        shown = _shown(text)
        raise InputError(f"{shown}: the path is not valid text for this file system") from None
    for part in path.parts:
        if len(os.fsencode(part)) > NAME_MAX:
            raise InputError(f"{_shown(path)}: a name in the path is longer than {NAME_MAX} bytes")


def _check_parent(path: Path) -> None:
    parent = path.parent
    info = _stat(parent)
    if info is None:
        raise InputError(f"{_shown(path)}: the folder {_shown(parent)} does not exist")
    if not stat.S_ISDIR(info.st_mode):
        raise InputError(f"{_shown(path)}: {_shown(parent)} is not a folder")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError(f"{_shown(path)}: the folder {_shown(parent)} is not writable")


def check_output(path: Path, folder: bool, inputs: Iterable[Path] = ()) -> None:
    """Raise InputError, naming ``path``, when the output (a file, or with ``folder`` a
    folder written into) may not be written there (see the module).

    ``inputs``: the files the command reads; the output may be none of them.
    """
    path = Path(path)
    _check_name(path)
    info = _stat(path)
    if info is not None:
        for test, kind in SPECIAL:
            if test(info.st_mode):
                raise InputError(f"{_shown(path)}: is {kind}, not a regular file; give a file name")
        if folder and not stat.S_ISDIR(info.st_mode):
            raise InputError(f"{_shown(path)}: exists and is not a folder")
        if not folder and stat.S_ISDIR(info.st_mode):
            raise InputError(f"{_shown(path)}: is a folder; give a file name")
        for source in inputs:
            if _same(path, source):
                also = "" if os.fspath(source) == os.fspath(path) else f" ({_shown(source)})"
                raise InputError(
                    f"{_shown(path)}: is an input of this command{also}; give another name"
                )
    _check_parent(path)


def _same(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except (OSError, ValueError):
        return False


def check_outputs(outputs: Sequence[tuple[Path, bool]], inputs: Iterable[Path] = ()) -> None:
    """:func:`check_output` for each (path, folder) of ``outputs``, and no two of them
    the same file (by their resolved paths, or by ``samefile`` when both exist)."""
    inputs = list(inputs)
    for path, folder in outputs:
        check_output(path, folder, inputs)
    seen: list[Path] = []
    for path, _ in outputs:
        resolved = Path(os.path.abspath(path)).resolve()
        for other in seen:
            if resolved == other or _same(resolved, other):
                raise InputError(f"{_shown(path)}: named for two outputs of this command")
        seen.append(resolved)


def inputs_of(paths: Iterable[str | os.PathLike[str]]) -> list[Path]:
    """The files a command reads from its input paths: each existing one, and the files
    a project or chain names (mesh, partition and landmark files, its pairs' projects,
    and the saved build beside each project), followed :data:`DEPTH` levels deep. A
    file that cannot be read as JSON names nothing (its reader says what is wrong)."""
    from embryo_viewer.io.morph_cache import beside

    out: list[Path] = []
    todo = [(Path(p), 0) for p in paths]
    while todo:
        path, depth = todo.pop()
        info = _stat_quiet(path)
        if info is not None and stat.S_ISDIR(info.st_mode) and depth == 0:
            todo.extend((p, depth + 1) for p in _listed(path))  # a series folder's files
            continue
        if info is None or not stat.S_ISREG(info.st_mode) or path in out:
            continue
        out.append(path)
        if depth >= DEPTH or not path.name.endswith(".json"):
            continue
        build = beside(path)  # the saved build a project is read with
        if _stat_quiet(build) is not None:
            out.append(build)
        for name in _strings(_json_quiet(path, info.st_size)):
            named = Path(name) if Path(name).is_absolute() else path.parent / name
            todo.append((named, depth + 1))
    return out


def _listed(folder: Path) -> list[Path]:
    try:
        return sorted(folder.iterdir())
    except OSError:
        return []


def _stat_quiet(path: Path) -> os.stat_result | None:
    try:
        return os.stat(path)
    except (OSError, ValueError):
        return None


#: project and chain files are small; a larger .json is not followed
JSON_LIMIT = 16 << 20


def _json_quiet(path: Path, size: int) -> object:
    if size > JSON_LIMIT:
        return None
    try:
        with open(path, "rb") as fh:
            return json.loads(fh.read())
    except (OSError, ValueError, RecursionError):
        return None


def _strings(data: object) -> list[str]:
    """Every string value of a JSON document that could name a file (short, one line)."""
    out: list[str] = []
    stack = [data]
    while stack:
        item = stack.pop()
        if isinstance(item, str):
            if 0 < len(item) < 4096 and "\0" not in item and "\n" not in item:
                out.append(item)
        elif isinstance(item, dict):
            stack.extend(item.values())
        elif isinstance(item, list):
            stack.extend(item)
    return out
