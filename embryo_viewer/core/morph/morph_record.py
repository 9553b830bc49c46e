"""A built morph as plain data: JSON-ready values and named arrays, and back.

What the build settles, and what evaluating, the criterion and the reports need,
is kept: per piece the targets ``H``, the fits (every order and sequence, with their
residuals), the correspondence's counts and the trajectory's choice with its scored
candidates; the proposed path's monotone projection (its moves at the keyframes); for
the whole mesh the partition labels the morph used (the project's, with the junction
ears given across). What a morph rebuilds cheaply from its
meshes is not kept: the pieces' vertices and triangles, the evaluators, ``H`` of a
target with the source's connectivity. The disk maps of the correspondences
(``source_uv``, ``target_uv``) are not kept either: nothing downstream of the build
reads them, and they would double the record; a morph from a record has them as
(0, 2) arrays.

The floats go through JSON as Python writes them (shortest repr, exact on reading
back) and the arrays as they are, so a morph from its record evaluates
bit-identically to the one built. A record that does not fit its meshes raises
:class:`RecordError` (it is never half used).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from embryo_viewer.core.correspond.correspondence import Correspondence
from embryo_viewer.core.correspond.partition_spec import PartitionSpec
from embryo_viewer.core.correspond.partitions import submesh
from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.candidates import Choice
from embryo_viewer.core.morph.morph import METHODS, Morph, Piece
from embryo_viewer.core.morph.projection import Projection
from embryo_viewer.core.morph.record_values import (
    RecordError,
    array_of,
    choice_of,
    correspondence_of,
    count_of,
    fit_of,
    number_of,
    text_of,
    warp_of,
)
from embryo_viewer.core.morph.trajectory import Trajectory
from embryo_viewer.core.warp.fit import FitResult, OrderFit

__all__ = ["RECORD_VERSION", "RecordError", "morphs_from_record", "record_of"]

#: the layout of a record; a record of another version is not read
RECORD_VERSION = 1


# ------------------------------------------------------------------ to plain data


def _order_fit(f: OrderFit) -> dict[str, Any]:
    return {
        "order": list(f.order),
        "deformation": None if f.deformation is None else f.deformation.to_dict(),
        "rms": float(f.rms),
        "magnitude": float(f.magnitude),
        "valid": bool(f.valid),
        "message": f.message,
        "active": list(f.active),
    }


def _fit(r: FitResult) -> dict[str, Any]:
    return {
        "best": _order_fit(r.best),
        "fits": [_order_fit(f) for f in r.fits],
        "models": [_order_fit(f) for f in r.models],
        "scale": float(r.scale),
        "landmark_residuals": [float(x) for x in np.asarray(r.landmark_residuals).ravel()],
    }


def _trajectory(t: Trajectory) -> dict[str, Any]:
    return {
        "warp": None if t.warp is None else t.warp.to_dict(),
        "form": t.form,
        "label": t.label,
    }


def _choice(c: Choice) -> dict[str, Any]:
    return {
        "chosen": _trajectory(c.chosen),
        "reason": c.reason,
        "candidates": [
            {
                "trajectory": _trajectory(s.trajectory),
                "rms": float(s.rms),
                "magnitude": float(s.magnitude),
                "count": int(s.count),
                "paper": int(s.paper),
                "judged": int(s.judged),
                "refused": s.refused,
            }
            for s in c.candidates
        ],
    }


def _correspondence(c: Correspondence) -> dict[str, Any]:
    return {
        "smoothing": float(c.smoothing),
        "landmark_error_uv": float(c.landmark_error_uv),
        "folds": int(c.folds),
        "turned": int(c.turned),
        "spread_rounds": [int(x) for x in c.spread_rounds],
    }


def record_of(
    morphs: dict[str, Morph],
) -> tuple[dict[str, Any], dict[str, np.ndarray]] | None:
    """The record of a build (the dict :func:`~embryo_viewer.core.morph.build.build_morphs`
    returned): JSON-ready values and named arrays. None when the build has no
    proposed morph (nothing was fitted or chosen to keep)."""
    proposed = morphs.get("proposed")
    if proposed is None:
        return None
    moves, moved = _projection(proposed.projection)
    if proposed.spec is None:
        assert proposed.fit is not None and proposed.choice is not None
        meta = {
            "version": RECORD_VERSION,
            "kind": "whole",
            "fit": _fit(proposed.fit),
            "choice": _choice(proposed.choice),
            "projection": moves,
        }
        return meta, moved
    fits: list[FitResult] = []
    index: dict[int, int] = {}
    pieces = []
    spec = proposed.spec
    arrays: dict[str, np.ndarray] = {
        "spec_source": np.asarray(spec.source, dtype=np.int64),
        "spec_target": np.asarray(spec.target, dtype=np.int64),
    }
    for i, p in enumerate(proposed.pieces):
        if p.fit is not None and id(p.fit) not in index:
            index[id(p.fit)] = len(fits)
            fits.append(p.fit)
        arrays[f"H{i}"] = np.asarray(p.H, dtype=np.float64)
        pieces.append(
            {
                "pid": int(p.pid),
                "fit": None if p.fit is None else index[id(p.fit)],
                "fit_scope": p.fit_scope,
                "warp": None if p.warp is None else p.warp.to_dict(),
                "correspondence": (
                    None if p.correspondence is None else _correspondence(p.correspondence)
                ),
                "choice": None if p.choice is None else _choice(p.choice),
            }
        )
    meta = {
        "version": RECORD_VERSION,
        "kind": "partitioned",
        "names": [[int(k), v] for k, v in sorted(spec.names.items())],
        "ears_moved": int(spec.ears_moved),
        "fits": [_fit(f) for f in fits],
        "pieces": pieces,
        "projection": moves,
    }
    return meta, {**arrays, **moved}


def _projection(p: Projection | None) -> tuple[dict[str, Any] | None, dict[str, np.ndarray]]:
    if p is None:
        return None, {}
    meta = {"before": float(p.before), "after": float(p.after), "largest": float(p.largest)}
    arrays = {
        "projection_verts": np.asarray(p.verts, dtype=np.int64),
        "projection_moves": np.asarray(p.moves, dtype=np.float64),
    }
    return meta, arrays


def _projection_of(meta: Any, arrays: dict[str, np.ndarray], n: int) -> Projection | None:
    """The recorded projection of a morph of ``n`` vertices (None: none recorded)."""
    if meta is None:
        return None
    if not isinstance(meta, dict):
        raise RecordError("the projection is not an object")
    verts = arrays.get("projection_verts")
    if verts is None or verts.dtype != np.int64 or verts.ndim != 1:
        raise RecordError("the projection's vertices are missing or not int64 (j,)")
    if len(verts) and (verts.min() < 0 or verts.max() >= n or np.any(np.diff(verts) <= 0)):
        raise RecordError("the projection's vertices are not increasing indices of the source")
    moves = arrays.get("projection_moves")
    if moves is None or moves.ndim != 3 or moves.shape[1:] != (len(verts), 3) or len(moves) < 2:
        raise RecordError("the projection's moves are missing or not (k + 1, j, 3)")
    moves = array_of(arrays, "projection_moves", np.float64, moves.shape)
    if np.any(moves[0]) or np.any(moves[-1]):
        raise RecordError("the projection moves a vertex at t = 0 or t = 1")
    return Projection(
        verts,
        moves,
        number_of(meta.get("before"), "the projection's ratio before"),
        number_of(meta.get("after"), "the projection's ratio after"),
        number_of(meta.get("largest"), "the projection's largest move"),
    )


# ------------------------------------------------------------------ back


def morphs_from_record(
    meta: dict[str, Any],
    arrays: dict[str, np.ndarray],
    source: Mesh,
    target: Mesh,
    methods: Sequence[str] = METHODS,
) -> dict[str, Morph]:
    """The morphs ``methods`` of the build recorded in ``meta`` and ``arrays``
    (:func:`record_of`), of ``source`` onto ``target``.

    Raises:
        RecordError: the record is of another version, or does not fit the meshes.
    """
    if not isinstance(meta, dict) or meta.get("version") != RECORD_VERSION:
        raise RecordError("a record of another version")
    for method in methods:
        if method not in METHODS:
            raise RecordError(f"unknown method {method!r}")
    if meta.get("kind") == "whole":
        out = _whole_morphs(meta, source, target, methods)
    elif meta.get("kind") == "partitioned":
        spec, pieces = _spec_of(meta, arrays, source, target), []
        raw_pieces, raw_fits = meta.get("pieces"), meta.get("fits")
        assert isinstance(raw_pieces, list) and isinstance(raw_fits, list)  # _spec_of checked
        fits = [fit_of(f, f"fit {i}") for i, f in enumerate(raw_fits)]
        pieces = [
            _piece_of(d, i, arrays, source, spec.source, fits) for i, d in enumerate(raw_pieces)
        ]
        out = {m: Morph(m, np.array(source.V), pieces, spec, source.F) for m in methods}
    else:
        raise RecordError("a record of an unknown kind")
    return _with_projection(out, _projection_of(meta.get("projection"), arrays, source.n_vertices))


def _whole_morphs(
    meta: dict[str, Any], source: Mesh, target: Mesh, methods: Sequence[str]
) -> dict[str, Morph]:
    """The morphs of a record of one piece (one connectivity: vertex i goes to vertex i)."""
    if not source.same_connectivity(target):
        raise RecordError("a record of one piece for meshes of their own connectivity")
    fit = fit_of(meta.get("fit"), "the fit")
    choice = choice_of(meta.get("choice"), "the choice")
    V, h = np.array(source.V), np.array(target.V)
    return {
        m: Morph.whole(
            m,
            V,
            h,
            faces=source.F,
            fit=fit if m == "proposed" else None,
            choice=choice if m == "proposed" else None,
        )
        for m in methods
    }


def _spec_of(
    meta: dict[str, Any], arrays: dict[str, np.ndarray], source: Mesh, target: Mesh
) -> PartitionSpec:
    """The partitions of a partitioned record (its pieces checked to be theirs)."""
    labels = array_of(arrays, "spec_source", np.int64, (source.n_faces,))
    raw_pieces, raw_fits = meta.get("pieces"), meta.get("fits")
    if not isinstance(raw_pieces, list) or not isinstance(raw_fits, list) or not raw_pieces:
        raise RecordError("no pieces")
    pids = sorted(int(x) for x in np.unique(labels))
    if [d.get("pid") if isinstance(d, dict) else None for d in raw_pieces] != pids:
        raise RecordError("the pieces are not the partitions of the labels")
    target_labels = array_of(arrays, "spec_target", np.int64, (target.n_faces,))
    raw_names = meta.get("names")
    if not isinstance(raw_names, list) or not all(
        isinstance(n, list) and len(n) == 2 and isinstance(n[0], int) for n in raw_names
    ):
        raise RecordError("the partitions' names are not a list of [id, name]")
    names = {int(k): text_of(v, f"the name of partition {k}") for k, v in raw_names}
    moved = count_of(meta.get("ears_moved"), "ears moved")
    return PartitionSpec(labels, target_labels, names, moved)


def _piece_of(
    d: dict[str, Any],
    i: int,
    arrays: dict[str, np.ndarray],
    source: Mesh,
    labels: np.ndarray,
    fits: list[FitResult],
) -> Piece:
    """Piece ``i`` of a partitioned record, its entry ``d``."""
    what = f"piece {i}"
    sub, verts = submesh(source, labels == d["pid"])
    H = array_of(arrays, f"H{i}", np.float64, (len(verts), 3))
    k = d.get("fit")
    if k is not None and (isinstance(k, bool) or not isinstance(k, int) or not 0 <= k < len(fits)):
        raise RecordError(f"{what}: no such fit {k!r}")
    corr = d.get("correspondence")
    choice = d.get("choice")
    if choice is None:
        raise RecordError(f"{what} has no trajectory's choice")
    return Piece(
        d["pid"],
        verts,
        H,
        warp_of(d.get("warp"), what),
        None if k is None else fits[k],
        text_of(d.get("fit_scope"), what),
        None if corr is None else correspondence_of(corr, H, what),
        choice=choice_of(choice, what),
        faces=sub.F,
    )


def _with_projection(morphs: dict[str, Morph], projection: Projection | None) -> dict[str, Morph]:
    if projection is None or "proposed" not in morphs:
        return morphs
    return {**morphs, "proposed": morphs["proposed"].projected(projection)}
