"""Screenshots of the app for docs/user-guide.md (run under a display, e.g. xvfb-run).

xvfb-run -s "-screen 0 1600x1000x24 -noreset" .venv/bin/python scripts/app_screenshots.py
(``--true-size``: only the true-size pictures)
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QApplication

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
# autosaves of its own: a window left behind by another run (or by the user's own
# session) would otherwise be offered for recovery in a dialog nobody answers
os.environ["EMBRYO_VIEWER_AUTOSAVE_DIR"] = tempfile.mkdtemp(prefix="embryo-viewer-shots-")

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401
import numpy as np  # noqa: E402

# isort: on

from embryo_viewer.app.qt.main_window import MainWindow  # noqa: E402

OUT = ROOT / "docs" / "img"
SHOTS = [
    # (file, project, t, method, colour, compare)
    ("app_limb_18_23.png", "resources/embryo/limb_18_23.evp.json", 0.5, "proposed", "plain", False),
    ("app_compare.png", "resources/embryo/limb_18_23.evp.json", 0.4, "proposed", "plain", True),
    (
        "app_rate_colour.png",
        "resources/demo/limb/limb.evp.json",
        0.5,
        "linear",
        "change rate",
        False,
    ),
    (
        "app_non_monotone.png",
        "resources/demo/limb/limb.evp.json",
        0.5,
        "linear",
        "non-monotone edges",
        False,
    ),
]


def _wait(app: QApplication, done, seconds: float = 240) -> None:  # type: ignore[no-untyped-def]
    t0 = time.time()
    while not done() and time.time() - t0 < seconds:
        app.processEvents()
        time.sleep(0.05)


def _settle(app: QApplication) -> None:
    for _ in range(25):
        app.processEvents()
        time.sleep(0.02)


def _window(app: QApplication, project: str, ready=None) -> MainWindow:  # type: ignore[no-untyped-def]
    """The window on ``project``, shown, once ``ready(w)`` (default: the morphs are built)."""
    w = MainWindow(ROOT / project)
    w.resize(1600, 950)
    w.show()
    _wait(app, lambda: (ready or (lambda w: bool(w.state.morphs)))(w))
    return w


def _shot(app: QApplication, w: MainWindow, name: str) -> None:
    _settle(app)
    w.grab().save(str(OUT / name))
    print("wrote", OUT / name)


def _paint(w: MainWindow) -> None:
    """Show the partitions, select the left upper limb and paint a stroke with the brush."""
    w.state.set_tool("paint")
    w.state.current_partition = 3
    w.partition_dock.refresh()
    p = w.state.project
    spec = p.partitions
    faces = np.flatnonzero(spec.source == 3)
    w.state.stroke("press", "source", p.source.face_centroids[faces[0]], int(faces[0]))
    w.state.stroke("release", "source", p.source.face_centroids[faces[0]], int(faces[0]))


def main() -> None:
    app = QApplication(sys.argv[:1])
    if sys.argv[1:] == ["--true-size"]:  # only the true-size pictures
        true_size(app)
        QTimer.singleShot(0, app.quit)
        return
    for name, project, t, method, colour, compare in SHOTS:
        w = _window(app, project)
        w.method_box.setCurrentText(method)
        w.colour_box.setCurrentText(colour)
        w.compare_box.setChecked(compare)
        w.state.set_t(t)
        _shot(app, w, name)
        w.close()
    # landmarks selected, an observed edge added by a click (the tools on the limb)
    w = _window(app, "resources/embryo/limb_18_23.evp.json")
    w.state.set_tool("edges")
    src = w.state.project.source
    w.state.toggle_observed_edge(*(int(v) for v in src.edges[len(src.edges) // 3]))
    w.landmark_dock.table.selectRow(4)
    w.state.set_t(0.5)
    _shot(app, w, "app_tools.png")
    w.state.undo_stack.set_clean()
    w.close()
    # strip mode and partition painting on the whole embryo
    w = _window(app, "resources/embryo/stage18_19.evp.json")
    w.strip_box.setChecked(True)
    _shot(app, w, "app_strip.png")
    w.strip_box.setChecked(False)
    _paint(w)
    _shot(app, w, "app_partitions.png")
    w.state.undo_stack.set_clean()
    w.close()
    # the chain timeline
    w = _window(app, "resources/embryo/chain_13_23.evc.json", lambda w: len(w.chain_pairs) >= 2)
    w.slider.setValue(1400)
    _shot(app, w, "app_chain.png")
    w.close()
    true_size(app)
    QTimer.singleShot(0, app.quit)


def true_size(app: QApplication) -> None:
    """The chain at true size: the window at stage 18.5, and the intermediate pane at five
    times side by side."""
    w = _window(app, "resources/embryo/chain_13_23.evc.json", lambda w: len(w.chain_pairs) == 10)
    w.true_size_action.setChecked(True)
    w.slider.setValue(5500)
    _shot(app, w, "app_true_size.png")
    pictures = []
    for T in (0.0, 2.5, 5.0, 7.5, 10.0):
        w.set_chain_time(T)
        _settle(app)
        pictures.append(w.panes["intermediate"].grab())
    from PySide6.QtGui import QPainter, QPixmap

    strip = QPixmap(sum(p.width() for p in pictures), pictures[0].height())
    painter = QPainter(strip)
    x = 0
    for p in pictures:
        painter.drawPixmap(x, 0, p)
        x += p.width()
    painter.end()
    strip.save(str(OUT / "app_true_size_strip.png"))
    print("wrote", OUT / "app_true_size_strip.png")
    w.close()


if __name__ == "__main__":
    main()
