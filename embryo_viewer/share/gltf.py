"""Morphs as a glTF 2.0 file: morph targets, an animation of their weights, landmarks
that follow the surface, and one camera.

Each :class:`~embryo_viewer.share.scene.Part` is a group node (its place; shown or
hidden by a STEP scale on the clock) holding a mesh node: W(0) and one morph target per
further sample (positions and normals less W(0)'s, float32), its weights played with
LINEAR interpolation so that between two samples the shape is their straight blend,
which is what the sampling's tolerance bounds; a LINEAR scale when its size changes
along t (true size); and one child node per landmark whose translation follows its
vertex at the same samples. The file's ``asset.extras["embryo_viewer"]`` says what a
player needs: the kind (pair or chain), the seconds per pair, the stages, the methods.
Written with pygltflib as ``.glb`` (one binary file) or ``.gltf`` (JSON with the buffer
embedded).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from embryo_viewer.core.geometry.mesh import vertex_normals
from embryo_viewer.errors import InputError
from embryo_viewer.share.scene import COLOURS, DURATION, Camera, Part

__all__ = ["SUFFIXES", "check_suffix", "gltf_bytes", "weights_at"]

#: the file kinds :func:`gltf_bytes` writes
SUFFIXES = (".glb", ".gltf")


def check_suffix(path: str | os.PathLike[str], more: Sequence[str] = ()) -> str:
    """``path``'s suffix, one of :data:`SUFFIXES` or ``more`` (InputError for any other)."""
    suffix = Path(path).suffix.lower()
    kinds = [*SUFFIXES, *more]
    if suffix not in kinds:
        raise InputError(
            f"{path}: the 3D animation is written as {', '.join(kinds[:-1])} or {kinds[-1]}, "
            f"not {suffix!r}"
        )
    return suffix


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


def _materials(methods: Sequence[str]) -> tuple[list, dict[str, int]]:  # type: ignore[type-arg]
    """One material per method of ``methods`` (its colour, not metallic), and each
    method's index."""
    import pygltflib as g

    names = list(dict.fromkeys(methods))
    out = [
        g.Material(
            name=name,
            pbrMetallicRoughness=g.PbrMetallicRoughness(
                baseColorFactor=[*COLOURS[name], 1.0], metallicFactor=0.0, roughnessFactor=0.6
            ),
        )
        for name in names
    ]
    return out, {name: i for i, name in enumerate(names)}


def _mesh(blob: _Blob, part: Part, material: int) -> Any:
    """The part's mesh: W(0) with its normals and one target per further sample."""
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
        attributes=g.Attributes(POSITION=position, NORMAL=normal),
        indices=indices,
        targets=targets,
        material=material,
    )
    return g.Mesh(
        name=f"{part.name} ({part.method})",
        primitives=[primitive],
        weights=[0.0] * len(targets),
        extras={"targetNames": names, "t": sampled.t.tolist()},
    )


class _Animation:
    """The file's one animation, filled channel by channel."""

    def __init__(self, blob: _Blob) -> None:
        self.blob = blob
        self.samplers: list = []  # type: ignore[type-arg]
        self.channels: list = []  # type: ignore[type-arg]

    def add(self, node: int, path: str, times: int, values: np.ndarray, how: str) -> None:
        """Node ``node``'s ``path`` at the times of accessor ``times``: ``values``."""
        import pygltflib as g

        kind = "VEC3" if values.ndim == 2 and values.shape[1] == 3 else "SCALAR"
        output = self.blob.add(values.astype(np.float32), kind)
        self.samplers.append(g.AnimationSampler(input=times, output=output, interpolation=how))
        self.channels.append(
            g.AnimationChannel(
                sampler=len(self.samplers) - 1,
                target=g.AnimationChannelTarget(node=node, path=path),
            )
        )

    def seconds(self, values: Sequence[float]) -> int:
        """The accessor of the times ``values`` (s,), seconds."""
        return self.blob.add(np.asarray(values, dtype=np.float32), "SCALAR")


def _visibility(anim: _Animation, part: Part, group: int) -> None:
    """The group's scale by STEP: 0 outside the seconds it is shown, 1 inside."""
    if part.shown is None:
        return
    on, off = part.shown
    keys = [(0.0, 0.0)] if on > 0 else []
    keys += [(on, 1.0), (off, 0.0)] if off is not None else [(on, 1.0)]
    scales = np.repeat(np.array([v for _, v in keys])[:, None], 3, axis=1)
    anim.add(group, "scale", anim.seconds([k for k, _ in keys]), scales, "STEP")


