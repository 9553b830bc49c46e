"""Window updates per second while the t-slider is dragged, against a bare pane.

    xvfb-run -s "-screen 0 1600x1000x24 -noreset" .venv/bin/python benchmarks/pane_updates.py

For each size (40,000 and 1,000,000 faces) a same-connectivity project (an
ellipsoid bent and stretched onto its target) is written to a temporary folder and
opened in the app; its morphs are built once and read from their saved build on
later runs (the folder is the same on every run). A project file given instead of a
size (``resources/embryo/stage19_20.evp.json``) is opened as it is.
Then, in the same process and alternately:

- **app**: the slider is held down and moved to 200 values in a row, each followed by
  the event processing that draws it (the app's whole path: coalescing, W(t) from
  the core, the pane's points and normals, the labels, the render);
- **bare**: one pyvistaqt pane of the same size, in a window of the app's size,
  showing the same mesh, where each step writes the same W(t) into its points and
  normals and renders.

Above 200,000 faces the app drags a stand-in of about 40,000 triangles (and shows
the whole mesh when the slider stops); the bare pane always renders the whole mesh.

The rate is updates drawn per second; the ratio app / bare is what counts (the
machine's speed drifts, both run under the same conditions).
"""

from __future__ import annotations

import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

from PySide6.QtWidgets import QApplication, QVBoxLayout, QWidget

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401
import numpy as np  # noqa: E402

# isort: on
import pyvista as pv  # noqa: E402
from pyvistaqt import QtInteractor  # noqa: E402

from embryo_viewer.app.qt.main_window import MainWindow  # noqa: E402
from embryo_viewer.core.geometry.mesh import vertex_normals  # noqa: E402
from embryo_viewer.core.warp.deform import Bend, Composite, Frame, PolarAffine  # noqa: E402
from embryo_viewer.io.meshes import write_ply  # noqa: E402

STEPS = 200
ROUNDS = 3


def ellipsoid(faces: int) -> tuple[np.ndarray, np.ndarray]:
    """A closed ellipsoid (limb-like, 4 long) of about ``faces`` triangles."""
    phi = int(round(np.sqrt(faces / 4))) + 2
    sphere = pv.Sphere(theta_resolution=2 * (phi - 2), phi_resolution=phi)
    V = np.array(sphere.points) * np.array([0.6, 4.0, 0.5])
    F = sphere.faces.reshape(-1, 4)[:, 1:]
    return V, F


def write_project(folder: Path, faces: int) -> Path:
    """The project of ``faces`` triangles in ``folder`` (files rewritten only when
    missing, so that a saved build stays valid)."""
    path = folder / "bench.evp.json"
    if path.exists():
        return path
    V, F = ellipsoid(faces)
    warp = Composite(
        (
            PolarAffine(np.zeros(3), np.zeros(3), [0.0, 0.3, 0.0], np.diag([1.4, 1.2, 1.1])),
            Bend(Frame(np.zeros(3), np.zeros(3)), 0.25),
        )
    )
    T = warp.apply(V, 1.0)
    write_ply(folder / "source.ply", V, F)
    write_ply(folder / "target.ply", T, F)
    picks = np.linspace(0, len(V) - 1, 10).astype(int)
    project = {
        "format": "embryo-viewer-project",
        "version": 1,
        "source": {"mesh": "source.ply"},
        "target": {"mesh": "target.ply"},
        "landmarks": [
            {"name": f"p{i}", "source": V[i].tolist(), "target": T[i].tolist()} for i in picks
        ],
    }
    path.write_text(json.dumps(project))
    return path


def app_rate(app: QApplication, w: MainWindow) -> float:
    w.slider.setSliderDown(True)
    start = time.perf_counter()
    for k in range(STEPS):
        w.slider.setValue(1 + (k * 7) % (w.slider.maximum() - 1))
        app.processEvents()
    elapsed = time.perf_counter() - start
    w.slider.setSliderDown(False)
    app.processEvents()
    return STEPS / elapsed


