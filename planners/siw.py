"""``SIWEngine``: the in-house Serialized Iterated Width planner as a unified-planning engine.

Registered as ``"siw"`` (SIW + improvement phase) and ``"iw"`` (a single IW(1..2)
on the whole goal) by :func:`planners.register`; ``import planners`` registers
them on the default environment.

Examples
--------
>>> import planners  # doctest: +SKIP
>>> from unified_planning.shortcuts import OneshotPlanner  # doctest: +SKIP
>>> with OneshotPlanner(name="siw", params={"improve": True}) as planner:  # doctest: +SKIP
...     result = planner.solve(problem, timeout=5.0)
"""

from __future__ import annotations

import contextlib
import gc
import sys
import threading
import time
from collections.abc import Callable, Iterator
from typing import IO, Any

import unified_planning as up
from unified_planning.engines import Credits, Engine, PlanGenerationResult
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.mixins import OneshotPlannerMixin
from unified_planning.engines.results import LogLevel, LogMessage
from unified_planning.model import ProblemKind
from unified_planning.plans import ActionInstance, SequentialPlan

from planners.fast import FastTask
from planners.grounding import GroundingError, GroundingTimeout, NeedsCompilation, TaskCache, time_limit
from planners.search import solve, warm_up

CREDITS = Credits(
    name="siw",
    author="uavmap",
    contact="uavmap maintainers",
    website="https://github.com/",
    license="MIT",
    short_description="Serialized Iterated Width (Lipovetzky & Geffner 2012) with numeric budget pruning.",
    long_description="IW(k)/SIW over grounded STRIPS + linear numeric tasks; states violating numeric "
                     "constraints are pruned; anytime beam search over subgoal serialisations "
                     "as an improvement phase.",
)

#: Groundings shared by every engine instance of the process (episodes of one mission hit it).
DEFAULT_CACHE = TaskCache(size=4)


def _kind() -> ProblemKind:
    kind = ProblemKind(version=2)
    kind.set_problem_class("ACTION_BASED")
    kind.set_typing("FLAT_TYPING")
    kind.set_typing("HIERARCHICAL_TYPING")
    kind.set_problem_type("SIMPLE_NUMERIC_PLANNING")
    kind.set_problem_type("GENERAL_NUMERIC_PLANNING")
    # disjunctions and quantifiers are compiled away by unified-planning's compilers before grounding
    for c in ("NEGATIVE_CONDITIONS", "EQUALITIES", "DISJUNCTIVE_CONDITIONS", "EXISTENTIAL_CONDITIONS",
              "UNIVERSAL_CONDITIONS"):
        kind.set_conditions_kind(c)
    for e in ("CONDITIONAL_EFFECTS", "INCREASE_EFFECTS", "DECREASE_EFFECTS", "FORALL_EFFECTS",
              "STATIC_FLUENTS_IN_NUMERIC_ASSIGNMENTS", "FLUENTS_IN_NUMERIC_ASSIGNMENTS"):
        kind.set_effects_kind(e)
    for f in ("INT_FLUENTS", "REAL_FLUENTS"):
        kind.set_fluents_type(f)
    kind.set_numbers("CONTINUOUS_NUMBERS")
    kind.set_numbers("DISCRETE_NUMBERS")
    kind.set_numbers("BOUNDED_TYPES")
    kind.set_initial_state("UNDEFINED_INITIAL_NUMERIC")
    kind.set_constraints_kind("STATE_INVARIANTS")
    # not FINAL_VALUE: unified-planning's kind has one feature for a final value minimised and
    # maximised, and siw searches for the first only (SIWEngine.MINIMISES_FINAL_VALUE)
    for q in ("ACTIONS_COST", "PLAN_LENGTH"):
        kind.set_quality_metrics(q)
    for q in ("STATIC_FLUENTS_IN_ACTIONS_COST", "FLUENTS_IN_ACTIONS_COST", "INT_NUMBERS_IN_ACTIONS_COST",
              "REAL_NUMBERS_IN_ACTIONS_COST"):
        kind.set_actions_cost_kind(q)
    return kind


