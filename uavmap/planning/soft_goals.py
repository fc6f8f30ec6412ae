"""Soft goals compiled away: an episode of the coverage domain for engines without numeric fluents.

Fast Downward and SymK take classical STRIPS with integer action costs (``:action-costs``, a
``total-cost`` to minimise) and no other numbers, while a coverage episode
(``domain/uav-coverage.pddl``) maximises ``(collected)``, with multiplicative overlap through
``(share ?p ?q)``, under ``(flown) + (home-dist ?p) <= (budget)``. This module compiles one episode
into such a problem, hands it to the engine through unified-planning, maps the engine's plan back
to the episode's own actions and replays it on the episode's grounded task (every precondition of
the user's domain, the budget and the way home after every action, in exact arithmetic) before it
is returned; the mission then replays it once more (:func:`uavmap.pddl.coverage.replay`).

The compilation, step by step (docs/engines-mission.md has the same with its reasons):

1. **What the user's domain allows, and what it charges.** The episode is grounded
   (:mod:`planners.grounding`, shared with :class:`~uavmap.pddl.coverage.ActionCosts`): its ground
   ``goto`` and ``observe`` actions are what the domain allows (a no-fly plot has none), their
   increase of ``(flown)`` what each costs (a canopy plot's extra pass included). Any other action
   that changes a Boolean fact is refused in one line: the compilation does not know what it means.
2. **Candidates and their rewards (a modular lower bound of the metric).** Rewards must be
   additive for soft goals, the metric is not: two observations side by side remove the same
   uncertainty. The candidates are chosen greedily by the metric itself: repeatedly the ground
   ``observe`` that raises ``(collected)`` most, evaluated by the domain's own effects in the state
   after the observations already chosen, then its effects applied (Nemhauser et al. 1978). Its
   reward is that marginal gain. For a submodular metric the rewards of any subset of the
   candidates sum to at most what the subset really collects (the gain of each is measured against
   a superset of what precedes it), with equality for all of them: the compiled objective never
   promises more than the domain pays. Neighbours of a chosen plot get the small gain left, so the
   candidates are spread like a lattice where the belief is even. At most :data:`MAX_CANDIDATES`
   plots the budget can reach (there and home) are kept; the episode journals how many.
3. **Soft goals compiled to action costs** (Keyder & Geffner 2009, "Soft goals can be compiled
   away", JAIR 36). Each candidate ``p`` gets a hard goal ``(done p)``, reached by ``collect p``
   (cost 0, requires ``(observed p)``) or ``forgo p`` (cost its reward); both need ``(ended)``,
   which ``end`` adds and after which no goto or observe applies. A plan's cost is then the rewards
   it forgoes plus what it spends: minimising it maximises reward minus cost, exactly.
4. **Legs between places.** The places are the candidates, the UAV's plot, home and the field
   TOML's hard goals (``[pddl.goals]``, kept as hard goals); a ``goto a b`` of the compiled problem
   is the cheapest chain of the domain's ground gotos from ``a`` to ``b`` (Dijkstra), and the
   plan's goto is mapped back to that chain.
5. **The budget, by a Lagrangian weight.** Costs are integers: ``round(SCALE * reward)`` for a
   forgo, ``round(SCALE * weight * metres)`` for a goto or an observe. The weight (reward per metre)
   is searched: from the previous episode's weight (the first episode: :func:`first_weight`),
   multiplied by :data:`STEP` while the plan overspends, divided while it fits but leaves more than
   a tenth of the budget and some candidates unobserved, then bisected (geometric mean) between the
   largest weight that overspent and the smallest that fit: at most :data:`MAX_CALLS` engine calls
   within the episode's time limit. Every
   plan is replayed on the episode's grounded task; the one that fits and collects most (by the
   domain's own metric) is returned. A plan that overspends is never returned.

The classical domain and problem are unified-planning objects, written by its PDDL writer; with
``folder`` every episode's last compiled problem is kept (``NNNN-classical-domain.pddl``,
``NNNN-classical.pddl``) and ``uavmap plan`` re-plans it with the engine.

Examples
--------
>>> from uavmap.planning.soft_goals import compiled_kind_ok  # doctest: +SKIP
>>> compiled_kind_ok("fast-downward")  # doctest: +SKIP
[]
"""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from uavmap.errors import InputError

