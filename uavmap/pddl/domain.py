"""The domain files, read and checked with line numbers, before unified-planning sees them.

``domain/`` holds the PDDL users read and edit (``uav-numeric.pddl``, ``uav-cost.pddl`` and their grid
forms ``uav-numeric-grid.pddl``, ``uav-cost-grid.pddl``); code reads
those files, never a copy. A small s-expression reader that remembers lines (:func:`read_sexpr`)
lets every mistake in an edited domain or a user's problem become one ``FILE:LINE: what is wrong``:
a syntax error, an undeclared predicate, a wrong arity, an unknown object
(:func:`domain_info`, :func:`check_problem_file`), or a domain lacking what the problem generator
writes (:func:`check_generator_needs`).
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from dataclasses import field as dc_field
from pathlib import Path
from typing import Any

from uavmap.errors import InputError, read_text

DOMAIN_DIR = Path(__file__).resolve().parents[2] / "domain"
"""Where the shipped, user-editable domains are."""

VARIANTS = ("numeric", "cost", "orienteering")

#: What the generator writes, per variant: predicates and functions with their arity, and the
#: actions the bridge reads back into waypoints and observations.
NEEDS: dict[str, dict[str, dict[str, int]]] = {
    "numeric": {
        "predicates": {"at": 1, "observed": 1, "covered": 1, "near": 2, "link": 2},
        "functions": {"flown": 0, "budget": 0, "dist": 2, "home-dist": 1, "observe-cost": 0},
        "actions": {"goto": 2, "observe": 1},
    },
    "cost": {
        "predicates": {"at": 1, "observed": 1, "covered": 1, "near": 2, "link": 2},
        "functions": {"total-cost": 0, "dist": 2, "observe-cost": 0},
        "actions": {"goto": 2, "observe": 1},
    },
    "coverage": {
        "predicates": {"at": 1, "observed": 1, "link": 2, "informs": 2},
        "functions": {"flown": 0, "budget": 0, "dist": 2, "home-dist": 1, "observe-cost": 1, "share": 2,
                      "uncertainty": 1, "collected": 0},
        "actions": {"goto": 2, "observe": 1},
    },
    "orienteering": {
        "predicates": {"at": 1, "observed": 1, "link": 2},
        "functions": {"flown": 0, "budget": 0, "dist": 2, "home-dist": 1, "observe-cost": 0, "reward": 1,
                      "collected": 0},
        "actions": {"goto": 2, "observe": 1},
    },
    "altitude": {
        "predicates": {"at": 2, "up": 2, "link": 2, "sees": 3, "pictured": 2},
        "functions": {"flown": 0, "budget": 0, "dist": 2, "home-dist": 1, "climb-cost": 2,
                      "descend-cost": 2, "observe-cost": 0},
        "actions": {"goto": 3, "observe": 2},
    },
}


GENERATOR_TYPES: dict[str, tuple[str, ...]] = {"altitude": ("plot", "spot", "level")}
"""The types a generator's objects are declared with, where not just ``plot``."""

STEP_FORM = {"step": 0}
"""The grid form of a domain: one ``(step)`` (every move is one plot side) instead of ``(dist ?p ?q)``,
so a grid problem writes every value the domain reads (``domain/uav-<variant>-grid.pddl``)."""


def default_domain(variant: str = "numeric", movement: str = "direct") -> Path:
    """The shipped domain file of a variant: ``domain/uav-<variant>.pddl``, its grid form for grid
    movement (``domain/uav-<variant>-grid.pddl``); ``coverage`` (the default mission's) has one form."""
    if variant == "coverage":
        return DOMAIN_DIR / "uav-coverage.pddl"
    if variant not in VARIANTS:
        raise InputError(f"unknown variant {variant!r}: choose one of {', '.join(VARIANTS)}",
                         field="variant")
    return DOMAIN_DIR / f"uav-{variant}{'-grid' if movement == 'grid' else ''}.pddl"


def is_step_form(info: DomainInfo) -> bool:
    """Whether a domain moves by ``(step)`` (its grid form), not by ``(dist ?p ?q)``."""
    return info.functions.get("step") == 0 and "dist" not in info.functions


# ---------------------------------------------------------------------------------------------------
# A small s-expression reader that keeps line numbers, for errors a user can act on.


