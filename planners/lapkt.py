"""unified-planning engines wrapping LAPKT (the ``lapkt`` package): ``"lapkt-siw"`` and ``"lapkt-bfws"``.

Like ``up_fast_downward``: the base class :class:`unified_planning.engines.PDDLPlanner`
writes ``domain.pddl``/``problem.pddl``, runs the command :meth:`_get_cmd` builds and
parses the plan file. lapkt 0.2.1 is driven as its own ``lapkt_cmd.py`` does
(``lapkt.parseargs.process_arguments`` + ``lapkt.load_planner.Planner``), in a
child Python process whose working directory is the temporary directory (LAPKT
writes a ``log`` file in the cwd). Its default grounder is Tarski, which needs
``clingo`` for reachability. LAPKT ignores action costs: its plans minimise
nothing in particular and its "cost" is the plan length.

For PDDL files already on disk, uavmap's runner (``uavmap.planning.runners.solve_files``) calls
:meth:`_get_cmd` and :meth:`_result_status` directly, skipping UP's PDDL writer, as it does for
every :class:`~unified_planning.engines.PDDLPlanner`.
"""

from __future__ import annotations

import os
import sys
from typing import Any

from unified_planning.engines import Credits, PDDLPlanner
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.model import ProblemKind

_RUNNER = (
    "import os, sys\n"
    "os.chdir(sys.argv[1]); del sys.argv[1]\n"
    "from lapkt.parseargs import process_arguments\n"
    "from lapkt.load_planner import Planner\n"
    "config = process_arguments()\n"
    "planner = Planner(config)\n"
    "print('PLANNER_EXIT_CODE:', planner.solve())\n"
)


def _kind() -> ProblemKind:
    kind = ProblemKind(version=2)
    kind.set_problem_class("ACTION_BASED")
    kind.set_typing("FLAT_TYPING")
    kind.set_typing("HIERARCHICAL_TYPING")
    kind.set_conditions_kind("NEGATIVE_CONDITIONS")
    kind.set_conditions_kind("EQUALITIES")
    kind.set_effects_kind("CONDITIONAL_EFFECTS")
    kind.set_effects_kind("FORALL_EFFECTS")
    # costs are accepted but ignored (LAPKT minimises nothing; its "cost" is plan length)
    kind.set_quality_metrics("ACTIONS_COST")
    kind.set_quality_metrics("PLAN_LENGTH")
    kind.set_actions_cost_kind("STATIC_FLUENTS_IN_ACTIONS_COST")
    kind.set_actions_cost_kind("INT_NUMBERS_IN_ACTIONS_COST")
    kind.set_actions_cost_kind("REAL_NUMBERS_IN_ACTIONS_COST")
    kind.set_initial_state("UNDEFINED_INITIAL_NUMERIC")
    return kind


class LapktEngine(PDDLPlanner):
    """Base LAPKT engine; subclasses fix the LAPKT planner class.

    Parameters
    ----------
    grounder : str
        ``"Tarski"`` (default; needs clingo), ``"FD"`` or ``"FF"`` if built in.
    extra_args : list of str
        More LAPKT command-line options (e.g. ``["--search_type", "k-BFWS"]``).
    """

    planner_class = "Approximate_SIW"
    engine_name = "lapkt-siw"

    def __init__(self, grounder: str = "Tarski", extra_args: list[str] | None = None, **options: Any) -> None:
        PDDLPlanner.__init__(self, needs_requirements=True)
        self.grounder = grounder
        self.extra_args = list(extra_args or [])

    @property
    def name(self) -> str:
        """Engine name."""
        return self.engine_name

    @staticmethod
    def supported_kind() -> ProblemKind:
        """Classical STRIPS with negative conditions and conditional effects; costs ignored."""
        return _kind()

    @staticmethod
    def supports(problem_kind: ProblemKind) -> bool:
        """Whether ``problem_kind`` is within :meth:`supported_kind`."""
        return problem_kind <= _kind()

    @staticmethod
    def get_credits(**kwargs: Any) -> Credits:
        """Engine credits."""
        return Credits("LAPKT", "Lipovetzky, Ramirez, Muise, Geffner, Singh et al.", "",
                       "https://github.com/LAPKT-dev/LAPKT-public", "MIT",
                       "LAPKT width-based planners (SIW, BFWS)", "Lightweight Automated Planning ToolKiT")

    def _get_cmd(self, domain_filename: str, problem_filename: str, plan_filename: str) -> list[str]:
        workdir = os.path.dirname(os.path.abspath(plan_filename))
        return [sys.executable, "-c", _RUNNER, workdir, self.planner_class,
                "-d", os.path.abspath(domain_filename), "-p", os.path.abspath(problem_filename),
                "--plan_file", os.path.abspath(plan_filename), "--grounder", self.grounder, *self.extra_args]

    def _result_status(self, problem: Any, plan: Any, retval: int, log_messages: Any = None) -> Status:
        if plan is not None:
            return Status.SOLVED_SATISFICING
        if retval != 0:
            return Status.INTERNAL_ERROR
        return Status.UNSOLVABLE_INCOMPLETELY


class LapktSIWEngine(LapktEngine):
    """LAPKT's (approximate-novelty) SIW: ``"lapkt-siw"``."""

    planner_class = "Approximate_SIW"
    engine_name = "lapkt-siw"


class LapktBFWSEngine(LapktEngine):
    """LAPKT's BFWS (default search type ``k-BFWS-Iter-OLC``): ``"lapkt-bfws"``."""

    planner_class = "Approximate_BFWS"
    engine_name = "lapkt-bfws"
