"""Fake unified-planning engines that crash, time out or die, registered by module path."""

from __future__ import annotations

import sys

from unified_planning.engines import Engine, PlanGenerationResult, PlanGenerationResultStatus
from unified_planning.engines.mixins import OneshotPlannerMixin
from unified_planning.model import ProblemKind

MODULE = __name__
"""Where unified-planning's factory imports the classes from."""

def _everything() -> ProblemKind:
    from unified_planning.engines.pddl_planner import PDDLPlanner  # noqa: F401
    from up_enhsp.enhsp_planner import ENHSPEngine

    return ENHSPEngine.supported_kind()


class CrashEngine(Engine, OneshotPlannerMixin):
    """An engine that raises."""

    @property
    def name(self) -> str:
        return "crash"

    @staticmethod
    def supported_kind() -> ProblemKind:
        return _everything()

    @staticmethod
    def supports(kind) -> bool:
        return kind <= CrashEngine.supported_kind()

    def _solve(self, problem, heuristic=None, timeout=None, output_stream=None):
        raise RuntimeError("segfault, or so")


class SlowEngine(CrashEngine):
    """An engine that gives up at its time limit."""

    @property
    def name(self) -> str:
        return "slow"

    def _solve(self, problem, heuristic=None, timeout=None, output_stream=None):
        return PlanGenerationResult(PlanGenerationResultStatus.TIMEOUT, None, self.name)


try:
    from up_enhsp.enhsp_planner import ENHSPEngine
except ImportError:  # pragma: no cover
    ENHSPEngine = object  # type: ignore[misc,assignment]


class DyingPDDLEngine(ENHSPEngine):  # type: ignore[misc,valid-type]
    """A PDDL-file engine whose process exits with an error."""

    @property
    def name(self) -> str:
        return "dying"

    def _get_cmd(self, domain_filename, problem_filename, plan_filename):
        return [sys.executable, "-c", "import sys; sys.stderr.write('boom'); sys.exit(3)"]



FAKE_ENGINES = (("test-crash", "CrashEngine"), ("test-slow", "SlowEngine"), ("test-dying", "DyingPDDLEngine"))


def register_fake_engines() -> None:
    """Add the fake engines to unified-planning's factory (once per process)."""
    from unified_planning.shortcuts import get_environment

    factory = get_environment().factory
    for name, cls in FAKE_ENGINES:
        if name not in factory.engines:
            factory.add_engine(name, MODULE, cls)
