"""The planning bridge: pick an engine through unified-planning, plan an episode, check the plan.

unified-planning (UP) is used for what it is good at: engine discovery (its factory, ``up.ini`` and
our plug-ins in ``planners/``), capability checks (``problem.kind`` against each engine's
``supported_kind()``, checked **here**: ``OneshotPlanner(name=...)`` only warns and runs anyway), plan
objects and plan validation. It is not used to write PDDL: PDDL-file engines (Fast Downward, SymK,
ENHSP, any :class:`~unified_planning.engines.PDDLPlanner`) are handed the files our generator already
wrote (:func:`solve_files`), which skips UP's writer (~9 s on the paper's field, and it renames
``total-cost``: unified-planning issue #686).

Routing: an engine whose ``supported_kind()`` takes the numeric problem gets it (the planner itself
keeps the budget and the home reserve); an engine that only takes the cost variant gets that, and the
bridge checks the budget. Every plan is validated with UP's sequential plan validator and simulated
against the budget and home reserve; a plan over budget makes the bridge drop the lowest-gain goal
(goals come highest gain first) and replan. :meth:`Planner.plan` never raises for an engine failure:
the result says ``solved``, ``unsolvable``, ``timeout`` or ``error``, and fallback engines are tried on
``error``/``timeout``.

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

import importlib
import math
import os
import re
import tempfile
import time
from dataclasses import dataclass, replace
from dataclasses import field as dc_field
from pathlib import Path
from typing import Any

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.pddl import EpisodeState, ProblemGenerator, check_problem_file, domain_info

STATUSES = ("solved", "unsolvable", "timeout", "error")


@dataclass(frozen=True)
class EngineSpec:
    """A name the bridge offers, and how to make it through unified-planning.

    Parameters
    ----------
    name : str
        Our name (``uavmap planners`` lists them).
    up_name : str
        The unified-planning factory name.
    params : dict
        Engine parameters passed to ``OneshotPlanner(name=..., params=...)``.
    module : str, optional
        Our plug-in module that registers ``up_name`` with unified-planning on import.
    about : str
        One line for humans.
    """

    name: str
    up_name: str
    params: dict[str, Any] = dc_field(default_factory=dict)
    module: str | None = None
    about: str = ""


PRESETS: dict[str, EngineSpec] = {s.name: s for s in (
    EngineSpec("siw", "siw", module="planners.siw",
               about="ours: Serialized Iterated Width, numeric budget pruning (the paper's planner)"),
    EngineSpec("iw", "iw", module="planners.siw", about="ours: Iterated Width"),
    EngineSpec("lapkt-siw", "lapkt-siw", module="planners.lapkt", about="LAPKT SIW (plan length)"),
    EngineSpec("lapkt-bfws", "lapkt-bfws", module="planners.lapkt", about="LAPKT BFWS (plan length)"),
    EngineSpec("fast-downward", "fast-downward", {"fast_downward_alias": "lama-first"},
               about="Fast Downward, lama-first (satisficing, action costs)"),
    EngineSpec("symk", "symk-opt", about="SymK, optimal symbolic search (action costs)"),
    EngineSpec("enhsp", "enhsp", about="ENHSP, numeric (hadd, greedy best-first)"),
)}
"""Engines the bridge knows by name; any other unified-planning engine name also works."""

AUTO_ORDER = ("siw", "lapkt-bfws", "lapkt-siw", "enhsp", "fast-downward", "symk")
"""Preference order of automatic selection (the first installed one that supports the problem)."""

DEFAULT_FALLBACKS = ("fast-downward", "enhsp")


# ---------------------------------------------------------------------------------------------------
# Engine discovery


def _environment() -> Any:
    from unified_planning.shortcuts import get_environment

    env = get_environment()
    env.credits_stream = None
    return env


def register_plugins() -> list[str]:
    """Import our plug-ins (``planners.siw``, ``planners.lapkt``) so unified-planning knows them.

    Returns
    -------
    list of str
        The plug-in names now registered.
    """
    env = _environment()
    done: list[str] = []
    for spec in PRESETS.values():
        if spec.module is None:
            continue
        if spec.up_name not in env.factory.engines:
            try:
                mod = importlib.import_module(spec.module)
            except Exception:  # noqa: BLE001 - a broken plug-in is skipped, like UP does
                continue
            if spec.up_name not in env.factory.engines:
                cls = _engine_class_in(mod, spec.up_name)
                if cls is not None:
                    env.factory.add_engine(spec.up_name, mod.__name__, cls)
        if spec.up_name in env.factory.engines:
            done.append(spec.name)
    return done


def _engine_class_in(mod: Any, name: str) -> str | None:
    """The class of a plug-in module whose ``name`` (lower-cased) is ``name``, if any."""
    from unified_planning.engines import Engine

    for attr in dir(mod):
        obj = getattr(mod, attr)
        if isinstance(obj, type) and issubclass(obj, Engine) and obj.__module__ == mod.__name__:
            try:
                n = obj().name
            except Exception:  # noqa: BLE001
                continue
            if str(n).lower() == name:
                return attr
    return None


def spec_for(name: str) -> EngineSpec:
    """The :class:`EngineSpec` of an engine name (a preset, or any installed UP engine).

    Raises
    ------
    InputError
        For a name neither we nor unified-planning know, listing the installed ones.
    """
    env = _environment()
    register_plugins()
    spec = PRESETS.get(name) or EngineSpec(name, name)
    if spec.up_name not in env.factory.engines:
        known = ", ".join(available_engines())
        raise InputError(f"unknown or uninstalled planner {name!r}; installed: {known}",
                         field="--planner")
    cls = env.factory.engine(spec.up_name)
    if not cls.is_oneshot_planner():
        raise InputError(f"{name!r} is not a one-shot planner", field="--planner")
    return spec


def engine_class(name: str) -> Any:
    """The unified-planning engine class behind one of our names."""
    return _environment().factory.engine(spec_for(name).up_name)


def available_engines() -> list[str]:
    """Names of the installed one-shot planners: our presets first, then other UP engines."""
    env = _environment()
    register_plugins()
    names = [s.name for s in PRESETS.values() if s.up_name in env.factory.engines]
    used = {PRESETS[n].up_name for n in names}
    for n in env.factory.engines:
        if n in used or n in names or "[" in n:
            continue
        try:
            if env.factory.engine(n).is_oneshot_planner():
                names.append(n)
        except Exception:  # noqa: BLE001
            continue
    return names


def supports(name: str, kind: Any) -> bool:
    """Whether engine ``name``'s ``supported_kind()`` covers ``kind`` (our own check)."""
    return bool(kind <= engine_class(name).supported_kind())


