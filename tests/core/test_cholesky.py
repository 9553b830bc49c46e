"""Sparse Cholesky: CHOLMOD and its SuperLU fallback solve the same systems."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from embryo_viewer.core import cholesky
from embryo_viewer.core.cholesky import factor_spd, have_cholmod
from embryo_viewer.core.harmonic import boundary_loop, cotangent_laplacian
from tests.core.test_select import _grid


def _grid_system(n: int = 29) -> sp.csc_matrix:
    """Minus the interior block of a bumpy grid's cotangent Laplacian (SPD)."""
    grid = _grid(n)
    V = grid.V.copy()
    V[:, 2] = 0.2 * np.sin(3 * V[:, 0]) * V[:, 1]
    L = cotangent_laplacian(V, grid.F).tocsc()
    inner = np.setdiff1d(np.arange(len(V)), boundary_loop(grid.F))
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
