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
