"""Implicit primitives -> a clean closed triangle mesh (VTK through pyvista).

Marching cubes (VTK's flying edges) on the smooth-union field, Taubin
smoothing, quadric decimation to a target face count, then checks.
"""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.errors import MeshError
from embryo_viewer.models.sdf import Primitive, evaluate_field

__all__ = ["polygonise"]


def _tri_faces(surf) -> np.ndarray:  # type: ignore[no-untyped-def]
    faces = np.asarray(surf.faces).reshape(-1, 4)
    return faces.ravel()


def _largest_piece(surf):  # type: ignore[no-untyped-def]
    """The largest connected piece, as a fresh PolyData with no extra arrays."""
    import pyvista as pv
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    F = np.asarray(surf.faces).reshape(-1, 4)[:, 1:]
    n = surf.n_points
    rows = np.concatenate([F[:, 0], F[:, 1]])
    cols = np.concatenate([F[:, 1], F[:, 2]])
    _, lab = connected_components(
        coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n)), directed=False
    )
    face_lab = lab[F[:, 0]]
    keep = face_lab == np.bincount(face_lab).argmax()
    F = F[keep]
    used, inv = np.unique(F, return_inverse=True)
    V = np.asarray(surf.points)[used]
    tri = np.column_stack([np.full(len(F), 3), inv.reshape(-1, 3)]).ravel()
    return pv.PolyData(V, tri)


def _to_mesh(surf, name: str) -> Mesh:  # type: ignore[no-untyped-def]
    """PolyData -> Mesh, dropping unreferenced points (stable order)."""
    F = np.asarray(surf.faces).reshape(-1, 4)[:, 1:].astype(np.int64)
    used, inverse = np.unique(F, return_inverse=True)
    return Mesh(np.asarray(surf.points, dtype=np.float64)[used], inverse.reshape(-1, 3), name=name)


def polygonise(
    primitives: list[Primitive],
    spacing: float,
    faces: int,
    name: str = "model",
    box: tuple[np.ndarray, np.ndarray] | None = None,
) -> Mesh:
    """Mesh the zero set of the smooth union of ``primitives``.

    Args:
        spacing: voxel size (raw units); must resolve the thinnest feature.
        faces: target number of triangles after decimation.
        box: (lo, hi) corners to mesh only part of the shape; the result is
            then open where the surface leaves the box and is not checked.

    Raises:
        MeshError: the surface is not one closed manifold piece.
    """
    import pyvista as pv

    lo = np.min([p.bounds()[0] - p.blend for p in primitives], axis=0) - 4 * spacing
    hi = np.max([p.bounds()[1] + p.blend for p in primitives], axis=0) + 4 * spacing
    if box is not None:
        lo, hi = np.maximum(lo, box[0]), np.minimum(hi, box[1])
    shape = tuple(int(v) for v in np.ceil((hi - lo) / spacing).astype(int) + 1)
    field = evaluate_field(primitives, lo, spacing, shape)  # type: ignore[arg-type]
    grid = pv.ImageData(dimensions=shape, spacing=(spacing,) * 3, origin=tuple(lo))
    grid.point_data["f"] = field.ravel(order="F")
    surf = grid.contour([0.0], scalars="f", method="flying_edges").triangulate().clean()
    surf = _largest_piece(surf)
    surf = surf.smooth_taubin(n_iter=30, pass_band=0.08)
    dense = pv.PolyData(np.asarray(surf.points), _tri_faces(surf))
    if box is not None:
        return _to_mesh(dense, name)
    # quadric decimation first; if it breaks the topology, the topology-preserving one
    for method in ("quadric", "pro"):
        surf = dense
        if surf.n_cells > faces:
            reduction = 1.0 - faces / surf.n_cells
            if method == "quadric":
                surf = surf.decimate(reduction, volume_preservation=True)
            else:
                surf = surf.decimate_pro(reduction, preserve_topology=True, splitting=False)
        mesh = _to_mesh(surf.clean(), name)
        rep = mesh.report
        if not (
            rep.boundary_edges
            or rep.non_manifold_edges
            or rep.components != 1
            or rep.degenerate_faces
        ):
            break
    else:
        raise MeshError(
            f"{name}: the generated surface is not one closed manifold "
            f"({rep.boundary_edges} boundary edges, {rep.non_manifold_edges} non-manifold edges, "
            f"{rep.components} components, {rep.degenerate_faces} degenerate faces)"
        )
    # outward orientation: positive signed volume
    a, b, c = (mesh.V[mesh.F[:, i]] for i in range(3))
    if np.einsum("ij,ij->i", a, np.cross(b, c)).sum() < 0:
        mesh = Mesh(mesh.V, mesh.F[:, ::-1], name=name)
    return mesh


def decimate_open(mesh: Mesh, faces: int) -> Mesh:
    """Decimate an open surface to about ``faces`` triangles, keeping its boundary."""
    import pyvista as pv

    if mesh.n_faces <= faces:
        return mesh
    pd = pv.PolyData(
        np.asarray(mesh.V), np.column_stack([np.full(mesh.n_faces, 3), mesh.F]).ravel()
    )
    out = pd.decimate_pro(
        1.0 - faces / mesh.n_faces,
        preserve_topology=True,
        boundary_vertex_deletion=False,
        splitting=False,
        feature_angle=45.0,
    )
    out = out.clean().triangulate()
    F = np.asarray(out.faces).reshape(-1, 4)[:, 1:].astype(np.int64)
    used, inverse = np.unique(F, return_inverse=True)
    return Mesh(
        np.asarray(out.points, dtype=np.float64)[used], inverse.reshape(-1, 3), name=mesh.name
    )


def clip_plane(mesh: Mesh, origin: np.ndarray, normal: np.ndarray, name: str) -> Mesh:
    """The largest connected piece of ``mesh`` on the side of ``normal`` from the plane."""
    import pyvista as pv

    pd = pv.PolyData(
        np.asarray(mesh.V), np.column_stack([np.full(mesh.n_faces, 3), mesh.F]).ravel()
    )
    kept = pd.clip(normal=tuple(-np.asarray(normal)), origin=tuple(origin), invert=True)
    kept = _largest_piece(kept.extract_surface(algorithm=None).triangulate().clean())
    kept = kept.clean().triangulate()
    F = np.asarray(kept.faces).reshape(-1, 4)[:, 1:].astype(np.int64)
    used, inverse = np.unique(F, return_inverse=True)
    return Mesh(np.asarray(kept.points, dtype=np.float64)[used], inverse.reshape(-1, 3), name=name)


def drop_rim_ears(mesh: Mesh) -> Mesh:
    """``mesh`` (an open manifold surface) without the triangles that have two edges on
    its rim (ears of the cut: a corner on no other triangle, whose two edges then lie
    on no other triangle either), repeated until none is left.

    An ear's three corners all lie on the rim; a correspondence that sends the rim
    onto another rim puts them on one straight segment of it when the other rim is
    coarser there, and the ear ends flat. Without ears every rim triangle keeps a
    corner off the rim.
    """
    V, F = np.asarray(mesh.V), np.asarray(mesh.F)
    while True:
        uses = np.bincount(F.ravel(), minlength=len(V))
        ear = (uses[F] == 1).any(axis=1)
        if not ear.any():
            break
        F = F[~ear]
    used, inverse = np.unique(F, return_inverse=True)
    return Mesh(V[used], inverse.reshape(-1, 3), name=mesh.name)
