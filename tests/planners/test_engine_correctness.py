"""Correctness of the SIW engine on the features it claims (each a few lines of unified-planning).

Every answer is checked against unified-planning's own validator or against the problem's
definition: a cached grounding never changes an answer, bounded types are honoured, numeric
conditions are decided exactly, and what is not modelled is refused, never "proven unsolvable".
"""

from __future__ import annotations

import sys
import time
from fractions import Fraction
from pathlib import Path

import unified_planning.shortcuts as ups
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.plan_validator import SequentialPlanValidator
from unified_planning.io import PDDLReader

from planners.grounding import TaskCache, ground
from planners.search import Compiled, iw_plan, solve
from planners.siw import IWEngine, SIWEngine

sys.path.insert(0, str(Path(__file__).parent))
import ipc  # noqa: E402

ups.get_environment().credits_stream = None


def _run(problem, engine=SIWEngine, timeout=10.0, **options):
    return engine(**options)._solve(problem, timeout=timeout)


def _valid(problem, plan) -> bool:
    validator = SequentialPlanValidator()
    validator.skip_checks = True
    return validator.validate(problem, plan).status.name == "VALID"


def _flag_problem(default: bool):
    """``go(t)`` needs the static ``ok(t)``, whose value comes only from the fluent's default."""
    t = ups.UserType("T")
    ok = ups.Fluent("ok", ups.BoolType(), t=t)
    done = ups.Fluent("done")
    problem = ups.Problem("flags")
    problem.add_fluent(ok, default_initial_value=default)
    problem.add_fluent(done, default_initial_value=False)
    problem.add_objects([ups.Object("o1", t), ups.Object("o2", t)])
    go = ups.InstantaneousAction("go", t=t)
    go.add_precondition(ok(go.parameter("t")))
    go.add_effect(done, True)
    problem.add_action(go)
    problem.add_goal(done)
    return problem


def test_cache_keys_on_static_defaults():
    """Two problems differing only in a static fluent's default never share a grounding."""
    cache = TaskCache()
    yes, no = _flag_problem(True), _flag_problem(False)
    first = _run(yes, cache=cache)
    second = _run(no, cache=cache)
    third = _run(yes, cache=cache)
    assert first.status == third.status == Status.SOLVED_SATISFICING and _valid(yes, first.plan)
    assert second.status == Status.UNSOLVABLE_PROVEN  # no object is ok: truly unsolvable
    assert cache.misses == 2 and cache.hits == 1


def test_bounded_int_is_honoured():
    """``x: int[0,5] = 3`` and only ``x += 4``: no plan (the jump leaves the bounds)."""
    x = ups.Fluent("x", ups.IntType(0, 5))
    problem = ups.Problem("bounded")
    problem.add_fluent(x, default_initial_value=3)
    jump = ups.InstantaneousAction("jump")
    jump.add_increase_effect(x, 4)
    problem.add_action(jump)
    problem.add_goal(ups.GE(x, 6))
    assert _run(problem).status == Status.UNSOLVABLE_PROVEN
    step = ups.InstantaneousAction("step")
    step.add_increase_effect(x, 1)
    problem.add_action(step)
    problem.clear_goals()
    problem.add_goal(ups.GE(x, 5))
    res = _run(problem)
    assert res.status == Status.SOLVED_SATISFICING and _valid(problem, res.plan)


def _threshold_problem(offset: Fraction, start: Fraction, limit: Fraction):
    """One action ``step`` applicable when ``y + offset <= limit``; goal: ``done``."""
    y = ups.Fluent("y", ups.RealType())
    done = ups.Fluent("done")
    problem = ups.Problem("exact")
    problem.add_fluent(y, default_initial_value=start)
    problem.add_fluent(done, default_initial_value=False)
    step = ups.InstantaneousAction("step")
    step.add_precondition(ups.LE(ups.Plus(y, offset), limit))
    step.add_effect(done, True)
    problem.add_action(step)
    problem.add_goal(done)
    return problem


def test_numeric_conditions_are_exact():
    # 1 + 1e-10 <= 1 is false: a tolerance of 1e-9 accepted it and returned an invalid plan
    refused = _threshold_problem(Fraction(1, 10 ** 10), Fraction(1), Fraction(1))
    assert _run(refused).status in (Status.UNSOLVABLE_PROVEN, Status.UNSOLVABLE_INCOMPLETELY)
    # 1/10 + 2/10 <= 3/10 holds exactly, though 0.1 + 0.2 > 0.3 in floating point
    held = _threshold_problem(Fraction(2, 10), Fraction(1, 10), Fraction(3, 10))
    res = _run(held)
    assert res.status == Status.SOLVED_SATISFICING and _valid(held, res.plan)


def test_numeric_goal_on_a_fluent_no_action_touches():
    z = ups.Fluent("z", ups.IntType())
    h = ups.Fluent("h")
    problem = ups.Problem("untouched")
    problem.add_fluent(z, default_initial_value=2)
    problem.add_fluent(h, default_initial_value=False)
    act = ups.InstantaneousAction("act")
    act.add_effect(h, True)
    problem.add_action(act)
    problem.add_goal(h)
    problem.add_goal(ups.GE(z, 1))
    res = _run(problem)
    assert res.status == Status.SOLVED_SATISFICING and _valid(problem, res.plan)
    problem.clear_goals()
    problem.add_goal(ups.GE(z, 5))
    assert _run(problem).status == Status.UNSOLVABLE_PROVEN


