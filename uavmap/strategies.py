"""Mission strategies: who decides where to sample next.

Every strategy answers one question, :meth:`Strategy.next_episode`: given the mission so far, which
steps (``goto``/``observe``) to fly next, with the class each observation is expected to show. The
executor in :mod:`uavmap.mission` flies them the same way whatever the strategy, so the campaign
compares them on equal terms (same budget, same home reserve, same cost model).

- ``planning``: the paper's Algorithms 1-2: n goals by expected gain, planned by a PDDL engine,
  abandoned and replanned when observations deviate too much from the expected ones.
- ``greedy``: Peyrard et al. 2013: the unobserved plot of highest expected gain, ignoring distance.
- ``greedy-constrained``: the same, excluding plots next to visited ones (the paper's variant).
- ``static``: the densest regular lattice whose boustrophedon tour fits the budget; no adaptation.
- ``random``: a random unobserved plot that can still be reached and returned from.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from dataclasses import field as dc_field
from typing import TYPE_CHECKING, Any

import numpy as np

from uavmap.field import Field

if TYPE_CHECKING:
    from uavmap.mission import MissionState

STRATEGIES = ("planning", "greedy", "greedy-constrained", "static", "random")


@dataclass(frozen=True)
class Step:
    """One thing to do: fly to a plot's centre, or observe the plot under the vehicle."""

    kind: str
    plot: int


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
    """

    steps: list[Step]
    goals: list[int]
    expected: dict[int, int]
    replan_after: float | None = None
    source: str = ""
    info: dict[str, Any] = dc_field(default_factory=dict)


class Strategy(ABC):
    """A way of choosing samples; one instance lives for one mission."""

    name = "strategy"

    @abstractmethod
    def next_episode(self, m: MissionState) -> Episode | None:
        """The next steps to fly, or ``None`` when this strategy has nothing more worth doing."""


# ---------------------------------------------------------------------------------------- helpers
def plot_xy(field: Field, plot: int) -> tuple[float, float]:
    """Centre of a plot as a plain ``(x, y)`` pair of floats."""
    x, y = field.centers[plot]
    return float(x), float(y)


def travel_path(field: Field, movement: str, a_xy: tuple[float, float], b: int) -> list[tuple[float, float]]:
    """Waypoints from point ``a_xy`` to plot ``b``: straight (``direct``) or an L along the grid."""
    bx, by = plot_xy(field, b)
    if movement == "grid" and not (math.isclose(a_xy[0], bx) or math.isclose(a_xy[1], by)):
        return [(bx, a_xy[1]), (bx, by)]
    return [(bx, by)]


def travel_cost(field: Field, movement: str, a_xy: tuple[float, float], b_xy: tuple[float, float]) -> float:
    """Metres to fly between two points under the movement model."""
    dx, dy = abs(a_xy[0] - b_xy[0]), abs(a_xy[1] - b_xy[1])
    return dx + dy if movement == "grid" else math.hypot(dx, dy)


def affordable(m: MissionState, candidates: np.ndarray) -> np.ndarray:
    """Which candidate plots can be flown to, observed and returned home from within the budget."""
    c = m.field.centers[candidates]
    px, py = m.position_xy
    hx, hy = m.home_xy
    if m.config.movement == "grid":
        go = np.abs(c[:, 0] - px) + np.abs(c[:, 1] - py)
        back = np.abs(c[:, 0] - hx) + np.abs(c[:, 1] - hy)
    else:
        go = np.hypot(c[:, 0] - px, c[:, 1] - py)
        back = np.hypot(c[:, 0] - hx, c[:, 1] - hy)
    return go + m.obs_cost_m + back <= m.budget_left_m + 1e-6


def single_visit(m: MissionState, plot: int, source: str, **info: Any) -> Episode:
    """An episode that flies to ``plot`` and observes it."""
    steps = [Step("goto", plot), Step("observe", plot)]
    return Episode(steps, [plot], {plot: int(m.belief.mpm()[plot])}, None, source, dict(info))


# ------------------------------------------------------------------------------------- strategies
class GreedyStrategy(Strategy):
    """Fly to the affordable unobserved plot of highest expected gain (Peyrard et al. 2013).

    Parameters
    ----------
    constrained : bool
        Exclude plots next to visited ones (the paper's greedy-constrained), which ends the mission
        once the field is covered.
    """

    def __init__(self, constrained: bool = False) -> None:
        self.constrained = constrained
        self.name = "greedy-constrained" if constrained else "greedy"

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
    legs = sum((travel_cost(m.field, m.config.movement, a, b) for a, b in zip(pts, pts[1:])), 0.0)
    return legs + m.obs_cost_m * len(tour)


def nearest_neighbour_cost(m: MissionState, plots: list[int]) -> float:
    """Energy of visiting and observing ``plots`` in nearest-neighbour order, then flying home.

    An upper bound on what an optimal plan needs, so a goal set whose bound fits the budget is sure
    to have a plan.
    """
    pts = m.field.centers[np.array(plots, dtype=np.int64)]
    left = np.ones(len(plots), dtype=bool)
    here = np.array(m.position_xy)
    total = 0.0
    for _ in plots:
        d = np.abs(pts - here).sum(axis=1) if m.config.movement == "grid" else \
            np.hypot(*(pts - here).T)
        d[~left] = np.inf
        k = int(np.argmin(d))
        total += float(d[k]) + m.obs_cost_m
        left[k] = False
        here = pts[k]
    return total + travel_cost(m.field, m.config.movement, (float(here[0]), float(here[1])), m.home_xy)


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

    def __init__(self, planner: Any, n_goals: int, threshold: float) -> None:
        self.planner = planner
        self.n_goals = n_goals
        self.threshold = threshold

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
        from uavmap.pddl import EpisodeState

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
        greedy = GreedyStrategy(constrained=True).next_episode(m)
        if greedy is not None:
            greedy.info["attempts"] = attempts
            greedy.source = "greedy-fallback"
        return greedy
