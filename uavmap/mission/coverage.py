"""``planning`` (the default): every episode a problem of the user's domain, solved by an engine, flown.

Each episode, the strategy writes what the belief says into a problem of ``domain/uav-coverage.pddl``
(or the ``--domain`` the user gives): every plot (on a field of more than :data:`WINDOWED_ABOVE`
plots, a window of the field around the UAV with its share of the budget) with the uncertainty left
there, what an
observation of each plot removes around it (the model's influence kernel,
:func:`uavmap.goal_choice.influence_kernel`), the budget left with the way home, the UAV's plot,
and what the field TOML adds (``[pddl.facts]``, ``[pddl.values]``, ``[pddl.goals]``). A
unified-planning engine (``--planner``; ``orienteer`` by default, :mod:`planners.orienteer`) solves
it: as a replanner (:class:`~unified_planning.engines.mixins.ReplannerMixin`: the problem is grounded
once and each episode only updates its initial state) when the engine is one, else as a one-shot
planner on the whole problem. The plan is replayed with the mission's own costs (the budget, the
way home, the links, the no-fly plots) before anything flies, and it is flown whole (or up to its
``replan_every``-th observation, ``--replan-every``); the next episode is planned from the new belief
once it ends, or sooner when the energy measured departs from the plan's or the wind estimate
changes. Flying the plan whole is :data:`REPLAN_EVERY`'s measured choice. The
lattice-like spacing and the whole-field sweep come out of the formulation (overlapping
observations share the uncertainty they remove) and the engine's search, not from code here.

When the engine gives no plan, or one that fails the replay, the episode is a one-observation
stand-in (the affordable plot of most uncertainty per metre), journaled as a fallback with the
engine's reason. Every episode's journal entry names the engine, the domain's sha256, the plan, the
replay's verdict and the problem's sha256; ``uavmap pddl --journal J --episode K`` writes the problem
again, and ``uavmap plan`` re-plans it.
"""

from __future__ import annotations

import hashlib
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from uavmap.errors import InputError
from uavmap.mission.strategies import Episode, Strategy, affordable, register
from uavmap.planning.result import Step

if TYPE_CHECKING:
    from uavmap.field import Field
    from uavmap.mission.config import MissionConfig
    from uavmap.mission.state import MissionState
    from uavmap.pddl.coverage import CoverageEpisode, CoverageGenerator

REPLAN_EVERY: int | None = None
"""Observations flown from each plan before planning again (``None``: the whole plan; the energy and
wind triggers replan in any case). Chosen on seeds 800-802 over 8 cells (M1-M3, hover and paper,
1000-4500 m) against 5 observations, 20 and a quarter of the plan, then checked on fresh seeds
7000-7004 (docs/one-road.md, "How much of each plan to fly"): flying the plan whole mapped better on
M2 (+0.029 and +0.036 CES at 3000 m hover and 1000 m paper, 5 of 5 fields), where stitching the first
observations of successive near-equal plans broke their spacing, and worse where re-planning after
surprises pays (M3 paper 1000 m -0.016, M1 hover 2000 m -0.022)."""

ENGINE = "orienteer"
"""The default engine of ``planning``."""

WINDOWED_ABOVE = 1000
"""Fields of more plots are planned in windows (:meth:`uavmap.pddl.coverage.CoverageGenerator.window`):
each episode's problem holds the :data:`uavmap.pddl.coverage.WINDOW_PLOTS` plots nearest the UAV and
its share of the budget, built and solved anew (a one-shot engine call); smaller fields are one
problem of every plot, built and grounded once per mission and re-planned as a replanner."""


def _one_line(text: str) -> str:
    return " ".join(str(text).split())[:300]


