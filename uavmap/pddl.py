"""PDDL problems of a mission episode, from the domain files users read and edit.

The domains live in ``domain/`` (``uav-numeric.pddl``, ``uav-cost.pddl``): code reads those files,
never a copy. A :class:`ProblemGenerator` parses its domain **once** (a few tens of milliseconds: the
domain and a one-plot template problem), then turns each episode's :class:`EpisodeState` into

* PDDL text, written by our own generator (:meth:`ProblemGenerator.write`), which a user can open and
  which PDDL-file engines (Fast Downward, SymK, ENHSP) are handed as is;
* a unified-planning ``Problem`` (:meth:`ProblemGenerator.problem`), built by cloning a per-mission base
  that holds the objects and static facts, then setting the initial state and goals. Nothing large is
  ever written or parsed by unified-planning (its writer takes ~9 s and its reader 2.5-3.9 s on the
  paper's field).

Two movement models:

``grid``
    the paper's: objects are all plots, ``(link p q)`` between 4-neighbours, ``(dist p q)`` one plot side,
    ``(home-dist p)`` the Manhattan distance home.
``direct``
    what a UAV flies: objects are only the plots that matter (UAV position, home, goals), every pair is
    linked and distances are Euclidean metres.

Two variants: ``numeric`` (metres, a budget and a home reserve checked by the planner) and ``cost``
(``:action-costs`` only, integer **decimetres**; the budget is checked by :mod:`uavmap.planning`).

Examples
--------
>>> from uavmap.field import Field
>>> gen = ProblemGenerator(Field.grid(3, 3, 3.0), movement="direct")
>>> st = EpisodeState(position=0, home=0, goals=[8, 2], observed=set(), budget_m=100.0)
>>> print(gen.text(st).splitlines()[0])
(define (problem uav-episode)
>>> len(gen.problem(st).objects(gen.plot_type))
3
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from dataclasses import field as dc_field
from fractions import Fraction
from pathlib import Path
from typing import Any

from uavmap.errors import InputError
from uavmap.field import Field

DOMAIN_DIR = Path(__file__).resolve().parents[1] / "domain"
"""Where the shipped, user-editable domains are."""

MOVEMENTS = ("grid", "direct")
VARIANTS = ("numeric", "cost")
DM_PER_M = 10
"""The cost variant counts integer decimetres (FD and SymK refuse fractional costs)."""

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
}


def default_domain(variant: str = "numeric") -> Path:
    """The shipped domain file of a variant (``domain/uav-<variant>.pddl``)."""
    if variant not in VARIANTS:
        raise InputError(f"unknown variant {variant!r}: choose one of {', '.join(VARIANTS)}",
                         field="variant")
    return DOMAIN_DIR / f"uav-{variant}.pddl"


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
_TOKEN = re.compile(r";[^\n]*|\(|\)|[^\s()]+|\n")


def read_sexpr(text: str, path: str | Path | None = None) -> SList:
    """Parse PDDL text into one :class:`SList`; unbalanced parentheses raise :class:`InputError`.

    Parameters
    ----------
    text : str
        The whole file.
    path : str or Path, optional
        Named in errors.
    """
    line = 1
    stack: list[SList] = []
    top: SList | None = None
    for m in _TOKEN.finditer(text):
        t = m.group(0)
        if t == "\n":
            line += 1
        elif t.startswith(";"):
            continue
        elif t == "(":
            stack.append(SList([], line))
        elif t == ")":
            if not stack:
                raise InputError("syntax error: unexpected ')'", path, line)
            done = stack.pop()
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
                raise InputError(f"syntax error: a ')' is missing before this ({t}", path, line)
            stack[-1].items.append(Tok(t, line))
    if stack:
        raise InputError("syntax error: '(' never closed", path, stack[-1].line)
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
        """``"cost"`` for a domain with ``(total-cost)`` and no ``(flown)``, else ``"numeric"``."""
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
    if head.startswith(":") or head in _CONNECTIVES:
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


def domain_info(path: str | Path) -> DomainInfo:
    """Read and check a domain file: syntax, and every atom in its actions declared.

    Raises
    ------
    InputError
        With the file and line of the first problem found.
    """
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as e:
        raise InputError(f"cannot read domain: {e.strerror}", p) from None
    root = read_sexpr(text, p)
    dom = next((x for x in root.items if isinstance(x, SList) and x.head() == "domain"), None)
    if dom is None:
        raise InputError("not a domain file: no (domain NAME)", p, root.line)
    info = DomainInfo(name=dom.items[1].text if len(dom.items) > 1 else "", path=str(p))
    for s in _section(root, ":requirements"):
        info.requirements |= {t.text.lower() for t in s.items[1:] if isinstance(t, Tok)}
    for s in _section(root, ":types"):
        info.types |= {t.text.lower() for t in s.items[1:] if isinstance(t, Tok) and t.text != "-"}
    for s in _section(root, ":constants"):
        info.constants |= set(_typed_names(s.items[1:]))
    for s in _section(root, ":predicates"):
        for a in s.items[1:]:
            if isinstance(a, SList) and a.head():
                info.predicates[a.head()] = sum(1 for t in a.items[1:] if isinstance(t, Tok)
                                                and t.text.startswith("?"))
    for s in _section(root, ":functions"):
        for a in s.items[1:]:
            if isinstance(a, SList) and a.head():
                info.functions[a.head()] = sum(1 for t in a.items[1:] if isinstance(t, Tok)
                                               and t.text.startswith("?"))
    for s in _section(root, ":derived"):
        if len(s.items) > 1 and isinstance(s.items[1], SList) and s.items[1].head():
            h = s.items[1]
            info.predicates.setdefault(h.head(), sum(1 for t in h.items[1:] if isinstance(t, Tok)
                                                     and t.text.startswith("?")))
    for s in _section(root, ":action"):
        name = s.items[1].text.lower() if len(s.items) > 1 and isinstance(s.items[1], Tok) else "?"
        params: list[str] = []
        for i, x in enumerate(s.items):
            if isinstance(x, Tok) and x.text.lower() == ":parameters" and i + 1 < len(s.items):
                nxt = s.items[i + 1]
                params = _typed_names(nxt.items) if isinstance(nxt, SList) else []
        info.actions[name] = len(params)
        for x in s.items[2:]:
            _check_atoms(x, info, f"action {name}", str(p))
    for s in _section(root, ":derived"):
        for x in s.items[2:]:
            _check_atoms(x, info, "a derived predicate", str(p))
    return info


def check_problem_file(path: str | Path, info: DomainInfo) -> None:
    """Check a problem file against its domain: syntax, declared atoms, known objects (with lines)."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as e:
        raise InputError(f"cannot read problem: {e.strerror}", p) from None
    root = read_sexpr(text, p)
    objects = set(info.constants)
    for s in _section(root, ":objects"):
        objects |= set(_typed_names(s.items[1:]))
    for key, where in ((":init", "the initial state"), (":goal", "the goal")):
        for s in _section(root, key):
            for x in s.items[1:]:
                _check_atoms(x, info, where, str(p), objects)


