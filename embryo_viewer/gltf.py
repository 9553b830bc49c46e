"""A morph as a glTF 2.0 file: morph targets and an animation of their weights.

W(t) is sampled adaptively (:func:`samples`): an interval is halved while the straight
blend of its ends is further than the tolerance from W at its middle (or at its
quarters), so that a bend stays a bend and a near-linear stretch costs few samples.
The mesh holds W(0) and one morph target per further sample (its positions and
normals less W(0)'s, float32); the animation plays the weights with LINEAR
interpolation so that between two samples the shape is their straight blend, which
is what the tolerance bounds. Written with pygltflib as ``.glb`` (one binary file) or
``.gltf`` (JSON with the buffer embedded), atomically.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from embryo_viewer.core.geometry.mesh import vertex_normals
from embryo_viewer.errors import InputError

__all__ = [
    "DURATION",
    "MAX_SAMPLES",
    "TOLERANCE",
    "Part",
    "Sampled",
    "chain_parts",
    "check_suffix",
    "check_tolerance",
    "gltf_bytes",
    "samples",
    "weights_at",
]

#: the chords between samples stay within this fraction of the source's diagonal
TOLERANCE = 2e-3

#: the most samples of one morph (t = 0 and t = 1 among them)
MAX_SAMPLES = 129

#: seconds the animation of t from 0 to 1 takes
DURATION = 4.0


@dataclass(frozen=True)
class Sampled:
    """A morph sampled for export: times ``t`` (s,) from 0 to 1, positions ``P`` (s, n, 3)
    and the triangles ``F`` (m, 3); ``error`` the largest distance of a chord from W,
    over the diagonal, where it was measured."""

    t: np.ndarray
    P: np.ndarray
    F: np.ndarray
    error: float


def _gap(evaluate: Callable[[float], np.ndarray], a: float, b: float, Pa: np.ndarray,
         Pb: np.ndarray) -> float:
    """The largest distance of the chord Pa -> Pb from W at the quarters of [a, b]."""
    worst = 0.0
    for w in (0.25, 0.5, 0.75):
        d = evaluate(a + w * (b - a)) - ((1.0 - w) * Pa + w * Pb)
        worst = max(worst, float(np.sqrt(np.einsum("ij,ij->i", d, d)).max(initial=0.0)))
    return worst


def check_tolerance(tolerance: float) -> None:
    """Raise InputError unless ``tolerance`` is a positive finite number."""
    if not (np.isfinite(tolerance) and tolerance > 0):
        raise InputError(f"--tolerance must be a positive number, got {tolerance:g}")


def check_suffix(path: str | os.PathLike[str]) -> str:
    """``path``'s suffix, ".glb" or ".gltf" (InputError for any other)."""
    suffix = Path(path).suffix.lower()
    if suffix not in (".glb", ".gltf"):
        raise InputError(f"{path}: the 3D animation is written as .glb or .gltf, not {suffix!r}")
    return suffix


def samples(
    evaluate: Callable[[float], np.ndarray],
    F: np.ndarray,
    diagonal: float,
    tolerance: float = TOLERANCE,
) -> Sampled:
    """W(t) of ``evaluate`` sampled so that the straight blends between samples stay
    within ``tolerance`` x ``diagonal`` of it (at most :data:`MAX_SAMPLES`).

    Raises:
        InputError: the tolerance is not a positive finite number.
    """
    check_tolerance(tolerance)
    limit = tolerance * diagonal
    known = {0.0: evaluate(0.0), 1.0: evaluate(1.0)}
    todo = [(0.0, 1.0)]
    error = 0.0
    while todo and len(known) < MAX_SAMPLES:
        a, b = todo.pop()
        gap = _gap(evaluate, a, b, known[a], known[b])
        if gap <= limit:
            error = max(error, gap)
            continue
        m = 0.5 * (a + b)
        known[m] = evaluate(m)
        todo += [(m, b), (a, m)]
    for a, b in todo:  # left when the samples ran out: measured, not halved
        error = max(error, _gap(evaluate, a, b, known[a], known[b]))
    t = np.array(sorted(known))
    P = np.stack([known[x] for x in t])
    return Sampled(t, P, np.asarray(F, dtype=np.int64), error / max(diagonal, 1e-300))


