"""``OrienteerEngine``: route planning for problems that maximise what a route collects within a budget.

Registered as ``"orienteer"`` by :func:`planners.register`, as a one-shot planner and as a
unified-planning *replanner* (:class:`~unified_planning.engines.mixins.ReplannerMixin`: ground once,
then update the initial state and solve again, the loop of an online mission). It takes numeric
problems whose metric is a final value to maximise, such as ``domain/uav-coverage.pddl``, and knows
nothing of UAVs. On the grounded task (:mod:`planners.grounding`) it finds, by analysis alone:

1. **A token.** A predicate of which the initial state holds exactly one fact and that every action
   keeps at one (deletes one it requires when it adds one): ``(at ?p)``. Its facts are *places*.
2. **Moves and events.** A *move* changes the token (from one place to another) and nothing but
   resources; an *event* requires a place and leaves it, and either raises the metric or adds a goal
   fact (a hard goal). Everything else is ignored.
3. **A resource and its bound.** The variable every move increases by a constant, and the variable
   its conditions compare it against (``(<= (+ (flown) ...) (budget))``): the bound on the route's
   total. Costs between places are the cheapest chains of moves (Dijkstra over the move graph), so
   a user's domain that links only some places, or forbids some, is routed around.
4. **Rewards that depend on the state.** An event's reward is its change of the metric, a linear
   expression of the state (``(* (share ?p ?q) (uncertainty ?q))``); its other effects change that
   state (an observation removes uncertainty its neighbours would otherwise collect). The search
   evaluates every reward in the state after the events already chosen, so events that overlap do
   not count the same value twice.

The search is orienteering by insertion (Tsiligirides 1984; Vansteenwegen et al. 2011): hard goals
first at their cheapest place, then repeatedly the event of highest reward per unit of added
resource (the event's own cost plus its cheapest detour) while the route stays within the bound;
then 2-opt (asymmetric costs allowed) and insertion again into what it freed. Then
:data:`RUIN_ROUNDS` rounds of ruin and recreate (Schrimpf et al. 2000; Shaw 1998's related removal):
the events nearest a random one of the route are removed, the route is rebuilt by the same
insertion, and kept if it collects more. Where rewards overlap, insertion by ratio crowds events
near the start (each one is the best next step); the rounds trade those for events that spread
the route, which is what a budget shared by overlapping rewards wants. Then a local search polishes
the best route (:meth:`Route._polish`): or-opt (Or 1976: segments of one to three events moved,
forwards or reversed) and 2-opt, refilled by insertion; then exchanges of an event of the route
for a free one, or its removal, by estimated gain, each kept only if the route collects more.

On small episodes (at most :data:`planners.exact.EXACT_MAX` candidate events whose value does not
depend on their order) the engine also solves the problem exactly (:mod:`planners.exact`: every
subset valued, every subset routed by Held and Karp's recursion) and returns the better of the two
routes. The route is expanded into moves and events and replayed in exact arithmetic
(:func:`planners.task.check_plan`) before it is returned: the exact route is kept only if it
replays, and events are dropped from the end of the heuristic one until it replays, so every plan
returned is valid. The status is ``SOLVED_SATISFICING`` (optimal on small episodes only).

Examples
--------
>>> import planners  # doctest: +SKIP
>>> from unified_planning.shortcuts import OneshotPlanner  # doctest: +SKIP
>>> with OneshotPlanner(name="orienteer") as planner:  # doctest: +SKIP
...     result = planner.solve(problem, timeout=5.0)
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from dataclasses import field as dc_field
from typing import IO, Any

import numpy as np
import unified_planning as up
from numba import njit
from unified_planning.engines import Credits, Engine, PlanGenerationResult
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.mixins import OneshotPlannerMixin, ReplannerMixin
from unified_planning.engines.results import LogLevel, LogMessage
from unified_planning.model import ProblemKind
from unified_planning.plans import ActionInstance, SequentialPlan

from planners.grounding import SHARED, GroundedDomain, GroundingError
from planners.task import Action, Task, check_plan

CREDITS = Credits(
    name="orienteer",
    author="uavmap",
    contact="uavmap maintainers",
    website="https://github.com/",
    license="MIT",
    short_description="Route planning for collected-reward metrics: insertion by reward per resource, 2-opt.",
    long_description="Finds places, moves, events and a budgeted resource in the grounded task, and "
                     "builds a route of events by insertion with state-dependent rewards, every plan "
                     "replayed exactly.",
)

MIN_REWARD = 1e-9
"""Events worth no more than this are never inserted."""

RUIN_ROUNDS = 60
"""Rounds of ruin and recreate after the first route (:meth:`Route._ruin_recreate`)."""

RUIN_SHARE = 0.15
"""Share of the route's events one round removes (times a uniform 0.5-1.5)."""

RUIN_SEED = 0
"""Seed of the rounds' random choices (the same problem always gets the same plan)."""

POLISH_ROUNDS = 30
"""Most exchanges :meth:`Route._polish` keeps (each one a route that collects more)."""

POLISH_TRIES = 40
"""Most moves :meth:`Route._polish` tries in all (a bound on its time)."""

SWAP_FREE = 64
"""The free events of largest reward :meth:`Route._polish` offers to exchanges."""

SWAP_TRIES = 4
"""Exchanges of each ranking :meth:`Route._polish` tries, by estimated gain, before it stops."""

LOSSES_EXACT = 16
"""Events of the route whose loss :meth:`Route._polish` values exactly (by replaying the route
without each), the cheapest per unit of budget first; the others' is what they collect where they
stand."""


def _kind() -> ProblemKind:
    """net-benefit's kind (numeric, a final value, increase/decrease effects), with conditional and
    quantified effects and undefined initial values (links not written have no distance)."""
    from planners.net_benefit import _kind as net_benefit_kind

    kind = net_benefit_kind()
    for e in ("CONDITIONAL_EFFECTS", "FORALL_EFFECTS"):
        kind.set_effects_kind(e)
    kind.set_initial_state("UNDEFINED_INITIAL_NUMERIC")
    return kind


class Unsupported(GroundingError):
    """The task has no structure this engine plans for (reported as ``UNSUPPORTED_PROBLEM``)."""


def _head(fact: str) -> str:
    return fact[1:].split(" ", 1)[0].rstrip(")")


