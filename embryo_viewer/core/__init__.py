"""Pure geometry over numpy arrays: no Qt, no plotting, no file formats.

Modules:
    mesh       -- :class:`Mesh` (V, F), validation, edges, topology
    closest    -- closest points on a triangle mesh (landmark snapping)
    rotations  -- small rotation helpers (Rodrigues, log map)
    deform     -- the basic deformations: PolarAffine, Twist, Bend, Composite
    fit        -- landmark fitting in all 6 orders with joint refinement
    morph      -- the fitted trajectory W(t) and the linear baseline
    criterion  -- edge-length change rates and the monotone-edge criterion
"""
