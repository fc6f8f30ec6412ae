"""Coverage problems for ``domain/uav-coverage.pddl``: the problem every episode of the default mission is.

The generator knows the field, the movement model, the observation costs and what an observation of
each plot removes of its neighbours' uncertainty (``share``, a sparse ``(N, N)`` matrix the caller
measures from its model); it knows nothing of beliefs. An episode (:class:`CoverageEpisode`) adds
the UAV's plot, the plots observed, the uncertainty now and the budget left.

What it writes (the names the domain must declare, :data:`uavmap.pddl.domain.NEEDS`):

- every plot as an object ``p<i>`` (:func:`name`);
- ``(link p q)`` and ``(dist p q)``: under ``direct`` movement the plots within :data:`LINK_REACH`
  plot sides (straight-line metres; a longer flight is a chain of links, at most 1 % longer than
  the straight line on a square grid), under ``grid`` the 4-neighbours (one plot side each, so no
  flight crosses a plot it does not stop over);
- ``(home-dist p)`` (metres from ``p`` back home), ``(observe-cost p)``;
- ``(informs p q)`` and ``(share p q)`` for every stored entry of ``share`` (``p`` itself with share 1);
- ``(uncertainty q)``, ``(budget)``, ``(flown) = 0``, ``(collected) = 0``, ``(at UAV)``,
  ``(observed p)``; the goal ``(at HOME)``;
- the field TOML's ``[pddl.facts]`` (extra predicates), ``[pddl.values]`` (extra or overriding
  functions, e.g. a per-plot ``observe-cost``) and ``[pddl.goals]`` (hard goals, e.g. ``(observed
  p)``), checked against the domain first.

Numbers are written with at most :data:`DIGITS` decimals, the same in the PDDL text and in the
unified-planning problem, so an episode re-read from its file is the same problem.

unified-planning builds expressions slowly (15-60 us each): the static facts (links, distances,
shares) are built once per field, movement, domain and share matrix, kept for the process
(:func:`_statics`), and every episode's problem is assembled from them
(:meth:`CoverageGenerator.problem`), or only its changed values are sent to a replanner
(:meth:`CoverageGenerator.updates`).

Examples
--------
>>> import numpy as np
>>> from scipy.sparse import identity
>>> from uavmap.field import Field
>>> from uavmap.movement import Movement
>>> gen = CoverageGenerator(Field.grid(3, 3, 3.0), Movement(Field.grid(3, 3, 3.0)), 1.0,
...                         identity(9, format="csr"))
>>> ep = CoverageEpisode(position=0, home=0, observed=set(), uncertainty=np.full(9, 0.5), budget_m=30.0)
>>> [ln for ln in gen.text(ep).splitlines() if "(uncertainty p8)" in ln]
['    (= (uncertainty p8) 0.5)']
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.movement import Movement
from uavmap.pddl.domain import DomainInfo, check_generator_needs, default_domain, domain_info

if TYPE_CHECKING:
    from unified_planning.model import FNode, Problem

__all__ = ["DIGITS", "LINK_REACH", "CoverageEpisode", "CoverageGenerator", "Extras", "name"]

LINK_REACH = math.sqrt(10.0)
"""Under ``direct`` movement, plots at most this many plot sides apart are linked (offsets up to
(3, 1)): 36 links per plot; a chain of links between far plots is at most 1 % longer than the
straight line."""

DIGITS = 4
"""Decimals of every number written (metres, shares, uncertainties)."""


def name(plot: int) -> str:
    """The object name of a plot: ``p<i>``."""
    return f"p{plot}"


NO_WAY_HOME_M = 1e9
"""``(home-dist p)`` of a plot the wind forbids flying home from: no budget affords it."""


def _q(x: float) -> Fraction:
    """``x`` rounded to :data:`DIGITS` decimals, exactly."""
    return Fraction(round(float(x) * 10 ** DIGITS), 10 ** DIGITS)


def _txt(v: Fraction | bool) -> str:
    if v.denominator == 1:
        return str(v.numerator)
    s = f"{float(v):.{DIGITS}f}".rstrip("0").rstrip(".")
    return s


@dataclass
class CoverageEpisode:
    """What a coverage episode starts from.

    Parameters
    ----------
    position : int
        The plot the UAV is over.
    home : int
        The landing plot (the goal).
    observed : set of int
        Plots already observed.
    uncertainty : numpy.ndarray
        ``(N,)`` chance the map is wrong at each plot (0 on observed plots).
    budget_m : float
        Metres of flight left, home reserve included.
    """

    position: int
    home: int
    observed: set[int]
    uncertainty: np.ndarray
    budget_m: float


@dataclass(frozen=True)
class Extras:
    """What a field TOML adds to every problem: ``[pddl.facts]``, ``[pddl.values]``, ``[pddl.goals]``.

    Parameters
    ----------
    facts : tuple of (str, tuple of int)
        Extra true facts (predicate, plots).
    values : tuple of (str, tuple of int, float)
        Extra or overriding function values (function, plots, value).
    goals : tuple of (str, tuple of int)
        Extra goal facts (hard goals), e.g. ``("observed", (12,))``.
    source : str, optional
        The field TOML they were read from (for messages).
    """

    facts: tuple[tuple[str, tuple[int, ...]], ...] = ()
    values: tuple[tuple[str, tuple[int, ...], float], ...] = ()
    goals: tuple[tuple[str, tuple[int, ...]], ...] = ()
    source: str | None = None

    def value_of(self, function: str) -> dict[tuple[int, ...], float]:
        """The values given for one function, by plots."""
        return {args: v for f, args, v in self.values if f == function}

    def plots_of(self, predicate: str) -> set[int]:
        """Plots of the one-plot facts of a predicate (e.g. the no-fly plots)."""
        return {args[0] for f, args in self.facts if f == predicate and len(args) == 1}

    def check(self, info: DomainInfo) -> None:
        """Refuse names the domain does not declare, or with another arity, naming the TOML key."""
        for table, entries, have in (("facts", [(f, a) for f, a in self.facts], info.predicates),
                                     ("values", [(f, a) for f, a, _ in self.values], info.functions),
                                     ("goals", [(f, a) for f, a in self.goals], info.predicates)):
            for f, args in entries:
                if f not in have:
                    kind = "function" if table == "values" else "predicate"
                    raise InputError(f"the domain {Path(info.path or '?').name} declares no {kind} {f!r}",
                                     self.source, field=f"pddl.{table}.{f}")
                if have[f] != len(args):
                    raise InputError(f"{f} takes {have[f]} plot(s) in the domain, got {len(args)}",
                                     self.source, field=f"pddl.{table}.{f}")

    def fingerprint(self) -> str:
        """A digest of everything here (part of the static facts' cache key)."""
        return hashlib.sha256(repr((self.facts, self.values, self.goals)).encode()).hexdigest()


def links(field: Field, movement: Movement) -> tuple[np.ndarray, np.ndarray]:
    """``(rows, cols)`` of the linked plot pairs (see the module doc), both directions, sorted."""
    n = field.n_plots
    if n == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    size = float(field.plot_size)
    reach = 1.0 if movement.grid else LINK_REACH
    from scipy.spatial import cKDTree

    tree = cKDTree(field.centers)
    pairs = tree.query_pairs(reach * size * (1 + 1e-9), p=1 if movement.grid else 2, output_type="ndarray")
    if len(pairs) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    r = np.concatenate([pairs[:, 0], pairs[:, 1]])
    c = np.concatenate([pairs[:, 1], pairs[:, 0]])
    order = np.lexsort((c, r))
    return r[order].astype(np.int64), c[order].astype(np.int64)


class CoverageGenerator:
    """Coverage problems of one mission: field, movement, costs, shares and the domain.

    Parameters
    ----------
    field : Field
        The plots.
    movement : Movement
        The movement model (its costs are the ``(dist p q)`` and ``(home-dist p)`` written).
    obs_cost_m : float or numpy.ndarray
        Metres one observation costs, per plot or for all; a ``[pddl.values] observe-cost`` overrides.
    share : scipy.sparse matrix
        ``(N, N)``: ``share[p, q]`` is the share of ``q``'s uncertainty an observation of ``p`` removes.
    domain : path, optional
        The domain (default ``domain/uav-coverage.pddl``).
    extras : Extras, optional
        The field TOML's additions.
    home : int, optional
        The landing plot (default the field's).
    """

    def __init__(self, field: Field, movement: Movement, obs_cost_m: float | np.ndarray, share: Any,
                 domain: str | Path | None = None, extras: Extras | None = None,
                 home: int | None = None) -> None:
        self.field = field
        self.movement = movement
        self.extras = extras or Extras()
        self.domain_path = Path(domain) if domain is not None else default_domain("coverage")
        self.info = domain_info(self.domain_path)
        check_generator_needs(self.info, "coverage")
        self.extras.check(self.info)
        self.home = field.home if home is None else int(home)
        n = field.n_plots
        cost = np.broadcast_to(np.asarray(obs_cost_m, dtype=float), (n,)).copy()
        for args, v in self.extras.value_of("observe-cost").items():
            cost[args[0]] = v
        self.obs_cost = np.array([float(_q(c)) for c in cost])
        """Metres each plot's observation costs, as written (the executor charges these)."""
        share = share.tocsr()
        share.sum_duplicates()
        self.share = share
        self.link_rows, self.link_cols = links(field, movement)
        self.linked = set(zip(self.link_rows.tolist(), self.link_cols.tolist()))
        self.no_fly = self.extras.plots_of("no-fly")
        self.domain_sha = hashlib.sha256(self.domain_path.read_bytes()).hexdigest()
        self._statics: dict[str, Any] | None = None

    # ------------------------------------------------------------------ numbers
    def leg_m(self, p: int, q: int) -> Fraction:
        """Metres from plot ``p`` to plot ``q`` as written in ``(dist p q)``."""
        a = (float(self.field.centers[p, 0]), float(self.field.centers[p, 1]))
        b = (float(self.field.centers[q, 0]), float(self.field.centers[q, 1]))
        return _q(self.movement.cost(a, b))

    def home_m(self, p: int) -> Fraction:
        """Metres from plot ``p`` home as written in ``(home-dist p)``."""
        return self.leg_m(p, self.home)

    def static_facts(self) -> Iterable[tuple[str, tuple[int, ...], Fraction | bool]]:
        """Every static fact written, as ``(name, plots, value)`` (``True`` for a predicate)."""
        rows, cols = self.link_rows, self.link_cols
        pts = self.field.centers
        d = self.movement.between(pts[rows], pts[cols])
        for p, q, x in zip(rows.tolist(), cols.tolist(), d.tolist()):
            if math.isfinite(x):  # a leg the wind forbids has no link
                yield "link", (p, q), True
                yield "dist", (p, q), _q(x)
        hd = self.movement.home_costs(np.arange(self.field.n_plots),
                                      (float(pts[self.home, 0]), float(pts[self.home, 1])))
        for p in range(self.field.n_plots):
            yield "home-dist", (p,), _q(hd[p] if math.isfinite(hd[p]) else NO_WAY_HOME_M)
            yield "observe-cost", (p,), _q(self.obs_cost[p])
        s = self.share
        for p in range(self.field.n_plots):
            a, b = s.indptr[p], s.indptr[p + 1]
            for q, v in zip(s.indices[a:b].tolist(), s.data[a:b].tolist()):
                w = Fraction(1) if q == p else _q(v)
                if w > 0:
                    yield "informs", (p, q), True
                    yield "share", (p, q), w
        values = {(f, args): v for f, args, v in self.extras.values}
        for f, args in self.extras.facts:
            yield f, args, True
        for (f, args), v in values.items():
            if f != "observe-cost":
                yield f, args, _q(v)

    # ------------------------------------------------------------------ unified-planning
    def up(self) -> dict[str, Any]:
        """The parsed domain and every static expression, built once (see the module doc)."""
        if self._statics is None:
            self._statics = _statics(self)
        return self._statics

    def dynamic(self, ep: CoverageEpisode) -> dict[tuple[str, tuple[int, ...]], Fraction | bool]:
        """The episode's part of the initial state (values that change between episodes)."""
        out: dict[tuple[str, tuple[int, ...]], Fraction | bool] = {("at", (ep.position,)): True}
        for p in sorted(ep.observed):
            out[("observed", (p,))] = True
        u = np.asarray(ep.uncertainty, dtype=float)
        for q in range(self.field.n_plots):
            out[("uncertainty", (q,))] = Fraction(0) if q in ep.observed else _q(max(0.0, min(1.0, u[q])))
        out[("budget", ())] = _q(min(max(ep.budget_m, 0.0), 1e9))
        out[("flown", ())] = Fraction(0)
        out[("collected", ())] = Fraction(0)
        return out

    def goals(self, ep: CoverageEpisode) -> list[tuple[str, tuple[int, ...]]]:
        """The goal facts: home, and the field TOML's hard goals."""
        return [("at", (self.home,))] + [g for g in self.extras.goals]

    def problem(self, ep: CoverageEpisode) -> Problem:
        """The episode as a unified-planning ``Problem`` (static facts shared, see the module doc)."""
        d = self.up()
        pb = _empty(d)
        pb.add_objects(d["objects"])
        pb._initial_value.update(d["static"])  # the cached, already type-checked static facts
        atom, const = d["atom"], d["const"]
        for (f, args), v in self.dynamic(ep).items():
            pb.set_initial_value(atom(f, args), const(v))
        for f, args in self.goals(ep):
            pb.add_goal(atom(f, args))
        return pb

    def updates(self, before: dict[tuple[str, tuple[int, ...]], Fraction | bool] | None,
                ep: CoverageEpisode) -> tuple[list[tuple[FNode, FNode]], dict[tuple[str, tuple[int, ...]],
                                                                                Fraction | bool]]:
        """``(fluent, value)`` pairs turning the problem of ``before`` into ``ep``'s, and ``ep``'s values."""
        d = self.up()
        now = self.dynamic(ep)
        out: list[tuple[FNode, FNode]] = []
        old = before or {}
        for key in old:
            if key not in now and key[0] == "at":
                out.append((d["atom"](*key), d["const"](False)))
        for key, v in now.items():
            if old.get(key) != v:
                out.append((d["atom"](*key), d["const"](v)))
        return out, now

    # ------------------------------------------------------------------ PDDL text
    def _prefix(self) -> tuple[str, Any]:
        """The text every episode's problem starts with (objects, static facts) and its running sha256."""
        d = self.up()
        if "text" not in d:
            f = self.field
            lines = [f"(define (problem uav-coverage-episode) (:domain {self.info.name})",
                     "  (:objects " + " ".join(name(p) for p in range(f.n_plots)) + " - plot)",
                     "  (:init"]
            lines += [f"    ({fn} {' '.join(name(p) for p in args)})" if v is True else
                      f"    (= ({fn}{''.join(' ' + name(p) for p in args)}) {_txt(v)})"
                      for fn, args, v in self.static_facts()]
            text = "\n".join(lines) + "\n"
            d["text"] = (text, hashlib.sha256(text.encode()))
        return d["text"]

    def text(self, ep: CoverageEpisode, about: dict[str, str] | None = None) -> str:
        """The episode as PDDL problem text (read back by unified-planning, the same problem)."""
        return self._prefix()[0] + self._suffix(ep, about)

    def sha256(self, ep: CoverageEpisode, about: dict[str, str] | None = None) -> str:
        """The sha256 of :meth:`text` (the static part hashed once per mission)."""
        h = self._prefix()[1].copy()
        h.update(self._suffix(ep, about).encode())
        return h.hexdigest()

    def _suffix(self, ep: CoverageEpisode, about: dict[str, str] | None) -> str:
        """The episode's own part of the text: its initial values, goals, metric and what made it."""
        f = self.field
        lines = []
        for (fn, args), v in self.dynamic(ep).items():
            atom = f"({fn}{''.join(' ' + name(p) for p in args)})"
            lines.append(f"    {atom}" if v is True else f"    (= {atom} {_txt(v)})")
        lines.append("  )")
        goals = " ".join(f"({g}{''.join(' ' + name(p) for p in args)})" for g, args in self.goals(ep))
        lines.append(f"  (:goal (and {goals}))")
        lines.append("  (:metric maximize (collected))")
        lines.append(")")
        ident = ", ".join(f"{k} {v}" for k, v in (about or {}).items())
        lines += [f"; uavmap coverage episode{': ' + ident if ident else ''}",
                  f"; domain {self.domain_path.name} sha256 {self.domain_sha[:16]}, {self.movement.kind} "
                  f"movement, budget {_txt(_q(ep.budget_m))} m, UAV at {name(ep.position)}, "
                  f"home {name(self.home)}",
                  f"; p<i> is plot i of the field ({f.n_plots} plots; [col, row] of each: the field file)"]
        return "\n".join(lines) + "\n"

    # ------------------------------------------------------------------ plans
    def steps_of(self, plan: Any) -> list[tuple[str, int]]:
        """A plan's ``goto``/``observe`` actions as ``(kind, plot)`` (other actions are the domain's own)."""
        out: list[tuple[str, int]] = []
        for a in plan.actions:
            nm = a.action.name
            if nm == "goto":
                out.append(("goto", int(a.actual_parameters[1].object().name[1:])))
            elif nm == "observe":
                out.append(("observe", int(a.actual_parameters[0].object().name[1:])))
        return out


def _empty(d: dict[str, Any]) -> Problem:
    from unified_planning.model import Problem

    pb = Problem("uav-coverage-episode", d["env"])
    for f in d["fluents"].values():
        default = d["defaults"].get(f.name)
        if default is None:
            pb.add_fluent(f)
        else:
            pb.add_fluent(f, default_initial_value=default)
    for a in d["actions"]:
        pb.add_action(a)
    for m in d["metrics"]:
        pb.add_quality_metric(m)
    return pb


_STATICS: dict[tuple[Any, ...], dict[str, Any]] = {}
"""Static expressions by field, movement, domain, costs, shares and extras (a few missions' worth)."""


def _statics(gen: CoverageGenerator) -> dict[str, Any]:
    """Every static fact's expressions, once per key of :data:`_STATICS` (the domain parsed and the
    expressions made once per domain and field size, :func:`_parsed`)."""
    s = gen.share
    key = (gen.field.fingerprint(), gen.movement.key, gen.domain_sha, gen.home, gen.obs_cost.tobytes(),
           hashlib.sha256(s.indptr.tobytes() + s.indices.tobytes() + s.data.tobytes()).hexdigest(),
           gen.extras.fingerprint())
    hit = _STATICS.get(key)
    if hit is not None:
        return hit
    parsed = _parsed(gen)
    atom, const = parsed["atom"], parsed["const"]
    static: dict[Any, Any] = {}
    for f, args, v in gen.static_facts():
        static[atom(f, args)] = const(v)
    out = dict(parsed, static=static)
    if len(_STATICS) >= 4:
        _STATICS.pop(next(iter(_STATICS)))
    _STATICS[key] = out
    return out


_PARSED: dict[tuple[Any, ...], dict[str, Any]] = {}
""":func:`_parsed`'s entries (a few domains)."""


def _parsed(gen: CoverageGenerator) -> dict[str, Any]:
    """Parse the domain (with a one-plot template problem, so unified-planning reads the metric) and
    keep the functions making its expressions, with their memos: the missions of one field under
    another cost model or model share every link, distance and influence expression."""
    key = (gen.domain_sha, gen.field.n_plots)
    hit = _PARSED.get(key)
    if hit is not None:
        return hit
    import tempfile

    from unified_planning.io import PDDLReader
    from unified_planning.model import Object

    tmpl = ("(define (problem template) (:domain " + gen.info.name + ") (:objects p0 - plot)\n"
            "  (:init (at p0)) (:goal (at p0)) (:metric maximize (collected)))\n")
    with tempfile.TemporaryDirectory() as tmp:
        pp = Path(tmp) / "template.pddl"
        pp.write_text(tmpl)
        try:
            prob = PDDLReader().parse_problem(str(gen.domain_path), str(pp))
        except Exception as e:  # noqa: BLE001 - any reader failure is the user's domain
            msg = " ".join(str(e).split())[:300]
            raise InputError(f"unified-planning cannot read the domain: {msg}", gen.domain_path) from None
    env = prob.environment
    em = env.expression_manager
    fluents = {f.name: f for f in prob.fluents}
    plot_t = prob.user_type("plot")
    objects = [Object(name(p), plot_t, env) for p in range(gen.field.n_plots)]
    oexp = [em.ObjectExp(o) for o in objects]
    from unified_planning.model.operators import OperatorKind

    atoms: dict[tuple[str, tuple[int, ...]], Any] = {}
    consts: dict[Any, Any] = {}

    def atom(f: str, args: tuple[int, ...]) -> Any:
        k = (f, args)
        node = atoms.get(k)
        if node is None:
            node = atoms[k] = em.create_node(OperatorKind.FLUENT_EXP, tuple(oexp[p] for p in args),
                                             payload=fluents[f])
        return node

    def const(v: Fraction | bool) -> Any:
        k = (type(v), v)
        node = consts.get(k)
        if node is None:
            if isinstance(v, bool):
                node = em.TRUE() if v else em.FALSE()
            else:
                node = em.Real(Fraction(v))
            consts[k] = node
        return node

    defaults: dict[str, Any] = {f.name: False for f in prob.fluents if f.type.is_bool_type()}
    defaults["uncertainty"] = 0
    out = {"env": env, "fluents": fluents, "actions": list(prob.actions),
           "metrics": list(prob.quality_metrics),
           "objects": objects, "atom": atom, "const": const, "defaults": defaults}
    if len(_PARSED) >= 4:
        _PARSED.pop(next(iter(_PARSED)))
    _PARSED[key] = out
    return out


def mission_extras(field_toml: str | Path | None, field: Field) -> Extras:
    """The ``[pddl.facts]``, ``[pddl.values]`` and ``[pddl.goals]`` of a field TOML (empty for none)."""
    if field_toml is None or Path(field_toml).suffix.lower() != ".toml":
        return Extras()
    from uavmap.field import read_toml
    from uavmap.pddl.extra import facts_from_table

    table = read_toml(field_toml).get("pddl", {})
    if not isinstance(table, dict):
        raise InputError("[pddl] must be a table", field_toml, field="pddl")
    facts = table.get("facts", {})
    goals = table.get("goals", {})
    values = table.get("values", {})
    for key, t in (("facts", facts), ("goals", goals), ("values", values)):
        if not isinstance(t, dict):
            raise InputError(f"[pddl.{key}] must be a table", field_toml, field=f"pddl.{key}")
    vals: list[tuple[str, tuple[int, ...], float]] = []
    for fn, entries in values.items():
        where = f"pddl.values.{fn}"
        if isinstance(entries, (int, float)) and not isinstance(entries, bool):
            if not (math.isfinite(float(entries)) and float(entries) >= 0):
                raise InputError(f"{entries!r} is not a finite value >= 0", field_toml, field=where)
            vals.append((fn, (), float(entries)))  # a 0-ary function
            continue
        if not isinstance(entries, list):
            raise InputError("expected a number or a list of [[col, row], value] pairs", field_toml,
                             field=where)
        for e in entries:
            if not (isinstance(e, list) and len(e) == 2 and isinstance(e[1], (int, float))
                    and not isinstance(e[1], bool) and math.isfinite(float(e[1])) and float(e[1]) >= 0):
                raise InputError(f"{e!r} is not a [[col, row], value] pair with a finite value >= 0",
                                 field_toml, field=where)
            (plots,) = [args for _, args in facts_from_table({fn: [e[0]]}, field, field_toml)]
            vals.append((fn, plots, float(e[1])))
    return Extras(tuple(facts_from_table(facts, field, field_toml)), tuple(vals),
                  tuple(facts_from_table(goals, field, field_toml)), str(field_toml))


class ActionCosts:
    """What each action of a plan adds to ``resource``, read from the domain's own effects.

    The problem is grounded once (:mod:`planners.grounding`, shared with the ``orienteer`` engine's
    cache) and each ground action's increase of ``(flown)`` evaluated: an edited domain that charges
    a canopy plot twice, or a goto more than its distance, is charged so. Effects that read the
    state are evaluated in the first problem's initial state.

    Parameters
    ----------
    problem : unified_planning.model.Problem
        Any episode's problem of the mission (its static facts are what matters).
    resource : str
        The 0-ary numeric fluent the budget bounds.
    """

    def __init__(self, problem: Problem, resource: str = "flown", memo: dict[str, Any] | None = None) -> None:
        from planners.grounding import SHARED

        self.problem = problem
        memo = {} if memo is None else memo
        if "grounded" not in memo:  # once per static facts (a generator's statics entry is the memo)
            dom = SHARED.domain(problem)
            memo["grounded"] = (dom, {(a.name, a.args): a for a in dom.actions})
        self.dom, self.index = memo["grounded"]
        self.var = self.dom.var_index.get((resource, ()))
        self._init: list[Any] | None = None

    def __call__(self, plan: Any) -> list[float]:
        """The cost of every action of ``plan``, in order."""
        out: list[float] = []
        for ai in plan.actions:
            key = (ai.action.name, tuple(p.object().name for p in ai.actual_parameters))
            act = self.index.get(key)
            cost = 0.0
            if act is not None and self.var is not None:
                for e in act.numeric_eff:
                    if e.var != self.var or e.kind == "assign":
                        continue
                    if e.expr.coefs and self._init is None:
                        self._init = self.dom.episode(self.problem).init_numeric
                    v = e.expr.evaluate(self._init or []) if e.expr.coefs else e.expr.const
                    cost += float(v or 0) * (1 if e.kind == "increase" else -1)
            out.append(cost)
        return out


def replay(gen: CoverageGenerator, ep: CoverageEpisode, steps: Sequence[tuple[str, int]],
           costs: Sequence[float] | None = None) -> tuple[bool, str, list[float]]:
    """Replay ``steps`` as the executor will fly them: the budget and the way home after every step.

    A goto is charged the leg the vehicle flies (the movement model) or the domain's cost if that is
    more, an observe what the domain charges (``costs``, from :class:`ActionCosts`; default the
    generator's observation costs). Returns ``(ok, why, energy)``: ``energy[k]`` the metres the
    plan predicts spent after step ``k`` (the domain's costs), ``why`` the first step that breaks
    the budget, the way home, a link or a no-fly plot.
    """
    here, spent, predicted = ep.position, 0.0, 0.0
    linked = gen.linked
    out: list[float] = []
    seen = set(ep.observed)
    for k, (kind, p) in enumerate(steps):
        if kind == "goto":
            if (here, p) not in linked:
                return False, f"step {k + 1}: goto {name(here)} {name(p)} is not a link", out
            if p in gen.no_fly:
                return False, f"step {k + 1}: goto {name(p)}, a no-fly plot", out
            leg = float(gen.leg_m(here, p))
            dom = leg if costs is None else costs[k]
            spent += max(leg, dom)
            predicted += dom
            here = p
        else:
            if p != here or p in seen:
                return False, f"step {k + 1}: observe {name(p)} away from the UAV or observed again", out
            c = float(gen.obs_cost[p]) if costs is None else costs[k]
            spent += c
            predicted += c
            seen.add(p)
        if spent + float(gen.home_m(here)) > ep.budget_m + 1e-6:
            return False, (f"step {k + 1}: {spent:.1f} m spent, {float(gen.home_m(here)):.1f} m home, "
                           f"{ep.budget_m:.1f} m budget"), out
        out.append(predicted)
    return True, "", out


__all__ += ["ActionCosts", "mission_extras", "replay"]
