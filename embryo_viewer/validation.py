"""The validation suite: every method on real growth and on known trajectories.

Two kinds of case, each a source and a target mesh with landmark pairs:

- **Real growth**: surfaces of one mouse limb bud at five stages (limblab, MIT;
  ``resources/validation/limb-bud``), each with its own connectivity. The pairs
  252 -> 264 and 264 -> 288 have a real middle stage (258, 276); 252 -> 288 is the
  longest span. Landmarks come from one rule applied to every stage
  (:func:`limb_bud_landmarks`).
- **Bundled projects**: the synthetic stage pairs and the limb, judged by the
  criterion and the flips only (nothing to compare their middle with).
- **Known trajectories**: a limb-like body moved by a known composition of the basic
  deformations, ``T(t)``; the target is ``T(1)`` of the body, with the source's
  connectivity or remeshed (another mesh of the same surface). The truth at every t
  is known, so the middle of a morph can be judged against ``T(0.5)``.

Metrics, per method (:func:`run_case`):

- ``monotone``: the monotone edge ratio over the source's edges (100 steps);
- ``mid_error``: the symmetric mean surface distance between W(0.5) and the real
  middle stage or the truth ``T(0.5)``, over the latter's bounding-box diagonal;
- ``overshoot``: how far the size (RMS radius about the centroid) leaves the range
  of its two ends on the way, over the larger end;
- ``flips``: the most triangles turned over at any step;
- ``end_error``: the largest distance of W(1) from the target surface, over its
  diagonal;
- ``seconds``: the time to build all the methods' morphs.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from embryo_viewer.core.deform import Bend, Composite, Frame, PolarAffine, Twist
from embryo_viewer.core.locate import closest_points_fast
from embryo_viewer.core.mesh import Mesh
from embryo_viewer.core.morph import METHODS, build_morphs
from embryo_viewer.core.partitioned import PartitionSpec
from embryo_viewer.core.quality import path_triangles

__all__ = [
    "CASES",
    "Case",
    "CaseResult",
    "known_cases",
    "limb_bud_cases",
    "limb_bud_landmarks",
    "run_case",
    "table_markdown",
]

STEPS = 100
DATA = Path(__file__).resolve().parent.parent / "resources" / "validation" / "limb-bud"


@dataclass
class Case:
    """One validation case: source and target meshes, landmark pairs (k, 3) each, and
    what the middle is judged against: ``middle`` (a mesh), or ``truth`` (a known
    trajectory of the source's vertices)."""

    name: str
    kind: str  # "real" or "known"
    source: Mesh
    target: Mesh
    landmarks_source: np.ndarray
    landmarks_target: np.ndarray
    middle: Mesh | None = None
    truth: Composite | None = None
    partitions: PartitionSpec | None = None
    mend_folds: bool = False


@dataclass
class CaseResult:
    """Metrics by method (and "truth" for a known trajectory)."""

    case: str
    kind: str
    metrics: dict[str, dict[str, float | None]] = field(default_factory=dict)
    chosen: dict[str, str] = field(default_factory=dict)


# --------------------------------------------------------------------------- real data


def _boundary_loop_points(mesh: Mesh) -> np.ndarray:
    b = mesh.boundary_vertices
    return mesh.V[b]


def _around(rel: np.ndarray, u: np.ndarray, w: np.ndarray) -> list[int]:
    """Indices of the points ``rel`` (p, 3) (relative to the axis) farthest from it in
    the four directions +u, +w, -u, -w: among those within 20 degrees of each, the
    farthest; the nearest in angle when none is."""
    ang = np.arctan2(rel @ w, rel @ u)
    radius = np.hypot(rel @ u, rel @ w)
    out = []
    for target in (0.0, 0.5 * np.pi, np.pi, -0.5 * np.pi):
        diff = np.abs(np.angle(np.exp(1j * (ang - target))))
        near = np.flatnonzero(diff < np.radians(20.0))
        out.append(int(near[np.argmax(radius[near])]) if near.size else int(np.argmin(diff)))
    return out


def limb_bud_landmarks(mesh: Mesh) -> np.ndarray:
    """17 landmarks (17, 3) on an open limb-bud surface, by one rule for every stage.

    The axis is the normal of the boundary loop's plane (where the bud meets the
    flank), pointing into the bud; the tip is the vertex farthest along it (an early
    bud is a ridge longer than it is high, so the vertex farthest from the loop is
    not its tip). The loop's own principal direction ``u`` (signed towards world +y)
    and ``w = axis x u`` span the cross-sections. Landmarks: the tip; the loop's
    points farthest out towards +u, +w, -u and -w; and the same four of the
    cross-sections at 1/4, 1/2 and 3/4 of the axis (away from the loop).
    """
    from scipy.spatial import cKDTree

    V = mesh.V
    loop = _boundary_loop_points(mesh)
    base = loop.mean(axis=0)
    _, _, vt = np.linalg.svd(loop - base, full_matrices=False)
    axis = vt[2]
    if np.mean((V - base) @ axis) < 0:
        axis = -axis
    along = (V - base) @ axis
    tip_i = int(np.argmax(along))
    length = float(along[tip_i])
    u = vt[0] - (vt[0] @ axis) * axis
    u /= np.linalg.norm(u)
    if u[1] < 0:
        u = -u
    w = np.cross(axis, u)
    flat = loop - base
    flat -= np.outer(flat @ axis, axis)
    out = [V[tip_i]]
    out += [loop[i] for i in _around(flat, u, w)]
    band = 0.03 * length
    # cross-sections keep away from the loop (it need not be flat)
    clear = cKDTree(loop).query(V)[0] > 0.1 * length
    for f in (0.25, 0.5, 0.75):
        near = np.flatnonzero((np.abs(along - f * length) < band) & clear)
        rel = V[near] - base
        rel -= np.outer(rel @ axis, axis)
        out += [V[near[i]] for i in _around(rel, u, w)]
    return np.array(out)


def limb_bud_cases(data: Path = DATA) -> list[Case]:
    """The three real pairs: 252 -> 264 (middle 258), 264 -> 288 (middle 276),
    252 -> 288 (middle 264, the longest span)."""
    from embryo_viewer.io.meshes import read_mesh

    meshes: dict[int, Mesh] = {}

    def stage(n: int) -> Mesh:
        if n not in meshes:
            meshes[n] = read_mesh(data / f"Limb-rec_{n}.vtk")
        return meshes[n]

    out = []
    for a, mid, b in ((252, 258, 264), (264, 276, 288), (252, 264, 288)):
        src, dst = stage(a), stage(b)
        out.append(
            Case(
                f"limb bud {a} -> {b}",
                "real",
                src,
                dst,
                limb_bud_landmarks(src),
                limb_bud_landmarks(dst),
                middle=stage(mid),
            )
        )
    return out


# --------------------------------------------------------------------------- known trajectories


def _icosphere(level: int) -> tuple[np.ndarray, np.ndarray]:
    """Unit icosphere: (n, 3) vertices, (m, 3) outward triangles."""
    g = (1.0 + 5**0.5) / 2.0
    V = np.array(
        [
            [-1, g, 0],
            [1, g, 0],
            [-1, -g, 0],
            [1, -g, 0],
            [0, -1, g],
            [0, 1, g],
            [0, -1, -g],
            [0, 1, -g],
            [g, 0, -1],
            [g, 0, 1],
            [-g, 0, -1],
            [-g, 0, 1],
        ],
        dtype=np.float64,
    )
    F = np.array(
        [
            [0, 11, 5],
            [0, 5, 1],
            [0, 1, 7],
            [0, 7, 10],
            [0, 10, 11],
            [1, 5, 9],
            [5, 11, 4],
            [11, 10, 2],
            [10, 7, 6],
            [7, 1, 8],
            [3, 9, 4],
            [3, 4, 2],
            [3, 2, 6],
            [3, 6, 8],
            [3, 8, 9],
            [4, 9, 5],
            [2, 4, 11],
            [6, 2, 10],
            [8, 6, 7],
            [9, 8, 1],
        ],
        dtype=np.int64,
    )
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    for _ in range(level):
        e = np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
        uniq, inv = np.unique(e, axis=0, return_inverse=True)
        mids = V[uniq[:, 0]] + V[uniq[:, 1]]
        mids /= np.linalg.norm(mids, axis=1, keepdims=True)
        m = len(F)
        idx = inv.reshape(3, m).T + len(V)
        a, b, c = F[:, 0], F[:, 1], F[:, 2]
        ab, bc, ca = idx[:, 0], idx[:, 1], idx[:, 2]
        F = np.vstack([np.c_[a, ab, ca], np.c_[b, bc, ab], np.c_[c, ca, bc], np.c_[ab, bc, ca]])
        V = np.vstack([V, mids])
    return V, F


def _body(level: int, spin: float) -> Mesh:
    """A limb-like body along y (length 4, a rounded, slightly tapering rod open at its
    base), from an
    icosphere turned by ``spin`` radians about a tilted axis before shaping, its
    triangles listed in another order when turned (another mesh of the same
    surface: other vertices, other connectivity)."""
    V, F = _icosphere(level)
    if spin:
        from embryo_viewer.core.basic import rodrigues

        V = V @ rodrigues(spin * np.array([0.3, 0.9, 0.3]) / np.linalg.norm([0.3, 0.9, 0.3])).T
        F = F[np.random.default_rng(0).permutation(len(F))]
    # open at the base, as a limb is where it meets the flank: a disk
    base = V[F].mean(axis=1)[:, 1] < -0.85
    F = F[~base]
    used = np.unique(F)
    remap = np.full(len(V), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    V, F = V[used], remap[F]
    y = V[:, 1]
    taper = 1.0 - 0.25 * (y + 1.0) / 2.0
    P = np.c_[0.55 * V[:, 0] * taper, 2.0 * y, 0.45 * V[:, 2] * taper]
    return Mesh(P, F)


def _truths() -> dict[str, Composite]:
    c = np.zeros(3)
    return {
        "rotation": Composite((PolarAffine(c, [0.4, 0.2, 0.0], [0.0, 0.3, 1.1], np.eye(3)),)),
        "twist": Composite((Twist(Frame([0.05, 0.0, 0.0], [0.0, 0.0, 0.0]), 0.45),)),
        "bend": Composite((Bend(Frame([0.0, -2.0, 0.0], [0.0, 0.0, 0.0]), 0.35),)),
        "composite": Composite(
            (
                PolarAffine(c, [0.3, 0.5, 0.0], [0.2, 0.0, 0.5], np.diag([1.3, 1.5, 1.1])),
                Twist(Frame([0.0, 0.0, 0.0], [0.0, 0.0, 0.2]), 0.3),
                Bend(Frame([0.1, -1.5, 0.0], [0.0, 0.3, 0.0]), 0.25),
            )
        ),
        "growth": Composite(
            (
                PolarAffine(c, [0.0, 3.0, 0.0], [0.0, 0.0, 0.2], np.diag([1.6, 3.5, 1.4])),
                Bend(Frame([0.0, -4.0, 0.0], [0.0, 0.0, 0.0]), 0.08),
            )
        ),
    }


def _spread(points: np.ndarray, k: int) -> np.ndarray:
    """Indices (k,) of points spread over ``points`` (farthest-point order from the top)."""
    chosen = [int(np.argmax(points[:, 1]))]
    d = np.linalg.norm(points - points[chosen[0]], axis=1)
    while len(chosen) < k:
        i = int(np.argmax(d))
        chosen.append(i)
        d = np.minimum(d, np.linalg.norm(points - points[i], axis=1))
    return np.array(chosen)


def known_cases(level: int = 4, names: Sequence[str] | None = None) -> list[Case]:
    """Every known trajectory with the source's connectivity and remeshed."""
    src = _body(level, 0.0)
    other = _body(level, 0.37)  # the same surface, other vertices
    lm = src.V[_spread(src.V, 16)]
    out = []
    for name, truth in _truths().items():
        if names is not None and name not in names:
            continue
        same = Mesh(truth.apply(src.V, 1.0), src.F)
        remeshed = Mesh(truth.apply(other.V, 1.0), other.F)
        end = truth.apply(lm, 1.0)
        out.append(Case(f"{name}", "known", src, same, lm, end, truth=truth))
        out.append(Case(f"{name} (remeshed)", "known", src, remeshed, lm, end, truth=truth))
    return out


def bundled_cases() -> list[Case]:
    """The bundled projects (synthetic stage pairs and the limb): no truth to judge the
    middle against, the criterion and the flips only."""
    from embryo_viewer.io.project import load_project

    series = Path(__file__).resolve().parent.parent / "resources" / "embryo"
    out = []
    for path in sorted(series.glob("*.evp.json")):
        p = load_project(path)
        src, dst = p.landmark_arrays()
        out.append(
            Case(
                path.name.removesuffix(".evp.json"),
                "bundled",
                p.source,
                p.target,
                src,
                dst,
                partitions=p.partitions,
                mend_folds=p.mend_folds,
            )
        )
    return out


CASES: dict[str, Callable[[], list[Case]]] = {
    "real": limb_bud_cases,
    "known": known_cases,
    "bundled": bundled_cases,
}


# --------------------------------------------------------------------------- metrics


def _surface_distance(a: Mesh, b: Mesh) -> float:
    """Symmetric mean surface distance of two meshes (vertices to the other surface)."""
    _, d_ab = closest_points_fast(b.V, b.F, a.V)
    _, d_ba = closest_points_fast(a.V, a.F, b.V)
    return 0.5 * (float(d_ab.mean()) + float(d_ba.mean()))


def _size(P: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.sum((P - P.mean(axis=0)) ** 2, axis=1))))


