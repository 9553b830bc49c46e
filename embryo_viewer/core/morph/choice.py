"""The trajectory of one piece chosen by the paper's own criterion.

:func:`choose_trajectory` picks, for one piece, among the identity and every fitted
sequence whose landmark residual is near the best (:data:`RMS_BAND`), in each form of
the correction (:mod:`~embryo_viewer.core.morph.trajectory`), the one whose W(t) keeps
the most edges monotone (on a sample of the piece's edges); within
:data:`MONOTONE_TIE` of the most monotone, a fitted W' is preferred to the identity,
the paper's additive form to the body form and both to the ARAP form, then the least
deformation. Only candidates at least as monotone as the linear morph on the sample
may be taken, and of those the first that turns no more triangles over on the way
than the trajectory H was mended for (or, when none does, than the linear morph): the
chosen W(t) is never less monotone on the sample than the linear morph.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from embryo_viewer.core.evaluate.criterion import edge_rates, monotone_mask
from embryo_viewer.core.evaluate.quality import path_triangles
from embryo_viewer.core.morph.trajectory import (
    ARAP,
    CORRECTIONS,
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
    "Choice",
    "Scored",
    "candidates_of",
    "choose_trajectory",
    "explain",
    "rank",
    "reference_of",
    "report",
    "sample_edges",
    "score",
    "shortlist",
    "with_arap",
    "with_path",
]

#: candidates' landmark RMS at most best + max(RMS_BAND * best, 1e-3 * scale)
RMS_BAND = 0.5


#: monotone ratios within this of the best are a tie (decided by the preference)
MONOTONE_TIE = 0.01


#: edges and steps of the sample the choice is judged on
SAMPLE_EDGES = 2000


SAMPLE_STEPS = 50


#: steps of the flip check
FLIP_STEPS = 100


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
    #: (SAMPLE_STEPS + 1, j, 3) the path of the vertices the caller asked to follow
    path: np.ndarray | None = field(default=None, repr=False, compare=False)

    @property
    def ratio(self) -> float:
        return self.count / self.judged if self.judged else 1.0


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


def monotone_edges(
    evaluate: TrajectoryEvaluator, edges: np.ndarray, steps: int = SAMPLE_STEPS
) -> np.ndarray:
    """(e,) bool: the edges (e, 2) of W(t) whose length keeps one sign of change over
    t = k / steps (the criterion's rule,
    :func:`~embryo_viewer.core.evaluate.criterion.monotone_mask`)."""
    frames = evaluate.frames(np.arange(steps + 1) / steps)
    edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    d = frames[:, edges[:, 0]] - frames[:, edges[:, 1]]
    return monotone_mask(edge_rates(np.sqrt(np.einsum("sek,sek->se", d, d))))


def score(
    V: np.ndarray,
    H: np.ndarray,
    edges: np.ndarray,
    trials: Sequence[Scored],
    faces: np.ndarray | None = None,
) -> list[Scored]:
    """``trials`` with their monotone edges counted on ``edges`` (e, 2) of V -> H; a
    body form whose W'(1)^-1 does not bring H back is refused. An ARAP form is
    evaluated on the whole piece (``faces`` (f, 3)), the others on the edges' ends."""
    edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    used, local = np.unique(edges, return_inverse=True)
    local = local.reshape(-1, 2)
    size = float(np.ptp(V, axis=0).max()) if len(V) else 1.0
    out = []
    for trial in trials:
        if trial.trajectory.form == "arap":
            if faces is None:
                continue
            whole = TrajectoryEvaluator(trial.trajectory, V, H, faces)
            if whole.inverse_error() > INVERSE_TOL * size or whole._arap is None:
                out.append(replace(trial, judged=len(local), refused="W'(1) cannot be undone on H"))
                continue
            count = int(np.count_nonzero(monotone_edges(whole, edges)))
            out.append(replace(trial, count=count, judged=len(local)))
            continue
        ev = TrajectoryEvaluator(trial.trajectory, V[used], H[used])
        if not np.isfinite(ev.correction).all() or ev.inverse_error() > INVERSE_TOL * size:
            out.append(replace(trial, judged=len(local), refused="W'(1) cannot be undone on H"))
            continue
        count = int(np.count_nonzero(monotone_edges(ev, local)))
        out.append(replace(trial, count=count, judged=len(local)))
    return out


def _preference(s: Scored) -> tuple[bool, bool, bool, float]:
    t = s.trajectory
    return (t.warp is None, t.form == "arap", t.form != "additive", s.magnitude)


