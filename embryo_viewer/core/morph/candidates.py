"""The candidates of a piece's trajectory and their scores: the identity and every
fitted sequence near the best landmark fit (:data:`RMS_BAND`) in each form of the
correction, each scored by the monotone edges of its W(t) on a sample of the piece's
edges, and ranked (:data:`MONOTONE_TIE`: a tie goes to a fitted W', the additive form,
then the least deformation). The choice among them is :mod:`~embryo_viewer.core.morph.choice`'s.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from embryo_viewer.core.evaluate.criterion import (
    edge_rates,
    monotone_mask,
    robust_monotone_mask,
)
from embryo_viewer.core.morph.trajectory import (
    ARAP,
    FORMS,
    INVERSE_TOL,
    LINEAR,
    Trajectory,
    TrajectoryEvaluator,
)
from embryo_viewer.core.warp.deform import Composite
from embryo_viewer.core.warp.fit import FitResult, OrderFit, order_name

__all__ = [
    "MONOTONE_TIE",
    "RMS_BAND",
    "SAMPLE_EDGES",
    "SAMPLE_STEPS",
    "TRAVEL_LIMIT",
    "Choice",
    "Scored",
    "candidates_of",
    "rank",
    "reference_of",
    "sample_edges",
    "score",
    "with_arap",
]


#: candidates' landmark RMS at most best + max(RMS_BAND * best, 1e-3 * scale)
RMS_BAND = 0.5


#: monotone ratios within this of the best are a tie (decided by the preference)
MONOTONE_TIE = 0.01


#: edges and steps of the sample the choice is judged on
SAMPLE_EDGES = 2000


SAMPLE_STEPS = 50


#: no candidate may move the sample's vertices, on average, more than this many times as
#: far as the linear morph does (straight from V to H): a rigid turn of up to half a turn
#: moves a point along an arc at most pi/2 times its chord (a half circle over its
#: diameter), and so does a bend or a twist within their limits; a longer path swings
#: out and comes back
TRAVEL_LIMIT = np.pi / 2


@dataclass(frozen=True)
class Scored:
    """One candidate of the choice: its trajectory, landmark RMS (model units; 0 for the
    identity, which does not fit the landmarks), deformation size, and the monotone
    edges of its W(t) on the sample (``count`` of ``judged``); ``refused`` says why it
    could not be taken."""

    trajectory: Trajectory
    rms: float
    magnitude: float
    count: int = 0
    judged: int = 0
    refused: str = ""
    #: the monotone edges by the paper's rule (``count`` is by the robust one)
    paper: int = 0
    #: (SAMPLE_STEPS + 1, j, 3) the path of the vertices the caller asked to follow
    path: np.ndarray | None = field(default=None, repr=False, compare=False)

    @property
    def ratio(self) -> float:
        """The monotone ratio on the sample by the criterion's robust rule."""
        return self.count / self.judged if self.judged else 1.0

    @property
    def paper_ratio(self) -> float:
        """The monotone ratio on the sample by the paper's rule."""
        return self.paper / self.judged if self.judged else 1.0


@dataclass(frozen=True)
class Choice:
    """The trajectory chosen for one piece, the candidates it was chosen from (the
    chosen first), and why, in one sentence."""

    chosen: Trajectory
    candidates: tuple[Scored, ...] = ()
    reason: str = ""

    @property
    def label(self) -> str:
        return self.chosen.label

    def to_dict(self) -> dict[str, object]:
        return {
            "chosen": self.chosen.label,
            "reason": self.reason,
            "candidates": [
                {
                    "trajectory": c.trajectory.label,
                    "monotone_ratio": c.ratio,
                    "paper_monotone_ratio": c.paper_ratio,
                    "landmark_rms": c.rms,
                    "magnitude": c.magnitude,
                    **({"refused": c.refused} if c.refused else {}),
                }
                for c in self.candidates
            ],
        }


def sample_edges(edges: np.ndarray, count: int = SAMPLE_EDGES) -> np.ndarray:
    """At most ``count`` of ``edges`` (e, 2), evenly spread over the list (deterministic)."""
    edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    if len(edges) <= count:
        return edges
    return edges[np.linspace(0, len(edges) - 1, count).astype(np.int64)]


def _fits_in_band(fit: FitResult) -> list[OrderFit]:
    models = [f for f in (fit.models or fit.fits) if f.valid and f.deformation is not None]
    if not any(f is fit.best for f in models):
        models.append(fit.best)
    best = min(f.rms for f in models)
    band = best + max(RMS_BAND * best, 1e-3 * fit.scale)
    seen: set[tuple[str, ...]] = set()
    out = []
    for f in sorted(models, key=lambda f: f.rms):
        key = tuple(f.active)
        if f.rms <= band and key not in seen:
            seen.add(key)
            out.append(f)
    return out


def reference_of(fit: FitResult) -> Trajectory:
    """The paper's trajectory: the best landmark fit, additive (the one H is mended for)."""
    return Trajectory(fit.deformation, "additive", order_name(fit.best.active))


def candidates_of(fit: FitResult, forms: Sequence[str] = FORMS) -> list[Scored]:
    """The identity, then every fitted sequence in the landmark band in each of the
    ``forms`` but the ARAP one (:func:`with_arap`) (unscored)."""
    out = [Scored(LINEAR, 0.0, 0.0)]
    forms = [f for f in forms if f != "arap"]
    for f in _fits_in_band(fit):
        assert f.deformation is not None
        steps = tuple(s for s, k in zip(f.deformation.steps, f.order, strict=True) if k in f.active)
        warp = Composite(steps)
        for form in forms:
            name = order_name(f.active) + ("" if form == "additive" else " body")
            out.append(Scored(Trajectory(warp, form, name), f.rms, f.magnitude))
    return out