class BarePane(QWidget):
    """One pane of ``size`` in an otherwise empty window of ``window`` size: Qt
    composes a window holding OpenGL widgets as a whole on each update, so the window's
    size is part of a pane's cost and the two are compared at the same."""

    def __init__(
        self, V: np.ndarray, F: np.ndarray, size: tuple[int, int], window: tuple[int, int]
    ) -> None:
        super().__init__()
        layout = QVBoxLayout(self)
        self.plotter = QtInteractor(self, multi_samples=1, auto_update=False)
        self.plotter.interactor.setFixedSize(*size)
        layout.addWidget(self.plotter.interactor)
        layout.addStretch(1)
        self.F = F
        self.mesh = pv.PolyData(np.array(V), np.column_stack([np.full(len(F), 3), F]).ravel())
        self.mesh.point_data["Normals"] = vertex_normals(self.mesh.points, F)
        self.mesh.point_data.active_normals_name = "Normals"
        self.plotter.add_mesh(
            self.mesh, color=(0.93, 0.8, 0.72), specular=0.15, interpolation="gouraud"
        )
        self.plotter.reset_camera()
        self.resize(*window)

    def rate(self, app: QApplication, morph: object) -> float:
        start = time.perf_counter()
        for k in range(STEPS):
            P = morph.evaluate(((k * 7) % 1000 + 1) / 1001)  # type: ignore[attr-defined]
            self.mesh.points[:] = P
            self.mesh.point_data["Normals"][:] = vertex_normals(self.mesh.points, self.F)
            self.mesh.Modified()
            self.plotter.render()
            app.processEvents()
        return STEPS / (time.perf_counter() - start)


def wait_for_morphs(app: QApplication, w: MainWindow) -> None:
    t0 = time.time()
    while not w.state.morphs and time.time() - t0 < 1800:
        app.processEvents()
        time.sleep(0.05)
    if not w.state.morphs:
        raise SystemExit("the fit did not finish")


def _project_of(case: str) -> Path:
    """A project file given as such (a bundled stage pair, read from its saved build),
    or the ellipsoid of that many faces, written to a folder that is the same on every
    run, so that the morphs saved beside it are read again."""
    if case.endswith(".json"):
        return Path(case)
    faces = int(case)
    folder = Path(tempfile.gettempdir()) / f"embryo-viewer-pane-bench-{faces}"
    folder.mkdir(exist_ok=True)
    return write_project(folder, faces)


def main() -> None:
    app = QApplication(sys.argv[:1])
    cases = sys.argv[1:] or ["40000", "1000000"]
    for case in cases:
        w = MainWindow(_project_of(case))
        w.resize(1500, 900)
        w.show()
        wait_for_morphs(app, w)
        n = w.state.project.source.n_faces
        pane = w.panes["intermediate"].plotter.interactor
        size = (pane.width(), pane.height())
        window = (w.width(), w.height())
        bare = BarePane(w.state.project.source.V, w.state.project.source.F, size, window)
        bare.show()
        app.processEvents()
        morph = w.state.morphs["proposed"]
        apps, bares = [], []
        for _ in range(ROUNDS):
            apps.append(app_rate(app, w))
            bares.append(bare.rate(app, morph))
        a, b = statistics.median(apps), statistics.median(bares)
        print(
            f"- {n:,} faces, pane {size[0]} x {size[1]} in {window[0]} x {window[1]}: "
            f"app **{a:.1f} updates/s**, bare pane "
            f"{b:.1f}/s, ratio **{a / b:.2f}** (rounds: app {', '.join(f'{x:.1f}' for x in apps)}"
            f"; bare {', '.join(f'{x:.1f}' for x in bares)})",
            flush=True,
        )
        bare.plotter.close()
        bare.close()
        w.close()
        app.processEvents()


if __name__ == "__main__":
    main()
