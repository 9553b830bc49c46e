"""Step 3 and the build: the trajectory W(t) with its correction and its choice by the
criterion, the as-rigid-as-possible method, the morph of one piece and of partitioned
meshes, their build on worker processes, and the record a saved build is made of.
"""
