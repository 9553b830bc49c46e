"""Brush, fill and nearest-edge selection on a mesh (the geometry behind the app's tools)."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.geometry.select import brush_faces, fill_faces, nearest_edge, nearest_vertex
from tests.shapes import grid


def test_brush_takes_faces_within_the_radius_and_connected() -> None:
    m = grid(20, gap=True)
    point = np.array([0.99, 0.5, 0.0])
    face = int(np.argmin(np.linalg.norm(m.face_centroids - point, axis=1)))
    faces = brush_faces(m, face, point, 0.1)
    d = np.linalg.norm(m.face_centroids[faces] - point, axis=1)
    assert np.all(d <= 0.1) and face in faces
    # the other square is within 0.1 too but not connected: the brush does not jump
    assert np.all(m.face_centroids[faces, 0] < 1.0)
    inside = np.linalg.norm(m.face_centroids - point, axis=1) <= 0.1
    inside &= m.face_centroids[:, 0] < 1.0
    assert len(faces) == inside.sum()


def test_fill_takes_the_connected_region_of_one_label() -> None:
    m = grid(10)
    labels = np.zeros(m.n_faces, dtype=np.int64)
    labels[m.face_centroids[:, 0] > 0.5] = 1
    labels[(m.face_centroids[:, 0] < 0.2)] = 1  # a second, separate strip of label 1
    face = int(np.argmax(m.face_centroids[:, 0]))
    region = fill_faces(m, labels, face)
    assert np.all(labels[region] == 1)
    assert len(region) == np.count_nonzero(m.face_centroids[:, 0] > 0.5)
    with pytest.raises(IndexError, match="out of range"):
        fill_faces(m, labels, m.n_faces)


def test_nearest_edge_and_vertex() -> None:
    m = Mesh(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]]), np.array([[0, 1, 2]]))
    assert nearest_edge(m, 0, np.array([0.5, 0.05, 0])) == (0, 1)
    assert nearest_edge(m, 0, np.array([0.45, 0.5, 0])) == (1, 2)
    assert nearest_edge(m, 0, np.array([0.02, 0.5, 0])) == (0, 2)
    assert nearest_vertex(m, 0, np.array([0.9, 0.05, 0])) == 1
