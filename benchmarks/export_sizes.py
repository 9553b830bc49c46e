"""The export's sizes and times, and the web player's opening time in Chromium:

    .venv/bin/python benchmarks/export_sizes.py

For the demo limb, the limb pair 18 -> 23, the stage pair 18 -> 19 and the chain 13 -> 23
(from their saved builds): ``embryo-viewer export`` to ``.glb`` and ``.html`` at the
default tolerance (0.2% of the diagonal) and at 0.5%, its samples, file size and
seconds in this process; then the seconds headless Chromium (SwiftShader, no GPU) takes
from opening each page to the player being ready.
"""

from __future__ import annotations

import contextlib
import io
import re
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import embryo_viewer  # noqa: E402,F401  (pins the kernels first)
from embryo_viewer.cli import main as cli  # noqa: E402

INPUTS = {
    "the demo limb": ROOT / "resources" / "demo" / "limb" / "limb.evp.json",
    "the limb pair 18 → 23": ROOT / "resources" / "embryo" / "limb_18_23.evp.json",
    "the stage pair 18 → 19": ROOT / "resources" / "embryo" / "stage18_19.evp.json",
    "the chain 13 → 23": ROOT / "resources" / "embryo" / "chain_13_23.evc.json",
}


def export(source: Path, out: Path, tolerance: float) -> tuple[str, float]:
    """The command's summary line and its seconds."""
    text = io.StringIO()
    start = time.perf_counter()
    with contextlib.redirect_stdout(text):
        assert cli(["export", str(source), "-o", str(out), "--tolerance", str(tolerance)]) == 0
    return text.getvalue().strip(), time.perf_counter() - start


def opening(page: Path) -> float:
    """Seconds from opening ``page`` to the player being ready."""
    from tests.web.browser import open_page, start_browser

    driver = start_browser()
    try:
        start = time.perf_counter()
        open_page(driver, page, timeout=300)
        return time.perf_counter() - start
    finally:
        driver.quit()


def main() -> None:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, source in INPUTS.items():
            for tolerance in (0.002, 0.005):
                glb = Path(tmp) / "x.glb"
                line, seconds = export(source, glb, tolerance)
                samples = re.search(r"(\d+) samples", line).group(1)
                html = Path(tmp) / f"x{tolerance}.html"
                _, html_seconds = export(source, html, tolerance)
                ready = opening(html) if tolerance == 0.002 else float("nan")
                rows.append(
                    f"| {name} | {tolerance:.1%} | {samples} | {glb.stat().st_size / 1e6:.1f} MB "
                    f"| {html.stat().st_size / 1e6:.1f} MB | {seconds:.1f} | {html_seconds:.1f} "
                    f"| {'–' if ready != ready else f'{ready:.1f}'} |"
                )
                print(rows[-1], flush=True)
    print("| what | tolerance | samples | .glb | .html | s (.glb) | s (.html) | page ready, s |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
