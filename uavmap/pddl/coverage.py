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
from collections.abc import Callable, Iterable, Sequence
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

__all__ = ["DIGITS", "LINK_REACH", "WINDOW_PLOTS", "CoverageEpisode", "CoverageGenerator", "Extras", "Window",
           "name", "window_stride"]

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

WINDOW_PLOTS = 400
"""Plots one episode's problem holds on a field planned in windows (``window_plots``): the plots
nearest the UAV, each with its links, plus the plots they inform (objects without links)."""

WINDOW_MIN_OBSERVATIONS = 3
"""A window's share of the budget affords at least this many observations beyond a return across
the window (:meth:`CoverageGenerator.window`)."""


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
class Window:
    """The plots of one episode's problem on a field planned in windows, and that episode's budget.

    Parameters
    ----------
    plots : numpy.ndarray
        The plots nearest the UAV (ascending): the places of the problem, with their links.
    halo : numpy.ndarray
        Plots the window's plots inform that are not in it (ascending): objects with their
        uncertainty, no link, no observation.
    budget_m : float
        The episode's ``(budget)``: its share of the metres left plus the way home from the UAV, at
        most the metres left (so every prefix of a valid plan still has its way home).
    link_rows, link_cols : numpy.ndarray
        The links among the window's plots (the field's link rule), as :func:`links` orders them.
    value : numpy.ndarray, optional
        When no plot is informed by two of the window's places (places farther apart than the
        kernel's reach), what observing each place removes around it, written as its
        ``(uncertainty)``, with ``(informs p p)`` alone: every plan collects what it would collect
        with each informed plot written, and the problem has no halo.
    """

    plots: np.ndarray
    halo: np.ndarray
    budget_m: float
    link_rows: np.ndarray
    link_cols: np.ndarray
    value: np.ndarray | None = None

    @property
    def objects(self) -> np.ndarray:
        """Every plot the problem names (ascending)."""
        return np.union1d(self.plots, self.halo)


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


