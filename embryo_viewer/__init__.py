"""embryo-viewer: medically valid 3D morphing of human-embryo growth.

The geometry lives in :mod:`embryo_viewer.core` (numpy/scipy only, usable from a
script or notebook); file formats in :mod:`embryo_viewer.io`; figures in
:mod:`embryo_viewer.figures`; the command line in :mod:`embryo_viewer.cli`.
"""

__version__ = "0.1.0"
