"""How good a map is, and when to look: the paper's Table 1 columns.

``eps_A / N`` is the mean absolute difference between estimated and true classes; ``CES`` the share of
correctly estimated sites. Checkpoints are taken each time another 5 % of the plots is observed.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np


@dataclass(frozen=True)
class MapScore:
    """Quality of an estimated map against the truth."""

    eps_per_plot: float
    ces: float


def score_map(estimate: np.ndarray, truth: np.ndarray) -> MapScore:
    """``eps_A/N`` and CES of ``estimate`` (MPM classes) against ``truth``."""
    diff = np.abs(np.asarray(estimate, dtype=np.int64) - np.asarray(truth, dtype=np.int64))
    return MapScore(float(diff.mean()), float((diff == 0).mean()))


@dataclass(frozen=True)
class Checkpoint:
    """The state of a mission when ``sampled`` of the plots had been observed."""

    sampled: float
    observed: int
    eps_per_plot: float
    ces: float
    distance_m: float
    replans: int

    def to_json(self) -> dict[str, float | int]:
        """Rounded JSON form."""
        d = asdict(self)
        for k in ("eps_per_plot", "ces", "distance_m"):
            d[k] = round(d[k], 4)
        return d


class CheckpointClock:
    """Says when a new 5 % step of observed plots is reached.

    Parameters
    ----------
    n_plots : int
        N, the number of plots.
    step : float
        Fraction between checkpoints (the paper: 0.05).
    """

    def __init__(self, n_plots: int, step: float = 0.05) -> None:
        self.n_plots = n_plots
        self.step = step
        n_steps = int(round(1.0 / step))
        self.marks = {int(round(i * step * n_plots)): round(i * step, 4) for i in range(n_steps + 1)}

    def due(self, observed: int) -> float | None:
        """The fraction whose mark ``observed`` plots reach exactly, or ``None``."""
        return self.marks.get(observed)
