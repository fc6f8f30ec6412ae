"""The budget-aware planning strategy: a receding-horizon tour over the whole remaining budget.

Each episode plans a tour of observations that spends everything left (:func:`uavmap.goal_choice.plan_tour`:
value per metre of detour, goals spread by hallucinated observations, the way home reserved), flies
its first ``horizon`` goals, then plans again from the new belief. See :mod:`uavmap.goal_choice`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from uavmap.strategies import Episode, Step, Strategy

if TYPE_CHECKING:
    from uavmap.mission import MissionState

DEFAULT_HORIZON = 5
"""Goals flown per episode before planning again."""


class BudgetTourStrategy(Strategy):
    """Plan a whole-budget tour, fly its first goals, replan (the default ``planning`` strategy).

    Parameters
    ----------
    horizon : int
        Goals flown from each plan before planning again.
    value : {"proxy", "gain"}
        Value of a plot: the uncertainty it removes (proxy), or Eq. 4's gain discounted by it.
    planner : object, optional
        A PDDL planner (:class:`uavmap.planning.Planner`) that orders each episode's goals; ``None``
        flies them in the tour's order.
    """

    name = "planning"

    def __init__(self, horizon: int = DEFAULT_HORIZON, value: str = "gain", planner: Any | None = None,
                 travel_weight: float = 1.0, seed_share: float = 0.0) -> None:
        self.horizon = max(1, int(horizon))
        self.seed_share = float(seed_share)
        self.seeded = False
        self.travel_weight = float(travel_weight)
        self.value = value
        self.planner = planner
        self._R: Any = None
        self._D: Any = None
        self._tracker: Any = None

    def kernels(self, m: MissionState) -> tuple[Any, Any]:
        """The discount kernel (and the influence kernel of the proxy value), built once per mission."""
        if self._D is None:
            from uavmap.goal_choice import discount_kernel, influence_kernel

            self._D = m.timed("gains", discount_kernel, m.belief.mrf).matrix()
            if self.value == "proxy":
                self._R = m.timed("gains", influence_kernel, m.belief.mrf).matrix()
        return self._D, self._R

    def values(self, m: MissionState) -> Any:
        """Value of observing each plot now: Eq. 4's gain, or the uncertainty it removes (proxy)."""
        if self.value == "proxy":
            u = 1.0 - m.belief.marginals.max(axis=1)
            u[list(m.observed_set)] = 0.0
            return self._R @ u
        if self.value == "mean":
            if self._tracker is None:
                from uavmap.gains import GainTracker

                self._tracker = m.timed("gains", GainTracker, m.belief, m.config.radius_m, kind="mean")
            else:
                m.timed("gains", self._tracker.update)
            # a plot's own observation always fixes its class (1 - max marginal, >= 0); LBP can make
            # the neighbours' expected change negative (an approximation error: exactly, it is >= 0)
            own = 1.0 - m.belief.marginals.max(axis=1)
            return np.maximum(self._tracker.gains, own)
        return m.gains()

    def next_episode(self, m: MissionState) -> Episode | None:
        from uavmap.goal_choice import plan_tour

        if not self.seeded:
            self.seeded = True
            if self.seed_share > 0:
                return self.seed(m)
        D, _ = self.kernels(m)
        tour = m.timed("planning", plan_tour, m.field, self.values(m), D, m.position_xy, m.home_xy,
                       m.budget_left_m, m.obs_cost_m, m.config.movement, m.observed_set,
                       travel_weight=self.travel_weight)
        if not tour.plots:
            return None
        goals = tour.plots[: self.horizon]
        mpm = m.belief.mpm()
        steps = [s for p in goals for s in (Step("goto", p), Step("observe", p))]
        return Episode(steps, goals, {p: int(mpm[p]) for p in goals}, None, self.name,
                       {"tour_goals": len(tour.plots), "tour_m": round(tour.cost_m, 1)})

    def seed(self, m: MissionState) -> Episode | None:
        """The first episode: the best static design for ``seed_share`` of the budget (coarse lattice)."""
        from uavmap.design import best_design

        d = m.timed("planning", best_design, m.field, self.seed_share * m.budget_left_m, m.obs_cost_m,
                    m.config.movement, m.position_xy, m.home_xy, m.observed_set)
        if d is None:
            return None
        mpm = m.belief.mpm()
        steps = [s for p in d.plots for s in (Step("goto", p), Step("observe", p))]
        return Episode(steps, list(d.plots), {p: int(mpm[p]) for p in d.plots}, None, self.name,
                       {"seed": d.describe()})