def path_metrics(
    evaluate: Callable[[float], np.ndarray],
    case: Case,
) -> dict[str, float | None]:
    """The metrics of one path ``evaluate(t)`` (n, 3) of the case's source vertices."""
    from embryo_viewer.core.criterion import evaluate_trajectory

    src = case.source
    crit = evaluate_trajectory(evaluate, src.edges, STEPS)
    sizes = np.array([_size(evaluate(k / 20)) for k in range(21)])
    lo, hi = min(sizes[0], sizes[-1]), max(sizes[0], sizes[-1])
    over = float(max(sizes.max() - hi, lo - sizes.min(), 0.0) / hi)
    mid = Mesh(evaluate(0.5), src.F)
    ref = case.middle
    if ref is None and case.truth is not None:
        ref = Mesh(case.truth.apply(src.V, 0.5), src.F)
    mid_error = _surface_distance(mid, ref) / ref.bbox_diagonal if ref is not None else None
    end = evaluate(1.0)
    _, d_end = closest_points_fast(case.target.V, case.target.F, end)
    flips = path_triangles(evaluate, src.F, STEPS, quality=False)[0]
    return {
        "monotone": crit.monotone_edge_ratio,
        "mid_error": None if mid_error is None else float(mid_error),
        "overshoot": over,
        "flips": float(flips),
        "end_error": float(d_end.max() / case.target.bbox_diagonal),
    }


