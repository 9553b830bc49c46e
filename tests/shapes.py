"""Small meshes and point sets the tests build on (no files)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import Delaunay

from embryo_viewer.core.geometry.mesh import Mesh


def tetrahedron() -> tuple[np.ndarray, np.ndarray]:
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return V, F


def limb_landmarks(n: int = 18, seed: int = 0) -> np.ndarray:
    """Points spread like landmarks along a limb: (n, 3), mostly along +y."""
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.normal(0, 0.3, n), np.linspace(0, 4, n), rng.normal(0, 0.3, n)])


def limb_cloud(n: int = 400, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.normal(0, 0.3, n), rng.uniform(0, 4, n), rng.normal(0, 0.3, n)])


def grid(n: int = 10, gap: bool = False) -> Mesh:
    """A unit square of 2 n^2 triangles in z = 0; with ``gap``, a second copy at x + 1.02."""
    x, y = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1))
    V = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)])
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:]
    F = np.vstack([np.column_stack([a, b, d.ravel()]), np.column_stack([a, d.ravel(), c])])
    if gap:
        V = np.vstack([V, V + [1.02, 0, 0]])
        F = np.vstack([F, F + len(idx.ravel())])
    return Mesh(V, F)


def tube(rings: int = 12, seg: int = 16, closed: bool = False) -> Mesh:
    """A tube along y (open at both ends), or a closed capsule-like tube."""
    ang = np.linspace(0, 2 * np.pi, seg, endpoint=False)
    y = np.linspace(0, 3, rings)
    r = 0.4 + 0.1 * np.sin(y)
    V = np.column_stack(
        [
            np.tile(np.cos(ang), rings) * np.repeat(r, seg),
            np.repeat(y, seg),
            np.tile(np.sin(ang), rings) * np.repeat(r, seg),
        ]
    )
    i = np.arange(rings - 1)[:, None] * seg
    j = np.arange(seg)[None, :]
    a, b = i + j, i + (j + 1) % seg
    c, d = a + seg, b + seg
    F = np.concatenate(
        [np.stack([a, d, c], -1).reshape(-1, 3), np.stack([a, b, d], -1).reshape(-1, 3)]
    )
    if closed:
        n = len(V)
        V = np.vstack([V, [0, -0.3, 0], [0, 3.3, 0]])
        ring0, ringN = np.arange(seg), (rings - 1) * seg + np.arange(seg)
        cap0 = np.column_stack([np.full(seg, n), np.roll(ring0, -1), ring0])
        capN = np.column_stack([np.full(seg, n + 1), ringN, np.roll(ringN, -1)])
        F = np.vstack([F, cap0, capN])
    return Mesh(V, F)


def tube_labels(m: Mesh) -> np.ndarray:
    """Bottom (with its cap), top (with its cap), and the middle band cut in two halves."""
    c = m.face_centroids
    lab = np.where(c[:, 1] < 1.2, 0, np.where(c[:, 1] > 1.8, 1, 2))
    lab[(lab == 2) & (c[:, 0] < 0)] = 3
    return lab


def tube_pair() -> tuple[Mesh, Mesh]:
    return tube(12, 16, closed=True), tube(17, 23, closed=True)


def disk_patch(n_boundary: int, interior: np.ndarray) -> Mesh:
    """A planar unit-disk patch: boundary vertices evenly on the circle, given interior points."""
    ang = np.linspace(0, 2 * np.pi, n_boundary, endpoint=False)
    ring = np.column_stack([np.cos(ang), np.sin(ang)])
    pts = np.vstack([ring, interior])
    tri = Delaunay(pts).simplices
    a, b, c = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
    flip = ((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]) < 0
    tri[flip] = tri[flip][:, ::-1]
    return Mesh(np.column_stack([pts, np.zeros(len(pts))]), tri)


def random_interior(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    r = 0.92 * np.sqrt(rng.uniform(0, 1, n))
    a = rng.uniform(0, 2 * np.pi, n)
    return np.column_stack([r * np.cos(a), r * np.sin(a)])
