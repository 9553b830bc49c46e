"""What a mesh file must be before a parser sees it: a regular file, not empty, and
with a header that ends and announces no more data than the file holds (a parser would
loop on it, or allocate what it announces first)."""

from __future__ import annotations

import re
import stat
from pathlib import Path

from embryo_viewer.errors import MeshError

__all__ = ["check_header"]

#: bytes read at a time to find a header's end, and the most read (a PLY header holds
#: comments and obj_info lines, which some tools write by the thousand)
_HEADER_BYTES = 1 << 16
_HEADER_LIMIT = 1 << 24


def check_header(p: Path, suffix: str) -> int:
    """Refuse what the parsers would loop on or read without end: anything but a
    regular file (a FIFO, a device), a PLY whose header never ends or announces more
    than the file holds (meshio loops forever on some of these). Returns the size."""
    try:
        info = p.stat()
    except OSError as exc:
        raise MeshError(f"{p}: cannot read ({exc.strerror})") from exc
    if not stat.S_ISREG(info.st_mode):
        raise MeshError(f"{p}: not a regular file (a pipe or a device?); give a mesh file")
    if info.st_size == 0:
        raise MeshError(f"{p}: the file is empty")
    if suffix in (".vtk", ".vtp"):
        _check_vtk_counts(p, suffix, info.st_size)
    if suffix != ".ply":
        return info.st_size
    head = _ply_header(p)
    if not head.startswith(b"ply"):
        raise MeshError(f"{p}: not a PLY file (it does not start with 'ply')")
    if b"end_header" not in head:
        raise MeshError(f"{p}: the PLY header is cut short (no 'end_header')")
    _check_ply_counts(p, head, info.st_size)
    return info.st_size


def _ply_header(p: Path) -> bytes:
    """The file's start, up to the end of its PLY header (or :data:`_HEADER_LIMIT`)."""
    head = b""
    with p.open("rb") as fh:
        while len(head) < _HEADER_LIMIT:
            chunk = fh.read(_HEADER_BYTES)
            head += chunk
            ended = b"end_header" in head[-len(chunk) - 16 :]
            if not chunk or not head.startswith(b"ply") or ended:
                break
    return head


#: a VTK XML file's data may be compressed: it announces at most this many values per
#: byte of the file (zlib's best ratio is about 1000)
_VTP_RATIO = 2000


def _check_vtk_counts(p: Path, suffix: str, size: int) -> None:
    """Refuse a VTK file that announces more points or cells than it can hold (the
    reader would allocate them first): a legacy file's ``POINTS n`` and ``POLYGONS n
    m`` take at least 4 bytes a value in binary, 2 in ASCII; an XML file's
    ``NumberOfPoints`` at most :data:`_VTP_RATIO` values a byte."""
    with p.open("rb") as fh:
        head = fh.read(_HEADER_BYTES)
    if suffix == ".vtp":
        found = re.findall(rb'Number(?:OfPoints|OfPolys|OfCells)="(\d{1,30})"', head)
        counts = [int(n) for n in found]
        if counts and 3 * max(counts) > _VTP_RATIO * size:
            raise MeshError(
                f"{p}: the file announces {max(counts):,} points or cells but holds {size:,} bytes"
            )
        return
    binary = re.search(rb"^BINARY", head, re.MULTILINE) is not None
    per_value = 4 if binary else 2
    need = 0
    sections = rb"^(POINTS|POLYGONS|TRIANGLE_STRIPS|CELLS|VERTICES|LINES)\s+(\d{1,30})"
    for m in re.finditer(sections + rb"(?:\s+(\d{1,30}))?", head, re.MULTILINE):
        n = int(m.group(3) or 0) if m.group(1) != b"POINTS" else 3 * int(m.group(2))
        need += n * per_value
    if need > size:
        raise MeshError(
            f"{p}: the VTK header announces at least {need:,} bytes of data but the file "
            f"holds {size:,}"
        )


#: bytes of a PLY scalar property by type name
_PLY_SIZES = {
    "char": 1, "uchar": 1, "int8": 1, "uint8": 1, "short": 2, "ushort": 2, "int16": 2,
    "uint16": 2, "int": 4, "uint": 4, "int32": 4, "uint32": 4, "float": 4, "float32": 4,
    "double": 8, "float64": 8,
}


def _check_ply_counts(p: Path, head: bytes, size: int) -> None:
    """Refuse a PLY whose header announces more than the file can hold (the parser
    would try to allocate it): each element takes at least its fixed-size properties
    in a binary file, at least 2 bytes (a value and a line end) in an ASCII one."""
    header = head.split(b"end_header", 1)[0].decode("ascii", "replace").splitlines()
    binary = any(line.startswith("format binary") for line in header)
    need = 0
    count, row = 0, 0
    for line in [*header, "element end 0"]:
        words = line.split()
        if words[:1] == ["element"] and len(words) >= 3:
            need += count * (max(row, 1) if binary else 2)
            count = int(words[2]) if words[2].isdigit() else 0
            row = 0
        elif words[:1] == ["property"] and len(words) >= 3:
            row += 1 if words[1] == "list" else _PLY_SIZES.get(words[1], 1)
    if need > size:
        raise MeshError(
            f"{p}: the PLY header announces at least {need:,} bytes of data but the file "
            f"holds {size:,}"
        )