def missing_features(name: str, kind: Any) -> list[str]:
    """The features of ``kind`` engine ``name`` does not support."""
    sup = engine_class(name).supported_kind()
    return sorted(set(kind.features) - set(sup.features))


def effective_kind(problem: Any) -> Any:
    """``problem.kind``, with integral real action costs counted as integers, as FD/SymK need.

    PDDL's ``- number`` makes every fluent real in unified-planning, so a cost domain in integer
    decimetres reads as ``REAL_NUMBERS_IN_ACTIONS_COST``, which Fast Downward and SymK "refuse".
    """
    kind = problem.kind
    numeric = {"SIMPLE_NUMERIC_PLANNING", "GENERAL_NUMERIC_PLANNING"} & set(kind.features)
    if "UNDEFINED_INITIAL_NUMERIC" in kind.features and not numeric:
        # numbers only in action costs, undefined only where no action can use them (no link):
        # a classical planner grounds reachable actions only
        kind = kind.clone() if hasattr(kind, "clone") else kind
        kind.unset_initial_state("UNDEFINED_INITIAL_NUMERIC")
    if "REAL_NUMBERS_IN_ACTIONS_COST" in kind.features:
        vals = [v for v in problem.explicit_initial_values.values()
                if v.is_real_constant() or v.is_int_constant()]
        if all(v.constant_value() == int(v.constant_value()) for v in vals):
            kind = kind.clone() if hasattr(kind, "clone") else kind
            kind.unset_actions_cost_kind("REAL_NUMBERS_IN_ACTIONS_COST")
            kind.set_actions_cost_kind("INT_NUMBERS_IN_ACTIONS_COST")
    return kind


