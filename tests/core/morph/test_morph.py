"""One Morph: a target with the source's connectivity is one piece, the whole mesh; a
partitioned one is its pieces averaged at the junctions; every method is the same class."""

from __future__ import annotations

import numpy as np
import pytest

from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.core.morph.build import build_morphs
from embryo_viewer.core.morph.morph import METHODS, WHOLE_MESH, Morph
from embryo_viewer.core.morph.partitioned import build_partitioned_morphs
from embryo_viewer.core.morph.trajectory import ARAP, LINEAR, TrajectoryEvaluator
from embryo_viewer.core.warp.deform import Bend, Composite, Frame, PolarAffine
from tests.shapes import tube

TS = (0.0, 0.2, 0.5, 0.83, 1.0)


def _warp(V: np.ndarray) -> Composite:
    return Composite(
        (
            PolarAffine(V.mean(0), [0.0, 0.3, 0.0], [0.1, 0.0, 0.0], np.diag([1.2, 1.5, 0.9])),
            Bend(Frame([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]), 0.4),
        )
    )


def _whole_pair() -> tuple[Mesh, Mesh, np.ndarray, np.ndarray]:
    src = tube(closed=True)
    dst = Mesh(_warp(src.V).apply(src.V, 1.0), src.F)
    idx = [0, 5, 40, 77, 120, 150, 181, 100]
    return src, dst, src.V[idx], dst.V[idx]


def test_the_same_connectivity_build_is_one_piece_per_method() -> None:
    src, dst, ls, ld = _whole_pair()
    morphs = build_morphs(src, dst, ls, ld)
    assert set(morphs) == set(METHODS)
    for method, m in morphs.items():
        assert isinstance(m, Morph) and m.method == method
        assert m.spec is None and len(m.pieces) == 1
        np.testing.assert_array_equal(m.pieces[0].verts, np.arange(src.n_vertices))
        np.testing.assert_array_equal(m.H, dst.V)
        np.testing.assert_array_equal(m.evaluate(0.0), src.V)
        np.testing.assert_array_equal(m.evaluate(1.0), dst.V)
    prop = morphs["proposed"]
    assert list(prop.choices) == [WHOLE_MESH] and prop.choice is prop.pieces[0].choice
    assert prop.fit is not None and prop.warp is prop.fit.deformation
    # each method is its trajectory's evaluator over the whole mesh, bit for bit
    own = {
        "linear": TrajectoryEvaluator(LINEAR, src.V, dst.V),
        "arap": TrajectoryEvaluator(ARAP, src.V, dst.V, src.F),
        "proposed": TrajectoryEvaluator(prop.pieces[0].trajectory, src.V, dst.V, src.F),
    }
    # (the proposed one with its monotone projection's moves added, where it has them)
    moves = prop.projection
    for method, ev in own.items():
        for t in TS:
            expected = ev(t)
            if method == "proposed" and moves is not None and 0.0 < t < 1.0:
                expected[moves.verts] += moves.at(t)
            np.testing.assert_array_equal(morphs[method].evaluate(t), expected)


def test_the_partitioned_build_gives_every_method_its_pieces() -> None:
    src = tube(closed=True)
    rot = np.array([[np.cos(0.4), 0, np.sin(0.4)], [0, 1, 0], [-np.sin(0.4), 0, np.cos(0.4)]])
    dst = Mesh(src.V @ rot.T * 1.1, src.F)
    idx = [0, 5, 40, 77, 120, 150, 181, 100]
    morphs = build_partitioned_morphs(src, dst, src.V[idx], dst.V[idx], methods=METHODS)
    lin, prop, arap = (morphs[m] for m in ("linear", "proposed", "arap"))
    assert len(prop.pieces) == 2 and prop.spec is not None
    for m in (lin, arap):  # the whole mesh to the same averaged H
        assert m.spec is prop.spec
        assert all(a is b for a, b in zip(m.pieces, prop.pieces, strict=True))
        np.testing.assert_array_equal(m.H, prop.H)
        assert m.fit is None and m.choice is None
    assert set(prop.choices) == {prop.spec.name(p.pid) for p in prop.pieces}
    for t in TS[1:-1]:
        np.testing.assert_array_equal(lin.evaluate(t), lin.V + t * (lin.H - lin.V))
        np.testing.assert_array_equal(
            arap.evaluate(t), TrajectoryEvaluator(ARAP, arap.V, arap.H, src.F)(t)
        )


@pytest.mark.parametrize("method", METHODS)
def test_a_copy_and_a_restriction_give_the_same_positions(method: str) -> None:
    src, dst, ls, ld = _whole_pair()
    m = build_morphs(src, dst, ls, ld, methods=[method])[method]
    copy = m.independent()
    assert copy is not m and copy.pieces[0] is m.pieces[0]
    rng = np.random.default_rng(3)
    keep = rng.permutation(src.n_vertices)[: src.n_vertices // 2]  # not in index order
    local = np.full(src.n_vertices, -1)
    local[keep] = np.arange(len(keep))
    faces = local[src.F[(local[src.F] >= 0).all(axis=1)]]
    part = m.restricted(keep, faces)
    # the ARAP morph, and a piece on an ARAP form, is solved on the stand-in's triangles
    solved = method == "arap" or any(p.trajectory.form == "arap" for p in m.pieces)
    for t in TS:
        np.testing.assert_array_equal(copy.evaluate(t), m.evaluate(t))
        if not solved:
            np.testing.assert_allclose(part.evaluate(t), m.evaluate(t)[keep], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(part.evaluate(1.0), dst.V[keep])


def test_a_morph_along_a_given_warp_follows_it() -> None:
    src, _, _, _ = _whole_pair()
    warp = _warp(src.V)
    m = Morph.along(src.V, warp.apply(src.V, 1.0), warp)
    assert m.method == "proposed" and m.choice is not None and m.choice.label == "given"
    for t in TS:
        np.testing.assert_allclose(m.evaluate(t), warp.apply(src.V, t), atol=1e-12)


def test_a_morph_needs_a_known_method_pieces_and_for_arap_triangles() -> None:
    src, dst, _, _ = _whole_pair()
    with pytest.raises(ValueError, match="method must be one of"):
        Morph.whole("spline", src.V, dst.V)
    with pytest.raises(ValueError, match="needs the triangles"):
        Morph.whole("arap", src.V, dst.V)
    with pytest.raises(ValueError, match="at least one piece"):
        Morph("linear", src.V, [])
