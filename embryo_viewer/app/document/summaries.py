"""The fit and the trajectory in words, for the status bar and tooltips (no Qt)."""

from __future__ import annotations

__all__ = ["fit_summary", "trajectory_reasons", "trajectory_summary"]


def trajectory_summary(morph) -> str:  # type: ignore[no-untyped-def]
    """What the criterion chose for the proposed W(t), piece by piece, for the status bar."""
    parts = [f"{name}: {c.label}" for name, c in morph.choices.items() if c]
    return "Trajectory chosen by the criterion: " + "; ".join(parts) if parts else ""


def trajectory_reasons(morph) -> str:  # type: ignore[no-untyped-def]
    """Why each piece's trajectory won, one line a piece (the method box's tooltip); with
    partitions, each line says which landmarks the piece's fit used, and why; a last
    line says what the monotone projection moved, where it was kept."""
    scope = {morph.name(p): p.fit_scope for p in morph.pieces} if morph.spec is not None else {}
    lines = [
        f"{name}{f' (fit: {scope[name]})' if name in scope else ''}: {c.reason}"
        for name, c in morph.choices.items()
        if c
    ]
    if morph.projection is not None:  # the last line: the whole path's
        lines.append(morph.projection.describe())
    return "\n".join(lines)


def fit_summary(fit) -> str:  # type: ignore[no-untyped-def]
    """The chosen order, its RMS and the RMS of all six orders, for the status bar."""
    short = {"affine": "A", "twist": "T", "bend": "B"}
    six = " · ".join(
        "".join(short[k] for k in name.split("-")) + f" {rms:.3g}"
        for name, rms in fit.residuals.items()
        if len(name.split("-")) == 3
    )
    return (
        f"Fitted: order {' → '.join(fit.order)}, landmark RMS {fit.residual_rms:.4g}"
        f" (the six orders, A affine, T twist, B bend: {six})"
    )