@dataclass(frozen=True)
class Tok:
    """A PDDL token and the 1-based line it starts on."""

    text: str
    line: int


@dataclass
class SList:
    """A parenthesised list and the line of its opening parenthesis."""

    items: list[Any]
    line: int

    def head(self) -> str | None:
        """The first token, lower-cased, if the list starts with one."""
        return self.items[0].text.lower() if self.items and isinstance(self.items[0], Tok) else None


_SECTIONS = {":action", ":predicates", ":functions", ":types", ":constants", ":requirements",
             ":derived", ":objects", ":init", ":goal", ":metric", ":durative-action"}
MAX_DEPTH = 200
"""Deepest nesting of parentheses read: real domains and problems nest a few dozen deep, and the
readers after ours (unified-planning's, the engines') recurse once per level."""

_TOKEN = re.compile(r";[^\n]*|\(|\)|[^\s()]+|\n")


def read_sexpr(text: str, path: str | Path | None = None) -> SList:
    """Parse PDDL text into one :class:`SList`; unbalanced parentheses raise :class:`InputError`.

    A missing ``)`` is reported where the unclosed list opens, not where the reader notices it
    (the next section, or the end of the file): while a list is open, a later line that starts at
    its indentation or to its left is evidence it should have been closed, and the list with the
    earliest such evidence is blamed.

    Parameters
    ----------
    text : str
        The whole file.
    path : str or Path, optional
        Named in errors.
    """
    line = 1
    line_start = 0
    first_on_line = True
    stack: list[SList] = []
    cols: list[int] = []
    evidence: list[int | None] = []  # per open list: first line suggesting it should be closed
    top: SList | None = None
    # lists closed although their indentation said they had ended: a missing ')' inside one of
    # them makes a later ')' close it instead of its parent
    suspects: list[tuple[int, int]] = []

    def unclosed(default_line: int) -> InputError:
        blamed = [(ev, stack[k].line) for k, ev in enumerate(evidence) if k > 0 and ev is not None]
        blamed += suspects
        if blamed:
            ev, opened = min(blamed)
            return InputError(f"syntax error: a ')' is missing: the '(' opened here is never closed "
                              f"(the indentation of line {ev} says it ends before)", path, opened)
        return InputError("syntax error: '(' never closed", path, default_line)

    for m in _TOKEN.finditer(text):
        t = m.group(0)
        if t == "\n":
            line += 1
            line_start = m.end()
            first_on_line = True
            continue
        if t.startswith(";"):
            continue
        col = m.start() - line_start
        if first_on_line and t != ")":
            for k in range(len(stack) - 1, 0, -1):
                if cols[k] < col:
                    break
                if stack[k].line < line and evidence[k] is None:
                    evidence[k] = line
        first_on_line = False
        if t == "(":
            if len(stack) >= MAX_DEPTH:
                raise InputError(f"nested more than {MAX_DEPTH} parentheses deep (no PDDL reader "
                                 "takes that)", path, line)
            stack.append(SList([], line))
            cols.append(col)
            evidence.append(None)
        elif t == ")":
            if not stack:
                raise InputError("syntax error: unexpected ')'", path, line)
            done = stack.pop()
            cols.pop()
            ev = evidence.pop()
            if ev is not None and len(stack) > 1:
                suspects.append((ev, done.line))
            if stack:
                stack[-1].items.append(done)
            elif top is None:
                top = done
            else:
                raise InputError("syntax error: text after the closing ')' of define", path, line)
        else:
            if not stack:
                raise InputError(f"syntax error: {t!r} outside parentheses", path, line)
            if not stack[-1].items and len(stack) > 2 and t.lower() in _SECTIONS:
                err = unclosed(line)
                if err.line == line:
                    raise InputError(f"syntax error: a ')' is missing before this ({t}", path, line)
                raise err
            stack[-1].items.append(Tok(t, line))
    if stack:
        raise unclosed(stack[-1].line)
    if top is None or top.head() != "define":
        raise InputError("syntax error: not a PDDL file (no '(define ...)')", path, 1)
    return top


def _section(root: SList, key: str) -> list[SList]:
    return [x for x in root.items if isinstance(x, SList) and x.head() == key]