# ---------------------------------------------------------------------------------------------------
# Results


@dataclass(frozen=True)
class PlanStep:
    """One instruction for the executor: fly over ``plot``, or observe it."""

    kind: str
    plot: int


@dataclass
class PlanResult:
    """What an episode's planning produced.

    Attributes
    ----------
    status : {"solved", "unsolvable", "timeout", "error"}
    steps : list of PlanStep
        Waypoints and observations, in order (empty unless solved).
    actions : list of str
        The plan as PDDL actions, ``"(goto p1 p2)"``.
    cost_m : float
        Metres the plan flies, observations included (home return not included); for a user's PDDL,
        the plan's metric value.
    engine : str
        The engine that produced the result.
    seconds : float
        Wall time of the whole call, fallbacks and replans included.
    message : str
        Why, when not solved; notes (dropped goals, fallbacks) otherwise.
    goals : list of int
        The goals the plan covers (the episode's, minus any dropped for the budget).
    variant : str
        The domain variant the engine was given (``numeric`` or ``cost``).
    """

    status: str
    steps: list[PlanStep] = dc_field(default_factory=list)
    actions: list[str] = dc_field(default_factory=list)
    cost_m: float = math.nan
    engine: str = ""
    seconds: float = 0.0
    message: str = ""
    goals: list[int] = dc_field(default_factory=list)
    variant: str = ""

    def to_json(self) -> dict[str, Any]:
        """The ``uavmap plan --json`` object."""
        cost = None if math.isnan(self.cost_m) else round(self.cost_m, 6)
        return {"status": self.status, "plan": list(self.actions), "cost": cost,
                "engine": self.engine, "seconds": round(self.seconds, 4)}


@dataclass
class _Outcome:
    """An engine call: our status, the UP plan (or None), a message."""

    status: str
    plan: Any = None
    message: str = ""


_MAP = {
    "SOLVED_SATISFICING": "solved", "SOLVED_OPTIMALLY": "solved",
    "UNSOLVABLE_PROVEN": "unsolvable", "UNSOLVABLE_INCOMPLETELY": "unsolvable",
    "TIMEOUT": "timeout", "MEMOUT": "error", "INTERNAL_ERROR": "error",
    "UNSUPPORTED_PROBLEM": "error", "INTERMEDIATE": "solved",
}


def _status(up_status: Any) -> str:
    return _MAP.get(getattr(up_status, "name", str(up_status)), "error")


# ---------------------------------------------------------------------------------------------------
# Calling engines


def parse_plan_text(problem: Any, text: str) -> Any:
    """A ``SequentialPlan`` from a planner's plan file (``(act a b)`` lines; ``;`` comments skipped).

    Raises
    ------
    ValueError
        On an action or object the problem does not have.
    """
    from unified_planning.plans import ActionInstance, SequentialPlan

    actions = {a.name.lower(): a for a in problem.actions}
    objects = {o.name.lower(): o for o in problem.all_objects}
    steps = []
    for line in text.splitlines():
        line = line.split(";", 1)[0]
        m = re.search(r"\(([^()]*)\)", line)
        if not m:
            continue
        parts = m.group(1).lower().split()
        if not parts:
            continue
        if parts[0] not in actions:
            raise ValueError(f"the plan names unknown action {parts[0]!r}")
        try:
            args = [objects[p] for p in parts[1:]]
        except KeyError as e:
            raise ValueError(f"the plan names unknown object {e.args[0]!r}") from None
        steps.append(ActionInstance(actions[parts[0]], args))
    return SequentialPlan(steps, problem.environment)


