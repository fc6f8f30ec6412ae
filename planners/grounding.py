"""Ground a unified-planning ``Problem`` into a :class:`planners.task.Task`.

What the grounder does, in order:

1. finds the static fluents (never the target of an effect); static Boolean
   fluents become relations, static numeric fluents with arguments become
   lookup tables (0-ary numeric fluents stay variables, so that a budget that
   changes between episodes does not force a new grounding);
2. instantiates every action by a relational join of its static positive
   preconditions (``(link ?from ?to)`` gives 1,600 ``goto`` instances on the
   425-plot grid, not 180,625), enumerating by type only the parameters no static
   atom constrains;
3. grounds ``forall ... when`` effects the same way (the static condition
   ``(near ?p ?q)`` folds into an unconditional add of each ``(covered q)``);
4. turns numeric conditions and effects into linear expressions; a ground action that reads a
   numeric value that is never set (a static table without that entry, such as ``(drive-cost ?from
   ?to)`` between places that are not connected) is left out: PDDL makes it inapplicable;
5. leaves out the updates of a *write-only* numeric fluent (one that no condition, goal, effect,
   metric or bounded type reads, such as ``(total-cost)`` without a metric): they cannot change
   which plans reach the goal, and keeping them would make every state new. Without an initial
   value it is planned as IPC planners (Fast Downward, ENHSP) do, as if it started at 0; the task
   says so in :attr:`planners.task.Task.notes`;
6. optionally prunes actions not relaxed-reachable from the initial state.

Each schema expression is compiled once into a function of the binding (:meth:`GroundedDomain._lin`),
so that the tens of thousands of instances of a schema do not each walk unified-planning's expression
tree, and the cyclic garbage collector is paused while grounding (:func:`paused_gc`); on the default
mission's 425-plot problem (13,601 ground actions) the two cut the grounding's processor time about
3x, with a value-equal grounding.

:class:`TaskCache` keeps the grounding of steps 1-4 keyed on the problem's
actions, objects and static facts, so that an episode that only changes the
initial state and the goals costs one pass over the initial values.

Examples
--------
>>> from unified_planning.io import PDDLReader  # doctest: +SKIP
>>> problem = PDDLReader().parse_problem("domain.pddl", "problem.pddl")  # doctest: +SKIP
>>> task = ground(problem)  # doctest: +SKIP
>>> print(task.dump())  # doctest: +SKIP
"""

from __future__ import annotations

import contextlib
import dataclasses
import gc
import itertools
import threading
import time
from collections import OrderedDict
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from planners.task import (
    Action,
    ConditionalEffect,
    LinearCondition,
    LinearExpr,
    Number,
    NumericEffect,
    Task,
)


class GroundingError(ValueError):
    """A construct the grounder does not support, with the context where it was met."""


class UndefinedValue(GroundingError):
    """A ground expression reads a numeric value the problem never sets (PDDL: the action is
    inapplicable, the goal false)."""


class GroundingTimeout(Exception):
    """The time limit of :func:`time_limit` passed while grounding (checked between ground actions)."""


_LIMIT = threading.local()


@contextlib.contextmanager
def time_limit(seconds: float | None) -> Iterator[None]:
    """Raise :class:`GroundingTimeout` from grounding in this block once ``seconds`` have passed.

    Checked cooperatively between ground actions, so it works in any thread (a signal-based
    timer works in the main thread only); ``None``: no limit.
    """
    previous = getattr(_LIMIT, "at", None)
    _LIMIT.at = None if seconds is None else time.perf_counter() + seconds
    try:
        yield
    finally:
        _LIMIT.at = previous


@contextlib.contextmanager
def paused_gc() -> Iterator[None]:
    """Pause Python's cyclic garbage collector in this block (restored after, if it was on).

    Grounding allocates hundreds of thousands of small objects and no cycles worth collecting
    meanwhile; each generation-2 pass walks the whole heap (the problem's expression nodes too) and
    took a third of the time of grounding the 425-plot default problem.
    """
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


def check_time() -> None:
    """Raise :class:`GroundingTimeout` once the limit of the enclosing :func:`time_limit` has passed."""
    at = getattr(_LIMIT, "at", None)
    if at is not None and time.perf_counter() > at:
        raise GroundingTimeout


class NeedsCompilation(GroundingError):
    """A condition unified-planning's compilers can remove first (a disjunction, a quantifier).

    Parameters
    ----------
    message : str
        Where it was met.
    kinds : tuple of str
        Names of the ``CompilationKind`` to apply, in order.
    """

    def __init__(self, message: str, kinds: tuple[str, ...] = ("QUANTIFIERS_REMOVING",
                                                                "DISJUNCTIVE_CONDITIONS_REMOVING")) -> None:
        super().__init__(message)
        self.kinds = kinds


# ----------------------------------------------------------------------------- expressions

def _const_value(node: Any) -> Number | None:
    """Return the exact numeric value (``int`` or ``Fraction``) of a constant FNode, or ``None``."""
    if node.is_int_constant() or node.is_real_constant():
        v = node.constant_value()
        return v if isinstance(v, int | Fraction) else Fraction(v)
    return None


def _arg_spec(arg: Any, where: str) -> tuple[str, str]:
    """Compile an atom argument into ``("v", variable name)`` or ``("c", object name)``."""
    if arg.is_parameter_exp():
        return ("v", arg.parameter().name)
    if arg.is_variable_exp():
        return ("v", arg.variable().name)
    if arg.is_object_exp():
        return ("c", arg.object().name)
    raise GroundingError(f"{where}: unsupported argument {arg}")


def _atom(node: Any, where: str) -> tuple[str, tuple[tuple[str, str], ...]]:
    """Compile a fluent expression into ``(name, arg specs)``."""
    return node.fluent().name, tuple(_arg_spec(a, where) for a in node.args)


def _resolve(spec: tuple[tuple[str, str], ...], env: dict[str, str]) -> tuple[str, ...]:
    """Object names of an atom's arguments under the binding ``env``."""
    return tuple(env[n] if k == "v" else n for k, n in spec)


Env = dict[str, str]
"""A binding: variable (parameter) name -> object name."""


def _args_getter(spec: tuple[tuple[str, str], ...]) -> Callable[[Env], tuple[str, ...]]:
    """``env -> object names`` of an atom's arguments (:func:`_resolve` with ``spec`` fixed)."""
    if all(k == "v" for k, _ in spec):
        names = tuple(n for _, n in spec)
        if not names:
            return lambda env: ()
        if len(names) == 1:
            (a,) = names
            return lambda env: (env[a],)
        if len(names) == 2:
            a, b = names
            return lambda env: (env[a], env[b])
        return lambda env: tuple(env[n] for n in names)
    return lambda env: tuple(env[n] if k == "v" else n for k, n in spec)


