"""Benchmarks of the core, run by hand: ``make benchmarks`` (or ``python benchmarks/run_all.py``).

Prints a Markdown section with the machine and the date; paste it into
``docs/benchmarks.md``. Runs on one core (BLAS threads pinned to 1).
"""

from __future__ import annotations

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import datetime  # noqa: E402
import platform  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

# isort: off
# the package first: it pins numpy's and OpenBLAS's kernels as the product runs them
import embryo_viewer  # noqa: E402, F401
import numpy as np  # noqa: E402

# isort: on

from embryo_viewer.core.evaluate.criterion import evaluate_trajectory  # noqa: E402
from embryo_viewer.core.morph.morph import Morph  # noqa: E402
from embryo_viewer.core.warp.fit import fit_landmarks  # noqa: E402
from embryo_viewer.models.limb_demo import true_warp  # noqa: E402


def best_of(fn, repeat: int = 5) -> float:  # type: ignore[no-untyped-def]
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def limb_points(n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.normal(0, 0.3, n), rng.uniform(0, 4, n), rng.normal(0, 0.3, n)])


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (
        f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, "
        f"numpy {np.__version__}, one thread"
    )


def bench_frames() -> list[str]:
    rows = [
        "| vertices | linear ms/frame | proposed ms/frame | ratio | proposed frames/s |",
        "|---:|---:|---:|---:|---:|",
    ]
    warp = true_warp()
    for n in (10_000, 100_000, 1_000_000):
        V = limb_points(n)
        H = warp.apply(V, 1.0) + 0.01
        lin = Morph.whole("linear", V, H)
        prop = Morph.along(V, H, warp)
        repeat = 20 if n < 1_000_000 else 5
        tl = best_of(lambda: lin.evaluate(0.37), repeat)  # noqa: B023
        tp = best_of(lambda: prop.evaluate(0.37), repeat)  # noqa: B023
        rows.append(f"| {n:,} | {tl * 1e3:.2f} | {tp * 1e3:.2f} | {tp / tl:.1f} | {1 / tp:.0f} |")
    return rows


def bench_arap() -> list[str]:
    """ARAP interpolation against the proposed W(t) on the same whole-embryo mesh, in
    the same process: the factorisation once, then one frame."""
    from embryo_viewer.models.embryo import generate_stage

    rows = [
        "| faces | ARAP factorisation s | ARAP ms/frame | proposed ms/frame | ratio |",
        "|---:|---:|---:|---:|---:|",
    ]
    warp = true_warp()
    for faces in (30_000, 40_000):
        mesh = generate_stage(18, faces=faces).mesh
        V = mesh.V
        H = warp.apply(V, 1.0)
        t0 = time.perf_counter()
        arap = Morph.whole("arap", V, H, faces=mesh.F)
        arap.evaluate(0.5)
        factor = time.perf_counter() - t0
        prop = Morph.along(V, H, warp)
        ta = best_of(lambda: arap.evaluate(0.37), 10)  # noqa: B023
        tp = best_of(lambda: prop.evaluate(0.37), 10)  # noqa: B023
        rows.append(
            f"| {mesh.n_faces:,} | {factor:.2f} | {ta * 1e3:.1f} | {tp * 1e3:.2f} | {ta / tp:.0f} |"
        )
    return rows


def bench_fit() -> list[str]:
    P = limb_points(18, seed=4)
    Q = true_warp().apply(P, 1.0) + np.random.default_rng(1).normal(0, 0.01, P.shape)
    t = best_of(lambda: fit_landmarks(P, Q), 3)
    return [f"- fitting 18 landmark pairs in all 6 orders (noisy, no exact fit): **{t:.2f} s**"]


def tube_mesh(rings: int, segments: int) -> tuple[np.ndarray, np.ndarray]:
    """A tube of rings x segments vertices along y: (n, 3) float64, (m, 3) int64."""
    ang = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    y = np.linspace(0, 4, rings)
    V = np.column_stack(
        [
            np.tile(0.3 * np.cos(ang), rings),
            np.repeat(y, segments),
            np.tile(0.3 * np.sin(ang), rings),
        ]
    )
    i = np.arange(rings - 1)[:, None] * segments
    j = np.arange(segments)[None, :]
    a, b = i + j, i + (j + 1) % segments
    c, d = a + segments, b + segments
    F = np.concatenate(
        [np.stack([a, c, d], -1).reshape(-1, 3), np.stack([a, d, b], -1).reshape(-1, 3)]
    )
    return V, F