def solve_files(engine: Any, problem: Any, domain_path: str | Path, problem_path: str | Path,
                timeout: float | None) -> _Outcome:
    """Run a PDDL-file engine on files already written, skipping unified-planning's writer.

    ``engine`` is a :class:`~unified_planning.engines.PDDLPlanner` instance; this does what its
    ``_solve`` does (command line, ``run_command`` with the time limit, exit-code mapping) except
    writing PDDL. The plan is read back against ``problem`` (which must name the same objects).
    """
    from unified_planning.engines.pddl_planner import run_command

    with tempfile.TemporaryDirectory() as tmp:
        plan_file = os.path.join(tmp, "plan.txt")
        cmd = engine._get_cmd(str(domain_path), str(problem_path), plan_file)
        try:
            timed_out, (out, err), ret = run_command(engine, cmd, timeout=timeout)
        except Exception as e:  # noqa: BLE001 - a crashing engine is a result, not an exception
            return _Outcome("error", None, f"{engine.name} failed to run: {_one_line(e)}")
        plan = None
        if os.path.isfile(plan_file):
            try:
                with open(plan_file, encoding="utf-8-sig") as fh:
                    plan = parse_plan_text(problem, fh.read())
            except ValueError as e:
                return _Outcome("error", None, f"{engine.name}: {e}")
    if timed_out:
        return _Outcome("timeout", None, f"{engine.name}: no plan within {timeout:g} s")
    try:
        st = engine._result_status(problem, plan, ret, None)
    except TypeError:
        st = engine._result_status(problem, plan)
    status = _status(st)
    if status == "solved" and plan is None:
        status = "error"
    msg = "" if status == "solved" else f"{engine.name}: {st.name.lower()} (exit code {ret})"
    if status == "error":
        tail = " ".join(("".join(err) or "".join(out)).split())[-300:]
        msg += f": {tail}" if tail else ""
    return _Outcome(status, plan, msg)


def solve_in_process(engine: Any, problem: Any, timeout: float | None) -> _Outcome:
    """Call an in-process UP engine's ``solve`` (our SIW), turning exceptions into ``error``."""
    t0 = time.perf_counter()
    try:
        res = engine.solve(problem, timeout=timeout)
    except Exception as e:  # noqa: BLE001 - Planner.plan never raises for engine failures
        return _Outcome("error", None, f"{getattr(engine, 'name', 'engine')} crashed: {_one_line(e)}")
    status = _status(res.status)
    if status != "solved" and timeout is not None and time.perf_counter() - t0 > timeout:
        status = "timeout"
    if status == "solved" and res.plan is None:
        status = "error"
    msg = "" if status == "solved" else f"{engine.name}: {res.status.name.lower()}"
    return _Outcome(status, res.plan, msg)


_VALIDATOR: dict[int, Any] = {}
RESTRICT_BELOW = 0.75
"""Validate on the plan's objects only when that drops at least a quarter of them (else the copy
costs more than it saves: a direct-model plan touches nearly every object)."""


def _validator(env: Any) -> Any:
    """unified-planning's sequential plan validator (one per environment)."""
    from unified_planning.engines.plan_validator import SequentialPlanValidator

    if id(env) not in _VALIDATOR:
        v = SequentialPlanValidator(environment=env)
        v.skip_checks = True  # undefined numeric facts nobody reads (dist of unlinked pairs) are fine
        _VALIDATOR[id(env)] = v
    return _VALIDATOR[id(env)]