def rank(scored: Sequence[Scored]) -> list[Scored]:
    """The candidates that are not refused, best first: the most monotone, and within
    :data:`MONOTONE_TIE` of it a fitted W' before the identity, additive before body,
    then the least deformation."""
    ok = [s for s in scored if not s.refused]
    top = max(s.ratio for s in ok)
    tied = [s for s in ok if s.ratio >= top - MONOTONE_TIE]
    rest = [s for s in ok if s.ratio < top - MONOTONE_TIE]
    return sorted(tied, key=_preference) + sorted(rest, key=lambda s: -s.ratio)


#: at most this many candidates are checked for flips (each a walk over the piece)
FLIP_CHECKS = 3


class _Recorder:
    """An evaluator that keeps the positions of the vertices ``follow`` (j,) at the
    steps of the sample (t = k / SAMPLE_STEPS) as it is walked."""

    def __init__(self, ev: TrajectoryEvaluator, follow: np.ndarray | None) -> None:
        self.ev, self.follow = ev, follow
        self.frames: dict[int, np.ndarray] = {}

    def __call__(self, t: float) -> np.ndarray:
        P = self.ev(t)
        if self.follow is not None:
            self.frames[round(t * 1e9)] = P[self.follow]
        return P

    def path(self) -> np.ndarray | None:
        """(SAMPLE_STEPS + 1, j, 3), the steps not walked computed now."""
        if self.follow is None:
            return None
        ts = np.arange(SAMPLE_STEPS + 1) / SAMPLE_STEPS
        keys = [round(t * 1e9) for t in ts]
        return np.stack(
            [
                self.frames[k] if k in self.frames else self.ev(t)[self.follow]
                for k, t in zip(keys, ts, strict=True)
            ]
        )


def _flips(
    traj: Trajectory,
    V: np.ndarray,
    H: np.ndarray,
    faces: np.ndarray,
    follow: np.ndarray | None = None,
    limit: int | None = None,
) -> tuple[int, np.ndarray | None]:
    """The most triangles ``faces`` turned over at a step of ``traj``'s path (as
    :func:`~embryo_viewer.core.evaluate.quality.path_triangles` counts them), and the path of
    the vertices ``follow`` (see :class:`_Recorder`). The walk stops as soon as more
    than ``limit`` are turned over (the count is then a lower bound). A body form
    that W'(1)^-1 cannot undo somewhere on the piece (its path would jump at t = 1)
    counts as turning every triangle over."""
    ev = TrajectoryEvaluator(traj, V, H, faces)
    size = float(np.ptp(V, axis=0).max()) if len(V) else 1.0
    if ev.inverse_error() > INVERSE_TOL * size:  # W'(1)^-1 fails off the sample: a jump
        return len(faces) + 1, None
    rec = _Recorder(ev, follow)
    worst = path_triangles(rec, faces, FLIP_STEPS, quality=False, stop_above=limit)[0]
    return worst, (None if limit is not None and worst > limit else rec.path())


def shortlist(
    V: np.ndarray,
    H: np.ndarray,
    ranked: Sequence[Scored],
    faces: np.ndarray | None,
    reference: Trajectory | None,
    keep: int = 1,
    follow: np.ndarray | None = None,
    allowed: int | None = None,
    with_linear: bool = False,
) -> list[Scored]:
    """The candidates that may be taken, best first, then the refused ones.

    Only candidates at least as monotone as the linear morph are considered. Of
    those, the first ``keep`` that turn no more triangles ``faces`` (f, 3) over on
    the way than ``reference`` (the trajectory H was mended for) may be taken;
    when none does, the first that turns no more over than the linear morph or the
    reference (the linear morph is always one). With ``follow`` (j,) the candidates
    that may be taken carry the path of those vertices (``Scored.path``).
    ``allowed``: the reference's count when known (the mending reports it), else it
    is walked. ``with_linear``: the linear morph is one of those that may be taken
    whenever it turns no more over than the reference (a choice made with the
    neighbours may need it).
    """
    linear = next((s for s in ranked if s.trajectory.is_linear), None)
    floor = linear.ratio if linear is not None else 0.0
    fair = [s for s in ranked if s.ratio >= floor]
    if faces is None or len(faces) == 0 or reference is None:
        return [with_path(s, V, H, faces, follow) for s in fair[:keep]]
    if allowed is None:
        allowed = _flips(reference, V, H, faces)[0]
    out: list[Scored] = []
    refused: list[Scored] = []
    for cand in fair[:FLIP_CHECKS]:
        if _same(cand.trajectory, reference):  # what H was mended for: known
            out.append(with_path(cand, V, H, faces, follow))
            if len(out) >= keep:
                break
            continue
        flips, path = _flips(cand.trajectory, V, H, faces, follow, limit=allowed)
        if flips <= allowed:
            out.append(replace(cand, path=path))
            if len(out) >= keep:
                break
        else:
            refused.append(replace(cand, refused=f"turns more than {allowed} triangles over"))
    if with_linear and linear is not None and all(c is not linear for c in out):
        flips, path = _flips(linear.trajectory, V, H, faces, follow, limit=allowed)
        if flips <= allowed:
            out.append(replace(linear, path=path))
    if not out and reference is not None:  # what H was mended for, if fair
        ref = next((c for c in fair if _same(c.trajectory, reference)), None)
        if ref is not None:
            out.append(with_path(ref, V, H, faces, follow))
    if out:
        return out + refused
    if linear is None:
        return [with_path(s, V, H, faces, follow) for s in fair[:1]]
    worst = max(allowed, _flips(linear.trajectory, V, H, faces)[0])
    for cand in fair[:FLIP_CHECKS]:
        if cand is linear:
            break
        flips, path = _flips(cand.trajectory, V, H, faces, follow, limit=worst)
        if flips <= worst:
            rest = [r for r in refused if r.trajectory is not cand.trajectory]
            return [replace(cand, path=path), *rest]
    return [with_path(linear, V, H, faces, follow), *refused]


