"""Real growth: a mouse limb bud at five stages (limblab, MIT licence), each stage a
surface of its own connectivity, with landmarks from one rule for every stage."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.validation.cases import Case

__all__ = ["DATA", "limb_bud_cases", "limb_bud_landmarks"]

DATA = Path(__file__).resolve().parents[2] / "resources" / "validation" / "limb-bud"


def _around(rel: np.ndarray, u: np.ndarray, w: np.ndarray) -> list[int]:
    """Indices of the points ``rel`` (p, 3) (relative to the axis) farthest from it in
    the four directions +u, +w, -u, -w: among those within 20 degrees of each, the
    farthest; the nearest in angle when none is."""
    ang = np.arctan2(rel @ w, rel @ u)
    radius = np.hypot(rel @ u, rel @ w)
    out = []
    for target in (0.0, 0.5 * np.pi, np.pi, -0.5 * np.pi):
        diff = np.abs(np.angle(np.exp(1j * (ang - target))))
        near = np.flatnonzero(diff < np.radians(20.0))
        out.append(int(near[np.argmax(radius[near])]) if near.size else int(np.argmin(diff)))
    return out


def limb_bud_landmarks(mesh: Mesh) -> np.ndarray:
    """17 landmarks (17, 3) on an open limb-bud surface, by one rule for every stage.

    The axis is the normal of the boundary loop's plane (where the bud meets the
    flank), pointing into the bud; the tip is the vertex farthest along it (an early
    bud is a ridge longer than it is high, so the vertex farthest from the loop is
    not its tip). The loop's own principal direction ``u`` (signed towards world +y)
    and ``w = axis x u`` span the cross-sections. Landmarks: the tip; the loop's
    points farthest out towards +u, +w, -u and -w; and the same four of the
    cross-sections at 1/4, 1/2 and 3/4 of the axis (away from the loop).
    """
    from scipy.spatial import cKDTree

    V = mesh.V
    loop = mesh.V[mesh.boundary_vertices]
    base = loop.mean(axis=0)
    _, _, vt = np.linalg.svd(loop - base, full_matrices=False)
    axis = vt[2]
    if np.mean((V - base) @ axis) < 0:
        axis = -axis
    along = (V - base) @ axis
    tip_i = int(np.argmax(along))
    length = float(along[tip_i])
    u = vt[0] - (vt[0] @ axis) * axis
    u /= np.linalg.norm(u)
    if u[1] < 0:
        u = -u
    w = np.cross(axis, u)
    flat = loop - base
    flat -= np.outer(flat @ axis, axis)
    out = [V[tip_i]]
    out += [loop[i] for i in _around(flat, u, w)]
    band = 0.03 * length
    # cross-sections keep away from the loop (it need not be flat)
    clear = cKDTree(loop).query(V)[0] > 0.1 * length
    for f in (0.25, 0.5, 0.75):
        near = np.flatnonzero((np.abs(along - f * length) < band) & clear)
        rel = V[near] - base
        rel -= np.outer(rel @ axis, axis)
        out += [V[near[i]] for i in _around(rel, u, w)]
    return np.array(out)


def limb_bud_cases(data: Path = DATA) -> list[Case]:
    """The three real pairs: 252 -> 264 (middle 258), 264 -> 288 (middle 276),
    252 -> 288 (middle 264, the longest span)."""
    from embryo_viewer.io.meshes import read_mesh

    meshes: dict[int, Mesh] = {}

    def stage(n: int) -> Mesh:
        if n not in meshes:
            meshes[n] = read_mesh(data / f"Limb-rec_{n}.vtk")
        return meshes[n]

    out = []
    for a, mid, b in ((252, 258, 264), (264, 276, 288), (252, 264, 288)):
        src, dst = stage(a), stage(b)
        out.append(
            Case(
                f"limb bud {a} -> {b}",
                "real",
                src,
                dst,
                limb_bud_landmarks(src),
                limb_bud_landmarks(dst),
                middle=stage(mid),
            )
        )
    return out