def _scaled(e: LinearExpr, factor: Number) -> LinearExpr:
    """``factor * e``, as :meth:`LinearExpr.scale`, without the multiplications by 0 and 1 (the same
    values: a grounding multiplies a table's value by one variable tens of thousands of times)."""
    if factor == 1:
        return LinearExpr(dict(e.coefs), e.const)
    return LinearExpr({v: factor if c == 1 else c * factor for v, c in e.coefs.items()},
                      e.const if e.const == 0 else e.const * factor)


@dataclass
class _Condition:
    """A conjunction split by kind (static / fluent, positive / negative, numeric)."""

    static_pos: list = field(default_factory=list)
    static_neg: list = field(default_factory=list)
    fluent_pos: list = field(default_factory=list)
    fluent_neg: list = field(default_factory=list)
    numeric: list = field(default_factory=list)
    equal: list = field(default_factory=list)
    #: Disjunctions, implications and quantified conditions, grounded per binding into a disjunctive
    #: normal form (:meth:`GroundedDomain._disjuncts`).
    complex: list = field(default_factory=list)
    false: bool = False


# ----------------------------------------------------------------------------- grounder

class GroundedDomain:
    """The episode-independent part of a grounding.

    Parameters
    ----------
    problem : unified_planning.model.Problem
        Any problem of the mission; its initial state and goals are not used
        except for the static facts.
    """

    def __init__(self, problem: Any) -> None:
        self._problem_ref = problem
        self.static = _static_fluents(problem)
        #: Numeric fluents only ever updated, never read (their updates are not grounded).
        self.write_only = write_only_fluents(problem)
        #: Ground variables of :attr:`write_only` some action updates (``(name, args)``).
        self.dropped: set[tuple[str, tuple[str, ...]]] = set()
        #: Ground actions left out because they read an undefined value (one example kept).
        self.undefined_actions = 0
        self.undefined_example = ""
        #: Some condition was grounded from a disjunction or a quantifier (see :meth:`_disjuncts`).
        self.adl = False
        self.fact_index: dict[tuple, int] = {}
        self.facts: list[str] = []
        self.var_index: dict[tuple, int] = {}
        self.var_names: list[str] = []
        self.static_vars: set[int] = set()
        self._types: dict[str, list[str]] = {}
        self._index_cache: dict[tuple, dict] = {}
        #: Schema expressions compiled once into functions of a binding (see :meth:`_lin`); each entry
        #: keeps its node, so that the ``id`` in its key is never reused while it is cached.
        self._compiled: dict[tuple, tuple[Any, Any]] = {}
        #: Initial values of the episode being built: a fluent no action changes is read as a constant.
        self._frozen: dict[tuple[str, tuple[str, ...] | None], Number | None] | None = None
        self._load_statics(problem)
        self.actions: list[Action] = []
        self.metric = "plan-length"
        self.metric_expr: LinearExpr | None = None
        metric = problem.quality_metrics[0] if problem.quality_metrics else None
        for action in problem.actions:
            self._ground_action(problem, action, metric)
        if metric is not None:
            name = type(metric).__name__
            if name == "MinimizeActionCosts":
                self.metric = "action-costs"
            elif name == "MinimizeExpressionOnFinalState":
                self.metric = "final-value"
                self.metric_expr = self._linear(metric.expression, {}, "metric")
            elif name == "MaximizeExpressionOnFinalState":
                self.metric = "final-value"
                self.metric_expr = self._linear(metric.expression, {}, "metric").scale(-1)
            elif name != "MinimizeSequentialPlanLength":
                raise GroundingError(f"metric {metric}: unsupported")
        self.constraints: list[LinearCondition] = []
        self.forbidden: list[tuple[int, int]] = []
        for inv in problem.state_invariants:
            self._invariant(problem, inv)
        self.constraints.extend(self._bounds(problem))

    # -- statics -------------------------------------------------------------------------
    def _objects(self, problem: Any, typ: Any) -> list[str]:
        key = str(typ)
        if key not in self._types:
            self._types[key] = [o.name for o in problem.objects(typ)]
        return self._types[key]

    def _load_statics(self, problem: Any) -> None:
        """Read static relations and tables from the initial values."""
        self.relations: dict[str, set[tuple[str, ...]]] = {}
        self.tables: dict[str, dict[tuple[str, ...], Number | None]] = {}
        self.table_default: dict[str, Number | None] = {}
        defaults = problem.fluents_defaults
        static = [f for f in problem.fluents if f.name in self.static]
        for f in static:
            if f.type.is_bool_type():
                self.relations[f.name] = set()
            elif f.arity > 0:
                self.tables[f.name] = {}
                d = defaults.get(f)
                self.table_default[f.name] = None if d is None else _const_value(d)
        for fexp, value in problem.explicit_initial_values.items():
            name = fexp.fluent().name
            if name in self.relations:
                if value.is_true():
                    self.relations[name].add(tuple(a.object().name for a in fexp.args))
            elif name in self.tables:
                self.tables[name][tuple(a.object().name for a in fexp.args)] = _const_value(value)
        for f in static:
            if f.type.is_bool_type() and defaults.get(f) is not None and defaults[f].is_true():
                # default-true static predicate: all tuples minus the explicit false ones
                false = {
                    tuple(a.object().name for a in k.args)
                    for k, v in problem.explicit_initial_values.items()
                    if k.fluent() == f and v.is_false()
                }
                domains = [self._objects(problem, p.type) for p in f.signature]
                self.relations[f.name] = {t for t in itertools.product(*domains) if t not in false}

    # -- ids -----------------------------------------------------------------------------
    def fact(self, name: str, args: tuple[str, ...]) -> int:
        """Id of the ground fact ``(name args...)``, created on first use."""
        key = (name, args)
        i = self.fact_index.get(key)
        if i is None:
            i = len(self.facts)
            self.fact_index[key] = i
            self.facts.append("(" + " ".join((name, *args)) + ")")
        return i

    def var(self, name: str, args: tuple[str, ...]) -> int:
        """Id of the ground numeric variable ``(name args...)``, created on first use."""
        key = (name, args)
        i = self.var_index.get(key)
        if i is None:
            i = len(self.var_names)
            self.var_index[key] = i
            self.var_names.append("(" + " ".join((name, *args)) + ")")
            if name in self.static:
                self.static_vars.add(i)
        return i

    # -- conditions ----------------------------------------------------------------------
    def _split(self, node: Any, where: str, out: _Condition | None = None) -> _Condition:
        """Split a conjunctive condition into a :class:`_Condition`."""
        out = out if out is not None else _Condition()
        if node.is_and():
            for a in node.args:
                self._split(a, where, out)
        elif node.is_bool_constant():
            if not node.constant_value():
                out.false = True
        elif node.is_fluent_exp():
            name, spec = _atom(node, where)
            (out.static_pos if name in self.relations else out.fluent_pos).append((name, spec))
        elif node.is_not() and node.arg(0).is_fluent_exp():
            name, spec = _atom(node.arg(0), where)
            (out.static_neg if name in self.relations else out.fluent_neg).append((name, spec))
        elif node.is_equals() and node.arg(0).type.is_user_type():
            out.equal.append((_arg_spec(node.arg(0), where), _arg_spec(node.arg(1), where), True))
        elif node.is_not() and node.arg(0).is_equals() and node.arg(0).arg(0).type.is_user_type():
            e = node.arg(0)
            out.equal.append((_arg_spec(e.arg(0), where), _arg_spec(e.arg(1), where), False))
        elif node.is_le() or node.is_lt() or node.is_equals():
            out.numeric.append((node, False))
        elif node.is_not() and (node.arg(0).is_le() or node.arg(0).is_lt() or node.arg(0).is_equals()):
            out.numeric.append((node.arg(0), True))
        elif node.is_or() or node.is_implies() or node.is_iff() or node.is_exists() or node.is_forall() or (
                node.is_not() and not node.arg(0).is_fluent_exp()):
            out.complex.append(node)  # grounded per binding (:meth:`_disjuncts`)
        else:
            raise GroundingError(f"{where}: unsupported condition {node} (only conjunctions of literals "
                                 "and linear comparisons)")
        return out

    def _comparison(self, node: Any, negated: bool, env: dict[str, str],
                    where: str) -> LinearCondition | bool:
        """Ground ``node`` (a comparison) into a condition, or a Boolean when constant."""
        key = (id(node), negated, where)
        hit = self._compiled.get(key)
        if hit is None:
            hit = self._compiled[key] = (node, self._compile_comparison(node, negated, where))
        return hit[1](env)

    def _compile_comparison(self, node: Any, negated: bool, where: str) -> Callable[[Env], Any]:
        """``env -> LinearCondition | bool`` for the comparison ``node`` (see :meth:`_comparison`)."""
        left = self._lin(node.arg(0), where)
        right = self._lin(node.arg(1), where)
        if node.is_le():
            op = ">" if negated else "<="
        elif node.is_lt():
            op = ">=" if negated else "<"
        else:
            op = "!=" if negated else "=="

        def compare(env: Env) -> LinearCondition | bool:
            expr = left(env) + right(env).scale(-1)
            cond = LinearCondition(expr, op)
            if expr.is_constant():
                return cond.holds(())
            return cond
        return compare

    def _linear(self, node: Any, env: dict[str, str], where: str) -> LinearExpr:
        """Ground a numeric expression into a :class:`LinearExpr`."""
        return self._lin(node, where)(env)

    def _lin(self, node: Any, where: str) -> Callable[[Env], LinearExpr]:
        """The numeric expression ``node`` compiled once into a function of a binding.

        Grounding evaluates each schema expression once per binding (tens of thousands of times);
        walking unified-planning's expression tree each time dominated the grounding. The function
        raises what the walk would, in the same order, when it is called (never when compiled).
        """
        key = (id(node), where)
        hit = self._compiled.get(key)
        if hit is None:
            hit = self._compiled[key] = (node, self._compile_linear(node, where))
        return hit[1]

    def _compile_linear(self, node: Any, where: str) -> Callable[[Env], LinearExpr]:
        """``env -> LinearExpr`` for the numeric expression ``node`` (see :meth:`_lin`)."""
        c = _const_value(node)
        if c is not None:
            return lambda env: LinearExpr({}, c)
        if node.is_fluent_exp():
            return self._compile_fluent(node, where)
        subs = [self._lin(a, where) for a in node.args]
        if node.is_plus():
            first, rest = (subs[0], subs[1:]) if len(subs) > 1 else (lambda env: LinearExpr(), subs)

            def plus(env: Env) -> LinearExpr:
                total = first(env)
                for sub in rest:
                    total = total + sub(env)
                return total
            return plus
        if node.is_minus():
            def minus(env: Env) -> LinearExpr:
                first = subs[0](env)
                for sub in subs[1:]:
                    first = first + sub(env).scale(-1)
                return first
            return minus
        if node.is_times() and len(subs) == 2:
            a, b = subs

            def product(env: Env) -> LinearExpr:
                x, y = a(env), b(env)
                if x.is_constant():
                    return _scaled(y, x.const)
                if y.is_constant():
                    return _scaled(x, y.const)
                raise GroundingError(f"{where}: non-linear product {node}")
            return product
        if node.is_times():
            def times(env: Env) -> LinearExpr:
                total = subs[0](env) if subs else LinearExpr({}, 1)
                for sub in subs[1:]:
                    e = sub(env)
                    if e.is_constant():
                        total = total.scale(e.const)
                    elif total.is_constant():
                        total = e.scale(total.const)
                    else:
                        raise GroundingError(f"{where}: non-linear product {node}")
                return total
            return times
        if node.is_div():
            def div(env: Env) -> LinearExpr:
                num = subs[0](env)
                den = subs[1](env)
                if not den.is_constant() or den.const == 0:
                    raise GroundingError(f"{where}: division by a non-constant {node}")
                return num.scale(Fraction(1) / den.const)
            return div

        def unsupported(env: Env) -> LinearExpr:
            raise GroundingError(f"{where}: unsupported numeric expression {node}")
        return unsupported

    def _compile_fluent(self, node: Any, where: str) -> Callable[[Env], LinearExpr]:
        """``env -> LinearExpr`` of a numeric fluent: a static table's value, a variable, or (while an
        episode's goal is grounded) the initial value of a fluent no action changes."""
        name = node.fluent().name
        try:
            get = _args_getter(tuple(_arg_spec(a, where) for a in node.args))
        except GroundingError as err:
            failure = err

            def bad(env: Env) -> LinearExpr:
                raise failure
            return bad
        if name in self.tables:
            table, default = self.tables[name], self.table_default[name]

            def static(env: Env) -> LinearExpr:
                args = get(env)
                v = table.get(args, default)
                if v is None:
                    raise UndefinedValue(f"{where}: static fluent {name}{args} has no value")
                return LinearExpr({}, v)
            return static

        def variable(env: Env) -> LinearExpr:
            args = get(env)
            if self._frozen is not None and (name, args) not in self.var_index:
                # no action of the grounding changes it: its initial value for the whole episode
                v = self._frozen.get((name, args), self._frozen.get((name, None)))
                if v is None:
                    raise UndefinedValue(f"{where}: numeric fluent {name}{args} has no value")
                return LinearExpr({}, v)
            return LinearExpr({self.var(name, args): 1}, 0)
        return variable

    # -- joins ---------------------------------------------------------------------------
    def _join(self, atoms: list, env_vars: list[str], rows: list[tuple], free: list[tuple[str, list[str]]]
              ) -> tuple[list[str], list[tuple]]:
        """Join ``rows`` (bindings of ``env_vars``) with static ``atoms``, then with types.

        Parameters
        ----------
        atoms : list
            Static positive atoms ``(name, spec)``.
        env_vars : list of str
            Variables already bound in each row.
        rows : list of tuple
            Current bindings.
        free : list of (str, list of str)
            Variables to bind, with the objects of their type.

        Returns
        -------
        (list of str, list of tuple)
            The variable order and the joined rows.
        """
        bound = list(env_vars)
        types = {v: objs for v, objs in free}
        pending = list(atoms)
        while pending and rows:
            pending.sort(key=lambda a: (-sum(1 for k, n in a[1] if k == "c" or n in bound),
                                        len(self.relations[a[0]])))
            name, spec = pending.pop(0)
            key_pos = tuple(i for i, (k, n) in enumerate(spec) if k == "c" or n in bound)
            new_vars: list[str] = []
            for k, n in spec:
                if k == "v" and n not in bound and n not in new_vars:
                    new_vars.append(n)
            cache_key = (name, spec, key_pos, tuple(new_vars), tuple(str(id(types.get(v))) for v in new_vars))
            index = self._index_cache.get(cache_key)
            if index is None:
                index = {}
                type_sets = [set(types[v]) if v in types else None for v in new_vars]
                for tup in sorted(self.relations[name]):
                    vals: dict[str, str] = {}
                    ok = True
                    for i, (k, n) in enumerate(spec):
                        if k == "v" and i not in key_pos:
                            if vals.setdefault(n, tup[i]) != tup[i]:
                                ok = False
                                break
                    if not ok:
                        continue
                    nv = tuple(vals[v] for v in new_vars)
                    if any(ts is not None and o not in ts for ts, o in zip(type_sets, nv)):
                        continue
                    index.setdefault(tuple(tup[i] for i in key_pos), []).append(nv)
                self._index_cache[cache_key] = index
            pos = {v: j for j, v in enumerate(bound)}
            getters = [(True, pos[spec[i][1]]) if spec[i][0] == "v" else (False, spec[i][1]) for i in key_pos]
            out = []
            for row in rows:
                key = tuple(row[g] if isv else g for isv, g in getters)
                for nv in index.get(key, ()):
                    out.append(row + nv)
            rows = out
            bound.extend(new_vars)
        for v, objs in free:
            if v not in bound:
                rows = [row + (o,) for row in rows for o in objs]
                bound.append(v)
        return bound, rows

    def _static_ok(self, cond: _Condition, env: dict[str, str]) -> bool:
        """Check static negative atoms and (in)equalities under ``env``."""
        for name, spec in cond.static_neg:
            if _resolve(spec, env) in self.relations[name]:
                return False
        for a, b, positive in cond.equal:
            va = env[a[1]] if a[0] == "v" else a[1]
            vb = env[b[1]] if b[0] == "v" else b[1]
            if (va == vb) != positive:
                return False
        return True

    def _fluent_part(self, cond: _Condition, env: dict[str, str], where: str
                     ) -> tuple[int, int, list[LinearCondition]] | None:
        """Ground the fluent part of ``cond``; ``None`` if statically false."""
        pos = 0
        neg = 0
        for name, spec in cond.fluent_pos:
            pos |= 1 << self.fact(name, _resolve(spec, env))
        for name, spec in cond.fluent_neg:
            neg |= 1 << self.fact(name, _resolve(spec, env))
        if pos & neg:
            return None
        nums = []
        for node, negated in cond.numeric:
            c = self._comparison(node, negated, env, where)
            if c is False:
                return None
            if c is not True:
                nums.append(c)
        return pos, neg, nums

    def _disjuncts(self, cond: _Condition, env: dict[str, str], where: str, problem: Any,
                   fact: Callable[[str, tuple[str, ...]], int] | None = None
                   ) -> list[tuple[int, int, list[LinearCondition]]]:
        """The ground condition ``cond`` under ``env`` as disjuncts ``(pos, neg, numeric)``: one when
        ``cond`` is a conjunction of literals, none when it is false.

        Its disjunctions, implications and quantified parts (:attr:`_Condition.complex`) are grounded
        over the objects, static atoms evaluated, and put in disjunctive normal form (:func:`_dnf`),
        as Fast Downward's translator does, instead of unified-planning's compilers (which rewrite
        the lifted problem and took the whole limit on ADL miconic).

        Raises
        ------
        NeedsCompilation
            When the normal form would have more than :data:`DNF_LIMIT` disjuncts.
        """
        fact = fact or self.fact
        base = self._fluent_part(cond, env, where)
        if base is None:
            return []
        if not cond.complex:
            return [base]
        self.adl = True
        formula = ("and", [self._formula(problem, n, env, where) for n in cond.complex])
        out = []
        for pos_keys, neg_keys, nums in _dnf(formula, where):
            pos, neg = base[0], base[1]
            for name, args in pos_keys:
                pos |= 1 << fact(name, args)
            for name, args in neg_keys:
                neg |= 1 << fact(name, args)
            if not pos & neg:
                out.append((pos, neg, base[2] + list(nums)))
        return out

    # -- actions -------------------------------------------------------------------------
    def _ground_action(self, problem: Any, action: Any, metric: Any) -> None:
        """Instantiate one action schema."""
        where = f"while grounding action {action.name}"
        params = [(p.name, self._objects(problem, p.type)) for p in action.parameters]
        pre = _Condition()
        for p in action.preconditions:
            self._split(p, where, pre)
        if pre.false:
            return
        cost_node = None
        if metric is not None and type(metric).__name__ == "MinimizeActionCosts":
            cost_node = metric.get_action_cost(action)
        effects = [(e, self._split(e.condition, f"{where}: effect {e}")) for e in action.effects]
        order, rows = self._join(pre.static_pos, [], [()], params)
        pnames = [p.name for p in action.parameters]
        for k, row in enumerate(rows):
            if k & 63 == 0:
                check_time()
            env = dict(zip(order, row))
            if not self._static_ok(pre, env):
                continue
            args = tuple(env[n] for n in pnames)
            try:
                self.actions.extend(self._instance(problem, action, args, pre, effects, env, where,
                                                   cost_node))
            except UndefinedValue as err:  # PDDL: an action that reads an undefined value is inapplicable
                self.undefined_actions += 1
                self.undefined_example = self.undefined_example or str(err)
                continue

    def _instance(self, problem: Any, action: Any, args: tuple[str, ...], pre: _Condition, effects: list,
                  env: dict[str, str], where: str, cost_node: Any) -> list[Action]:
        """The ground actions of ``action`` under ``env``: none when its preconditions are false, one
        per disjunct of a disjunctive precondition (the same name and arguments, the same effects).

        Raises
        ------
        UndefinedValue
            When one of its conditions, effects or its cost reads a value never set.
        """
        disjuncts = self._disjuncts(pre, env, where, problem)
        if not disjuncts:
            return []
        act = Action(action.name, args, pre=disjuncts[0][0], neg_pre=disjuncts[0][1],
                     numeric_pre=disjuncts[0][2], up_action=action)
        for eff, econd in effects:
            self._ground_effect(act, eff, econd, env, where)
        if cost_node is not None:
            cexpr = self._linear(cost_node, env, where)
            act.cost = cexpr.const
            act.cost_expr = None if cexpr.is_constant() else cexpr
        elif self.metric != "action-costs":
            act.cost = 1
        out = [act] + [dataclasses.replace(act, pre=pos, neg_pre=neg, numeric_pre=nums)
                       for pos, neg, nums in disjuncts[1:]]
        return [a for a in out if not a.pre & a.neg_pre]

    def _ground_effect(self, act: Action, eff: Any, cond: _Condition, env: dict[str, str],
                       where: str) -> None:
        """Ground one (possibly quantified, conditional) effect into ``act``."""
        if cond.false:
            return
        if eff.is_forall():
            free = [(v.name, self._objects(self._problem_ref, v.type)) for v in eff.forall]
            order, rows = self._join(cond.static_pos, list(env), [tuple(env.values())], free)
            envs = [dict(zip(order, r)) for r in rows]
        else:
            if any(_resolve(s, env) not in self.relations[n] for n, s in cond.static_pos):
                return
            envs = [env]
        for e in envs:
            if not self._static_ok(cond, e):
                continue
            disjuncts = self._disjuncts(cond, e, where, self._problem_ref)
            name, get, boolean, kind, value = self._effect_parts(eff, where)
            if len(disjuncts) > 1 and not boolean:
                # one conditional effect per disjunct would apply a numeric update more than once
                raise NeedsCompilation(f"{where}: a numeric effect {eff} under a disjunctive condition")
            args = get(e)
            for pos, neg, nums in disjuncts:
                target: Action | ConditionalEffect = (act if not (pos or neg or nums)
                                                      else ConditionalEffect(pos, neg, numeric_pre=nums))
                if boolean:
                    bit = 1 << self.fact(name, args)
                    if kind is None:
                        raise GroundingError(f"{where}: non-constant Boolean assignment {eff}")
                    if kind:
                        target.add |= bit
                    else:
                        target.delete |= bit
                elif name in self.write_only:
                    self.dropped.add((name, args))  # read by nothing: cannot change which plans reach it
                else:
                    target.numeric_eff.append(NumericEffect(self.var(name, args), kind, value(e)))
                if isinstance(target, ConditionalEffect):
                    act.conditional.append(target)

    def _effect_parts(self, eff: Any, where: str) -> tuple[str, Callable[[Env], tuple[str, ...]], bool, Any,
                                                           Any]:
        """What grounding ``eff`` needs, read from unified-planning's nodes once per effect: the target's
        name, its arguments' getter, whether it is Boolean, then the value added (Boolean; ``None`` if
        not a constant) or the numeric update's kind, and the value's compiled expression."""
        key = (id(eff), where)
        hit = self._compiled.get(key)
        if hit is None:
            fexp = eff.fluent
            get = _args_getter(tuple(_arg_spec(a, where) for a in fexp.args))
            boolean = fexp.type.is_bool_type()
            kind: bool | str | None
            value: Callable[[Env], LinearExpr] | None = None
            if boolean:
                kind = bool(eff.value.constant_value()) if eff.value.is_bool_constant() else None
            else:
                kind = "increase" if eff.is_increase() else "decrease" if eff.is_decrease() else "assign"
                value = self._lin(eff.value, where)
            hit = self._compiled[key] = (eff, (fexp.fluent().name, get, boolean, kind, value))
        return hit[1]

    def _invariant(self, problem: Any, node: Any) -> None:
        """Ground a state invariant into numeric constraints and forbidden partial states.

        The invariant is grounded (quantifiers expanded over the objects, static atoms evaluated)
        and put in conjunctive normal form; a clause of Boolean literals forbids the partial state
        falsifying it, a clause made of one numeric comparison is a constraint.
        """
        where = f"state invariant {node}"
        for clause in _cnf(self._formula(problem, node, {}, where), where):
            if clause is True:
                continue
            present = absent = 0
            numeric = []
            for lit in clause:
                if lit[0] == "fact":
                    _, name, args, positive = lit
                    bit = 1 << self.fact(name, args)
                    if positive:
                        absent |= bit
                    else:
                        present |= bit
                else:
                    numeric.append(lit[1])
            if not numeric:
                self.forbidden.append((present, absent))
            elif len(numeric) == 1 and not present and not absent:
                self.constraints.append(numeric[0])
            else:
                raise NeedsCompilation(f"{where}: a disjunction with a numeric condition",
                                       ("STATE_INVARIANTS_REMOVING", "QUANTIFIERS_REMOVING",
                                        "DISJUNCTIVE_CONDITIONS_REMOVING"))

    def _formula(self, problem: Any, node: Any, env: dict[str, str], where: str) -> Any:
        """Ground a condition into a tree of ``("and"|"or", [...])``, literals and Booleans."""
        if node.is_bool_constant():
            return bool(node.constant_value())
        if node.is_and() or node.is_or():
            parts = [self._formula(problem, a, env, where) for a in node.args]
            return ("and" if node.is_and() else "or", parts)
        if node.is_not():
            return _negate(self._formula(problem, node.arg(0), env, where))
        if node.is_implies():
            return ("or", [_negate(self._formula(problem, node.arg(0), env, where)),
                           self._formula(problem, node.arg(1), env, where)])
        if node.is_iff():
            a = self._formula(problem, node.arg(0), env, where)
            b = self._formula(problem, node.arg(1), env, where)
            return ("and", [("or", [_negate(a), b]), ("or", [a, _negate(b)])])
        if node.is_forall() or node.is_exists():
            variables = node.variables()
            parts = []
            for combo in itertools.product(*(self._objects(problem, v.type) for v in variables)):
                inner = dict(env)
                inner.update({v.name: o for v, o in zip(variables, combo)})
                parts.append(self._formula(problem, node.arg(0), inner, where))
            return ("and" if node.is_forall() else "or", parts)
        if node.is_fluent_exp() and node.type.is_bool_type():
            name, spec = _atom(node, where)
            args = _resolve(spec, env)
            if name in self.relations:
                return args in self.relations[name]
            return ("fact", name, args, True)
        if node.is_equals() and node.arg(0).type.is_user_type():
            a = _resolve((_arg_spec(node.arg(0), where),), env)
            b = _resolve((_arg_spec(node.arg(1), where),), env)
            return a == b
        if node.is_le() or node.is_lt() or node.is_equals():
            c = self._comparison(node, False, env, where)
            return c if isinstance(c, bool) else ("num", c)
        raise GroundingError(f"{where}: unsupported condition {node}")

    def _bounds(self, problem: Any) -> list[LinearCondition]:
        """Constraints ``lower <= x <= upper`` of every numeric variable of a bounded type."""
        out = []
        for (name, _args), i in self.var_index.items():
            typ = problem.fluent(name).type
            lower = getattr(typ, "lower_bound", None)
            upper = getattr(typ, "upper_bound", None)
            if lower is not None:
                out.append(LinearCondition(LinearExpr({i: -1}, Fraction(lower)), "<="))
            if upper is not None:
                out.append(LinearCondition(LinearExpr({i: 1}, -Fraction(upper)), "<="))
        return out

    # -- episodes ------------------------------------------------------------------------
    def episode(self, problem: Any, goal_clauses: bool = False) -> Task:
        """Build the task of one episode (initial state, goals) on this grounding.

        Parameters
        ----------
        problem : unified_planning.model.Problem
            A problem with the same actions, objects and static facts.
        goal_clauses : bool
            A goal that stays a disjunction once grounded is compiled into goal clauses
            (:meth:`_goal_clauses`: synthetic actions whose names start with ``#``, which the
            caller leaves out of the plan); otherwise it raises :class:`NeedsCompilation`.

        Returns
        -------
        Task
            A task sharing this grounding's actions.
        """
        facts = list(self.facts)
        fact_index = dict(self.fact_index)

        def fid(name: str, args: tuple[str, ...]) -> int:
            i = fact_index.get((name, args))
            if i is None:
                i = len(facts)
                fact_index[(name, args)] = i
                facts.append("(" + " ".join((name, *args)) + ")")
            return i

        init = 0
        defaults = problem.fluents_defaults
        frozen: dict[tuple[str, tuple[str, ...] | None], Number | None] = {}
        for fexp, value in problem.explicit_initial_values.items():
            f = fexp.fluent()
            if f.name in self.relations or f.name in self.tables:
                continue
            args = tuple(a.object().name for a in fexp.args)
            if f.type.is_bool_type():
                if value.is_true():
                    init |= 1 << fid(f.name, args)
            else:
                frozen[(f.name, args)] = _const_value(value)
        for f, d in defaults.items():
            if not f.type.is_bool_type() and f.name not in self.tables:
                frozen[(f.name, None)] = _const_value(d)  # the default of every other instance
        # undefined numeric values stay None: no condition reading them holds
        values: list[Number | None] = [frozen.get(key, frozen.get((key[0], None))) for key in self.var_index]
        bool_defaults = {f.name for f, d in defaults.items() if f.type.is_bool_type() and d.is_true()}
        if bool_defaults:
            explicit_false = {(k.fluent().name, tuple(a.object().name for a in k.args))
                              for k, v in problem.explicit_initial_values.items() if v.is_false()}
            for (name, args), i in list(fact_index.items()):
                if name in bool_defaults and (name, args) not in explicit_false:
                    init |= 1 << i
        task = Task(facts=facts, numeric_names=list(self.var_names), actions=self.actions, init=init,
                    init_numeric=values, metric=self.metric, metric_expr=self.metric_expr,
                    constraints=list(self.constraints), forbidden=list(self.forbidden), adl=self.adl)
        unset = sorted({name for name, args in self.dropped
                        if frozen.get((name, args), frozen.get((name, None))) is None})
        if unset:
            task.notes.append(f"{', '.join(unset)}: updated, never read, and without an initial value: "
                              "planned as if it started at 0 (as IPC planners do; unified-planning's "
                              "validator refuses a plan that updates an undefined value)")
        if self.undefined_actions:
            task.notes.append(f"{self.undefined_actions} ground actions read a value never set and are "
                              f"inapplicable (first: {self.undefined_example})")
        goal = _Condition()
        for g in problem.goals:
            self._split(g, "while grounding the goal", goal)
        self._frozen = frozen
        try:
            self._episode_goal(problem, task, goal, fid, goal_clauses)
        finally:
            self._frozen = None
        return task

    def _episode_goal(self, problem: Any, task: Task, goal: _Condition, fid: Any,
                      goal_clauses: bool = False) -> None:
        """Ground the goal of an episode into ``task``."""
        if goal.false or not self._static_ok(goal, {}):
            task.unsolvable = True
        for name, spec in goal.static_pos:
            if _resolve(spec, {}) not in self.relations[name]:
                task.unsolvable = True
        if goal.complex:  # quantified goals: a conjunction once grounded (a disjunction: clauses)
            task.adl = True
            formula: Any
            try:
                formula = ("and", [self._formula(problem, n, {}, "goal") for n in goal.complex])
            except UndefinedValue:  # a comparison of an undefined value is false
                formula = False
            parts: list[_Disjunct] | None
            try:
                parts = _dnf(formula, "goal", GOAL_DNF_LIMIT)
            except NeedsCompilation:
                if not goal_clauses:
                    raise
                parts = None  # too many conjunctions: clauses
            if parts is not None and len(parts) > 1 and not goal_clauses:
                raise NeedsCompilation(f"goal: a disjunction of {len(parts)} conjunctions")
            if parts is None or len(parts) > 1:
                parts = [self._goal_clauses(task, formula, fid, goal)]
            if not parts:
                task.unsolvable = True
            else:
                pos_keys, neg_keys, nums = parts[0]
                goal.fluent_pos.extend((n, tuple(("c", a) for a in args)) for n, args in sorted(pos_keys))
                goal.fluent_neg.extend((n, tuple(("c", a) for a in args)) for n, args in sorted(neg_keys))
                task.goal_numeric.extend(nums)
        for name, spec in goal.fluent_pos:
            i = fid(name, _resolve(spec, {}))
            if not task.goal >> i & 1:
                task.goal |= 1 << i
                task.goal_facts.append(i)
        for name, spec in goal.fluent_neg:
            task.goal_neg |= 1 << fid(name, _resolve(spec, {}))
        for node, neg in goal.numeric:
            try:
                c = self._comparison(node, neg, {}, "goal")
            except UndefinedValue:  # a comparison of an undefined value is false
                c = False
            if c is False:
                task.unsolvable = True
            elif c is not True:
                task.goal_numeric.append(c)


    def _goal_clauses(self, task: Task, formula: Any, fid: Any, goal: _Condition) -> _Disjunct:
        """Compile a disjunctive goal into clauses, without its normal form (2^k conjunctions for
        k two-literal clauses): the goal's conjunctive normal form; its one-literal clauses stay
        goal conditions (returned), each longer clause ``k`` becomes a goal fact ``(#clause k)``
        added by one synthetic action per literal (``#clause-k-j``, precondition: the literal and
        ``(#end)``). A synthetic ``#end`` adds ``(#end)``, which every action of the task then
        needs false: the state is frozen, so the clauses are read in the final state, as the goal
        is. ``#end`` itself needs the rest of the goal (its literals and comparisons, ``goal`` too),
        so that no search ends before them. The task's actions become a copy of the grounding's
        (with that precondition) plus these.
        """
        try:
            clauses = _cnf(formula, "goal")
        except GroundingError as err:  # too large in conjunctive normal form too
            raise NeedsCompilation(str(err)) from None
        if clauses == [True]:
            return (frozenset(), frozenset(), ())
        pos: set = set()
        neg: set = set()
        nums: list = []
        long = []
        for clause in clauses:
            if len(clause) == 1:
                lit = clause[0]
                if lit[0] == "fact":
                    (pos if lit[3] else neg).add((lit[1], lit[2]))
                else:
                    nums.append(lit[1])
            else:
                long.append(clause)
        if not long:
            return (frozenset(pos), frozenset(neg), tuple(nums))
        end = 1 << fid("#end", ())
        actions = [dataclasses.replace(a, neg_pre=a.neg_pre | end) for a in task.actions]
        finish = Action("#end", (), add=end, cost=0, numeric_pre=list(nums))
        for name, args in pos:
            finish.pre |= 1 << fid(name, args)
        for name, args in neg:
            finish.neg_pre |= 1 << fid(name, args)
        for name, spec in goal.fluent_pos:
            finish.pre |= 1 << fid(name, _resolve(spec, {}))
        for name, spec in goal.fluent_neg:
            finish.neg_pre |= 1 << fid(name, _resolve(spec, {}))
        for node, negated in goal.numeric:
            try:
                c = self._comparison(node, negated, {}, "goal")
            except UndefinedValue:  # the goal is false whatever #end needs
                continue
            if not isinstance(c, bool):
                finish.numeric_pre.append(c)
        actions.append(finish)
        for k, clause in enumerate(long):
            done = fid("#clause", (str(k),))
            pos.add(("#clause", (str(k),)))
            for j, lit in enumerate(clause):
                act = Action(f"#clause-{k}-{j}", (), pre=end, add=1 << done, cost=0)
                if lit[0] == "fact":
                    bit = 1 << fid(lit[1], lit[2])
                    if lit[3]:
                        act.pre |= bit
                    else:
                        act.neg_pre |= bit
                else:
                    act.numeric_pre = [lit[1]]
                if not act.pre & act.neg_pre:
                    actions.append(act)
        task.actions = actions
        task.notes.append(f"the goal's {len(long)} disjunctive clauses are reached by synthetic actions "
                          "after a synthetic #end (left out of the plan)")
        return (frozenset(pos), frozenset(neg), tuple(nums))