def _same(a: Trajectory, b: Trajectory) -> bool:
    """The same fitted sequence in the same form (the reference's W' is the best fit
    embedded in its order, a candidate's the sequence alone: compared by name)."""
    return a.form == b.form and a.label == b.label


def with_path(
    s: Scored, V: np.ndarray, H: np.ndarray, faces: np.ndarray | None, follow: np.ndarray | None
) -> Scored:
    if follow is None:
        return s
    ev = _Recorder(TrajectoryEvaluator(s.trajectory, V, H, faces), follow)
    return replace(s, path=ev.path())


def choose_trajectory(
    V: np.ndarray,
    H: np.ndarray,
    edges: np.ndarray,
    fit: FitResult | None,
    faces: np.ndarray | None = None,
    forms: Sequence[str] = CORRECTIONS["auto"],
    candidates: Sequence[Trajectory] | None = None,
) -> Choice:
    """The most monotone trajectory of ``V`` (n, 3) to ``H`` (n, 3) (see the module).

    Args:
        edges: (e, 2) int64 the piece's edges (indices into V); judged on
            :func:`sample_edges` of them.
        fit: the piece's landmark fit (its models are the candidates); None: linear.
        faces: (f, 3) int64 the piece's triangles, for the flip check (none: no check).
        forms: the forms of the correction allowed (:data:`CORRECTIONS`).
        candidates: the trajectories to choose among instead of the fit's (tests).
    """
    V = np.asarray(V, dtype=np.float64)
    H = np.asarray(H, dtype=np.float64)
    if fit is None and candidates is None:
        return Choice(LINEAR, (), "no fit: the linear morph")
    if candidates is not None:
        trials = [Scored(LINEAR, 0.0, 0.0)] + [
            Scored(c, 0.0, 0.0) for c in candidates if not c.is_linear
        ]
        reference = None
    else:
        assert fit is not None
        trials, reference = candidates_of(fit, forms), reference_of(fit)
    sample = sample_edges(edges)
    scored = score(V, H, sample, trials)
    if "arap" in forms and faces is not None and len(faces):
        scored += score(V, H, sample, with_arap(rank(scored)), faces)
    listed = shortlist(V, H, rank(scored), faces, reference, keep=1)
    chosen = listed[0]
    return Choice(chosen.trajectory, report(chosen, scored, listed), explain(chosen, scored))


def report(chosen: Scored, scored: Sequence[Scored], listed: Sequence[Scored]) -> tuple:
    refused = {s.trajectory.label: s for s in listed if s.refused}
    rest = [refused.get(s.trajectory.label, s) for s in scored if s is not chosen]
    rest = [s for s in rest if s.trajectory.label != chosen.trajectory.label]
    return (chosen, *rest)


def explain(chosen: Scored, scored: Sequence[Scored]) -> str:
    """One sentence: what won, on how many edges, against linear and the best."""
    linear = next(s for s in scored if s.trajectory.is_linear)
    top = max((s for s in scored if not s.refused), key=lambda s: s.ratio)
    why = (
        f"{chosen.trajectory.label}: monotone on {chosen.ratio:.3f} of {chosen.judged} "
        f"sampled edges (linear {linear.ratio:.3f}"
    )
    if top is not chosen:
        why += f", {top.trajectory.label} {top.ratio:.3f}"
    why += ")"
    if chosen.trajectory.warp is None:
        why += "; no fitted W' keeps more edges monotone"
    n_refused = sum(1 for s in scored if s.refused)
    if n_refused:
        why += f"; {n_refused} could not be undone on H"
    return why