def validate(problem: Any, plan: Any, restrict_to_plan: bool = False) -> tuple[bool, float | None, str]:
    """Check ``plan`` with unified-planning's sequential plan validator.

    Parameters
    ----------
    problem : unified_planning.model.Problem
        The problem the plan is for.
    plan : unified_planning.plans.SequentialPlan
        The plan.
    restrict_to_plan : bool
        Validate on :func:`restricted_problem` (only the objects the plan, the goals and the
        metric name) when :func:`restriction_is_sound` says the verdict is the same; much cheaper
        on a large field (the covering ``forall`` is expanded over a few plots, not all 425).

    Returns
    -------
    (bool, float or None, str)
        Valid or not, the value of the problem's first quality metric (or plan length), and the
        reason when invalid.
    """
    if restrict_to_plan and restriction_is_sound(problem):
        keep = plan_objects(problem, plan)
        if len(keep) <= RESTRICT_BELOW * len(problem.all_objects):
            problem = restricted_problem(problem, keep)
    try:
        res = _validator(problem.environment).validate(problem, plan)
    except Exception as e:  # noqa: BLE001 - e.g. an undefined value the plan does read
        return False, None, f"plan fails validation ({_one_line(e)})"
    metric = None
    if res.metric_evaluations:
        metric = float(next(iter(res.metric_evaluations.values())))
    elif bool(res.status):
        metric = float(len(plan.actions))
    if bool(res.status):
        return True, metric, ""
    why = getattr(res.reason, "name", "invalid").lower()
    bad = res.inapplicable_action
    return False, metric, f"plan fails validation ({why}{': ' + str(bad) if bad else ''})"


# ---------------------------------------------------------------------------------------------------
# Validation on the objects a plan touches


def _nodes(node: Any) -> Any:
    """Every sub-expression of an FNode (depth first, the node itself included)."""
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        stack.extend(n.args)


def _quantified(node: Any) -> bool:
    """Whether an expression contains ``forall`` or ``exists``."""
    return any(n.is_forall() or n.is_exists() for n in _nodes(node))


def _constants(node: Any) -> set[Any]:
    """The objects an expression names as constants."""
    return {n.object() for n in _nodes(node) if n.is_object_exp()}


def _effect_sound(effect: Any, others: list[Any]) -> bool:
    """Whether an effect lets a restriction to fewer objects keep the plan's verdict.

    A quantifier-free effect only touches atoms over the action's arguments and constants. A
    ``forall`` effect must write a Boolean fluent whose arguments include every bound variable (so
    an instance over a dropped object writes an atom over that object, which nothing kept reads),
    with a quantifier-free condition, and no other effect of the action may write that fluent (no
    conflict among dropped instances that the full problem would report).
    """
    if _quantified(effect.fluent) or _quantified(effect.value) or _quantified(effect.condition):
        return False
    if not effect.is_forall():
        return True
    if not effect.fluent.type.is_bool_type():
        return False
    bound = {n.variable() for n in effect.fluent.args if n.is_variable_exp()}
    if not set(effect.forall) <= bound:
        return False
    name = effect.fluent.fluent().name
    return all(o is effect or o.fluent.fluent().name != name for o in others)


_SOUND: dict[tuple[int, ...], bool] = {}


def restriction_is_sound(problem: Any) -> bool:
    """Whether validating on :func:`restricted_problem` gives the same verdict and metric.

    Claim: let O' hold every object a plan's actions take, every object the goals, the metric and
    the actions name as constants. If no precondition, goal, metric or effect condition quantifies
    over objects, and every ``forall`` effect is as :func:`_effect_sound` requires, then the states
    the plan visits in the problem restricted to O' (its initial values over O' only) are the full
    problem's states restricted to atoms over O'. By induction on the plan: an action's
    preconditions and quantifier-free effects only read and write atoms over its arguments and
    constants (in O'); a ``forall`` instance over objects of O' reads and writes atoms over O' with
    the same values; an instance over a dropped object writes only an atom over that object, which
    no kept atom's value depends on. Goals and the metric read atoms over O'. So applicability,
    the goal test and the metric value agree, and UP's validator gives the same answer on both.

    Checked on the problem's structure (not its objects), cached per action/goal/metric set: true
    for the shipped domains, whose only quantifier is ``observe``'s covering effect
    ``(forall (?q) (when (near ?p ?q) (covered ?q)))``.
    """
    from unified_planning.model import InstantaneousAction, Problem

    key = (id(problem.environment), *(hash(a) for a in problem.actions),
           *(hash(g) for g in problem.goals), *(hash(str(m)) for m in problem.quality_metrics))
    if key in _SOUND:
        return _SOUND[key]
    ok = isinstance(problem, Problem) and not problem.trajectory_constraints \
        and not problem.timed_effects and not problem.timed_goals \
        and not list(getattr(problem, "events", [])) and not list(getattr(problem, "processes", []))
    for f in problem.fluents if ok else []:
        t = f.type
        if (t.is_int_type() or t.is_real_type()) and (t.lower_bound is not None
                                                       or t.upper_bound is not None):
            ok = False  # bounded types become state invariants over every atom
    for a in problem.actions if ok else []:
        if not isinstance(a, InstantaneousAction) or a.simulated_effect is not None \
                or any(_quantified(c) for c in a.preconditions) \
                or not all(_effect_sound(e, a.effects) for e in a.effects):
            ok = False
            break
    ok = ok and not any(_quantified(g) for g in problem.goals)
    for m in problem.quality_metrics if ok else []:
        exprs = [getattr(m, "expression", None), *getattr(m, "costs", {}).values()]
        ok = ok and not any(e is not None and _quantified(e) for e in exprs)
    _SOUND[key] = bool(ok)
    return _SOUND[key]


