"""ADL conditions grounded directly (issue 26): disjunctions, implications and quantifiers put in
disjunctive normal form per ground action (``planners.grounding._dnf``), not by unified-planning's
compilers.

``data/ipc-classical/miconic-fulladl/`` is a copy of IPC 2000's ``miconic-fulladl`` domain and its
instance ``f5-0`` (Fast Downward's benchmark collection, aibasel/downward-benchmarks, commit
e21d49c2): unified-planning's compilers took the whole 60 s on it, Fast Downward needs 0.2 s.
"""

from __future__ import annotations

import time
from pathlib import Path

import pytest
import unified_planning.shortcuts as ups
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.plan_validator import SequentialPlanValidator
from unified_planning.io import PDDLReader

import planners  # noqa: F401  (registers siw)
from planners.grounding import NeedsCompilation, TaskCache, _dnf, ground

ups.get_environment().credits_stream = None
DATA = Path(__file__).parent / "data" / "ipc-classical"

ADL_DOMAIN = """(define (domain adl)
  (:requirements :adl)
  (:predicates (p ?x) (q ?x) (r ?x) (done))
  (:action mark :parameters (?x)
    :precondition (or (p ?x) (q ?x))
    :effect (r ?x))
  (:action finish :parameters ()
    :precondition (and (forall (?x) (imply (p ?x) (r ?x)))
                       (not (exists (?x) (and (q ?x) (not (r ?x))))))
    :effect (and (done) (forall (?x) (when (or (p ?x) (q ?x)) (not (p ?x)))))))
"""

ADL_PROBLEM = """(define (problem adl-1) (:domain adl)
  (:objects o1 o2 o3)
  (:init (p o1) (q o2))
  (:goal (and (done) (forall (?x) (not (p ?x))))))
"""


def _valid(problem, plan) -> bool:
    validator = SequentialPlanValidator()
    return validator.validate(problem, plan).status.name == "VALID"


def test_adl_conditions_ground_without_the_compilers():
    problem = PDDLReader().parse_problem_string(ADL_DOMAIN, ADL_PROBLEM)
    task = ground(problem)  # raises NeedsCompilation if it would hand over to unified-planning
    assert task.adl
    # mark(o1) and mark(o2) (q is static: mark(o2) needs nothing), mark(o3) is never applicable
    assert sorted(a.label for a in task.actions if a.name == "mark") == ["(mark o1)", "(mark o2)"]
    with ups.OneshotPlanner(name="siw") as planner:
        res = planner.solve(problem, timeout=20)
    assert res.status == Status.SOLVED_SATISFICING
    assert _valid(problem, res.plan)
    assert res.plan.actions[-1].action.name == "finish"


def test_adl_unreachable_goal_is_not_solved():
    """``o3`` is neither p nor q: ``(r o3)`` cannot be reached, and the search says so."""
    problem = PDDLReader().parse_problem_string(ADL_DOMAIN, ADL_PROBLEM.replace("(done)", "(done) (r o3)"))
    with ups.OneshotPlanner(name="siw") as planner:
        res = planner.solve(problem, timeout=20)
    assert res.status in (Status.UNSOLVABLE_PROVEN, Status.UNSOLVABLE_INCOMPLETELY)


def test_dnf_drops_contradictions_and_subsumed_disjuncts():
    p, q = ("fact", "p", (), True), ("fact", "q", (), True)
    not_p = ("fact", "p", (), False)
    # (p or q) and (not p or q) = q
    out = _dnf(("and", [("or", [p, q]), ("or", [not_p, q])]), "test")
    assert [(sorted(a), sorted(b)) for a, b, _ in out] == [([("q", ())], [])]
    assert _dnf(("and", [p, not_p]), "test") == []
    assert _dnf(("or", [p, True]), "test") == [(frozenset(), frozenset(), ())]


def test_miconic_fulladl_solved_quickly_and_valid():
    problem = PDDLReader().parse_problem(str(DATA / "miconic-fulladl" / "domain.pddl"),
                                         str(DATA / "miconic-fulladl" / "f5-0.pddl"))
    start = time.perf_counter()
    with ups.OneshotPlanner(name="siw") as planner:
        res = planner.solve(problem, timeout=30)
    assert res.status == Status.SOLVED_SATISFICING
    assert time.perf_counter() - start < 15  # 0.3 s at idle; unified-planning's compilers: over 60 s
    assert _valid(problem, res.plan)


def test_disjunctive_goal_compiled_into_clauses():
    """A goal that stays a disjunction once grounded: its clauses are reached by synthetic actions
    after a synthetic end (left out of the plan); the plan reaches the goal as written."""
    goal = "(and (or (r o1) (r o3)) (or (done) (r o3)) (or (not (p o1)) (r o2)))"
    problem = PDDLReader().parse_problem_string(
        ADL_DOMAIN, ADL_PROBLEM.replace("(and (done) (forall (?x) (not (p ?x))))", goal))
    with ups.OneshotPlanner(name="siw") as planner:
        res = planner.solve(problem, timeout=20)
    assert res.status == Status.SOLVED_SATISFICING
    assert not any(a.action.name.startswith("#") for a in res.plan.actions)
    assert _valid(problem, res.plan)
    with pytest.raises(NeedsCompilation):  # only when asked (goal_clauses): other engines compile
        TaskCache().task(problem)
    task = TaskCache().task(problem, goal_clauses=True)
    assert sum(a.name.startswith("#clause") for a in task.actions) == 6  # 3 clauses of 2 literals