def links(field: Field, movement: Movement, plots: np.ndarray | None = None,
          stride: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """``(rows, cols)`` of the linked plot pairs (see the module doc), both directions, sorted; with
    ``plots`` (ascending), the pairs among those plots only, within ``stride`` times the reach."""
    pts = field.centers if plots is None else field.centers[plots]
    if len(pts) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    size = float(field.plot_size) * stride
    reach = 1.0 if movement.grid else LINK_REACH
    from scipy.spatial import cKDTree

    tree = cKDTree(pts)
    pairs = tree.query_pairs(reach * size * (1 + 1e-9), p=1 if movement.grid else 2, output_type="ndarray")
    if len(pairs) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    if plots is not None:
        pairs = np.asarray(plots, dtype=np.int64)[pairs]
    r = np.concatenate([pairs[:, 0], pairs[:, 1]])
    c = np.concatenate([pairs[:, 1], pairs[:, 0]])
    order = np.lexsort((c, r))
    return r[order].astype(np.int64), c[order].astype(np.int64)


def is_link(field: Field, movement: Movement, p: int, q: int, stride: int = 1) -> bool:
    """Whether :func:`links` links plots ``p`` and ``q`` (on the whole field or in any window holding
    both); a leg the wind forbids is still a link here, its ``(dist)`` is not written."""
    if p == q:
        return False
    d = np.abs(field.centers[p] - field.centers[q])
    size = float(field.plot_size) * stride
    if movement.grid:
        return bool(d.sum() <= size * (1 + 1e-9))
    return bool(math.hypot(float(d[0]), float(d[1])) <= LINK_REACH * size * (1 + 1e-9))


def share_row(share: Any, p: int) -> tuple[np.ndarray, np.ndarray]:
    """Columns and values of row ``p`` of a CSR matrix or a :class:`~uavmap.goal_choice.Stencil`."""
    if hasattr(share, "indptr"):
        a, b = share.indptr[p], share.indptr[p + 1]
        return share.indices[a:b], share.data[a:b]
    return share.row(p)


def window_stride(n_plots: int, obs_cost_m: float, budget_m: float) -> int:
    """The stride of a window's places (``window_stride`` of :class:`CoverageGenerator`): half the
    spacing, in plots, of an even lattice of as many observations as the budget would pay for if it
    paid for nothing else (at least 1), so that the engine still places each observation within a
    quarter of that spacing."""
    if budget_m <= 0 or obs_cost_m <= 0:
        return 1
    return max(1, int(math.sqrt(n_plots * obs_cost_m / budget_m) / 2))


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
    window_plots : int, optional
        On a field of more plots, every episode's problem holds only a window of this many plots
        around the UAV (:meth:`window`); by default every problem holds the whole field.
    window_stride : int
        In a window, the places are the plots of every ``window_stride``-th column and row (and the
        UAV's plot), linked within ``window_stride`` times the reach: on a field where the budget
        affords observations far apart, a window spans that many times more plots for the same
        problem size. Only under ``direct`` movement (a ``grid`` leg crosses the plots it skips).
    """

    def __init__(self, field: Field, movement: Movement, obs_cost_m: float | np.ndarray, share: Any,
                 domain: str | Path | None = None, extras: Extras | None = None,
                 home: int | None = None, window_plots: int | None = None, window_stride: int = 1) -> None:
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
        self.obs_cost = np.round(cost * 10 ** DIGITS) / 10 ** DIGITS  # float(_q(c)) of each, exactly
        """Metres each plot's observation costs, as written (the executor charges these)."""
        self.window_plots = int(window_plots) if window_plots and n > int(window_plots) else None
        """Plots of each episode's window, ``None`` when every problem holds the whole field."""
        self.stride = max(1, int(window_stride)) if self.window_plots is not None and not movement.grid else 1
        """Columns and rows between a window's places (1 on the whole field and under grid movement)."""
        from scipy.sparse import issparse

        if issparse(share):  # else a Stencil (goal_choice), read row by row
            share = share.tocsr()
            share.sum_duplicates()
        self.share = share
        if self.window_plots is None:
            self.link_rows, self.link_cols = links(field, movement)
        self.no_fly = self.extras.plots_of("no-fly")
        self.domain_sha = hashlib.sha256(self.domain_path.read_bytes()).hexdigest()
        self._statics: dict[str, Any] | None = None
        self._window: tuple[CoverageEpisode, Window | None] | None = None
        self._stride_mask: np.ndarray | None = None

    # ------------------------------------------------------------------ numbers
    def leg_m(self, p: int, q: int) -> Fraction:
        """Metres from plot ``p`` to plot ``q`` as written in ``(dist p q)``."""
        a = (float(self.field.centers[p, 0]), float(self.field.centers[p, 1]))
        b = (float(self.field.centers[q, 0]), float(self.field.centers[q, 1]))
        return _q(self.movement.cost(a, b))

    def home_m(self, p: int) -> Fraction:
        """Metres from plot ``p`` home as written in ``(home-dist p)``."""
        return self.leg_m(p, self.home)

    def static_facts(self, win: Window | None = None
                     ) -> Iterable[tuple[str, tuple[int, ...], Fraction | bool]]:
        """Every static fact written, as ``(name, plots, value)`` (``True`` for a predicate); with a
        window, the facts of its plots only (links among them, what they inform in the window or its
        halo, the field TOML's facts and values on its objects)."""
        if win is None:
            rows, cols = self.link_rows, self.link_cols
            objects: np.ndarray = np.arange(self.field.n_plots)
            informers = objects
            named: Any = None
        else:  # the halo's plots are no places: no way home, no observation cost
            rows, cols, objects, informers = win.link_rows, win.link_cols, win.plots, win.plots
            named = set(win.objects.tolist())
        pts = self.field.centers
        d = self.movement.between(pts[rows], pts[cols])
        for p, q, x in zip(rows.tolist(), cols.tolist(), d.tolist()):
            if math.isfinite(x):  # a leg the wind forbids has no link
                yield "link", (p, q), True
                yield "dist", (p, q), _q(x)
        hd = self.movement.home_costs(objects, (float(pts[self.home, 0]), float(pts[self.home, 1])))
        for p, h in zip(objects.tolist(), hd.tolist()):
            yield "home-dist", (p,), _q(h if math.isfinite(h) else NO_WAY_HOME_M)
            yield "observe-cost", (p,), _q(self.obs_cost[p])
        for p in informers.tolist():
            if win is not None and win.value is not None:
                yield "informs", (p, p), True
                yield "share", (p, p), Fraction(1)
                continue
            cols_p, vals_p = share_row(self.share, p)
            for q, v in zip(cols_p.tolist(), vals_p.tolist()):
                if named is not None and q not in named:
                    continue
                w = Fraction(1) if q == p else _q(v)
                if w > 0:
                    yield "informs", (p, q), True
                    yield "share", (p, q), w
        values = {(f, args): v for f, args, v in self.extras.values}
        for f, args in self.extras.facts:
            if named is None or all(a in named for a in args):
                yield f, args, True
        for (f, args), v in values.items():
            if f != "observe-cost" and (named is None or all(a in named for a in args)):
                yield f, args, _q(v)

    # ------------------------------------------------------------------ windows
    def window(self, ep: CoverageEpisode) -> Window | None:
        """The window of ``ep``'s problem (``None`` when problems hold the whole field).

        The window holds the :attr:`window_plots` plots nearest the UAV (straight-line distance, ties
        by plot number) of every :attr:`stride`-th column and row: a bounded problem whatever the
        field's size. Its budget is its share of the metres left beyond the way home from the UAV, in
        proportion to the uncertainty its unobserved places hold (each standing for the stride x
        stride plots around it) against the whole field's, but at least a return across the window and
        :data:`WINDOW_MIN_OBSERVATIONS` observations: the engine spends it where the window is worth
        it, the next episode plans the next window from where this plan ends, and the mission
        leaves each region when the budget shared out to it is spent. ``(budget)`` is that share
        plus the way home from the UAV, so ``(flown) + (home-dist ?p) <= (budget)`` keeps the way
        home after every step, as on the whole field.
        """
        if self.window_plots is None:
            return None
        if self._window is not None and self._window[0] is ep:
            return self._window[1]
        pts = self.field.centers
        d2 = ((pts - pts[ep.position]) ** 2).sum(axis=1)
        if self.stride > 1:
            d2 = np.where(self._on_stride(), d2, np.inf)
            d2[ep.position] = 0.0
        k = min(self.window_plots, int(np.isfinite(d2).sum()))
        cut = np.partition(d2, k - 1)[k - 1]
        near = np.flatnonzero(d2 < cut)
        ties = np.flatnonzero(d2 == cut)[: k - len(near)]
        plots = np.sort(np.concatenate([near, ties]))
        inside = np.zeros(self.field.n_plots, dtype=bool)
        inside[plots] = True
        rows_p = [share_row(self.share, p) for p in plots.tolist()]
        informed = np.concatenate([c for c, _ in rows_p]) if rows_p else np.zeros(0, np.int64)
        u = np.clip(np.asarray(ep.uncertainty, dtype=float), 0.0, 1.0).copy()
        u[sorted(ep.observed)] = 0.0
        value: np.ndarray | None = None
        if self.stride > 1 and len(np.unique(informed)) == len(informed):
            # no plot informed by two places: each observation's reward is its own, whatever the plan,
            # so each place carries what observing it removes around it and the halo is not written
            value = np.array([sum(float(_q(u[q])) * (1.0 if q == p else float(_q(v)))
                                  for q, v in zip(c.tolist(), w.tolist()))
                              for p, (c, w) in zip(plots.tolist(), rows_p)])
            value[np.isin(plots, sorted(ep.observed))] = 0.0
            halo_a = np.zeros(0, np.int64)
        else:
            halo_a = np.setdiff1d(informed, plots)
        u[sorted(self.no_fly)] = 0.0
        here = float(self.home_m(ep.position))
        avail = max(float(ep.budget_m) - here, 0.0)
        total = float(u.sum())
        # each place stands for the stride x stride plots around it
        fair = avail * min(1.0, float(u[plots].sum()) * self.stride ** 2 / total) if total > 0 else avail
        radius = float(np.sqrt(d2[plots].max()))
        least = 2.0 * radius + WINDOW_MIN_OBSERVATIONS * float(self.obs_cost[plots].mean())
        budget = min(float(ep.budget_m), min(avail, max(fair, least)) + here)
        rows, cols = links(self.field, self.movement, plots, self.stride)
        win = Window(plots, halo_a, budget, rows, cols, value)
        self._window = (ep, win)
        return win

    def _on_stride(self) -> np.ndarray:
        """Whether each plot is in a column and a row of :attr:`stride` (the places a window holds)."""
        if self._stride_mask is None:
            cr = np.floor(self.field.centers / float(self.field.plot_size)).astype(np.int64)
            self._stride_mask = (cr[:, 0] % self.stride == 0) & (cr[:, 1] % self.stride == 0)
        return self._stride_mask

    def is_link(self, p: int, q: int) -> bool:
        """Whether a ``goto`` from ``p`` to ``q`` follows a link of the problems (see :func:`is_link`)."""
        return is_link(self.field, self.movement, p, q, self.stride)

    # ------------------------------------------------------------------ unified-planning
    def up(self) -> dict[str, Any]:
        """The parsed domain and every static expression, built once (see the module doc); on a field
        planned in windows, the parsed domain only (each window's statics are its own)."""
        if self.window_plots is not None:
            return _parsed(self)
        if self._statics is None:
            self._statics = _statics(self)
        return self._statics

    def dynamic(self, ep: CoverageEpisode) -> dict[tuple[str, tuple[int, ...]], Fraction | bool]:
        """The episode's part of the initial state (values that change between episodes)."""
        win = self.window(ep)
        out: dict[tuple[str, tuple[int, ...]], Fraction | bool] = {("at", (ep.position,)): True}
        objects = range(self.field.n_plots) if win is None else win.objects.tolist()
        named = None if win is None else set(objects)
        for p in sorted(ep.observed):
            if named is None or p in named:
                out[("observed", (p,))] = True
        u = np.asarray(ep.uncertainty, dtype=float)
        if win is not None and win.value is not None:
            for q, v in zip(objects, win.value.tolist()):
                out[("uncertainty", (q,))] = Fraction(0) if q in ep.observed else _q(v)
        else:
            for q in objects:
                out[("uncertainty", (q,))] = Fraction(0) if q in ep.observed else _q(max(0.0, min(1.0, u[q])))
        budget = ep.budget_m if win is None else win.budget_m
        out[("budget", ())] = _q(min(max(budget, 0.0), 1e9))
        out[("flown", ())] = Fraction(0)
        out[("collected", ())] = Fraction(0)
        return out

    def goals(self, ep: CoverageEpisode) -> list[tuple[str, tuple[int, ...]]]:
        """The goal facts: home, and the field TOML's hard goals; in a window, the hard goals on its
        plots only, and not home (the budget's way home keeps the return; the mission flies it)."""
        win = self.window(ep)
        if win is None:
            return [("at", (self.home,))] + [g for g in self.extras.goals]
        named = set(win.plots.tolist())
        return [g for g in self.extras.goals if all(a in named for a in g[1])]

    def problem(self, ep: CoverageEpisode) -> Problem:
        """The episode as a unified-planning ``Problem`` (static facts shared, see the module doc)."""
        d = self.up()
        pb = _empty(d)
        win = self.window(ep)
        atom, const = d["atom"], d["const"]
        if win is None:
            pb.add_objects(d["objects"]())
            pb._initial_value.update(d["static"])  # the cached, already type-checked static facts
        else:
            obj = d["object"]
            _add_plots(pb, [obj(p) for p in win.objects.tolist()])
            pb._initial_value.update({atom(f, args): const(v) for f, args, v in self.static_facts(win)})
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
    def _prefix(self, win: Window | None = None) -> tuple[str, Any]:
        """The text every episode's problem starts with (objects, static facts) and its running sha256
        (once per mission on the whole field; a window's own)."""
        d = self.up()
        if win is not None or "text" not in d:
            objects = range(self.field.n_plots) if win is None else win.objects.tolist()
            lines = [f"(define (problem uav-coverage-episode) (:domain {self.info.name})",
                     "  (:objects " + " ".join(name(p) for p in objects) + " - plot)",
                     "  (:init"]
            lines += [f"    ({fn} {' '.join(name(p) for p in args)})" if v is True else
                      f"    (= ({fn}{''.join(' ' + name(p) for p in args)}) {_txt(v)})"
                      for fn, args, v in self.static_facts(win)]
            text = "\n".join(lines) + "\n"
            if win is not None:
                return text, hashlib.sha256(text.encode())
            d["text"] = (text, hashlib.sha256(text.encode()))
        return d["text"]

    def text(self, ep: CoverageEpisode, about: dict[str, str] | None = None) -> str:
        """The episode as PDDL problem text (read back by unified-planning, the same problem)."""
        return self._prefix(self.window(ep))[0] + self._suffix(ep, about)

    def sha256(self, ep: CoverageEpisode, about: dict[str, str] | None = None) -> str:
        """The sha256 of :meth:`text` (the static part hashed once per mission on the whole field)."""
        h = self._prefix(self.window(ep))[1].copy()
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
        win = self.window(ep)
        if win is not None:
            every = f" of every {self.stride}th column and row" if self.stride > 1 else ""
            if win.value is not None:
                lines.append("; its places inform no plot in common: each one's (uncertainty) is what "
                             "observing it removes around it (the share-weighted uncertainty there)")
            lines.append(f"; a window of the field: the {len(win.plots)} plots{every} nearest the UAV and "
                         f"{len(win.halo)} they inform; budget {_txt(_q(win.budget_m))} m, this window's "
                         "share of the metres left plus the way home")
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


def _add_plots(pb: Problem, objects: list[Any]) -> None:
    """``pb.add_objects(objects)`` for plot objects of distinct names ``p<i>`` in a problem that has none.

    unified-planning's ``add_object`` checks each name against every object already added (a linear
    scan each), quadratic in the objects: 27 s for the 26,000 objects of a window of a million-plot
    field. The plots' names are distinct by construction, so they are appended at once, unless a
    fluent, action or type of the domain has a plot's form of name (then the checked way)."""
    names = [x.name for x in (*pb.fluents, *pb.actions, *pb.user_types)]
    if pb.all_objects or any(n[:1] == "p" and n[1:].isdigit() for n in names) or \
            not hasattr(pb, "_objects") or not hasattr(pb, "_add_user_type_method"):
        pb.add_objects(objects)
        return
    pb._objects.extend(objects)
    for t in {o.type for o in objects}:
        pb._add_user_type_method(t)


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

    objs: dict[int, tuple[Any, Any]] = {}  # plot -> (Object, its expression), made when first named

    def obj_exp(p: int) -> tuple[Any, Any]:
        hit = objs.get(p)
        if hit is None:
            o = Object(name(p), plot_t, env)
            hit = objs[p] = (o, em.ObjectExp(o))
        return hit

    def obj(p: int) -> Any:
        return obj_exp(p)[0]

    every: list[Any] = []

    def objects() -> list[Any]:
        if not every:
            every.extend(obj(p) for p in range(gen.field.n_plots))
        return every

    atoms: dict[tuple[str, tuple[int, ...]], Any] = {}
    consts: dict[Any, Any] = {}
    make = _fluent_exp_maker(env, plot_t)

    def atom(f: str, args: tuple[int, ...]) -> Any:
        k = (f, args)
        node = atoms.get(k)
        if node is None:
            node = atoms[k] = make(fluents[f], tuple(obj_exp(p)[1] for p in args))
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
           "objects": objects, "object": obj, "atom": atom, "const": const, "defaults": defaults}
    if len(_PARSED) >= 4:
        _PARSED.pop(next(iter(_PARSED)))
    _PARSED[key] = out
    return out


def _fluent_exp_maker(env: Any, plot_t: Any) -> Callable[[Any, tuple[Any, ...]], Any]:
    """A maker of fluent expressions over plot objects, the node ``create_node`` makes without its
    type walk.

    unified-planning 1.3's ``ExpressionManager.create_node`` interns the node, then walks it with the
    type checker (about 20 us for a fluent of objects, most of a problem's construction). The type of
    a fluent expression whose arguments are objects of its signature's types is the fluent's type
    (``TypeChecker.walk_fluent_exp``): this maker interns the same node under the same id and records
    that type in the checker's memo. A fluent whose signature is not all plots, or a
    unified-planning without these internals, goes through ``create_node``.
    """
    from unified_planning.model.fnode import FNode, FNodeContent
    from unified_planning.model.operators import OperatorKind

    em, tc = env.expression_manager, env.type_checker
    fast = hasattr(em, "expressions") and hasattr(em, "_next_free_id") and \
        isinstance(getattr(tc, "memoization", None), dict)
    plain: dict[Any, bool] = {}

    def make(fluent: Any, args: tuple[Any, ...]) -> Any:
        ok = plain.get(fluent)
        if ok is None:
            ok = plain[fluent] = fast and all(p.type == plot_t for p in fluent.signature)
        if not ok or len(args) != len(fluent.signature):
            return em.create_node(OperatorKind.FLUENT_EXP, args, payload=fluent)
        content = FNodeContent(OperatorKind.FLUENT_EXP, args, fluent)
        node = em.expressions.get(content)
        if node is None:
            node = FNode(content, em._next_free_id, env)
            em._next_free_id += 1
            em.expressions[content] = node
            tc.memoization[node] = fluent.type
        return node

    return make


def domain_kind(domain: str | Path | None = None) -> Any:
    """unified-planning's kind of the coverage problems of a domain (a one-plot problem of it), to
    refuse an engine before take-off."""
    path = Path(domain) if domain is not None else default_domain("coverage")
    gen = CoverageGenerator(Field.grid(1, 1, 1.0), Movement(Field.grid(1, 1, 1.0)), 1.0,
                            _identity(1), path)
    return gen.problem(CoverageEpisode(0, 0, set(), np.zeros(1), 1.0)).kind


def _identity(n: int) -> Any:
    from scipy.sparse import identity

    return identity(n, format="csr")


def mission_extras(field_toml: str | Path | None, field: Field) -> Extras:
    """The ``[pddl.facts]``, ``[pddl.values]`` and ``[pddl.goals]`` of a field TOML (empty for none)."""
    if field_toml is None or Path(field_toml).suffix.lower() != ".toml":
        return Extras()
    from uavmap.field import read_toml
    from uavmap.pddl.extra import facts_from_table

    table = read_toml(field_toml).get("pddl", {})
    if not isinstance(table, dict):
        raise InputError("[pddl] must be a table", field_toml, field="pddl")
    unknown = sorted(set(table) - {"facts", "goals", "values"})
    if unknown:  # unknown keys are refused everywhere else
        raise InputError(f"unknown key {unknown[0]!r} ([pddl] holds [pddl.facts], [pddl.goals] and "
                         "[pddl.values])", field_toml, field=f"pddl.{unknown[0]}")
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
            (plots,) = [args for _, args in facts_from_table({fn: [e[0]]}, field, field_toml, "values")]
            vals.append((fn, plots, float(e[1])))
    return Extras(tuple(facts_from_table(facts, field, field_toml)), tuple(vals),
                  tuple(facts_from_table(goals, field, field_toml, "goals")), str(field_toml))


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
    out: list[float] = []
    seen = set(ep.observed)
    for k, (kind, p) in enumerate(steps):
        if kind == "goto":
            if not gen.is_link(here, p):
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