def check_generator_needs(info: DomainInfo, variant: str | None = None) -> str:
    """Check a (possibly edited) domain declares what the generator writes; return its variant.

    Raises
    ------
    InputError
        Naming everything missing, e.g. ``domain lacks function (home-dist ?p)``.
    """
    variant = variant or info.variant
    need = NEEDS[variant]
    missing: list[str] = []
    if "plot" not in info.types:
        missing.append("type plot")
    for kind, have in (("predicate", info.predicates), ("function", info.functions),
                       ("action", info.actions)):
        for name, arity in need[kind + "s" if kind != "function" else "functions"].items():
            if have.get(name) != arity:
                args = " ".join(f"?{c}" for c in "pqrs"[:arity])
                what = f"({name}{' ' + args if args else ''})"
                wrong = "" if name not in have else f" (declared with {have[name]} argument(s))"
                missing.append(f"{kind} {what}{wrong}")
    if missing:
        raise InputError(f"the {variant} problem generator needs " + ", ".join(missing),
                         info.path)
    return variant


# ---------------------------------------------------------------------------------------------------
# Episode state and the generator


@dataclass
class EpisodeState:
    """What the planner starts an episode from.

    Parameters
    ----------
    position : int
        The plot the UAV is over.
    home : int
        The take-off and landing plot.
    goals : list of int
        Plots to cover, **highest expected gain first** (the bridge drops from the end).
    observed : set of int
        Plots already observed.
    budget_m : float
        Metres of flight left, home reserve included.
    """

    position: int
    home: int
    goals: list[int]
    observed: set[int] = dc_field(default_factory=set)
    budget_m: float = math.inf


