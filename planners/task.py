"""Plain data classes for a grounded planning task.

A :class:`Task` is what :mod:`planners.grounding` produces and what
:mod:`planners.search` consumes: propositional facts numbered ``0..F-1``,
numeric variables numbered ``0..V-1``, ground actions whose preconditions and
effects are fact sets (stored as Python ``int`` bitsets, bit ``i`` = fact ``i``)
plus linear numeric conditions and effects.

Examples
--------
>>> t = Task(facts=["(p)", "(q)"], numeric_names=["(x)"])
>>> a = Action("a", pre=0b01, add=0b10, delete=0b01, cost=1.0)
>>> t.actions.append(a)
>>> print(t.dump().splitlines()[0])
Task: 2 facts, 1 numeric variables, 1 actions
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

#: An exact number of the task: constants come from the problem as ``int`` or ``Fraction``.
Number = Fraction | int

#: Comparison operators of a :class:`LinearCondition`, applied as ``expr OP 0``.
OPERATORS = ("<=", "<", ">=", ">", "==", "!=")


def bits(indices: list[int] | set[int] | tuple[int, ...]) -> int:
    """Return the bitset with the given bit indices set.

    Parameters
    ----------
    indices : iterable of int
        Fact indices.

    Returns
    -------
    int
        Bitset.
    """
    value = 0
    for i in indices:
        value |= 1 << i
    return value


def indices(bitset: int) -> list[int]:
    """Return the indices of the set bits of ``bitset`` in increasing order.

    Parameters
    ----------
    bitset : int
        A non-negative integer.

    Returns
    -------
    list of int
        The set bit positions.
    """
    out = []
    while bitset:
        low = bitset & -bitset
        out.append(low.bit_length() - 1)
        bitset ^= low
    return out


@dataclass
class LinearExpr:
    """A linear expression ``const + sum(coef * var)`` over numeric variables, with exact coefficients.

    Parameters
    ----------
    coefs : dict of int to Fraction
        Variable index -> coefficient.
    const : Fraction
        Constant term.
    """

    coefs: dict[int, Number] = field(default_factory=dict)
    const: Number = 0

    def evaluate(self, values: tuple[Number | None, ...] | list[Number | None]) -> Number | None:
        """Evaluate the expression exactly; ``None`` when it reads an undefined value."""
        total = self.const
        for var, coef in self.coefs.items():
            x = values[var]
            if x is None:
                return None
            total += coef * x
        return total

    def __add__(self, other: LinearExpr) -> LinearExpr:
        coefs = dict(self.coefs)
        for var, coef in other.coefs.items():
            coefs[var] = coefs.get(var, 0) + coef
        return LinearExpr({v: c for v, c in coefs.items() if c != 0}, self.const + other.const)

    def scale(self, factor: Number) -> LinearExpr:
        """Return ``factor * self``."""
        return LinearExpr({v: c * factor for v, c in self.coefs.items()}, self.const * factor)

    def is_constant(self) -> bool:
        """True when the expression has no variables."""
        return not self.coefs

    def text(self, names: list[str]) -> str:
        """Human-readable form using variable ``names``."""
        parts = [f"{float(c):g}*{names[v]}" for v, c in sorted(self.coefs.items())]
        if self.const or not parts:
            parts.append(f"{float(self.const):g}")
        return " + ".join(parts)


@dataclass
class LinearCondition:
    """A numeric condition ``expr OP 0``.

    Parameters
    ----------
    expr : LinearExpr
        Left-hand side (right-hand side moved over).
    op : str
        One of :data:`OPERATORS`.
    """

    expr: LinearExpr
    op: str = "<="

    def holds(self, values: tuple[Number | None, ...] | list[Number | None]) -> bool:
        """Whether the condition holds for ``values``, exactly (false when it reads an undefined value)."""
        v = self.expr.evaluate(values)
        return v is not None and compare(v, OPERATORS.index(self.op), 0)

    def text(self, names: list[str]) -> str:
        """Human-readable form."""
        return f"{self.expr.text(names)} {self.op} 0"


@dataclass
class NumericEffect:
    """``var := expr`` (assign), ``var += expr`` (increase) or ``var -= expr`` (decrease).

    Parameters
    ----------
    var : int
        Numeric variable index.
    kind : str
        ``"assign"``, ``"increase"`` or ``"decrease"``.
    expr : LinearExpr
        Right-hand side, evaluated in the state before the action.
    """

    var: int
    kind: str
    expr: LinearExpr

    def text(self, names: list[str]) -> str:
        """Human-readable form."""
        sym = {"assign": ":=", "increase": "+=", "decrease": "-="}[self.kind]
        return f"{names[self.var]} {sym} {self.expr.text(names)}"


@dataclass
class ConditionalEffect:
    """A ``when`` effect whose condition is over fluent facts.

    Parameters
    ----------
    pos : int
        Bitset of facts that must hold.
    neg : int
        Bitset of facts that must not hold.
    add, delete : int
        Bitsets of facts added / deleted when the condition holds.
    numeric_pre : list of LinearCondition
        Extra numeric conditions.
    """

    pos: int = 0
    neg: int = 0
    add: int = 0
    delete: int = 0
    numeric_pre: list[LinearCondition] = field(default_factory=list)
    numeric_eff: list[NumericEffect] = field(default_factory=list)


@dataclass
class Action:
    """A ground action.

    Parameters
    ----------
    name : str
        Action schema name.
    args : tuple of str
        Object names of the parameters.
    pre, neg_pre : int
        Bitsets of facts required true / false.
    add, delete : int
        Unconditional add / delete bitsets.
    numeric_pre : list of LinearCondition
        Numeric preconditions.
    numeric_eff : list of NumericEffect
        Numeric effects.
    conditional : list of ConditionalEffect
        Conditional effects with fluent conditions (static ones are folded away).
    cost : float
        Constant action cost under the metric (``0`` if the metric does not count it).
    cost_expr : LinearExpr or None
        State-dependent cost (used when the metric fluent is increased by a
        non-constant expression); ``None`` when ``cost`` is exact.
    """

    name: str
    args: tuple[str, ...] = ()
    pre: int = 0
    neg_pre: int = 0
    add: int = 0
    delete: int = 0
    numeric_pre: list[LinearCondition] = field(default_factory=list)
    numeric_eff: list[NumericEffect] = field(default_factory=list)
    conditional: list[ConditionalEffect] = field(default_factory=list)
    cost: Number = 1
    cost_expr: LinearExpr | None = None
    up_action: object = None

    @property
    def label(self) -> str:
        """PDDL-like label, e.g. ``(goto p1 p2)``."""
        return "(" + " ".join((self.name, *self.args)) + ")"


@dataclass
class Task:
    """A grounded STRIPS + linear numeric task.

    Parameters
    ----------
    facts : list of str
        Fact names, index = fact id.
    numeric_names : list of str
        Numeric variable names, index = variable id.
    actions : list of Action
        Ground actions.
    init : int
        Initial fact bitset.
    init_numeric : list of Fraction or None
        Initial numeric values, exact (``None``: undefined until an effect assigns it).
    goal, goal_neg : int
        Goal facts required true / false.
    goal_facts : list of int
        Positive goal facts (the subgoals SIW serialises).
    goal_numeric : list of LinearCondition
        Numeric goal conditions.
    constraints : list of LinearCondition
        Global numeric state constraints: states violating them are pruned.
    metric : str
        ``"plan-length"``, ``"action-costs"`` or ``"final-value"`` (minimise an expression).
    metric_expr : LinearExpr or None
        Expression minimised on the final state when ``metric == "final-value"``.
    forbidden : list of (int, int)
        Boolean state invariants as forbidden partial states ``(present, absent)``: a state holding
        every fact of ``present`` and none of ``absent`` violates an invariant and is pruned.
    unsolvable : bool
        Set by the grounder when a goal is statically false.
    notes : list of str
        What the grounder wants the user to know (ground actions left out as inapplicable, a
        write-only fluent without an initial value).
    adl : bool
        Some condition was grounded from a disjunction, an implication or a quantifier
        (:func:`planners.grounding._dnf`): the engine also checks its plans with unified-planning's
        validator on the problem as written.
    """

    facts: list[str] = field(default_factory=list)
    numeric_names: list[str] = field(default_factory=list)
    actions: list[Action] = field(default_factory=list)
    init: int = 0
    init_numeric: list[Number | None] = field(default_factory=list)
    goal: int = 0
    goal_neg: int = 0
    goal_facts: list[int] = field(default_factory=list)
    goal_numeric: list[LinearCondition] = field(default_factory=list)
    constraints: list[LinearCondition] = field(default_factory=list)
    metric: str = "plan-length"
    metric_expr: LinearExpr | None = None
    forbidden: list[tuple[int, int]] = field(default_factory=list)
    unsolvable: bool = False
    notes: list[str] = field(default_factory=list)
    adl: bool = False

    @property
    def n_facts(self) -> int:
        """Number of facts."""
        return len(self.facts)

    def fact_names(self, bitset: int) -> list[str]:
        """Names of the facts in ``bitset``."""
        return [self.facts[i] for i in indices(bitset)]

    def dump(self, max_actions: int = 20) -> str:
        """Return a human-readable listing of the task.

        Parameters
        ----------
        max_actions : int
            Print at most this many actions.

        Returns
        -------
        str
            Multi-line description.
        """
        names = self.numeric_names
        lines = [f"Task: {self.n_facts} facts, {len(names)} numeric variables, {len(self.actions)} actions"]
        metric = f" {self.metric_expr.text(names)}" if self.metric_expr is not None else ""
        lines.append(f"metric: {self.metric}{metric}")
        lines.append("init: " + " ".join(self.fact_names(self.init)))
        lines.append("init numeric: " + ", ".join(f"{n}={'undefined' if v is None else f'{float(v):g}'}"
                                                  for n, v in zip(names, self.init_numeric)))
        lines.append("goal: " + " ".join(self.fact_names(self.goal)))
        if self.goal_neg:
            lines.append("goal (not): " + " ".join(self.fact_names(self.goal_neg)))
        for c in self.goal_numeric:
            lines.append("goal numeric: " + c.text(names))
        for c in self.constraints:
            lines.append("constraint: " + c.text(names))
        for a in self.actions[:max_actions]:
            lines.append(f"action {a.label} cost={float(a.cost):g}")
            lines.append("  pre: " + " ".join(self.fact_names(a.pre)))
            if a.neg_pre:
                lines.append("  pre (not): " + " ".join(self.fact_names(a.neg_pre)))
            for c in a.numeric_pre:
                lines.append("  pre numeric: " + c.text(names))
            lines.append("  add: " + " ".join(self.fact_names(a.add)))
            lines.append("  del: " + " ".join(self.fact_names(a.delete)))
            for e in a.numeric_eff:
                lines.append("  eff numeric: " + e.text(names))
            for ce in a.conditional:
                lines.append(
                    "  when " + " ".join(self.fact_names(ce.pos)) + " -> add "
                    + " ".join(self.fact_names(ce.add)) + " del " + " ".join(self.fact_names(ce.delete))
                )
        if len(self.actions) > max_actions:
            lines.append(f"... {len(self.actions) - max_actions} more actions")
        return "\n".join(lines)


#: Tolerance of the *cost* comparisons of the search's novelty test (which node is cheaper), never
#: of a condition: conditions are decided exactly (see :func:`compare`).
EPS = 1e-9


def compare(v: Any, op: int, tol: float) -> bool:
    """Whether ``v <op> 0`` holds, for the op codes ``<=, <, >=, >, ==, !=`` = ``0..5``.

    ``v`` is a float in the compiled search, an exact ``Fraction`` in :func:`check_plan`; ``tol`` is
    0 for an exact test. The compiled search, which works in floating point, may ask for a safety
    margin (``tol < 0``: an inequality must hold with slack ``-tol``) or a looser test
    (``tol > 0``); equalities then hold within ``abs(tol)``. Every plan it finds is checked
    exactly by :func:`check_plan`. An undefined value (NaN) satisfies no
    condition. Plain Python on purpose: :mod:`planners.fast` compiles this same function with
    numba, so the exact check and the compiled search cannot disagree on the meaning of an operator.
    """
    if op == 0:
        return v <= tol
    if op == 1:
        return v < tol
    if op == 2:
        return v >= -tol
    if op == 3:
        return v > -tol
    if op == 4:
        return abs(v) <= abs(tol)
    return abs(v) > abs(tol)


def apply_effects(effects: list[NumericEffect], before: list[Number | None],
                  after: list[Number | None]) -> bool:
    """Apply numeric effects (right-hand sides read in ``before``) to ``after``, exactly.

    Returns
    -------
    bool
        False when an effect reads an undefined value (the action is then not applicable).
    """
    for e in effects:
        v = e.expr.evaluate(before)
        if v is None:
            return False
        if e.kind == "assign":
            after[e.var] = v
        else:
            old = after[e.var]
            if old is None:
                return False
            after[e.var] = old + v if e.kind == "increase" else old - v
    return True


def step(task: Task, facts: int, values: list[Number | None], action: Action
         ) -> tuple[int, list[Number | None]] | None:
    """Apply ``action`` to the state ``(facts, values)`` exactly, conditional effects included.

    Returns
    -------
    (int, list) or None
        The next state, or ``None`` when the action is not applicable (a precondition is false or
        an effect reads an undefined value).
    """
    a = action
    if facts & a.pre != a.pre or facts & a.neg_pre or not all(c.holds(values) for c in a.numeric_pre):
        return None
    add, dele = a.add, a.delete
    new = list(values)
    if not apply_effects(a.numeric_eff, values, new):
        return None
    for ce in a.conditional:
        if facts & ce.pos == ce.pos and not facts & ce.neg and all(c.holds(values) for c in ce.numeric_pre):
            add |= ce.add
            dele |= ce.delete
            if not apply_effects(ce.numeric_eff, values, new):
                return None
    return (facts & ~dele) | add, new


def state_ok(task: Task, facts: int, values: list[Number | None]) -> bool:
    """Whether a state satisfies every numeric and Boolean state invariant of ``task``."""
    return (all(c.holds(values) for c in task.constraints)
            and not any(facts & p == p and not facts & n for p, n in task.forbidden))


def check_plan(task: Task, plan: list[int]) -> tuple[bool, str]:
    """Replay ``plan`` on ``task`` in exact arithmetic: every precondition, invariant and the goal.

    Parameters
    ----------
    task : Task
        The grounded task.
    plan : list of int
        Action ids.

    Returns
    -------
    (bool, str)
        Whether the plan is valid, and why not.
    """
    facts = task.init
    values: list[Number | None] = list(task.init_numeric)
    if not state_ok(task, facts, values):
        return False, "the initial state violates a state invariant"
    for n, i in enumerate(plan):
        a = task.actions[i]
        nxt = step(task, facts, values, a)
        if nxt is None:
            return False, f"step {n + 1} {a.label}: not applicable"
        facts, values = nxt
        if not state_ok(task, facts, values):
            return False, f"step {n + 1} {a.label}: violates a state invariant"
    if facts & task.goal != task.goal or facts & task.goal_neg:
        return False, "goal false at the end"
    if not all(c.holds(values) for c in task.goal_numeric):
        return False, "numeric goal false at the end"
    return True, ""


def plan_cost(task: Task, plan: list[int]) -> Number:
    """Exact cost of a valid ``plan`` under the task's metric."""
    if task.metric == "plan-length":
        return len(plan)
    facts = task.init
    values: list[Number | None] = list(task.init_numeric)
    total: Number = 0
    for i in plan:
        a = task.actions[i]
        c = a.cost_expr.evaluate(values) if a.cost_expr is not None else a.cost
        total += c if c is not None else 0
        nxt = step(task, facts, values, a)
        if nxt is None:
            raise ValueError(f"{a.label} is not applicable: plan_cost takes a valid plan")
        facts, values = nxt
    if task.metric == "final-value" and task.metric_expr is not None:
        end, start = task.metric_expr.evaluate(values), task.metric_expr.evaluate(task.init_numeric)
        return 0 if end is None or start is None else end - start
    return total
