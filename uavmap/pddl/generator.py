"""Episode problems of a mission, from the domain files users read and edit.

A :class:`ProblemGenerator` holds one field, movement model, domain variant and observation cost; it
says which plots are the episode's PDDL objects and which static facts hold between them, and turns
each episode's :class:`~uavmap.pddl.episode.EpisodeState` into

* PDDL text (:meth:`ProblemGenerator.write`, :mod:`uavmap.pddl.writer`), which a user can open and
  which PDDL-file engines (Fast Downward, SymK, ENHSP) are handed as is;
* a unified-planning ``Problem`` (:meth:`ProblemGenerator.problem`, :mod:`uavmap.pddl.builder`),
  built from per-mission pieces, the domain parsed once.

Two movement models (:class:`uavmap.movement.Movement`):

``grid``
    the paper's: objects are all plots, ``(link p q)`` between 4-neighbours, ``(dist p q)`` one plot side,
    ``(home-dist p)`` the Manhattan distance home.
``direct``
    what a UAV flies: objects are only the plots that matter (UAV position, home, goals), every pair is
    linked and distances are Euclidean metres; above :data:`SPARSE_ABOVE` objects only near pairs
    are linked (:func:`sparse_links`), so the problem grows linearly with its goals.

Two variants: ``numeric`` (metres, a budget and a home reserve checked by the planner) and ``cost``
(``:action-costs`` only, integer **decimetres**; the budget is checked by :mod:`uavmap.planning`).

Examples
--------
>>> from uavmap.field import Field
>>> gen = ProblemGenerator(Field.grid(3, 3, 3.0), movement="direct")
>>> st = EpisodeState(position=0, home=0, goals=[8, 2], observed=set(), budget_m=100.0)
>>> text = gen.text(st)
>>> text.splitlines()[0]  # a comment header: model, budget, how plots are named
'; uavmap episode problem'
>>> print(next(line for line in text.splitlines() if line.startswith("(define")))
(define (problem uav-episode)
>>> len(list(gen.problem(st).objects(gen.plot_type)))
3
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

from uavmap.errors import InputError, read_text
from uavmap.field import Field
from uavmap.movement import Movement, as_movement
from uavmap.pddl.builder import ProblemBuilder
from uavmap.pddl.domain import check_generator_needs, default_domain, domain_info, is_step_form
from uavmap.pddl.episode import EpisodeState
from uavmap.pddl.writer import problem_text

if TYPE_CHECKING:
    from unified_planning.model import Problem, Type

__all__ = ["EpisodeState", "Facts", "ProblemGenerator"]

Facts = list[tuple[tuple[int, ...], Any]]
"""Static facts: ``((plot, ...), value)``, value ``True`` for a predicate or metres for a function."""


SPARSE_ABOVE = 24
"""Direct movement: problems with more objects than this get sparse links (:func:`sparse_links`);
the budget horizon's episodes (at most 20 goals, the UAV's plot and home) keep every pair."""
K_NEAREST = 6
"""Nearest objects each object is linked to in a sparse problem."""


def sparse_links(field: Field, objs: list[int], k: int = K_NEAREST) -> list[tuple[int, int]]:
    """Links of a sparse direct-movement problem: O(k n) ordered pairs instead of n (n - 1).

    Both directions of: each object with its ``k`` nearest; the edges of a Euclidean minimum
    spanning tree (so every object is reachable from every other); the first object (the UAV's
    plot) with every other. Distances stay Euclidean, so they keep the triangle inequality and every
    move of a plan on the sparse problem is a move of the full one at the same cost: a plan of the
    sparse problem is a valid plan of the full one. Memory is O(n): one distance row at a time.

    Examples
    --------
    >>> f = Field.grid(10, 10, 3.0)
    >>> pairs = sparse_links(f, list(range(0, 100, 3)), k=3)
    >>> len(pairs) < 34 * 33, (3, 0) in pairs and (0, 3) in pairs
    (True, True)
    """
    import numpy as np

    idx = np.asarray(objs, dtype=np.int64)
    xy = field.centers[idx]
    n = len(idx)
    edges: set[tuple[int, int]] = {(0, j) for j in range(1, n)}
    for i in range(n):
        d = np.hypot(xy[:, 0] - xy[i, 0], xy[:, 1] - xy[i, 1])
        d[i] = np.inf
        near = np.argsort(d, kind="stable")[: min(k, n - 1)]
        edges.update((min(i, int(j)), max(i, int(j))) for j in near)
    # Prim's minimum spanning tree, one distance row at a time
    best = np.full(n, np.inf)
    parent = np.zeros(n, dtype=np.int64)
    inside = np.zeros(n, dtype=bool)
    cur = 0
    for _ in range(n - 1):
        inside[cur] = True
        d = np.hypot(xy[:, 0] - xy[cur, 0], xy[:, 1] - xy[cur, 1])
        closer = ~inside & (d < best)
        best[closer] = d[closer]
        parent[closer] = cur
        cand = np.where(inside, np.inf, best)
        cur = int(np.argmin(cand))
        edges.add((min(cur, int(parent[cur])), max(cur, int(parent[cur]))))
    out = [(int(idx[a]), int(idx[b])) for a, b in sorted(edges) if a != b]
    return out + [(q, p) for p, q in out]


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
    sparse_above : int
        Direct movement: with more objects than this, link each only to its ``k_nearest`` nearest,
        along a minimum spanning tree and to the UAV's plot (:func:`sparse_links`), not every pair.
    k_nearest : int
        Nearest objects each is linked to in a sparse problem.

    Raises
    ------
    InputError
        On a domain with a syntax error or undeclared atom (file and line), or one that lacks what
        the generator writes (naming it).
    """

    def __init__(self, field: Field, movement: str | Movement = "direct", variant: str = "numeric",
                 obs_cost_m: float = 3.6, domain: str | Path | None = None,
                 sparse_above: int = SPARSE_ABOVE, k_nearest: int = K_NEAREST) -> None:
        move = as_movement(field, movement)
        movement = move.kind
        if k_nearest < 1:
            raise InputError(f"k nearest must be at least 1, got {k_nearest}", field="k_nearest")
        self.sparse_above = int(sparse_above)
        self.k_nearest = int(k_nearest)
        if not (obs_cost_m >= 0 and math.isfinite(obs_cost_m)):
            raise InputError(f"observe cost must be a non-negative number, got {obs_cost_m}",
                             field="obs_cost_m")
        self.field = field
        self.movement = movement
        self.move = move
        self.obs_cost_m = float(obs_cost_m)
        self.domain_path = Path(domain) if domain is not None else default_domain(variant, movement)
        self.info = domain_info(self.domain_path)
        self.variant = check_generator_needs(self.info, None if domain is not None else variant)
        if self.variant == "orienteering":
            raise InputError("an orienteering domain has no goal plots: its problems are written by "
                             "uavmap.pddl.orienteering.OrienteeringGenerator "
                             "(uavmap pddl --variant orienteering)",
                             self.domain_path, field="variant")
        self.step_form = is_step_form(self.info)
        if self.step_form and movement != "grid":
            raise InputError("the domain moves by (step), one plot side (a grid form): direct movement "
                             "needs (dist ?p ?q); use --movement grid or a domain with dist",
                             self.domain_path, field="movement")
        if self.step_form and not move.calm:
            raise InputError("the domain moves by (step), one cost for every move: in a wind a move's "
                             "cost depends on its direction; use a domain with (dist ?p ?q)",
                             self.domain_path, field="wind")
        self.domain_text = read_text(self.domain_path, "PDDL domain")
        self.up = ProblemBuilder(self)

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
        """Metres flown from plot ``a`` to plot ``b`` (the movement model's :meth:`~Movement.plot_cost`)."""
        return self.move.plot_cost(a, b)

    def check_state(self, state: EpisodeState) -> None:
        """Refuse an episode whose position, home or goals are not plots of the field, or that has no goal.

        Raises
        ------
        InputError
            Naming the first bad plot.
        """
        n = self.field.n_plots
        for what, p in [("position", state.position), ("home", state.home)] + \
                [("goal", g) for g in state.goals]:
            if not 0 <= int(p) < n:
                raise InputError(f"{what} plot {p} is not a plot of the field (0..{n - 1})")
        if not state.goals:
            raise InputError("an episode needs at least one goal plot")

    def static(self, objs: list[int]) -> dict[str, Facts]:
        """Static facts over ``objs``: near, link, dist, or step in a grid form (metres; ``True`` for
        predicates)."""
        f = self.field
        inside = set(objs)
        near: Facts = [((p, p), True) for p in objs]
        for p in objs:
            near += [((p, int(q)), True) for q in f.neighbours[p] if int(q) in inside]
        if self.movement == "grid":
            link: Facts = [((p, int(q)), True) for p in objs for q in f.neighbours[p] if int(q) in inside]
            if self.step_form:  # the grid form: every move is one plot side
                return {"near": near, "link": link, "step": [((), f.plot_size)]}
            dist: Facts = [(pq, f.plot_size) for pq, _ in link]
        elif len(objs) > self.sparse_above:
            link = [(pq, True) for pq in sparse_links(f, objs, self.k_nearest)]
            dist = [((p, q), float(f.distance(p, q))) for (p, q), _ in link]
        else:
            link = [((p, q), True) for p in objs for q in objs if p != q]
            dist = [((p, q), float(f.distance(p, q))) for (p, q), _ in link]
        if not self.move.calm:  # (dist ?p ?q) is the leg's energy in the wind; a leg it forbids has no link
            dist = [((p, q), self.move.plot_cost(p, q)) for (p, q), _ in link]
            link = [(pq, True) for pq, d in dist if math.isfinite(d)]
            dist = [(pq, d) for pq, d in dist if math.isfinite(d)]
        return {"near": near, "link": link, "dist": dist}

    def covered(self, state: EpisodeState) -> set[int]:
        """Plots observed or next to an observed one."""
        out: set[int] = set()
        for p in state.observed:
            out.add(int(p))
            out.update(int(q) for q in self.field.neighbours[int(p)])
        return out

    def write(self, state: EpisodeState, out_dir: str | Path, about: dict[str, str] | None = None,
              extra: list[tuple[str, tuple[int, ...]]] | None = None) -> tuple[Path, Path]:
        """Write ``domain.pddl`` (the domain file as is) and ``problem.pddl`` into ``out_dir``.

        ``about`` (model, seed, ...) goes into the problem's comment header; ``extra`` facts (see
        :meth:`check_extra`) are written after the generator's own.

        Returns
        -------
        (Path, Path)
            The domain and problem paths.
        """
        from uavmap.pddl.writer import write_pair

        return write_pair(out_dir, self.domain_text, self.text(state, about, extra))

    def text(self, state: EpisodeState, about: dict[str, str] | None = None,
             extra: list[tuple[str, tuple[int, ...]]] | None = None) -> str:
        """The episode's problem as PDDL text (:func:`uavmap.pddl.writer.problem_text`)."""
        if extra:
            self.check_extra(extra)
        return problem_text(self, state, about=about, extra=extra)

    def check_extra(self, extra: list[tuple[str, tuple[int, ...]]], source: str | Path | None = None,
                    field: str = "pddl.facts") -> None:
        """Check extra facts against the domain: a declared predicate, its arity, plots of the field.

        ``field`` names where they came from in the messages (``--fact`` for the command line's).

        Raises
        ------
        InputError
            Naming the fact and what is wrong.
        """
        for name, plots in extra:
            arity = self.info.predicates.get(name.lower())
            if arity is None:
                raise InputError(f"extra fact ({name} ...): the domain declares no predicate {name!r}",
                                 source, field=field)
            if arity != len(plots):
                raise InputError(f"extra fact ({name} ...): {name} takes {arity} plot(s), {len(plots)} given",
                                 source, field=field)
            for p in plots:
                if not 0 <= p < self.field.n_plots:
                    raise InputError(f"extra fact ({name} ...): {p} is not a plot of the field", source,
                                     field=field)

    def parse_fact(self, text: str) -> tuple[str, tuple[int, ...]]:
        """An extra fact from ``"(no-fly p12)"`` or ``"no-fly p12"`` (plot objects as written)."""
        body = text.strip()
        if body.startswith("("):
            if not body.endswith(")") or body.count("(") != 1 or body.count(")") != 1:
                raise InputError(f"expected one atom such as (no-fly p12), got {text!r}", field="--fact")
            body = body[1:-1]
        elif "(" in body or ")" in body:
            raise InputError(f"expected one atom such as (no-fly p12), got {text!r}", field="--fact")
        words = body.split()
        if not words:
            raise InputError(f"empty fact {text!r}", field="--fact")
        return words[0], tuple(self.plot_of(w) for w in words[1:])

    # ------------------------------------------------------------------ unified-planning
    @property
    def plot_type(self) -> Type:
        """The unified-planning type ``plot`` of the parsed domain."""
        return self.up.plot_type

    def problem(self, state: EpisodeState) -> Problem:
        """The episode as a unified-planning ``Problem`` (:meth:`ProblemBuilder.problem`)."""
        return self.up.problem(state)

    def reference_problem(self, state: EpisodeState) -> Problem:
        """The same problem built the plain way (:meth:`ProblemBuilder.reference_problem`)."""
        return self.up.reference_problem(state)