def _negate(f: Any) -> Any:
    """Negation of a formula of :meth:`GroundedDomain._formula`, pushed down to the literals."""
    if isinstance(f, bool):
        return not f
    if f[0] == "and":
        return ("or", [_negate(x) for x in f[1]])
    if f[0] == "or":
        return ("and", [_negate(x) for x in f[1]])
    if f[0] == "fact":
        return ("fact", f[1], f[2], not f[3])
    c = f[1]
    neg = {"<=": ">", "<": ">=", ">=": "<", ">": "<=", "==": "!=", "!=": "=="}[c.op]
    return ("num", LinearCondition(c.expr, neg))


def _cnf(f: Any, where: str, limit: int = 100_000) -> list[Any]:
    """Clauses (lists of literals) of a negation-normal formula; ``[True]`` when it is valid."""
    if f is True:
        return [True]
    if f is False:
        return [[]]
    if f[0] == "and":
        out: list[Any] = []
        for x in f[1]:
            out.extend(c for c in _cnf(x, where, limit) if c is not True)
        return out or [True]
    if f[0] == "or":
        clauses: list[Any] = [[]]
        for x in f[1]:
            sub = _cnf(x, where, limit)
            if sub == [True]:
                return [True]
            clauses = [a + b for a in clauses for b in sub]
            if len(clauses) > limit:
                raise GroundingError(f"{where}: too large in conjunctive normal form")
        return clauses
    return [[f]]


