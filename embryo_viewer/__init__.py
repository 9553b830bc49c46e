"""embryo-viewer: medically valid 3D morphing of human-embryo growth.

The geometry lives in :mod:`embryo_viewer.core` (numpy/scipy only, usable from a
script or notebook); file formats in :mod:`embryo_viewer.io`; figures in
:mod:`embryo_viewer.figures`; the command line in :mod:`embryo_viewer.cli`.

Importing the package first pins numpy's and OpenBLAS's kernels on x86-64, so that a
build gives the same bits on every machine (:mod:`embryo_viewer.reproducible`).
"""

from embryo_viewer.reproducible import pin_kernels

pin_kernels()

__version__ = "0.1.0"
