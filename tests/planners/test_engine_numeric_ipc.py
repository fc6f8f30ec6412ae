"""SIW on IPC 2023 numeric instances and on the semantics of undefined values (issue 26, B0 and B1).

The instances in ``data/ipc2023/`` are copies of the competition's files (repository
ipc2023-numeric/ipc2023-dataset, commit 0799944d): ``fo-counters`` pfile2, whose ``(total-cost)``
has no initial value and no metric, and ``tpp`` pfile1, whose ``(drive-cost ?from ?to)`` is
undefined between places that are not connected. Every plan is checked by unified-planning's
``SequentialPlanValidator``.
"""

from __future__ import annotations

from pathlib import Path

import unified_planning.shortcuts as ups
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.plan_validator import SequentialPlanValidator
from unified_planning.io import PDDLReader

import planners  # noqa: F401  (registers siw)
from planners.grounding import TaskCache, ground, write_only_fluents

ups.get_environment().credits_stream = None
DATA = Path(__file__).parent / "data" / "ipc2023"


def _read(domain: str, instance: str):
    return PDDLReader().parse_problem(str(DATA / domain / "domain.pddl"), str(DATA / domain / instance))


def _status(problem, plan) -> str:
    validator = SequentialPlanValidator()
    validator.skip_checks = True
    return validator.validate(problem, plan).status.name


def test_fo_counters_pfile2_is_solved_not_proven_unsolvable():
    """B0: five actions solve pfile2 (raise two rates, increment two counters).

    ``(total-cost)`` is only increased, never read, and has no initial value: unified-planning's
    validator refuses any action updating it, IPC planners start it at 0. siw plans as they do and
    says so; the plan is valid once ``(total-cost)`` is given its conventional 0.
    """
    problem = _read("fo-counters", "pfile2.pddl")
    assert write_only_fluents(problem) == {"total-cost"}
    with ups.OneshotPlanner(name="siw") as planner:
        res = planner.solve(problem, timeout=20.0)
    assert res.status == Status.SOLVED_SATISFICING, [m.message for m in res.log_messages]
    assert len(res.plan.actions) <= 6
    assert any("total-cost" in m.message and "0" in m.message for m in res.log_messages)
    assert _status(problem, res.plan) == "INVALID"  # as read: (total-cost) is undefined
    problem.set_initial_value(problem.fluent("total-cost")(), 0)
    assert _status(problem, res.plan) == "VALID"


def test_write_only_fluent_read_by_a_goal_is_kept():
    """A fluent some goal reads is not write-only, and the grounding that drops it is not shared."""
    problem = _read("fo-counters", "pfile2.pddl")
    cost = problem.fluent("total-cost")
    problem.set_initial_value(cost(), 0)
    cache = TaskCache()
    free = cache.task(problem)
    problem.add_goal(ups.LE(cost(), 6))  # five actions are needed
    bounded = cache.task(problem)
    assert cache.misses == 2
    assert "(total-cost)" not in free.numeric_names and "(total-cost)" in bounded.numeric_names
    with ups.OneshotPlanner(name="siw") as planner:
        res = planner.solve(problem, timeout=20.0)
    assert res.status == Status.SOLVED_SATISFICING and _status(problem, res.plan) == "VALID"


def test_tpp_pfile1_undefined_drive_cost_is_inapplicable():
    """B1: ``drive`` between places without a ``drive-cost`` is inapplicable, not a refusal."""
    problem = _read("tpp", "pfile1.pddl")
    task = ground(problem, reachability=False)
    assert not any(a.name == "drive" and a.args[1] == a.args[2] for a in task.actions)
    assert any("never set" in note for note in task.notes)
    with ups.OneshotPlanner(name="siw") as planner:
        res = planner.solve(problem, timeout=20.0)
    assert res.status == Status.SOLVED_SATISFICING, [m.message for m in res.log_messages]
    assert _status(problem, res.plan) == "VALID"