DNF_LIMIT = 256
"""Most disjuncts a ground condition may have in disjunctive normal form (more: unified-planning's
compilers are tried instead; ADL miconic f5-0 needs at most 2 per ground action)."""

GOAL_DNF_LIMIT = 16
"""The same for the goal, which is grounded only when it is one conjunction: a goal that stays a
disjunction goes to unified-planning's compilers, so its normal form is not built further."""

_Disjunct = tuple[frozenset, frozenset, tuple]


def _dnf(f: Any, where: str, limit: int = DNF_LIMIT) -> list[_Disjunct]:
    """Disjuncts ``(positive facts, negative facts, numeric conditions)`` of a negation-normal formula
    of :meth:`GroundedDomain._formula` (facts as ``(name, args)``); ``[]`` when it is false.

    Contradictory disjuncts are dropped and so are those another one subsumes, so a condition such
    as ``(imply (exists ...) (forall ...))`` over a few objects stays small.

    Raises
    ------
    NeedsCompilation
        With more than ``limit`` disjuncts.

    Examples
    --------
    >>> p, q = ("fact", "p", (), True), ("fact", "q", (), True)
    >>> [(sorted(a), sorted(b)) for a, b, _ in _dnf(("and", [("or", [p, q]), p]), "x")]
    [([('p', ())], [])]
    """
    if f is True:
        return [(frozenset(), frozenset(), ())]
    if f is False:
        return []
    tag = f[0]
    if tag == "fact":
        lit = frozenset([(f[1], f[2])])
        return [(lit, frozenset(), ())] if f[3] else [(frozenset(), lit, ())]
    if tag == "num":
        return [(frozenset(), frozenset(), (f[1],))]
    if tag == "or":
        out: list[_Disjunct] = []
        for x in f[1]:
            out.extend(_dnf(x, where, limit))
        return _minimal(out, where, limit)
    acc: list[_Disjunct] = [(frozenset(), frozenset(), ())]
    for x in f[1]:
        sub = _dnf(x, where, limit)
        acc = [(a[0] | b[0], a[1] | b[1], a[2] + b[2]) for a in acc for b in sub
               if not (a[0] | b[0]) & (a[1] | b[1])]
        if not acc:
            return []
        acc = _minimal(acc, where, limit)
    return acc