def _typed_names(items: list[Any]) -> list[str]:
    """Names of a typed list ``a b - t c`` (types after ``-`` dropped)."""
    out, skip = [], False
    for x in items:
        if isinstance(x, Tok):
            if x.text == "-":
                skip = True
            elif skip:
                skip = False
            else:
                out.append(x.text.lower())
        else:
            skip = False  # (either ...) type
    return out


_CONNECTIVES = {
    "and", "or", "not", "imply", "forall", "exists", "when", "increase", "decrease", "assign",
    "scale-up", "scale-down", "=", "<", ">", "<=", ">=", "+", "-", "*", "/", "either", "minimize",
    "maximize", "at", "over", "preference", "total-time",
}


def _is_number(t: str) -> bool:
    try:
        float(t)
    except ValueError:
        return False
    return True


@dataclass
class DomainInfo:
    """What a domain file declares: its name, requirements, types, predicates, functions, actions.

    Attributes map names to arities (actions: number of parameters) and to the line they are on.
    """

    name: str
    path: str | None
    requirements: set[str] = dc_field(default_factory=set)
    types: set[str] = dc_field(default_factory=set)
    constants: set[str] = dc_field(default_factory=set)
    predicates: dict[str, int] = dc_field(default_factory=dict)
    functions: dict[str, int] = dc_field(default_factory=dict)
    actions: dict[str, int] = dc_field(default_factory=dict)

    @property
    def variant(self) -> str:
        """``"coverage"`` for a domain with ``(share ?p ?q)``, ``(uncertainty ?q)`` and ``(collected)``,
        ``"orienteering"`` for a domain with ``(reward ?p)`` and ``(collected)``, ``"cost"`` for one with
        ``(total-cost)`` and no ``(flown)``, else ``"numeric"``."""
        if "share" in self.functions and "uncertainty" in self.functions and "collected" in self.functions:
            return "coverage"
        if "reward" in self.functions and "collected" in self.functions:
            return "orienteering"
        return "cost" if "total-cost" in self.functions and "flown" not in self.functions else "numeric"


def _check_atoms(node: Any, info: DomainInfo, where: str, path: str | None,
                 objects: set[str] | None = None) -> None:
    """Every atom's head is declared (with its arity); with ``objects``, every constant argument too."""
    if not isinstance(node, SList) or not node.items:
        return
    head = node.head()
    if head is None or head.startswith("?"):
        for x in node.items:
            _check_atoms(x, info, where, path, objects)
        return
    timed = head == "at" and len(node.items) > 1 and isinstance(node.items[1], Tok) and (
        node.items[1].text.lower() in ("start", "end") or _is_number(node.items[1].text))
    if head.startswith(":") or (head in _CONNECTIVES and head != "at") or timed:
        if head in ("forall", "exists") and len(node.items) > 1:
            for x in node.items[2:]:
                _check_atoms(x, info, where, path, objects)
            return
        for x in node.items[1:]:
            _check_atoms(x, info, where, path, objects)
        return
    arity = info.predicates.get(head, info.functions.get(head))
    if arity is None:
        raise InputError(f"undeclared predicate or function '{head}' in {where}", path, node.line)
    args = node.items[1:]
    if len(args) != arity:
        raise InputError(f"'{head}' takes {arity} argument(s), {len(args)} given in {where}",
                         path, node.line)
    for a in args:
        if isinstance(a, SList):
            _check_atoms(a, info, where, path, objects)
        elif objects is not None and not a.text.startswith("?") and not _is_number(a.text) \
                and a.text.lower() not in objects:
            raise InputError(f"unknown object '{a.text}' in {where}", path, a.line)


REQUIREMENTS = {
    ":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
    ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions",
    ":conditional-effects", ":fluents", ":numeric-fluents", ":object-fluents", ":adl",
    ":durative-actions", ":duration-inequalities", ":continuous-effects", ":derived-predicates",
    ":timed-initial-literals", ":preferences", ":constraints", ":action-costs", ":hierarchy",
    ":method-preconditions", ":time", ":processes", ":events",
}
"""Requirement flags of PDDL 1.2-3.1 (and PDDL+'s), the ones a reader may meet."""


