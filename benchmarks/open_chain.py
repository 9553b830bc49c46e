"""Opening the bundled chain 13 -> 23 in the app, from its saved builds:

    xvfb-run -s "-screen 0 1600x1000x24 -noreset" .venv/bin/python benchmarks/open_chain.py

Measures, from the moment the window is on the screen, the time until the first pair
moves and until every pair can be scrubbed; then, in the same process, the time to
fit one pair (stage 13 -> 14) without its cache, for comparison.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from PySide6.QtWidgets import QApplication

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from embryo_viewer.app.qt.main_window import MainWindow  # noqa: E402
from embryo_viewer.builds import cached_morphs  # noqa: E402
from embryo_viewer.io.project import load_project  # noqa: E402

CHAIN = ROOT / "resources" / "embryo" / "chain_13_23.evc.json"


def main() -> None:
    app = QApplication(sys.argv[:1])
    for _ in range(3):
        w = MainWindow()
        w.resize(1500, 900)
        w.show()
        while not w.isVisible():
            app.processEvents()
        app.processEvents()
        start = time.perf_counter()
        w.open_path(CHAIN)
        first = None
        n = 10
        while len(w.chain_pairs) < n and time.perf_counter() - start < 600:
            app.processEvents()
            if first is None and w.state.morphs:
                first = time.perf_counter() - start
            time.sleep(0.005)
        every = time.perf_counter() - start
        cached = len(w.chain_worker.cached) if w.chain_worker is not None else 0
        print(
            f"- first pair moving after **{first:.2f} s**, all {n} pairs scrubbable after "
            f"**{every:.2f} s** ({cached} of {n} from their saved builds)",
            flush=True,
        )
        w.close()
        app.processEvents()
    project = load_project(ROOT / "resources" / "embryo" / "stage13_14.evp.json")
    start = time.perf_counter()
    cached_morphs(project, use_cache=False)
    print(f"- fitting stage 13 -> 14 alone, without its cache: {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()
