"""A small synthetic upper-limb pair that shares one connectivity.

Synthetic model, not medical data. The source is a straight limb bud (a
tapering tube along +y, open at the shoulder, a flattened hand paddle closed
at the tip); the target is the same mesh grown (stretched along the limb),
flexed (a bend), slightly twisted, with the hand widened. It exercises the
whole same-connectivity pipeline before the Carnegie-stage series and the
harmonic-map correspondence exist, and it is what ``embryo-viewer demo-limb``
writes and what ``resources/demo/limb`` holds.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from embryo_viewer.core.warp.deform import Bend, Composite, Frame, PolarAffine, Twist
from embryo_viewer.io.atomic import atomic_write_text
from embryo_viewer.io.meshes import write_ply

__all__ = ["LIMB_LENGTH", "limb_pair", "true_warp", "write_limb_demo"]

LIMB_LENGTH = 4.0
_RINGS = 80
_SEGMENTS = 40


def _radius(y: np.ndarray) -> np.ndarray:
    """Tube radius along the limb: upper arm, a slight waist at the elbow, the wrist."""
    s = y / LIMB_LENGTH
    r = 0.42 - 0.14 * s
    r -= 0.03 * np.exp(-(((s - 0.45) / 0.08) ** 2))  # elbow
    r -= 0.05 * np.exp(-(((s - 0.72) / 0.06) ** 2))  # wrist
    r += 0.08 * np.exp(-(((s - 0.86) / 0.07) ** 2))  # hand paddle
    return r


def _source() -> tuple[np.ndarray, np.ndarray]:
    """Source mesh: V (n, 3) float64, F (m, 3) int64 (open at y = 0)."""
    y = LIMB_LENGTH * (1.0 - np.cos(np.linspace(0.0, np.pi / 2, _RINGS))) ** 0.9
    y = y / y[-1] * (LIMB_LENGTH - 0.15)
    ang = np.linspace(0.0, 2 * np.pi, _SEGMENTS, endpoint=False)
    r = _radius(y)
    flat = 1.0 - 0.45 * np.clip((y / LIMB_LENGTH - 0.7) / 0.15, 0.0, 1.0)  # hand is flat in z
    vx = r[:, None] * np.cos(ang)[None, :]
    vz = (r * flat)[:, None] * np.sin(ang)[None, :]
    vy = np.broadcast_to(y[:, None], vx.shape)
    V = np.column_stack([vx.ravel(), vy.ravel(), vz.ravel()])
    V = np.vstack([V, [0.0, LIMB_LENGTH, 0.0]])  # fingertip
    i = np.arange(_RINGS - 1)[:, None] * _SEGMENTS
    j = np.arange(_SEGMENTS)[None, :]
    a = i + j
    b = i + (j + 1) % _SEGMENTS
    c = a + _SEGMENTS
    d = b + _SEGMENTS
    quads = np.stack([a, c, d, b], axis=-1).reshape(-1, 4)
    F = np.vstack([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    last = (_RINGS - 1) * _SEGMENTS
    tip = len(V) - 1
    ring = last + np.arange(_SEGMENTS)
    cap = np.column_stack([ring, np.full(_SEGMENTS, tip), np.roll(ring, -1)])
    return V, np.vstack([F, cap]).astype(np.int64)


def true_warp() -> Composite:
    """The deformation used to make the target: growth, flexion, a slight twist."""
    grow = PolarAffine(
        centre=[0.0, LIMB_LENGTH / 2, 0.0],
        translation=[0.0, 0.5, 0.0],
        rotvec=[0.0, 0.0, 0.0],
        stretch=np.diag([1.1, 1.25, 1.05]),
    )
    twist = Twist(Frame([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]), 0.12)
    bend = Bend(Frame([0.0, 0.6, 0.0], [0.0, 0.0, 0.0]), 0.38)
    return Composite((grow, twist, bend))


def limb_pair() -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, int], list[list[int]]]:
    """Source V, target V', faces F, landmark vertices by name, observed edges a-d."""
    V, F = _source()
    target = true_warp().apply(V, 1.0)
    # the hand widens a little more than the warp explains: a per-vertex residual
    s = V[:, 1] / LIMB_LENGTH
    widen = 0.12 * np.exp(-(((s - 0.86) / 0.08) ** 2))
    target = target + widen[:, None] * (V * [1.0, 0.0, 1.0])
    ring = lambda k: k * _SEGMENTS  # noqa: E731
    q = _SEGMENTS // 4

    def ring_at(frac: float) -> int:
        ys = V[: _RINGS * _SEGMENTS : _SEGMENTS, 1]
        return int(np.argmin(np.abs(ys - frac * LIMB_LENGTH)))

    landmarks: dict[str, int] = {}
    for label, frac in (("shoulder", 0.02), ("elbow", 0.45), ("wrist", 0.72)):
        k = ring_at(frac)
        for n, side in enumerate(("lateral", "dorsal", "medial", "ventral")):
            landmarks[f"{label}_{side}"] = ring(k) + n * q
    k = ring_at(0.9)
    landmarks["hand_radial"] = ring(k)
    landmarks["hand_ulnar"] = ring(k) + 2 * q
    landmarks["hand_dorsal"] = ring(k) + q
    landmarks["hand_palmar"] = ring(k) + 3 * q
    landmarks["fingertip"] = len(V) - 1
    k = ring_at(0.97)
    landmarks["fingertip_dorsal"] = ring(k) + q
    edges = []
    for frac in (0.45, 0.6, 0.72, 0.25):  # a: across the elbow, b: forearm, c: wrist, d: upper arm
        k = ring_at(frac)
        edges.append([ring(k), ring(k + 1)])
    return V, target, F, landmarks, edges


def write_limb_demo(out_dir: str | Path) -> Path:
    """Write ``source.ply``, ``target.ply`` and ``limb.evp.json`` into ``out_dir``."""
    out = Path(out_dir)
    V, T, F, landmarks, edges = limb_pair()
    write_ply(out / "source.ply", V, F)
    write_ply(out / "target.ply", T, F)
    project = {
        "format": "embryo-viewer-project",
        "version": 1,
        "description": (
            "Synthetic limb pair with one connectivity (synthetic model, not medical data)"
        ),
        "source": {"mesh": "source.ply"},
        "target": {"mesh": "target.ply"},
        "landmarks": [
            {"name": name, "source": V[i].round(12).tolist(), "target": T[i].round(12).tolist()}
            for name, i in landmarks.items()
        ],
        "observed_edges": edges,
    }
    path = out / "limb.evp.json"
    atomic_write_text(path, json.dumps(project, indent=2) + "\n")
    return path