if TYPE_CHECKING:
    from unified_planning.model import Problem

__all__ = ["FIRST_WEIGHT", "MAX_CALLS", "MAX_CANDIDATES", "SCALE", "ClassicalEpisode",
           "SoftGoalPlanner", "SoftGoalCompiler", "compiled_kind_ok"]

SCALE = 1000
"""Integer cost units per unit of reward (uncertainty removed): a forgo costs ``round(SCALE * r)``."""

MAX_CANDIDATES = 150
"""Candidates (soft goals) per episode at most."""

AFFORD = 2.0
"""Candidates: at most this many times what the budget affords (an observation and one shortest goto
each), at least :data:`AFFORD_MIN`, at most :data:`MAX_CANDIDATES`."""

AFFORD_MIN = 8

NEIGHBOURS = 8
"""Legs of the compiled problem: from each candidate to its nearest places (and home; from the UAV's
plot to every place)."""

MAX_CALLS = 6
"""Engine calls (weights tried) per episode at most."""

FIRST_WEIGHT = 1.0
"""A factor on :func:`first_weight` (the tests make it overspend); later episodes start from the
weight of the previous plan."""

STEP = 2.0
"""The weight is multiplied or divided by this until a plan fits and one overspends, then bisected."""

GOOD_ENOUGH = 0.9
"""The search stops at a plan that fits and spends at least this share of the budget."""

SEARCH = {
    # lama-first plans with unit costs (cost_type=one): it would forgo every soft goal, the shortest
    # plan. Weighted A* (w=3, eager) on the cost-aware FF heuristic with preferred operators (costs
    # plus one, so zero-cost steps keep the search moving: with plain costs lazy greedy stalled on a
    # plateau of h = 0). On an M1 paper 2000 m episode of 150 candidates: w=3 found a plan of
    # 217,900 cost units in 0.3 s of search, greedy 230,200 in 0.3 s, w=1 172,500 in 0.5 s, but w=1
    # ran past 10 s on other episodes (low weights: cheap legs, dear forgos).
    "fast-downward": {"fast_downward_search_config":
                      "let(h,eval_modify_costs(ff(),cost_type=plusone),eager_wastar([h],preferred=[h],w=3))"},
}
"""Engine parameters for the compiled problem, by our engine name (the engine's preset otherwise)."""


def _one_line(text: str) -> str:
    return " ".join(str(text).split())[:300]


# ----------------------------------------------------------------------------- the classical domain

def _domain(env: Any) -> dict[str, Any]:
    """The classical domain's fluents and actions (unified-planning objects), built once per environment."""
    from unified_planning.model import Fluent
    from unified_planning.model import InstantaneousAction as Action

    tm = env.type_manager
    plot = tm.UserType("plot")
    f = {n: Fluent(n, tm.BoolType(), environment=env, **args) for n, args in (
        ("at", {"p": plot}), ("observed", {"p": plot}), ("done", {"p": plot}),
        ("leg", {"a": plot, "b": plot}), ("observable", {"p": plot}), ("soft", {"p": plot}),
        ("flying", {}), ("ended", {}))}
    for n, args in (("leg-cost", {"a": plot, "b": plot}), ("observe-cost", {"p": plot}),
                    ("forgo-cost", {"p": plot})):
        f[n] = Fluent(n, tm.IntType(), environment=env, **args)
    acts: dict[str, Any] = {}
    goto = Action("goto", a=plot, b=plot, _env=env)
    a, b = goto.parameters
    goto.add_precondition(f["flying"]())
    goto.add_precondition(f["at"](a))
    goto.add_precondition(f["leg"](a, b))
    goto.add_effect(f["at"](a), False)
    goto.add_effect(f["at"](b), True)
    acts["goto"] = goto
    obs = Action("observe", p=plot, _env=env)
    (p,) = obs.parameters
    obs.add_precondition(f["flying"]())
    obs.add_precondition(f["at"](p))
    obs.add_precondition(f["observable"](p))
    obs.add_effect(f["observed"](p), True)
    acts["observe"] = obs
    end = Action("end", _env=env)
    end.add_precondition(f["flying"]())
    end.add_effect(f["flying"](), False)
    end.add_effect(f["ended"](), True)
    acts["end"] = end
    for nm, cond in (("collect", "observed"), ("forgo", None)):
        act = Action(nm, p=plot, _env=env)
        (q,) = act.parameters
        act.add_precondition(f["ended"]())
        act.add_precondition(f["soft"](q))
        if cond:
            act.add_precondition(f[cond](q))
        act.add_effect(f["done"](q), True)
        acts[nm] = act
    return {"env": env, "plot": plot, "fluents": f, "actions": acts}


