"""Our engines on unified-planning's own example problems (``unified_planning.test.examples``).

A held-out peer suite: it ships with unified-planning. Every problem is given to ``siw`` and
``iw`` past the kind check (as ``OneshotPlanner(name=..., problem_kind=...)`` with only a warning
would): an engine must never crash, never return a plan unified-planning's validator refuses,
solve (or prove unsolvable) every problem of a kind it claims, and answer "unsupported", never
"proven unsolvable", on what it does not model (processes, durative actions, scheduling ...).
"""

from __future__ import annotations

import pytest
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.plan_validator import SequentialPlanValidator
from unified_planning.test.examples import get_example_problems

from planners.siw import IWEngine, SIWEngine

EXAMPLES = get_example_problems()
ANSWERS = {Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY, Status.UNSOLVABLE_PROVEN}


def _valid(problem, plan) -> bool:
    validator = SequentialPlanValidator()
    validator.skip_checks = True  # it refuses UNDEFINED_INITIAL_NUMERIC kinds otherwise
    return validator.validate(problem, plan).status.name == "VALID"


@pytest.mark.parametrize("engine", [SIWEngine, IWEngine], ids=["siw", "iw"])
def test_every_example_answered_correctly(engine):
    planner = engine()
    claimed = 0
    wrong = []
    for name in sorted(EXAMPLES):
        case = EXAMPLES[name]
        problem = case.problem
        result = planner._solve(problem, timeout=20.0)  # past the kind check, on purpose
        status = result.status
        if status == Status.INTERNAL_ERROR:
            wrong.append(f"{name}: crash {[m.message for m in result.log_messages]}")
        if result.plan is not None and not _valid(problem, result.plan):
            wrong.append(f"{name}: invalid plan {result.plan}")
        if not planner.refusal(problem):  # the kind, a minimised final value included
            claimed += 1
            if status not in ANSWERS:
                wrong.append(f"{name}: claimed kind, answered {status.name}")
            if status == Status.UNSOLVABLE_PROVEN and case.solvable:
                wrong.append(f"{name}: solvable, answered proven unsolvable")
            if case.valid_plans and result.plan is None:
                wrong.append(f"{name}: has a plan, answered {status.name}")
        elif status != Status.UNSUPPORTED_PROBLEM:
            wrong.append(f"{name}: kind not claimed, answered {status.name}")
    assert not wrong, "\n".join(wrong)
    assert claimed >= 30  # the suite exercises the claimed kind, not only refusals


def test_boiling_water_is_unsupported_not_unsolvable():
    """Processes are not modelled: the answer is 'unsupported' (forced past the kind check)."""
    problem = EXAMPLES["boiling_water"].problem
    result = SIWEngine()._solve(problem, timeout=5.0)
    assert result.status == Status.UNSUPPORTED_PROBLEM
    assert "PROCESSES" in result.log_messages[0].message
