"""SIW on classical IPC-style domains (generators in ``ipc.py``): small instances, validated plans.

Speed and plan cost against Fast Downward on the large instances (blocksworld-25, gripper-60,
logistics) are measured by ``python tests/planners/bench_ipc.py``, not here.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
import unified_planning.shortcuts as ups
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.plan_validator import SequentialPlanValidator
from unified_planning.io import PDDLReader

from planners.siw import SIWEngine
from planners.task import check_plan

sys.path.insert(0, str(Path(__file__).parent))
import ipc  # noqa: E402

ups.get_environment().credits_stream = None


@pytest.mark.parametrize("name,texts", [
    ("blocksworld-8", ipc.blocksworld(8, seed=1)),
    ("blocksworld-12", ipc.blocksworld(12, seed=2)),
    ("gripper-10", ipc.gripper(10)),
    ("logistics-3", ipc.logistics(3, 3, 5, 1, seed=0)),
])
def test_ipc_instances_solved_and_valid(name, texts):
    problem = PDDLReader().parse_problem_string(*texts)
    result = SIWEngine()._solve(problem, timeout=30.0)
    assert result.status == Status.SOLVED_SATISFICING, name
    assert SequentialPlanValidator().validate(problem, result.plan).status.name == "VALID"


def test_generators_are_reproducible():
    assert ipc.blocksworld(10, seed=4) == ipc.blocksworld(10, seed=4)
    assert ipc.logistics(3, 3, 4, 1, seed=4) != ipc.logistics(3, 3, 4, 1, seed=5)
    domain, problem = ipc.gripper(3)
    assert problem.count("(at ball") == 6  # 3 in the initial state, 3 in the goal


def _compiled(texts):
    from planners.grounding import ground
    from planners.search import Compiled

    problem = PDDLReader().parse_problem_string(*texts)
    return problem, Compiled(ground(problem))


def test_shortening_finds_two_balls_per_trip_in_gripper():
    # SIW serialises one ball per trip (4n - 1 steps); the window re-planning must find the optimal
    # structure of gripper, two balls per trip: 3n - 1 steps
    from planners.search import shorten, siw

    n = 10
    problem, ct = _compiled(ipc.gripper(n))
    first = [a for seg in siw(ct, None, 2) for a in seg.plan]
    assert len(first) == 4 * n - 1
    short = shorten(ct, first)
    assert len(short) == 3 * n - 1
    ok, why = check_plan(ct.task, short)
    assert ok, why


def test_action_elimination_drops_a_detour():
    from planners.search import siw

    problem, ct = _compiled(ipc.blocksworld(8, seed=1))
    plan = [a for seg in siw(ct, None, 2) for a in seg.plan]
    names = [ct.task.actions[a] for a in plan]
    # a detour: pick up the block just put down on the table, and put it down again
    k = next(i for i, a in enumerate(names) if a.name == "putdown")
    up_down = [next(j for j, a in enumerate(ct.task.actions) if a.name == n and a.args == names[k].args)
               for n in ("pickup", "putdown")]
    detour = plan[:k + 1] + up_down + plan[k + 1:]
    assert check_plan(ct.task, detour)[0]
    kept = ct.fast.eliminate(ct.init, ct.init_values, ct.metric0, detour)
    assert len(kept) <= len(plan) and check_plan(ct.task, kept)[0]


@pytest.mark.parametrize("texts", [ipc.logistics(2, 3, 4, 1, seed=0), ipc.blocksworld(10, seed=3)])
def test_bfws_f5_fallback_plans_are_valid(texts):
    from planners.search import complete_search

    problem, ct = _compiled(texts)
    seg = complete_search(ct)
    assert seg is not None and not isinstance(seg, str)
    assert check_plan(ct.task, seg.plan)[0]
    plan = SIWEngine._to_plan(problem, ct.task, seg.plan)
    assert SequentialPlanValidator().validate(problem, plan).status.name == "VALID"


def _optimal_length(task) -> int:
    """Breadth-first search over the ground STRIPS task (no conditional effects): the optimal length."""
    from collections import deque

    seen = {task.init}
    queue = deque([(task.init, 0)])
    while queue:
        state, depth = queue.popleft()
        if state & task.goal == task.goal:
            return depth
        for a in task.actions:
            if state & a.pre == a.pre and not state & a.neg_pre:
                nxt = (state & ~a.delete) | a.add
                if nxt not in seen:
                    seen.add(nxt)
                    queue.append((nxt, depth + 1))
    raise AssertionError("no plan")


@pytest.mark.parametrize("name,texts", [
    ("blocksworld-6", ipc.blocksworld(6, seed=0)),
    ("blocksworld-7", ipc.blocksworld(7, seed=1)),
    ("logistics-2", ipc.logistics(2, 2, 3, 1, seed=0)),
    ("logistics-3", ipc.logistics(3, 2, 3, 1, seed=2)),
])
def test_plans_within_1_2_of_the_optimal_length(name, texts):
    from planners.grounding import ground

    problem = PDDLReader().parse_problem_string(*texts)
    optimal = _optimal_length(ground(problem))
    result = SIWEngine()._solve(problem, timeout=30.0)
    assert result.status == Status.SOLVED_SATISFICING, name
    assert SequentialPlanValidator().validate(problem, result.plan).status.name == "VALID"
    assert optimal <= len(result.plan.actions) <= 1.2 * optimal, (name, optimal, len(result.plan.actions))


def test_classical_tasks_open_with_the_greedy_search_and_numeric_ones_do_not():
    # the h_FF portfolio is for tasks without numeric conditions; uavmap's budgeted tasks keep SIW alone
    from helpers.siw_instances import DATA, instance, up_problem

    from planners.grounding import ground
    from planners.search import solve

    classical = solve(ground(PDDLReader().parse_problem_string(*ipc.blocksworld(8, seed=1))), 30.0)
    assert classical.status == "solved" and any(line.startswith("greedy search") for line in classical.log)
    uav = up_problem(DATA / "uav_numeric_domain.pddl", instance(5, 5, [3, 7, 12], 0, 0, 400.0, "grid"))
    numeric = solve(ground(uav), 30.0)
    assert numeric.status == "solved" and not any(line.startswith("greedy") for line in numeric.log)
    assert check_plan(ground(uav), numeric.plan)[0]


def test_greedy_search_proves_an_impossible_tower_unsolvable():
    # (on b1 b2) and (on b2 b1) are both reachable in the delete relaxation, never together: only an
    # exhausted complete search can say so
    domain, problem = ipc.blocksworld(3, seed=0)
    problem = problem[:problem.index("(:goal")] + "(:goal (and (on b1 b2) (on b2 b1))))\n"
    result = SIWEngine()._solve(PDDLReader().parse_problem_string(domain, problem), timeout=30.0)
    assert result.status == Status.UNSOLVABLE_PROVEN


def test_landmarks_of_the_delete_relaxation():
    """Every way to ``(g)`` passes ``(b)``; ``(c)`` or ``(d)`` are alternatives (neither is a landmark)."""
    from planners.fast import FastTask, landmarks
    from planners.task import Action, Task

    a, b, c, d, g = (1 << i for i in range(5))
    task = Task(facts=["(a)", "(b)", "(c)", "(d)", "(g)"], init=a, goal=g, goal_facts=[4], actions=[
        Action("ab", pre=a, add=b), Action("bc", pre=b, add=c), Action("bd", pre=b, add=d),
        Action("cg", pre=c, add=g), Action("dg", pre=d, add=g)])
    fast = FastTask(task)
    ids, before = landmarks(fast.packed.relaxed, fast.packed.n_facts, task.init, task.goal, fast.n_words)
    assert [task.facts[i] for i in ids] == ["(a)", "(b)", "(g)"]
    # (a) is a precondition of every action adding (b): needed again if (b) were lost before (g)
    assert FastTask.unpack(before[1]) == a


def test_landmark_search_solves_what_the_greedy_search_misses():
    """Child-snack pfile05 (IPC 2014, ``data/ipc-classical/childsnack``, a copy from Fast Downward's
    benchmark collection, aibasel/downward-benchmarks commit e21d49c2): h_FF alone wanders (Fast
    Downward's FF-only lazy search too: 451,412 expansions, 35.8 s), with the landmark count the
    same search needs 161 expansions (58,429 nodes)."""
    from planners.grounding import ground
    from planners.search import Compiled, gbfs_plan
    from planners.task import check_plan

    data = Path(__file__).parent / "data" / "ipc-classical" / "childsnack"
    problem = PDDLReader().parse_problem(str(data / "domain.pddl"), str(data / "pfile05.pddl"))
    ct = Compiled(ground(problem))
    assert gbfs_plan(ct, None, 100_000) == "limit"
    seg = gbfs_plan(ct, None, 100_000, use_landmarks=True)
    assert seg is not None and not isinstance(seg, str)
    assert check_plan(ct.task, seg.plan)[0]
