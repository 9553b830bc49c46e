"""Bad outputs for the corpus (:mod:`tests.bad_inputs.corpus`): an output that is one
of the inputs, a device, a FIFO or a socket, a missing or looping parent, two outputs
that are one file, a folder of frames that holds other files. Each must be refused
before any work: exit 2, one line, nothing written, the inputs and nodes as they were.

The devices are the test's own (``mknod`` in the case's folder, as root); no case
ever names a real device node."""

from __future__ import annotations

import os
import socket
import stat
from pathlib import Path

from tests.bad_inputs.corpus import _args, demo


def _own_null(tmp: Path) -> Path:
    """A character device with /dev/null's numbers, in the case's folder (as root), or a
    FIFO where the tests may not make devices."""
    node = tmp / "null"
    try:
        os.mknod(node, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
    except PermissionError:
        os.mkfifo(node)
    return node


def _screenshot_onto(tmp: Path, name: str) -> list[str]:
    return ["screenshot", str(demo(tmp)), "-o", str(tmp / name), "--size", "64x48"]


def _fifo(tmp: Path) -> list[str]:
    p = demo(tmp)
    os.mkfifo(tmp / "out.png")
    return ["screenshot", str(p), "-o", str(tmp / "out.png")]


def _device(tmp: Path) -> list[str]:
    p = demo(tmp)
    return ["fig4", str(p), "-o", str(_own_null(tmp))]


def _link_to_device(tmp: Path) -> list[str]:
    p = demo(tmp)
    (tmp / "shot.png").symlink_to(_own_null(tmp))
    return ["screenshot", str(p), "-o", str(tmp / "shot.png")]


def _socket(tmp: Path) -> list[str]:
    p = demo(tmp)
    s = socket.socket(socket.AF_UNIX)
    s.bind(str(tmp / "s.csv"))
    s.close()
    return ["fig4", str(p), "--csv", str(tmp / "s.csv"), "-o", str(tmp / "f.png")]


def _frames_over_a_mesh(tmp: Path) -> list[str]:
    """The target mesh is called like a frame: ``--out .`` would overwrite it."""
    p = demo(tmp)
    (tmp / "target.ply").rename(tmp / "frame_0002.ply")
    text = p.read_text().replace('"target.ply"', '"frame_0002.ply"')
    p.write_text(text)
    return ["morph", str(p), "--steps", "3", "--out", str(tmp)]


def _loop(tmp: Path) -> list[str]:
    p = demo(tmp)
    (tmp / "loop").symlink_to(tmp / "loop")
    return ["fig4", str(p), "-o", str(tmp / "loop" / "f.png")]


_args("-o the project itself", lambda tmp: _screenshot_onto(tmp, "limb.evp.json"))
_args("-o the source mesh", lambda tmp: _screenshot_onto(tmp, "source.ply"))
_args("-o the saved build", lambda tmp: _screenshot_onto(tmp, "limb.morphs.npz"))
_args(
    "--csv the source mesh",
    lambda tmp: ["fig4", str(demo(tmp)), "--csv", str(tmp / "source.ply"), "-o", str(tmp / "f")],
)
_args(
    "-o and --csv one file",
    lambda tmp: ["fig4", str(demo(tmp)), "--csv", str(tmp / "x.png"), "-o", str(tmp / "x.png")],
)
_args("-o a FIFO", _fifo)
_args("-o a device of the test's own", _device)
_args("-o a link to a device", _link_to_device)
_args("--csv a socket", _socket)
_args("--out a folder that holds the target mesh", _frames_over_a_mesh)
_args("-o in a folder that does not exist", lambda tmp: _screenshot_onto(tmp, "none/s.png"))
_args("-o under a symbolic link loop", _loop)
_args("-o with a NUL byte", lambda tmp: _screenshot_onto(tmp, "s\0.png"))