@dataclass
class Route:
    """A task seen as places, moves between them, events at them, a resource and its bound.

    Built once per grounding (:meth:`of`); :meth:`plan` then works on any initial state of it.
    """

    task: Task
    places: list[int]
    """Fact ids of the token's facts; a place is an index into this list."""
    move_of: dict[tuple[int, int], int]
    """(from place, to place) -> cheapest move action."""
    dist: np.ndarray
    """``(P, P)`` cheapest chain of moves, resource units."""
    pred: np.ndarray
    """``(P, P)`` predecessor of the cheapest chains (``-9999``: none)."""
    events: list[int]
    """Action ids of the events."""
    event_place: np.ndarray
    event_cost: np.ndarray
    resource: int
    bound: int | None
    """The variable the resource is compared against (``None``: no bound found)."""
    gain: Any
    """``(E, V)`` sparse: an event's metric gain is ``gain @ x + gain0``."""
    gain0: np.ndarray
    touches: Any
    """``(V, E)`` sparse pattern: which events' gains read each variable."""
    collected: float | None = None
    """The metric the last plan collects (floating point; the plan itself was replayed exactly)."""
    timed_out: bool = False
    """Whether the last search stopped at its time limit."""
    improve: bool = True
    """Whether the first route is improved by ruin and recreate."""
    polish: bool = True
    """Whether the route is then polished by local search (:meth:`_polish`)."""
    exact: bool = True
    """Whether episodes of at most :data:`planners.exact.EXACT_MAX` candidates are also solved
    exactly (:meth:`_exact`; the better of the two routes is returned)."""
    _flat_cache: _Flat | None = None
    _relevant: set[int] | None = None
    _filtered: dict[int, Action] = dc_field(default_factory=dict)

    @classmethod
    def of(cls, task: Task) -> Route:
        """Analyse ``task`` (steps 1-3 of the module doc).

        Raises
        ------
        Unsupported
            When the task has no final-value metric, no token, no moves, or a move whose cost depends
            on the state.
        """
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import dijkstra

        if task.metric != "final-value" or task.metric_expr is None:
            raise Unsupported("orienteer plans for a final-value metric (maximise what a route collects)")
        token = _token(task)
        places = [i for i, f in enumerate(task.facts) if _head(f) == token]
        index = {f: k for k, f in enumerate(places)}
        pmask = sum(1 << f for f in places)
        metric_vars = set(task.metric_expr.coefs)
        moves: dict[tuple[int, int], tuple[float, int]] = {}
        events: list[int] = []
        resource: int | None = None
        changed = {e.var for a in task.actions for e in a.numeric_eff}
        changed |= {e.var for a in task.actions for c in a.conditional for e in c.numeric_eff}

        def fixed(e: Any) -> float | None:
            """An effect's amount when it reads no variable an action changes (its initial value)."""
            if e.kind == "assign" or set(e.expr.coefs) & changed:
                return None
            v = e.expr.evaluate(task.init_numeric)
            return None if v is None else float(v) * (1 if e.kind == "increase" else -1)

        for ai, a in enumerate(task.actions):
            adds, dels = a.add & pmask, a.delete & pmask
            touches_metric = any(e.var in metric_vars for e in a.numeric_eff)
            if adds and dels:
                if touches_metric or a.conditional:
                    continue
                consts = [(e.var, fixed(e)) for e in a.numeric_eff]
                if not consts or any(c is None for _, c in consts):
                    continue
                var, amount = consts[0]
                cost = float(amount or 0.0)
                resource = var if resource is None else resource
                if var != resource or cost < 0:
                    continue
                key = (index[dels.bit_length() - 1], index[adds.bit_length() - 1])
                if key not in moves or float(cost) < moves[key][0]:
                    moves[key] = (float(cost), ai)
            elif not adds and not dels and a.pre & pmask:
                if touches_metric or a.add & task.goal:
                    events.append(ai)
        if resource is None or not moves:
            raise Unsupported(f"orienteer found no moves of the token ({token} ...) that spend a resource")
        n = len(places)
        rows = [k[0] for k in moves]
        cols = [k[1] for k in moves]
        vals = [max(v[0], 1e-12) for v in moves.values()]
        graph = csr_matrix((vals, (rows, cols)), shape=(n, n))
        dist, pred = dijkstra(graph, directed=True, return_predecessors=True)
        eplace = np.array([index[(task.actions[e].pre & pmask).bit_length() - 1] for e in events],
                          dtype=np.int64)
        ecost = np.array([sum(fixed(x) or 0.0 for x in task.actions[e].numeric_eff if x.var == resource)
                          for e in events], dtype=float)
        gain, gain0 = _gains(task, events)
        touches = (gain.T != 0).tocsr()
        return cls(task, places, {k: v[1] for k, v in moves.items()}, dist, pred, events, eplace, ecost,
                   resource, _bound(task, resource, [v[1] for v in moves.values()]), gain, gain0, touches)

    # ------------------------------------------------------------------ the search
    def plan(self, task: Task, deadline: float, log: list[str]) -> list[int]:
        """A valid plan of ``task`` (this route's grounding with its own initial state)."""
        x = np.array([np.nan if v is None else float(v) for v in task.init_numeric])
        start = self._place(task.init)
        goal_places = [k for k, f in enumerate(self.places) if task.goal >> f & 1]
        end = goal_places[0] if goal_places else None
        limit = np.inf
        if self.bound is not None:
            limit = float(x[self.bound] - x[self.resource])
        pmask = sum(1 << f for f in self.places)
        done = np.array([not self._applicable(task, e, pmask) for e in self.events], dtype=bool)
        order = self._insert(task, x, start, end, limit, done, deadline, log)
        exact = self._exact(task, x, start, end, limit, done, log) if self.exact else None
        if exact is not None and self._collected(task, exact) >= self._collected(task, order):
            plan = self._expand(start, end, exact)
            ok, why = self.check(task, plan)
            if ok:
                self.collected = self._collected(task, exact)
                return plan
            log.append(f"the exact route failed its exact replay ({why}); the heuristic one is kept")
        plan = self._expand(start, end, order)
        while True:
            ok, why = self.check(task, plan)
            if ok or not order:
                if not ok:
                    log.append(f"no route replays: {why}")
                    return []
                self.collected = self._collected(task, order)
                return plan
            log.append(f"route of {len(order)} events failed its exact replay ({why}); dropping the last")
            order = order[:-1]
            plan = self._expand(start, end, order)

    def _exact(self, task: Task, x: np.ndarray, start: int, end: int | None, limit: float,
               done: np.ndarray, log: list[str]) -> list[int] | None:
        """The best route by :func:`planners.exact.best_subset` (events in route order), or ``None``
        when the candidates are more than :data:`~planners.exact.EXACT_MAX` or their value depends
        on their order.

        The candidates are the events insertion could take: applicable, reachable, whose route
        alone (start, event, end) fits the bound, and worth more than :data:`MIN_REWARD` now or
        reading a variable another candidate changes; hard goals always.
        """
        from planners.exact import EXACT_MAX, best_subset, subset_values

        d, place, cost = self.dist, self.event_place, self.event_cost
        closed = end is not None
        back = d[place, end] if closed else np.zeros(len(place))
        x0 = np.nan_to_num(x)
        reward = np.asarray(self.gain @ x0 + self.gain0, dtype=float)
        avail = ~done & np.isfinite(d[start, place]) & np.isfinite(back)
        alone = avail & (d[start, place] + cost + back <= limit + 1e-9)
        goals = np.array([bool(self.task.actions[e].add & task.goal & ~task.init) for e in self.events])
        cand = alone & (reward > MIN_REWARD) | avail & goals
        if cand.sum() > EXACT_MAX:
            return None
        f = self._flat()
        writes = np.unique(np.concatenate([f.tv[f.ptr[i]:f.ptr[i + 1]] for i in np.flatnonzero(cand)]
                                          + [np.zeros(0, dtype=np.int64)]))
        raised = np.asarray(self.touches[writes].sum(axis=0)).ravel() > 0 if len(writes) else False
        cand |= alone & raised
        idx = np.flatnonzero(cand)
        if not len(idx) or len(idx) > EXACT_MAX or not self._order_free(idx):
            return None
        p = place[idx]
        first = d[start, p] + cost[idx]
        legs = d[np.ix_(p, p)] + cost[idx][None, :]
        empty = float(d[start, end]) if closed else 0.0
        required = sum(1 << j for j, i in enumerate(idx) if goals[i])
        values = subset_values(idx.astype(np.int64), x0.copy(), f.gptr, f.gidx, f.gval, f.gain0, f.ptr,
                               f.tv, f.sign, f.cptr, f.cvar, f.cval, f.const)
        best = best_subset(first, legs, back[idx], empty, limit, required, values)
        if best is None:
            return None
        order, value, total = best
        log.append(f"exact over {len(idx)} candidates: {len(order)} events, collected {value:.6g}, "
                   f"cost {total:.6g} of {limit:.6g}")
        return [self.events[int(idx[j])] for j in order]

    def _order_free(self, idx: np.ndarray) -> bool:
        """Whether the events ``idx`` collect the same whatever their order: every two commute
        (:func:`planners.exact.facts_commute`, :func:`planners.exact.commute`)."""
        from planners.exact import commute, facts_commute

        acts = [self.task.actions[self.events[i]] for i in idx.tolist()]
        if not all(facts_commute(a, b) for k, a in enumerate(acts) for b in acts[k + 1:]):
            return False
        f = self._flat()
        return bool(commute(idx, len(self.task.numeric_names), f.ptr, f.tv, f.sign, f.cptr, f.cvar,
                            f.cval, f.const).all())

    def check(self, task: Task, plan: list[int]) -> tuple[bool, str]:
        """:func:`planners.task.check_plan` on the variables that decide validity.

        A variable no condition, invariant or goal reads, directly or through the effects on the
        variables they read (here the uncertainties and the metric), cannot make a plan invalid:
        its effects are left out of the exact replay, whose fractions would otherwise grow with
        every multiplicative update.
        """
        if self._relevant is None:
            self._relevant = _relevant_vars(self.task)
        keep = self._relevant
        view = _Actions(self.task.actions, keep, self._filtered)
        import dataclasses

        return check_plan(dataclasses.replace(task, actions=view), plan)  # type: ignore[arg-type]

    def _collected(self, task: Task, order: list[int]) -> float:
        """What the events of ``order`` collect, in that order, from ``task``'s initial values."""
        x = np.nan_to_num(np.array([np.nan if v is None else float(v) for v in task.init_numeric]))
        where = {e: i for i, e in enumerate(self.events)}
        total = 0.0
        for e in order:
            i = where[e]
            total += self._reward_of(i, x)
            self._apply(i, x)
        return total

    def _applicable(self, task: Task, e: int, pmask: int) -> bool:
        """Whether event ``e``'s fact preconditions other than its place hold initially (an event
        already done, such as an observation of a plot ``(observed p)``, does not)."""
        a = self.task.actions[e]
        pre = a.pre & ~pmask
        return task.init & pre == pre and not a.neg_pre & task.init

    def _place(self, facts: int) -> int:
        for k, f in enumerate(self.places):
            if facts >> f & 1:
                return k
        raise Unsupported("the initial state holds no place")

    # the state-dependent rewards
    def _flat(self) -> _Flat:
        """The events' numeric effects and gains as flat arrays for the compiled kernels."""
        if self._flat_cache is None:
            self._flat_cache = _Flat.of(self.task, self.events, self.gain, self.gain0)
        return self._flat_cache

    def _apply(self, i: int, x: np.ndarray) -> np.ndarray:
        """Apply event ``i``'s numeric effects to ``x`` (right-hand sides read before); the targets."""
        f = self._flat()
        n = _apply_kernel(i, x, f.ptr, f.tv, f.sign, f.cptr, f.cvar, f.cval, f.const, f.vars, f.delta)
        return f.vars[:n].copy()

    def _reward_of(self, i: int, x: np.ndarray) -> float:
        g = self.gain
        a, b = g.indptr[i], g.indptr[i + 1]
        return float(g.data[a:b] @ x[g.indices[a:b]]) + float(self.gain0[i])

    def _choose(self, i: int, x: np.ndarray, reward: np.ndarray) -> None:
        """Take event ``i`` as done: apply its effects to ``x`` and re-value the events they touch."""
        f = self._flat()
        _choose_kernel(i, x, reward, f.ptr, f.tv, f.sign, f.cptr, f.cvar, f.cval, f.const, f.vars, f.delta,
                       f.rptr, f.rev, f.rval)
        reward[i] = 0.0

    # insertion
    def _insert(self, task: Task, x: np.ndarray, start: int, end: int | None, limit: float,
                done: np.ndarray, deadline: float, log: list[str]) -> list[int]:
        """Event indices in route order (the search of the module doc)."""
        d = self.dist
        closed = end is not None
        tour = _Tour(d, self.event_place, start, start if end is None else end, closed)
        if closed and not np.isfinite(d[start, end]):
            log.append("the goal place is not reachable")
            return []
        x = np.nan_to_num(x)
        reward = np.asarray(self.gain @ x + self.gain0, dtype=float)
        avail = ~done & np.isfinite(d[start, self.event_place])
        for i in [i for i, e in enumerate(self.events)
                  if avail[i] and self.task.actions[e].add & task.goal & ~task.init]:
            tour.insert(i, float(self.event_cost[i]))  # hard goals first, at their cheapest place
            avail[i] = False
            self._choose(i, x, reward)
        if tour.total > limit + 1e-9:
            log.append(f"hard goals need {tour.total:g}, more than the {limit:g} the bound allows")
        base = (x.copy(), avail.copy(), tour.events())
        self._build(tour, x, reward, avail, limit, deadline)
        if self.improve and time.perf_counter() < deadline:
            tour = self._ruin_recreate(tour, base, start, end, limit, deadline, log)
        if self.polish and time.perf_counter() < deadline:
            tour = self._polish(tour, base, start, end, limit, deadline, log)
        self.timed_out = time.perf_counter() >= deadline
        log.append(f"route: {len(tour.events())} events, cost {tour.total:.6g} of {limit:.6g}"
                   + (" (time limit reached)" if self.timed_out else ""))
        return [self.events[i] for i in tour.events()]

    def _build(self, tour: _Tour, x: np.ndarray, reward: np.ndarray, avail: np.ndarray, limit: float,
               deadline: float) -> None:
        """Insertion, 2-opt and insertion again into what it freed (at most three rounds)."""
        for rnd in range(3):
            added = self._greedy(tour, x, reward, avail, limit, deadline)
            if not added or rnd == 2 or time.perf_counter() >= deadline:
                break
            if not tour.two_opt():
                break

    def _value(self, x0: np.ndarray, order: list[int], skip: set[int], inplace: bool = False) -> float:
        """What the events ``order`` (indices into :attr:`events`) but ``skip`` (already in ``x0``)
        collect from the state ``x0`` (left there, their effects applied, when ``inplace``)."""
        f = self._flat()
        seq = np.array([i for i in order if i not in skip], dtype=np.int64)
        x = x0 if inplace else x0.copy()
        return float(_value_kernel(seq, x, f.gptr, f.gidx, f.gval, f.gain0, f.ptr, f.tv, f.sign, f.cptr,
                                   f.cvar, f.cval, f.const, f.vars, f.delta))

    def _ruin_recreate(self, tour: _Tour, base: tuple[np.ndarray, np.ndarray, list[int]], start: int,
                       end: int | None, limit: float, deadline: float, log: list[str]) -> _Tour:
        """Large-neighbourhood search on the route: remove the events nearest a random one of it,
        rebuild by insertion (the removed ones allowed back only once the others are in), keep the
        route if it collects more (Shaw 1998's related removal; Schrimpf et al. 2000's ruin and
        recreate). A fixed number of rounds from a fixed seed, so the answer does not depend on the
        machine's speed; the deadline only cuts it short."""
        x0, avail0, fixed = base
        keep_fixed = set(fixed)
        best = tour.events()
        best_val = self._value(x0, best, keep_fixed)
        rng = np.random.default_rng(RUIN_SEED)
        d, place = self.dist, self.event_place
        rounds = 0
        while rounds < RUIN_ROUNDS:
            if time.perf_counter() >= deadline:
                break
            rounds += 1
            free = [i for i in best if i not in keep_fixed]
            if len(free) < 2:
                break
            centre = place[free[int(rng.integers(len(free)))]]
            k = max(2, int(np.ceil(RUIN_SHARE * len(free) * rng.uniform(0.5, 1.5))))
            near = d[centre, place[free]] + d[place[free], centre]
            removed = {free[j] for j in np.argsort(near, kind="stable")[:k]}
            kept = [i for i in best if i not in removed]
            t = _Tour.following(d, place, start, start if end is None else end, end is not None, kept,
                                self.event_cost)
            x = x0.copy()
            self._value(x, kept, keep_fixed, inplace=True)
            reward = np.asarray(self.gain @ x + self.gain0, dtype=float)
            avail = avail0.copy()
            avail[kept] = False
            blocked = np.zeros(len(avail), dtype=bool)
            blocked[list(removed)] = True
            self._build(t, x, reward, avail & ~blocked, limit, deadline)
            avail &= ~np.isin(np.arange(len(avail)), t.events())
            self._build(t, x, reward, avail, limit, deadline)
            order = t.events()
            val = self._value(x0, order, keep_fixed)
            if val > best_val * (1 + 1e-9) + 1e-12 and t.total <= limit + 1e-9:
                best, best_val, tour = order, val, t
        log.append(f"ruin and recreate: {rounds} rounds, collected {best_val:.6g}")
        return tour

    def _polish(self, tour: _Tour, base: tuple[np.ndarray, np.ndarray, list[int]], start: int,
                end: int | None, limit: float, deadline: float, log: list[str]) -> _Tour:
        """Local search on the best route: shorten it (2-opt, then moving segments of one to three
        events) and fill what that frees by insertion; then exchange an event of the route for a
        free one worth more than the route loses without it, wherever that fits (the cheapest edge
        for it), shortening and filling again. Each exchange is tried in order of its estimated
        gain and kept only if the route then collects more; at most :data:`POLISH_ROUNDS` are kept.
        """
        x0, avail0, fixed = base
        keep = set(fixed)
        d, place, cost = self.dist, self.event_place, self.event_cost
        closed = end is not None
        stop = start if end is None else end
        best = tour.events()
        best_val = self._value(x0, best, keep)
        f = self._flat()
        kept = tried = 0

        def rebuild(order: list[int]) -> tuple[_Tour, float]:
            t = _Tour.following(d, place, start, stop, closed, order, cost, refresh=False)
            t.two_opt()
            t.or_opt()
            x = x0.copy()
            self._value(x, t.events(), keep, inplace=True)
            reward = np.asarray(self.gain @ x + self.gain0, dtype=float)
            avail = avail0.copy()
            avail[t.events()] = False
            if self._greedy(t, x, reward, avail, limit, deadline):
                t.two_opt()
                t.or_opt()
            return t, self._value(x0, t.events(), keep)

        t, val = rebuild(best)
        if val > best_val * (1 + 1e-9) + 1e-12 and t.total <= limit + 1e-9:
            tour, best, best_val = t, t.events(), val
        while kept < POLISH_ROUNDS and tried < POLISH_TRIES and time.perf_counter() < deadline:
            x = x0.copy()
            self._value(x, best, keep, inplace=True)
            reward = np.asarray(self.gain @ x + self.gain0, dtype=float)
            free = avail0.copy()
            free[best] = False
            free &= reward > MIN_REWARD
            u = np.flatnonzero(free)
            u = np.sort(u[np.argsort(-reward[u], kind="stable")[:SWAP_FREE]])
            if not len(u) or not best:
                break
            order = np.array(best, dtype=np.int64)
            movable = np.array([i not in keep for i in best], dtype=np.bool_)
            loss = np.full(len(best), np.inf)
            # what an event collects where it stands (its loss where rewards do not overlap); the
            # LOSSES_EXACT cheapest per unit of budget it takes are valued without it exactly
            flat_args = (f.gptr, f.gidx, f.gval, f.gain0, f.ptr, f.tv, f.sign, f.cptr, f.cvar, f.cval,
                         f.const, f.vars, f.delta)
            free_order = order[movable]
            loss[movable] = _marginals(free_order, x0.copy(), *flat_args)
            rp = np.concatenate([[start], place[order], [stop]]).astype(np.int64)
            legs = d[rp[:-1], rp[1:]]
            skip = d[rp[:-2], rp[2:]]
            if not closed:
                legs[-1] = skip[-1] = 0.0
            save = legs[:-1] + legs[1:] - skip + cost[order]
            pos = np.flatnonzero(movable)
            sub = np.argsort(loss[pos] / np.maximum(save[pos], 1e-12), kind="stable")[:LOSSES_EXACT]
            loss[pos[sub]] = best_val - _leave_one_out(free_order, sub.astype(np.int64), x0, *flat_args)
            # moves (event, first route event, how many, edge): exchanges of one free event for one
            # or two consecutive route events, by largest gain, then by largest gain counting the
            # budget they free at what the route collects per unit of it; then removals of an event
            # whose budget is worth more elsewhere
            rate = best_val / max(tour.total, 1e-12)
            moves: list[tuple[int, int, int, int]] = []
            for span in (1, 2):
                gain, edge, more = _swap_kernel(d, rp, closed, place[u], cost[u], reward[u], cost[order],
                                                loss, movable, tour.total, limit, span)
                for score in (gain.ravel(), (gain - more * rate).ravel()):
                    flat = np.flatnonzero(np.isfinite(score) & (score > MIN_REWARD))
                    for r in flat[np.argsort(-score[flat], kind="stable")][:SWAP_TRIES].tolist():
                        a, k = divmod(r, len(best))
                        if (int(u[a]), k, span, int(edge[a, k])) not in moves:
                            moves.append((int(u[a]), k, span, int(edge[a, k])))
            drop = save * rate - loss
            moves += [(-1, k, 1, -1) for k in np.argsort(-drop, kind="stable")[:SWAP_TRIES].tolist()
                      if drop[k] > MIN_REWARD]
            better = False
            for ev, k, span, at in moves[:POLISH_TRIES - tried]:
                tried += 1
                t, val = rebuild(_exchanged(best, k, ev if ev >= 0 else None, at, span))
                if val > best_val * (1 + 1e-9) + 1e-12 and t.total <= limit + 1e-9:
                    tour, best, best_val = t, t.events(), val
                    better = True
                    kept += 1
                    break
            if not better:
                break
        log.append(f"polish: {kept} exchanges kept of {tried} tried, collected {best_val:.6g}")
        return tour

    def _greedy(self, tour: _Tour, x: np.ndarray, reward: np.ndarray, avail: np.ndarray, limit: float,
                deadline: float) -> bool:
        """Insert events by reward per unit of added resource while they fit; ``True`` if any was."""
        tour.refresh()
        added = False
        while time.perf_counter() < deadline:
            extra = tour.best + self.event_cost
            fits = avail & (reward > MIN_REWARD) & (tour.total + extra <= limit + 1e-9)
            if not fits.any():
                break
            ratio = np.where(fits, reward / np.maximum(extra, 1e-12), -np.inf)
            i = int(np.argmax(ratio))
            tour.insert(i, float(self.event_cost[i]))
            avail[i] = False
            self._choose(i, x, reward)
            added = True
        return added

    def _expand(self, start: int, end: int | None, order: list[int]) -> list[int]:
        """The route as ground actions: the cheapest chain of moves to each event, the event, and home."""
        where = dict(zip(self.events, self.event_place.tolist()))
        plan: list[int] = []
        here = start
        for e in order:
            there = int(where[e])
            plan += self._chain(here, there)
            plan.append(e)
            here = there
        if end is not None:
            plan += self._chain(here, end)
        return plan

    def _chain(self, a: int, b: int) -> list[int]:
        if a == b:
            return []
        path = [b]
        while path[-1] != a:
            p = int(self.pred[a, path[-1]])
            if p < 0:
                raise Unsupported("no chain of moves between two places of the route")
            path.append(p)
        path.reverse()
        return [self.move_of[(u, v)] for u, v in zip(path[:-1], path[1:])]


