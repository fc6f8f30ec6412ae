"""A mission: the configuration, the state in flight, the strategies, the executor, the journal.

The data flow inside the package:

1. :mod:`uavmap.mission.config`: :class:`MissionConfig` (journaled; a mission can be repeated);
2. :mod:`uavmap.mission.strategies`: who decides where to sample next (:data:`STRATEGIES`), each
   strategy declaring its own rules;
3. :mod:`uavmap.mission.state`: :class:`MissionState`, what strategies read;
4. :mod:`uavmap.mission.executor`: :func:`run_mission` / :func:`resume_mission`, flying episodes
   through the vehicle interface, strategy-agnostic;
5. :mod:`uavmap.mission.journal`: the JSONL journal every event is flushed to;
   :mod:`uavmap.mission.result`: :class:`MissionResult`;
6. :mod:`uavmap.mission.first_episode`: a mission's first planning episode as PDDL input
   (``uavmap pddl``).

Examples
--------
>>> from uavmap.mission import MissionConfig, run_mission
>>> result = run_mission(MissionConfig(strategy="greedy", stop_at=0.02))  # doctest: +SKIP
>>> result.ces  # doctest: +SKIP
"""

from uavmap.mission.config import COST_MODELS, MissionConfig, n_goals_for, obs_cost_for
from uavmap.mission.coverage import CoverageStrategy
from uavmap.mission.executor import (
    Executor,
    cheapest_round_trip,
    load_mission_model,
    make_strategy,
    resume_mission,
    run_mission,
    truth_map,
)
from uavmap.mission.first_episode import first_episode
from uavmap.mission.journal import Journal, read_journal
from uavmap.mission.net_benefit import NetBenefitStrategy
from uavmap.mission.result import MissionResult
from uavmap.mission.state import PHASES, MissionState
from uavmap.mission.strategies import (
    STRATEGIES,
    Episode,
    GreedyConstrainedStrategy,
    GreedyStrategy,
    PlanningStrategy,
    RandomStrategy,
    StaticStrategy,
    Step,
    Strategy,
    strategy_class,
)

__all__ = ["COST_MODELS", "CoverageStrategy", "PHASES", "STRATEGIES", "Episode", "Executor",
           "GreedyConstrainedStrategy",
           "GreedyStrategy", "Journal", "MissionConfig", "MissionResult", "MissionState",
           "NetBenefitStrategy",
           "PlanningStrategy", "RandomStrategy", "StaticStrategy", "Step", "Strategy",
           "cheapest_round_trip", "first_episode", "load_mission_model", "make_strategy",
           "n_goals_for", "obs_cost_for", "read_journal", "resume_mission", "run_mission",
           "strategy_class", "truth_map"]
