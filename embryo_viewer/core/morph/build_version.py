"""The version of the numbers a build gives.

A saved build is keyed by what determines its numbers: its inputs (meshes, landmarks,
partitions, settings), the record's layout, and :data:`BUILD_VERSION`
(:func:`~embryo_viewer.io.morph_cache.morph_key`), not by the bytes of the core's code,
so that a refactor that changes no number keeps every saved build, shipped or not.

Raise :data:`BUILD_VERSION` with any change to the core that alters a build's numbers (a
fitted parameter, a chosen trajectory, a projection's moves), then run ``make caches``.
``tests/test_shipped_builds.py`` builds every shipped project from scratch and fails,
naming the project and the array, when the numbers changed and the version did not.
"""

from __future__ import annotations

__all__ = ["BUILD_VERSION"]

#: raised whenever the core's builds give other numbers
BUILD_VERSION = 1
