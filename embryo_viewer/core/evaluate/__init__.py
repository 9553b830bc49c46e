"""What judges a morph: the paper's monotone edge-length criterion (step 4) and the
triangles' quality along a path (flips, folds).
"""