def _suggest(word: str, choices: set[str] | list[str]) -> str:
    close = difflib.get_close_matches(word, sorted(choices), n=1)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _typed(items: list[Any]) -> list[tuple[Tok, list[Tok]]]:
    """``(name, [type tokens])`` of a typed list ``a b - t c - (either u v)``; untyped: no types."""
    out: list[tuple[Tok, list[Tok]]] = []
    pending: list[Tok] = []
    i = 0
    while i < len(items):
        x = items[i]
        if isinstance(x, Tok) and x.text == "-" and i + 1 < len(items):
            t = items[i + 1]
            types = [t] if isinstance(t, Tok) else [y for y in t.items[1:] if isinstance(y, Tok)]
            out += [(n, types) for n in pending]
            pending = []
            i += 2
            continue
        if isinstance(x, Tok):
            pending.append(x)
        i += 1
    return out + [(n, []) for n in pending]


def _check_types(items: list[Any], types: set[str], where: str, path: str | None) -> None:
    """Every type named in a typed list is declared."""
    for _name, tys in _typed(items):
        for t in tys:
            if t.text.lower() not in types:
                raise InputError(f"unknown type '{t.text}' in {where}{_suggest(t.text.lower(), types)}",
                                 path, t.line)


def _check_vars(node: Any, scope: set[str], types: set[str] | None, where: str, path: str | None) -> None:
    """Every ``?variable`` is a parameter or bound by an enclosing ``forall``/``exists``."""
    if isinstance(node, Tok):
        if node.text.startswith("?") and node.text.lower() not in scope:
            raise InputError(f"undeclared variable '{node.text}' in {where}"
                             f"{_suggest(node.text.lower(), scope)}", path, node.line)
        return
    if not isinstance(node, SList):
        return
    if node.head() in ("forall", "exists") and len(node.items) > 2 and isinstance(node.items[1], SList):
        if types is not None:
            _check_types(node.items[1].items, types, where, path)
        inner = scope | {n.text.lower() for n, _ in _typed(node.items[1].items)}
        for x in node.items[2:]:
            _check_vars(x, inner, types, where, path)
        return
    for x in node.items:
        _check_vars(x, scope, types, where, path)


def domain_info(path: str | Path) -> DomainInfo:
    """Read and check a domain file: syntax, and every atom in its actions declared.

    Raises
    ------
    InputError
        With the file and line of the first problem found.
    """
    p = Path(path)
    root = read_sexpr(read_text(p, "PDDL domain"), p)
    dom = next((x for x in root.items if isinstance(x, SList) and x.head() == "domain"), None)
    if dom is None:
        raise InputError("not a domain file: no (domain NAME)", p, root.line)
    if len(dom.items) != 2 or not isinstance(dom.items[1], Tok):
        raise InputError("syntax error: (domain NAME) takes one name", p, dom.line)
    info = DomainInfo(name=dom.items[1].text, path=str(p))
    for s in _section(root, ":requirements"):
        for t in s.items[1:]:
            if isinstance(t, Tok) and t.text.lower() not in REQUIREMENTS:
                raise InputError(f"unknown requirement '{t.text}'{_suggest(t.text.lower(), REQUIREMENTS)}",
                                 p, t.line)
        info.requirements |= {t.text.lower() for t in s.items[1:] if isinstance(t, Tok)}
    for s in _section(root, ":types"):
        info.types |= {t.text.lower() for t in s.items[1:] if isinstance(t, Tok) and t.text != "-"}
    typed = bool(_section(root, ":types"))
    known_types = info.types | {"object", "number"}
    if typed:
        for s in _section(root, ":types"):
            _check_types(s.items[1:], known_types, "the types", str(p))
        for key, where in ((":constants", "the constants"), (":predicates", "a predicate"),
                           (":functions", "a function")):
            for s in _section(root, key):
                if key == ":constants":
                    _check_types(s.items[1:], known_types, where, str(p))
                for a in s.items[1:]:
                    if isinstance(a, SList):
                        _check_types(a.items[1:], known_types, f"{where} ({a.head()})", str(p))
    for s in _section(root, ":constants"):
        info.constants |= set(_typed_names(s.items[1:]))
    for s in _section(root, ":predicates"):
        for a in s.items[1:]:
            if isinstance(a, SList) and (head := a.head()):
                info.predicates[head] = sum(1 for t in a.items[1:] if isinstance(t, Tok)
                                                and t.text.startswith("?"))
    for s in _section(root, ":functions"):
        for a in s.items[1:]:
            if isinstance(a, SList) and (head := a.head()):
                info.functions[head] = sum(1 for t in a.items[1:] if isinstance(t, Tok)
                                               and t.text.startswith("?"))
    for s in _section(root, ":derived"):
        if len(s.items) > 1 and isinstance(s.items[1], SList) and (head := s.items[1].head()):
            h = s.items[1]
            info.predicates.setdefault(head, sum(1 for t in h.items[1:] if isinstance(t, Tok)
                                                     and t.text.startswith("?")))
    for s in _section(root, ":action"):
        name = s.items[1].text.lower() if len(s.items) > 1 and isinstance(s.items[1], Tok) else "?"
        params: list[str] = []
        for i, x in enumerate(s.items):
            if isinstance(x, Tok) and x.text.lower() == ":parameters" and i + 1 < len(s.items):
                nxt = s.items[i + 1]
                params = _typed_names(nxt.items) if isinstance(nxt, SList) else []
        info.actions[name] = len(params)
        scope: set[str] = set()
        for i, x in enumerate(s.items):
            if isinstance(x, Tok) and x.text.lower() == ":parameters" and i + 1 < len(s.items):
                nxt = s.items[i + 1]
                if isinstance(nxt, SList):
                    if typed:
                        _check_types(nxt.items, known_types, f"action {name}", str(p))
                    seen: set[str] = set()
                    for n, _ in _typed(nxt.items):
                        if n.text.lower() in seen:  # unified-planning keeps one of the two silently
                            raise InputError(f"parameter '{n.text}' of action {name} is declared twice",
                                             str(p), n.line)
                        seen.add(n.text.lower())
                    scope = seen
        for x in s.items[2:]:
            _check_atoms(x, info, f"action {name}", str(p))
        for i, x in enumerate(s.items):
            if isinstance(x, Tok) and x.text.lower() in (":precondition", ":effect") and i + 1 < len(s.items):
                _check_vars(s.items[i + 1], scope, known_types if typed else None, f"action {name}", str(p))
    for s in _section(root, ":derived"):
        for x in s.items[2:]:
            _check_atoms(x, info, "a derived predicate", str(p))
    return info


