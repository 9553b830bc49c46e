"""The same bits from a build on every x86-64 machine: the numerical kernels pinned.

numpy chooses its loops, and OpenBLAS (numpy's, scipy's and cvxopt's copies) its
kernels, by the processor it runs on; their last bits differ, and a build's fits,
correspondences and mending follow them into different morphs. Measured on the
bundled stage 20 -> 21 (2026-12-21, AMD EPYC with AVX-512): 19 folded triangles left
with the kernels each library chooses there, 2 with them pinned, as on a processor
without AVX-512. So before numpy is first imported (by :mod:`embryo_viewer` itself)
OpenBLAS is pinned to its Haswell kernels (AVX2) and numpy's AVX-512 loops are
switched off, unless the environment already says otherwise. Other processors
(aarch64) have one kernel set each; nothing is set there.
"""

from __future__ import annotations

import os
import platform
import sys

__all__ = ["NUMPY_OFF", "OPENBLAS_CORE", "pin_kernels", "pinned"]

#: OpenBLAS's kernels for every x86-64 processor with AVX2
OPENBLAS_CORE = "Haswell"

#: numpy's AVX-512 dispatch targets, by their numpy 2.4 and earlier names (a name a
#: numpy does not know is ignored)
NUMPY_OFF = (
    "X86_V4 AVX512_ICL AVX512_SPR AVX512F AVX512CD AVX512_KNL AVX512_KNM AVX512_SKX "
    "AVX512_CLX AVX512_CNL"
)


def _x86() -> bool:
    return platform.machine().lower() in ("x86_64", "amd64")


def pin_kernels() -> bool:
    """Set ``OPENBLAS_CORETYPE`` and ``NPY_DISABLE_CPU_FEATURES`` (where not set) on an
    x86-64 machine before numpy is imported; False when numpy was imported already
    (its kernels are chosen then) or the machine is not x86-64."""
    if not _x86() or "numpy" in sys.modules:
        return False
    os.environ.setdefault("OPENBLAS_CORETYPE", OPENBLAS_CORE)
    if "NPY_ENABLE_CPU_FEATURES" not in os.environ:  # numpy refuses both set
        os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", NUMPY_OFF)
    return True


def pinned() -> bool:
    """True when this process runs numpy without its AVX-512 loops and OpenBLAS on its
    Haswell kernels (or the machine is not x86-64)."""
    if not _x86():
        return True
    try:
        from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    except ImportError:  # numpy 1.x
        from numpy.core._multiarray_umath import (  # type: ignore[no-redef]
            __cpu_dispatch__,
            __cpu_features__,
        )

    avx512 = [f for f in __cpu_dispatch__ if "512" in f or f == "X86_V4"]
    return os.environ.get("OPENBLAS_CORETYPE") == OPENBLAS_CORE and not any(
        __cpu_features__.get(f) for f in avx512
    )