# ------------------------------------------------------------------ the file


class _Blob:
    """The binary buffer and its views and accessors, filled as arrays are added."""

    def __init__(self) -> None:
        import pygltflib as g

        self.g = g
        self.data = bytearray()
        self.views: list = []
        self.accessors: list = []

    def add(self, array: np.ndarray, kind: str, target: int | None = None) -> int:
        g = self.g
        array = np.ascontiguousarray(array)
        while len(self.data) % 4:
            self.data.append(0)
        offset = len(self.data)
        self.data += array.tobytes()
        self.views.append(
            g.BufferView(buffer=0, byteOffset=offset, byteLength=array.nbytes, target=target)
        )
        component = g.FLOAT if array.dtype == np.float32 else g.UNSIGNED_INT
        flat = array.reshape(len(array), -1)
        bounds = {}
        if kind in ("VEC3", "SCALAR") and array.dtype == np.float32:
            bounds = {"min": flat.min(axis=0).tolist(), "max": flat.max(axis=0).tolist()}
        self.accessors.append(
            g.Accessor(
                bufferView=len(self.views) - 1,
                componentType=component,
                count=len(array),
                type=kind,
                **bounds,
            )
        )
        return len(self.accessors) - 1


@dataclass(frozen=True)
class Part:
    """One morph of a file: its samples, node name and ``extras``, and when it plays on
    the file's clock (``start`` seconds, for :data:`DURATION`); ``shown`` the seconds it
    is visible (None: always)."""

    sampled: Sampled
    name: str
    extras: dict  # type: ignore[type-arg]
    start: float = 0.0
    shown: tuple[float, float] | None = None


def _mesh(blob: _Blob, part: Part) -> object:
    import pygltflib as g

    sampled = part.sampled
    F = sampled.F
    base = sampled.P[0]
    base_normals = vertex_normals(base, F)
    position = blob.add(base.astype(np.float32), "VEC3", g.ARRAY_BUFFER)
    normal = blob.add(base_normals.astype(np.float32), "VEC3", g.ARRAY_BUFFER)
    indices = blob.add(F.reshape(-1).astype(np.uint32), "SCALAR", g.ELEMENT_ARRAY_BUFFER)
    targets = []
    for P in sampled.P[1:]:
        dp = blob.add((P - base).astype(np.float32), "VEC3", g.ARRAY_BUFFER)
        dn = (vertex_normals(P, F) - base_normals).astype(np.float32)
        targets.append(g.Attributes(POSITION=dp, NORMAL=blob.add(dn, "VEC3", g.ARRAY_BUFFER)))
    names = [f"t={x:.4f}" for x in sampled.t[1:]]
    primitive = g.Primitive(
        attributes=g.Attributes(POSITION=position, NORMAL=normal), indices=indices,
        targets=targets,
    )
    return g.Mesh(
        name=part.name, primitives=[primitive], weights=[0.0] * len(targets),
        extras={"targetNames": names, "t": sampled.t.tolist(), **part.extras},
    )


