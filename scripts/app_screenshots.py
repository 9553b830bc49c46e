"""Screenshots of the app for docs/user-guide.md (run under a display, e.g. xvfb-run).

xvfb-run -s "-screen 0 1600x1000x24 -noreset" .venv/bin/python scripts/app_screenshots.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QApplication

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from embryo_viewer.app.main_window import MainWindow  # noqa: E402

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


def main() -> None:
    app = QApplication(sys.argv[:1])
    for name, project, t, method, colour, compare in SHOTS:
        w = MainWindow(ROOT / project)
        w.resize(1600, 950)
        w.show()
        t0 = time.time()
        while not w.state.morphs and time.time() - t0 < 120:
            app.processEvents()
            time.sleep(0.05)
        w.method_box.setCurrentText(method)
        w.colour_box.setCurrentText(colour)
        w.compare_box.setChecked(compare)
        w.state.set_t(t)
        for _ in range(20):
            app.processEvents()
            time.sleep(0.02)
        w.grab().save(str(OUT / name))
        print("wrote", OUT / name)
        w.close()
    QTimer.singleShot(0, app.quit)


if __name__ == "__main__":
    main()