def plan_objects(problem: Any, plan: Any) -> set[Any]:
    """The objects :func:`restricted_problem` keeps for ``plan``: see :func:`restriction_is_sound`."""
    keep: set[Any] = set()
    for ai in plan.actions:
        keep |= {p.object() for p in ai.actual_parameters if p.is_object_exp()}
    for g in problem.goals:
        keep |= _constants(g)
    for a in problem.actions:
        for c in a.preconditions:
            keep |= _constants(c)
        for e in a.effects:
            keep |= _constants(e.fluent) | _constants(e.value) | _constants(e.condition)
    for m in problem.quality_metrics:
        for e in [getattr(m, "expression", None), *getattr(m, "costs", {}).values()]:
            if e is not None:
                keep |= _constants(e)
    return keep


def restricted_problem(problem: Any, objects: set[Any]) -> Any:
    """A copy of ``problem`` with only ``objects`` and the initial values over them.

    Fluents (with their defaults), actions, goals and metrics are the same objects as in
    ``problem``; nothing is re-parsed or re-substituted. An :class:`~uavmap.pddl.EpisodeProblem`'s
    memoised kind is kept (fewer objects add no feature).
    """
    from unified_planning.model import Problem

    from uavmap.pddl import episode_problem_class

    memo = getattr(problem, "_memo", None)
    new = (episode_problem_class() if memo is not None else Problem)(problem.name, problem.environment)
    defaults = problem.fluents_defaults
    for f in problem.fluents:
        new.add_fluent(f, default_initial_value=defaults.get(f))
    for a in problem.actions:
        new.add_action(a)
    new.add_objects([o for o in problem.all_objects if o in objects])
    for fexp, value in problem.explicit_initial_values.items():
        if all(a.object() in objects for a in fexp.args):
            new.set_initial_value(fexp, value)
    for g in problem.goals:
        new.add_goal(g)
    for m in problem.quality_metrics:
        new.add_quality_metric(m)
    if memo is not None:
        new.memo_kind(memo)  # same actions, goals, metric, defaults: the same kind
    return new


def action_text(ai: Any) -> str:
    """``(name arg ...)`` of a UP action instance."""
    args = " ".join(str(p) for p in ai.actual_parameters)
    return f"({ai.action.name}{' ' + args if args else ''})"


