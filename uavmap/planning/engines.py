"""The engine registry: which planners the bridge knows, what each takes, which is preferred.

One registry, in two parts that each live once:

- **the plug-ins**: our own engines (``siw``, ``iw``, ``lapkt-siw``, ``lapkt-bfws``) are the table
  ``planners.ENGINES``; ``import planners`` adds them to unified-planning's factory by module and
  class name, so nothing is imported or instantiated (no numba kernel compiled) until an engine is
  asked for. Any other engine comes from unified-planning's own factory (its table, ``up.ini``,
  ``add_engine``).
- **our names and the preference order**: :data:`PRESETS` gives our name of each engine, its
  unified-planning name, its parameters and one line for humans; :data:`AUTO_ORDER` is put at the
  head of the factory's ``preference_list``, which automatic selection then follows, here and in
  unified-planning's own ``OneshotPlanner(problem_kind=...)``.

Capabilities are data: an engine supports a problem when ``problem.kind <= supported_kind()``,
checked here (``OneshotPlanner(name=...)`` only warns and runs anyway).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dc_field
from typing import TYPE_CHECKING, Any

from uavmap.errors import InputError

if TYPE_CHECKING:
    from unified_planning.engines import Engine
    from unified_planning.environment import Environment
    from unified_planning.model import AbstractProblem, ProblemKind


@dataclass(frozen=True)
class EngineSpec:
    """A name the bridge offers, and how to make it through unified-planning.

    Parameters
    ----------
    name : str
        Our name (``uavmap planners`` lists them).
    up_name : str
        The unified-planning factory name.
    params : dict
        Engine parameters passed to ``OneshotPlanner(name=..., params=...)``.
    about : str
        One line for humans.
    install : str
        How to get it when it is missing (``uavmap planners`` says so).
    minimises_cost : bool
        Whether its search minimises action costs (``False``: plan length only, whatever the
        problem's costs); the soft-goal compilation needs it.
    """

    name: str
    up_name: str
    params: dict[str, Any] = dc_field(default_factory=dict)
    about: str = ""
    install: str = ""
    minimises_cost: bool = True


ENGINES_EXTRA = "pip install -e '.[engines]'"
"""The optional engines in one step (in uavmap's checkout; a venv's pip: ``.venv/bin/pip``)."""


PRESETS: dict[str, EngineSpec] = {s.name: s for s in (
    # improve_s=inf: the improvement phase is bounded by its work budget alone, never by the clock, so
    # an episode gets the same plan however loaded the machine is (a mission is reproducible)
    EngineSpec("siw", "siw", {"improve_s": math.inf},
               about="ours: Serialized Iterated Width, numeric budget pruning (the paper's planner)"),
    EngineSpec("iw", "iw", about="ours: Iterated Width"),
    EngineSpec("orienteer", "orienteer",
               about="ours: route planning for collected-reward metrics (the default mission's engine)"),
    EngineSpec("net-benefit", "net-benefit",
               about="ours: anytime net-benefit (maximise collected reward; the orienteering variant)"),
    EngineSpec("lapkt-siw", "lapkt-siw", about="LAPKT SIW (plan length)",
               install=f"{ENGINES_EXTRA} (or: pip install lapkt==0.2.1)", minimises_cost=False),
    EngineSpec("lapkt-bfws", "lapkt-bfws", about="LAPKT BFWS (plan length)",
               install=f"{ENGINES_EXTRA} (or: pip install lapkt==0.2.1)", minimises_cost=False),
    EngineSpec("fast-downward", "fast-downward", {"fast_downward_alias": "lama-first"},
               about="Fast Downward, lama-first (satisficing, action costs)",
               install="pip install up-fast-downward (a uavmap dependency)"),
    EngineSpec("symk", "symk-opt", about="SymK, optimal symbolic search (action costs)",
               install=f"{ENGINES_EXTRA} (or: pip install up-symk)"),
    EngineSpec("enhsp", "enhsp", about="ENHSP, numeric (hadd, greedy best-first)",
               install=f"{ENGINES_EXTRA} (or: pip install up-enhsp; needs Java)"),
)}
"""Engines the bridge knows by name; any other unified-planning engine name also works."""

AUTO_ORDER = ("siw", "lapkt-bfws", "lapkt-siw", "enhsp", "fast-downward", "symk")
"""Preference order of automatic selection (the first installed one that supports the problem),
put at the head of unified-planning's ``preference_list`` by :func:`register_plugins`."""

DEFAULT_FALLBACKS = ("fast-downward", "enhsp")
"""Engines a mission falls back to when its engine errs or times out."""


def environment() -> Environment:
    """unified-planning's default environment, with its credits banner silenced."""
    from unified_planning.shortcuts import get_environment

    env = get_environment()
    env.credits_stream = None
    return env


_ORDERED: set[int] = set()


def register_plugins() -> list[str]:
    """Register our plug-ins (``import planners``) and our preference order with unified-planning.

    Cheap and idempotent: the factory learns module and class names only.

    Returns
    -------
    list of str
        Our names of the preset engines now known to the factory.
    """
    env = environment()
    try:
        import planners

        planners.register(env)
    except Exception:  # noqa: BLE001 - a broken plug-in package is skipped, like UP does
        pass
    factory = env.factory
    if id(factory) not in _ORDERED:
        head = [PRESETS[n].up_name for n in AUTO_ORDER if PRESETS[n].up_name in factory.engines]
        factory.preference_list = head + [n for n in factory.preference_list if n not in head]
        _ORDERED.add(id(factory))
    return [s.name for s in PRESETS.values() if s.up_name in factory.engines]


def our_name(up_name: str) -> str:
    """Our name of a unified-planning engine name (the same name for engines we have no preset of)."""
    return next((s.name for s in PRESETS.values() if s.up_name == up_name), up_name)


def spec_for(name: str) -> EngineSpec:
    """The :class:`EngineSpec` of an engine name (a preset, or any installed UP engine).

    Raises
    ------
    InputError
        For a name neither we nor unified-planning know, listing the installed ones.
    """
    env = environment()
    register_plugins()
    spec = PRESETS.get(name) or EngineSpec(name, name)
    if spec.up_name not in env.factory.engines:
        known = ", ".join(available_engines())
        raise InputError(f"unknown or uninstalled planner {name!r}; installed: {known}",
                         field="--planner")
    cls = env.factory.engine(spec.up_name)
    if not cls.is_oneshot_planner():
        raise InputError(f"{name!r} is not a one-shot planner", field="--planner")
    return spec


def engine_class(name: str) -> type[Engine]:
    """The unified-planning engine class behind one of our names (the class, not an instance)."""
    return environment().factory.engine(spec_for(name).up_name)


def new_replanner(name: str, problem: Any) -> Engine:
    """A replanner of engine ``name`` on ``problem``, made as ``Replanner(problem, name=...)`` makes it.

    unified-planning's factory computes the problem's kind twice before the engine's own check does
    (a walk of every initial value: about 0.1 s on the 425-plot coverage problem); the caller has
    already checked the kind (:func:`missing_features`), so the engine class is made directly, with
    the factory's arguments.
    """
    from unified_planning.engines.mixins import ReplannerMixin

    cls = engine_class(name)
    engine = cls(problem=problem, error_on_failed_checks=True, **dict(spec_for(name).params))
    assert isinstance(engine, ReplannerMixin)
    return engine


def available_engines() -> list[str]:
    """Names of the installed one-shot planners: our presets first, then other UP engines."""
    env = environment()
    names = register_plugins()
    used = {PRESETS[n].up_name for n in names}
    for n in env.factory.engines:
        if n in used or n in names or "[" in n:
            continue
        try:
            if env.factory.engine(n).is_oneshot_planner():
                names.append(n)
        except Exception:  # noqa: BLE001
            continue
    return names


def preferred_engines() -> list[str]:
    """Installed one-shot planners in unified-planning's preference order (ours first)."""
    names = available_engines()
    installed = set(names)
    order = [our_name(n) for n in environment().factory.preference_list]
    return [n for n in dict.fromkeys(order) if n in installed]


def supports(name: str, kind: ProblemKind, maximise: bool = False) -> bool:
    """Whether engine ``name``'s ``supported_kind()`` covers ``kind`` (our own check).

    unified-planning's kind has one ``FINAL_VALUE`` for a final value minimised or maximised; an
    engine class with ``MINIMISES_FINAL_VALUE = True`` (ours: ``siw``, ``iw``) does not claim it,
    so the factory never picks it to maximise, but takes a minimised one: ``maximise`` says which.
    """
    if kind <= engine_class(name).supported_kind():
        return True
    return not missing_features(name, kind, maximise)


def missing_features(name: str, kind: ProblemKind, maximise: bool = False) -> list[str]:
    """The features of ``kind`` engine ``name`` does not support (see :func:`supports`)."""
    cls = engine_class(name)
    missing = set(kind.features) - set(cls.supported_kind().features)
    if "FINAL_VALUE" in missing and getattr(cls, "MINIMISES_FINAL_VALUE", False):
        missing.discard("FINAL_VALUE")
        if maximise:
            missing.add("FINAL_VALUE (maximised)")
    return sorted(missing)


def new_engine(name: str) -> Engine:
    """A fresh instance of engine ``name`` with its preset parameters."""
    from unified_planning.shortcuts import OneshotPlanner

    spec = spec_for(name)
    return OneshotPlanner(name=spec.up_name, params=dict(spec.params) or None)


def effective_kind(problem: AbstractProblem) -> ProblemKind:
    """``problem.kind``, with integral real action costs counted as integers, as FD/SymK need.

    PDDL's ``- number`` makes every fluent real in unified-planning, so a cost domain in integer
    decimetres reads as ``REAL_NUMBERS_IN_ACTIONS_COST``, which Fast Downward and SymK "refuse".
    """
    kind = problem.kind
    numeric = {"SIMPLE_NUMERIC_PLANNING", "GENERAL_NUMERIC_PLANNING"} & set(kind.features)
    if "UNDEFINED_INITIAL_NUMERIC" in kind.features and not numeric:
        # numbers only in action costs, undefined only where no action can use them (no link):
        # a classical planner grounds reachable actions only
        kind = kind.clone() if hasattr(kind, "clone") else kind
        kind.unset_initial_state("UNDEFINED_INITIAL_NUMERIC")
    if "REAL_NUMBERS_IN_ACTIONS_COST" in kind.features:
        vals = [v for v in problem.explicit_initial_values.values()
                if v.is_real_constant() or v.is_int_constant()]
        if all(v.constant_value() == int(v.constant_value()) for v in vals):
            kind = kind.clone() if hasattr(kind, "clone") else kind
            kind.unset_actions_cost_kind("REAL_NUMBERS_IN_ACTIONS_COST")
            kind.set_actions_cost_kind("INT_NUMBERS_IN_ACTIONS_COST")
    return kind