def _minimal(ds: list[_Disjunct], where: str, limit: int) -> list[_Disjunct]:
    """``ds`` without duplicates and without the disjuncts another one subsumes (a subset of its
    literals); numeric conditions compared by their text."""
    keyed: dict[tuple, _Disjunct] = {}
    for d in ds:
        nums = frozenset(repr(c) for c in d[2])
        keyed.setdefault((d[0], d[1], nums), d)
    items = sorted(keyed.items(), key=lambda kv: len(kv[0][0]) + len(kv[0][1]) + len(kv[0][2]))
    kept: list[tuple[tuple, _Disjunct]] = []
    for key, d in items:
        if not any(k[0] <= key[0] and k[1] <= key[1] and k[2] <= key[2] for k, _ in kept):
            kept.append((key, d))
            if len(kept) > limit:
                raise NeedsCompilation(f"{where}: more than {limit} disjuncts in disjunctive normal form")
    return [d for _, d in kept]


def _static_fluents(problem: Any) -> set[str]:
    """Names of the fluents no effect modifies."""
    changed = set()
    for a in problem.actions:
        for e in a.effects:
            changed.add(e.fluent.fluent().name)
    return {f.name for f in problem.fluents if f.name not in changed}


def _reads(node: Any, out: set[str]) -> None:
    """Add to ``out`` the names of the fluents ``node`` reads (arguments and quantified bodies too)."""
    stack = [node]
    while stack:
        n = stack.pop()
        if n.is_fluent_exp():
            out.add(n.fluent().name)
        stack.extend(n.args)