def test_final_value_minimised_not_maximised_and_undefined_numeric():
    w = ups.Fluent("w", ups.IntType(0, 10))
    u = ups.Fluent("u", ups.IntType())  # never given a value: UNDEFINED_INITIAL_NUMERIC
    h = ups.Fluent("h")
    problem = ups.Problem("maximise")
    problem.add_fluent(w, default_initial_value=0)
    problem.add_fluent(u)
    problem.add_fluent(h, default_initial_value=False)
    inc = ups.InstantaneousAction("inc")
    inc.add_precondition(ups.LT(w, 10))
    inc.add_increase_effect(w, 1)
    bad = ups.InstantaneousAction("bad")  # reads the undefined u: never applicable
    bad.add_precondition(ups.GE(u, 0))
    bad.add_effect(h, True)
    done = ups.InstantaneousAction("done")
    done.add_precondition(ups.GE(w, 2))
    done.add_effect(h, True)
    problem.add_actions([inc, bad, done])
    problem.add_goal(h)
    problem.add_quality_metric(ups.MinimizeExpressionOnFinalState(w))
    res = _run(problem)  # a minimised final value is searched for, though the kind does not claim it
    assert res.status == Status.SOLVED_SATISFICING and _valid(problem, res.plan)
    assert [a.action.name for a in res.plan.actions] == ["inc", "inc", "done"]
    # B3: a maximised one is not searched for (the first plan reaching the goal would be returned):
    # refused, and not claimed, so unified-planning's factory never picks siw or iw for it
    problem.clear_quality_metrics()
    problem.add_quality_metric(ups.MaximizeExpressionOnFinalState(w))
    assert not SIWEngine.supports(problem.kind) and not IWEngine.supports(problem.kind)
    for engine in (SIWEngine, IWEngine):
        res = _run(problem, engine)
        assert res.status == Status.UNSUPPORTED_PROBLEM and "maximi" in res.log_messages[0].message
    from unified_planning.exceptions import UPNoSuitableEngineAvailableException

    try:  # here none of the installed engines takes it (bounded types and a maximised value)
        with ups.OneshotPlanner(problem_kind=problem.kind) as chosen:
            assert chosen.name not in ("siw", "iw")
    except UPNoSuitableEngineAvailableException:
        pass


def test_processes_are_unsupported_through_solve():
    from unified_planning.test.examples import get_example_problems

    problem = get_example_problems()["boiling_water"].problem
    with ups.OneshotPlanner(name="siw") as planner:
        planner.error_on_failed_checks = False  # warn and run anyway, as UP's default factory does
        res = planner.solve(problem, timeout=5.0)
    assert res.status == Status.UNSUPPORTED_PROBLEM


def test_iw2_solves_gripper_where_iw1_cannot():
    """Gripper needs width 2 (the robot's room and a carried ball): IW(1) fails, IW(2) plans."""
    problem = PDDLReader().parse_problem_string(*ipc.gripper(4))
    task = ground(problem)
    assert iw_plan(Compiled(task), max_k=1) is None
    res = _run(problem, IWEngine)
    assert res.status == Status.SOLVED_SATISFICING and _valid(problem, res.plan)


def test_time_limit_respected():
    """A problem SIW cannot finish in 1 s comes back as TIMEOUT within about that time (100 blocks: the
    portfolio's numeric greedy search solves 60 in about 0.9 s on an idle machine, too close to 1 s)."""
    from planners.search import warm_up

    problem = PDDLReader().parse_problem_string(*ipc.blocksworld(100, seed=3))
    task = TaskCache().task(problem)
    warm_up()  # loading the compiled kernels is not search time (solve starts its clock after it)
    start = time.perf_counter()
    res = solve(task, timeout=1.0)
    elapsed = time.perf_counter() - start
    assert res.status == "timeout", res.log
    assert elapsed < 2.0



def _solve_in_thread(problem, timeout: float):
    """A fresh engine's answer to ``problem`` in another thread (no signal timer there), and its seconds."""
    import threading

    engine = SIWEngine(cache=TaskCache(size=1))
    out: list = []

    def run() -> None:
        start = time.perf_counter()
        out.append((engine._solve(problem, timeout=timeout).status, time.perf_counter() - start))

    worker = threading.Thread(target=run)
    worker.start()
    worker.join(30.0)
    return out[0]


def test_time_limit_respected_while_grounding_in_another_thread():
    """No signal timer outside the main thread: the grounding checks the limit itself."""
    problem = PDDLReader().parse_problem_string(*ipc.logistics(8, 4, 20, 3, seed=1))  # 15,296 actions
    status, elapsed = _solve_in_thread(problem, 0.2)
    assert status == Status.TIMEOUT
    assert elapsed < 0.9


