"""PDDL: the domain files users edit, and the episode problems written from them.

The data flow inside the package:

1. :mod:`uavmap.pddl.domain`: read and check ``domain/*.pddl`` (and a user's problem) with line
   numbers; what the generator needs a domain to declare;
2. :mod:`uavmap.pddl.episode`: :class:`EpisodeState`, what an episode starts from;
3. :mod:`uavmap.pddl.generator`: :class:`ProblemGenerator`, the objects and static facts of an
   episode under a movement model;
4. :mod:`uavmap.pddl.writer`: its PDDL text; :mod:`uavmap.pddl.builder`: its unified-planning
   ``Problem``, built from per-mission pieces.

The names below are re-exported for callers of the former ``uavmap.pddl`` module.
"""

from uavmap.movement import MOVEMENTS
from uavmap.pddl.builder import ProblemBuilder, episode_problem_class
from uavmap.pddl.domain import (
    DOMAIN_DIR,
    NEEDS,
    VARIANTS,
    DomainInfo,
    SList,
    Tok,
    check_generator_needs,
    check_problem_file,
    default_domain,
    domain_info,
    read_sexpr,
)
from uavmap.pddl.episode import EpisodeState
from uavmap.pddl.generator import ProblemGenerator
from uavmap.pddl.writer import DM_PER_M, problem_text

__all__ = ["DM_PER_M", "DOMAIN_DIR", "MOVEMENTS", "NEEDS", "VARIANTS", "DomainInfo", "EpisodeState",
           "ProblemBuilder", "ProblemGenerator", "SList", "Tok", "check_generator_needs",
           "check_problem_file", "default_domain", "domain_info", "episode_problem_class",
           "problem_text", "read_sexpr"]
