"""The paper's figures, drawn with matplotlib (no pyplot, no GUI backend).

The same functions draw the PNGs of the command line and, later, the app's
docks: :func:`plot_rates` is the Fig. 4 rate plot everywhere.
"""

from __future__ import annotations

import io
import os
from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure

from embryo_viewer.core.evaluate.criterion import edge_lengths, edge_rates
from embryo_viewer.core.geometry.axes import principal_axes
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.morph import Morph
from embryo_viewer.io.atomic import atomic_write_bytes

__all__ = [
    "EDGE_COLOURS",
    "METHOD_COLOURS",
    "edge_labels",
    "observed_rates",
    "plot_rates",
    "render_mesh",
    "save_figure",
]

#: one colour per observed edge a, b, c, d, ... (colour-blind safe, Okabe-Ito)
EDGE_COLOURS = ("#E69F00", "#56B4E9", "#009E73", "#CC79A7", "#D55E00", "#0072B2", "#F0E442")
METHOD_COLOURS = {"linear": "#D55E00", "proposed": "#0072B2", "arap": "#009E73", "truth": "#555555"}
SKIN = np.array([0.93, 0.80, 0.72])


def edge_labels(count: int) -> list[str]:
    """'a', 'b', ... for ``count`` observed edges."""
    return [chr(ord("a") + i) if i < 26 else f"e{i}" for i in range(count)]