_DOMAINS: dict[int, dict[str, Any]] = {}


def classical_domain(env: Any = None) -> dict[str, Any]:
    """The classical domain of :func:`_domain` in ``env`` (unified-planning's default environment)."""
    if env is None:
        from uavmap.planning.engines import environment

        env = environment()
    d = _DOMAINS.get(id(env))
    if d is None:
        d = _DOMAINS[id(env)] = _domain(env)
    return d


def compiled_kind_ok(engine: str) -> list[str]:
    """Features of the compiled problem's kind that ``engine`` does not support (``[]``: it plans it)."""
    from uavmap.planning.engines import missing_features

    pb = _classical_problem(classical_domain(), ["p0", "p1"], "p0", "p0", {"p1": 1}, {("p0", "p1"): 1,
                            ("p1", "p0"): 1}, {"p1": 1}, set())
    return missing_features(engine, pb.kind)


def _classical_problem(d: dict[str, Any], places: list[str], start: str, home: str,
                       forgo: dict[str, int], legs: dict[tuple[str, str], int], observe: dict[str, int],
                       hard: set[str]) -> Problem:
    """The compiled problem: objects ``places``, integer costs, soft goals ``forgo``, hard goals ``hard``."""
    from unified_planning.model import Object, Problem
    from unified_planning.model.metrics import MinimizeActionCosts

    env = d["env"]
    f, acts = d["fluents"], d["actions"]
    pb = Problem("uav-coverage-classical", env)
    for fl in f.values():
        pb.add_fluent(fl, default_initial_value=False if fl.type.is_bool_type() else 0)
    for act in acts.values():
        pb.add_action(act)
    objs = {n: Object(n, d["plot"], env) for n in places}
    pb.add_objects(list(objs.values()))
    pb.set_initial_value(f["at"](objs[start]), True)
    pb.set_initial_value(f["flying"](), True)
    for (a, b), c in legs.items():
        pb.set_initial_value(f["leg"](objs[a], objs[b]), True)
        pb.set_initial_value(f["leg-cost"](objs[a], objs[b]), c)
    for p, c in observe.items():
        pb.set_initial_value(f["observable"](objs[p]), True)
        pb.set_initial_value(f["observe-cost"](objs[p]), c)
    for p, c in forgo.items():
        pb.set_initial_value(f["soft"](objs[p]), True)
        pb.set_initial_value(f["forgo-cost"](objs[p]), c)
        pb.add_goal(f["done"](objs[p]))
    for p in sorted(hard):
        pb.add_goal(f["observed"](objs[p]))
    pb.add_goal(f["at"](objs[home]))
    em = env.expression_manager
    ga, oa, fa = acts["goto"], acts["observe"], acts["forgo"]
    costs = {ga: f["leg-cost"](*ga.parameters), oa: f["observe-cost"](*oa.parameters),
             fa: f["forgo-cost"](*fa.parameters), acts["end"]: em.Int(0), acts["collect"]: em.Int(0)}
    pb.add_quality_metric(MinimizeActionCosts(costs, environment=env))
    return pb


# ----------------------------------------------------------------------------- one episode

@dataclass
class ClassicalEpisode:
    """One episode's compilation: its places, candidates, legs (metres and chains), and the task.

    Parameters
    ----------
    task : planners.task.Task
        The episode's grounded task (the user's domain).
    start, home : str
        The UAV's plot and the landing plot (object names).
    budget : float
        Metres left (the episode's ``(budget)``).
    rewards : dict of str to float
        Candidate -> its greedy marginal reward (step 2 of the module doc).
    hard : set of str
        Plots the episode's goal requires observed.
    legs_m : dict of (str, str) to float
        Metres of the cheapest chain of ground gotos between two places.
    chains : dict of (str, str) to list of str
        The plots of that chain after the first.
    observe_m : dict of str to float
        Metres each place's ground observe costs.
    """

    task: Any
    start: str
    home: str
    budget: float
    rewards: dict[str, float]
    hard: set[str]
    legs_m: dict[tuple[str, str], float]
    chains: dict[tuple[str, str], list[str]]
    observe_m: dict[str, float]
    considered: int = 0
    places: list[str] = field(default_factory=list)

    def problem(self, weight: float) -> Problem:
        """The classical problem at ``weight`` (reward per metre)."""
        k = SCALE * weight
        return _classical_problem(classical_domain(), self.places, self.start, self.home,
                                  {p: max(0, round(SCALE * r)) for p, r in self.rewards.items()},
                                  {ab: round(k * m) for ab, m in self.legs_m.items()},
                                  {p: round(k * m) for p, m in self.observe_m.items()}, self.hard)