def write_only_fluents(problem: Any) -> frozenset[str]:
    """Numeric fluents some effect updates and nothing reads: no condition, goal, effect value,
    state invariant, metric or action cost, and no bounded type (whose range is a condition).

    Parameters
    ----------
    problem : unified_planning.model.Problem
        Its actions, goals, invariants and metrics are read.

    Returns
    -------
    frozenset of str
        Their names (``total-cost`` in a problem without a metric, for one).

    Examples
    --------
    >>> from unified_planning.shortcuts import Fluent, InstantaneousAction, Problem, RealType, BoolType
    >>> p, cost = Fluent("p", BoolType()), Fluent("total-cost", RealType())
    >>> a = InstantaneousAction("a")
    >>> a.add_effect(p, True)
    >>> a.add_increase_effect(cost, 1)
    >>> problem = Problem("x")
    >>> _ = problem.add_fluent(p, default_initial_value=False)
    >>> _ = problem.add_fluent(cost)
    >>> problem.add_action(a)
    >>> problem.add_goal(p)
    >>> sorted(write_only_fluents(problem))
    ['total-cost']
    """
    read: set[str] = set()
    written: set[str] = set()
    for a in problem.actions:
        for c in a.preconditions:
            _reads(c, read)
        for e in a.effects:
            written.add(e.fluent.fluent().name)
            _reads(e.condition, read)
            _reads(e.value, read)
            for arg in e.fluent.args:
                _reads(arg, read)
    for node in (*problem.goals, *problem.state_invariants):
        _reads(node, read)
    for m in problem.quality_metrics:
        for node in (getattr(m, "expression", None), *getattr(m, "costs", {}).values()):
            if node is not None:
                _reads(node, read)
    out = set()
    for f in problem.fluents:
        t = f.type
        bounded = getattr(t, "lower_bound", None) is not None or getattr(t, "upper_bound", None) is not None
        if f.name in written and f.name not in read and (t.is_int_type() or t.is_real_type()) and not bounded:
            out.add(f.name)
    return frozenset(out)


