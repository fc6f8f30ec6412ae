"""Mission strategies: who decides where to sample next.

Every strategy answers one question, :meth:`Strategy.next_episode`: given the mission so far, which
steps (``goto``/``observe``) to fly next, with the class each observation is expected to show. The
executor in :mod:`uavmap.mission.executor` flies them the same way whatever the strategy, so the
campaign compares them on equal terms (same budget, same home reserve, same cost model).

A strategy also declares its own rules, so the executor never tests a strategy's name:
:attr:`Strategy.counts_replans` (its episodes are the paper's "replans"), :attr:`Strategy.coverage_rule`
(it ends once every plot is observed or next to an observed one), :attr:`Strategy.uses_planner`, and
:meth:`Strategy.resume` (what it must remember from a journal it resumes). :data:`STRATEGIES` is the
one registry of them, by name.

- ``planning``: the paper's Algorithms 1-2: n goals by expected gain, planned by a PDDL engine,
  abandoned and replanned when observations deviate too much from the expected ones.
- ``greedy``: Peyrard et al. 2013: the unobserved plot of highest expected gain, ignoring distance.
- ``greedy-constrained``: the same, excluding plots next to visited ones (the paper's variant).
- ``static``: the densest regular lattice whose boustrophedon tour fits the budget; no adaptation.
- ``random``: a random unobserved plot that can still be reached and returned from.
- ``lawnmower``, ``two-stage``, ``camera-greedy``: for cameras with altitudes
  (:mod:`uavmap.mission.camera_strategies`).
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass
from dataclasses import field as dc_field
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.movement import plot_xy
from uavmap.pddl.episode import EpisodeState
from uavmap.planning.result import Step

if TYPE_CHECKING:
    from uavmap.mission.config import MissionConfig
    from uavmap.mission.state import MissionState

__all__ = ["STRATEGIES", "Episode", "GreedyConstrainedStrategy", "GreedyStrategy", "PlanningStrategy",
           "RandomStrategy", "StaticStrategy", "Step", "Strategy", "strategy_class"]


@dataclass
class Episode:
    """What a strategy decided: the steps, the classes it expects, and how to judge deviation.

    Parameters
    ----------
    steps : list of Step
        In order; the executor flies them until done, out of budget or a replan is called for.
    goals : list of int
        The plots this episode set out to observe (in gain order where that applies).
    expected : dict
        Expected class per plot to observe (the MPM when the episode was made).
    replan_after : float or None
        Abandon the episode once the accumulated |observed - expected| exceeds this; ``None`` never.
    source : str
        Who made it (an engine name, ``greedy``, ...), for the journal.
    info : dict
        Anything worth journaling (plan cost, planner seconds, fallbacks).
    fallback : bool
        A stand-in for an episode the strategy could not make (never counted as a replan).
    """

    steps: list[Step]
    goals: list[int]
    expected: dict[int, int]
    replan_after: float | None = None
    source: str = ""
    info: dict[str, Any] = dc_field(default_factory=dict)
    fallback: bool = False


class Strategy(ABC):
    """A way of choosing samples; one instance lives for one mission.

    Subclasses set the class attributes that are their rules; the executor asks them.
    """

    name: ClassVar[str] = "strategy"
    counts_replans: ClassVar[bool] = False
    """Whether each episode counts as a planning episode ("replans", the first included)."""
    coverage_rule: ClassVar[bool] = False
    """Whether the mission ends once every plot is observed or next to an observed one (the paper's
    rule; ``use_budget`` lifts it)."""
    uses_planner: ClassVar[bool] = False
    """Whether the mission's ``planner`` setting means anything to this strategy."""

    @classmethod
    def build(cls, config: MissionConfig, field: Field, obs_cost_m: float, n_goals: int,
              planner: Any | None = None) -> Strategy:
        """The strategy a mission configuration asks for (``planner`` only matters to planning)."""
        return cls()

    @abstractmethod
    def next_episode(self, m: MissionState) -> Episode | None:
        """The next steps to fly, or ``None`` when this strategy has nothing more worth doing."""

    def resume(self, events: Sequence[dict[str, Any]]) -> None:  # noqa: B027 - optional hook
        """Take up what this strategy decided before, from the journal of the mission resumed."""