def _form_name(label: str, form: str) -> str:
    base = label.removesuffix(" body").removesuffix(" arap")
    if base == "linear":
        return "arap" if form == "arap" else "linear"
    return base if form == "additive" else f"{base} {form}"


def with_arap(ranked: Sequence[Scored]) -> list[Scored]:
    """The ARAP-form candidates worth scoring (each costs a factorisation): the ARAP
    morph itself and the best-ranked fitted W' with the ARAP correction."""
    out = [Scored(ARAP, 0.0, 0.0)]
    fitted = [s for s in ranked if s.trajectory.warp is not None]
    if fitted:
        best = fitted[0]
        name = _form_name(best.trajectory.label, "arap")
        out.append(Scored(Trajectory(best.trajectory.warp, "arap", name), best.rms, best.magnitude))
    return out


def _monotone_on(frames: np.ndarray, edges: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(e,) bool twice: the edges (e, 2) of the path ``frames`` (s, n, 3) whose length
    keeps one sign of change, give-backs of a thousandth of their length ignored (the
    criterion's robust rule,
    :func:`~embryo_viewer.core.evaluate.criterion.robust_monotone_mask`: the choice
    does not judge a rigid part by its noise), and by the paper's rule."""
    edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    d = frames[:, edges[:, 0]] - frames[:, edges[:, 1]]
    rates = edge_rates(np.sqrt(np.einsum("sek,sek->se", d, d)))
    return robust_monotone_mask(rates), monotone_mask(rates)


def travel(frames: np.ndarray) -> float:
    """The mean length of the vertices' paths ``frames`` (s, n, 3), model units."""
    if frames.shape[1] == 0:
        return 0.0
    step = np.diff(frames, axis=0)
    return float(np.sqrt(np.einsum("snk,snk->sn", step, step)).sum(axis=0).mean())


def _counted(
    trial: Scored, frames: np.ndarray, edges: np.ndarray, straight: float, size: float
) -> Scored:
    """``trial`` with its monotone edges (e, 2) on ``frames`` (s, n, 3) counted, or
    refused when its path is longer than :data:`TRAVEL_LIMIT` times ``straight`` (the
    linear morph's mean path)."""
    far = travel(frames)
    if far > TRAVEL_LIMIT * straight + 1e-9 * size:
        why = (
            f"its path is {far / straight:.2f} times as long as the linear morph's"
            f" (at most {TRAVEL_LIMIT:.2f})"
            if straight > 0
            else "it moves a piece that the linear morph leaves in place"
        )
        return replace(trial, judged=len(edges), refused=why)
    robust, paper = _monotone_on(frames, edges)
    return replace(
        trial,
        count=int(np.count_nonzero(robust)),
        paper=int(np.count_nonzero(paper)),
        judged=len(edges),
    )


def score(
    V: np.ndarray,
    H: np.ndarray,
    edges: np.ndarray,
    trials: Sequence[Scored],
    faces: np.ndarray | None = None,
) -> list[Scored]:
    """``trials`` with their monotone edges counted on ``edges`` (e, 2) of V -> H, each
    walked over the sample's steps; a body form whose W'(1)^-1 does not bring H back is
    refused, and so is a path that travels further than :data:`TRAVEL_LIMIT` times the
    linear morph's. An ARAP form is evaluated on the whole piece (``faces`` (f, 3)),
    the others on the edges' ends."""
    edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    used, local = np.unique(edges, return_inverse=True)
    local = local.reshape(-1, 2)
    size = float(np.ptp(V, axis=0).max()) if len(V) else 1.0
    ts = np.arange(SAMPLE_STEPS + 1) / SAMPLE_STEPS
    gap = H[used] - V[used]
    straight = float(np.sqrt(np.einsum("ij,ij->i", gap, gap)).mean()) if len(used) else 0.0
    out = []
    for trial in trials:
        if trial.trajectory.form == "arap":
            if faces is None:
                continue
            whole = TrajectoryEvaluator(trial.trajectory, V, H, faces)
            if whole.inverse_error() > INVERSE_TOL * size or whole._arap is None:
                out.append(replace(trial, judged=len(local), refused="W'(1) cannot be undone on H"))
                continue
            out.append(_counted(trial, whole.frames(ts)[:, used], local, straight, size))
            continue
        ev = TrajectoryEvaluator(trial.trajectory, V[used], H[used])
        if not np.isfinite(ev.correction).all() or ev.inverse_error() > INVERSE_TOL * size:
            out.append(replace(trial, judged=len(local), refused="W'(1) cannot be undone on H"))
            continue
        out.append(_counted(trial, ev.frames(ts), local, straight, size))
    return out


def _preference(s: Scored) -> tuple[bool, bool, bool, float]:
    t = s.trajectory
    return (t.warp is None, t.form == "arap", t.form != "additive", s.magnitude)


def rank(scored: Sequence[Scored]) -> list[Scored]:
    """The candidates that are not refused, best first: the most monotone by the robust
    rule; within :data:`MONOTONE_TIE` of it, those also within the tie of the most
    monotone of them by the paper's rule are tied (a fitted W' before the identity,
    additive before body, then the least deformation), then the rest of the band and
    the others, most monotone first."""
    ok = [s for s in scored if not s.refused]
    top = max(s.ratio for s in ok)
    band = [s for s in ok if s.ratio >= top - MONOTONE_TIE]
    top_paper = max(s.paper_ratio for s in band)
    tied = [s for s in band if s.paper_ratio >= top_paper - MONOTONE_TIE]
    rest = [s for s in ok if all(s is not t for t in tied)]
    return sorted(tied, key=_preference) + sorted(rest, key=lambda s: -s.ratio)
