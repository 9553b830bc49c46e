"""Sparse Cholesky: CHOLMOD and its SuperLU fallback solve the same systems."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from embryo_viewer.core.correspond.harmonic import boundary_loop, cotangent_laplacian
from embryo_viewer.core.geometry import cholesky
from embryo_viewer.core.geometry.cholesky import factor_spd, have_cholmod, solve_spd
from tests.shapes import grid


def _grid_system(n: int = 29) -> sp.csc_matrix:
    """Minus the interior block of a bumpy grid's cotangent Laplacian (SPD)."""
    sheet = grid(n)
    V = sheet.V.copy()
    V[:, 2] = 0.2 * np.sin(3 * V[:, 0]) * V[:, 1]
    L = cotangent_laplacian(V, sheet.F).tocsc()
    inner = np.setdiff1d(np.arange(len(V)), boundary_loop(sheet.F))
    return (-L[inner][:, inner]).tocsc()


def test_cholmod_is_the_solver_in_use() -> None:
    assert have_cholmod()
    A = _grid_system(7)
    assert isinstance(factor_spd(A), cholesky._CholmodFactor)


@pytest.mark.parametrize("shape", [(1,), (2,), (3,)])
def test_solves_match_and_fallback(shape: tuple[int], monkeypatch: pytest.MonkeyPatch) -> None:
    A = _grid_system()
    rng = np.random.default_rng(3)
    b = rng.normal(size=(A.shape[0],) if shape == (1,) else (A.shape[0], shape[0]))
    x = factor_spd(A).solve(b)
    assert x.shape == b.shape
    assert np.abs(A @ x - b).max() < 1e-10
    monkeypatch.setattr(cholesky, "_cholmod", None)  # no cvxopt: SuperLU
    factor = factor_spd(A)
    assert not isinstance(factor, cholesky._CholmodFactor)
    assert np.abs(factor.solve(b) - x).max() < 1e-10


def test_indefinite_matrix_falls_back_to_lu() -> None:
    A = sp.csc_matrix(np.array([[2.0, 0.0, 1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 3.0]]))
    b = np.array([1.0, 2.0, 3.0])
    factor = factor_spd(A)
    assert not isinstance(factor, cholesky._CholmodFactor)
    assert np.allclose(A @ factor.solve(b), b)


def test_wrong_rhs_length_is_an_error() -> None:
    A = _grid_system(7)
    with pytest.raises(ValueError, match="rows"):
        factor_spd(A).solve(np.ones(A.shape[0] + 1))


def test_solve_spd_reuses_the_pattern_and_matches_a_fresh_factor() -> None:
    A = _grid_system(9)
    rng = np.random.default_rng(5)
    b = rng.normal(size=(A.shape[0], 2))
    cholesky._SYMBOLIC.clear()
    x1 = solve_spd(A, b)
    assert len(cholesky._SYMBOLIC) == 1
    (first,) = cholesky._SYMBOLIC.values()
    # the same pattern with other values: the symbolic analysis is reused
    D = sp.diags(rng.uniform(0.5, 2.0, A.shape[0]))
    B = (D @ A @ D).tocsc()  # still SPD
    assert B.nnz == A.nnz
    x2 = solve_spd(B, b)
    assert len(cholesky._SYMBOLIC) == 1 and next(iter(cholesky._SYMBOLIC.values())) is first
    # bit for bit what a fresh factorisation gives, for both matrices
    assert np.array_equal(x2, factor_spd(B).solve(b))
    assert np.array_equal(x1, factor_spd(A).solve(b))
    assert np.array_equal(solve_spd(A, b), x1)
    # other patterns are kept too, up to the limit
    for n in range(3, 3 + cholesky._PATTERNS + 2):
        C = _grid_system(n)
        assert np.abs(C @ solve_spd(C, np.ones(C.shape[0])) - 1.0).max() < 1e-10
    assert len(cholesky._SYMBOLIC) == cholesky._PATTERNS


def test_solve_spd_falls_back_on_an_indefinite_matrix() -> None:
    A = sp.csc_matrix(np.array([[2.0, 0.0, 1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 3.0]]))
    b = np.array([1.0, 2.0, 3.0])
    assert np.allclose(A @ solve_spd(A, b), b)
