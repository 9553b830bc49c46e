"""Step 2 of the method: partitions and their topology, the boundaries and junctions
between them, harmonic disk maps, and the correspondence H from source to target per
partition.
"""
