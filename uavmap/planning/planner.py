"""The mission planner: plan one episode with one engine (and fallbacks), check the plan, fit the budget.

Routing: an engine whose ``supported_kind()`` takes the numeric problem gets it (the planner itself
keeps the budget and the home reserve); an engine that only takes the cost variant gets that, and the
bridge checks the budget. PDDL-file engines are handed the files our generator already wrote
(:func:`~uavmap.planning.runners.solve_files`), which skips unified-planning's writer (~9 s on the
paper's field, and it renames ``total-cost``: unified-planning issue #686). Every plan is validated
(:func:`~uavmap.planning.validation.validate`) and simulated against the budget and home reserve with
the mission's :class:`~uavmap.movement.Movement`; a plan over budget makes the bridge drop the
lowest-gain goal (goals come highest gain first) and replan. :meth:`Planner.plan` never raises for an
engine failure: the result says ``solved``, ``unsolvable``, ``timeout`` or ``error``, and fallback
engines are tried on ``error``/``timeout``.

Examples
--------
>>> from uavmap.field import Field
>>> from uavmap.pddl import EpisodeState
>>> planner = Planner(Field.grid(4, 4, 3.0), engine="fast-downward")      # doctest: +SKIP
>>> r = planner.plan(EpisodeState(0, 0, [15, 3], set(), 200.0))           # doctest: +SKIP
>>> r.status, [s.kind for s in r.steps][:2]                               # doctest: +SKIP
('solved', ['goto', 'goto'])
"""

from __future__ import annotations

import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.movement import Movement, as_movement
from uavmap.pddl.episode import EpisodeState
from uavmap.pddl.generator import ProblemGenerator
from uavmap.planning.engines import (
    AUTO_ORDER,
    DEFAULT_FALLBACKS,
    available_engines,
    effective_kind,
    new_engine,
    preferred_engines,
    spec_for,
    supports,
)
from uavmap.planning.result import PlanResult, Step
from uavmap.planning.runners import Outcome, one_line, solve_files, solve_in_process
from uavmap.planning.validation import action_text, validate

if TYPE_CHECKING:
    from unified_planning.engines import Engine
    from unified_planning.model import ProblemKind
    from unified_planning.plans import SequentialPlan


class EpisodeDomains:
    """The problem generators of one field and movement model, and the variant each engine takes.

    Parameters
    ----------
    field : Field
        The field.
    movement : {"direct", "grid"}
        The movement model.
    obs_cost_m : float
        Metres one observation costs.
    domains : dict, optional
        ``{"numeric": path, "cost": path}`` to plan with edited domains (parsed and checked now).
    """

    def __init__(self, field: Field, movement: str | Movement = "direct", obs_cost_m: float = 3.6,
                 domains: dict[str, str | Path] | None = None) -> None:
        self.field = field
        self.movement = movement
        self.obs_cost_m = float(obs_cost_m)
        self.paths = {k: Path(v) for k, v in (domains or {}).items()}
        self._gens: dict[str, ProblemGenerator] = {}
        self._variants: dict[str, str | None] = {}
        for v in self.paths:
            self.generator(v)

    def generator(self, variant: str) -> ProblemGenerator:
        """The (cached) problem generator of a variant."""
        if variant not in self._gens:
            self._gens[variant] = ProblemGenerator(self.field, self.movement, variant,
                                                   self.obs_cost_m, self.paths.get(variant))
        return self._gens[variant]

    def _probe_kind(self, variant: str) -> ProblemKind:
        g = self.generator(variant)
        home = self.field.home
        goal = next((i for i in range(self.field.n_plots) if i != home), home)
        return effective_kind(g.problem(EpisodeState(home, home, [goal], set(), 1e6)))

    def variant_for(self, name: str) -> str | None:
        """The variant engine ``name`` takes: numeric if it supports it, else cost, else None."""
        if name not in self._variants:
            self._variants[name] = None
            for v in ("numeric", "cost"):
                try:
                    ok = supports(name, self._probe_kind(v))
                except InputError:
                    raise
                except Exception:  # noqa: BLE001
                    ok = False
                if ok:
                    self._variants[name] = v
                    break
        return self._variants[name]


