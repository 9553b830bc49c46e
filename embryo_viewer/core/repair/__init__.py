"""What the paper does not have: repairs of the correspondence H where it turns triangles
over or folds them (mending, reaching); kept apart so that a reviewer can tell the
paper's results from the repairs'.
"""