def _num(x: float) -> str:
    """A metre value as PDDL text: at most 3 decimals, no exponent."""
    s = f"{x:.3f}".rstrip("0").rstrip(".")
    return s if s not in ("", "-0") else "0"


class ProblemGenerator:
    """Episode problems for one field, movement model and domain, the domain parsed once.

    Parameters
    ----------
    field : Field
        The field being mapped.
    movement : {"direct", "grid"}
        The movement model (see the module docstring).
    variant : {"numeric", "cost"}, optional
        The domain variant; ignored when ``domain`` is given (read from the domain: a domain with
        ``(total-cost)`` and no ``(flown)`` is the cost variant).
    obs_cost_m : float
        Metres of flight one observation costs.
    domain : str or Path, optional
        A domain file in the same vocabulary; default ``domain/uav-<variant>.pddl``.

    Raises
    ------
    InputError
        On a domain with a syntax error or undeclared atom (file and line), or one that lacks what
        the generator writes (naming it).
    """

    def __init__(self, field: Field, movement: str = "direct", variant: str = "numeric",
                 obs_cost_m: float = 3.6, domain: str | Path | None = None) -> None:
        if movement not in MOVEMENTS:
            raise InputError(f"unknown movement model {movement!r}: choose one of "
                             f"{', '.join(MOVEMENTS)}", field="--movement")
        if not (obs_cost_m >= 0 and math.isfinite(obs_cost_m)):
            raise InputError(f"observe cost must be a non-negative number, got {obs_cost_m}",
                             field="obs_cost_m")
        self.field = field
        self.movement = movement
        self.obs_cost_m = float(obs_cost_m)
        self.domain_path = Path(domain) if domain is not None else default_domain(variant)
        self.info = domain_info(self.domain_path)
        self.variant = check_generator_needs(self.info, None if domain is not None else variant)
        self.domain_text = self.domain_path.read_text()
        self._up: dict[str, Any] | None = None
        self._bases: dict[tuple[int, ...], Any] = {}
        self._objs: dict[int, Any] = {}
        self._oexps: dict[int, Any] = {}
        self._atoms: dict[tuple[str, tuple[int, ...]], Any] = {}
        self._consts: dict[tuple[type, Any], Any] = {}
        self._facts: dict[tuple[str, tuple[int, ...]], tuple[Any, Any]] = {}
        self._kind: Any = None

    # ------------------------------------------------------------------ names and geometry
    @staticmethod
    def name(plot: int) -> str:
        """The PDDL object of a plot (``p<index>``)."""
        return f"p{plot}"

    @staticmethod
    def plot_of(name: str) -> int:
        """The plot index of a PDDL object name written by :meth:`name`."""
        if not re.fullmatch(r"p\d+", name.lower()):
            raise InputError(f"object {name!r} is not a plot of the generator (p<index>)")
        return int(name[1:])

    def objects(self, state: EpisodeState) -> list[int]:
        """The plots that are PDDL objects: all (grid) or position, home and goals (direct)."""
        if self.movement == "grid":
            return list(range(self.field.n_plots))
        seen: dict[int, None] = {}
        for p in (state.position, state.home, *state.goals):
            seen.setdefault(int(p), None)
        return list(seen)

    def flight_m(self, a: int, b: int) -> float:
        """Metres flown from plot ``a`` to plot ``b`` under the movement model."""
        f = self.field.manhattan if self.movement == "grid" else self.field.distance
        return float(f(a, b))

    def _check_state(self, state: EpisodeState) -> None:
        n = self.field.n_plots
        for what, p in [("position", state.position), ("home", state.home)] + \
                [("goal", g) for g in state.goals]:
            if not 0 <= int(p) < n:
                raise InputError(f"{what} plot {p} is not a plot of the field (0..{n - 1})")
        if not state.goals:
            raise InputError("an episode needs at least one goal plot")

    def _static(self, objs: list[int]) -> dict[str, list[tuple[tuple[int, ...], Any]]]:
        """Static facts over ``objs``: near, link, dist, home-dist (values in the variant's unit)."""
        f = self.field
        inside = set(objs)
        home = None
        near = [((p, p), True) for p in objs]
        for p in objs:
            near += [((p, int(q)), True) for q in f.neighbours[p] if int(q) in inside]
        if self.movement == "grid":
            link = [((p, int(q)), True) for p in objs for q in f.neighbours[p] if int(q) in inside]
            dist = [(pq, f.plot_size) for pq, _ in link]
        else:
            link = [((p, q), True) for p in objs for q in objs if p != q]
            dist = [((p, q), float(f.distance(p, q))) for (p, q), _ in link]
        del home
        return {"near": near, "link": link, "dist": dist}

    # ------------------------------------------------------------------ PDDL text
    def text(self, state: EpisodeState) -> str:
        """The episode's problem as PDDL text, in the domain's variant."""
        self._check_state(state)
        objs = self.objects(state)
        inside = set(objs)
        n = self.name
        st = self._static(objs)
        cost = self.variant == "cost"
        val = (lambda m: str(int(round(m * DM_PER_M)))) if cost else _num
        covered = self._covered(state) & inside
        lines = ["(define (problem uav-episode)", f"  (:domain {self.info.name})",
                 "  (:requirements " + " ".join(self._requirements()) + ")",
                 "  (:objects " + " ".join(n(p) for p in objs) + " - plot)", "  (:init",
                 f"    (at {n(state.position)})"]
        lines += [f"    (observed {n(p)})" for p in sorted(set(state.observed) & inside)]
        lines += [f"    (covered {n(p)})" for p in sorted(covered)]
        lines += [f"    (near {n(p)} {n(q)})" for (p, q), _ in st["near"]]
        lines += [f"    (link {n(p)} {n(q)})" for (p, q), _ in st["link"]]
        lines += [f"    (= (dist {n(p)} {n(q)}) {val(d)})" for (p, q), d in st["dist"]]
        lines.append(f"    (= (observe-cost) {val(self.obs_cost_m)})")
        if cost:
            lines.append("    (= (total-cost) 0)")
        else:
            lines += [f"    (= (home-dist {n(p)}) {val(self.flight_m(p, state.home))})" for p in objs]
            lines += ["    (= (flown) 0)", f"    (= (budget) {_num(min(max(state.budget_m, 0.0), 1e9))})"]
        lines.append("  )")
        lines.append("  (:goal (and " + " ".join(f"(covered {n(g)})" for g in state.goals) + "))")
        lines.append("  (:metric minimize (" + ("total-cost" if cost else "flown") + "))")
        lines.append(")")
        return "\n".join(lines) + "\n"

    def _requirements(self) -> list[str]:
        """The domain's requirements, repeated in the problem (Fast Downward rejects extra ones)."""
        return sorted(self.info.requirements)

    def _covered(self, state: EpisodeState) -> set[int]:
        out: set[int] = set()
        for p in state.observed:
            out.add(int(p))
            out.update(int(q) for q in self.field.neighbours[int(p)])
        return out

    def write(self, state: EpisodeState, out_dir: str | Path) -> tuple[Path, Path]:
        """Write ``domain.pddl`` (the domain file as is) and ``problem.pddl`` into ``out_dir``.

        Returns
        -------
        (Path, Path)
            The domain and problem paths.
        """
        out = Path(out_dir)
        try:
            out.mkdir(parents=True, exist_ok=True)
            d, p = out / "domain.pddl", out / "problem.pddl"
            d.write_text(self.domain_text)
            p.write_text(self.text(state))
        except OSError as e:
            raise InputError(f"cannot write: {e.strerror}", out) from None
        return d, p

    # ------------------------------------------------------------------ unified-planning
    @property
    def plot_type(self) -> Any:
        """The unified-planning type ``plot`` of the parsed domain."""
        return self._domain()["plot"]

    def _domain(self) -> dict[str, Any]:
        """Parse the domain once, with a one-plot template problem so UP reads the metric."""
        if self._up is not None:
            return self._up
        import tempfile

        from unified_planning.io import PDDLReader

        tmpl = EpisodeState(position=0, home=0, goals=[0], observed=set(), budget_m=1.0)
        objs_backup = self.movement
        self.movement = "direct"
        try:
            text = self.text(tmpl)
        finally:
            self.movement = objs_backup
        with tempfile.TemporaryDirectory() as tmp:
            pp = Path(tmp) / "template.pddl"
            pp.write_text(text)
            try:
                prob = PDDLReader().parse_problem(str(self.domain_path), str(pp))
            except Exception as e:  # noqa: BLE001 - any reader failure is the user's domain
                raise InputError(f"unified-planning cannot read the domain: {_one_line(e)}",
                                 self.domain_path) from None
        fluents = {f.name: f for f in prob.fluents}
        self._up = {
            "env": prob.environment, "fluents": fluents, "actions": list(prob.actions),
            "metrics": list(prob.quality_metrics), "plot": prob.user_type("plot"),
            "defaults": {f.name: (False if f.type.is_bool_type() else 0) for f in prob.fluents},
        }
        return self._up

    def _unit(self, metres: float) -> int | Fraction:
        """A metre value in the variant's unit: integer decimetres (cost) or exact metres (numeric)."""
        return int(round(metres * DM_PER_M)) if self.variant == "cost" else Fraction(_num(metres))

    def _empty(self, cls: Any = None) -> Any:
        """A Problem with the domain's fluents (with defaults), actions and metric, and no objects."""
        from unified_planning.model import Problem

        d = self._domain()
        pb = (cls or Problem)("uav-episode", d["env"])
        for f in d["fluents"].values():
            pb.add_fluent(f, default_initial_value=d["defaults"][f.name])
        for a in d["actions"]:
            pb.add_action(a)
        for m in d["metrics"]:
            pb.add_quality_metric(m)
        return pb

    def reference_problem(self, state: EpisodeState) -> Any:
        """The episode's Problem built the plain way: every expression made anew, nothing cached.

        :meth:`problem` must return a problem equal to this one (same objects, initial values,
        goals, actions, metric and kind); it is here for tests and ``uavmap bench planners``.
        """
        from unified_planning.model import Object

        self._check_state(state)
        d = self._domain()
        em, fl = d["env"].expression_manager, d["fluents"]
        objs = self.objects(state)
        pb = self._empty()
        obj = {p: Object(self.name(p), d["plot"], d["env"]) for p in objs}
        pb.add_objects(list(obj.values()))

        def atom(name: str, *plots: int) -> Any:
            return em.FluentExp(fl[name], [em.ObjectExp(obj[p]) for p in plots])

        for name, facts in self._static(objs).items():
            for args, v in facts:
                pb.set_initial_value(atom(name, *args), v if v is True else self._unit(v))
        pb.set_initial_value(atom("observe-cost"), self._unit(self.obs_cost_m))
        self._set_state(pb, state, objs, atom, lambda v: v)
        return pb

    def _set_state(self, pb: Any, state: EpisodeState, objs: list[int], atom: Any,
                   const: Any) -> None:
        """Set the episode's part of the initial state, and its goals.

        Parameters
        ----------
        pb : unified_planning.model.Problem
            The problem, with its objects and static facts.
        state : EpisodeState
            The episode.
        objs : list of int
            The plots that are objects.
        atom : callable
            ``atom(name, *plots) -> FNode``.
        const : callable
            A Python value (bool, int, Fraction) to what ``set_initial_value`` takes.
        """
        inside = set(objs)
        pb.set_initial_value(atom("at", state.position), const(True))
        for p in sorted(set(state.observed) & inside):
            pb.set_initial_value(atom("observed", p), const(True))
        for p in sorted(self._covered(state) & inside):
            pb.set_initial_value(atom("covered", p), const(True))
        if self.variant == "numeric":
            for p in objs:
                pb.set_initial_value(atom("home-dist", p),
                                     const(self._unit(self.flight_m(p, state.home))))
            pb.set_initial_value(atom("flown"), const(0))
            pb.set_initial_value(atom("budget"), const(self._unit(min(max(state.budget_m, 0.0), 1e9))))
        for g in state.goals:
            pb.add_goal(atom("covered", g))

    # ------------------------------------------------------------------ the fast path
    def _object(self, plot: int) -> Any:
        """The UP object of a plot, made once per mission (so that its expressions can be cached)."""
        o = self._objs.get(plot)
        if o is None:
            from unified_planning.model import Object

            d = self._domain()
            o = self._objs[plot] = Object(self.name(plot), d["plot"], d["env"])
        return o

    def _object_exp(self, plot: int) -> Any:
        """The FNode of a plot's object (cached: every new pair fact needs two)."""
        node = self._oexps.get(plot)
        if node is None:
            node = self._oexps[plot] = self._domain()["env"].expression_manager.ObjectExp(
                self._object(plot))
        return node

    def _atom(self, name: str, *plots: int) -> Any:
        """The FNode ``(name p ...)``, made once per mission and re-used by every episode."""
        key = (name, plots)
        node = self._atoms.get(key)
        if node is None:
            d = self._domain()
            em = d["env"].expression_manager
            node = em.FluentExp(d["fluents"][name], [self._object_exp(p) for p in plots])
            self._atoms[key] = node
        return node

    def _const(self, value: bool | int | Fraction) -> Any:
        """The constant FNode of a value (cached: episodes repeat distances and flags)."""
        key = (type(value), value)
        node = self._consts.get(key)
        if node is None:
            (node,) = self._domain()["env"].expression_manager.auto_promote(value)
            self._consts[key] = node
        return node

    def _statics(self, objs: list[int]) -> list[tuple[Any, Any]]:
        """``(fluent FNode, value FNode)`` of the static facts over ``objs``, from cached pairs.

        A fact depends only on its plots (and the field), so it is built once per mission and
        re-used by every episode whose objects include those plots.
        """
        out: list[tuple[Any, Any]] = []
        for name, facts in self._static(objs).items():
            for args, v in facts:
                key = (name, args)
                fact = self._facts.get(key)
                if fact is None:
                    fact = (self._atom(name, *args),
                            self._const(True if v is True else self._unit(v)))
                    self._facts[key] = fact
                out.append(fact)
        return out

    def _memo_kind(self, pb: Any) -> Any:
        """Give ``pb`` the kind every episode problem of this generator has (computed once)."""
        if self._kind is None:
            self._kind = pb.kind
        pb.memo_kind(self._kind)
        return pb

    def problem(self, state: EpisodeState) -> Any:
        """The episode as a unified-planning ``Problem``, built from per-mission pieces.

        Objects, atoms, constants and static facts are made once per mission and re-used (grid: one
        base problem with every static fact, cloned per episode; direct: the cached facts of the
        episode's plot pairs on an object-less skeleton), then the episode's initial state and goals
        are set. The result equals :meth:`reference_problem` (tests check it) but costs a fraction.
        Its ``kind`` is memoised (see :class:`EpisodeProblem`): every episode problem of one
        generator has the same kind, which unified-planning would otherwise recompute several times
        per episode (engine and validator checks).

        Returns
        -------
        EpisodeProblem
            A ``unified_planning.model.Problem``.
        """
        self._check_state(state)
        objs = self.objects(state)
        key = tuple(objs) if self.movement == "grid" else ()
        base = self._bases.get(key)
        if base is None:
            base = self._empty(episode_problem_class())
            if self.movement == "grid":
                base.add_objects([self._object(p) for p in objs])
                for fexp, val in self._statics(objs):
                    base.set_initial_value(fexp, val)
            base.set_initial_value(self._atom("observe-cost"), self._const(self._unit(self.obs_cost_m)))
            if len(self._bases) > 4:
                self._bases.clear()
            self._bases[key] = base
        pb = base.clone()
        if self.movement != "grid":
            pb.add_objects([self._object(p) for p in objs])
            for fexp, val in self._statics(objs):
                pb.set_initial_value(fexp, val)
        self._set_state(pb, state, objs, self._atom, self._const)
        return self._memo_kind(pb)