class Planner:
    """Plan episodes of one mission with one engine (and fallbacks), re-using parsed domains.

    Parameters
    ----------
    field : Field
        The field.
    engine : str
        ``"siw"`` (default), ``"auto"`` or any name of :func:`available_engines`.
    movement : {"direct", "grid"}
        The movement model.
    obs_cost_m : float
        Metres one observation costs.
    timeout_s : float
        Time limit of each engine call.
    fallbacks : sequence of str
        Engines tried, in order, when the engine errs or times out (uninstalled ones skipped).
    domains : dict, optional
        ``{"numeric": path, "cost": path}`` to plan with edited domains.

    Raises
    ------
    InputError
        For an unknown engine name or a domain the generator cannot use.
    """

    def __init__(self, field: Field, engine: str = "siw", movement: str | Movement = "direct",
                 obs_cost_m: float = 3.6, timeout_s: float = 10.0,
                 fallbacks: tuple[str, ...] | list[str] = DEFAULT_FALLBACKS,
                 domains: dict[str, str | Path] | None = None) -> None:
        self.field = field
        self.movement = movement
        self.move = as_movement(field, movement)
        self.obs_cost_m = float(obs_cost_m)
        self.timeout_s = float(timeout_s)
        self.domains = EpisodeDomains(field, movement, obs_cost_m, domains)
        self._engines: dict[str, Engine] = {}
        self._tmp = tempfile.TemporaryDirectory(prefix="uavmap-plan-")
        self.engine = self._auto() if engine == "auto" else spec_for(engine).name
        installed = set(available_engines())
        self.fallbacks = [f for f in dict.fromkeys(fallbacks) if f != self.engine and f in installed]

    # ------------------------------------------------------------------ pieces
    def generator(self, variant: str) -> ProblemGenerator:
        """The (cached) problem generator of a variant."""
        return self.domains.generator(variant)

    def variant_for(self, name: str) -> str | None:
        """The variant engine ``name`` takes (:meth:`EpisodeDomains.variant_for`)."""
        return self.domains.variant_for(name)

    def _auto(self) -> str:
        for n in preferred_engines():
            if n in AUTO_ORDER and self.variant_for(n):
                return n
        raise InputError("no installed planner supports the uavmap domains", field="--planner")

    def _instance(self, name: str) -> Engine:
        if name not in self._engines:
            self._engines[name] = new_engine(name)
        return self._engines[name]

    # ------------------------------------------------------------------ one engine call
    def _attempt(self, name: str, state: EpisodeState, timeout: float) -> tuple[Outcome, str]:
        from unified_planning.engines.pddl_planner import PDDLPlanner

        variant = self.variant_for(name)
        if variant is None:
            return Outcome("error", None, f"{name} supports neither domain variant"), ""
        try:
            gen = self.generator(variant)
            problem = gen.problem(state)
            engine = self._instance(name)
            if isinstance(engine, PDDLPlanner):
                d, p = gen.write(state, Path(self._tmp.name) / name)
                out = solve_files(engine, problem, d, p, timeout)
            else:
                out = solve_in_process(engine, problem, timeout)
        except InputError:
            raise
        except Exception as e:  # noqa: BLE001
            return Outcome("error", None, f"{name}: {one_line(e)}"), variant
        if out.status == "solved" and out.plan is not None:
            ok, _, why = validate(problem, out.plan, restrict_to_plan=True)
            if not ok:
                return Outcome("error", None, f"{name}: {why}"), variant
        return out, variant

    def check_budget(self, state: EpisodeState, plan: SequentialPlan) -> tuple[bool, float, list[Step]]:
        """Simulate a plan in metres: within budget with the home reserve after every action?

        Returns
        -------
        (bool, float, list of Step)
            Whether it fits, metres flown, and the executor's steps.
        """
        mv = self.move
        pos, flown, ok = state.position, 0.0, True
        steps: list[Step] = []
        eps = 1e-6 * max(1.0, state.budget_m)
        for ai in plan.actions:
            name = ai.action.name.lower()
            args = [ProblemGenerator.plot_of(str(p)) for p in ai.actual_parameters]
            if name == "goto" and len(args) == 2:
                flown += mv.plot_cost(pos, args[1])
                pos = args[1]
                steps.append(Step("goto", pos))
            elif name == "observe" and args:
                flown += self.obs_cost_m
                steps.append(Step("observe", args[0]))
            else:
                continue
            if flown + mv.plot_cost(pos, state.home) > state.budget_m + eps:
                ok = False
        return ok, flown, steps

    def _reachable(self, state: EpisodeState) -> list[int]:
        """Goals that could fit the budget alone (fly, observe it or a neighbour, fly home)."""
        mv = self.move
        out = []
        for goal in state.goals:
            cands = [goal] + [int(q) for q in self.field.neighbours[goal]]
            need = min(mv.plot_cost(state.position, q) + self.obs_cost_m + mv.plot_cost(q, state.home)
                       for q in cands)
            if need <= state.budget_m + 1e-6:
                out.append(goal)
        return out

    # ------------------------------------------------------------------ the episode
    def plan(self, state: EpisodeState) -> PlanResult:
        """Plan one episode: engine, fallbacks on error/timeout, dropping goals that do not fit.

        Parameters
        ----------
        state : EpisodeState
            Goals highest gain first.

        Returns
        -------
        PlanResult
            Never raises for planner failures; raises :class:`InputError` only for a bad state.
        """
        t0 = time.perf_counter()
        for p in [state.position, state.home, *state.goals]:
            if not 0 <= int(p) < self.field.n_plots:
                raise InputError(f"plot {p} is not a plot of the field")
        goals = [g for g in dict.fromkeys(int(g) for g in state.goals) if g not in state.observed]
        goals = self._reachable(replace(state, goals=goals))
        notes: list[str] = []
        if not goals:
            return PlanResult("unsolvable", engine=self.engine, seconds=time.perf_counter() - t0,
                              message="the budget is too small for any goal (with the home reserve)")
        if len(goals) < len(state.goals):
            notes.append(f"{len(state.goals) - len(goals)} goal(s) out of reach dropped")
        last = PlanResult("unsolvable", engine=self.engine)
        while goals:
            st = replace(state, goals=goals)
            drop = False
            for name in [self.engine, *self.fallbacks]:
                out, variant = self._attempt(name, st, self.timeout_s)
                if out.status == "solved" and out.plan is not None:
                    fits, flown, steps = self.check_budget(st, out.plan)
                    if fits:
                        if name != self.engine:
                            notes.append(f"{self.engine} failed ({last.message}); fell back to {name}")
                        return PlanResult("solved", steps, [action_text(a) for a in out.plan.actions],
                                          flown, name, time.perf_counter() - t0, "; ".join(notes),
                                          list(goals), variant)
                    out = Outcome("unsolvable", None, f"{name}: plan over budget with the home reserve")
                last = PlanResult(out.status, engine=name, message=out.message, goals=list(goals),
                                  variant=variant)
                if out.status == "unsolvable":
                    drop = True
                    break
            if not drop:
                last.seconds = time.perf_counter() - t0
                return last
            goals = goals[:-1]
            if goals:
                notes.append("dropped the lowest-gain goal")
        last.seconds = time.perf_counter() - t0
        last.goals = []
        return last

    def close(self) -> None:
        """Remove the episode files."""
        self._tmp.cleanup()
