"""Plan validation: unified-planning's validator, on the objects a plan touches when that is sound.

Every plan an engine returns is checked by unified-planning's sequential plan validator before the
executor flies it. On a large field the covering ``forall`` of ``observe`` expands over every plot,
so the check runs on a copy of the problem restricted to the plan's objects, when
:func:`restriction_is_sound` proves (on the problem's structure) that the verdict and the metric
cannot change.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from uavmap.planning.runners import one_line

if TYPE_CHECKING:
    from unified_planning.model import Object, Problem
    from unified_planning.plans import ActionInstance, SequentialPlan


_VALIDATOR: dict[int, Any] = {}
RESTRICT_BELOW = 0.75
"""Validate on the plan's objects only when that drops at least a quarter of them (else the copy
costs more than it saves: a direct-model plan touches nearly every object)."""


def _validator(env: Any) -> Any:
    """unified-planning's sequential plan validator (one per environment)."""
    from unified_planning.engines.plan_validator import SequentialPlanValidator

    if id(env) not in _VALIDATOR:
        v = SequentialPlanValidator(environment=env)
        v.skip_checks = True  # undefined numeric facts nobody reads (dist of unlinked pairs) are fine
        _VALIDATOR[id(env)] = v
    return _VALIDATOR[id(env)]


def validate(problem: Problem, plan: SequentialPlan,
             restrict_to_plan: bool = False) -> tuple[bool, float | None, str]:
    """Check ``plan`` with unified-planning's sequential plan validator.

    Parameters
    ----------
    problem : unified_planning.model.Problem
        The problem the plan is for.
    plan : unified_planning.plans.SequentialPlan
        The plan.
    restrict_to_plan : bool
        Validate on :func:`restricted_problem` (only the objects the plan, the goals and the
        metric name) when :func:`restriction_is_sound` says the verdict is the same; much cheaper
        on a large field (the covering ``forall`` is expanded over a few plots, not all 425).

    Returns
    -------
    (bool, float or None, str)
        Valid or not, the value of the problem's first quality metric (or plan length), and the
        reason when invalid.
    """
    if restrict_to_plan and restriction_is_sound(problem):
        keep = plan_objects(problem, plan)
        if len(keep) <= RESTRICT_BELOW * len(problem.all_objects):
            problem = restricted_problem(problem, keep)
    try:
        res = _validator(problem.environment).validate(problem, plan)
    except Exception as e:  # noqa: BLE001 - e.g. an undefined value the plan does read
        return False, None, f"plan fails validation ({one_line(e)})"
    metric = None
    if res.metric_evaluations:
        metric = float(next(iter(res.metric_evaluations.values())))
    elif bool(res.status):
        metric = float(len(plan.actions))
    if bool(res.status):
        return True, metric, ""
    why = getattr(res.reason, "name", "invalid").lower()
    bad = res.inapplicable_action
    return False, metric, f"plan fails validation ({why}{': ' + str(bad) if bad else ''})"


# ---------------------------------------------------------------------------------------------------
# Validation on the objects a plan touches


def _nodes(node: Any) -> Any:
    """Every sub-expression of an FNode (depth first, the node itself included)."""
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        stack.extend(n.args)


def _quantified(node: Any) -> bool:
    """Whether an expression contains ``forall`` or ``exists``."""
    return any(n.is_forall() or n.is_exists() for n in _nodes(node))


def _constants(node: Any) -> set[Any]:
    """The objects an expression names as constants."""
    return {n.object() for n in _nodes(node) if n.is_object_exp()}


def _effect_sound(effect: Any, others: list[Any]) -> bool:
    """Whether an effect lets a restriction to fewer objects keep the plan's verdict.

    A quantifier-free effect only touches atoms over the action's arguments and constants. A
    ``forall`` effect must write a Boolean fluent whose arguments include every bound variable (so
    an instance over a dropped object writes an atom over that object, which nothing kept reads),
    with a quantifier-free condition, and no other effect of the action may write that fluent (no
    conflict among dropped instances that the full problem would report).
    """
    if _quantified(effect.fluent) or _quantified(effect.value) or _quantified(effect.condition):
        return False
    if not effect.is_forall():
        return True
    if not effect.fluent.type.is_bool_type():
        return False
    bound = {n.variable() for n in effect.fluent.args if n.is_variable_exp()}
    if not set(effect.forall) <= bound:
        return False
    name = effect.fluent.fluent().name
    return all(o is effect or o.fluent.fluent().name != name for o in others)


_SOUND: dict[tuple[int, ...], bool] = {}