def _bridge_problem(cost_of_bridge: bool):
    """``cross ?via`` reads ``toll(?via)``, set (when ``cost_of_bridge``) for ``b1`` only; goal ``at(b1)``."""
    place = ups.UserType("place")
    at = ups.Fluent("at", ups.BoolType(), p=place)
    toll = ups.Fluent("toll", ups.RealType(), p=place)
    spent = ups.Fluent("spent", ups.RealType())
    problem = ups.Problem("bridges")
    problem.add_fluent(at, default_initial_value=False)
    problem.add_fluent(toll)  # no default: undefined where not set
    problem.add_fluent(spent, default_initial_value=0)
    b1, b2, shore = ups.Object("b1", place), ups.Object("b2", place), ups.Object("shore", place)
    problem.add_objects([b1, b2, shore])
    if cost_of_bridge:
        problem.set_initial_value(toll(b1), 2)
    problem.set_initial_value(at(shore), True)
    cross = ups.InstantaneousAction("cross", via=place)
    cross.add_precondition(at(shore))
    cross.add_precondition(ups.LE(ups.Plus(spent, toll(cross.parameter("via"))), 4))
    cross.add_effect(at(cross.parameter("via")), True)
    cross.add_increase_effect(spent, toll(cross.parameter("via")))
    problem.add_action(cross)
    problem.add_goal(at(b1))
    return problem


def test_action_reading_an_undefined_static_value_is_inapplicable():
    """B1 on a hand-written problem: ``cross`` over a place without a toll reads an undefined value.

    With the toll of ``b1`` set, ``cross(b1)`` is the plan; with no toll at all no action is
    applicable and the goal is proven unreachable. The problem is never refused.
    """
    for tolls in (True, False):
        problem = _bridge_problem(tolls)
        task = ground(problem, reachability=False)
        assert [a.args for a in task.actions] == ([("b1",)] if tolls else [])
        with ups.OneshotPlanner(name="siw") as planner:
            res = planner.solve(problem, timeout=10.0)
        if tolls:
            assert res.status == Status.SOLVED_SATISFICING and _status(problem, res.plan) == "VALID"
            assert [str(a) for a in res.plan.actions] == ["cross(b1)"]
        else:
            assert res.status == Status.UNSOLVABLE_PROVEN, [m.message for m in res.log_messages]


def _walk_problem(n: int, gx: int, gy: int):
    """A point on an ``n x n`` grid (moves of 1 inside its bounds) must reach ``(gx, gy)``: numeric goals
    only, which h_FF cannot see."""
    x, y = ups.Fluent("x", ups.IntType()), ups.Fluent("y", ups.IntType())
    problem = ups.Problem("walk")
    problem.add_fluent(x, default_initial_value=0)
    problem.add_fluent(y, default_initial_value=0)
    for name, f, step in (("right", x, 1), ("left", x, -1), ("up", y, 1), ("down", y, -1)):
        a = ups.InstantaneousAction(name)
        a.add_precondition(ups.LE(ups.Plus(f, step), n - 1) if step > 0 else ups.GE(ups.Plus(f, step), 0))
        a.add_increase_effect(f, step)
        problem.add_action(a)
    problem.add_goal(ups.Equals(x, gx))
    problem.add_goal(ups.Equals(y, gy))
    return problem


def test_numeric_greedy_search_follows_the_numeric_goal():
    """The numeric term of the greedy search's heuristic walks straight to the goal (37 + 23 steps),
    where h_FF alone (0 everywhere: no goal fact) searches blindly."""
    from planners.search import Compiled, _Segment, gbfs_plan, solve
    from planners.siw import SIWEngine

    problem = _walk_problem(60, 37, 23)
    task = ground(problem)
    stats = [0, 0]
    seg = gbfs_plan(Compiled(task), numeric=True, stats=stats)
    assert isinstance(seg, _Segment) and len(seg.plan) == 60
    assert stats[0] <= 100  # one expansion per step (and a few ties)
    blind = [0, 0]
    assert isinstance(gbfs_plan(Compiled(task), stats=blind), _Segment) and blind[0] > 10 * stats[0]
    res = solve(task, timeout=10.0)
    assert res.status == "solved" and len(res.plan) == 60
    plan = SIWEngine._to_plan(problem, task, res.plan)
    assert _status(problem, plan) == "VALID"
