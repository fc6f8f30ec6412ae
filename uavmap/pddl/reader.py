"""A fast reader of PDDL problem files into unified-planning problems, for ``uavmap plan``.

unified-planning's PDDL reader takes about 25 s on the 132 KB problem of the paper's 425-plot grid.
This reader parses the domain with unified-planning (small, with a template problem carrying the
problem's metric, so action costs are read exactly as unified-planning reads them), and the problem
with the line-aware s-expression reader of :mod:`uavmap.pddl.domain`, then builds the same
``Problem`` unified-planning's reader would: objects, initial values (Booleans default to false,
numbers unset stay undefined), a goal of literals and comparisons, the metric.

It takes the fragment our generator and most hand-written problems use; anything else (timed
initial literals, quantified or disjunctive goals, untyped objects in a typed domain, constraints)
returns ``None`` and the caller falls back to unified-planning's reader. The tests check the two
readers give equal problems.

Examples
--------
>>> problem = read_problem("domain.pddl", "problem.pddl")  # doctest: +SKIP
"""

from __future__ import annotations

import re
from fractions import Fraction
from pathlib import Path
from typing import Any

from uavmap.pddl.domain import SList, Tok, read_sexpr


class _Outside(Exception):
    """The problem uses something this reader does not take: fall back to unified-planning's."""


def _text(node: Any) -> str:
    """PDDL text of a parsed node (for the metric of the template problem)."""
    if isinstance(node, Tok):
        return node.text
    return "(" + " ".join(_text(x) for x in node.items) + ")"


def _number(text: str) -> int | Fraction | None:
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return Fraction(text)
    except ValueError:
        return None


class _Builder:
    """Expressions of one problem: objects, fluent atoms and constants, cached."""

    def __init__(self, pb: Any) -> None:
        from unified_planning.model import OperatorKind

        self.pb = pb
        self.em = pb.environment.expression_manager
        self.fluent_exp = OperatorKind.FLUENT_EXP
        self.fluents = {f.name.lower(): f for f in pb.fluents}
        self.objects: dict[str, Any] = {o.name.lower(): self.em.ObjectExp(o) for o in pb.all_objects}
        self.consts: dict[Any, Any] = {}

    def const(self, value: int | Fraction) -> Any:
        node = self.consts.get(value)
        if node is None:
            node = self.consts[value] = self.em.Int(value) if isinstance(value, int) else self.em.Real(value)
        return node

    def atom(self, node: SList) -> Any:
        name = node.head()
        f = self.fluents.get(name or "")
        if f is None or len(node.items) - 1 != f.arity:
            raise _Outside
        args = []
        for a in node.items[1:]:
            if not isinstance(a, Tok) or a.text.lower() not in self.objects:
                raise _Outside
            args.append(self.objects[a.text.lower()])
        # what FluentExp(f, args) does once its arguments are expressions (they are: ObjectExp):
        # the node, type-checked by unified-planning's type checker
        return self.em.create_node(self.fluent_exp, tuple(args), payload=f)

    def numeric(self, node: Any) -> Any:
        if isinstance(node, Tok):
            v = _number(node.text)
            if v is None:
                raise _Outside
            return self.const(v)
        head = node.head()
        ops = {"+": self.em.Plus, "*": self.em.Times, "/": self.em.Div}
        if head in ops and len(node.items) >= 3:
            return ops[head](*(self.numeric(x) for x in node.items[1:]))
        if head == "-" and len(node.items) == 3:
            return self.em.Minus(self.numeric(node.items[1]), self.numeric(node.items[2]))
        return self.atom(node)

    def condition(self, node: Any) -> Any:
        """A goal condition, with the structure unified-planning's reader gives it (one ``And``)."""
        if not isinstance(node, SList) or not node.items:
            raise _Outside
        head = node.head()
        if head == "and":
            return self.em.And([self.condition(x) for x in node.items[1:]])
        if head == "not" and len(node.items) == 2:
            return self.em.Not(self.condition(node.items[1]))
        cmp = {"<=": self.em.LE, "<": self.em.LT, ">=": self.em.GE, ">": self.em.GT, "=": self.em.Equals}
        if head in cmp and len(node.items) == 3:
            return cmp[head](self.numeric(node.items[1]), self.numeric(node.items[2]))
        return self.atom(node)


def _setter(pb: Any) -> Any:
    """``set(fluent FNode, value FNode)`` for initial values: unified-planning's type check done once per
    pair of types, then the value stored as ``Problem.set_initial_value`` stores it."""
    store = getattr(pb, "_initial_value", None)
    if not isinstance(store, dict):
        return pb.set_initial_value
    checked: set[tuple[Any, Any]] = set()

    def put(fluent: Any, value: Any) -> None:
        key = (fluent.type, value.type)
        if key not in checked:
            pb.set_initial_value(fluent, value)  # the full check, once
            checked.add(key)
        store[fluent] = value

    return put