class SoftGoalCompiler:
    """The compilation of a mission's coverage episodes (the grounding and the routes made once).

    Parameters
    ----------
    problem : unified_planning.model.Problem
        Any episode's problem of the mission (its static facts: links, costs, shares).
    memo : dict, optional
        The coverage generator's statics (:meth:`~uavmap.pddl.coverage.CoverageGenerator.up`), so
        the grounding is shared with :class:`~uavmap.pddl.coverage.ActionCosts`.
    max_candidates : int
        :data:`MAX_CANDIDATES`.
    """

    def __init__(self, problem: Problem, memo: dict[str, Any] | None = None,
                 max_candidates: int = MAX_CANDIDATES, resource: str = "flown",
                 neighbours: int = NEIGHBOURS) -> None:
        from uavmap.pddl.coverage import ActionCosts

        self.costs = ActionCosts(problem, resource, memo=memo)
        self.dom = self.costs.dom
        self.max_candidates = int(max_candidates)
        self.neighbours = int(neighbours)
        init = self.dom.episode(problem).init_numeric
        self.goto: dict[tuple[str, str], tuple[float, Any]] = {}
        self.observe: dict[str, tuple[float, Any]] = {}
        for act in self.dom.actions:
            if act.name == "goto":
                self.goto[(act.args[0], act.args[1])] = (self._cost(act, init), act)
            elif act.name == "observe":
                self.observe[act.args[0]] = (self._cost(act, init), act)
            elif act.add or act.delete or any(ce.add or ce.delete for ce in act.conditional):
                raise InputError(f"the soft-goal compilation knows the actions goto and observe; the "
                                 f"domain's action {act.name} changes facts", field="--planner")
        first: dict[str, float] = {}
        for (a, _), (c, _) in self.goto.items():
            first[a] = min(first.get(a, math.inf), c)
        self.step_m = float(np.median(list(first.values()))) if first else 0.0
        """The median shortest ground goto (a plot side on a grid)."""
        self.names = sorted({a for ab in self.goto for a in ab} | set(self.observe),
                            key=lambda s: (len(s), s))
        self.index = {n: i for i, n in enumerate(self.names)}
        self._routes: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self._effects: dict[int, list[tuple[int, float, float, np.ndarray, np.ndarray]]] = {}
        self.action_index = {(a.name, a.args): i for i, a in enumerate(self.dom.actions)}

    def _cost(self, act: Any, init: list[Any]) -> float:
        """What ``act`` adds to the resource, in the first episode's initial state."""
        var = self.costs.var
        total = 0.0
        for e in act.numeric_eff:
            if e.var == var and e.kind != "assign":
                v = e.expr.evaluate(init)
                total += float(v or 0) * (1 if e.kind == "increase" else -1)
        return total

    def routes(self, source: str) -> tuple[np.ndarray, np.ndarray]:
        """Metres of the cheapest chain of ground gotos from ``source`` to every plot, and predecessors."""
        hit = self._routes.get(source)
        if hit is None:
            from scipy.sparse import csr_matrix
            from scipy.sparse.csgraph import dijkstra

            if not hasattr(self, "_graph"):
                rows = [self.index[a] for a, _ in self.goto]
                cols = [self.index[b] for _, b in self.goto]
                w = [max(c, 1e-9) for c, _ in self.goto.values()]
                n = len(self.names)
                self._graph = csr_matrix((w, (rows, cols)), shape=(n, n))
            dist, pred = dijkstra(self._graph, indices=self.index[source], return_predecessors=True)
            hit = self._routes[source] = (dist, pred)
        return hit

    def chain(self, a: str, b: str) -> list[str]:
        """The plots of the cheapest chain from ``a`` to ``b``, after ``a``."""
        _, pred = self.routes(a)
        out: list[str] = []
        j = self.index[b]
        while j != self.index[a]:
            out.append(self.names[j])
            j = int(pred[j])
            if j < 0:
                raise ValueError(f"no chain of gotos from {a} to {b}")
        return out[::-1]

    # -- the episode ------------------------------------------------------------------------
    def episode(self, problem: Problem) -> ClassicalEpisode:
        """Compile the episode ``problem`` (steps 1, 2 and 4 of the module doc)."""
        task = self.dom.episode(problem)
        facts = [task.facts[i] for i in range(len(task.facts)) if task.init >> i & 1]
        at = [s[1:-1].split()[1] for s in facts if s.startswith("(at ")]
        if len(at) != 1:
            raise InputError("the soft-goal compilation needs the UAV at one plot", field="--planner")
        seen = {s[1:-1].split()[1] for s in facts if s.startswith("(observed ")}
        goals = [task.facts[i] for i in task.goal_facts]
        homes = [g[1:-1].split()[1] for g in goals if g.startswith("(at ")]
        hard = {g[1:-1].split()[1] for g in goals if g.startswith("(observed ")} - seen
        if len(homes) != 1 or len(homes) + len(hard) != len(goals):
            raise InputError("the soft-goal compilation knows the goals (at p) and (observed p)",
                             field="--planner")
        start, home = at[0], homes[0]
        budget = float(task.init_numeric[self.dom.var_index[("budget", ())]])
        spent = float(task.init_numeric[self.costs.var] or 0)
        budget -= spent
        d_start, _ = self.routes(start)
        d_home = self._to_home(home)
        rewards = self._candidates(task, start, seen, d_start, d_home, budget, hard)
        places = list(dict.fromkeys([start, home, *sorted(hard), *rewards]))
        legs_m: dict[tuple[str, str], float] = {}
        chains: dict[tuple[str, str], list[str]] = {}
        cols = np.array([self.index[b] for b in places])
        j_home = places.index(home)
        for a in places:
            dist, _ = self.routes(a)
            d = dist[cols]
            near = set(np.argsort(d)[: self.neighbours + 1].tolist()) if a not in (start, home) else \
                set(range(len(places)))
            near.add(j_home)  # home from every place
            for j in sorted(near):
                b = places[j]
                if a != b and math.isfinite(d[j]):
                    legs_m[(a, b)] = float(d[j])
                    chains[(a, b)] = self.chain(a, b)
        observe_m = {p: self.observe[p][0] for p in places if p in self.observe and p not in seen
                     and (p in rewards or p in hard)}
        ep = ClassicalEpisode(task, start, home, budget, rewards, hard, legs_m, chains, observe_m,
                              considered=len(self.observe) - len(seen), places=places)
        return ep

    def _to_home(self, home: str) -> np.ndarray:
        """Metres of the cheapest chain from every plot to ``home``."""
        key = "to:" + home
        hit = self._routes.get(key)
        if hit is None:
            from scipy.sparse.csgraph import dijkstra

            self.routes(home)  # builds the graph
            dist = dijkstra(self._graph.T.tocsr(), indices=self.index[home])
            hit = self._routes[key] = (dist, dist)
        return hit[0]

    def _candidates(self, task: Any, start: str, seen: set[str], d_start: np.ndarray, d_home: np.ndarray,
                    budget: float, hard: set[str]) -> dict[str, float]:
        """Greedy marginal gains of the metric (step 2), over the plots the budget reaches there and home.

        The domain's numeric effects are evaluated in floating point (the exact replay comes later):
        an effect ``v += c + sum(a_i x_i)`` is kept as arrays, so a gain costs a few dot products.
        """
        metric = task.metric_expr
        if metric is None:
            return {}
        values = np.array([np.nan if v is None else float(v) for v in task.init_numeric])
        mcoef = {v: -float(c) for v, c in metric.coefs.items()}  # the metric is minimised: negate

        def compiled(act: Any) -> list[tuple[int, float, float, np.ndarray, np.ndarray]]:
            hit = self._effects.get(id(act))
            if hit is not None:
                return hit
            out = self._effects[id(act)] = []
            for e in act.numeric_eff:
                if e.kind == "assign":
                    continue
                idx = np.fromiter(e.expr.coefs.keys(), dtype=np.int64, count=len(e.expr.coefs))
                co = np.fromiter((float(c) for c in e.expr.coefs.values()), dtype=float, count=len(idx))
                out.append((e.var, 1.0 if e.kind == "increase" else -1.0, float(e.expr.const), idx, co))
            return out

        def gain(effs: list[tuple[int, float, float, np.ndarray, np.ndarray]]) -> float:
            g = 0.0
            for var, sign, const, idx, co in effs:
                if var in mcoef:
                    g += mcoef[var] * sign * (const + float(co @ values[idx]))
            return 0.0 if math.isnan(g) else g

        def apply(effs: list[tuple[int, float, float, np.ndarray, np.ndarray]]) -> None:
            deltas = [(var, sign * (const + float(co @ values[idx]))) for var, sign, const, idx, co in effs]
            for var, dv in deltas:
                values[var] += dv

        effects: dict[str, Any] = {}
        heap: list[tuple[float, str]] = []
        for p, (c, act) in self.observe.items():
            if p in seen or p in hard:
                continue
            i = self.index[p]
            if d_start[i] + c + d_home[i] > budget + 1e-9:
                continue
            effects[p] = compiled(act)
        for p in sorted(hard):  # hard goals are observed whatever: their effects come first
            apply(compiled(self.observe[p][1]))
        for p, effs in effects.items():
            g = gain(effs)
            if g > 0:
                heap.append((-g, p))
        heapq.heapify(heap)
        # what the budget affords, twice over: an observation and a step to the next plot each
        per = float(np.median([self.observe[p][0] for p in effects])) + self.step_m if effects else 1.0
        cap = min(self.max_candidates, max(AFFORD_MIN, int(AFFORD * budget / max(per, 1e-9))))
        out: dict[str, float] = {}
        while heap and len(out) < cap:  # lazy greedy: gains only fall (submodular)
            _, p = heapq.heappop(heap)
            g = gain(effects[p])
            if heap and g < -heap[0][0] - 1e-12:
                if g > 0:
                    heapq.heappush(heap, (-g, p))
                continue
            if g <= 0:
                break
            out[p] = g
            apply(effects[p])
        return out

    # -- plans ------------------------------------------------------------------------------
    def back(self, ep: ClassicalEpisode, plan: Any) -> list[Any]:
        """The compiled plan as the episode's ground actions (a goto expanded to its chain)."""
        out: list[Any] = []
        for ai in plan.actions:
            nm = ai.action.name
            args = [str(x.object().name) for x in ai.actual_parameters]
            if nm == "goto":
                here = args[0]
                for q in ep.chains[(args[0], args[1])]:
                    out.append(self.goto[(here, q)][1])
                    here = q
            elif nm == "observe":
                out.append(self.observe[args[0]][1])
        return out

    def check(self, ep: ClassicalEpisode, acts: list[Any]) -> tuple[bool, str, float, float]:
        """Replay ground actions on the episode's task: ``(ok, why, metres, collected)``, exactly."""
        from planners.task import check_plan, plan_cost

        ids = [self.action_index[(a.name, a.args)] for a in acts]
        ok, why = check_plan(ep.task, ids)
        metres = sum(self._cost(a, ep.task.init_numeric) for a in acts)
        value = -float(plan_cost(ep.task, ids)) if ok else 0.0
        return ok, why, metres, value

    def plan(self, problem: Problem, acts: list[Any]) -> Any:
        """Ground actions as a unified-planning plan of ``problem`` (the episode's own actions)."""
        from unified_planning.plans import ActionInstance, SequentialPlan

        return SequentialPlan([ActionInstance(problem.action(a.name),
                                              tuple(problem.object(x) for x in a.args)) for a in acts],
                              environment=problem.environment)