_EPISODE_CLASS: list[type] = []


def episode_problem_class() -> type:
    """:class:`EpisodeProblem`, defined on first use (unified-planning is imported lazily)."""
    if not _EPISODE_CLASS:
        from unified_planning.model import Problem

        class EpisodeProblem(Problem):
            """A unified-planning ``Problem`` whose ``kind`` can be memoised once it is complete.

            ``Problem.kind`` walks every action, goal and initial value each time it is read, and
            unified-planning reads it unconditionally in ``OneshotPlanner.solve`` and three times per
            ``SequentialPlanValidator.validate``. The generator's episode problems all share one kind
            (same actions, metric and goal shape; every fluent has a default, so no undefined
            values), so :meth:`ProblemGenerator.problem` sets it once the problem is complete.
            Anything that modifies the problem afterwards must call ``memo_kind(None)``; ``clone()``
            returns a copy without the memo.
            """

            _memo: Any = None

            def memo_kind(self, kind: Any) -> None:
                """Memoise ``kind`` (a ProblemKind) as this problem's kind; ``None`` forgets it."""
                self._memo = kind

            @property
            def kind(self) -> Any:
                """The memoised kind (a copy: callers modify it), else unified-planning's."""
                return self._memo.clone() if self._memo is not None else super().kind

            def clone(self) -> Any:
                """A copy, of this class, without the memo (the copy is about to change)."""
                new = super().clone()
                new.__class__ = type(self)
                return new

        EpisodeProblem.__name__ = EpisodeProblem.__qualname__ = "EpisodeProblem"
        _EPISODE_CLASS.append(EpisodeProblem)
    return _EPISODE_CLASS[0]