def bench_criterion() -> list[str]:
    from embryo_viewer.core.geometry.mesh import unique_edges

    V, F = tube_mesh(1000, 100)  # 100k vertices, 300k edges
    edges = unique_edges(F)
    warp = true_warp()
    morph = Morph.along(V, warp.apply(V, 1.0), warp)
    frames = [morph.evaluate(k / 100) for k in range(101)]
    t = best_of(lambda: evaluate_trajectory(lambda s: frames[round(s * 100)], edges, 100), 3)
    t_all = best_of(lambda: evaluate_trajectory(morph.evaluate, edges, 100), 2)
    return [
        f"- criterion over 101 steps for {len(edges):,} edges of a {len(V):,}-vertex tube, "
        f"frames precomputed: **{t:.2f} s**",
        f"- the same including the evaluation of the 101 frames of W(t): **{t_all:.2f} s**",
    ]


def dome_mesh(n_side: int) -> tuple[np.ndarray, np.ndarray]:
    """A curved square patch (a disk) of n_side^2 vertices."""
    g = np.linspace(-1, 1, n_side)
    xx, yy = np.meshgrid(g, g)
    V = np.column_stack(
        [xx.ravel(), yy.ravel(), 0.3 * np.cos(xx.ravel() * 1.5) * np.cos(yy.ravel())]
    )
    i = np.arange(n_side - 1)[:, None] * n_side
    j = np.arange(n_side - 1)[None, :]
    a, b = i + j, i + j + 1
    c, d = a + n_side, b + n_side
    F = np.concatenate(
        [np.stack([a, b, d], -1).reshape(-1, 3), np.stack([a, d, c], -1).reshape(-1, 3)]
    )
    return V, F


def bench_harmonic() -> list[str]:
    from embryo_viewer.core.correspond.harmonic import DiskMap
    from embryo_viewer.core.geometry.mesh import Mesh

    V, F = dome_mesh(224)  # 50,176 vertices
    mesh = Mesh(V, F)
    ours = best_of(lambda: DiskMap(mesh).map(), 3)
    rows = [
        f"- harmonic disk map of one {len(V):,}-vertex partition (build + both coordinates): "
        f"**{ours:.2f} s**"
    ]
    try:
        import igl

        dm = DiskMap(mesh)
        bnd = dm.loop
        bc = igl.map_vertices_to_circle(V, bnd)
        t_igl = best_of(lambda: igl.harmonic(V, F.astype(np.int64), bnd, bc, 1), 3)
        rows.append(
            f"- libigl's `harmonic` on the same mesh and boundary: **{t_igl:.2f} s** "
            f"(ratio ours / libigl = {ours / t_igl:.2f})"
        )
    except ImportError:
        rows.append("- libigl not installed: no comparison")
    return rows


def bench_whole_embryo() -> list[str]:
    from typing import Any

    from benchmarks.stage18_19 import whole_embryo_cases
    from embryo_viewer.core.geometry.mesh import Mesh
    from embryo_viewer.core.morph.build import build_morphs
    from embryo_viewer.core.parallel import workers

    bundled, generated = whole_embryo_cases().values()

    def build(case: tuple[Any, ...], mend_folds: bool = False) -> None:
        # fresh meshes: no cached edges or adjacency from an earlier run
        fresh = [Mesh(m.V.copy(), m.F.copy()) for m in case[:2]]
        build_morphs(*fresh, *case[2:5], partitions=case[5], mend_folds=mend_folds)

    src, a = bundled[0], generated[0]
    t = best_of(lambda: build(bundled), 2)
    rows = [
        f"- whole-embryo morph, stage 18 -> 19 ({src.n_faces:,} / {bundled[1].n_faces:,} "
        f"faces, 8 partitions: fits, disk maps, junctions; {workers()} worker processes): "
        f"**{t:.1f} s**"
    ]
    # the same stages generated at 40,000 faces
    t40 = best_of(lambda: build(generated), 2)
    rows.append(
        f"- the same stages generated at {a.n_faces:,} / {generated[1].n_faces:,} faces: "
        f"**{t40:.1f} s**"
    )
    # with the pleats mended too (as the bundled stage pairs ask)
    t_folds = best_of(lambda: build(bundled, mend_folds=True), 2)
    t40_folds = best_of(lambda: build(generated, mend_folds=True), 2)
    rows.append(
        f"- both with the pleats mended too (`mend_folds`): **{t_folds:.1f} s** at "
        f"{src.n_faces:,} faces, **{t40_folds:.1f} s** at {a.n_faces:,}"
    )
    return rows


def main() -> None:
    print(f"## {datetime.date.today().isoformat()}: {machine()}\n")
    print("### Per-frame evaluation of W(t) (limb warp: affine, twist, bend)\n")
    print("\n".join(bench_frames()))
    print("\n### ARAP interpolation, per frame\n")
    print("\n".join(bench_arap()))
    print("\n### Fitting and criterion\n")
    print("\n".join(bench_fit() + bench_criterion()))
    print("\n### Harmonic maps and the whole method\n")
    print("\n".join(bench_harmonic() + bench_whole_embryo()))


if __name__ == "__main__":
    main()