def _dnf_problem(n: int, compiled: bool = False):
    """``go`` needs ``forall x, y: p(x) or q(y) or not p(y)`` over ``n`` objects: unified-planning's
    compilers (quantifiers, then disjunctions to DNF) take minutes for ``n = 3``; our grounder puts
    each ground condition in normal form itself in a millisecond. ``compiled``: ``go`` also
    increases a counter when ``done or other``, a numeric effect under a disjunction, which the
    grounder leaves to unified-planning's compilers (the whole problem, ``go``'s precondition too)."""
    t = ups.UserType("T")
    p, q = ups.Fluent("p", ups.BoolType(), x=t), ups.Fluent("q", ups.BoolType(), x=t)
    done, other = ups.Fluent("done"), ups.Fluent("other")
    problem = ups.Problem("dnf")
    problem.add_fluent(p, default_initial_value=False)
    problem.add_fluent(q, default_initial_value=True)
    problem.add_fluent(done, default_initial_value=False)
    problem.add_fluent(other, default_initial_value=False)
    problem.add_objects([ups.Object(f"o{i}", t) for i in range(n)])
    go = ups.InstantaneousAction("go")
    x, y = ups.Variable("x", t), ups.Variable("y", t)
    go.add_precondition(ups.Forall(ups.Or(p(x), q(y), ups.Not(p(y))), x, y))
    go.add_effect(done, True)
    go.add_effect(other, True)
    if compiled:
        count = ups.Fluent("count", ups.IntType())
        problem.add_fluent(count, default_initial_value=0)
        go.add_increase_effect(count, 1, condition=ups.Or(done, other))
    problem.add_action(go)
    problem.add_goal(done)
    return problem


def test_time_limit_respected_while_compiling_in_another_thread():
    """B4: unified-planning's compilers, in a thread (no signal timer), stop at the limit too."""
    status, elapsed = _solve_in_thread(_dnf_problem(3, compiled=True), 0.3)
    assert status == Status.TIMEOUT
    assert elapsed < 0.9


def test_quantified_disjunction_grounded_without_the_compilers():
    """The precondition that takes unified-planning's compilers minutes is grounded directly (its
    normal form per ground action), solved well within the limit, and the plan is valid."""
    problem = _dnf_problem(3)
    start = time.perf_counter()
    with ups.OneshotPlanner(name="siw") as planner:
        res = planner.solve(problem, timeout=10)
    assert res.status == Status.SOLVED_SATISFICING
    assert time.perf_counter() - start < 5
    assert [a.action.name for a in res.plan.actions] == ["go"]
    validator = SequentialPlanValidator()
    assert validator.validate(problem, res.plan).status.name == "VALID"


BATTERY_DOMAIN = """(define (domain uav-battery)
  (:requirements :typing :numeric-fluents :negative-preconditions)
  (:types plot)
  (:predicates (at ?p - plot) (observed ?p - plot) (link ?p ?q - plot) (home ?p - plot))
  (:functions (battery) (capacity) (dist ?p ?q - plot) (flown))
  (:action goto :parameters (?from ?to - plot)
    :precondition (and (at ?from) (link ?from ?to) (>= (battery) (dist ?from ?to)))
    :effect (and (not (at ?from)) (at ?to) (decrease (battery) (dist ?from ?to))
                 (increase (flown) (dist ?from ?to))))
  (:action swap :parameters (?p - plot)
    :precondition (and (at ?p) (home ?p))
    :effect (assign (battery) (capacity)))
  (:action observe :parameters (?p - plot)
    :precondition (and (at ?p) (not (observed ?p)))
    :effect (observed ?p)))
"""


def _battery_problem(n: int) -> str:
    plots = [f"p{i}" for i in range(n)]
    # a star around home: one battery flies out to a plot and back
    links = [f"(link {a} {b}) (= (dist {a} {b}) 10)" for i in range(1, n) for a, b in (("p0", f"p{i}"),
                                                                                    (f"p{i}", "p0"))]
    goals = " ".join(f"(observed p{i})" for i in range(1, n))
    return (f"(define (problem swap) (:domain uav-battery) (:objects {' '.join(plots)} - plot)\n"
            f"  (:init (at p0) (home p0) (= (battery) 20) (= (capacity) 20) (= (flown) 0)\n"
            f"         {' '.join(links)})\n"
            f"  (:goal (and {goals})) (:metric minimize (flown)))\n")


def test_battery_swap_is_visible_to_novelty():
    """A UAV that must swap its battery at home between plots: SIW plans it without the fallback.

    Each plot is a return trip from home on one battery, so the UAV must fly home and swap before
    the next plot.

    With novelty on facts only, the state after a swap (no new fact) is pruned and every subgoal
    beyond the first needs the complete search; numeric progress (battery back to full) is novel.
    """
    problem = PDDLReader().parse_problem_string(BATTERY_DOMAIN, _battery_problem(6))
    task = ground(problem)
    res = solve(task, timeout=20.0)
    assert res.status == "solved" and "width-based search failed" not in res.log, res.log
    plan = SIWEngine._to_plan(problem, task, res.plan)
    assert _valid(problem, plan)
    assert sum(1 for a in plan.actions if a.action.name == "swap") >= 4