def save_figure(fig: Figure, path: str | os.PathLike[str], dpi: int = 150) -> None:
    """Render ``fig`` to PNG and write it atomically."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": "embryo-viewer"})
    atomic_write_bytes(path, buf.getvalue())


def _view_basis(V: np.ndarray) -> np.ndarray:
    """(3, 3) rows: screen x, screen y, depth (towards the viewer), from principal axes."""
    vt = principal_axes(V)[1]
    up, right = vt[0], vt[1]  # longest extent vertical
    if up[1] < 0:
        up = -up
    depth = np.cross(right, up)
    return np.vstack([right, up, depth])


def render_mesh(
    ax: Axes,
    V: np.ndarray,
    F: np.ndarray,
    basis: np.ndarray | None = None,
    colour: Sequence[float] = tuple(SKIN),
    alpha: float = 1.0,
) -> np.ndarray:
    """Draw a shaded orthographic view of (V (n, 3), F (m, 3)) on ``ax``.

    Faces are depth-sorted (painter's algorithm) and lit by a headlight.
    Returns the (3, 3) view basis used, so overlays can project with it.
    """
    basis = _view_basis(V) if basis is None else basis
    p = V @ basis.T
    tri = p[F]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    norm = np.linalg.norm(n, axis=1)
    norm[norm == 0] = 1.0
    shade = np.abs(n[:, 2]) / norm
    order = np.argsort(tri[:, :, 2].mean(axis=1))
    col = np.clip(np.asarray(colour)[None, :] * (0.35 + 0.65 * shade[order, None]), 0, 1)
    rgba = np.column_stack([col, np.full(len(col), alpha)])
    ax.add_collection(
        PolyCollection(tri[order, :, :2], facecolors=rgba, edgecolors=rgba, linewidths=0.2)
    )
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_axis_off()
    return basis


def observed_rates(morph: Morph, pairs: np.ndarray, steps: int = 100) -> np.ndarray:
    """Rates (steps, q) of the vertex pairs ``pairs`` (q, 2) under ``morph``."""
    lengths = np.stack([edge_lengths(morph.evaluate(k / steps), pairs) for k in range(steps + 1)])
    return edge_rates(lengths)


def plot_rates(
    ax: Axes,
    rates: np.ndarray,
    labels: Sequence[str],
    title: str = "",
    ylim: tuple[float, float] | None = None,
    cursor: float | None = None,
) -> None:
    """The Fig. 4 plot: rate r_e(k) of each observed edge vs the step k (0 to N).

    Args:
        rates: (N, q) float64 rates.
        labels: q edge labels (a, b, c, d).
        cursor: a time t in [0, 1] to mark with a vertical line.
    """
    steps = rates.shape[0]
    k = np.arange(steps)
    for j, label in enumerate(labels):
        ax.plot(k, rates[:, j], color=EDGE_COLOURS[j % len(EDGE_COLOURS)], lw=1.6, label=label)
    ax.axhline(0.0, color="0.4", lw=0.8)
    if cursor is not None:
        ax.axvline(cursor * steps, color="0.2", lw=1.0, ls="--")
    ax.set_xlim(0, steps)
    if ylim is not None:
        ax.set_ylim(*ylim)
    ax.set_xlabel("step k (t = k / N)")
    ax.set_ylabel("edge-length change rate r")
    if title:
        ax.set_title(title)
    ax.grid(True, lw=0.3, alpha=0.6)
    ax.legend(loc="best", fontsize=8, title="edge", title_fontsize=8)


def common_ylim(*rates: np.ndarray) -> tuple[float, float]:
    """A y range that holds all ``rates`` with a 5% margin."""
    lo = min(float(np.min(r)) for r in rates)
    hi = max(float(np.max(r)) for r in rates)
    pad = 0.05 * max(hi - lo, 1e-9)
    return lo - pad, hi + pad


def fig4_figure(
    source: Mesh, morphs: dict[str, Morph], pairs: np.ndarray, steps: int = 100
) -> tuple[Figure, dict[str, np.ndarray]]:
    """The paper's Fig. 4: (a) the source with the observed edges, (b) linear, (c) proposed."""
    labels = edge_labels(len(pairs))
    rates = {m: observed_rates(morphs[m], pairs, steps) for m in ("linear", "proposed")}
    ylim = common_ylim(*rates.values())
    fig = Figure(figsize=(13, 4.2), layout="constrained")
    axes = fig.subplots(1, 3, width_ratios=[0.8, 1, 1])
    basis = render_mesh(axes[0], source.V, source.F)
    for j, (i, k) in enumerate(pairs):
        seg = source.V[[i, k]] @ basis.T
        colour = EDGE_COLOURS[j % len(EDGE_COLOURS)]
        # draw the edge enlarged about its midpoint so that it can be seen
        mid = seg.mean(axis=0)
        big = mid + 6.0 * (seg - mid)
        axes[0].plot(big[:, 0], big[:, 1], color=colour, lw=3, solid_capstyle="round", zorder=5)
        axes[0].annotate(
            labels[j],
            big[1, :2],
            xytext=(6, 6),
            textcoords="offset points",
            color=colour,
            fontsize=13,
            fontweight="bold",
            zorder=6,
        )
    axes[0].set_title("(a) source and observed edges")
    plot_rates(axes[1], rates["linear"], labels, "(b) linear interpolation", ylim)
    title = f"(c) proposed ({trajectory_title(morphs['proposed'])})"
    if len(title) > 44:  # wider than its panel: the trajectory on a line of its own
        title = title.replace(" (", "\n(", 1)
    plot_rates(axes[2], rates["proposed"], labels, title, ylim)
    return fig, rates


def trajectory_title(morph: Morph) -> str:
    """The proposed morph's trajectory in words: "affine → bend → twist, carried by the
    body" (the largest partition's, for a partitioned morph)."""
    if morph.choice is None:
        return " → ".join(morph.fit.order) if morph.fit is not None else ""
    label = morph.choice.label
    forms = {" body": ", carried by the body", " arap": ", ARAP correction"}
    tail = next((words for end, words in forms.items() if label.endswith(end)), "")
    base = label.removesuffix(" body").removesuffix(" arap")
    return " → ".join(base.split("-")) + tail


def fig3_case(angle_deg: float = 90.0) -> tuple[Mesh, Mesh, dict[str, Morph]]:
    """The Fig. 3 case: a 2 x 1 rectangle (a thin slab), the target rotated in its plane.

    The target is the source rotated by ``angle_deg`` about the slab's normal
    and moved aside. The 8 corners are the landmarks.
    """
    from embryo_viewer.core.morph.build import build_morphs

    x = np.array([-1.0, 1.0])
    y = np.array([-0.5, 0.5])
    z = np.array([-0.1, 0.1])
    V = np.array([[a, b, c] for c in z for b in y for a in x])
    # the 12 triangles of a box, outward oriented
    F = np.array(
        [
            [0, 2, 3],
            [0, 3, 1],
            [4, 5, 7],
            [4, 7, 6],
            [0, 1, 5],
            [0, 5, 4],
            [2, 6, 7],
            [2, 7, 3],
            [0, 4, 6],
            [0, 6, 2],
            [1, 3, 7],
            [1, 7, 5],
        ]
    )
    a = np.radians(angle_deg)
    rot = np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0], [0.0, 0.0, 1.0]])
    T = V @ rot.T + [3.5, 0.0, 0.0]
    source, target = Mesh(V, F, "rectangle"), Mesh(T, F, "rotated rectangle")
    morphs = build_morphs(source, target, V, T)
    return source, target, morphs


