"""The state a planning episode starts from: where the UAV is, what is observed, the goals, the budget."""

from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dc_field


@dataclass
class EpisodeState:
    """What the planner starts an episode from.

    Parameters
    ----------
    position : int
        The plot the UAV is over.
    home : int
        The take-off and landing plot.
    goals : list of int
        Plots to cover, **highest expected gain first** (the bridge drops from the end).
    observed : set of int
        Plots already observed.
    budget_m : float
        Metres of flight left, home reserve included.
    """

    position: int
    home: int
    goals: list[int]
    observed: set[int] = dc_field(default_factory=set)
    budget_m: float = math.inf
