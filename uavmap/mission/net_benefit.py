"""``planning-net-benefit``: each episode planned as an orienteering problem in PDDL, by an engine.

Every episode writes ``domain/uav-orienteering.pddl``'s problem (:mod:`uavmap.pddl.orienteering`):
candidate plots with their value as a reward, the budget left with the way home reserved, the goal
home, the metric the reward collected. The candidates are the budget-aware tour's next plots
(:func:`uavmap.goal_choice.plan_tour`, the whole budget left) and the plots of highest value
besides them; a candidate's reward is the uncertainty its observation is expected to remove once the
candidates before it are taken as observed (so neighbouring candidates do not count the same
uncertainty twice), the tour's own value model. A unified-planning engine (``net-benefit`` by
default, :mod:`planners.net_benefit`) chooses which to observe and in what order; its plan is checked
by unified-planning's validator and against the budget, and its first observations are flown, then
the next episode is planned from the new belief.

When the engine gives no valid plan, the tour's own order over the candidates is exported as a plan
of the same problem, checked the same way, and flown (journaled as a fallback).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from uavmap.mission.strategies import BudgetTourStrategy, Episode, affordable, lattice_episode, register

if TYPE_CHECKING:
    from uavmap.mission.state import MissionState
    from uavmap.pddl.orienteering import OrienteeringEpisode, OrienteeringGenerator

TOUR_CANDIDATES = 16
"""Candidates taken from the tour's next plots."""
EXTRA_CANDIDATES = 8
"""Candidates of highest value besides the tour's (the engine may prefer them)."""
ENGINE = "net-benefit"
"""The unified-planning engine each episode is solved with."""
ENGINE_TIMEOUT_S = 20.0
"""Time limit of one engine call (the engine normally stops at a local optimum well before)."""


def candidate_values(model: Any, tour: list[int], eligible: np.ndarray, n_tour: int, n_extra: int,
                     floor: float = 1e-4) -> dict[int, float]:
    """Candidates and their values: the tour's next ``n_tour`` plots, then the ``n_extra`` best others.

    Each value is the plot's value once the candidates before it are taken as observed
    (``model.choose``, :class:`uavmap.goal_choice.Uncertainty`): tour plots in tour order, then, one
    at a time, the eligible plot of highest value left (above ``floor``).

    Parameters
    ----------
    model : Uncertainty
        A value model (``v`` and ``choose(i)``); it is changed.
    tour : list of int
        The budget-aware tour's plots, in flight order.
    eligible : numpy.ndarray
        ``(N,)`` bool: plots that may be extra candidates.
    n_tour, n_extra : int
        How many of each.
    floor : float
        Values at or below it are not candidates.

    Examples
    --------
    >>> from uavmap.goal_choice import Discounted
    >>> from scipy.sparse import identity
    >>> model = Discounted(np.array([0.5, 0.1, 0.4, 0.0]), identity(4, format="csr") * 0.0)
    >>> candidate_values(model, [1], np.ones(4, bool), 1, 2)
    {1: 0.1, 0: 0.5, 2: 0.4}
    """
    out: dict[int, float] = {}
    for p in tour[:n_tour]:
        if float(model.v[p]) > floor:
            out[int(p)] = float(model.v[p])
        model.choose(int(p))
    for _ in range(n_extra):
        v = np.where(eligible, model.v, -np.inf)
        v[list(out)] = -np.inf
        p = int(np.argmax(v))
        if not v[p] > floor:
            break
        out[p] = float(model.v[p])
        model.choose(p)
    return out


