"""Atomic saving: through a symbolic link, and the leftovers of a killed save."""

from __future__ import annotations

import os
import time
from pathlib import Path

from embryo_viewer.io import atomic


def test_saving_through_a_symlink_writes_its_target(tmp_path: Path) -> None:
    real = tmp_path / "real.evp.json"
    real.write_text("old\n")
    link = tmp_path / "link.evp.json"
    link.symlink_to(real)
    atomic.atomic_write_text(link, "new\n")
    assert link.is_symlink()  # the link stays
    assert real.read_text() == "new\n"


def test_a_killed_saves_temporary_file_is_removed_at_the_next_save(tmp_path: Path) -> None:
    target = tmp_path / "p.evp.json"
    stale = tmp_path / ".p.evp.json.abc123.tmp"  # as a save killed mid-write leaves it
    stale.write_text("half")
    old = time.time() - 2 * atomic.STALE_TMP
    os.utime(stale, (old, old))
    fresh = tmp_path / ".p.evp.json.def456.tmp"  # another save may be writing this one
    fresh.write_text("being written")
    other = tmp_path / ".q.evp.json.abc123.tmp"  # another file's
    other.write_text("x")
    os.utime(other, (old, old))
    atomic.atomic_write_text(target, "saved\n")
    assert target.read_text() == "saved\n"
    assert not stale.exists() and fresh.exists() and other.exists()