def _exchanged(order: list[int], k: int, event: int | None, edge: int, span: int = 1) -> list[int]:
    """``order`` without its ``span`` events from the ``k``-th on and, unless ``event`` is
    ``None``, with ``event`` on ``edge`` of the route (:func:`_swap_kernel`'s numbering: between
    route nodes ``edge`` and ``edge + 1``, node 0 the start; ``-1``: where the removed events were).

    Examples
    --------
    >>> _exchanged([5, 6, 7], 1, 9, -1), _exchanged([5, 6, 7], 1, 9, 0), _exchanged([5, 6, 7], 1, 9, 3)
    ([5, 9, 7], [9, 5, 7], [5, 7, 9])
    >>> _exchanged([5, 6, 7], 0, None, -1), _exchanged([5, 6, 7, 8], 1, 9, 4, span=2)
    ([6, 7], [5, 8, 9])
    """
    out = order[:k] + order[k + span:]
    if event is not None:
        out.insert(k if edge < 0 else (edge if edge < k else edge - span), event)
    return out


@dataclass
class _Flat:
    """Events' numeric effects (``ptr``: effects of event ``i``; targets, signs: +1 increase, -1
    decrease, 0 assign; right-hand sides as sparse rows ``cptr/cvar/cval`` plus ``const``) and gains
    (rows ``gptr/gidx/gval``, and by variable ``rptr/rev/rval``), for the compiled kernels."""

    ptr: np.ndarray
    tv: np.ndarray
    sign: np.ndarray
    cptr: np.ndarray
    cvar: np.ndarray
    cval: np.ndarray
    const: np.ndarray
    gptr: np.ndarray
    gidx: np.ndarray
    gval: np.ndarray
    gain0: np.ndarray
    rptr: np.ndarray
    rev: np.ndarray
    rval: np.ndarray
    vars: np.ndarray
    delta: np.ndarray

    @classmethod
    def of(cls, task: Task, events: list[int], gain: Any, gain0: np.ndarray) -> _Flat:
        ptr, tv, sign, cptr, cvar, cval, const = [0], [], [], [0], [], [], []
        for e in events:
            effs = task.actions[e].numeric_eff
            for x in effs:
                tv.append(x.var)
                sign.append(1.0 if x.kind == "increase" else -1.0 if x.kind == "decrease" else 0.0)
                for v, c in x.expr.coefs.items():
                    cvar.append(v)
                    cval.append(float(c))
                cptr.append(len(cvar))
                const.append(float(x.expr.const))
            ptr.append(len(tv))
        g = gain.tocsr()
        gt = g.T.tocsr()
        widest = max((ptr[k + 1] - ptr[k] for k in range(len(events))), default=0)
        i64, f64 = np.int64, np.float64
        return cls(np.array(ptr, i64), np.array(tv, i64), np.array(sign, f64), np.array(cptr, i64),
                   np.array(cvar, i64), np.array(cval, f64), np.array(const, f64),
                   g.indptr.astype(i64), g.indices.astype(i64), g.data.astype(f64),
                   np.asarray(gain0, f64), gt.indptr.astype(i64), gt.indices.astype(i64),
                   gt.data.astype(f64), np.zeros(widest, i64), np.zeros(widest, f64))