# ---------------------------------------------------------------------------------------- helpers
def affordable(m: MissionState, candidates: np.ndarray) -> np.ndarray:
    """Which candidate plots can be flown to, observed and returned home from within the budget."""
    go = m.move.costs_from(m.position_xy, candidates)
    back = m.move.costs_from(m.home_xy, candidates)
    return go + m.obs_cost_m + back <= m.budget_left_m + 1e-6


def single_visit(m: MissionState, plot: int, source: str, **info: Any) -> Episode:
    """An episode that flies to ``plot`` and observes it."""
    steps = [Step("goto", plot), Step("observe", plot)]
    return Episode(steps, [plot], {plot: int(m.belief.mpm()[plot])}, None, source, dict(info))


# ------------------------------------------------------------------------------------- strategies
class GreedyStrategy(Strategy):
    """Fly to the affordable unobserved plot of highest expected gain (Peyrard et al. 2013)."""

    name = "greedy"
    constrained: ClassVar[bool] = False
    """Exclude plots next to visited ones (the paper's greedy-constrained)."""

    def next_episode(self, m: MissionState) -> Episode | None:
        excluded = m.covered if self.constrained and not m.past_coverage else m.observed_set
        gains = m.gains()
        cand = np.array([i for i in np.argsort(-gains, kind="stable") if i not in excluded
                         and np.isfinite(gains[i])], dtype=np.int64)
        if len(cand) == 0:
            return None
        ok = affordable(m, cand)
        if not ok.any():
            return None
        return single_visit(m, int(cand[np.argmax(ok)]), self.name)


class GreedyConstrainedStrategy(GreedyStrategy):
    """Greedy, excluding plots next to visited ones (the paper's variant); ends once all is covered."""

    name = "greedy-constrained"
    constrained = True
    coverage_rule = True


class RandomStrategy(Strategy):
    """A random affordable unobserved plot; the floor any method must beat."""

    name = "random"

    def next_episode(self, m: MissionState) -> Episode | None:
        rng = np.random.default_rng([m.config.seed, len(m.observed), 7])
        cand = np.array([i for i in range(m.field.n_plots) if i not in m.observed_set], dtype=np.int64)
        if len(cand) == 0:
            return None
        cand = cand[affordable(m, cand)]
        if len(cand) == 0:
            return None
        return single_visit(m, int(rng.choice(cand)), self.name)


class StaticStrategy(Strategy):
    """A regular sampling lattice, chosen once, flown as a boustrophedon (a good non-adaptive design).

    Among rectangular and staggered lattices of steps 1-8 plots, the one with the most points whose
    tour (plus observations and the way home) fits the budget, capped at ``stop_at`` of the plots.
    """

    name = "static"

    def __init__(self) -> None:
        self.done = False

    def resume(self, events: Sequence[dict[str, Any]]) -> None:
        """The lattice is chosen once: a mission that already flew an episode chose it."""
        if any(e["event"] == "episode" for e in events):
            self.done = True

    def next_episode(self, m: MissionState) -> Episode | None:
        if self.done:
            return None
        self.done = True
        cap = m.field.n_plots if m.config.stop_at is None else int(round(m.config.stop_at * m.field.n_plots))
        best: tuple[int, float, list[int]] | None = None
        for tour in lattice_tours(m.field):
            tour = [p for p in tour if p not in m.observed_set][:cap]
            if not tour:
                continue
            cost = tour_cost(m, tour)
            if cost <= m.budget_left_m + 1e-6 and (best is None or (len(tour), -cost) > (best[0], -best[1])):
                best = (len(tour), cost, tour)
        if best is None:
            return None
        tour = best[2]
        mpm = m.belief.mpm()
        steps = [s for p in tour for s in (Step("goto", p), Step("observe", p))]
        return Episode(steps, tour, {p: int(mpm[p]) for p in tour}, None, self.name,
                       {"lattice_points": len(tour), "tour_m": round(best[1], 1)})