def check_problem_file(path: str | Path, info: DomainInfo) -> SList:
    """Check a problem file against its domain: syntax, declared atoms, known objects (with lines).

    Returns
    -------
    SList
        The parsed file (for :func:`uavmap.pddl.reader.read_problem`).
    """
    p = Path(path)
    root = read_sexpr(read_text(p, "PDDL problem"), p)
    _check_problem_shape(root, p)
    for s in _section(root, ":domain"):
        named = s.items[1].text if len(s.items) > 1 and isinstance(s.items[1], Tok) else ""
        if named.lower() != info.name.lower():
            raise InputError(f"the problem is for domain '{named}' but {info.path} is domain "
                             f"'{info.name}'", p, s.line)
    objects = set(info.constants)
    for s in _section(root, ":objects"):
        objects |= set(_typed_names(s.items[1:]))
        if info.types:  # a typed domain: every object has a declared type (unified-planning's
            # reader fails on an untyped one with a bare KeyError: 'object')
            _check_types(s.items[1:], info.types | {"object"}, "the objects", str(p))
            untyped = [n for n, tys in _typed(s.items[1:]) if not tys]
            if untyped:
                n = untyped[0]
                more = f" (and {len(untyped) - 1} more)" if len(untyped) > 1 else ""
                raise InputError(f"object '{n.text}'{more} has no type, and the domain is typed: write "
                                 f"'{n.text} - TYPE' (types: {', '.join(sorted(info.types))})", p, n.line)
    for key, where in ((":init", "the initial state"), (":goal", "the goal")):
        for s in _section(root, key):
            for x in s.items[1:]:
                _check_atoms(x, info, where, str(p), objects)
    return root


PROBLEM_SECTIONS = (":domain", ":requirements", ":objects", ":init", ":goal", ":constraints", ":metric",
                    ":length")
"""The sections a PDDL problem may have (after ``(problem NAME)``)."""