def fig3_figure(steps: int = 100) -> Figure:
    """The paper's Fig. 3: linear interpolation shrinks then stretches; the proposed does not."""
    source, target, morphs = fig3_case()
    top = [0, 1, 3, 2]  # the outline of the rectangle seen from above (z up)
    long_edge = np.array([[0, 1]])
    fig = Figure(figsize=(14, 4.0), layout="constrained")
    axes = fig.subplots(1, 3, width_ratios=[1, 1, 1.1])
    titles = {"linear": "(a) linear interpolation", "proposed": "(b) proposed (polar affine)"}
    for ax, method in zip(axes[:2], ("linear", "proposed"), strict=True):
        colour = METHOD_COLOURS[method]
        for P, kw in (
            (source.V, {"color": "0.15", "lw": 2.2, "label": "source t = 0"}),
            (target.V, {"color": "0.15", "lw": 2.2, "ls": ":", "label": "target t = 1"}),
        ):
            loop = P[top + [top[0]], :2]
            ax.plot(loop[:, 0], loop[:, 1], **kw)
        for t in (0.25, 0.5, 0.75):
            loop = morphs[method].evaluate(t)[top + [top[0]], :2]
            ax.fill(loop[:, 0], loop[:, 1], color=colour, alpha=0.10 if t != 0.5 else 0.25)
            ax.plot(
                loop[:, 0],
                loop[:, 1],
                color=colour,
                lw=2.0 if t == 0.5 else 0.9,
                label="t = 0.5" if t == 0.5 else ("t = 0.25, 0.75" if t == 0.25 else None),
            )
        ax.set_aspect("equal")
        ax.set_xlim(-1.4, 4.9)
        ax.set_ylim(-1.9, 1.6)
        ax.set_title(titles[method])
        ax.legend(loc="lower center", fontsize=8, ncol=4, frameon=False)
        ax.set_axis_off()
    bx = axes[2]
    k = np.arange(steps)
    for method in ("linear", "proposed"):
        r = observed_rates(morphs[method], long_edge, steps)[:, 0]
        bx.plot(k, r, color=METHOD_COLOURS[method], lw=1.8, label=method)
    bx.axhline(0.0, color="0.4", lw=0.8)
    bx.set_xlim(0, steps)
    bx.set_xlabel("step k (t = k / N)")
    bx.set_ylabel("change rate of the long edge")
    bx.set_title("(c) edge-length change rate")
    bx.grid(True, lw=0.3, alpha=0.6)
    bx.legend()
    return fig


def load_series_distances(series_dir: str | os.PathLike[str]) -> dict[int, dict[str, float]]:
    """Fig. 2 distances of every stage of a written series (``models.json``)."""
    from pathlib import Path

    from embryo_viewer.core.geometry.geodesic import feature_distances
    from embryo_viewer.io.series_folder import read_series

    return {m.stage: feature_distances(m.mesh, m.landmarks) for m in read_series(Path(series_dir))}


FIG2_STYLE = {
    "hand": ("#E69F00", "o"),
    "arm": ("#0072B2", "s"),
    "forearm": ("#009E73", "^"),
    "upper arm": ("#CC79A7", "v"),
    "tail": ("#D55E00", "D"),
}


def fig2_figure(distances: dict[int, dict[str, float]]) -> Figure:
    """The paper's Fig. 2: geodesic feature-point distances over the stages."""
    fig = Figure(figsize=(8, 4.6), layout="constrained")
    ax = fig.subplots()
    for name, (colour, marker) in FIG2_STYLE.items():
        stages = [s for s in sorted(distances) if name in distances[s]]
        if stages:
            ax.plot(
                stages,
                [distances[s][name] for s in stages],
                color=colour,
                marker=marker,
                lw=1.8,
                label=name,
            )
    ax.set_xlabel("Carnegie stage")
    ax.set_ylabel("geodesic distance (normalised: limb roots 1 apart)")
    ax.set_xticks(sorted(distances))
    ax.set_title("Fig. 2: geodesic distances between feature points (synthetic models)")
    ax.grid(True, lw=0.3, alpha=0.6)
    ax.legend(loc="upper left", fontsize=9)
    return fig


def validation_figure(results: Sequence[object]) -> Figure:
    """The validation table as bars: per case, each method's monotone ratio (top) and
    the distance of W(0.5) from the real middle or the truth (bottom); ``results`` are
    :class:`~embryo_viewer.validation.CaseResult`."""
    fig = Figure(figsize=(13, 6.4), layout="constrained")
    axes = fig.subplots(2, 1, sharex=True)
    names = [r.case for r in results]  # type: ignore[attr-defined]
    methods = [
        m for m in ("linear", "proposed", "arap", "truth") if any(m in r.metrics for r in results)
    ]  # type: ignore[attr-defined]
    width = 0.8 / len(methods)
    x = np.arange(len(names))
    for j, method in enumerate(methods):
        for ax, key in zip(axes, ("monotone", "mid_error"), strict=True):
            vals = [r.metrics.get(method, {}).get(key) for r in results]  # type: ignore[attr-defined]
            vals = [np.nan if v is None else v for v in vals]
            ax.bar(
                x + (j - (len(methods) - 1) / 2) * width,
                vals,
                width,
                label=method,
                color=METHOD_COLOURS.get(method, "#999999"),
            )
    axes[0].set_ylabel("monotone edge ratio")
    axes[0].set_ylim(0, 1.05)
    axes[0].legend(ncol=len(methods), loc="lower left", fontsize=8)
    axes[1].set_ylabel("W(0.5) distance\n(of the diagonal)")
    axes[1].set_xticks(x, names, rotation=30, ha="right", fontsize=8)
    for ax in axes:
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_title("Validation: real limb-bud growth and known trajectories")
    return fig