# ---------------------------------------------------------------------------------------------------
# The mission planner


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

    def __init__(self, field: Field, engine: str = "siw", movement: str = "direct",
                 obs_cost_m: float = 3.6, timeout_s: float = 10.0,
                 fallbacks: tuple[str, ...] | list[str] = DEFAULT_FALLBACKS,
                 domains: dict[str, str | Path] | None = None) -> None:
        self.field = field
        self.movement = movement
        self.obs_cost_m = float(obs_cost_m)
        self.timeout_s = float(timeout_s)
        self.domains = {k: Path(v) for k, v in (domains or {}).items()}
        self._gens: dict[str, ProblemGenerator] = {}
        self._engines: dict[str, Any] = {}
        self._variants: dict[str, str | None] = {}
        self._tmp = tempfile.TemporaryDirectory(prefix="uavmap-plan-")
        for v in self.domains:
            self.generator(v)
        self.engine = self._auto() if engine == "auto" else spec_for(engine).name
        installed = set(available_engines())
        self.fallbacks = [f for f in dict.fromkeys(fallbacks) if f != self.engine and f in installed]

    # ------------------------------------------------------------------ pieces
    def generator(self, variant: str) -> ProblemGenerator:
        """The (cached) problem generator of a variant."""
        if variant not in self._gens:
            self._gens[variant] = ProblemGenerator(self.field, self.movement, variant,
                                                   self.obs_cost_m, self.domains.get(variant))
        return self._gens[variant]

    def _probe_kind(self, variant: str) -> Any:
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

    def _auto(self) -> str:
        names = available_engines()
        for n in AUTO_ORDER:
            if n in names and self.variant_for(n):
                return n
        raise InputError("no installed planner supports the uavmap domains", field="--planner")

    def _instance(self, name: str) -> Any:
        if name not in self._engines:
            from unified_planning.shortcuts import OneshotPlanner

            spec = spec_for(name)
            self._engines[name] = OneshotPlanner(name=spec.up_name, params=dict(spec.params) or None)
        return self._engines[name]

    # ------------------------------------------------------------------ one engine call
    def _attempt(self, name: str, state: EpisodeState, timeout: float) -> tuple[_Outcome, str]:
        from unified_planning.engines.pddl_planner import PDDLPlanner

        variant = self.variant_for(name)
        if variant is None:
            return _Outcome("error", None, f"{name} supports neither domain variant"), ""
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
            return _Outcome("error", None, f"{name}: {_one_line(e)}"), variant
        if out.status == "solved":
            ok, _, why = validate(problem, out.plan, restrict_to_plan=True)
            if not ok:
                return _Outcome("error", None, f"{name}: {why}"), variant
        return out, variant

    def check_budget(self, state: EpisodeState, plan: Any) -> tuple[bool, float, list[PlanStep]]:
        """Simulate a plan in metres: within budget with the home reserve after every action?

        Returns
        -------
        (bool, float, list of PlanStep)
            Whether it fits, metres flown, and the executor's steps.
        """
        g = next(iter(self._gens.values()))
        pos, flown, ok = state.position, 0.0, True
        steps: list[PlanStep] = []
        eps = 1e-6 * max(1.0, state.budget_m)
        for ai in plan.actions:
            name = ai.action.name.lower()
            args = [g.plot_of(str(p)) for p in ai.actual_parameters]
            if name == "goto" and len(args) == 2:
                flown += g.flight_m(pos, args[1])
                pos = args[1]
                steps.append(PlanStep("goto", pos))
            elif name == "observe" and args:
                flown += self.obs_cost_m
                steps.append(PlanStep("observe", args[0]))
            else:
                continue
            if flown + g.flight_m(pos, state.home) > state.budget_m + eps:
                ok = False
        return ok, flown, steps

    def _reachable(self, state: EpisodeState) -> list[int]:
        """Goals that could fit the budget alone (fly, observe it or a neighbour, fly home)."""
        g = self.generator(self.variant_for(self.engine) or "numeric")
        out = []
        for goal in state.goals:
            cands = [goal] + [int(q) for q in self.field.neighbours[goal]]
            need = min(g.flight_m(state.position, q) + self.obs_cost_m + g.flight_m(q, state.home)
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
                if out.status == "solved":
                    fits, flown, steps = self.check_budget(st, out.plan)
                    if fits:
                        if name != self.engine:
                            notes.append(f"{self.engine} failed ({last.message}); fell back to {name}")
                        return PlanResult("solved", steps, [action_text(a) for a in out.plan.actions],
                                          flown, name, time.perf_counter() - t0, "; ".join(notes),
                                          list(goals), variant)
                    out = _Outcome("unsolvable", None, f"{name}: plan over budget with the home reserve")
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


# ---------------------------------------------------------------------------------------------------
# Any PDDL pair (``uavmap plan``)


def load_pddl(domain: str | Path, problem: str | Path) -> Any:
    """Check then parse a user's PDDL pair into a unified-planning problem.

    Raises
    ------
    InputError
        Syntax errors, undeclared predicates and unknown objects with file and line.
    """
    info = domain_info(domain)
    check_problem_file(problem, info)
    from unified_planning.io import PDDLReader

    try:
        return PDDLReader(_environment()).parse_problem(str(domain), str(problem))
    except Exception as e:  # noqa: BLE001
        line = getattr(e, "lineno", None)
        raise InputError(f"unified-planning cannot read it: {_one_line(e)}", problem, line) from None


def choose_engine(kind: Any, name: str | None = None) -> str:
    """An engine for a problem kind: ``name`` if it supports it, else the first of :data:`AUTO_ORDER`.

    Raises
    ------
    InputError
        Unknown name, or an engine (or no engine) that supports the problem, naming what is missing.
    """
    if name and name != "auto":
        spec_for(name)
        if not supports(name, kind):
            raise InputError(f"planner {name!r} does not support this problem (lacks "
                             + ", ".join(missing_features(name, kind)) + ")", field="--planner")
        return name
    names = available_engines()
    for n in [*AUTO_ORDER, *names]:
        if n in names and supports(n, kind):
            return n
    raise InputError("no installed planner supports this problem", field="--planner")


def solve_pddl(domain: str | Path, problem: str | Path, planner: str | None = None,
               timeout_s: float = 60.0) -> PlanResult:
    """Solve any PDDL pair with any engine; the plan is validated, its cost is the metric's value.

    Parameters
    ----------
    domain, problem : str or Path
        PDDL files (any vocabulary; the uavmap one is not required).
    planner : str, optional
        An engine name; default: chosen from the problem's kind.
    timeout_s : float
        Time limit.

    Returns
    -------
    PlanResult
        ``steps`` is empty (the objects need not be plots); ``actions`` holds the plan.
    """
    from unified_planning.engines.pddl_planner import PDDLPlanner
    from unified_planning.shortcuts import OneshotPlanner

    t0 = time.perf_counter()
    pb = load_pddl(domain, problem)
    name = choose_engine(effective_kind(pb), planner)
    spec = spec_for(name)
    try:
        engine = OneshotPlanner(name=spec.up_name, params=dict(spec.params) or None)
    except Exception as e:  # noqa: BLE001
        return PlanResult("error", engine=name, seconds=time.perf_counter() - t0,
                          message=f"{name} cannot start: {_one_line(e)}")
    if isinstance(engine, PDDLPlanner):
        out = solve_files(engine, pb, domain, problem, timeout_s)
    else:
        out = solve_in_process(engine, pb, timeout_s)
    cost = math.nan
    if out.status == "solved":
        ok, metric, why = validate(pb, out.plan)
        if not ok:
            out = _Outcome("error", None, f"{name}: {why}")
        else:
            cost = metric if metric is not None else float(len(out.plan.actions))
    actions = [action_text(a) for a in out.plan.actions] if out.status == "solved" else []
    return PlanResult(out.status, [], actions, cost, name, time.perf_counter() - t0, out.message)


def _one_line(e: BaseException) -> str:
    s = " ".join(str(e).split())
    return s or type(e).__name__


def engine_table() -> list[dict[str, Any]]:
    """Installed engines: our name, UP name, the variant the bridge hands it, and a description."""
    probe = Planner.__new__(Planner)
    probe.field = Field.grid(3, 3, 3.0)
    probe.movement, probe.obs_cost_m, probe.domains = "direct", 3.6, {}
    probe._gens, probe._variants = {}, {}
    rows = []
    for name in available_engines():
        spec = PRESETS.get(name) or EngineSpec(name, name)
        try:
            variant = probe.variant_for(name)
        except Exception:  # noqa: BLE001
            variant = None
        rows.append({"name": name, "up_name": spec.up_name, "variant": variant,
                     "about": spec.about or engine_class(name).__name__})
    return rows
