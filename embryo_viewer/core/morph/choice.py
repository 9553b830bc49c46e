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
chosen W(t) is never less monotone on the sample than the linear morph, except where
the linear morph itself turns more triangles over than H was mended for: there a
fitted candidate at most :data:`FLIP_SLACK` less monotone that turns none over is
taken instead.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from embryo_viewer.core.evaluate.quality import path_triangles
from embryo_viewer.core.morph.candidates import (
    SAMPLE_STEPS,
    Choice,
    Scored,
    candidates_of,
    rank,
    reference_of,
    sample_edges,
    score,
    with_arap,
)
from embryo_viewer.core.morph.trajectory import (
    CORRECTIONS,
    INVERSE_TOL,
    LINEAR,
    Trajectory,
    TrajectoryEvaluator,
)
from embryo_viewer.core.warp.fit import FitResult

__all__ = [
    "FLIP_CHECKS",
    "FLIP_SLACK",
    "FLIP_STEPS",
    "choose_trajectory",
    "explain",
    "report",
    "shortlist",
    "with_path",
]


#: steps of the flip check
FLIP_STEPS = 100


#: at most this many candidates are checked for flips (each a walk over the piece)
FLIP_CHECKS = 3


#: when the linear morph turns more triangles over than the trajectory H was mended
#: for, a candidate that turns none over may be up to this much less monotone than the
#: linear morph on the sample (about two standard errors of a ratio on 2,000 edges)
FLIP_SLACK = 0.02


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
    when none does and the linear morph turns more over than the reference, a fitted
    candidate at most :data:`FLIP_SLACK` less monotone that turns none over; else the
    first that turns no more over than the linear morph or the reference (the linear
    morph is always one). With ``follow`` (j,) the candidates that may be taken carry
    the path of those vertices (``Scored.path``).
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
    linear_turns = _flips(linear.trajectory, V, H, faces)[0]
    # the linear morph turns more over than H was mended for: a candidate that turns
    # none over is taken though a little less monotone (at most FLIP_SLACK on the sample)
    near = [
        s for s in ranked if floor - FLIP_SLACK <= s.ratio < floor and s.trajectory.warp is not None
    ]
    for cand in near[:FLIP_CHECKS] if linear_turns > allowed else []:
        flips, path = _flips(cand.trajectory, V, H, faces, follow, limit=0)
        if flips == 0:
            return [replace(cand, path=path), *refused]
    worst = max(allowed, linear_turns)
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


def report(
    chosen: Scored, scored: Sequence[Scored], listed: Sequence[Scored]
) -> tuple[Scored, ...]:
    refused = {s.trajectory.label: s for s in listed if s.refused}
    rest = [refused.get(s.trajectory.label, s) for s in scored if s is not chosen]
    rest = [s for s in rest if s.trajectory.label != chosen.trajectory.label]
    return (chosen, *rest)


def explain(chosen: Scored, scored: Sequence[Scored]) -> str:
    """One sentence: what won, on how many edges, against linear and the best."""
    linear = next(s for s in scored if s.trajectory.is_linear)
    arap = next((s for s in scored if s.trajectory.is_arap and not s.refused), None)
    top = max((s for s in scored if not s.refused), key=lambda s: s.ratio)
    why = (
        f"{chosen.trajectory.label}: monotone on {chosen.ratio:.3f} of {chosen.judged} "
        f"sampled edges ({chosen.paper_ratio:.3f} by the paper's rule; linear {linear.ratio:.3f}"
    )
    for other in (arap, top):  # the ARAP method's score, and the best one's
        if other is not None and other is not chosen and other is not linear:
            why += f", {other.trajectory.label} {other.ratio:.3f}"
            if other is top:
                break
    why += ")"
    if chosen.trajectory.warp is None:
        why += "; no fitted W' keeps more edges monotone"
    elif chosen.ratio < linear.ratio:
        why += "; taken over the linear morph, which turns triangles over that it keeps"
    n_refused = sum(1 for s in scored if s.refused)
    if n_refused:
        why += f"; {n_refused} could not be undone on H"
    return why