@njit(cache=True)
def _apply_kernel(i, x, ptr, tv, sign, cptr, cvar, cval, const, out_vars, out_delta):  # pragma: no cover
    """Event ``i``'s effects on ``x`` (every right-hand side read first, assignments before
    increases); the changed variables and their changes in ``out_*``, their count returned."""
    a, b = ptr[i], ptr[i + 1]
    vals = np.empty(b - a)
    for r in range(a, b):
        v = const[r]
        for c in range(cptr[r], cptr[r + 1]):
            v += cval[c] * x[cvar[c]]
        vals[r - a] = v
    n = 0
    for phase in range(2):
        for r in range(a, b):
            if (sign[r] == 0.0) != (phase == 0):
                continue
            t = tv[r]
            old = x[t]
            x[t] = vals[r - a] if phase == 0 else old + sign[r] * vals[r - a]
            out_vars[n] = t
            out_delta[n] = x[t] - old
            n += 1
    return n


@njit(cache=True)
def _choose_kernel(i, x, reward, ptr, tv, sign, cptr, cvar, cval, const, out_vars, out_delta,
                   rptr, rev, rval):  # pragma: no cover - compiled
    """:func:`_apply_kernel`, then every reward that reads a changed variable brought up to date."""
    n = _apply_kernel(i, x, ptr, tv, sign, cptr, cvar, cval, const, out_vars, out_delta)
    for k in range(n):
        t = out_vars[k]
        dt = out_delta[k]
        if dt != 0.0:
            for j in range(rptr[t], rptr[t + 1]):
                reward[rev[j]] += rval[j] * dt


