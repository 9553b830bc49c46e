"""Sparse Cholesky factorisation of symmetric positive definite matrices.

:func:`factor_spd` factorises once; ``.solve(b)`` then takes (n,) or (n, k)
right-hand sides (both disk coordinates in one call). It uses CHOLMOD
(SuiteSparse's supernodal Cholesky, through cvxopt's bundled copy) with an AMD
ordering, the same kind of solver libigl's ``harmonic`` uses through Eigen.
If cvxopt is missing or CHOLMOD finds the matrix not positive definite, it
falls back to SuperLU in symmetric mode with a minimum-degree ordering; the
result is the same to rounding, only slower (about 2.5x on mesh Laplacians).

:func:`solve_spd` factorises and solves at once; it keeps the ordering and
symbolic analysis of the last few sparsity patterns it saw, so that a series of
matrices with one pattern and new values (the re-weighted maps of
:mod:`~embryo_viewer.core.correspond.spread`, the guided map's trials) pays for the
numeric factorisation only. The solutions are bit for bit those of a fresh
factorisation.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from typing import Any, Protocol

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

__all__ = ["Factor", "factor_spd", "have_cholmod", "solve_spd"]

try:  # cvxopt bundles SuiteSparse's CHOLMOD
    import cvxopt
    import cvxopt.cholmod as _cholmod
except ImportError:  # the fallback below (tested by switching _cholmod off)
    cvxopt = None
    _cholmod = None


class Factor(Protocol):
    """A factorised matrix: ``solve(b)`` with b (n,) or (n, k) float64."""

    def solve(self, b: np.ndarray) -> np.ndarray: ...


def have_cholmod() -> bool:
    """True when CHOLMOD (cvxopt) is importable."""
    return _cholmod is not None


#: how many sparsity patterns :func:`solve_spd` keeps the symbolic analysis of
_PATTERNS = 4
_SYMBOLIC: OrderedDict[tuple[int, bytes], Any] = OrderedDict()


class _CholmodFactor:
    """CHOLMOD factor of the lower triangle of an (n, n) SPD matrix."""

    def __init__(self, A: sp.spmatrix, reuse: bool = False) -> None:
        low = sp.tril(A, format="coo")
        self.n = A.shape[0]
        rows, cols = low.row.astype(np.int64), low.col.astype(np.int64)
        M = cvxopt.spmatrix(low.data.astype(np.float64), rows, cols, (self.n, self.n))
        key = None
        if reuse:
            digest = hashlib.blake2b(rows.tobytes(), digest_size=16)
            digest.update(cols.tobytes())
            key = (self.n, digest.digest())
        F = _SYMBOLIC.pop(key, None) if key is not None else None
        self._F = F if F is not None else _cholmod.symbolic(M, uplo="L")
        _cholmod.numeric(M, self._F)  # ArithmeticError when not positive definite
        if key is not None:  # most recent last; the numeric factor is overwritten next time
            _SYMBOLIC[key] = self._F
            while len(_SYMBOLIC) > _PATTERNS:
                _SYMBOLIC.popitem(last=False)

    def solve(self, b: np.ndarray) -> np.ndarray:
        b = np.asarray(b, dtype=np.float64)
        if b.shape[0] != self.n:
            raise ValueError(f"right-hand side has {b.shape[0]} rows, the matrix {self.n}")
        B = cvxopt.matrix(np.asfortranarray(b.reshape(self.n, -1)))
        _cholmod.solve(self._F, B)
        out = np.array(B)
        return out.reshape(b.shape)


def _superlu(A: sp.spmatrix) -> Factor:
    return splu(
        sp.csc_matrix(A),
        permc_spec="MMD_AT_PLUS_A",
        diag_pivot_thresh=0.0,
        options={"SymmetricMode": True},
    )


def factor_spd(A: sp.spmatrix) -> Factor:
    """Factorise the symmetric positive definite (n, n) sparse matrix ``A``.

    CHOLMOD when available (only the lower triangle is read), else, or when
    CHOLMOD reports the matrix not positive definite, SuperLU's symmetric mode.
    """
    if _cholmod is not None and A.shape[0] > 0:
        try:
            return _CholmodFactor(A)
        except ArithmeticError:
            pass
    return _superlu(A)


def solve_spd(A: sp.spmatrix, b: np.ndarray) -> np.ndarray:
    """``A^-1 b`` for the symmetric positive definite (n, n) sparse ``A`` and b (n,) or
    (n, k) float64, as ``factor_spd(A).solve(b)``; with CHOLMOD, the symbolic analysis
    of a sparsity pattern seen in one of the last calls is reused (the factor never
    leaves this function, so overwriting it is safe)."""
    if _cholmod is not None and A.shape[0] > 0:
        try:
            return _CholmodFactor(A, reuse=True).solve(b)
        except ArithmeticError:
            pass
    return _superlu(A).solve(np.asarray(b, dtype=np.float64))
