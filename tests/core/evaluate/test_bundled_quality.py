"""The whole method on the bundled projects (the whole-embryo pairs: 30,000 faces
each, 8 partitions; and the limb pair): W(1) on the target, covering it, nothing
turned over or degenerate on the way, the pleats mended, the landmarks where they
belong. What each repair step contributes, pair by pair: docs/method.md section 5."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.builds import build_project
from embryo_viewer.core.evaluate.quality import morph_quality
from embryo_viewer.core.geometry.closest import barycentric, closest_points
from embryo_viewer.io.project import load_project

#: whole-embryo builds of every bundled project
pytestmark = pytest.mark.slow

SERIES = Path(__file__).resolve().parents[3] / "resources" / "embryo"
#: triangles of W(1) folded against a neighbour by the disk maps, measured with the
#: mending switched off (2026-12-24, the pinned kernels, boundary arc lengths of the curve,
#: each free finger's tip a landmark, the late body filled out, the heads widened, the
#: limbs directed ventro-caudally, the fingers short and tapering); the mending may mend
#: some, never add any
FOLDS_BEFORE_MENDING = {
    "stage17_18": 93,
    "stage18_19": 114,
    "stage19_20": 33,
    "stage20_21": 26,
    "stage21_22": 37,
}
#: left after the mending where more than a tenth of them stays, measured: none on
#: these pairs (the mending follows the W' that H is built from, so a piece that meets
#: its few landmarks with a twist and a bend that bend it hard between them can keep
#: some; a pair that does is named here with its count)
FOLDS_LEFT: dict[str, int] = {}


@pytest.mark.parametrize("pair", sorted(FOLDS_BEFORE_MENDING))
def test_bundled_pair_lands_on_covers_and_keeps_its_triangles(pair: str) -> None:
    p = load_project(SERIES / f"{pair}.evp.json")
    src, dst = p.landmark_arrays()
    morph = build_project(p, ("proposed",))["proposed"]
    q = morph_quality(p.source, p.target, morph.evaluate)
    assert q.max_distance_to_target < 1e-6
    assert q.hausdorff_target_to_result < 0.01  # W(1) covers the target within 1%
    # the pleats mended: a tenth or less of what the disk maps leave
    assert p.mend_folds
    assert q.folded_faces <= max(FOLDS_BEFORE_MENDING[pair] // 10, FOLDS_LEFT.get(pair, 0))
    assert q.flipped_faces == 0
    # and the report agrees: nothing left for the mending step in any partition
    assert [p.correspondence.turned for p in morph.pieces] == [0] * len(morph.pieces)
    assert q.min_triangle_quality > 1e-3
    assert morph.spec.ears_moved > 0
    # the landmarks carried by W(1) end near their targets
    V, F = p.source.V, p.source.F
    pts, face, _ = closest_points(V, F, src)
    bary = barycentric(pts, *(V[F[face, i]] for i in range(3)))
    carried = np.einsum("ij,ijk->ik", bary, morph.evaluate(1.0)[F[face]])
    rms = np.sqrt(np.mean(np.sum((carried - dst) ** 2, axis=1)))
    assert rms < 0.01 * p.target.bbox_diagonal


def test_the_fingertips_of_stage_23_are_reached() -> None:
    p = load_project(SERIES / "stage22_23.evp.json")
    morph = build_project(p, ("proposed",))["proposed"]
    q = morph_quality(p.source, p.target, morph.evaluate)
    assert q.max_distance_to_target < 1e-6
    # the thin fingertips covered within 1% of the diagonal (target vertices beyond a
    # source edge are reached for, a corner refused alone dragged with its rings)
    assert q.hausdorff_target_to_result < 0.01
    assert q.min_triangle_quality > 1e-3
    assert q.flipped_faces == 0
    # the pleats mended: the disk maps leave 22 (the fingers' among them), a tenth or
    # less is left (none today; 20 when only the middle finger's tip was a landmark)
    assert q.folded_faces <= 2


@pytest.mark.parametrize(
    "name",
    ["stage13_14", "stage14_15", "stage15_16", "stage16_17", "limb_18_23"],
)
def test_every_other_bundled_morph_lands_covers_and_turns_no_triangle_over(name: str) -> None:
    """The rest of the bundled projects (the pairs above are tested in more detail):
    W(1) on the target, covering it within 1%, and no triangle turned over or
    degenerate on the way (but one on the limb's thin digit)."""
    p = load_project(SERIES / f"{name}.evp.json")
    morph = build_project(p, ("proposed",))["proposed"]
    q = morph_quality(p.source, p.target, morph.evaluate)
    assert q.max_distance_to_target < 1e-6
    assert q.hausdorff_target_to_result < 0.01
    # the limb's W' for H is a twist and a bend (bends bounded over the whole mesh);
    # its mending leaves 1-3 triangles on the thin digits, which every candidate
    # trajectory turns over too; how many depends on the last bits of the fit, which
    # differ between processors (see docs/method.md, section 5). A triangle there that
    # only nearly turns over on the way (quality 4.7e-4 at t = 0.82, 0.95 and 0.023 at
    # the ends) is mended like a turned one
    limb = name == "limb_18_23"
    assert q.flipped_faces <= (3 if limb else 0)
    assert q.min_triangle_quality > 1e-3
