"""The edge-length criterion of METHOD.md §2, against hand-computed values."""

from __future__ import annotations

import numpy as np

from embryo_viewer.core.evaluate.criterion import (
    RateAccumulator,
    edge_lengths,
    edge_rates,
    evaluate_trajectory,
    monotone_mask,
    robust_monotone_mask,
    sign_changes,
)
from embryo_viewer.core.warp.deform import PolarAffine
from embryo_viewer.figures import fig3_case


def test_rates_hand_computed() -> None:
    lengths = np.array([[1.0, 2.0], [1.5, 1.0], [1.5, 2.0]])
    r = edge_rates(lengths)
    np.testing.assert_allclose(r, [[0.5, -0.5], [0.0, 1.0]])


def test_edge_lengths() -> None:
    P = np.array([[0.0, 0, 0], [3.0, 4, 0], [0, 0, 2]])
    np.testing.assert_allclose(edge_lengths(P, np.array([[0, 1], [0, 2]])), [5.0, 2.0])


def test_monotone_mask_and_tolerance() -> None:
    r = np.array(
        [
            [0.1, 0.1, -0.1, 0.0, 1e-7],
            [0.2, -0.1, -0.2, 0.0, -1e-7],
            [0.0, 0.1, -0.1, 0.0, 1e-7],
        ]
    )
    np.testing.assert_array_equal(monotone_mask(r, 1e-6), [True, False, True, True, True])
    # with no tolerance the tiny oscillation counts
    np.testing.assert_array_equal(monotone_mask(r, 0.0), [True, False, True, True, False])


def test_sign_changes_ignore_zeros() -> None:
    r = np.array([[1.0, 1.0], [0.0, -1.0], [-1.0, 1.0], [0.0, -1.0], [1.0, 1e-9]]).reshape(5, 2)
    # edge 0: + 0 - 0 + -> 2 changes; edge 1: + - + - (tiny) -> 3 changes
    np.testing.assert_array_equal(sign_changes(r, 1e-6), [2, 3])


def test_streaming_equals_batch() -> None:
    rng = np.random.default_rng(0)
    lengths = np.abs(rng.normal(1, 0.1, size=(21, 50)))
    acc = RateAccumulator(50, 1e-6)
    for row in lengths:
        acc.add_lengths(row)
    r = edge_rates(lengths)
    np.testing.assert_array_equal(acc.monotone, monotone_mask(r, 1e-6))
    np.testing.assert_array_equal(acc.sign_changes, sign_changes(r, 1e-6))
    np.testing.assert_allclose(acc.max_rate, r.max(axis=0))


def test_method_md_warning_stretch_is_not_monotone() -> None:
    # S = diag(3, 0.2, 1), edge (0.3, 1, 0): 1.044 -> 0.840 (t = 0.6) -> 0.922
    aff = PolarAffine([0.0, 0, 0], [0.0, 0, 0], [0.0, 0, 0], np.diag([3.0, 0.2, 1.0]))
    P = np.array([[0.0, 0, 0], [0.3, 1.0, 0.0]])
    e = np.array([[0, 1]])
    np.testing.assert_allclose(edge_lengths(P, e), [1.044], atol=1e-3)
    np.testing.assert_allclose(edge_lengths(aff.apply(P, 0.6), e), [0.840], atol=1e-3)
    np.testing.assert_allclose(edge_lengths(aff.apply(P, 1.0), e), [0.922], atol=1e-3)
    res = evaluate_trajectory(lambda t: aff.apply(P, t), e, steps=100)
    assert res.non_monotone_edges == 1
    assert res.max_sign_changes == 1


def test_fig3_linear_is_not_monotone_and_proposed_is() -> None:
    source, _, morphs = fig3_case()
    lin = morphs["linear"].evaluate_criterion(source.edges, steps=100, observed=np.array([[0, 1]]))
    prop = morphs["proposed"].evaluate_criterion(
        source.edges, steps=100, observed=np.array([[0, 1]])
    )
    assert lin.non_monotone_edges > 0
    assert lin.monotone_edge_ratio < 1.0
    assert prop.non_monotone_edges == 0
    assert prop.monotone_edge_ratio == 1.0
    # the long edge shrinks then stretches under linear interpolation
    r = lin.observed_rates[:, 0]
    assert r[0] < -1e-3 and r[-1] > 1e-3
    np.testing.assert_allclose(prop.observed_rates, 0.0, atol=1e-12)
    assert lin.observed_rates.shape == (100, 1)


def test_the_robust_rule_ignores_give_backs_under_a_thousandth_of_the_length() -> None:
    # lengths of 5 edges over 5 steps
    lengths = np.array(
        [
            [1.0, 1.0, 1.0, 1.0, 1.0],
            [1.0001, 1.2, 0.9, 1.01, 1.5],
            [0.9999, 1.1994, 0.8, 1.0, 1.5],
            [1.0002, 1.3, 0.8009, 1.02, 1.2],
            [1.0, 1.4, 0.7, 1.03, 1.6],
        ]
    )
    r = edge_rates(lengths)
    # 0: noise of 1e-4 on a rigid edge; 1: grows, gives back 0.05% once;
    # 2: shrinks, comes back 0.11%; 3: grows, gives back 1%; 4: a real swing
    np.testing.assert_array_equal(monotone_mask(r), [False, False, False, False, False])
    np.testing.assert_array_equal(robust_monotone_mask(r), [True, True, False, False, False])
    # a looser give-back takes in the 0.11% and the 1%, never the swing of 20%
    np.testing.assert_array_equal(
        robust_monotone_mask(r, give_back=0.011), [True, True, True, True, False]
    )
    # the streaming form agrees, and counts the paper's rule alongside
    acc = RateAccumulator(5)
    for row in lengths:
        acc.add_lengths(row)
    np.testing.assert_array_equal(acc.robust_monotone, robust_monotone_mask(r))
    np.testing.assert_array_equal(acc.monotone, monotone_mask(r))


def test_the_robust_ratio_is_reported_beside_the_papers() -> None:
    rng = np.random.default_rng(1)
    P = rng.normal(size=(40, 3))
    edges = np.array([[i, i + 1] for i in range(39)])
    noise = rng.normal(scale=1e-6, size=(101, 40, 3))  # a rigid body, jittered
    res = evaluate_trajectory(lambda t: P + noise[round(t * 100)], edges, 100)
    assert res.monotone_edge_ratio < 0.2  # the paper's rule judges the jitter
    assert res.robust_monotone_ratio == 1.0
    assert res.summary()["robust_monotone_ratio"] == 1.0