class SIWEngine(Engine, OneshotPlannerMixin):
    """Serialized Iterated Width as a unified-planning one-shot planner.

    Parameters
    ----------
    improve : bool
        Run the improvement phases after the first plan (default true): an anytime, cost-bounded
        beam search over SIW's subgoal serialisations (:func:`planners.search.beam_improve`), then
        local re-planning over windows and action elimination (:func:`planners.search.shorten`).
    improve_s : float or None
        Optional wall-clock cap of the improvement phase, seconds (default none: the phase is bounded
        by its work budget, so a plan does not depend on machine load; the search timeout caps it too).
    max_k : int
        Largest width of IW per subgoal (default 1; the ``"iw"`` engine: 2).
    bfws_nodes : int
        Node limit of the BFWS(f5) search for a subgoal IW misses (default 400,000; 0: IW only).
    fallback : bool
        Run a complete greedy best-first search when SIW fails (default true).
    serialize : bool
        SIW (true, default) or plain IW on the whole goal (false; the ``"iw"`` engine).
    cache : TaskCache or None
        Groundings to share; default the module-wide :data:`DEFAULT_CACHE`.
    """

    def __init__(self, improve: bool = True, max_k: int = 1, fallback: bool = True, serialize: bool = True,
                 cache: TaskCache | None = None, improve_s: float | None = None, bfws_nodes: int = 400_000,
                 **options: Any) -> None:
        Engine.__init__(self)
        OneshotPlannerMixin.__init__(self)
        self.improve = bool(improve)
        self.improve_s = None if improve_s is None else float(improve_s)
        self.max_k = int(max_k)
        self.bfws_nodes = int(bfws_nodes) or None
        self.fallback = bool(fallback)
        self.serialize = bool(serialize)
        self.cache = cache if cache is not None else DEFAULT_CACHE
        warm_up()

    @property
    def name(self) -> str:
        """Engine name."""
        return "siw" if self.serialize else "iw"

    @staticmethod
    def supported_kind() -> ProblemKind:
        """Problem features this engine plans for."""
        return _kind()

    #: A minimised final value (``(:metric minimize (flown))``) is searched for (cost-ordered IW, the
    #: beam), though :meth:`supported_kind` does not claim ``FINAL_VALUE``, which would claim a
    #: maximised one too: a maximised value is refused (``net-benefit`` searches for it).
    MINIMISES_FINAL_VALUE = True

    @staticmethod
    def supports(problem_kind: ProblemKind) -> bool:
        """Whether ``problem_kind`` is within :meth:`supported_kind`."""
        return problem_kind <= SIWEngine.supported_kind()

    def refusal(self, problem: Any) -> str:
        """Why this engine does not plan for ``problem`` ('' when it does)."""
        extra = set(problem.kind.features) - set(_kind().features)
        maximised = [m for m in problem.quality_metrics if m.is_maximize_expression_on_final_state()]
        if maximised:
            return (f"not modelled by {self.name}: {maximised[0]} (it searches for the first plan "
                    "reaching the goal, not for a final value to maximise; net-benefit does)")
        extra.discard("FINAL_VALUE")  # minimised: searched for
        return f"not modelled by {self.name}: {', '.join(sorted(extra))}" if extra else ""

    @staticmethod
    def satisfies(optimality_guarantee: Any) -> bool:
        """SIW gives no optimality guarantee."""
        return False

    @staticmethod
    def get_credits(**kwargs: Any) -> Credits:
        """Engine credits."""
        return CREDITS

    def solve(self, problem: up.model.AbstractProblem,
              heuristic: Callable[[up.model.state.State], float | None] | None = None,
              timeout: float | None = None, output_stream: IO[str] | None = None,
              warm_start_plan: Any = None, **kwargs: Any) -> PlanGenerationResult:
        """Plan for ``problem`` within ``timeout`` seconds (unified-planning's ``solve``).

        unified-planning's own ``solve`` computes ``problem.kind`` and checks it before the engine
        starts its clock; here the check (:meth:`refusal`, which tells a minimised final value from
        a maximised one) runs inside the time limit, like every other step before the search.

        Raises
        ------
        unified_planning.exceptions.UPUsageError
            For a problem this engine does not model, when ``error_on_failed_checks`` is set.
        """
        if self.error_on_failed_checks and not self.skip_checks:
            why = self.refusal(problem)
            if why:
                raise up.exceptions.UPUsageError(why)
        return self._solve(problem, heuristic, timeout, output_stream)

    def _solve(self, problem: up.model.AbstractProblem,
               heuristic: Callable[[up.model.state.State], float | None] | None = None,
               timeout: float | None = None, output_stream: IO[str] | None = None) -> PlanGenerationResult:
        with _no_full_collection():
            return self._plan(problem, timeout, output_stream)

    def _plan(self, problem: up.model.AbstractProblem, timeout: float | None,
              output_stream: IO[str] | None) -> PlanGenerationResult:
        """:meth:`_solve`: every step before the search within the limit, then the search."""
        start = time.perf_counter()
        deadline = None if timeout is None else start + timeout

        def left() -> float | None:
            return None if deadline is None else deadline - time.perf_counter()

        compiled = None
        try:
            with _time_limit(left()):
                why = self.refusal(problem)  # problem.kind: pure Python, a walk of every expression
            if why:
                return _result(Status.UNSUPPORTED_PROBLEM, self.name, why)
            with time_limit(left()):  # grounding checks its clock itself (a profile hook costs 5x)
                try:
                    task = self.cache.task(problem, goal_clauses=True)
                except NeedsCompilation as need:
                    with _time_limit(left()):
                        compiled = _compile(problem, need.kinds)
                    task = self.cache.task(compiled[0])
            with _time_limit(left()):
                FastTask(task)  # the search's packing of the actions (cached for the search)
        except (_OutOfTime, GroundingTimeout):
            return _result(Status.TIMEOUT, self.name,
                           f"grounding (and compiling) took the whole {timeout:.3g} s")
        except GroundingError as err:
            return _result(Status.UNSUPPORTED_PROBLEM, self.name, str(err))
        except Exception as err:  # noqa: BLE001 - an engine reports, never raises
            return _result(Status.INTERNAL_ERROR, self.name, f"grounding: {err!r}")
        ground_s = time.perf_counter() - start
        remaining = None if timeout is None else max(0.0, timeout - ground_s)
        try:
            res = solve(task, remaining, improve_plan=self.improve, max_k=self.max_k,
                        serialize=self.serialize, fallback=self.fallback, improve_s=self.improve_s,
                        bfws_nodes=self.bfws_nodes)
        except Exception as err:  # noqa: BLE001
            return _result(Status.INTERNAL_ERROR, self.name, f"search: {err!r}")
        total = time.perf_counter() - start
        logs = [LogMessage(LogLevel.WARNING, note) for note in task.notes]
        logs += [LogMessage(LogLevel.INFO, line) for line in res.log]
        if output_stream is not None:
            output_stream.write("\n".join(res.log) + "\n")
        metrics = {"engine_internal_time": f"{total:.6f}", "grounding_time": f"{ground_s:.6f}",
                   "search_time": f"{total - ground_s:.6f}",
                   "expanded": str(res.expanded), "generated": str(res.generated), "cost": f"{res.cost:.6f}"}
        if res.status == "solved":
            if compiled is None:
                plan = self._to_plan(problem, task, res.plan)
            else:
                plan = self._to_plan(compiled[0], task, res.plan).replace_action_instances(compiled[1])
            if compiled is not None or task.adl:
                why = _invalid(problem, plan)  # compiled or put in normal form: check on the original
                if why:
                    logs.append(LogMessage(LogLevel.ERROR, f"plan refused by the validator: {why}"))
                    return PlanGenerationResult(Status.INTERNAL_ERROR, None, self.name, metrics, logs)
            return PlanGenerationResult(Status.SOLVED_SATISFICING, plan, self.name, metrics, logs)
        if res.status == "timeout":
            return PlanGenerationResult(Status.TIMEOUT, None, self.name, metrics, logs)
        status = Status.UNSOLVABLE_PROVEN if res.complete else Status.UNSOLVABLE_INCOMPLETELY
        return PlanGenerationResult(status, None, self.name, metrics, logs)

    @staticmethod
    def _to_plan(problem: Any, task: Any, plan: list[int]) -> SequentialPlan:
        """Map ground action ids back to the problem's actions and objects."""
        steps = []
        for i in plan:
            a = task.actions[i]
            if a.name.startswith("#"):  # a synthetic goal-clause action (planners.grounding)
                continue
            steps.append(ActionInstance(problem.action(a.name), tuple(problem.object(n) for n in a.args)))
        return SequentialPlan(steps, problem.environment)