@register
class CoverageStrategy(Strategy):
    """The default strategy (``planning``): see the module doc.

    Parameters
    ----------
    engine : str
        Our or unified-planning's name of the engine.
    domain : path, optional
        The domain (default ``domain/uav-coverage.pddl``).
    timeout_s : float
        Time limit of one engine call.
    threshold : float, optional
        Abandon an episode once the accumulated class error exceeds ``threshold`` per observation
        planned (``None``, the default: fly the plan whatever is observed; on M1, paper cost,
        1000 m, seeds 501-503, replanning at 0.6 per observation lost 0.007 CES against none).
    replan_every : int, optional
        Observations flown from each plan before planning again (default :data:`REPLAN_EVERY`).
    """

    name: ClassVar[str] = "planning"
    counts_replans: ClassVar[bool] = True
    coverage_rule: ClassVar[bool] = True
    uses_planner: ClassVar[bool] = True
    uses_domain: ClassVar[bool] = True
    options: ClassVar[frozenset[str]] = frozenset({"planner", "domain", "planner_timeout_s",
                                                   "energy_threshold", "replan_every"})

    def __init__(self, engine: str = ENGINE, domain: str | Path | None = None, timeout_s: float = 10.0,
                 threshold: float | None = None, replan_every: int | None = REPLAN_EVERY) -> None:
        self.engine = engine
        self.domain = domain
        self.timeout_s = float(timeout_s)
        self.threshold = threshold
        self.replan_every = None if replan_every is None else max(1, int(replan_every))
        self._gen: CoverageGenerator | None = None
        self._replanner: Any = None
        self._oneshot: Any = None
        self._sent: dict[Any, Any] | None = None
        self.episodes = 0
        self.problems_dir: Path | None = None
        self._problem0: Any = None
        self._problem_ep: CoverageEpisode | None = None
        self._stride: int | None = None
        self._costs: Any = None

    def keep_problems(self, folder: str | Path) -> None:
        """Write every episode's problem into ``folder`` (``domain.pddl`` once, ``NNNN.pddl`` each)."""
        self.problems_dir = Path(folder)
        self.problems_dir.mkdir(parents=True, exist_ok=True)

    @classmethod
    def build(cls, config: MissionConfig, field: Field, obs_cost_m: float, n_goals: int,
              planner: Any = None) -> Strategy:
        """The strategy of a configuration; with a camera with altitudes, the altitude planning strategy
        (:class:`~uavmap.mission.strategies.AltitudePlanningStrategy`, its own domain)."""
        from uavmap.camera import is_plot_spec

        if not is_plot_spec(config.camera):
            from uavmap.mission.strategies import AltitudePlanningStrategy

            if config.domain is not None:
                raise InputError("a camera with altitudes plans with domain/uav-altitude.pddl; "
                                 "--domain applies to the plot camera", field="--domain")
            return AltitudePlanningStrategy.build(config, field, obs_cost_m, n_goals, planner)
        from uavmap.pddl.coverage import mission_extras
        from uavmap.pddl.domain import check_generator_needs, default_domain, domain_info
        from uavmap.planning.engines import spec_for

        engine = config.planner or ENGINE
        spec_for(engine)  # an unknown or uninstalled engine is refused before take-off
        # the field TOML's [pddl.*] tables and the domain are read and checked here, before the journal
        # is made: a refusal leaves nothing behind (it used to come at the first episode)
        extras = mission_extras(config.field, field)
        info = domain_info(config.domain if config.domain is not None else default_domain("coverage"))
        check_generator_needs(info, "coverage")
        extras.check(info)
        if field.n_plots > WINDOWED_ABOVE:
            from uavmap.pddl.coverage import domain_kind
            from uavmap.planning.engines import missing_features

            if extras.goals:
                raise InputError(f"hard goals ([pddl.goals]) need the whole field in one problem: this field "
                                 f"has {field.n_plots} plots and is planned in windows (more than "
                                 f"{WINDOWED_ABOVE})", config.field, field="pddl.goals")
            missing = missing_features(engine, domain_kind(config.domain))
            if missing:
                raise InputError(windowed_refusal(engine, missing, field.n_plots), field="--planner")
        return cls(engine, config.domain, config.planner_timeout_s, replan_every=config.replan_every)

    # ------------------------------------------------------------------ the problem
    def generator(self, m: MissionState) -> CoverageGenerator:
        """The mission's problem generator (the domain parsed and checked once)."""
        if self._gen is None or self._gen.movement is not m.move:  # a new wind estimate re-prices
            self._replanner = self._oneshot = self._costs = None  # their (dist) facts were the old wind's
            from uavmap.goal_choice import influence_kernel
            from uavmap.pddl.coverage import WINDOW_PLOTS, CoverageGenerator, mission_extras, window_stride

            share = m.timed("gains", influence_kernel, m.belief.mrf).matrix()
            extras = mission_extras(m.config.field, m.field)
            window = WINDOW_PLOTS if m.field.n_plots > WINDOWED_ABOVE else None
            if self._stride is None:  # of the mission's budget, so a resumed mission has the same
                self._stride = window_stride(m.field.n_plots, float(np.mean(m.obs_cost_m)), m.config.budget_m)
            self._gen = CoverageGenerator(m.field, m.move, m.obs_cost_m, share, self.domain, extras,
                                          home=m.field.home, window_plots=window, window_stride=self._stride)
        return self._gen

    def episode_state(self, m: MissionState) -> CoverageEpisode:
        """What this episode's problem starts from."""
        from uavmap.pddl.coverage import CoverageEpisode

        u = 1.0 - m.belief.marginals.max(axis=1)
        return CoverageEpisode(m.position_plot, m.field.home, set(m.observed_set), u, m.budget_left_m)

    # ------------------------------------------------------------------ the engine
    def _engine(self, m: MissionState, ep: CoverageEpisode) -> tuple[Any, bool]:
        """The engine object, and whether it replans (built on the first episode)."""
        if self._replanner is not None:
            return self._replanner, True
        if self._oneshot is not None:
            return self._oneshot, False
        from uavmap.planning.engines import engine_class, environment, missing_features

        gen = self.generator(m)
        problem = m.timed("planning", gen.problem, ep)
        self._problem0, self._problem_ep = problem, ep
        cls = engine_class(self.engine)
        missing = missing_features(self.engine, problem.kind)
        if missing and gen.window_plots is not None:
            raise InputError(windowed_refusal(self.engine, missing, m.field.n_plots), field="--planner")
        if missing:  # e.g. no numeric fluents: the soft-goal compilation, or a one-line refusal
            from uavmap.planning.soft_goals import classical_planner

            self._oneshot = classical_planner(self.engine, problem, missing, gen.up(), self.problems_dir)
            return self._oneshot, False
        if cls.is_replanner() and gen.window_plots is None:
            from uavmap.planning.engines import new_replanner

            environment()
            self._replanner = new_replanner(self.engine, problem)
            self._sent = gen.dynamic(ep)
            return self._replanner, True
        from uavmap.planning.engines import new_engine

        self._oneshot = new_engine(self.engine)
        return self._oneshot, False

    def solve(self, m: MissionState, ep: CoverageEpisode) -> tuple[Any, dict[str, Any]]:
        """The engine's plan of ``ep`` (or ``None``) and what to journal of it."""
        gen = self.generator(m)
        t0 = time.perf_counter()
        engine, replans = self._engine(m, ep)
        info: dict[str, Any] = {"engine": self.engine, "domain": gen.domain_path.name,
                                "domain_sha256": gen.domain_sha}
        try:
            if replans:
                ups, self._sent = gen.updates(self._sent, ep)
                for fl, v in ups:
                    engine.update_initial_value(fl, v)
                res = engine.resolve(timeout=self.timeout_s)
            else:
                problem = self._problem0 if self._problem_ep is ep else gen.problem(ep)
                if gen.window_plots is not None:
                    self._problem0, self._costs = problem, None  # a window's costs are its own problem's
                    win = gen.window(ep)
                    assert win is not None
                    info["window"] = {"plots": len(win.plots), "halo": len(win.halo), "stride": gen.stride,
                                      "budget_m": round(win.budget_m, 3)}
                res = engine.solve(problem, timeout=self.timeout_s)
        except Exception as e:  # noqa: BLE001 - a planner must never kill a mission
            info["status"] = f"error: {type(e).__name__}: {_one_line(str(e))}"
            return None, info
        info["status"] = res.status.name
        # the engine's wall time this episode (the first one includes building and grounding it)
        info["seconds"] = round(time.perf_counter() - t0, 4)
        info.update(getattr(engine, "journal", None) or {})  # what the soft-goal compilation did
        if res.plan is None:
            msgs = "; ".join(_one_line(x.message) for x in res.log_messages or [])
            if msgs:
                info["message"] = msgs
        if res.metrics and "metric" in res.metrics:
            info["metric"] = float(res.metrics["metric"])
        return res.plan, info

    # ------------------------------------------------------------------ an episode
    def next_episode(self, m: MissionState) -> Episode | None:
        from planners.grounding import paused_gc

        with paused_gc():  # building, grounding and solving the problem allocate no cycles worth a pass
            return self._next_episode(m)

    def _next_episode(self, m: MissionState) -> Episode | None:
        from uavmap.pddl.coverage import replay

        gen = self.generator(m)
        ep = self.episode_state(m)
        plan, info = m.timed("planning", self.solve, m, ep)
        self.episodes += 1
        about = {"episode": str(self.episodes), "seed": str(m.config.seed)}
        info["problem_sha256"] = m.timed("planning", gen.sha256, ep, about)
        if self.problems_dir is not None:
            dom = self.problems_dir / "domain.pddl"
            if not dom.exists():
                dom.write_bytes(gen.domain_path.read_bytes())
            name = f"{self.episodes:04d}.pddl"
            (self.problems_dir / name).write_text(gen.text(ep, about))
            info["problem_file"] = name
        if plan is not None:
            from uavmap.pddl.coverage import ActionCosts

            steps = gen.steps_of(plan)
            info["plan"] = [_text(a) for a in plan.actions]
            if self._costs is None:
                memo = gen.up() if gen.window_plots is None else {}
                self._costs = m.timed("planning", ActionCosts, self._problem0, memo=memo)
            costs = m.timed("planning", self._costs, plan)
            ours = [c for a, c in zip(plan.actions, costs) if a.action.name in ("goto", "observe")]
            ok, why, energy = replay(gen, ep, steps, ours)
            info["replay"] = "ok" if ok else why
            if ok:
                return self._episode(m, steps, energy, info)
            reason = f"{self.engine}'s plan fails the replay: {why}"
        elif info.get("status") == "UNSUPPORTED_PROBLEM":
            raise InputError(f"engine {self.engine} cannot plan the {gen.domain_path.name} problem: "
                             f"{info.get('message', 'unsupported')}", field="--planner")
        else:
            reason = f"{self.engine} gave no plan ({info.get('status')}" + \
                (f": {info['message']}" if info.get("message") else "") + ")"
        return self.fallback_step(m, gen, reason, info)

    def _episode(self, m: MissionState, steps: list[tuple[str, int]], energy: list[float],
                 info: dict[str, Any]) -> Episode | None:
        """The plan's steps, up to its :attr:`replan_every`-th observation if set."""
        flown: list[Step] = []
        goals: list[int] = []
        planned = sum(1 for kind, _ in steps if kind == "observe")
        # a plan that observes every plot left has nothing to learn on the way: it is flown whole
        horizon = planned if self.replan_every is None or planned >= m.field.n_plots - len(m.observed_set) \
            else self.replan_every
        for k, (kind, p) in enumerate(steps):
            cost = energy[k] - (energy[k - 1] if k else 0.0)
            flown.append(Step(kind, p, cost_m=cost if kind == "observe" else None))
            if kind == "observe":
                goals.append(p)
                if len(goals) >= horizon:
                    break
        if not goals:
            if self.episodes == 1 and affordable(m, np.arange(m.field.n_plots)).any():
                raise InputError(f"engine {self.engine} returned a plan that observes nothing although "
                                 "observations fit the budget: it stops at the first plan reaching the goal "
                                 "(the UAV starts home) and does not maximise (collected); use orienteer",
                                 field="--planner")
            return None  # the engine's best plan observes nothing: nothing worth the metres left
        info["planned_observations"] = planned
        mpm = m.belief.mpm()
        ep = Episode(flown, goals, {p: int(mpm[p]) for p in goals},
                     None if self.threshold is None else self.threshold * len(goals), self.engine, info)
        ep.energy_plan = energy[: len(flown)]
        return ep

    def fallback_step(self, m: MissionState, gen: CoverageGenerator, reason: str,
                      info: dict[str, Any]) -> Episode | None:
        """One observation, the affordable plot of most uncertainty per metre (journaled as a fallback)."""
        n = m.field.n_plots
        ok = affordable(m, np.arange(n))
        ok[sorted(m.observed_set)] = False
        ok[sorted(gen.no_fly)] = False
        if not ok.any():
            return None
        u = 1.0 - m.belief.marginals.max(axis=1)
        go = m.move.costs_from(m.position_xy, np.arange(n))
        score = np.where(ok, u / (go + gen.obs_cost + 1e-9), -np.inf)
        p = int(np.argmax(score))
        m.fallback(reason)
        info["fallback"] = reason
        steps = [Step("goto", p), Step("observe", p, cost_m=float(gen.obs_cost[p]))]
        return Episode(steps, [p], {p: int(m.belief.mpm()[p])}, None, "fallback", info, fallback=True)

    def resume(self, events: Sequence[dict[str, Any]]) -> None:
        """Take up the count of episodes the journal holds (every episode is planned from the belief
        and the budget left): the next plan is not the mission's first, whose empty plan is an error."""
        self.episodes = sum(1 for e in events if e.get("event") == "episode")

    def provenance(self) -> dict[str, Any]:
        """What planned the flight: engine, domain and its sha256 (the summary and the report show it)."""
        if self._gen is None:
            from uavmap.pddl.domain import default_domain

            path = Path(self.domain) if self.domain else default_domain("coverage")
            sha = hashlib.sha256(path.read_bytes()).hexdigest() if path.is_file() else None
            return {"engine": self.engine, "domain": path.name, "domain_sha256": sha}
        return {"engine": self.engine, "domain": self._gen.domain_path.name,
                "domain_sha256": self._gen.domain_sha}


def windowed_refusal(engine: str, missing: Sequence[str], n_plots: int) -> str:
    """Why an engine without the coverage problem's features cannot plan a field flown in windows."""
    return (f"engine {engine} does not take the numeric coverage problem ({', '.join(sorted(missing))}), "
            f"and its soft-goal compilation needs the whole field in one problem: this field has "
            f"{n_plots} plots and is planned in windows (more than {WINDOWED_ABOVE})")


def _text(a: Any) -> str:
    return "(" + " ".join([a.action.name] + [str(p) for p in a.actual_parameters]) + ")"