@register
class NetBenefitStrategy(BudgetTourStrategy):
    """Orienteering in PDDL (``planning-net-benefit``): see the module doc.

    Parameters
    ----------
    engine : str
        The unified-planning engine (our name or the factory's) solving each episode.
    tour_candidates, extra_candidates : int
        Candidates from the tour's next plots, and of highest value besides them.
    """

    name: ClassVar[str] = "planning-net-benefit"
    uses_planner: ClassVar[bool] = False

    def __init__(self, engine: str | None = None, tour_candidates: int | None = None,
                 extra_candidates: int | None = None) -> None:
        super().__init__()
        self.engine = ENGINE if engine is None else engine
        self.tour_candidates = max(1, int(tour_candidates if tour_candidates is not None
                                          else TOUR_CANDIDATES))
        self.extra_candidates = max(0, int(extra_candidates if extra_candidates is not None
                                           else EXTRA_CANDIDATES))
        self._gen: OrienteeringGenerator | None = None

    def generator(self, m: MissionState) -> OrienteeringGenerator:
        """The mission's orienteering problem generator (the domain parsed once)."""
        if self._gen is None:
            from uavmap.pddl.orienteering import OrienteeringGenerator

            self._gen = OrienteeringGenerator(m.field, m.move, m.obs_cost_m)
        return self._gen

    def candidates(self, m: MissionState, tour: list[int]) -> OrienteeringEpisode:
        """The episode's candidates and integer rewards (:func:`candidate_values`)."""
        from uavmap.pddl.orienteering import OrienteeringEpisode, integer_rewards

        ok = affordable(m, np.arange(m.field.n_plots))
        ok[sorted(m.observed_set)] = False
        value = candidate_values(self.values(m), tour, ok, self.tour_candidates, self.extra_candidates)
        return OrienteeringEpisode(m.position_plot, m.field.home, integer_rewards(value, list(value)),
                                   set(m.observed_set), m.budget_left_m)

    def solve(self, m: MissionState, ep: OrienteeringEpisode,
              tour: list[int]) -> tuple[list[int], dict[str, Any]]:
        """The plots to fly next: the first :attr:`horizon` observations of the engine's plan of ``ep``
        (the tour's order exported when the engine gives no plan), and what to journal.

        The engine replays its whole plan exactly before returning it (:mod:`planners.net_benefit`);
        what is flown, those observations and the way home, is a plan of the same problem, checked
        by unified-planning's validator and against the budget here.
        """
        from uavmap.planning.engines import new_engine

        gen = self.generator(m)
        problem = gen.problem(ep)
        info: dict[str, Any] = {"candidates": len(ep.rewards)}
        order: list[int] = []
        try:
            with new_engine(self.engine) as engine:
                res = engine.solve(problem, timeout=ENGINE_TIMEOUT_S)
            info["status"] = res.status.name
            if res.plan is not None:
                order = [int(a.actual_parameters[0].object().name[1:]) for a in res.plan.actions
                         if a.action.name == "observe"]
                info["plan_reward"] = int(sum(ep.rewards.get(p, 0) for p in order))
        except Exception as e:  # noqa: BLE001 - a planner must never kill a mission
            info["status"] = f"error: {type(e).__name__}: {e}"
        for source, plots in ((self.engine, order), ("tour", [p for p in tour if p in ep.rewards])):
            if not plots:
                continue
            flown = plots[: self.horizon]
            ok, reward, metres = gen.check(ep, gen.plan_of(ep, flown, problem), problem)
            if ok and metres <= ep.budget_m + 1e-6:
                info.update(source=source, reward=reward, flown_m=round(metres, 1))
                if source == "tour":
                    info["fallback"] = "tour exported"
                return flown, info
        return [], info

    def next_episode(self, m: MissionState) -> Episode | None:
        from uavmap.goal_choice import plan_tour

        self.seeded = True
        whole = self.whole_field(m)
        if whole is not None:
            return whole
        tour = m.timed("planning", plan_tour, m.field, self.values(m), self.kernels(m)[1], m.position_xy,
                       m.home_xy, m.budget_left_m, m.obs_cost_m, m.move, m.observed_set,
                       travel_weight=self.travel_weight)
        if not tour.plots:
            return None
        ep = self.candidates(m, tour.plots)
        if not ep.rewards:
            return None
        flown, info = m.timed("planning", self.solve, m, ep, tour.plots)
        if "fallback" in info:
            m.fallback(f"{self.engine} gave no valid plan ({info.get('status')}): the tour's order exported")
        if not flown:
            return None
        return lattice_episode(m, flown, str(info.get("source", self.engine)), info)


def first_orienteering_episode(model: str, seed: int = 0, n_goals: int = TOUR_CANDIDATES,
                               budget_m: float = 4500.0, obs_cost_m: float = 3.6,
                               movement: Any = "direct") -> tuple[Any, OrienteeringEpisode]:
    """A mission's first orienteering episode (``uavmap pddl --variant orienteering``).

    The belief and the UAV's plot are :func:`uavmap.mission.first_episode.first_episode`'s (seed 0:
    the prior, from home); the candidates are the budget-aware tour's first ``n_goals`` plots and
    :data:`EXTRA_CANDIDATES` more (:func:`candidate_values`), rewards scaled to integers.

    Returns
    -------
    (Field, OrienteeringEpisode)
    """
    from uavmap.goal_choice import Uncertainty, influence_kernel, plan_tour
    from uavmap.mission.first_episode import _start
    from uavmap.movement import as_movement
    from uavmap.pddl.orienteering import OrienteeringEpisode, integer_rewards

    fld, belief, position = _start(model, None, seed, n_goals)
    infl = influence_kernel(belief.mrf).matrix()
    observed = set(belief.evidence)

    def values() -> Uncertainty:
        u = 1.0 - belief.marginals.max(axis=1)
        u[sorted(observed)] = 0.0
        return Uncertainty(u, infl)

    xy = (float(fld.centers[position, 0]), float(fld.centers[position, 1]))
    home = (float(fld.centers[fld.home, 0]), float(fld.centers[fld.home, 1]))
    tour = plan_tour(fld, values(), None, xy, home, budget_m, obs_cost_m, movement, observed)
    move = as_movement(fld, movement)
    plots = np.arange(fld.n_plots)
    ok = move.costs_from(xy, plots) + obs_cost_m + move.home_costs(plots, home) <= budget_m + 1e-6
    ok[sorted(observed)] = False
    value = candidate_values(values(), tour.plots, ok, n_goals, EXTRA_CANDIDATES)
    rewards = integer_rewards(value, list(value))
    return fld, OrienteeringEpisode(position, fld.home, rewards, observed, budget_m)