@njit(cache=True)
def _value_kernel(order, x, gptr, gidx, gval, gain0, ptr, tv, sign, cptr, cvar, cval, const,
                  out_vars, out_delta):  # pragma: no cover - compiled
    """What the events ``order`` collect from ``x`` (changed in place), each valued in the state the
    ones before left."""
    total = 0.0
    for i in order:
        r = gain0[i]
        for j in range(gptr[i], gptr[i + 1]):
            r += gval[j] * x[gidx[j]]
        total += r
        _apply_kernel(i, x, ptr, tv, sign, cptr, cvar, cval, const, out_vars, out_delta)
    return total


class _Tour:
    """A route of events over places as a linked list, with every free event's cheapest insertion.

    Node 0 is the start, node 1 the end (the goal place; for an open route a free end: the leg into
    it costs nothing). ``best[i]``/``after[i]``: event ``i``'s cheapest detour and the node it
    would follow. Nodes live in arrays sized for every event, so the compiled scans
    (:func:`_scan_kernel`) walk them directly.
    """

    def __init__(self, d: np.ndarray, place: np.ndarray, start: int, end: int, closed: bool) -> None:
        self.d, self.place, self.closed = d, place, closed
        cap = len(place) + 2
        self.loc = np.zeros(cap, dtype=np.int64)
        self.nxt = np.full(cap, -1, dtype=np.int64)
        self.ev = np.full(cap, -1, dtype=np.int64)
        self.loc[0], self.loc[1], self.nxt[0] = start, end, 1
        self.size = 2
        self.total = float(d[start, end]) if closed else 0.0
        """Legs and events' own costs."""
        self.spent = 0.0
        """The events' own costs."""
        self.best = np.full(len(place), np.inf)
        self.after = np.zeros(len(place), dtype=np.int64)

    @classmethod
    def following(cls, d: np.ndarray, place: np.ndarray, start: int, end: int, closed: bool,
                  order: list[int], cost: np.ndarray, refresh: bool = True) -> _Tour:
        """The route visiting the events ``order`` in that order (insertions then refreshed, unless
        not ``refresh``: the caller's next insertion refreshes them)."""
        t = cls(d, place, start, end, closed)
        last = 0
        for i in order:
            n = t.size
            t.loc[n], t.ev[n], t.nxt[n], t.nxt[last] = place[i], i, 1, n
            t.size += 1
            t.spent += float(cost[i])
            last = n
        nodes = [0] + list(range(2, t.size)) + [1]
        t.total = sum(t._leg(u, v) for u, v in zip(nodes[:-1], nodes[1:])) + t.spent
        if refresh:
            t.refresh()
        return t

    def _leg(self, a: int, b: int) -> float:
        return float(self.d[self.loc[a], self.loc[b]]) if (self.closed or b != 1) else 0.0

    def _scan(self, cand: np.ndarray) -> None:
        """``best``/``after`` of the events ``cand`` over every edge of the route."""
        _scan_kernel(self.d, self.loc, self.nxt, self.closed, self.place, cand, self.best, self.after)

    def refresh(self) -> None:
        """Every event's cheapest insertion over the whole route."""
        self._scan(np.arange(len(self.place), dtype=np.int64))

    def insert(self, i: int, cost: float) -> None:
        """Insert event ``i`` (its own cost ``cost``) at its cheapest place and bring every insertion
        up to date."""
        if not np.isfinite(self.best[i]):
            self.refresh()
        a = int(self.after[i])
        b = int(self.nxt[a])
        n = self.size
        self.loc[n], self.nxt[n], self.ev[n], self.nxt[a] = self.place[i], b, i, n
        self.size += 1
        self.total += self._leg(a, n) + self._leg(n, b) - self._leg(a, b) + cost
        self.spent += cost
        self.best[i] = np.inf
        _insert_kernel(self.d, self.loc, self.nxt, self.closed, self.place, a, n, b, self.best, self.after)
        self.best[i] = np.inf

    def events(self) -> list[int]:
        """The events in route order."""
        out = []
        a = int(self.nxt[0])
        while a != 1:
            out.append(int(self.ev[a]))
            a = int(self.nxt[a])
        return out

    def two_opt(self) -> bool:
        """Shorten the route by segment reversals; ``True`` if it changed (insertions then refreshed)."""
        return self._reorder(_two_opt_kernel)

    def or_opt(self) -> bool:
        """Shorten the route by moving segments of one to three events; ``True`` if it changed."""
        return self._reorder(_or_opt_kernel)

    def _reorder(self, kernel: Callable[[np.ndarray], np.ndarray]) -> bool:
        """Reorder the route by ``kernel`` (a permutation of the route's nodes shortening it, ends
        fixed, from the legs' costs); ``True`` if it changed."""
        order = [0]
        a = 0
        while a != 1:
            a = int(self.nxt[a])
            order.append(a)
        idx = self.loc[np.array(order, dtype=np.int64)]
        if len(idx) < 4:
            return False
        p = np.ascontiguousarray(self.d[np.ix_(idx, idx)])
        if not self.closed:
            p[:, -1] = 0.0
        perm = kernel(p)
        if np.array_equal(perm, np.arange(len(idx))):
            return False
        nodes = [order[k] for k in perm]
        for u, v in zip(nodes[:-1], nodes[1:]):
            self.nxt[u] = v
        self.nxt[nodes[-1]] = -1
        self.total = sum(self._leg(u, v) for u, v in zip(nodes[:-1], nodes[1:])) + self.spent
        return True