# ----------------------------------------------------------------------------- the planner

def first_weight(ep: ClassicalEpisode) -> float:
    """The first episode's first weight: the price of a metre at which a dense tour breaks even.

    ``min(r / (observe + nearest leg))`` over the candidates' medians (where the budget affords
    the whole neighbourhood), at most half the weight above which no candidate is worth its round
    trip from the UAV and home (where it affords few).
    """
    if not ep.rewards:
        return 1.0
    top, dense = 0.0, []
    for p, r in ep.rewards.items():
        trip = ep.legs_m.get((ep.start, p), 0.0) + ep.observe_m.get(p, 0.0) + ep.legs_m.get((p, ep.home), 0.0)
        top = max(top, r / max(trip, 1e-9))
        near = min((m for (a, b), m in ep.legs_m.items() if a == p and b != ep.home), default=0.0)
        dense.append(r / max(ep.observe_m.get(p, 0.0) + near, 1e-9))
    return min(float(np.median(dense)), 0.5 * top)



class SoftGoalPlanner:
    """A one-shot planner facade: an engine without numeric fluents planning coverage episodes.

    ``solve(problem, timeout)`` compiles the episode, searches the Lagrangian weight (step 5 of the
    module doc) with the engine, and returns a ``PlanGenerationResult`` whose plan is in the
    episode's own actions and replays on its grounded task (or no plan, with the reason).
    :attr:`journal` holds what the last episode's search did.

    Parameters
    ----------
    engine : str
        Our name of the engine (``fast-downward``, ``symk``, ...).
    problem : unified_planning.model.Problem
        The mission's first episode (for the grounding).
    memo : dict, optional
        See :class:`SoftGoalCompiler`.
    folder : path, optional
        Keep every episode's last compiled problem there (see the module doc).
    first_weight : float
        :data:`FIRST_WEIGHT`.
    """

    def __init__(self, engine: str, problem: Problem, memo: dict[str, Any] | None = None,
                 folder: str | Path | None = None, first_weight: float = FIRST_WEIGHT,
                 max_candidates: int = MAX_CANDIDATES, max_calls: int = MAX_CALLS) -> None:
        from uavmap.planning.engines import spec_for

        self.engine = engine
        self.spec = spec_for(engine)
        self.compiler = SoftGoalCompiler(problem, memo, max_candidates)
        self.folder = Path(folder) if folder is not None else None
        self.first_weight = float(first_weight)
        self.max_calls = int(max_calls)
        self.journal: dict[str, Any] = {}
        self.weight: float | None = None
        """The weight of the last plan returned (the next episode starts from it)."""
        self.calls = 0
        self._planner: Any = None

    def _engine(self) -> Any:
        if self._planner is None:
            from unified_planning.shortcuts import OneshotPlanner

            from uavmap.planning.engines import environment

            environment()
            params = SEARCH.get(self.engine, self.spec.params)
            self._planner = OneshotPlanner(name=self.spec.up_name, params=dict(params) or None)
        return self._planner

    def solve(self, problem: Problem, timeout: float | None = None) -> Any:
        """Plan the coverage episode ``problem`` (see the class doc)."""
        from unified_planning.engines import PlanGenerationResult
        from unified_planning.engines import PlanGenerationResultStatus as Status
        from unified_planning.engines.results import LogLevel, LogMessage

        t0 = time.monotonic()
        self.calls += 1
        ep = self.compiler.episode(problem)
        limit = math.inf if timeout is None else float(timeout)
        tries: list[dict[str, Any]] = []
        self.journal = {"compiled": "soft goals to action costs (Keyder & Geffner 2009), Lagrangian budget",
                        "candidates": len(ep.rewards), "reachable": ep.considered, "weights": tries}
        best: tuple[float, list[Any], float, float] | None = None  # (value, acts, metres, weight)
        lo, hi = 0.0, math.inf  # weights known to overspend / to fit
        # warm start: the weight of the previous episode (the budget drains slowly between episodes)
        w = self.weight or self.first_weight * first_weight(ep)
        status = None
        last: Any = None
        for _ in range(self.max_calls):
            left = limit - (time.monotonic() - t0)
            if left <= 0.05:
                status = status or "TIMEOUT"
                break
            pb = ep.problem(w)
            last = (pb, w)
            try:
                res = self._engine().solve(pb, timeout=left)
            except Exception as e:  # noqa: BLE001 - an engine must never kill a mission
                tries.append({"weight": w, "status": f"error: {type(e).__name__}: {_one_line(str(e))}"})
                status = "INTERNAL_ERROR"
                break
            rec: dict[str, Any] = {"weight": round(w, 6), "status": res.status.name}
            tries.append(rec)
            if res.plan is None:
                status = res.status.name
                break
            acts = self.compiler.back(ep, res.plan)
            ok, why, metres, value = self.compiler.check(ep, acts)
            obs = sum(1 for a in acts if a.name == "observe")
            rec.update({"observations": obs, "metres": round(metres, 2), "fits": ok})
            if not ok:
                rec["why"] = why
                lo = w
            else:
                rec["collected"] = round(value, 4)
                hi = min(hi, w)
                if best is None or value > best[0]:
                    best = (value, acts, metres, w)
                if obs and (metres >= GOOD_ENOUGH * ep.budget or obs >= len(ep.rewards) + len(ep.hard)):
                    break  # it spends the budget, or collects every candidate: a lower weight cannot help
            if math.isinf(hi):
                w *= STEP
            elif lo == 0.0:
                w /= STEP
            else:
                if hi / lo < 1.15:
                    break
                w = math.sqrt(lo * hi)
        if self.folder is not None and last is not None:
            self._keep(last[0])
        self.journal["seconds"] = round(time.monotonic() - t0, 3)
        if best is None or not any(a.name == "observe" for a in best[1]):
            # the next episode starts where this search would have gone on
            self.weight = (lo * STEP if math.isinf(hi) and lo > 0
                           else (hi / STEP if math.isfinite(hi) else None))
        if best is not None and not any(a.name == "observe" for a in best[1]) and ep.rewards:
            status, best = status or "TIMEOUT", None  # observing nothing would end the mission: fall back
        if best is None:
            why = "no plan within the budget" + (f" ({status})" if status else f" in {len(tries)} weights")
            failed = Status.TIMEOUT if status == "TIMEOUT" else Status.UNSOLVABLE_INCOMPLETELY
            return PlanGenerationResult(failed, None, self.engine,
                                        log_messages=[LogMessage(LogLevel.INFO, why)])
        value, acts, metres, w = best
        self.weight = w
        self.journal.update({"weight": round(w, 6), "metres": round(metres, 2)})
        plan = self.compiler.plan(problem, acts)
        return PlanGenerationResult(Status.SOLVED_SATISFICING, plan, self.engine,
                                    metrics={"metric": str(value)})

    def _keep(self, pb: Problem) -> None:
        """Write the episode's last compiled problem (see the module doc)."""
        from unified_planning.io import PDDLWriter

        assert self.folder is not None
        self.folder.mkdir(parents=True, exist_ok=True)
        w = PDDLWriter(pb)
        # the leg, observe and forgo costs are static functions: PDDL 3.1 asks :numeric-fluents for
        # them (the `pddl` parser refuses them under :action-costs alone); the kind stays classical
        domain = w.get_domain()
        if ":numeric-fluents" not in domain:
            domain = domain.replace("(:requirements", "(:requirements :numeric-fluents", 1)
        (self.folder / f"{self.calls:04d}-classical-domain.pddl").write_text(domain)
        w.write_problem(str(self.folder / f"{self.calls:04d}-classical.pddl"))
        self.journal["classical_file"] = f"{self.calls:04d}-classical.pddl"


def classical_planner(engine: str, problem: Problem, missing: list[str], memo: dict[str, Any] | None = None,
                      folder: str | Path | None = None) -> SoftGoalPlanner:
    """The soft-goal compilation for ``engine``, or a one-line refusal that says why.

    Parameters
    ----------
    engine : str
        Our name of the engine.
    problem : unified_planning.model.Problem
        The mission's first episode.
    missing : list of str
        The features of ``problem`` the engine does not support (for the refusal).
    """
    from uavmap.planning.engines import spec_for

    if not spec_for(engine).minimises_cost:
        raise InputError(f"engine {engine} cannot plan the coverage problem: it does not support "
                         f"{', '.join(missing)}, and it searches for the shortest plan whatever the action "
                         "costs, so the soft-goal compilation (a cost for each goal forgone) would forgo "
                         "them all", field="--planner")
    lacks = compiled_kind_ok(engine)
    if lacks:
        raise InputError(f"engine {engine} cannot plan the coverage problem: it does not support "
                         f"{', '.join(missing)}, nor the soft-goal compilation's {', '.join(lacks)}",
                         field="--planner")
    return SoftGoalPlanner(engine, problem, memo, folder)


__all__ += ["classical_planner"]


