"""File → Export → 3D animation…: the project as edited, written by a child process as a
web page or a glTF file, with progress and Cancel."""

from __future__ import annotations

import base64
import re
from pathlib import Path


def _glb_of(page: Path):  # type: ignore[no-untyped-def]
    import pygltflib

    model = re.search(r'id="model">([^<]*)<', page.read_text(encoding="utf-8")).group(1)
    return pygltflib.GLTF2.load_from_bytes(base64.b64decode(model))


def test_export_animation_of_the_edited_project(qtbot, window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    window.state.rename_landmark(0, "renamed in the app")  # an unsaved edit
    out = tmp_path / "limb.html"
    seen: list[tuple[int, int]] = []
    assert window.export_animation(out)
    window.video.progress.connect(lambda d, t: seen.append((d, t)))
    assert not window.export_animation(tmp_path / "again.glb")  # one at a time
    qtbot.waitUntil(lambda: window.video is None, timeout=120_000)
    assert "Wrote" in window.statusBar().currentMessage()
    doc = _glb_of(out)
    names = [n.name for n in doc.nodes if n.extras and "landmark" in n.extras]
    assert names[0] == "renamed in the app"
    assert doc.asset.extras["embryo_viewer"]["methods"] == [window.state.method]
    assert seen and seen[-1] == (1, 1)
    assert not list(window.autosaves.folder.glob("export-*"))  # its copy of the project gone


def test_export_animation_in_compare_mode_holds_both_methods(qtbot, window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    import pygltflib

    window.state.view.set_compare(True)
    out = tmp_path / "both.glb"
    assert window.export_animation(out)
    qtbot.waitUntil(lambda: window.video is None, timeout=120_000)
    doc = pygltflib.GLTF2().load(str(out))
    assert doc.asset.extras["embryo_viewer"]["methods"] == ["proposed", "linear"]


def test_export_animation_can_be_cancelled(qtbot, window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "limb.html"
    assert window.export_animation(out)
    window.cancel_fit()
    qtbot.waitUntil(lambda: window.video is None, timeout=30_000)
    assert "cancelled" in window.statusBar().currentMessage()
    assert not out.exists() and not list(tmp_path.glob(".*"))