@njit(cache=True)
def _detour(d, loc, closed, place_c, a, b):  # pragma: no cover - compiled
    """The added cost of visiting ``place_c`` between nodes ``a`` and ``b`` (``b == 1`` of an open
    route: the free end, whose leg is not flown)."""
    if not closed and b == 1:
        return d[loc[a], place_c]
    return d[loc[a], place_c] + d[place_c, loc[b]] - d[loc[a], loc[b]]


@njit(cache=True)
def _scan_kernel(d, loc, nxt, closed, place, cand, best, after):  # pragma: no cover - compiled
    """Every event of ``cand``: its cheapest detour over the route's edges (the first edge of the
    route wins a tie)."""
    for k in range(cand.shape[0]):
        c = cand[k]
        pc = place[c]
        bv = np.inf
        bn = 0
        a = 0
        while a != 1:
            b = nxt[a]
            v = _detour(d, loc, closed, pc, a, b)
            if v < bv:
                bv = v
                bn = a
            a = b
        best[c] = bv
        after[c] = bn


@njit(cache=True)
def _insert_kernel(d, loc, nxt, closed, place, a, n, b, best, after):  # pragma: no cover - compiled
    """After node ``n`` went in between ``a`` and ``b``: the events whose cheapest edge was
    ``a -> b`` are scanned again, and the two new edges offered to every other."""
    m = place.shape[0]
    stale = np.empty(m, dtype=np.int64)
    ns = 0
    for c in range(m):
        if after[c] == a and np.isfinite(best[c]):
            stale[ns] = c
            ns += 1
    if ns:
        _scan_kernel(d, loc, nxt, closed, place, stale[:ns], best, after)
    for c in range(m):
        pc = place[c]
        v = _detour(d, loc, closed, pc, a, n)
        if v < best[c]:
            best[c] = v
            after[c] = a
        v = _detour(d, loc, closed, pc, n, b)
        if v < best[c]:
            best[c] = v
            after[c] = n


class _Actions:
    """``task.actions`` as the exact check sees it: numeric effects on irrelevant variables dropped."""

    def __init__(self, actions: list[Action], keep: set[int], cache: dict[int, Action]) -> None:
        self.actions, self.keep, self.cache = actions, keep, cache

    def __getitem__(self, i: int) -> Action:
        a = self.cache.get(i)
        if a is None:
            import dataclasses

            src = self.actions[i]
            a = self.cache[i] = dataclasses.replace(
                src, numeric_eff=[e for e in src.numeric_eff if e.var in self.keep])
        return a

    def __len__(self) -> int:
        return len(self.actions)


def _relevant_vars(task: Task) -> set[int]:
    """Variables that conditions, invariants and goals read, closed under the effects that set them."""
    conds = [c for a in task.actions for c in a.numeric_pre]
    conds += [c for a in task.actions for ce in a.conditional for c in ce.numeric_pre]
    conds += list(task.constraints) + list(task.goal_numeric)
    keep = {v for c in conds for v in c.expr.coefs}
    effects = [e for a in task.actions for e in a.numeric_eff]
    effects += [e for a in task.actions for ce in a.conditional for e in ce.numeric_eff]
    while True:
        more = {v for e in effects if e.var in keep for v in e.expr.coefs} - keep
        if not more:
            return keep
        keep |= more


def _token(task: Task) -> str:
    """The predicate kept at exactly one fact (see the module doc), the one with the most facts."""
    heads: dict[str, int] = {}
    for i, f in enumerate(task.facts):
        heads[_head(f)] = heads.get(_head(f), 0) | (1 << i)
    best: tuple[int, str] | None = None
    for h, mask in heads.items():
        if bin(task.init & mask).count("1") != 1:
            continue
        ok = True
        for a in task.actions:
            adds, dels = a.add & mask, a.delete & mask
            if bin(adds).count("1") != bin(dels).count("1") or bin(adds).count("1") > 1 or dels & ~a.pre \
                    or any(c.add & mask or c.delete & mask for c in a.conditional):
                ok = False
                break
        if ok and (best is None or bin(mask).count("1") > best[0]):
            best = (bin(mask).count("1"), h)
    if best is None or best[0] < 2:
        raise Unsupported("orienteer found no token predicate (one fact true at a time, like (at ?p))")
    return best[1]


def _gains(task: Task, events: list[int]) -> tuple[Any, np.ndarray]:
    """Each event's change of the maximised metric as a linear function of the state."""
    from scipy.sparse import csr_matrix

    assert task.metric_expr is not None
    w = {v: -float(c) for v, c in task.metric_expr.coefs.items()}  # metric is minimised: gain = -change
    rows: list[int] = []
    cols: list[int] = []
    vals: list[float] = []
    g0 = np.zeros(len(events))
    for r, e in enumerate(events):
        for eff in task.actions[e].numeric_eff:
            if eff.var not in w or eff.kind == "assign":
                continue
            sign = w[eff.var] * (1 if eff.kind == "increase" else -1)
            g0[r] += sign * float(eff.expr.const)
            for v, c in eff.expr.coefs.items():
                rows.append(r)
                cols.append(v)
                vals.append(sign * float(c))
    return csr_matrix((vals, (rows, cols)), shape=(len(events), len(task.numeric_names))), g0


def _bound(task: Task, resource: int, moves: list[int]) -> int | None:
    """The variable the moves' conditions bound the resource by (coefficient +1 against -1)."""
    for ai in moves:
        for c in task.actions[ai].numeric_pre:
            if c.op in ("<=", "<") and c.expr.coefs.get(resource) == 1:
                for v, k in c.expr.coefs.items():
                    if v != resource and k == -1:
                        return v
    return None