def _make_domain(problem: Any) -> GroundedDomain:
    with paused_gc():
        dom = GroundedDomain(problem)
    dom._problem_ref = None  # do not keep the first episode's problem alive
    dom._index_cache = {}
    dom._compiled = {}
    return dom


# ----------------------------------------------------------------------------- reachability

def prune_unreachable(task: Task) -> Task:
    """Drop the actions that are not relaxed-reachable from ``task.init``.

    Delete effects, negative and numeric preconditions are ignored (a
    relaxation), so no plan loses an action it needs.

    Parameters
    ----------
    task : Task
        Task to prune (not modified).

    Returns
    -------
    Task
        A task with the reachable actions only.
    """
    reached = task.init
    remaining = list(task.actions)
    kept: list[Action] = []
    changed = True
    while changed:
        changed = False
        rest = []
        for a in remaining:
            if a.pre & reached == a.pre:
                kept.append(a)
                new = a.add
                for ce in a.conditional:
                    new |= ce.add
                if new & ~reached:
                    reached |= new
                    changed = True
            else:
                rest.append(a)
        remaining = rest
    # conditional adds were counted whatever their condition: still a relaxation
    keep_ids = {id(a) for a in kept}
    return dataclasses.replace(task, actions=[a for a in task.actions if id(a) in keep_ids])