def _channels(blob: _Blob, part: Part, node: int, samplers: list, channels: list) -> None:  # type: ignore[type-arg]
    """The part's weights (LINEAR, over its seconds) and, when it is shown for a while
    only, its scale (STEP: 0 outside, 1 inside)."""
    import pygltflib as g

    t = part.sampled.t
    k = len(t) - 1
    weights = np.zeros((len(t), k), dtype=np.float32)
    weights[np.arange(1, len(t)), np.arange(k)] = 1.0  # at sample i, target i alone
    times = blob.add((part.start + t * DURATION).astype(np.float32), "SCALAR")
    values = blob.add(weights.reshape(-1, 1), "SCALAR")  # s x k values, sample by sample
    samplers.append(g.AnimationSampler(input=times, output=values, interpolation="LINEAR"))
    channels.append(g.AnimationChannel(
        sampler=len(samplers) - 1, target=g.AnimationChannelTarget(node=node, path="weights")
    ))
    if part.shown is None:
        return
    on, off = part.shown
    keys = [(0.0, 0.0)] if on > 0 else []
    keys += [(on, 1.0), (off, 0.0)] if off is not None else [(on, 1.0)]
    stamps = np.array([k for k, _ in keys], dtype=np.float32)
    scales = np.repeat(np.array([v for _, v in keys], dtype=np.float32)[:, None], 3, axis=1)
    samplers.append(g.AnimationSampler(
        input=blob.add(stamps, "SCALAR"), output=blob.add(scales, "VEC3"), interpolation="STEP"
    ))
    channels.append(g.AnimationChannel(
        sampler=len(samplers) - 1, target=g.AnimationChannelTarget(node=node, path="scale")
    ))


def _document(parts: Sequence[Part], extras: dict) -> tuple[object, bytes]:  # type: ignore[type-arg]
    import pygltflib as g

    blob = _Blob()
    meshes, nodes, samplers, channels = [], [], [], []
    for i, part in enumerate(parts):
        meshes.append(_mesh(blob, part))
        shown_at_start = part.shown is None or part.shown[0] <= 0.0
        nodes.append(g.Node(mesh=i, name=part.name, extras=part.extras,
                            scale=None if shown_at_start else [0.0, 0.0, 0.0]))
        _channels(blob, part, i, samplers, channels)
    doc = g.GLTF2(
        asset=g.Asset(version="2.0", generator="embryo-viewer", extras=extras),
        scene=0,
        scenes=[g.Scene(nodes=list(range(len(parts))))],
        nodes=nodes,
        meshes=meshes,
        animations=[g.Animation(name="morph", samplers=samplers, channels=channels)],
        accessors=blob.accessors,
        bufferViews=blob.views,
        buffers=[g.Buffer(byteLength=len(blob.data))],
    )
    return doc, bytes(blob.data)


def gltf_bytes(parts: Sequence[Part], path: str | os.PathLike[str],
               extras: dict | None = None) -> bytes:  # type: ignore[type-arg]
    """The file of ``parts`` for ``path``'s kind: ``.glb`` (binary) or ``.gltf`` (JSON,
    the buffer embedded as a data URI).

    Raises:
        InputError: another suffix.
    """
    import base64

    suffix = check_suffix(path)
    doc, data = _document(parts, extras or {})
    if suffix == ".glb":
        doc.set_binary_blob(data)
        return b"".join(doc.save_to_bytes())
    doc.buffers[0].uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    return doc.to_json().encode("utf-8")


def chain_parts(sampled: Sequence[Sampled], names: Sequence[str],
                extras: Sequence[dict]) -> list[Part]:  # type: ignore[type-arg]
    """The pairs of a chain one after another on one clock: pair k plays from k x
    :data:`DURATION` seconds and is shown only then (the last one from then on)."""
    n = len(sampled)
    out = []
    for k, (s, name, more) in enumerate(zip(sampled, names, extras, strict=True)):
        on = k * DURATION
        off = None if k == n - 1 else (k + 1) * DURATION
        out.append(Part(s, name, more, start=on, shown=None if n == 1 else (on, off)))
    return out


def weights_at(times: Sequence[float], weights: np.ndarray, t: float) -> np.ndarray:
    """(k,) the weights a LINEAR sampler gives at time ``t`` (glTF's rule), for tests and
    readers: ``times`` (s,), ``weights`` (s, k)."""
    times = np.asarray(times, dtype=np.float64)
    i = int(np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2))
    w = (t - times[i]) / (times[i + 1] - times[i])
    return (1.0 - w) * weights[i] + w * weights[i + 1]
