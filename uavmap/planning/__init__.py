"""Planning: engines through unified-planning, an episode planned, the plan checked.

The data flow inside the package:

1. :mod:`uavmap.planning.engines`: the engine registry (our plug-ins in ``planners/``, our names,
   the preference order in unified-planning's ``preference_list``) and capability checks;
2. :mod:`uavmap.planning.runners`: run an engine in process or on PDDL files already written;
3. :mod:`uavmap.planning.validation`: unified-planning's plan validator, restricted to the plan's
   objects when that is proven sound;
4. :mod:`uavmap.planning.planner`: :class:`Planner`, one mission's episodes (engine, fallbacks,
   budget, dropped goals), giving :class:`~uavmap.planning.result.PlanResult` steps;
5. :mod:`uavmap.planning.command`: any PDDL pair with any engine (``uavmap plan``, ``uavmap planners``).

unified-planning is imported only when an engine, a problem or a plan is needed.
"""

from uavmap.planning.command import choose_engine, engine_table, load_pddl, solve_pddl
from uavmap.planning.engines import (
    AUTO_ORDER,
    DEFAULT_FALLBACKS,
    PRESETS,
    EngineSpec,
    available_engines,
    effective_kind,
    engine_class,
    missing_features,
    preferred_engines,
    register_plugins,
    spec_for,
    supports,
)
from uavmap.planning.planner import EpisodeDomains, Planner
from uavmap.planning.result import STATUSES, PlanResult, PlanStep, Step
from uavmap.planning.runners import Outcome, parse_plan_text, solve_files, solve_in_process
from uavmap.planning.validation import (
    action_text,
    plan_objects,
    restricted_problem,
    restriction_is_sound,
    validate,
)

__all__ = ["AUTO_ORDER", "DEFAULT_FALLBACKS", "PRESETS", "STATUSES", "EngineSpec", "EpisodeDomains",
           "Outcome", "PlanResult", "PlanStep", "Planner", "Step", "action_text", "available_engines",
           "choose_engine", "effective_kind", "engine_class", "engine_table", "load_pddl",
           "missing_features", "parse_plan_text", "plan_objects", "preferred_engines",
           "register_plugins", "restricted_problem", "restriction_is_sound", "solve_files",
           "solve_in_process", "solve_pddl", "spec_for", "supports", "validate"]