@njit(cache=True)
def _two_opt_kernel(p: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """A permutation of positions ``0..n-1`` (ends fixed) shortening the route whose leg costs are
    ``p[i, j]``, by segment reversals while one shortens it; ``p`` may be asymmetric.

    A segment's cost forwards and backwards comes from prefix sums over the current order (renewed
    after each reversal), so a pass is O(n^2) rather than O(n^3)."""
    n = p.shape[0]
    s = np.arange(n)
    fwd = np.zeros(n)
    bwd = np.zeros(n)
    _two_opt_sums(p, s, fwd, bwd, 0)
    improved = True
    rounds = 0
    while improved and rounds < 50:
        improved = False
        rounds += 1
        for i in range(1, n - 2):
            for j in range(i + 1, n - 1):
                before = p[s[i - 1], s[i]] + p[s[j], s[j + 1]] + (fwd[j] - fwd[i])
                after = p[s[i - 1], s[j]] + p[s[i], s[j + 1]] + (bwd[j] - bwd[i])
                if after < before - 1e-9:
                    a, b = i, j
                    while a < b:
                        t = s[a]
                        s[a] = s[b]
                        s[b] = t
                        a += 1
                        b -= 1
                    _two_opt_sums(p, s, fwd, bwd, i)
                    improved = True
    return s


@njit(cache=True)
def _or_opt_kernel(p: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """A permutation of positions ``0..n-1`` (ends fixed) shortening the route whose leg costs are
    ``p[i, j]``, by moving segments of one to three positions elsewhere, forwards or reversed
    (Or 1976), each to its best place, while one shortens it; ``p`` may be asymmetric."""
    n = p.shape[0]
    s = np.arange(n)
    tmp = np.empty(n, dtype=np.int64)
    improved = True
    passes = 0
    while improved and passes < 50:
        improved = False
        passes += 1
        for size in range(1, 4):
            i = 1
            while i + size <= n - 1:
                j = i + size - 1
                a, f, last, b = s[i - 1], s[i], s[j], s[j + 1]
                fwd = 0.0
                bwd = 0.0
                for k in range(i, j):
                    fwd += p[s[k], s[k + 1]]
                    bwd += p[s[k + 1], s[k]]
                out = p[a, f] + fwd + p[last, b] - p[a, b]
                best = -1e-9
                at = -1
                rev = False
                for k in range(n - 1):
                    if i - 1 <= k <= j:
                        continue
                    u, v = s[k], s[k + 1]
                    g = p[u, f] + fwd + p[last, v] - p[u, v] - out
                    if g < best:
                        best, at, rev = g, k, False
                    g = p[u, last] + bwd + p[f, v] - p[u, v] - out
                    if g < best:
                        best, at, rev = g, k, True
                if at < 0:
                    i += 1
                    continue
                m = 0
                for k in range(n):
                    if i <= k <= j:
                        continue
                    tmp[m] = s[k]
                    m += 1
                    if k == at:
                        for q in range(size):
                            tmp[m] = s[j - q] if rev else s[i + q]
                            m += 1
                s[:] = tmp
                improved = True
                i += 1
    return s


@njit(cache=True)
def _swap_kernel(d, rp, closed, pu, cu, ru, cv, lv, movable, total, limit, span):  # pragma: no cover
    """Every exchange of a free event ``u`` for ``span`` consecutive events of the route: its
    estimated gain (``u``'s reward ``ru`` less the route events' losses ``lv``; ``-inf`` when it
    does not fit ``limit``), the edge ``u`` goes into (``k``: between route nodes ``k`` and
    ``k + 1``; ``-1``: the edge that joins the removed events' neighbours) and the change of the
    route's cost; ``[a, k]`` for the events from the ``k``-th of the route on.

    ``rp`` holds the places of the route's nodes (start, events, end), ``cu``/``cv`` the events' own
    costs, ``movable`` which route events may go."""
    m = rp.shape[0] - 2
    nu = pu.shape[0]
    gain = np.full((nu, m), -np.inf)
    edge = np.full((nu, m), -1, dtype=np.int64)
    more = np.zeros((nu, m))
    width = span + 2
    top = np.empty(width)
    at = np.empty(width, dtype=np.int64)
    for a in range(nu):
        top[:] = np.inf
        at[:] = -1
        for k in range(m + 1):
            v = _leg_detour(d, rp[k], pu[a], rp[k + 1], k + 1 == m + 1, closed)
            for q in range(width):
                if v < top[q]:
                    for r in range(width - 1, q, -1):
                        top[r] = top[r - 1]
                        at[r] = at[r - 1]
                    top[q] = v
                    at[q] = k
                    break
        for k in range(1, m - span + 2):
            ok = True
            lost = 0.0
            own = 0.0
            inner = 0.0
            for q in range(k, k + span):
                ok = ok and movable[q - 1]
                lost += lv[q - 1]
                own += cv[q - 1]
                if q > k:
                    inner += d[rp[q - 1], rp[q]]
            if not ok:
                continue
            b = k + span  # the node after the removed ones
            last = b == m + 1
            save = (_leg(d, rp[k - 1], rp[k], False, closed) + inner + _leg(d, rp[b - 1], rp[b], last, closed)
                    - _leg(d, rp[k - 1], rp[b], last, closed) + own)
            best = _leg_detour(d, rp[k - 1], pu[a], rp[b], last, closed)
            where = -1
            for q in range(width):
                if at[q] >= 0 and (at[q] < k - 1 or at[q] > b - 1):
                    if top[q] < best:
                        best = top[q]
                        where = at[q]
                    break
            if total - save + best + cu[a] <= limit + 1e-9:
                gain[a, k - 1] = ru[a] - lost
                edge[a, k - 1] = where
                more[a, k - 1] = best + cu[a] - save
    return gain, edge, more


@njit(cache=True)
def _leg(d, a, b, to_end, closed):  # pragma: no cover - compiled
    """The cost of the leg from place ``a`` to place ``b`` (nothing into the free end of an open route)."""
    if to_end and not closed:
        return 0.0
    return d[a, b]


@njit(cache=True)
def _leg_detour(d, a, c, b, to_end, closed):  # pragma: no cover - compiled
    """The added cost of visiting place ``c`` on the leg from ``a`` to ``b``."""
    return d[a, c] + _leg(d, c, b, to_end, closed) - _leg(d, a, b, to_end, closed)


@njit(cache=True)
def _leave_one_out(order, which, x0, gptr, gidx, gval, gain0, ptr, tv, sign, cptr, cvar, cval, const,
                   out_vars, out_delta):  # pragma: no cover - compiled
    """What ``order`` collects from ``x0`` without its event at each position of ``which`` in turn."""
    n = order.shape[0]
    out = np.empty(which.shape[0])
    seq = np.empty(max(n - 1, 0), dtype=np.int64)
    for w in range(which.shape[0]):
        m = 0
        for q in range(n):
            if q != which[w]:
                seq[m] = order[q]
                m += 1
        x = x0.copy()
        out[w] = _value_kernel(seq, x, gptr, gidx, gval, gain0, ptr, tv, sign, cptr, cvar, cval, const,
                               out_vars, out_delta)
    return out


@njit(cache=True)
def _marginals(order, x, gptr, gidx, gval, gain0, ptr, tv, sign, cptr, cvar, cval, const, out_vars,
               out_delta):  # pragma: no cover - compiled
    """What each event of ``order`` collects where it stands (``x`` changed in place)."""
    out = np.empty(order.shape[0])
    for k in range(order.shape[0]):
        i = order[k]
        r = gain0[i]
        for j in range(gptr[i], gptr[i + 1]):
            r += gval[j] * x[gidx[j]]
        out[k] = r
        _apply_kernel(i, x, ptr, tv, sign, cptr, cvar, cval, const, out_vars, out_delta)
    return out


@njit(cache=True)
def _two_opt_sums(p, s, fwd, bwd, i):  # pragma: no cover - compiled
    """Prefix sums of the legs of order ``s`` from position ``i`` on: ``fwd[k]`` the cost of
    ``s[0] .. s[k]`` flown forwards, ``bwd[k]`` of the same legs flown backwards."""
    for k in range(max(i, 1), s.shape[0]):
        fwd[k] = fwd[k - 1] + p[s[k - 1], s[k]]
        bwd[k] = bwd[k - 1] + p[s[k], s[k - 1]]


_CACHE = SHARED
"""Groundings of problems (an episode that changes only the initial state is not re-grounded)."""


class OrienteerEngine(Engine, OneshotPlannerMixin, ReplannerMixin):
    """Route planning for collected-reward metrics, one-shot or as a replanner (see the module doc).

    Parameters
    ----------
    problem : unified_planning.model.Problem, optional
        The problem to replan (given by ``Replanner(problem, name="orienteer")``); none for a one-shot
        planner.
    """

    def __init__(self, problem: Any = None, error_on_failed_checks: bool = True, **options: Any) -> None:
        Engine.__init__(self)
        OneshotPlannerMixin.__init__(self)
        self._domain: GroundedDomain | None = None
        self._route: Route | None = None
        self._task: Task | None = None
        self._pending: list[tuple[Any, Any]] = []
        if problem is not None:
            ReplannerMixin.__init__(self, problem, error_on_failed_checks)
            try:  # a replanner grounds when it is made, so that no resolve spends its time limit on it
                self._domain = _CACHE.domain(self._problem)
            except GroundingError:
                self._domain = None  # reported by the first resolve

    @property
    def name(self) -> str:
        """Engine name."""
        return "orienteer"

    @staticmethod
    def supported_kind() -> ProblemKind:
        """Problem features this engine plans for."""
        return _kind()

    @staticmethod
    def supports(problem_kind: ProblemKind) -> bool:
        """Whether ``problem_kind`` is within :meth:`supported_kind`."""
        return problem_kind <= OrienteerEngine.supported_kind()

    @staticmethod
    def satisfies(optimality_guarantee: Any) -> bool:
        """No optimality guarantee."""
        return False

    @staticmethod
    def get_credits(**kwargs: Any) -> Credits:
        """Engine credits."""
        return CREDITS

    # ------------------------------------------------------------------ one-shot
    def _solve(self, problem: up.model.AbstractProblem,
               heuristic: Callable[[up.model.state.State], float | None] | None = None,
               timeout: float | None = None, output_stream: IO[str] | None = None) -> PlanGenerationResult:
        if self.skip_checks or not self.error_on_failed_checks:
            # unified-planning's solve() only warned (or did not check): say why in the result. When it
            # checks with errors on, it has already refused an unsupported kind, and the kind (a walk
            # of every initial value) is not computed twice.
            kind = problem.kind
            if not self.supports(kind):
                extra = sorted(f for f in kind.features if f not in _kind().features)
                return _result(Status.UNSUPPORTED_PROBLEM, f"not modelled by orienteer: {', '.join(extra)}")
        return self._plan(problem, lambda: _CACHE.domain(problem), timeout, output_stream)

    # ------------------------------------------------------------------ replanner
    def _resolve(self, timeout: float | None = None,
                 output_stream: IO[str] | None = None) -> PlanGenerationResult:
        def domain() -> GroundedDomain:
            if self._domain is None:
                self._domain = _CACHE.domain(self._problem)
            return self._domain
        return self._plan(self._problem, domain, timeout, output_stream)

    def _update_initial_value(self, fluent: Any, value: Any) -> None:
        from unified_planning.model import FNode

        if not (isinstance(fluent, FNode) and isinstance(value, FNode) and fluent.is_fluent_exp()
                and value.is_constant() and fluent.type.is_compatible(value.type)):
            self._problem.set_initial_value(fluent, value)  # UP's own checks (and message) for the rest
            self._task = None
            return
        # a ground fluent and a constant of its type, the checks done: set it as set_initial_value would
        self._problem._initial_value[fluent] = value
        self._pending.append((fluent, value))

    def _task_of(self, dom: GroundedDomain) -> Task:
        """The replanned problem's task: the last one with the updates applied since (a full pass over
        the initial values only when an update names a fact or variable the grounding lacks)."""
        task, pending, self._pending = self._task, self._pending, []
        if task is None or task.actions is not dom.actions:
            task = dom.episode(self._problem)
        else:
            task = _updated(task, dom, pending)
            if task is None:
                task = dom.episode(self._problem)
        self._task = task
        return task

    def _add_goal(self, goal: Any) -> None:
        self._problem.add_goal(goal)
        self._domain = None
        self._route = None

    def _remove_goal(self, goal: Any) -> None:
        goals = [g for g in self._problem.goals if g != goal]
        if len(goals) == len(self._problem.goals):
            raise up.exceptions.UPUsageError(f"goal {goal} is not in the problem")
        self._problem.clear_goals()
        for g in goals:
            self._problem.add_goal(g)
        self._domain = None
        self._route = None

    def _add_action(self, action: Any) -> None:
        self._problem.add_action(action)
        self._domain = None
        self._route = None

    def _remove_action(self, name: str) -> None:
        actions = [a for a in self._problem.actions if a.name != name]
        self._problem.clear_actions()
        for a in actions:
            self._problem.add_action(a)
        self._domain = None
        self._route = None

    # ------------------------------------------------------------------ both
    def _plan(self, problem: Any, domain: Callable[[], GroundedDomain], timeout: float | None,
              output_stream: IO[str] | None) -> PlanGenerationResult:
        start = time.perf_counter()
        deadline = start + (timeout if timeout is not None else 60.0)
        try:
            dom = domain()
            task = self._task_of(dom) if problem is getattr(self, "_problem", None) else dom.episode(problem)
            route = self._route if self._domain is dom else None
            if route is None:
                route = Route.of(task)
                if self._domain is dom:
                    self._route = route
        except GroundingError as err:
            return _result(Status.UNSUPPORTED_PROBLEM, str(err))
        except Exception as err:  # noqa: BLE001 - an engine reports, never raises
            return _result(Status.INTERNAL_ERROR, f"grounding: {err!r}")
        log: list[str] = []
        try:
            plan = route.plan(task, deadline, log)
        except GroundingError as err:
            return _result(Status.UNSUPPORTED_PROBLEM, str(err))
        except Exception as err:  # noqa: BLE001 - an engine reports, never raises
            return _result(Status.INTERNAL_ERROR, f"search: {err!r}")
        if not plan and route.timed_out:
            return PlanGenerationResult(Status.TIMEOUT, None, self.name,
                                        log_messages=[LogMessage(LogLevel.INFO, m) for m in log])
        if not plan:
            ok, _ = check_plan(task, [])
            if not ok:
                return PlanGenerationResult(Status.UNSOLVABLE_INCOMPLETELY, None, self.name,
                                            log_messages=[LogMessage(LogLevel.INFO, m) for m in log])
        metrics = {"engine_internal_time": f"{time.perf_counter() - start:.6f}"}
        if route.collected is not None:
            metrics["metric"] = f"{route.collected:.9g}"
        if output_stream is not None:
            output_stream.write("\n".join(log) + "\n")
        objects = {o.name: o for o in problem.all_objects}
        steps = [ActionInstance(problem.action(task.actions[i].name),
                                tuple(objects[n] for n in task.actions[i].args)) for i in plan]
        return PlanGenerationResult(Status.SOLVED_SATISFICING, SequentialPlan(steps, problem.environment),
                                    self.name, metrics, [LogMessage(LogLevel.INFO, x) for x in log])


def _updated(task: Task, dom: GroundedDomain, pending: list[tuple[Any, Any]]) -> Task | None:
    """``task`` with the initial values of ``pending`` changed, or ``None`` when one is not a fact or
    variable of the grounding (a static one, say: the grounding itself would change)."""
    import dataclasses

    init = task.init
    values = list(task.init_numeric)
    for fexp, val in pending:
        key = (fexp.fluent().name, tuple(a.object().name for a in fexp.args))
        if fexp.fluent().name in dom.relations or fexp.fluent().name in dom.tables:
            return None
        if val.is_bool_constant():
            i = dom.fact_index.get(key)
            if i is None:
                continue  # a fact no action reads or changes
            init = init | (1 << i) if val.is_true() else init & ~(1 << i)
        else:
            v = dom.var_index.get(key)
            if v is None:
                return None  # read as a constant by the grounding
            values[v] = val.constant_value()
    return dataclasses.replace(task, init=init, init_numeric=values)


def _result(status: Status, message: str) -> PlanGenerationResult:
    return PlanGenerationResult(status, None, "orienteer", log_messages=[LogMessage(LogLevel.ERROR, message)])


__all__ = ["OrienteerEngine", "Route", "Unsupported"]