def _one_line(e: BaseException) -> str:
    """An exception's message on one line."""
    s = " ".join(str(e).split())
    return s or type(e).__name__


def first_episode(model: str, seed: int = 0, n_goals: int = 21, budget_m: float = 4500.0,
                  field: Field | None = None) -> tuple[Field, EpisodeState]:
    """A mission's first planning episode: goals by expected quality gain from the belief layer.

    Seed 0 is the prior, from home. Seed ``s > 0`` first observes five random plots (classes drawn
    from their marginals, seeded) and starts from the last one, so seeds give different episodes.

    Parameters
    ----------
    model : str
        ``M1``, ``M2``, a TOML or a ``.uai`` file (:func:`uavmap.mrf.load_model`).
    seed : int
        See above.
    n_goals : int
        Goal plots, highest gain first.
    budget_m : float
        Flight budget of the episode.
    field : Field, optional
        The field for a preset model (default: the paper's).
    """
    import numpy as np

    from uavmap.belief import Belief
    from uavmap.gains import best_plots, expected_gains
    from uavmap.mrf import load_model

    if n_goals < 1:
        raise InputError(f"--goals must be at least 1, got {n_goals}", field="--goals")
    mrf = load_model(model, field)
    fld = mrf.field if getattr(mrf, "field", None) is not None else field
    if fld is None:
        raise InputError("the model has no field geometry to plan over", model)
    belief = Belief(mrf)
    position = fld.home
    if seed:
        rng = np.random.default_rng(seed)
        plots = rng.choice(fld.n_plots, size=min(5, fld.n_plots), replace=False)
        for i in plots:
            p = belief.marginals[int(i)]
            belief.observe(int(i), int(rng.choice(len(p), p=p / p.sum())))
        position = int(plots[-1])
    observed = set(belief.evidence)
    goals = best_plots(expected_gains(belief), fld, observed, n_goals)
    return fld, EpisodeState(position, fld.home, [int(g) for g in goals], observed, budget_m)