def _check_problem_shape(root: SList, path: Path) -> None:
    """``(define (problem NAME) SECTION...)`` with known sections, and init entries of a known form.

    A section closed too early (``(at a) )(``), a problem without a name, or ``(= (f) 1 2)`` would
    otherwise reach unified-planning's reader, which reads some of them as something else.
    """
    if root.head() != "define":
        raise InputError("a problem starts with (define (problem NAME) ...)", path, root.line)
    first = root.items[1] if len(root.items) > 1 else None
    if not (isinstance(first, SList) and first.head() == "problem" and len(first.items) == 2
            and isinstance(first.items[1], Tok)):
        raise InputError("a problem starts with (define (problem NAME) ...): give it one name", path,
                         first.line if first is not None else root.line)
    seen: set[str] = set()
    for x in root.items[2:]:
        head = x.head() if isinstance(x, SList) else None
        if head not in PROBLEM_SECTIONS:
            shown = _text_of(x)[:40]
            raise InputError(f"'{shown}' is not a problem section ({', '.join(PROBLEM_SECTIONS)}): a "
                             "parenthesis closed too early or too late?", path, x.line)
        if head in seen:
            raise InputError(f"a second {head} section: give each section once", path, x.line)
        seen.add(head)
    for s in _section(root, ":objects"):
        names = 0
        for i, t in enumerate(s.items[1:], 1):
            if isinstance(t, Tok) and t.text == "-":
                if names == 0 or i + 1 >= len(s.items):
                    raise InputError("a '-' in :objects comes after object names and before their type",
                                     path, t.line)
                names = -1  # the type token that follows is no name
            else:
                names = 0 if names == -1 else names + 1
    values: dict[str, tuple[str, int]] = {}
    for s in _section(root, ":init"):
        for x in s.items[1:]:
            if not isinstance(x, SList) or not x.items:
                raise InputError(f"'{_text_of(x)[:40]}' in the initial state is not a fact or (= (f) v)",
                                 path, x.line)
            head = x.head()
            if head is None:
                raise InputError(f"'{_text_of(x)[:40]}' in the initial state: a fact starts with its "
                                 "predicate (one parenthesis too many?)", path, x.line)
            if head.startswith(":"):
                raise InputError(f"section {head} inside :init: a parenthesis closed too late?", path, x.line)
            if head == "=" and not (len(x.items) == 3 and isinstance(x.items[1], SList)):
                raise InputError("an initial value is (= (FUNCTION ARGS) VALUE): one function and one value",
                                 path, x.line)
            if head == "=":  # unified-planning keeps the last of two values silently
                key, value = _text_of(x.items[1]).lower(), _text_of(x.items[2])
                first, at = values.setdefault(key, (value, x.line))
                if first != value:
                    raise InputError(f"{_text_of(x.items[1])[:40]} is given two values ({first[:20]} on "
                                     f"line {at}, {value[:20]} here)", path, x.line)


def _text_of(node: Any) -> str:
    """A node written back as PDDL text (for messages)."""
    if isinstance(node, Tok):
        return node.text
    return "(" + " ".join(_text_of(x) for x in node.items) + ")"


def check_generator_needs(info: DomainInfo, variant: str | None = None) -> str:
    """Check a (possibly edited) domain declares what the generator writes; return its variant.

    Raises
    ------
    InputError
        Naming everything missing, e.g. ``domain lacks function (home-dist ?p)``.
    """
    variant = variant or info.variant
    need = NEEDS[variant]
    if is_step_form(info):  # the grid form: (step) stands for (dist ?p ?q)
        need = {**need, "functions": {**{k: v for k, v in need["functions"].items() if k != "dist"},
                                      **STEP_FORM}}
    missing = [f"type {t}" for t in GENERATOR_TYPES.get(variant, ("plot",)) if t not in info.types]
    for kind, have in (("predicate", info.predicates), ("function", info.functions),
                       ("action", info.actions)):
        for name, arity in need[kind + "s" if kind != "function" else "functions"].items():
            if have.get(name) != arity:
                args = " ".join(f"?{c}" for c in "pqrs"[:arity])
                what = f"({name}{' ' + args if args else ''})"
                wrong = "" if name not in have else f" (declared with {have[name]} argument(s))"
                missing.append(f"{kind} {what}{wrong}")
    if missing:
        hint = ""
        if variant == "altitude":
            hint = " (a domain with altitude levels, such as domain/uav-altitude.pddl; or drop --camera)"
        elif "pictured" in info.predicates:
            hint = " (it looks like an altitude domain: give a camera, --camera rgb)"
        raise InputError(f"the {variant} problem generator needs " + ", ".join(missing) + hint,
                         info.path)
    return variant
