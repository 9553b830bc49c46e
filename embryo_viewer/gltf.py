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
    "Sampled",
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
    if not (np.isfinite(tolerance) and tolerance > 0):
        raise InputError(f"--tolerance must be a positive number, got {tolerance}")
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


def _document(sampled: Sampled, name: str, extras: dict) -> tuple[object, bytes]:  # type: ignore[type-arg]
    import pygltflib as g

    blob = _Blob()
    F = sampled.F
    base = sampled.P[0]
    base_normals = vertex_normals(base, F)
    position = blob.add(base.astype(np.float32), "VEC3", g.ARRAY_BUFFER)
    normal = blob.add(base_normals.astype(np.float32), "VEC3", g.ARRAY_BUFFER)
    indices = blob.add(F.reshape(-1).astype(np.uint32), "SCALAR", g.ELEMENT_ARRAY_BUFFER)
    targets = []
    for P in sampled.P[1:]:
        dp = blob.add((P - base).astype(np.float32), "VEC3", g.ARRAY_BUFFER)
        dn = blob.add((vertex_normals(P, F) - base_normals).astype(np.float32), "VEC3",
                      g.ARRAY_BUFFER)
        targets.append(g.Attributes(POSITION=dp, NORMAL=dn))
    k = len(targets)
    weights = np.zeros((len(sampled.t), k), dtype=np.float32)
    for i in range(1, len(sampled.t)):
        weights[i, i - 1] = 1.0  # at sample i, target i alone: its shape exactly
    times = blob.add((sampled.t * DURATION).astype(np.float32), "SCALAR")
    values = blob.add(weights.reshape(-1, 1), "SCALAR")  # s x k values, sample by sample
    names = [f"t={x:.4f}" for x in sampled.t[1:]]
    doc = g.GLTF2(
        asset=g.Asset(version="2.0", generator="embryo-viewer"),
        scene=0,
        scenes=[g.Scene(nodes=[0])],
        nodes=[g.Node(mesh=0, name=name)],
        meshes=[
            g.Mesh(
                name=name,
                primitives=[
                    g.Primitive(
                        attributes=g.Attributes(POSITION=position, NORMAL=normal),
                        indices=indices,
                        targets=targets,
                    )
                ],
                weights=[0.0] * k,
                extras={"targetNames": names, **extras},
            )
        ],
        animations=[
            g.Animation(
                name="morph",
                samplers=[g.AnimationSampler(input=times, output=values, interpolation="LINEAR")],
                channels=[
                    g.AnimationChannel(
                        sampler=0, target=g.AnimationChannelTarget(node=0, path="weights")
                    )
                ],
            )
        ],
        accessors=blob.accessors,
        bufferViews=blob.views,
        buffers=[g.Buffer(byteLength=len(blob.data))],
    )
    return doc, bytes(blob.data)


def gltf_bytes(sampled: Sampled, path: str | os.PathLike[str], name: str = "morph",
               extras: dict | None = None) -> bytes:  # type: ignore[type-arg]
    """The file for ``path``'s kind: ``.glb`` (binary) or ``.gltf`` (JSON, the buffer
    embedded as a data URI).

    Raises:
        InputError: another suffix.
    """
    import base64

    suffix = Path(path).suffix.lower()
    if suffix not in (".glb", ".gltf"):
        raise InputError(f"{path}: the 3D animation is written as .glb or .gltf, not {suffix!r}")
    doc, data = _document(sampled, name, extras or {})
    if suffix == ".glb":
        doc.set_binary_blob(data)
        return b"".join(doc.save_to_bytes())
    doc.buffers[0].uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    return doc.to_json().encode("utf-8")


def weights_at(times: Sequence[float], weights: np.ndarray, t: float) -> np.ndarray:
    """(k,) the weights a LINEAR sampler gives at time ``t`` (glTF's rule), for tests and
    readers: ``times`` (s,), ``weights`` (s, k)."""
    times = np.asarray(times, dtype=np.float64)
    i = int(np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2))
    w = (t - times[i]) / (times[i + 1] - times[i])
    return (1.0 - w) * weights[i] + w * weights[i + 1]