def lattice_tours(field: Field) -> list[list[int]]:
    """Boustrophedon orders of every lattice (steps 1..8, offsets centred, plain and staggered)."""
    tours = []
    for sx in range(1, 9):
        for sy in range(1, 9):
            for stagger in (False, True):
                if stagger and sx < 2:
                    continue
                rows = list(range((field.height - 1) % sy // 2, field.height, sy))
                tour: list[int] = []
                for n, r in enumerate(rows):
                    shift = (sx // 2) if stagger and n % 2 else 0
                    c0 = ((field.width - 1) % sx) // 2 + shift
                    cols = list(range(c0 % sx, field.width, sx))
                    for c in (cols if n % 2 == 0 else cols[::-1]):
                        p = field.index(c, r)
                        if p is not None:
                            tour.append(p)
                if tour:
                    tours.append(tour)
    return tours


def tour_cost(m: MissionState, tour: list[int]) -> float:
    """Energy of flying ``tour`` from the current position, observing each plot, then home."""
    pts = [m.position_xy] + [plot_xy(m.field, p) for p in tour] + [m.home_xy]
    return m.move.tour_cost(pts) + m.obs_cost_m * len(tour)


def nearest_neighbour_cost(m: MissionState, plots: list[int]) -> float:
    """Energy of visiting and observing ``plots`` in nearest-neighbour order, then flying home.

    An upper bound on what an optimal plan needs, so a goal set whose bound fits the budget is sure
    to have a plan.
    """
    pts = m.field.centers[np.array(plots, dtype=np.int64)]
    left = np.ones(len(plots), dtype=bool)
    here = np.array(m.position_xy)
    total = 0.0
    idx = np.array(plots, dtype=np.int64)
    for _ in plots:
        d = m.move.costs_from((float(here[0]), float(here[1])), idx)
        d[~left] = np.inf
        k = int(np.argmin(d))
        total += float(d[k]) + m.obs_cost_m
        left[k] = False
        here = pts[k]
    return total + m.move.cost((float(here[0]), float(here[1])), m.home_xy)


def fitting_goals(m: MissionState, goals: list[int]) -> list[int]:
    """The longest gain-ordered prefix of ``goals`` whose nearest-neighbour tour fits the budget.

    Near the end of the budget a full goal set has no plan, and proving that costs a planner its
    whole time limit; trimming first by a bound keeps every planner call a solvable one.
    """
    if not goals or not math.isfinite(m.budget_left_m):
        return goals
    for k in range(len(goals), 0, -1):
        if nearest_neighbour_cost(m, goals[:k]) <= m.budget_left_m:
            return goals[:k]
    return []


class PlanningStrategy(Strategy):
    """The paper's replanning loop: goals by expected gain, a PDDL plan, replan on deviation.

    Parameters
    ----------
    planner : object
        Anything with ``plan(EpisodeState) -> PlanResult`` (normally :class:`uavmap.planning.Planner`).
    n_goals : int
        Goals per episode (the paper: 5 % of the plots).
    threshold : float
        Replan once the accumulated |observed - expected| class difference since the last plan
        exceeds ``threshold * n_goals``: our reading of the paper's "0.6 N" (see README).
    """

    name = "planning"
    counts_replans = True
    coverage_rule = True
    uses_planner = True

    def __init__(self, planner: Any, n_goals: int, threshold: float) -> None:
        self.planner = planner
        self.n_goals = n_goals
        self.threshold = threshold

    @classmethod
    def build(cls, config: MissionConfig, field: Field, obs_cost_m: float, n_goals: int,
              planner: Any | None = None) -> Strategy:
        """A planning strategy with ``planner``, or a :class:`~uavmap.planning.Planner` the config names.

        With a camera with altitudes (not the paper's ``plot``), the altitude planning strategy
        (:class:`uavmap.mission.camera_strategies.AltitudePlanningStrategy`).
        """
        from uavmap.camera import is_plot_spec

        if not is_plot_spec(config.camera):
            from uavmap.mission.camera_strategies import AltitudePlanningStrategy

            return AltitudePlanningStrategy.build(config, field, obs_cost_m, n_goals, planner)
        if planner is None:
            from uavmap.planning.planner import Planner

            planner = Planner(field, engine=config.planner, movement=config.movement,
                              obs_cost_m=obs_cost_m, timeout_s=config.planner_timeout_s)
        return cls(planner, n_goals, config.threshold)

    def choose_goals(self, m: MissionState) -> list[int]:
        """The n best plots by expected gain, outside observed plots and their neighbours.

        Past coverage (``--use-budget``) the neighbour rule is lifted: any unobserved plot will do.
        """
        from uavmap.gains import best_plots

        gains = m.gains().copy()
        gains[~affordable(m, np.arange(m.field.n_plots))] = -np.inf  # out of reach: not a goal
        if not m.past_coverage:
            goals = [int(g) for g in best_plots(gains, m.field, sorted(m.observed_set), self.n_goals)]
            if goals or not m.config.use_budget:
                return goals
            m.past_coverage = True
        order = [int(i) for i in np.argsort(-gains, kind="stable")
                 if i not in m.observed_set and np.isfinite(gains[i])]
        return order[: self.n_goals]

    def next_episode(self, m: MissionState) -> Episode | None:
        goals = fitting_goals(m, self.choose_goals(m))
        mpm = m.belief.mpm()
        attempts: list[dict[str, Any]] = []
        while goals:
            state = EpisodeState(position=m.position_plot, home=m.field.home, goals=list(goals),
                                 observed=set(m.observed_set), budget_m=m.budget_left_m)
            try:
                res = m.timed("planning", self.planner.plan, state)
            except Exception as e:  # a planner must never kill a mission
                m.fallback(f"planner raised {type(e).__name__}: {e}; flying one greedy step")
                return self.greedy_step(m, attempts)
            attempts.append({"status": res.status, "engine": res.engine, "goals": len(goals),
                             "seconds": round(res.seconds, 4), "message": res.message or ""})
            if res.status == "solved" and res.steps:
                steps = [Step(s.kind, int(s.plot)) for s in res.steps]
                observe = [s.plot for s in steps if s.kind == "observe"]
                return Episode(steps, list(goals), {p: int(mpm[p]) for p in observe},
                               self.threshold * self.n_goals, res.engine,
                               {"cost_m": res.cost_m, "attempts": attempts,
                                "actions": len(res.actions)})
            if res.status == "unsolvable":
                goals = goals[: len(goals) // 2]
                continue
            m.fallback(f"planner {res.engine or 'bridge'} returned {res.status}: "
                       f"{res.message or 'no message'}; flying one greedy step")
            return self.greedy_step(m, attempts)
        return None

    @staticmethod
    def greedy_step(m: MissionState, attempts: list[dict[str, Any]]) -> Episode | None:
        """The fallback when no engine gave a plan: one greedy-constrained step."""
        greedy = GreedyConstrainedStrategy().next_episode(m)
        if greedy is not None:
            greedy.info["attempts"] = attempts
            greedy.source = "greedy-fallback"
            greedy.fallback = True
        return greedy


STRATEGIES: dict[str, type[Strategy]] = {cls.name: cls for cls in (
    PlanningStrategy, GreedyStrategy, GreedyConstrainedStrategy, StaticStrategy, RandomStrategy)}
"""Every strategy, by name: the one list (``--strategy``, the campaign, the tests read it)."""

PLOT_STRATEGIES = tuple(STRATEGIES)
"""The strategies of the paper's one-plot camera (the campaign's default set)."""

from uavmap.mission.camera_strategies import CAMERA_STRATEGIES  # noqa: E402  (they build on the above)

STRATEGIES.update({cls.name: cls for cls in CAMERA_STRATEGIES})


def strategy_class(name: str) -> type[Strategy]:
    """The strategy class of a name.

    Raises
    ------
    InputError
        For a name not in :data:`STRATEGIES`.
    """
    if name not in STRATEGIES:
        raise InputError(f"unknown strategy {name!r} (choose from {', '.join(STRATEGIES)})",
                         field="--strategy")
    return STRATEGIES[name]
