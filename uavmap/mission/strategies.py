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

- ``planning`` (default): budget-aware; before take-off it scores the tour's first plan and the
  sweep's design on maps drawn from the prior (:func:`uavmap.adaptive_sweep.prior_choice`) and flies
  the better of ``planning-tour`` and ``planning-sweep``.
- ``planning-tour``: a tour of observations for the whole budget left, chosen by value per metre with
  hallucinated observations (:mod:`uavmap.goal_choice`), its first goals flown, then planned again.
- ``planning-net-benefit``: each episode an orienteering problem in PDDL (``domain/uav-orienteering.pddl``:
  the tour's next plots and the best others as candidates with rewards, maximise the reward within
  the budget), solved by the ``net-benefit`` engine through unified-planning
  (:mod:`uavmap.mission.net_benefit`).
- ``planning-paper``: the paper's Algorithms 1-2: n goals by expected gain, planned by a PDDL engine,
  abandoned and replanned when observations deviate too much from the expected ones.
- ``planning-sweep``: adaptive lawnmower (:mod:`uavmap.adaptive_sweep`): the static design's tour,
  skipping lattice points the belief has settled and inserting uncertain plots with the metres saved.
- ``greedy``: Peyrard et al. 2013: the unobserved plot of highest expected gain, ignoring distance.
- ``greedy-constrained``: the same, excluding plots next to visited ones (the paper's variant).
- ``static``: the best regular lattice whose whole boustrophedon tour fits the budget, chosen by its
  expected map under the prior (:mod:`uavmap.design`); no adaptation.
- ``random``: a random unobserved plot that can still be reached and returned from.
- ``lawnmower``, ``two-stage``, ``camera-greedy``, ``planning-adaptive`` and ``planning`` with altitude
  choice: for cameras with altitudes (section "cameras with altitudes" below).
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass
from dataclasses import field as dc_field
from typing import TYPE_CHECKING, Any, ClassVar, Protocol

import numpy as np

from uavmap.camera import CameraModel
from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.horizon import goal_horizon, goals_within_time
from uavmap.pddl.episode import EpisodeState
from uavmap.planning.result import PlanResult, Step

if TYPE_CHECKING:
    from uavmap.mission.config import MissionConfig
    from uavmap.mission.state import MissionState
    from uavmap.movement import Movement

__all__ = ["STRATEGIES", "Episode", "EpisodePlanner", "GreedyConstrainedStrategy", "GreedyStrategy",
           "PlanningStrategy", "RandomStrategy", "StaticStrategy", "Step", "Strategy", "strategy_class"]


class EpisodePlanner(Protocol):
    """What the planning strategy needs of a planner (:class:`uavmap.planning.Planner` is one)."""

    def plan(self, state: EpisodeState) -> PlanResult:
        """Plan an episode; never raises for an engine failure (the result says what happened)."""
        ...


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
        Abandon the episode once the accumulated ``|observed - expected|`` exceeds this; ``None`` never.
    source : str
        Who made it (an engine name, ``greedy``, ...), for the journal.
    info : dict
        Anything worth journaling (plan cost, planner seconds, fallbacks).
    fallback : bool
        A stand-in for an episode the strategy could not make (never counted as a replan).
    energy_plan : list of float, optional
        The energy the plan predicts spent after each step, metres from the episode's start: the
        executor replans when what it measures departs from it by more than the mission's
        ``energy_threshold``.
    """

    steps: list[Step]
    goals: list[int]
    expected: dict[int, int]
    replan_after: float | None = None
    source: str = ""
    info: dict[str, Any] = dc_field(default_factory=dict)
    fallback: bool = False
    energy_plan: list[float] | None = None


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
    uses_threshold: ClassVar[bool] = False
    """Whether the replanning threshold means anything to this strategy (the campaign sweeps it)."""
    options: ClassVar[frozenset[str]] = frozenset()
    """The :class:`~uavmap.mission.MissionConfig` keys of planning options (engine, domain, goals per
    episode, horizon, threshold, radius, time limits) this strategy reads; ``uavmap mission`` refuses
    the others, naming the strategies they apply to."""

    @classmethod
    def build(cls, config: MissionConfig, field: Field, obs_cost_m: float, n_goals: int,
              planner: EpisodePlanner | None = None) -> Strategy:
        """The strategy a mission configuration asks for (``planner`` only matters to planning)."""
        return cls()

    @abstractmethod
    def next_episode(self, m: MissionState) -> Episode | None:
        """The next steps to fly, or ``None`` when this strategy has nothing more worth doing."""

    def resume(self, events: Sequence[dict[str, Any]]) -> None:  # noqa: B027 - optional hook
        """Take up what this strategy decided before, from the journal of the mission resumed."""

    def provenance(self) -> dict[str, Any] | None:
        """What planned the flight (engine, domain and its sha256) when a planning problem did."""
        return None


# ---------------------------------------------------------------------------------------- helpers
def affordable(m: MissionState, candidates: np.ndarray) -> np.ndarray:
    """Which candidate plots can be flown to, observed and returned home from within the budget."""
    go = m.move.costs_from(m.position_xy, candidates)
    back = m.move.home_costs(candidates, m.home_xy)
    return go + m.obs_cost_m + back <= m.budget_left_m + 1e-6


def single_visit(m: MissionState, plot: int, source: str, **info: Any) -> Episode:
    """An episode that flies to ``plot`` and observes it."""
    steps = [Step("goto", plot), Step("observe", plot)]
    return Episode(steps, [plot], {plot: int(m.belief.mpm()[plot])}, None, source, dict(info))


# ------------------------------------------------------------------------------------- strategies
class GreedyStrategy(Strategy):
    """Fly to the affordable unobserved plot of highest expected gain (Peyrard et al. 2013)."""

    name = "greedy"
    options = frozenset({"radius_m"})
    constrained: ClassVar[bool] = False
    """Exclude plots next to visited ones (the paper's greedy-constrained)."""

    def next_episode(self, m: MissionState) -> Episode | None:
        gains = m.gains()
        if self.constrained and not m.past_coverage and m.config.use_budget and m.covered.issuperset(
                i for i in range(m.field.n_plots) if np.isfinite(gains[i])):
            m.past_coverage = True  # all covered, budget left: the neighbour rule is lifted
        excluded = m.covered if self.constrained and not m.past_coverage else m.observed_set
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
    """The best regular design for the budget, chosen before take-off and flown whole (no adaptation).

    :func:`uavmap.design.best_design`: among plain, staggered and checkerboard lattices (fractional
    steps, several offsets), those whose whole boustrophedon tour, observations and way home fit the
    budget (and hold at most ``stop_at`` of the plots: a design is never cut short), the one whose
    map is best in expectation over :data:`STATIC_PRIOR_MAPS` maps drawn from the prior.
    """

    name = "static"

    def __init__(self) -> None:
        self.done = False

    def resume(self, events: Sequence[dict[str, Any]]) -> None:
        """The lattice is chosen once: a mission that already flew an episode chose it."""
        if any(e["event"] == "episode" for e in events):
            self.done = True

    def next_episode(self, m: MissionState) -> Episode | None:
        from uavmap.design import cached_best_design

        if self.done:
            return None
        self.done = True
        cap = None if m.config.stop_at is None else int(round(m.config.stop_at * m.field.n_plots))
        d = m.timed("planning", cached_best_design, m.field, m.budget_left_m, m.obs_cost_m,
                    m.move, m.position_xy, m.home_xy, m.observed_set, cap, m.belief.mrf,
                    STATIC_PRIOR_MAPS)
        if d is None:
            return None
        return lattice_episode(m, list(d.plots), self.name, d.describe())


STATIC_PRIOR_MAPS = 12
"""Prior maps the static strategy scores its candidate designs on (0: the design with most plots)."""


def nearest_neighbour_order(m: MissionState, plots: list[int],
                            limit: int | None = None) -> tuple[list[int], float]:
    """``plots`` in nearest-neighbour order from the UAV's position, and that tour's energy.

    The energy counts every leg, every observation and the way home from the last plot. With
    ``limit``, only the first ``limit`` plots of that order (and the energy of their tour).
    """
    pts = m.field.centers[np.array(plots, dtype=np.int64)]
    left = np.ones(len(plots), dtype=bool)
    here = np.array(m.position_xy)
    total = 0.0
    idx = np.array(plots, dtype=np.int64)
    order: list[int] = []
    for _ in plots[:limit]:
        d = m.move.costs_from((float(here[0]), float(here[1])), idx)
        d[~left] = np.inf
        k = int(np.argmin(d))
        total += float(d[k]) + m.obs_cost_m
        left[k] = False
        here = pts[k]
        order.append(int(plots[k]))
    return order, total + m.move.cost((float(here[0]), float(here[1])), m.home_xy)


def nearest_neighbour_cost(m: MissionState, plots: list[int]) -> float:
    """Energy of visiting and observing ``plots`` in nearest-neighbour order, then flying home.

    An upper bound on what an optimal plan needs, so a goal set whose bound fits the budget is sure
    to have a plan.
    """
    return nearest_neighbour_order(m, plots)[1]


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
        Goals per episode (the paper: 5 % of the plots); the most, with a budget horizon.
    threshold : float
        Replan once the accumulated ``|observed - expected|`` class difference since the last plan
        exceeds ``threshold * n_goals``: our reading of the paper's "0.6 N" (see docs/missions.md); with a
        budget horizon N is the episode's own goal count.
    plan_time_s : float, optional
        Planning-time target of the budget horizon (:meth:`horizon`); ``None`` keeps ``n_goals``.
    """

    name = "planning-paper"
    counts_replans = True
    coverage_rule = True
    uses_planner = True
    uses_threshold = True
    options = frozenset({"planner", "n_goals", "horizon", "plan_time_s", "threshold", "radius_m",
                         "planner_timeout_s"})

    def __init__(self, planner: EpisodePlanner, n_goals: int, threshold: float,
                 plan_time_s: float | None = None) -> None:
        self.planner = planner
        self.n_goals = n_goals
        self.threshold = threshold
        self.plan_time_s = plan_time_s
        """Planning-time target of the budget horizon; ``None``: always ``n_goals`` (fixed or paper)."""
        self.pool = n_goals
        """Goals chosen by gain per episode (the budget horizon plans the next few of them)."""

    @classmethod
    def build(cls, config: MissionConfig, field: Field, obs_cost_m: float, n_goals: int,
              planner: EpisodePlanner | None = None) -> Strategy:
        """A planning strategy with ``planner``, or a :class:`~uavmap.planning.Planner` the config names.

        With a camera with altitudes (not the paper's ``plot``), the altitude planning strategy
        (:class:`AltitudePlanningStrategy`).
        """
        from uavmap.camera import is_plot_spec

        if not is_plot_spec(config.camera):
            return AltitudePlanningStrategy.build(config, field, obs_cost_m, n_goals, planner)
        if planner is None:
            from uavmap.planning.planner import Planner

            planner = Planner(field, engine=config.planner or "siw", movement=config.movement_model(field),
                              obs_cost_m=obs_cost_m, timeout_s=config.planner_timeout_s)
        if config.n_goals is not None or config.horizon != "budget":
            return cls(planner, n_goals, config.threshold)
        from uavmap.gains import default_n

        made = cls(planner, goals_within_time(config.plan_time_s), config.threshold, config.plan_time_s)
        made.pool = default_n(field.n_plots)
        return made

    def horizon(self, m: MissionState) -> int:
        """How many goals next: ``n_goals``, or the budget horizon (:func:`~uavmap.horizon.goal_horizon`).

        The budget horizon counts the observations the budget left affords after the way home, at the
        mission's mean flight per observation so far (the gain radius before the first one), capped
        by the planning-time target.
        """
        if self.plan_time_s is None:
            return self.n_goals
        n_obs = len(m.observed)
        leg = (max(0.0, m.energy_m - n_obs * m.obs_cost_m) / n_obs) if n_obs else m.config.radius_m
        spare = m.budget_left_m - m.move.cost(m.position_xy, m.home_xy)
        return min(self.n_goals, goal_horizon(spare, m.obs_cost_m, leg, self.plan_time_s))

    def choose_goals(self, m: MissionState) -> list[int]:
        """The n best plots by expected gain, outside observed plots and their neighbours.

        Past coverage (``--use-budget``) the neighbour rule is lifted: any unobserved plot will do.
        """
        from uavmap.gains import best_plots

        gains = m.gains().copy()
        gains[~affordable(m, np.arange(m.field.n_plots))] = -np.inf  # out of reach: not a goal
        n = self.n_goals if self.plan_time_s is None else self.pool
        if not m.past_coverage:
            goals = [int(g) for g in best_plots(gains, m.field, sorted(m.observed_set), n,
                                                cover=m.config.knobs.gains.cover)]
            if goals or not m.config.use_budget:
                return self.receding(m, goals)
            m.past_coverage = True
        order = [int(i) for i in np.argsort(-gains, kind="stable")
                 if i not in m.observed_set and np.isfinite(gains[i])]
        return self.receding(m, order[:n])

    def receding(self, m: MissionState, goals: list[int]) -> list[int]:
        """The goals of this episode: all of ``goals`` (fixed n), or the budget horizon's next ones.

        With a budget horizon, ``goals`` is the pool chosen by gain and the episode plans the first
        :meth:`horizon` of them in nearest-neighbour order from the UAV (then re-sorted highest gain
        first, the order the planner drops goals in): the next few plots of a dense pool, planned
        well, and replanned once flown.
        """
        k = self.horizon(m)
        if self.plan_time_s is None or len(goals) <= k:
            return goals
        rank = {g: r for r, g in enumerate(goals)}
        return sorted(nearest_neighbour_order(m, goals, k)[0], key=rank.__getitem__)

    def next_episode(self, m: MissionState) -> Episode | None:
        goals = fitting_goals(m, self.choose_goals(m))
        per_episode = self.n_goals if self.plan_time_s is None else max(1, len(goals))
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
                               self.threshold * per_episode, res.engine,
                               {"cost_m": res.cost_m, "attempts": attempts,
                                "actions": len(res.actions)})
            if res.status == "unsolvable":
                goals = goals[: len(goals) // 2]
                continue
            if res.status == "solved" and not res.steps:
                # every goal already holds (each is covered): past coverage the paper's planner has
                # nothing to plan, a normal end of its method, not a failure: one greedy step
                step = self.greedy_step(m, attempts)
                if step is not None:
                    step.source = "greedy-covered"
                return step
            m.fallback(f"planner {res.engine or 'bridge'} returned {res.status}: "
                       f"{res.message or 'no message'}; flying one greedy step")
            return self.greedy_step(m, attempts)
        return None

    @staticmethod
    def greedy_step(m: MissionState, attempts: list[dict[str, Any]]) -> Episode | None:
        """One greedy-constrained step: the fallback when no engine gave a plan, and the step past
        coverage (never counted as a replan)."""
        greedy = GreedyConstrainedStrategy().next_episode(m)
        if greedy is not None:
            greedy.info["attempts"] = attempts
            greedy.source = "greedy-fallback"
            greedy.fallback = True
        return greedy




# --------------------------------------------------------------------- cameras with altitudes
# Strategies for a camera with altitudes: where *and how high* to take the next picture.
#
# A picture over a plot from level ``l`` covers the camera's footprint there and reads each covered plot
# through the level's confusion matrix (:mod:`uavmap.camera`); climbing and descending cost the
# camera's ``climb_cost`` / ``descend_cost`` metres of flight per metre. All strategies here fly at
# equal budget with the same home reserve as the others.
#
# - ``lawnmower``: a static boustrophedon at one level (``--level``, default the highest), its picture
#   centres spaced one footprint apart so the pictures tile the field (overlapping at the far edges);
#   one pass (a second one from the same level would read every plot the same again).
# - ``two-stage``: a survey lawnmower at the lowest level whose one pass fits in half the budget, then
#   pictures from the lowest level where the map is most uncertain (summed uncertainty of the
#   footprint per metre of travel, picture and descent), nearest-first by that ratio.
# - ``camera-greedy``: adaptive: each step the affordable (plot, level) picture of highest expected
#   quality gain (:func:`uavmap.pictures.picture_gains`) per metre of travel, picture and climb.
# - ``planning`` with a camera with altitudes (:class:`AltitudePlanningStrategy`): first the lawnmower
#   pass of the lowest level that fits the budget, then a few such pictures per episode, ordered with
#   their climbs by a PDDL planner (``domain/uav-altitude.pddl``), replanned on deviation;
#   ``planning-adaptive`` is the same without the pass.

MAX_PASSES = 1
"""Passes of the lawnmower (a second pass from the same level reads every plot the same again)."""

SURVEY_SHARE = 0.5
"""Share of the budget the two-stage survey may take."""


def tile_centres(n: int, r: int) -> list[int]:
    """Centres along one axis of ``n`` cells so that blocks of half-size ``r`` tile it (last clipped in).

    >>> tile_centres(25, 1), tile_centres(17, 5), tile_centres(3, 4)
    ([1, 4, 7, 10, 13, 16, 19, 22, 23], [5, 11], [1])
    """
    if 2 * r + 1 >= n:
        return [n // 2]
    out = list(range(r, n, 2 * r + 1))
    if out[-1] + r < n - 1:
        out.append(n - 1 - r)
    return [min(c, n - 1 - r) for c in out]


def lawnmower_tour(field: Field, camera: CameraModel, level: int, home: int | None = None) -> list[int]:
    """Picture centres of a boustrophedon at ``level`` covering the field, starting near ``home``."""
    rx, ry = camera.block(field, level)
    cols, rows = tile_centres(field.width, rx), tile_centres(field.height, ry)
    home = field.home if home is None else home
    if field.rows[home] > field.height / 2:
        rows = rows[::-1]
    flip = field.cols[home] > field.width / 2
    tour: list[int] = []
    for n, r in enumerate(rows):
        line = cols if (n % 2 == 0) != flip else cols[::-1]
        for c in line:
            p = field.index(c, r)
            if p is None:  # a masked field: the nearest plot of that row, if any
                row_plots = np.flatnonzero(field.rows == r)
                if not len(row_plots):
                    continue
                p = int(row_plots[np.argmin(np.abs(field.cols[row_plots] - c))])
            if not tour or tour[-1] != p:
                tour.append(int(p))
    return tour


def picture_steps(tour: list[int], level: int) -> list[Step]:
    """Fly to each centre and take a picture from ``level``."""
    return [s for p in tour for s in (Step("goto", p), Step("observe", p, level))]


def affordable_pictures(m: MissionState, plots: np.ndarray, level: int) -> tuple[np.ndarray, np.ndarray]:
    """Cost of a picture over each plot from ``level`` (travel + picture + climb) and whether it fits."""
    go = m.move.costs_from(m.position_xy, plots)
    back = m.move.home_costs(plots, m.home_xy)
    cost = go + m.obs_cost_m + m.level_cost(level)
    return cost, cost + back <= m.budget_left_m + 1e-6


def one_picture(m: MissionState, plot: int, level: int, source: str, **info: Any) -> Episode:
    """An episode that flies to ``plot`` and takes one picture from ``level``."""
    return Episode(picture_steps([plot], level), [plot], {plot: int(m.belief.mpm()[plot])}, None, source,
                   dict(info, level=level))


class LawnmowerStrategy(Strategy):
    """Static coverage at one altitude, repeated while the budget lasts."""

    name: ClassVar[str] = "lawnmower"

    def __init__(self, level: int | None = None) -> None:
        self.level = level
        self.passes = 0

    @classmethod
    def build(cls, config: MissionConfig, field: Field, obs_cost_m: float, n_goals: int,
              planner: Any | None = None) -> Strategy:
        return cls(config.level)

    def resume(self, events: Any) -> None:
        self.passes = sum(1 for e in events if e["event"] == "episode")

    def next_episode(self, m: MissionState) -> Episode | None:
        if self.passes >= MAX_PASSES:
            return None
        level = m.camera.n_levels - 1 if self.level is None else self.level
        tour = lawnmower_tour(m.field, m.camera, level)
        if self.passes % 2:
            tour = tour[::-1]
        self.passes += 1
        mpm = m.belief.mpm()
        return Episode(picture_steps(tour, level), tour, {p: int(mpm[p]) for p in tour}, None, self.name,
                       {"level": level, "pass": self.passes, "pictures": len(tour)})


def tour_energy(m: MissionState, tour: list[int], level: int) -> float:
    """Energy of flying ``tour`` from here with a picture from ``level`` at each centre, then home."""
    from uavmap.movement import plot_xy

    pts = [m.position_xy] + [plot_xy(m.field, p) for p in tour] + [m.home_xy]
    return m.move.tour_cost(pts) + m.obs_cost_m * len(tour) + m.level_cost(level)


class TwoStageStrategy(Strategy):
    """A high survey, then low pictures where the map is most uncertain."""

    name: ClassVar[str] = "two-stage"

    def __init__(self) -> None:
        self.surveyed = False
        self.npass = 0

    def resume(self, events: Any) -> None:
        self.surveyed = any(e["event"] == "episode" for e in events)

    def survey_level(self, m: MissionState) -> int:
        """The lowest level whose one lawnmower pass fits in :data:`SURVEY_SHARE` of the budget."""
        for lv in range(m.camera.n_levels):
            if tour_energy(m, lawnmower_tour(m.field, m.camera, lv), lv) <= SURVEY_SHARE * m.budget_left_m:
                return lv
        return m.camera.n_levels - 1

    def next_episode(self, m: MissionState) -> Episode | None:
        if not self.surveyed:
            self.surveyed = True
            level = self.survey_level(m)
            tour = lawnmower_tour(m.field, m.camera, level)
            mpm = m.belief.mpm()
            return Episode(picture_steps(tour, level), tour, {p: int(mpm[p]) for p in tour}, None,
                           self.name, {"stage": "survey", "level": level})
        plots = np.arange(m.field.n_plots)
        cost, ok = affordable_pictures(m, plots, 0)
        if not ok.any():
            return None
        unc = m.belief.uncertainty()
        fp_unc = np.array([unc[m.camera.footprint(m.field, int(p), 0)].sum() for p in plots])
        score = np.where(ok, fp_unc / np.maximum(cost, 1e-9), -np.inf)
        best = int(np.argmax(score))
        return one_picture(m, best, 0, self.name, stage="detail")


class CameraGreedyStrategy(Strategy):
    """Each step, the affordable picture of highest expected quality gain per metre."""

    name: ClassVar[str] = "camera-greedy"

    def next_episode(self, m: MissionState) -> Episode | None:
        gains = m.picture_gains()
        plots = np.arange(m.field.n_plots)
        best: tuple[float, int, int] | None = None
        for lv in range(m.camera.n_levels):
            cost, ok = affordable_pictures(m, plots, lv)
            score = np.where(ok, gains[lv] / np.maximum(cost, 1e-9), -np.inf)
            p = int(np.argmax(score))
            if np.isfinite(score[p]) and gains[lv, p] > 1e-9 and (best is None or score[p] > best[0]):
                best = (float(score[p]), p, lv)
        if best is None:
            return None
        return one_picture(m, best[1], best[2], self.name, gain=round(float(gains[best[2], best[1]]), 4))


CAMERA_GOALS = 8
"""Pictures per planning episode (at most; fewer when their footprints would overlap or the budget ends)."""


def choose_pictures(m: MissionState, n: int) -> list[tuple[int, int]]:
    """Up to ``n`` pictures ``(plot, level)`` for an episode, chosen greedily by gain per metre.

    From where the UAV is, repeatedly the picture of highest expected quality gain per metre of
    travel (from the previous choice), picture and climb, whose footprint does not overlap one
    already chosen from the same level, and whose chain so far still leaves the way home.
    """
    return pick_pictures(m.picture_gains(), m.field, m.camera, m.move, m.position_xy, m.level, m.home_xy,
                         m.budget_left_m, m.obs_cost_m, n)


def pick_pictures(gains: np.ndarray, field: Field, camera: CameraModel, move: Movement,
                  start_xy: tuple[float, float], level: int, home_xy: tuple[float, float],
                  budget_m: float, obs_cost_m: float, n: int) -> list[tuple[int, int]]:
    """:func:`choose_pictures` from explicit parts: ``(levels, N)`` gains, where the UAV is, the budget.

    Parameters
    ----------
    gains : numpy.ndarray
        Expected gain of a picture over each plot from each level.
    field, camera, move : Field, CameraModel, Movement
        Where, with what and how the UAV flies.
    start_xy, level, home_xy : tuple, int, tuple
        Where and how high the UAV is, and where it must get back to.
    budget_m, obs_cost_m : float
        Metres left (the way home included) and one picture's cost.
    n : int
        Pictures at most.
    """
    plots = np.arange(field.n_plots)
    blocks = [camera.block(field, lv) for lv in range(camera.n_levels)]
    chosen: list[tuple[int, int]] = []
    pos, lvl, spent = start_xy, level, 0.0
    back_all = move.home_costs(plots, home_xy)
    for _ in range(n):
        go = move.costs_from(pos, plots)
        best: tuple[float, int, int, float] | None = None
        for lv in range(camera.n_levels):
            cost = go + obs_cost_m + camera.altitude_cost(lvl, lv)
            ok = spent + cost + back_all <= budget_m + 1e-6
            rx, ry = blocks[lv]
            for c, cl in chosen:
                if cl == lv:
                    apart_x = np.abs(field.cols - field.cols[c]) > 2 * rx
                    ok &= apart_x | (np.abs(field.rows - field.rows[c]) > 2 * ry)
            score = np.where(ok & (gains[lv] > 1e-9), gains[lv] / np.maximum(cost, 1e-9), -np.inf)
            p = int(np.argmax(score))
            if np.isfinite(score[p]) and (best is None or score[p] > best[0]):
                best = (float(score[p]), p, lv, float(cost[p]))
        if best is None:
            break
        _, p, lv, cost_p = best
        chosen.append((p, lv))
        pos, lvl, spent = (float(field.centers[p][0]), float(field.centers[p][1])), lv, spent + cost_p
    return chosen


def covering_level(m: MissionState) -> int | None:
    """The lowest level whose one lawnmower pass (from here, then home) fits the budget left, if any."""
    for lv in range(m.camera.n_levels):
        if tour_energy(m, lawnmower_tour(m.field, m.camera, lv), lv) <= m.budget_left_m:
            return lv
    return None


class AltitudePlanningStrategy(Strategy):
    """The paper's replanning loop with altitude, after a covering pass: a hybrid of coverage and adaptivity.

    The first episode is the lawnmower pass of the lowest level that fits the budget
    (:func:`covering_level`; none if no pass fits): the strongest static design the budget affords,
    flown with the lawnmower's tiling, which travels about 40 % less per picture than pictures chosen
    one by one. Then, for the budget left, goals are :func:`choose_pictures` (expected gain per
    metre, knowing what the pass read); the plan (``domain/uav-altitude.pddl``, our SIW by default)
    orders them and the climbs between them under the budget and home reserve; an episode is
    abandoned once the centre plots' readings deviate from the expected classes by more than
    ``threshold`` per picture in total. ``survey=False`` skips the pass (the planner of before:
    adaptive from the first picture, the ``planning-adaptive`` strategy).
    """

    name: ClassVar[str] = "planning"
    counts_replans = True
    uses_planner = True
    options = frozenset({"planner", "n_goals", "threshold", "radius_m", "planner_timeout_s"})
    survey: ClassVar[bool] = True
    """Whether the mission starts with the covering pass."""

    def __init__(self, planner: Any, n_goals: int, threshold: float) -> None:
        self.planner = planner
        self.n_goals = n_goals
        self.threshold = threshold
        self.surveyed = not self.survey

    @classmethod
    def build(cls, config: MissionConfig, field: Field, obs_cost_m: float, n_goals: int,
              planner: Any | None = None) -> Strategy:
        if planner is None:
            from uavmap.camera import load_camera
            from uavmap.planning.altitude import AltitudePlanner

            planner = AltitudePlanner(field, load_camera(config.camera), engine=config.planner or "siw",
                                      movement=config.movement_model(field), obs_cost_m=obs_cost_m,
                                      timeout_s=config.planner_timeout_s)
        return cls(planner, config.n_goals or CAMERA_GOALS, config.threshold)

    def resume(self, events: Sequence[dict[str, Any]]) -> None:
        """A mission that flew an episode has flown its covering pass (if it was to fly one)."""
        self.surveyed = self.surveyed or any(e["event"] == "episode" for e in events)

    def next_episode(self, m: MissionState) -> Episode | None:
        from uavmap.pddl.altitude import AltitudeEpisode

        if not self.surveyed:
            self.surveyed = True
            level = covering_level(m)
            if level is not None:
                tour = lawnmower_tour(m.field, m.camera, level)
                mpm = m.belief.mpm()
                return Episode(picture_steps(tour, level), tour, {p: int(mpm[p]) for p in tour}, None,
                               "survey", {"stage": "survey", "level": level, "pictures": len(tour)})
        goals = choose_pictures(m, self.n_goals)
        if not goals:
            return None
        mpm = m.belief.mpm()
        state = AltitudeEpisode(m.position_plot, m.level, m.field.home, goals, m.budget_left_m)
        res = m.timed("planning", self.planner.plan, state)
        info = {"status": res.status, "engine": res.engine, "seconds": round(res.seconds, 4),
                "pictures": [[p, lv] for p, lv in goals]}
        if res.status == "solved" and res.steps:
            observe = [s.plot for s in res.steps if s.kind == "observe"]
            return Episode(res.steps, [p for p, _ in goals], {p: int(mpm[p]) for p in observe},
                           self.threshold * len(goals), res.engine, dict(info, cost_m=res.cost_m))
        # the pictures in the order they were chosen: that chain fits the budget and the way home
        m.fallback(f"altitude planner {res.engine} returned {res.status}: {res.message or 'no message'}; "
                   "flying the pictures in the order chosen")
        steps = [s for p, lv in goals for s in picture_steps([p], lv)]
        ep = Episode(steps, [p for p, _ in goals], {p: int(mpm[p]) for p, _ in goals},
                     self.threshold * len(goals), "chain-fallback", info)
        ep.fallback = True
        return ep


class AdaptiveAltitudePlanningStrategy(AltitudePlanningStrategy):
    """:class:`AltitudePlanningStrategy` without the covering pass: adaptive from the first picture."""

    name: ClassVar[str] = "planning-adaptive"
    survey: ClassVar[bool] = False


TOUR_HORIZON = 5
"""Goals the budget-aware planning strategy flies from each tour before planning again."""

TOUR_VALUE = "uncertainty"
"""Default value of a plot for the budget-aware tour."""

TOUR_VALUES = ("uncertainty", "spread", "mean", "gain")


class BudgetTourStrategy(Strategy):
    """Budget-aware tour (``planning-tour``): plan a tour for the whole budget left, fly its first goals,
    plan again.

    Each episode :func:`uavmap.goal_choice.plan_tour` chooses and orders observations for everything
    left (value per metre of detour, goals spread by hallucinated observations, the way home
    reserved); the first ``horizon`` are flown, then the tour is planned again from the new belief: a
    receding horizon over the whole budget. See :mod:`uavmap.goal_choice`.

    Parameters
    ----------
    horizon : int
        Goals flown from each plan before planning again.
    value : {"uncertainty", "spread", "mean", "gain"}
        Value of observing a plot: the uncertainty it removes around it (``spread``: also discounted
        near chosen goals), the expected gain (the clampings of Eq. 4 weighted by the plot's
        marginal) or Eq. 4 itself; the last two are spread by the discount kernel.
    travel_weight : float
        Weight of the detour against the observation cost in the value-per-metre ratio.
    seed_share : float
        Share of the budget first flown as the best static design (a coarse lattice), 0 for none.
    """

    name = "planning-tour"
    counts_replans = True
    coverage_rule = True

    def __init__(self, horizon: int = TOUR_HORIZON, value: str = TOUR_VALUE, travel_weight: float = 1.0,
                 seed_share: float = 0.0) -> None:
        if value not in TOUR_VALUES:
            raise InputError(f"unknown tour value {value!r} (known: {', '.join(TOUR_VALUES)})", field="value")
        self.horizon = max(1, int(horizon))
        self.value = value
        self.travel_weight = float(travel_weight)
        self.seed_share = float(seed_share)
        self.seeded = False
        self._kernel: Any = None
        self._kernel_t: Any = None
        self._tracker: Any = None

    @classmethod
    def build(cls, config: MissionConfig, field: Field, obs_cost_m: float, n_goals: int,
              planner: EpisodePlanner | None = None) -> Strategy:
        """The budget-aware tour; with a camera with altitudes, :class:`AltitudePlanningStrategy`."""
        from uavmap.camera import is_plot_spec

        if not is_plot_spec(config.camera):
            return AltitudePlanningStrategy.build(config, field, obs_cost_m, n_goals, planner)
        return super().build(config, field, obs_cost_m, n_goals, planner)

    def resume(self, events: Sequence[dict[str, Any]]) -> None:
        """A mission that already flew an episode has flown its seed design."""
        if any(e["event"] == "episode" for e in events):
            self.seeded = True

    def kernels(self, m: MissionState) -> tuple[Any, Any]:
        """The influence and discount kernels of the mission's model (those the value needs), built once."""
        if self._kernel is None:
            from uavmap.goal_choice import discount_kernel, influence_kernel

            mrf = m.belief.mrf
            spread = self.value in ("uncertainty", "spread")
            infl = m.timed("gains", influence_kernel, mrf).matrix() if spread else None
            disc = m.timed("gains", discount_kernel, mrf).matrix() if self.value != "uncertainty" else None
            self._kernel = (infl, disc)
        return self._kernel

    def values(self, m: MissionState) -> Any:
        """What observing each plot is worth now (a value model for ``uncertainty``)."""
        from uavmap.goal_choice import DENSE_MAX, Uncertainty

        infl, disc = self.kernels(m)
        if self.value in ("uncertainty", "spread"):
            u = 1.0 - m.belief.marginals.max(axis=1)
            u[sorted(m.observed_set)] = 0.0
            if self._kernel_t is None and infl.shape[0] > DENSE_MAX:
                self._kernel_t = infl.T.tocsr()  # large fields update values locally (built once)
            return Uncertainty(u, infl, disc, self._kernel_t)
        if self.value == "gain":
            return m.gains()
        if self._tracker is None:
            from uavmap.gains import GainTracker

            self._tracker = m.timed("gains", GainTracker, m.belief, m.config.radius_m, kind="mean")
        else:
            m.timed("gains", self._tracker.update)
        # a plot's own observation always fixes its class (1 - max marginal >= 0); LBP can make the
        # neighbours' expected change negative, an approximation error (exactly, it is >= 0)
        return np.maximum(self._tracker.gains, 1.0 - m.belief.marginals.max(axis=1))

    def next_episode(self, m: MissionState) -> Episode | None:
        from uavmap.goal_choice import plan_tour

        if not self.seeded:
            self.seeded = True
            if self.seed_share > 0:
                return self.seed(m)
        whole = self.whole_field(m)
        if whole is not None:
            return whole
        values = self.values(m)
        tour = m.timed("planning", plan_tour, m.field, values, self.kernels(m)[1], m.position_xy, m.home_xy,
                       m.budget_left_m, m.obs_cost_m, m.move, m.observed_set,
                       travel_weight=self.travel_weight)
        if not tour.plots:
            return None
        goals = tour.plots[: self.horizon]
        return lattice_episode(m, goals, self.name, {"tour_goals": len(tour.plots),
                                                     "tour_m": round(tour.cost_m, 1)})

    @staticmethod
    def whole_field(m: MissionState) -> Episode | None:
        """A sweep of every plot left when one fits the budget: nothing adaptive can do better."""
        from uavmap.design import sweep_left

        d = m.timed("planning", sweep_left, m.field, m.budget_left_m, m.obs_cost_m, m.move,
                    m.position_xy, m.home_xy, m.observed_set)
        if d is None:
            return None
        return lattice_episode(m, list(d.plots), "sweep", {"sweep": d.describe()})

    def seed(self, m: MissionState) -> Episode | None:
        """The first episode: the best static design for ``seed_share`` of the budget."""
        from uavmap.design import best_design

        d = m.timed("planning", best_design, m.field, self.seed_share * m.budget_left_m, m.obs_cost_m,
                    m.move, m.position_xy, m.home_xy, m.observed_set)
        if d is None:
            return None
        return lattice_episode(m, list(d.plots), self.name, {"seed": d.describe()})


class AdaptiveSweepStrategy(BudgetTourStrategy):
    """Adaptive lawnmower: the static design's order, skipping settled points, inserting uncertain ones.

    One observation per episode, decided by :func:`uavmap.adaptive_sweep.next_decision` from the
    current belief; the remaining lattice tour and the way home always stay affordable. Once the
    design is flown, what is left of the budget goes to the budget-aware tour (``planning-tour``, the
    parent class).

    Parameters
    ----------
    skip_conf : float
        Max-marginal at which a lattice point is skipped.
    reserve : float
        Share of the budget kept out of the initial design for insertions.
    """

    name = "planning-sweep"

    def __init__(self, skip_conf: float | None = None, reserve: float | None = None) -> None:
        from uavmap.adaptive_sweep import RESERVE, SKIP_CONF

        super().__init__()
        self.skip_conf = SKIP_CONF if skip_conf is None else float(skip_conf)
        self.reserve = RESERVE if reserve is None else float(reserve)
        self.plan: Any = None

    def resume(self, events: Sequence[dict[str, Any]]) -> None:
        """A resumed mission re-derives its design from the plots observed (see :meth:`next_episode`)."""

    def next_episode(self, m: MissionState) -> Episode | None:
        from uavmap.adaptive_sweep import SweepPlan, next_decision
        from uavmap.design import cached_best_design

        if self.plan is None:
            cap = None if m.config.stop_at is None else int(round(m.config.stop_at * m.field.n_plots))
            d = m.timed("planning", cached_best_design, m.field, (1.0 - self.reserve) * m.budget_left_m,
                        m.obs_cost_m, m.move, m.position_xy, m.home_xy, m.observed_set, cap,
                        m.belief.mrf, STATIC_PRIOR_MAPS)
            self.plan = SweepPlan([] if d is None else list(d.plots))
            self.seeded = True
            whole = self.whole_field(m)
            if whole is not None:
                self.plan.queue = []
                return whole
        if self.plan.queue:
            infl = self.kernels(m)[0]
            u = 1.0 - m.belief.marginals.max(axis=1)
            u[sorted(m.observed_set)] = 0.0
            values = np.asarray(infl @ u, dtype=float)
            values[sorted(m.observed_set)] = 0.0
            p = m.timed("planning", next_decision, self.plan, m.belief.marginals, values, m.observed_set,
                        m.move, m.field.centers, m.position_xy, m.home_xy, m.budget_left_m, m.obs_cost_m,
                        self.skip_conf)
            if p is not None:
                return lattice_episode(m, [p], self.name, {"skipped": self.plan.skipped,
                                                           "inserted": self.plan.inserted})
        return super().next_episode(m)


class ChoosingStrategy(AdaptiveSweepStrategy):
    """``planning-choice`` (the default until the PDDL road, :mod:`uavmap.mission.coverage`): chooses,
    before take-off, between the budget-aware tour and the adaptive sweep.

    :func:`uavmap.adaptive_sweep.prior_choice` scores the tour's first plan and the sweep's static
    design as static plans on maps drawn from the prior (never the mission's field) and flies the
    strategy whose plan scores higher: the tour where the budget buys many cheap observations (the
    paper cost model), the sweep where observations are dear and a lattice's travel wins (hover).
    The choice and both scores are journaled in the first episode.
    """

    name = "planning-choice"

    def __init__(self) -> None:
        super().__init__()
        self.choice: str | None = None

    def resume(self, events: Sequence[dict[str, Any]]) -> None:
        """Take up the choice journaled in the first episode."""
        for e in events:
            if e["event"] == "episode" and "choice" in e.get("info", {}):
                self.choice = str(e["info"]["choice"])
                self.seeded = True
                return

    def next_episode(self, m: MissionState) -> Episode | None:
        from uavmap.adaptive_sweep import cached_prior_choice
        from uavmap.design import cached_best_design

        info: dict[str, Any] = {}
        if self.choice is None:
            cap = None if m.config.stop_at is None else int(round(m.config.stop_at * m.field.n_plots))
            d = m.timed("planning", cached_best_design, m.field, m.budget_left_m, m.obs_cost_m,
                        m.move, m.position_xy, m.home_xy, m.observed_set, cap, m.belief.mrf,
                        STATIC_PRIOR_MAPS)
            if d is None:
                self.choice = "tour"
            else:
                self.choice, t, s = m.timed("planning", cached_prior_choice, m.field, m.belief.mrf,
                                            list(d.plots), m.budget_left_m, m.obs_cost_m, m.move,
                                            m.position_xy, m.home_xy, STATIC_PRIOR_MAPS)
                info = {"choice": self.choice, "tour_score": t, "design_score": s}
        ep = BudgetTourStrategy.next_episode(self, m) if self.choice == "tour" else super().next_episode(m)
        if ep is not None and info:
            ep.info = {**ep.info, **info}
        return ep


def lattice_episode(m: MissionState, plots: list[int], source: str, info: dict[str, Any]) -> Episode:
    """An episode that visits and observes ``plots`` in order (expected classes: the MPM now)."""
    mpm = m.belief.mpm()
    steps = [s for p in plots for s in (Step("goto", p), Step("observe", p))]
    return Episode(steps, list(plots), {p: int(mpm[p]) for p in plots}, None, source, info)



PLOT_STRATEGIES = ("planning", "planning-choice", "planning-tour", "planning-sweep", "planning-paper",
                   "greedy",
                   "greedy-constrained", "static", "random")
"""The strategies of the paper's one-plot camera (the campaign's default set)."""

STRATEGIES: dict[str, type[Strategy]] = {cls.name: cls for cls in (
    BudgetTourStrategy, AdaptiveSweepStrategy, ChoosingStrategy, PlanningStrategy,
    GreedyStrategy,
    GreedyConstrainedStrategy, StaticStrategy, RandomStrategy, LawnmowerStrategy, TwoStageStrategy,
    CameraGreedyStrategy, AdaptiveAltitudePlanningStrategy)}
"""Every strategy, by name: the one list (``--strategy``, the campaign, the tests read it).

Strategies defined in modules of their own add themselves with :func:`register` (importing
:mod:`uavmap.mission` imports them, so the list is whole before anyone reads it)."""


def strategy_options(config: MissionConfig) -> frozenset[str]:
    """The planning options the strategy a configuration names reads (with a camera with altitudes,
    ``planning`` is :class:`AltitudePlanningStrategy`)."""
    from uavmap.camera import is_plot_spec

    cls = strategy_class(config.strategy)
    if config.strategy == "planning" and not is_plot_spec(config.camera):
        return AltitudePlanningStrategy.options
    return cls.options


def register(cls: type[Strategy]) -> type[Strategy]:
    """Add a strategy class to :data:`STRATEGIES` under its ``name`` (a class decorator)."""
    STRATEGIES[cls.name] = cls
    return cls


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