class _OutOfTime(BaseException):
    """The time limit passed before the search (a ``BaseException``: no ``except Exception`` of
    unified-planning's compilers swallows it)."""


@contextlib.contextmanager
def _time_limit(seconds: float | None) -> Iterator[None]:
    """Raise :class:`_OutOfTime` in the block once ``seconds`` have passed, in any thread.

    unified-planning's compilers and its kind computation are pure Python that checks no clock (a
    disjunction removed from a large quantified condition can take minutes). A profile hook of
    this thread (``sys.setprofile``) reads the clock at every Python call and raises there: no
    signal (main thread only) and no timer thread (starved for seconds on a loaded machine). When
    a profiler is already installed (``cProfile``), it is left alone and the block runs unguarded.
    """
    if seconds is None or sys.getprofile() is not None:
        yield
        return
    if seconds <= 0:
        raise _OutOfTime
    at = time.perf_counter() + seconds
    clock = time.perf_counter

    def hook(frame: Any, event: str, arg: Any) -> None:
        if event == "call" and clock() > at:
            raise _OutOfTime

    sys.setprofile(hook)
    try:
        yield
    finally:
        sys.setprofile(None)


class _Collector:
    """Engine calls in progress and the collector thresholds they found."""

    lock = threading.Lock()
    users = 0
    saved: tuple[int, ...] = (700, 10, 10)


