"""Tests of the LAPKT unified-planning plug-in (planners/lapkt.py)."""

from __future__ import annotations

import importlib.util

import pytest
import unified_planning.shortcuts as ups
from helpers import DATA as TEST_DATA
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.plan_validator import SequentialPlanValidator
from unified_planning.io import PDDLReader

import planners  # noqa: F401  (registers the engines)

DATA = TEST_DATA / "siw"
pytestmark = pytest.mark.skipif(importlib.util.find_spec("lapkt") is None, reason="lapkt not installed")
ups.get_environment().credits_stream = None


def _valid(problem, plan) -> bool:
    v = SequentialPlanValidator()
    v.skip_checks = True
    return v.validate(problem, plan).status.name == "VALID"


@pytest.mark.parametrize("engine", ["lapkt-siw", "lapkt-bfws"])
@pytest.mark.parametrize("domain,problem", [("uav_cost_domain.pddl", "grid5_cost.pddl"),
                                            ("blocks_domain.pddl", "blocks_problem.pddl")])
def test_lapkt_engines_solve_and_validate(engine, domain, problem):
    p = PDDLReader().parse_problem(str(DATA / domain), str(DATA / problem))
    with ups.OneshotPlanner(name=engine) as planner:
        assert planner.supports(p.kind)
        res = planner.solve(p, timeout=60)
    assert res.status == Status.SOLVED_SATISFICING
    assert _valid(p, res.plan)


def test_solve_files_skips_writer():
    from planners.lapkt import LapktSIWEngine
    from uavmap.planning.runners import solve_files

    d, q = DATA / "uav_cost_domain.pddl", DATA / "direct_cost.pddl"
    p = PDDLReader().parse_problem(str(d), str(q))
    out = solve_files(LapktSIWEngine(), p, d, q, timeout=60)
    assert out.status == "solved" and _valid(p, out.plan)


def test_numeric_problem_not_supported():
    from planners.lapkt import LapktBFWSEngine

    p = PDDLReader().parse_problem(str(DATA / "uav_numeric_domain.pddl"), str(DATA / "grid5_numeric.pddl"))
    assert not LapktBFWSEngine.supports(p.kind)
