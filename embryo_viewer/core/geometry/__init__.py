"""Geometry the method works on: triangle meshes and their normals, closest points, point
location, sparse Cholesky solves, geodesic distances, intersections, rotations, face
selection and the coarse stand-in of a large mesh.
"""