@contextlib.contextmanager
def _no_full_collection() -> Iterator[None]:
    """No full (generation-2) garbage collection in the block: one pass over every object of a
    large problem takes 0.2-0.7 s, uninterruptible, and lands wherever the grounding's
    allocations trigger it. Younger generations are still collected; the thresholds are restored
    when the last engine call of the process leaves."""
    with _Collector.lock:
        if _Collector.users == 0:
            _Collector.saved = gc.get_threshold()
            gc.set_threshold(_Collector.saved[0], _Collector.saved[1], 1 << 30)
        _Collector.users += 1
    try:
        yield
    finally:
        with _Collector.lock:
            _Collector.users -= 1
            if _Collector.users == 0:
                gc.set_threshold(*_Collector.saved)


def _result(status: Status, name: str, message: str) -> PlanGenerationResult:
    return PlanGenerationResult(status, None, name, log_messages=[LogMessage(LogLevel.ERROR, message)])


def _compile(problem: Any, kinds: tuple[str, ...]) -> tuple[Any, Callable[[Any], Any]]:
    """Apply unified-planning's compilers ``kinds`` (those the problem needs) in order.

    Returns
    -------
    (Problem, callable)
        The compiled problem and the map from its action instances back to the original's.

    Raises
    ------
    GroundingError
        When a compiler cannot take the problem.
    """
    from unified_planning.engines import CompilationKind
    from unified_planning.engines.compilers import (
        DisjunctiveConditionsRemover,
        QuantifiersRemover,
        StateInvariantsRemover,
    )

    compilers = {"STATE_INVARIANTS_REMOVING": StateInvariantsRemover,
                 "QUANTIFIERS_REMOVING": QuantifiersRemover,
                 "DISJUNCTIVE_CONDITIONS_REMOVING": DisjunctiveConditionsRemover}
    backs: list[Callable[[Any], Any]] = []
    for name in kinds:
        compiler = compilers[name]()
        if not compiler.supports(problem.kind):
            raise GroundingError(f"{name.lower()}: unified-planning's compiler cannot take this problem")
        result = compiler.compile(problem, CompilationKind[name])
        problem = result.problem
        backs.append(result.map_back_action_instance)

    def back(ai: Any) -> Any:
        for f in reversed(backs):
            if ai is None:
                return None
            ai = f(ai)
        return ai

    return problem, back


def _invalid(problem: Any, plan: SequentialPlan) -> str:
    """Why unified-planning's validator refuses ``plan`` ('' when it accepts it)."""
    from unified_planning.engines.plan_validator import SequentialPlanValidator

    validator = SequentialPlanValidator()
    validator.skip_checks = True
    try:
        result = validator.validate(problem, plan)
    except Exception as err:  # noqa: BLE001 - a validator that cannot check is not a refusal
        return "" if "undefined" in str(err).lower() else repr(err)
    return "" if result.status.name == "VALID" else str(getattr(result, "reason", None) or result.status.name)


class IWEngine(SIWEngine):
    """Plain IW(1..max_k) on the whole goal (no serialisation): the ``"iw"`` engine."""

    def __init__(self, **options: Any) -> None:
        options.setdefault("serialize", False)
        options.setdefault("improve", False)
        options.setdefault("max_k", 2)
        super().__init__(**options)

    @property
    def name(self) -> str:
        """Engine name."""
        return "iw"