def run_case(
    case: Case,
    methods: Sequence[str] = METHODS,
    progress: Callable[[int, int, str], None] | None = None,
) -> CaseResult:
    """Build the case's morphs and measure every method (and the truth when known)."""
    t0 = time.perf_counter()
    morphs = build_morphs(
        case.source,
        case.target,
        case.landmarks_source,
        case.landmarks_target,
        methods=methods,
        progress=progress,
        partitions=case.partitions,
        mend_folds=case.mend_folds,
    )
    seconds = time.perf_counter() - t0
    out = CaseResult(case.name, case.kind)
    for method in methods:
        m = morphs[method]
        metrics = path_metrics(m.evaluate, case)
        metrics["seconds"] = seconds
        out.metrics[method] = metrics
        choices = getattr(m, "choices", None) if method == "proposed" else None
        if method != "proposed":
            pass
        elif choices:
            out.chosen[method] = "; ".join(
                f"{k}: {c.label}" for k, c in choices.items() if c is not None
            )
        elif getattr(m, "choice", None) is not None:
            out.chosen[method] = m.choice.label
    if case.truth is not None:
        truth = case.truth
        V = case.source.V
        out.metrics["truth"] = path_metrics(lambda t: truth.apply(V, t), case)
        out.metrics["truth"]["seconds"] = 0.0
    return out


COLUMNS = ("monotone", "mid_error", "overshoot", "flips", "end_error", "seconds")


def table_rows(results: Sequence[CaseResult]) -> list[dict[str, object]]:
    """One row per case and method: the metrics, flat."""
    rows = []
    for r in results:
        for method, m in r.metrics.items():
            rows.append({"case": r.case, "kind": r.kind, "method": method, **m})
    return rows


def table_markdown(results: Sequence[CaseResult]) -> str:
    """The table of methods x metrics as Markdown."""
    head = "| case | method | " + " | ".join(COLUMNS) + " |"
    lines = [head, "|" + "---|" * (len(COLUMNS) + 2)]
    for row in table_rows(results):
        cells = []
        for c in COLUMNS:
            if row[c] is None:  # nothing to judge the middle against
                cells.append("–")
                continue
            v = float(row[c])  # type: ignore[arg-type]
            cells.append(
                f"{int(v)}" if c == "flips" else f"{v:.3f}" if c != "end_error" else f"{v:.1e}"
            )
        lines.append(f"| {row['case']} | {row['method']} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
