"""Where a chain's timeline is (Qt-free): the pairs read so far, the pair shown, and
the chain's time T = k + t, pair k at its time t.

The pairs are read one after the other (:class:`~embryo_viewer.app.qt.worker.ChainWorker`);
the timeline can only go to a pair that is read.
"""

from __future__ import annotations

from embryo_viewer.core.morph.morph import Morph
from embryo_viewer.io.chain import Chain
from embryo_viewer.io.project import Project

__all__ = ["ChainTime"]


class ChainTime:
    """The timeline of ``chain``.

    Attributes:
        pairs: the pairs read so far, by index: (project, morphs by method).
        index: the pair shown (-1 before the first is read).
    """

    def __init__(self, chain: Chain) -> None:
        self.chain = chain
        self.pairs: dict[int, tuple[Project, dict[str, Morph]]] = {}
        self.index = -1

    def read(self, k: int, project: Project, morphs: dict[str, Morph]) -> bool:
        """Pair ``k`` is read; True when it is to be shown now (the first read, or the
        pair the timeline is on)."""
        self.pairs[k] = (project, morphs)
        return self.index < 0 or k == self.index

    def time(self, t: float) -> float:
        """The chain's time T in [0, number of pairs] with the pair shown at its time ``t``."""
        return max(self.index, 0) + t

    def locate(self, T: float) -> tuple[int, float] | None:
        """(pair, its time) of chain time ``T``, or None while that pair is not read."""
        k, t = self.chain.locate(T)
        return (k, t) if k == self.index or k in self.pairs else None

    def played(self, t: float, dt: float) -> float:
        """The chain time ``dt`` on from the pair shown at ``t``, as far as the pairs
        read reach; back to 0 past the end (playing loops)."""
        T = self.time(t) + dt
        ready = max(self.pairs, default=0) + 1
        return T if T <= min(self.chain.span, ready) else 0.0

    def waiting(self, T: float) -> str:
        """What the timeline says when ``T``'s pair is not read yet."""
        k, _ = self.chain.locate(T)
        stages = self.chain.stages
        return f"Stages {stages[k].stage} → {stages[k + 1].stage} are still being fitted"