def _nodes(anim: _Animation, part: Part, mesh: int, first: int) -> list:  # type: ignore[type-arg]
    """The part's nodes from index ``first``: its group, its mesh node, its landmarks;
    with their animation channels."""
    import pygltflib as g

    sampled = part.sampled
    group, node = first, first + 1
    hidden = part.shown is not None and part.shown[0] > 0.0
    a, b = part.scale
    out = [
        g.Node(
            name=part.name,
            children=[node],
            extras={**part.extras, "method": part.method},
            translation=list(map(float, part.offset)) if any(part.offset) else None,
            scale=[0.0, 0.0, 0.0] if hidden else None,
        ),
        g.Node(
            name=f"{part.name} ({part.method})",
            mesh=mesh,
            children=list(range(node + 1, node + 1 + len(part.landmarks))),
            scale=[a, a, a] if a != 1.0 or b != 1.0 else None,
        ),
    ]
    out += [
        g.Node(
            name=name,
            translation=sampled.P[0, v].tolist(),
            extras={"landmark": name, "vertex": int(v)},
        )
        for name, v in part.landmarks
    ]
    times = anim.seconds(part.start + sampled.t * DURATION)
    k = len(sampled.t) - 1
    weights = np.zeros((len(sampled.t), k))
    weights[np.arange(1, k + 1), np.arange(k)] = 1.0  # at sample i, target i alone
    anim.add(node, "weights", times, weights.reshape(-1), "LINEAR")
    _visibility(anim, part, group)
    if a != b:
        ends = anim.seconds([part.start, part.start + DURATION])
        anim.add(node, "scale", ends, np.array([[a] * 3, [b] * 3]), "LINEAR")
    for j, (_, v) in enumerate(part.landmarks):
        anim.add(node + 1 + j, "translation", times, sampled.P[:, v], "LINEAR")
    return out


def _camera(camera: Camera) -> tuple[Any, Any]:
    """The camera and its node (the point it looks at and its up in ``extras``)."""
    import pygltflib as g

    cam = g.Camera(
        type="perspective",
        name="framing all",
        perspective=g.Perspective(yfov=camera.yfov, znear=camera.near, zfar=camera.far),
    )
    node = g.Node(
        name="camera",
        camera=0,
        translation=camera.position.tolist(),
        rotation=camera.rotation().tolist(),
        extras={"target": camera.target.tolist(), "up": camera.up.tolist()},
    )
    return cam, node


def _document(parts: Sequence[Part], camera: Camera, extras: dict[str, Any]) -> tuple[Any, bytes]:
    import pygltflib as g

    blob = _Blob()
    anim = _Animation(blob)
    materials, index = _materials([p.method for p in parts])
    meshes, nodes, groups = [], [], []
    for i, part in enumerate(parts):
        meshes.append(_mesh(blob, part, index[part.method]))
        groups.append(len(nodes))
        nodes += _nodes(anim, part, i, len(nodes))
    cam, cam_node = _camera(camera)
    nodes.append(cam_node)
    doc = g.GLTF2(
        asset=g.Asset(version="2.0", generator="embryo-viewer", extras={"embryo_viewer": extras}),
        scene=0,
        scenes=[g.Scene(nodes=[*groups, len(nodes) - 1])],
        nodes=nodes,
        meshes=meshes,
        materials=materials,
        cameras=[cam],
        animations=[g.Animation(name="morph", samplers=anim.samplers, channels=anim.channels)],
        accessors=blob.accessors,
        bufferViews=blob.views,
        buffers=[g.Buffer(byteLength=len(blob.data))],
    )
    return doc, bytes(blob.data)


def gltf_bytes(
    parts: Sequence[Part],
    camera: Camera,
    suffix: str = ".glb",
    extras: dict[str, Any] | None = None,
) -> bytes:
    """The file of ``parts`` seen by ``camera``: ``.glb`` (binary) or ``.gltf`` (JSON,
    the buffer embedded as a data URI); ``extras`` what a player reads
    (``asset.extras["embryo_viewer"]``).

    Raises:
        InputError: another suffix.
    """
    import base64

    if suffix not in SUFFIXES:
        raise InputError(f"a 3D animation is written as .glb or .gltf, not {suffix!r}")
    doc, data = _document(parts, camera, extras or {})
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