def restriction_is_sound(problem: Problem) -> bool:
    """Whether validating on :func:`restricted_problem` gives the same verdict and metric.

    Claim: let O' hold every object a plan's actions take, every object the goals, the metric and
    the actions name as constants. If no precondition, goal, metric or effect condition quantifies
    over objects, and every ``forall`` effect is as :func:`_effect_sound` requires, then the states
    the plan visits in the problem restricted to O' (its initial values over O' only) are the full
    problem's states restricted to atoms over O'. By induction on the plan: an action's
    preconditions and quantifier-free effects only read and write atoms over its arguments and
    constants (in O'); a ``forall`` instance over objects of O' reads and writes atoms over O' with
    the same values; an instance over a dropped object writes only an atom over that object, which
    no kept atom's value depends on. Goals and the metric read atoms over O'. So applicability,
    the goal test and the metric value agree, and UP's validator gives the same answer on both.

    Checked on the problem's structure (not its objects), cached per action/goal/metric set: true
    for the shipped domains, whose only quantifier is ``observe``'s covering effect
    ``(forall (?q) (when (near ?p ?q) (covered ?q)))``.
    """
    from unified_planning.model import InstantaneousAction, Problem

    key = (id(problem.environment), *(hash(a) for a in problem.actions),
           *(hash(g) for g in problem.goals), *(hash(str(m)) for m in problem.quality_metrics))
    if key in _SOUND:
        return _SOUND[key]
    ok = isinstance(problem, Problem) and not problem.trajectory_constraints \
        and not problem.timed_effects and not problem.timed_goals \
        and not list(getattr(problem, "events", [])) and not list(getattr(problem, "processes", []))
    for f in problem.fluents if ok else []:
        t = f.type
        if (t.is_int_type() or t.is_real_type()) and (t.lower_bound is not None
                                                       or t.upper_bound is not None):
            ok = False  # bounded types become state invariants over every atom
    for a in problem.actions if ok else []:
        if not isinstance(a, InstantaneousAction) or a.simulated_effect is not None \
                or any(_quantified(c) for c in a.preconditions) \
                or not all(_effect_sound(e, a.effects) for e in a.effects):
            ok = False
            break
    ok = ok and not any(_quantified(g) for g in problem.goals)
    for m in problem.quality_metrics if ok else []:
        exprs = [getattr(m, "expression", None), *getattr(m, "costs", {}).values()]
        ok = ok and not any(e is not None and _quantified(e) for e in exprs)
    _SOUND[key] = bool(ok)
    return _SOUND[key]


def plan_objects(problem: Problem, plan: SequentialPlan) -> set[Object]:
    """The objects :func:`restricted_problem` keeps for ``plan``: see :func:`restriction_is_sound`."""
    keep: set[Any] = set()
    for ai in plan.actions:
        keep |= {p.object() for p in ai.actual_parameters if p.is_object_exp()}
    for g in problem.goals:
        keep |= _constants(g)
    for a in problem.actions:
        for c in a.preconditions:
            keep |= _constants(c)
        for e in a.effects:
            keep |= _constants(e.fluent) | _constants(e.value) | _constants(e.condition)
    for m in problem.quality_metrics:
        for e in [getattr(m, "expression", None), *getattr(m, "costs", {}).values()]:
            if e is not None:
                keep |= _constants(e)
    return keep


def restricted_problem(problem: Problem, objects: set[Object]) -> Problem:
    """A copy of ``problem`` with only ``objects`` and the initial values over them.

    Fluents (with their defaults), actions, goals and metrics are the same objects as in
    ``problem``; nothing is re-parsed or re-substituted. An :class:`~uavmap.pddl.builder.EpisodeProblem`'s
    memoised kind is kept (fewer objects add no feature).
    """
    from unified_planning.model import Problem

    from uavmap.pddl.builder import episode_problem_class

    memo = getattr(problem, "_memo", None)
    new = (episode_problem_class() if memo is not None else Problem)(problem.name, problem.environment)
    defaults = problem.fluents_defaults
    for f in problem.fluents:
        new.add_fluent(f, default_initial_value=defaults.get(f))
    for a in problem.actions:
        new.add_action(a)
    new.add_objects([o for o in problem.all_objects if o in objects])
    for fexp, value in problem.explicit_initial_values.items():
        if all(a.object() in objects for a in fexp.args):
            new.set_initial_value(fexp, value)
    for g in problem.goals:
        new.add_goal(g)
    for m in problem.quality_metrics:
        new.add_quality_metric(m)
    if memo is not None:
        new.memo_kind(memo)  # same actions, goals, metric, defaults: the same kind
    return new


def action_text(ai: ActionInstance) -> str:
    """``(name arg ...)`` of a UP action instance."""
    args = " ".join(str(p) for p in ai.actual_parameters)
    return f"({ai.action.name}{' ' + args if args else ''})"