def goal_reachable(task: Task) -> bool:
    """Whether the positive goals are relaxed-reachable (a necessary condition)."""
    reached = task.init
    changed = True
    while changed:
        changed = False
        for a in task.actions:
            if a.pre & reached == a.pre:
                new = a.add
                for ce in a.conditional:
                    if ce.pos & reached == ce.pos:
                        new |= ce.add
                if new & ~reached:
                    reached |= new
                    changed = True
    return task.goal & reached == task.goal


# ----------------------------------------------------------------------------- public API

def ground(problem: Any, reachability: bool = True) -> Task:
    """Ground ``problem`` into a :class:`Task`.

    Parameters
    ----------
    problem : unified_planning.model.Problem
        A classical or numeric problem (typing, negative and equality conditions,
        ``forall``/``when`` effects, linear numeric conditions and effects).
    reachability : bool
        Prune actions not relaxed-reachable from the initial state.

    Returns
    -------
    Task
        The grounded task.

    Raises
    ------
    GroundingError
        For constructs outside the supported fragment, with context.
    """
    task = _make_domain(problem).episode(problem)
    return prune_unreachable(task) if reachability else task


def cache_key(problem: Any) -> tuple:
    """Key identifying a problem's actions, objects, metric and static facts.

    Parameters
    ----------
    problem : unified_planning.model.Problem
        The problem.

    Returns
    -------
    tuple
        Hashable key; equal keys mean the grounding can be shared.
    """
    static = _static_fluents(problem)
    static_items = []
    for fexp, value in problem.explicit_initial_values.items():
        f = fexp.fluent()
        if f.name in static and (f.arity > 0 or f.type.is_bool_type()):
            static_items.append((fexp, value))  # interned: equal nodes of one environment are one node
    # every default a static relation or table is read with (a default-true static predicate
    # or a static distance table's default changes the grounding as much as an explicit value)
    static_defaults = tuple(sorted((f.name, str(d)) for f, d in problem.fluents_defaults.items()
                                   if f.name in static and (f.arity > 0 or f.type.is_bool_type())))
    return (
        tuple(str(a) for a in problem.actions),
        tuple(str(f) for f in problem.fluents),  # signatures and types, bounds included
        tuple(str(t) for t in problem.user_types),
        tuple((o.name, str(o.type)) for o in problem.all_objects),
        tuple(str(m) for m in problem.quality_metrics),
        tuple(str(s) for s in problem.state_invariants),
        static_defaults,
        frozenset(static_items),
        write_only_fluents(problem),  # goals read fluents too: a goal may make one read
    )


class TaskCache:
    """Re-use groundings across episodes that only change the initial state and goals.

    Parameters
    ----------
    size : int
        Number of groundings kept (least recently used are dropped).

    Examples
    --------
    >>> cache = TaskCache()
    >>> task = cache.task(problem)  # doctest: +SKIP
    """

    def __init__(self, size: int = 4) -> None:
        self.size = size
        self._domains: OrderedDict[tuple, GroundedDomain] = OrderedDict()
        self.hits = 0
        self.misses = 0

    def domain(self, problem: Any) -> GroundedDomain:
        """The (cached) episode-independent grounding of ``problem``."""
        key = cache_key(problem)
        dom = self._domains.get(key)
        if dom is None:
            self.misses += 1
            dom = _make_domain(problem)
            self._domains[key] = dom
            while len(self._domains) > self.size:
                self._domains.popitem(last=False)
        else:
            self.hits += 1
            self._domains.move_to_end(key)
        return dom

    def task(self, problem: Any, goal_clauses: bool = False) -> Task:
        """The task of ``problem``, grounding only on a cache miss (``goal_clauses``: see
        :meth:`GroundedDomain.episode`)."""
        return self.domain(problem).episode(problem, goal_clauses)


SHARED = TaskCache(size=4)
"""A cache any caller may share (the ``orienteer`` engine and uavmap's reading of action costs ground
the same problem once)."""
