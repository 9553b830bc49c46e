"""Pane updates per second while the slider moves (run by hand under a display):

    xvfb-run -s "-screen 0 1600x1000x24 -noreset" .venv/bin/python benchmarks/pane_updates.py

Opens the app on the stage 18 -> 23 whole embryo (30k faces), waits for the fit,
then sets t to 200 values in a row, each one an evaluation of W(t) by the core,
an in-place update of the pane's points and normals, and a render.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from PySide6.QtWidgets import QApplication

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from embryo_viewer.app.main_window import MainWindow  # noqa: E402


def main() -> None:
    app = QApplication(sys.argv[:1])
    for project in ("resources/embryo/stage18_19.evp.json", "resources/demo/limb/limb.evp.json"):
        w = MainWindow(ROOT / project)
        w.show()
        t0 = time.time()
        while not w.state.morphs and time.time() - t0 < 300:
            app.processEvents()
            time.sleep(0.05)
        faces = w.state.project.source.n_faces
        for method in ("proposed", "linear"):
            w.method_box.setCurrentText(method)
            n = 200
            start = time.perf_counter()
            for k in range(n):
                w.slider.setValue(k * 5 % 1001)
                app.processEvents()
            rate = n / (time.perf_counter() - start)
            print(f"- {project} ({faces:,} faces), {method}: **{rate:.0f} pane updates/s**")
        w.close()


if __name__ == "__main__":
    main()