def _object_adder(pb: Any) -> Any:
    """``add(objects) -> bool``: add objects to ``pb`` in time linear in their number.

    unified-planning's ``Problem.add_object`` scans every object already added for a name clash,
    so 10^5 objects took hours (``uavmap plan --timeout`` could not end it). The clash check here
    uses a set of the names in use (objects, actions, fluents, types); the objects are then stored
    as ``add_object`` stores them. ``False`` means a name is taken (nothing of that batch added).
    """
    objects = getattr(pb, "_objects", None)
    add_type = getattr(pb, "_add_user_type_method", None)
    if not isinstance(objects, list) or add_type is None:
        def plain(batch: list[Any]) -> bool:
            pb.add_objects(batch)
            return True

        return plain
    taken = {o.name for o in objects} | {a.name for a in pb.actions} | {f.name for f in pb.fluents}
    taken |= {str(getattr(t, "name", "")) for t in pb.user_types}

    def add(batch: list[Any]) -> bool:
        names = [o.name for o in batch]
        if len(set(names)) != len(names) or not taken.isdisjoint(names):
            return False
        taken.update(names)
        objects.extend(batch)
        for t in {o.type for o in batch}:
            if t.is_user_type():
                add_type(t)
        return True

    return add


def read_problem(domain: str | Path, problem: str | Path, env: Any = None, root: SList | None = None
                 ) -> Any | None:
    """Read a domain and problem into a unified-planning ``Problem``, or ``None`` outside the fragment.

    Parameters
    ----------
    domain, problem : str or Path
        PDDL files, already checked by :func:`uavmap.pddl.domain.check_problem_file` (syntax and
        declared atoms, with lines).
    env : unified_planning.environment.Environment, optional
        Environment of the problem (default: unified-planning's).
    root : SList, optional
        The problem file already parsed by :func:`~uavmap.pddl.domain.read_sexpr`.
    """
    from unified_planning.io import PDDLReader
    from unified_planning.model import Object

    root = root if root is not None else read_sexpr(Path(problem).read_text(), problem)
    sections: dict[str, list[SList]] = {}
    name = "problem"
    for x in root.items[1:]:
        if isinstance(x, SList) and (head := x.head()):
            if head == "problem" and len(x.items) > 1:
                name = x.items[1].text if isinstance(x.items[1], Tok) else name
            sections.setdefault(head, []).append(x)
    if set(sections) - {"problem", ":domain", ":requirements", ":objects", ":init", ":goal", ":metric"}:
        return None
    if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_-]*", name):
        name = "problem"  # a name unified-planning's grammar does not take (田野) names nothing it reads
    metric = " ".join(_text(m) for m in sections.get(":metric", []))
    dom = sections[":domain"][0].items[1].text if sections.get(":domain") else "domain"
    # the template carries what unified-planning needs to read the metric as it would: the metric
    # and the initial value of (total-cost), which it turns into action costs
    cost_init = [_text(x) for s in sections.get(":init", []) for x in s.items[1:]
                 if isinstance(x, SList) and x.head() == "=" and len(x.items) == 3
                 and isinstance(x.items[1], SList) and x.items[1].head() == "total-cost"]
    template = (f"(define (problem {name}) (:domain {dom}) (:init {' '.join(cost_init)}) (:goal (and)) "
                f"{metric})")
    pb = PDDLReader(env).parse_problem_string(Path(domain).read_text(), template)
    add_objects = _object_adder(pb)
    for s in sections.get(":objects", []):
        pending: list[str] = []
        items = s.items[1:]
        i = 0
        while i < len(items):
            t = items[i]
            if not isinstance(t, Tok):
                return None
            if t.text == "-":
                if i + 1 >= len(items) or not isinstance(items[i + 1], Tok):
                    return None
                tname = items[i + 1].text
                if not pb.has_type(tname):
                    return None
                typ = pb.user_type(tname)
                if not add_objects([Object(o, typ, pb.environment) for o in pending]):
                    return None  # a name used twice: unified-planning's reader says so
                pending = []
                i += 2
                continue
            pending.append(t.text)
            i += 1
        if pending:
            return None  # untyped objects: leave the typing rules to unified-planning
    b = _Builder(pb)
    put = _setter(pb)
    removed = {"total-cost"} if "total-cost" not in b.fluents else set()
    try:
        seen: set[Any] = set()
        for s in sections.get(":init", []):
            for x in s.items[1:]:
                if not isinstance(x, SList):
                    return None
                if x.head() == "=" and len(x.items) == 3 and isinstance(x.items[1], SList):
                    if x.items[1].head() in removed:
                        continue  # the action-cost fluent, turned into costs by unified-planning
                    value = _number(x.items[2].text) if isinstance(x.items[2], Tok) else None
                    if value is None:
                        return None
                    fluent, const = b.atom(x.items[1]), b.const(value)
                else:
                    fluent, const = b.atom(x), b.em.TRUE()
                if fluent in seen:
                    return None  # a value given twice: unified-planning's reader decides what it means
                seen.add(fluent)
                put(fluent, const)
        for s in sections.get(":goal", []):
            for g in s.items[1:]:
                pb.add_goal(b.condition(g))
    except _Outside:
        return None
    return pb
