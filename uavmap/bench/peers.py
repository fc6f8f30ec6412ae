"""``uavmap bench peers``: our ``orienteer`` engine against routing solvers on the episode problem.

    uavmap bench peers            # 12 episodes of 50-400 candidates, 20 tiny ones (a few minutes)
    uavmap bench peers --quick    # 2 episodes, equal time only, 2 tiny ones (a smoke run)

The instances are real episode problems of the default mission (``planning``, whose problem is
``domain/uav-coverage.pddl``, built by :class:`~uavmap.pddl.coverage.CoverageGenerator` as
:class:`~uavmap.mission.coverage.CoverageStrategy` builds it): the first episode (the UAV at home,
the prior belief) and mid-mission states taken from a real mission of the same configuration
(``run_mission`` with a callback that copies the belief, the position, the plots observed and the
budget left after the ``k``-th observation). Fields, models, cost models and budgets vary so that
the *candidates* (plots not observed, worth something, that the budget reaches and returns from)
span 50 to 400.

Peers:

- **OR-tools' routing solver** (``ortools``): prize-collecting, one vehicle from the UAV's plot to
  home, a disjunction per candidate whose penalty is its prize, a distance dimension capped by the
  budget, guided local search for the time limit.
- **PyVRP** (``pyvrp``): optional clients with prizes, a vehicle from the UAV's plot to home with a
  maximum distance, its iterated local search for the time limit.

Both take integers. Every number of the problem is written with :data:`~uavmap.pddl.coverage.DIGITS`
decimals, so metres and prizes times ``10**DIGITS`` are integers *exactly*: the peers see the very
distances, costs, budget and prizes the engine sees (no scaling changes feasibility; every route is
replayed anyway). A leg between plots is the cheapest chain of ``(link p q)`` gotos (Dijkstra), as
the engine finds it; an observation's cost is added to every leg into its plot.

Two comparisons, the objective differing:

(a) **Additive** (the headline). A plot's prize is the uncertainty its observation removes alone in
    the current state, ``sum_q share(p, q) U(q)``, overlap ignored. The engine gets the same
    problem in the same domain with ``(informs p p)`` and share 1 only and ``(uncertainty p)`` the
    prize (divided by the largest prize, the domain's uncertainties being at most 1; the peers get
    the same written numbers): every solver maximises the same sum exactly.
(b) **True**. The engine plans the mission's own problem (shares overlap; an observation removes a
    share of what is left, multiplicatively). The peers cannot express that objective; they get
    their strongest honest form, the additive prizes of (a), and their routes are then valued by
    the problem's own effects (observations replayed in order on the written shares and
    uncertainties; :func:`true_value`, checked against the engine's own metric on its plan).

Equal time: each peer gets the wall time the engine took on the same instance (its ``solve``
after one warm-up call that grounds the domain, as a mission's replanner grounds once), floored
at :data:`FLOOR_S`, and again a fixed :data:`LONG_S`. Every route of every solver is expanded into
gotos and observations and replayed with :func:`uavmap.pddl.coverage.replay` (the budget and the
way home after every step); a route that fails is valued 0 and counted.

Last, UP's ``OversubscriptionPlanner`` meta-engine (over ENHSP: it tries goal subsets by
decreasing gain until ENHSP solves one, the additive optimum) on tiny episodes of at most 12
candidates, with soft goals ``(observed p)`` whose gains are the additive prizes; the engine's value
on the additive problem must equal it.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

import numpy as np

FLOOR_S = 0.5
"""Least time a peer gets (when the engine took less)."""
LONG_S = 5.0
"""The fixed larger time every peer also gets."""
UNIT = 10 ** 4
"""Integer units per metre and per unit of prize: the problem's numbers have 4 decimals
(:data:`uavmap.pddl.coverage.DIGITS`), so these integers are exact."""
ENGINE_TIMEOUT_S = 10.0
"""The engine's time limit (the default mission's ``--timeout``)."""


@dataclass(frozen=True)
class Spec:
    """A mission configuration whose episodes are instances.

    Parameters
    ----------
    width, height : int
        Field size in plots of 3 m (``25 x 17`` is the paper's field).
    model : str
        A preset model (``M1``, ``M3``).
    cost_model : str
        ``paper`` or ``hover``.
    budget_m : float
        The mission's budget.
    after : tuple of int
        Observations after which a mid-mission state is taken (``0``: the first episode).
    seed : int
        The mission's seed.
    movement : str
        ``direct`` (the default mission's) or ``grid`` (4-neighbour moves).
    """

    width: int
    height: int
    model: str
    cost_model: str
    budget_m: float
    after: tuple[int, ...]
    seed: int = 1
    movement: str = "direct"


FULL = (Spec(9, 7, "M1", "paper", 150.0, (0, 10)),
        Spec(14, 9, "M2", "paper", 300.0, (0, 20)),
        Spec(18, 12, "M1", "hover", 1200.0, (0, 25)),
        Spec(22, 14, "M3", "paper", 700.0, (0, 30)),
        Spec(25, 17, "M1", "paper", 800.0, (30, 60)),
        Spec(25, 17, "M2", "hover", 2000.0, (30, 60)))
"""The instances of a full run: 12 episodes of about 50 to 400 candidates (M3's shares are the plot
itself only, so its true objective is the additive one)."""
QUICK = (Spec(8, 7, "M1", "paper", 120.0, (0, 6)),)
"""The instances of ``--quick``."""
TINY = tuple(Spec(w, h, m, "paper", b, (0, 3), seed=w * h + int(b), movement=mv)
             for w, h in ((3, 3), (4, 3), (3, 4), (4, 4), (5, 2), (6, 2)) for m in ("M1", "M3")
             for mv in ("grid", "direct") for b in (30.0, 45.0, 60.0))
"""Tiny missions (first episode and after 3 observations) on fields of 9 to 16 plots; their episodes
of 3 to 12 candidates are compared with the exact optimum."""
TINY_QUICK = (Spec(3, 3, "M1", "paper", 60.0, (0,), seed=69, movement="grid"),)
"""The tiny episodes of ``--quick``."""
OSP_MAX_HEAVIER = 40
"""The OversubscriptionPlanner runs on the episodes where at most this many goal subsets weigh more
than the optimum: it tries them first, one ENHSP call each (about 0.7 s), before it solves one."""
OSP_TIMEOUT_S = 60.0
"""Its time limit per episode."""


# ---------------------------------------------------------------------------------- instances
@dataclass
class Instance:
    """One episode problem, with what every solver needs of it.

    ``gen``/``ep`` are the mission's problem (true objective); ``dist`` and ``pred`` the cheapest
    chains of links between plots in integer units (:data:`UNIT`), ``share`` and ``u`` the written
    shares and uncertainties, ``prize`` the additive prize of every plot (written numbers).
    """

    label: str
    gen: Any
    ep: Any
    dist: np.ndarray
    pred: np.ndarray
    obs: np.ndarray
    budget: int
    share: Any
    u: np.ndarray
    prize: np.ndarray
    candidates: np.ndarray
    add: tuple[Any, Any, float] | None = None
    """The additive problem: its generator, episode and the prizes' divisor."""


def _units(v: Fraction) -> int:
    x = v * UNIT
    assert x.denominator == 1, v
    return int(x)


def instance(label: str, gen: Any, ep: Any) -> Instance:
    """What the solvers need of the episode ``ep`` of ``gen`` (see :class:`Instance`)."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    n = gen.field.n_plots
    rows: list[int] = []
    cols: list[int] = []
    legs: list[int] = []
    srow: list[int] = []
    scol: list[int] = []
    sval: list[float] = []
    for f, args, v in gen.static_facts():
        if f == "dist":
            rows.append(args[0])
            cols.append(args[1])
            legs.append(max(_units(v), 0))
        elif f == "share":
            srow.append(args[0])
            scol.append(args[1])
            sval.append(float(v))
    w = np.array(legs, dtype=float)
    w[w == 0] = 1e-9  # a zero-length link is still a link for the graph
    graph = csr_matrix((w, (rows, cols)), shape=(n, n))
    dist, pred = dijkstra(graph, directed=True, return_predecessors=True)
    dist = np.where(np.isfinite(dist), np.round(dist), np.inf)
    share = csr_matrix((sval, (srow, scol)), shape=(n, n))
    dyn = gen.dynamic(ep)
    u = np.array([float(dyn[("uncertainty", (q,))]) for q in range(n)])
    prize = np.asarray(share @ u).ravel()
    obs = np.array([_units(Fraction(c).limit_denominator(UNIT)) for c in gen.obs_cost], dtype=np.int64)
    budget = _units(dyn[("budget", ())])
    here, home = ep.position, gen.home
    reach = dist[here] + obs + dist[:, home]
    ok = (reach <= budget) & (prize > 0)
    ok[sorted(ep.observed)] = False
    ok[sorted(gen.no_fly)] = False
    return Instance(label, gen, ep, dist, pred, obs, budget, share, u, prize, np.flatnonzero(ok))


def field_toml(width: int, height: int, folder: Path) -> str | None:
    """A field TOML of ``width x height`` plots of 3 m (``None``: the paper's own field)."""
    from uavmap.bench.scale import field_toml as scale_toml

    return scale_toml(width, height, folder)


class _Enough(Exception):
    """Raised by the mission callback once the last state wanted is copied."""


def mission_instances(spec: Spec, folder: Path) -> list[Instance]:
    """The episodes of ``spec``: the first one, and the states after ``spec.after`` observations of a
    real mission of the default strategy (flown with the default engine, stopped after the last)."""
    from uavmap.belief import Belief
    from uavmap.goal_choice import influence_kernel
    from uavmap.mission.config import MissionConfig, obs_cost_for
    from uavmap.mission.executor import load_mission_model, run_mission
    from uavmap.pddl.coverage import CoverageEpisode, CoverageGenerator

    cfg = MissionConfig(model=spec.model, field=field_toml(spec.width, spec.height, folder),
                        cost_model=spec.cost_model, budget_m=spec.budget_m, seed=spec.seed,
                        movement=spec.movement)
    fld, mrf = load_mission_model(cfg)
    share = influence_kernel(mrf).matrix()
    gen = CoverageGenerator(fld, cfg.movement_model(fld), obs_cost_for(cfg, fld), share, home=fld.home)
    states: dict[int, CoverageEpisode] = {}
    if 0 in spec.after:
        u0 = 1.0 - Belief(mrf).marginals.max(axis=1)
        states[0] = CoverageEpisode(fld.home, fld.home, set(), u0, spec.budget_m)
    wanted = sorted(k for k in spec.after if k > 0)

    def copy(m: Any) -> None:
        k = len(m.observed)
        if k in wanted and k not in states:
            states[k] = CoverageEpisode(m.position_plot, fld.home, set(m.observed_set),
                                        1.0 - m.belief.marginals.max(axis=1), m.budget_left_m)
            if k == wanted[-1]:
                raise _Enough

    if wanted:
        try:
            run_mission(cfg, progress=copy)
        except _Enough:
            pass
    name = f"{spec.width}x{spec.height} {spec.model} {spec.cost_model} {spec.budget_m:g}m" + \
        (f" {spec.movement}" if spec.movement != "direct" else "")
    return [instance(f"{name} k={k}", gen, ep) for k, ep in sorted(states.items())]


def additive(inst: Instance) -> tuple[Any, Any, float]:
    """The additive problem of ``inst`` (see the module doc): a generator with ``(informs p p)`` and
    share 1 only, an episode whose uncertainties are the prizes over the largest, and that divisor."""
    if inst.add is None:
        from scipy.sparse import identity

        from uavmap.pddl.coverage import CoverageEpisode, CoverageGenerator

        g = inst.gen
        scale = float(inst.prize[inst.candidates].max()) if len(inst.candidates) else 1.0
        gen = CoverageGenerator(g.field, g.movement, g.obs_cost, identity(g.field.n_plots, format="csr"),
                                home=g.home)
        ep = inst.ep
        u = np.where(inst.prize > 0, inst.prize / scale, 0.0)
        inst.add = (gen, CoverageEpisode(ep.position, ep.home, set(ep.observed), u, ep.budget_m), scale)
    return inst.add


def additive_prizes(inst: Instance) -> np.ndarray:
    """Every plot's prize as the additive problem writes it (the uncertainty written, integer units)."""
    gen, ep, _ = additive(inst)
    dyn = gen.dynamic(ep)
    return np.array([_units(dyn[("uncertainty", (q,))]) for q in range(gen.field.n_plots)], dtype=np.int64)


# ---------------------------------------------------------------------------------- values and replay
def steps_of(inst: Instance, order: Sequence[int]) -> list[tuple[str, int]]:
    """A route (plots to observe, in order) as the gotos of the cheapest chains and the observations."""
    out: list[tuple[str, int]] = []
    here = inst.ep.position

    def chain(a: int, b: int) -> None:
        path = [b]
        while path[-1] != a:
            p = int(inst.pred[a, path[-1]])
            if p < 0:
                raise ValueError(f"no chain of links from p{a} to p{b}")
            path.append(p)
        out.extend(("goto", q) for q in reversed(path[:-1]))

    for p in order:
        if p != here:
            chain(here, int(p))
        out.append(("observe", int(p)))
        here = int(p)
    if here != inst.gen.home:
        chain(here, inst.gen.home)
    return out


def valid(inst: Instance, order: Sequence[int]) -> tuple[bool, str]:
    """Whether the route replays within the budget and the way home (the mission's own replay)."""
    from uavmap.pddl.coverage import replay

    try:
        steps = steps_of(inst, order)
    except ValueError as e:
        return False, str(e)
    ok, why, _ = replay(inst.gen, inst.ep, steps)
    return ok, why


def additive_value(inst: Instance, order: Sequence[int]) -> float:
    """What the route collects in the additive problem, in the true problem's units."""
    _, _, scale = additive(inst)
    prize = additive_prizes(inst)
    return float(sum(int(prize[p]) for p in order)) / UNIT * scale


def true_value(inst: Instance, order: Sequence[int]) -> float:
    """What the route collects in the mission's problem: each observation, in order, removes
    ``share(p, q)`` of the uncertainty left at every plot it informs (the domain's effects)."""
    u = inst.u.copy()
    s = inst.share
    total = 0.0
    for p in order:
        a, b = s.indptr[p], s.indptr[p + 1]
        q, w = s.indices[a:b], s.data[a:b]
        got = w * u[q]
        total += float(got.sum())
        u[q] -= got
    return total


# ---------------------------------------------------------------------------------- solvers
@dataclass
class Run:
    """One solver's answer on one instance."""

    order: list[int]
    seconds: float
    status: str = "ok"
    metric: float | None = None
    value: float = 0.0
    valid: bool = True
    why: str = ""
    extra: dict[str, Any] = field(default_factory=dict)


def solve_orienteer(gen: Any, ep: Any, timeout: float = ENGINE_TIMEOUT_S) -> Run:
    """The engine on the problem of ``ep`` through unified-planning (one warm-up call grounds it)."""
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    import planners  # noqa: F401 - registers our engines

    get_environment().credits_stream = None
    problem = gen.problem(ep)
    with OneshotPlanner(name="orienteer") as planner:
        planner.solve(problem, timeout=timeout)
        t0 = time.perf_counter()
        res = planner.solve(problem, timeout=timeout)
        secs = time.perf_counter() - t0
    if res.plan is None:
        return Run([], secs, res.status.name, valid=False, why="no plan")
    order = [p for kind, p in gen.steps_of(res.plan) if kind == "observe"]
    metric = float(res.metrics["metric"]) if res.metrics and "metric" in res.metrics else None
    return Run(order, secs, res.status.name, metric)


@dataclass
class Routing:
    """The integer routing problem the peers solve: node 0 the UAV's plot, node 1 home, then the
    candidates; ``transit[i, j]`` the leg's metres plus ``j``'s observation, in :data:`UNIT`."""

    plots: np.ndarray
    transit: np.ndarray
    prize: np.ndarray
    budget: int


def routing(inst: Instance) -> Routing:
    """The peers' problem of ``inst`` with the additive prizes (see the module doc)."""
    c = inst.candidates
    loc = np.concatenate([[inst.ep.position, inst.gen.home], c]).astype(np.int64)
    d = inst.dist[np.ix_(loc, loc)]
    obs = np.concatenate([[0, 0], inst.obs[c]])
    transit = (d + obs[None, :]).astype(np.int64)
    np.fill_diagonal(transit, 0)
    return Routing(c, transit, additive_prizes(inst)[c], inst.budget)


def solve_ortools(r: Routing, seconds: float) -> Run:
    """OR-tools' routing solver, prize-collecting (see the module doc).

    The arc cost is the leg's length and a dropped candidate's penalty its prize times
    :func:`prize_weight` (the whole budget's length is worth the largest prize); first solution by
    local cheapest insertion, then guided local search until the time limit. Of the forms tried on
    episodes of other seeds than the measured ones (weights making the budget worth 1/10 to 10
    largest prizes, or lexicographic; no arc cost; four first-solution strategies), this one
    collected the most.
    """
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    n = len(r.plots) + 2
    mgr = pywrapcp.RoutingIndexManager(n, 1, [0], [1])
    model = pywrapcp.RoutingModel(mgr)
    cb = model.RegisterTransitMatrix(r.transit.tolist())
    model.AddDimension(cb, 0, int(r.budget), True, "flown")
    model.SetArcCostEvaluatorOfAllVehicles(cb)
    weight = prize_weight(r)
    for k in range(2, n):
        model.AddDisjunction([mgr.NodeToIndex(k)], int(r.prize[k - 2]) * weight)
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.LOCAL_CHEAPEST_INSERTION
    params.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    params.time_limit.FromMilliseconds(max(1, int(seconds * 1000)))
    t0 = time.perf_counter()
    sol = model.SolveWithParameters(params)
    secs = time.perf_counter() - t0
    if sol is None:
        return Run([], secs, "no solution", valid=False, why="no solution")
    order = []
    i = model.Start(0)
    while not model.IsEnd(i):
        node = mgr.IndexToNode(i)
        if node >= 2:
            order.append(int(r.plots[node - 2]))
        i = sol.Value(model.NextVar(i))
    return Run(order, secs)


def prize_weight(r: Routing) -> int:
    """Cost units per prize unit for the peers: the whole budget's length is worth the largest prize.

    Both peers minimise length plus the prizes of what they leave out; the weight trades one against
    the other. Larger weights (up to lexicographic) and smaller ones (down to a tenth) collected
    less on episodes of other seeds (:func:`solve_ortools`, :func:`solve_pyvrp`); routes are valued
    by their prizes alone whatever the weight.
    """
    top = int(r.prize.max()) if len(r.prize) else 1
    return max(1, round(int(r.budget) / max(top, 1)))


def solve_pyvrp(r: Routing, seconds: float, seed: int = 1) -> Run:
    """PyVRP, prize-collecting: optional clients with prizes (times :func:`prize_weight`), one vehicle
    from the UAV's plot to home with the budget as its maximum distance, distance cost 1; its
    iterated local search until the time limit (with no distance cost it collected less)."""
    from pyvrp import Client, Depot, Location, ProblemData, VehicleType, solve
    from pyvrp.stop import MaxRuntime

    n = len(r.plots) + 2
    weight = prize_weight(r)
    locations = [Location(x=0.0, y=0.0) for _ in range(n)]  # the matrix holds the distances
    clients = [Client(location=k, prize=int(r.prize[k - 2]) * weight, required=False) for k in range(2, n)]
    vt = VehicleType(num_available=1, start_depot=0, end_depot=1, max_distance=int(r.budget),
                     unit_distance_cost=1)
    matrices: list[Any] = [r.transit]
    zeros: list[Any] = [np.zeros_like(r.transit)]
    data = ProblemData(locations, clients, [Depot(0), Depot(1)], [vt], matrices, zeros)
    t0 = time.perf_counter()
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # its penalty warnings: an infeasible best is reported below
        res = solve(data, stop=MaxRuntime(seconds), seed=seed, collect_stats=False, display=False)
    secs = time.perf_counter() - t0
    best = res.best
    if not best.is_feasible():
        return Run([], secs, "infeasible", valid=False, why="its best solution is infeasible")
    order = [int(r.plots[a.idx]) for route in best.routes() for a in route if a.is_client()]
    return Run(order, secs)


# ---------------------------------------------------------------------------------- the exact optimum
def optimum(r: Routing) -> tuple[int, list[int], int]:
    """The additive optimum of a small routing problem by dynamic programming over subsets.

    Held-Karp's recursion: the least length of a route from the UAV's plot through a set of
    candidates ending at one of them; a set is affordable when that plus the leg home fits the
    budget. Exact, in the integer units every solver sees.

    Returns
    -------
    (int, list of int, int)
        The largest prize of an affordable set, that set (plots), and how many sets weigh more (the
        calls to its inner planner the OversubscriptionPlanner spends on unsolvable subsets first).
    """
    n = len(r.plots)
    if n > 16:
        raise ValueError(f"{n} candidates: the exact optimum is for at most 16")
    big = np.iinfo(np.int64).max // 4
    t = r.transit.astype(np.int64)
    cand = t[2:, 2:]
    best = np.full((1 << n, n), big, dtype=np.int64)
    for j in range(n):
        best[1 << j, j] = t[0, 2 + j]
    weight = np.zeros(1 << n, dtype=np.int64)
    for j in range(n):
        weight[1 << j:1 << (j + 1)] = weight[:1 << j] + int(r.prize[j])
    ok = np.zeros(1 << n, dtype=bool)
    ok[0] = t[0, 1] <= r.budget
    home = t[2:, 1]
    for mask in range(1, 1 << n):
        row = best[mask]
        if row.min() >= big:
            continue
        ok[mask] = (row + home).min() <= r.budget
        nxt = (row[:, None] + cand).min(axis=0)
        for k in range(n):
            if not mask >> k & 1 and nxt[k] <= r.budget:
                m2 = mask | 1 << k
                if nxt[k] < best[m2, k]:
                    best[m2, k] = nxt[k]
    feasible = np.flatnonzero(ok)
    top = int(feasible[np.argmax(weight[feasible])])
    heavier = int((weight > weight[top]).sum())
    return int(weight[top]), [int(r.plots[j]) for j in range(n) if top >> j & 1], heavier


def solve_oversubscription(inst: Instance, timeout: float = OSP_TIMEOUT_S) -> Run:
    """UP's ``OversubscriptionPlanner`` over ENHSP on the additive problem of ``inst``.

    The soft goals are ``(observed p)`` of the candidates, each with its additive prize as gain
    (:class:`~unified_planning.model.metrics.Oversubscription`); ``(at HOME)`` stays a hard goal.
    The observe action loses its effects on ``(collected)`` and ``(uncertainty ?q)``: the gains now
    carry the value, no condition or goal reads them, and ENHSP 0.1.1's preprocessing declares the
    problem with those quantified conditional effects unsolvable even when a plan exists (one goto
    and one observation; seen on a 3 x 3 field).
    """
    import warnings

    from unified_planning.model.metrics import Oversubscription
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    import planners  # noqa: F401 - registers our engines

    get_environment().credits_stream = None
    gen, ep, _ = additive(inst)
    pb = gen.problem(ep).clone()  # clone: the actions are shared with every problem of the generator
    pb.clear_quality_metrics()
    obs = pb.action("observe")
    kept = [e for e in obs.effects if e.fluent.fluent().name not in ("collected", "uncertainty")]
    obs.clear_effects()
    for e in kept:
        obs._add_effect_instance(e)
    prize = additive_prizes(inst)
    atom = gen.up()["atom"]
    gains = {atom("observed", (int(p),)): Fraction(int(prize[p]), UNIT) for p in inst.candidates}
    pb.add_quality_metric(Oversubscription(gains, pb.environment))
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "cannot establish whether it can solve": it does
        with OneshotPlanner(name="oversubscription[enhsp]") as planner:
            res = planner.solve(pb, timeout=timeout)
    secs = time.perf_counter() - t0
    if res.plan is None:
        return Run([], secs, res.status.name, valid=False, why="no plan")
    order = [p for kind, p in gen.steps_of(res.plan) if kind == "observe"]
    return Run(order, secs, res.status.name)


# ---------------------------------------------------------------------------------- the bench
def installed() -> dict[str, bool]:
    """Which peers can run here (a missing one is a column saying so, never a crash)."""
    import importlib.util
    import shutil

    return {"ortools": importlib.util.find_spec("ortools") is not None,
            "pyvrp": importlib.util.find_spec("pyvrp") is not None,
            "enhsp": importlib.util.find_spec("up_enhsp") is not None and shutil.which("java") is not None}


PEERS: dict[str, Callable[[Routing, float], Run]] = {"ortools": solve_ortools, "pyvrp": solve_pyvrp}


def _peer_time(ours: float) -> float:
    return max(FLOOR_S, ours)


def compare(inst: Instance, long_s: float | None, have: dict[str, bool]) -> dict[str, Any]:
    """Every solver on ``inst``, both objectives (a row of each table; see the module doc)."""
    row: dict[str, Any] = {"instance": inst.label, "candidates": int(len(inst.candidates)),
                           "budget_m": inst.budget / UNIT}
    r = routing(inst)
    cache: dict[tuple[str, float], Run] = {}

    def peer(name: str, secs: float) -> Run | None:
        if not have[name]:
            return None
        key = (name, round(secs, 3))
        if key not in cache:
            run = PEERS[name](r, secs)
            if run.valid:
                run.valid, run.why = valid(inst, run.order)
            cache[key] = run
        return cache[key]

    gen_a, ep_a, _ = additive(inst)
    problems = (("a", (gen_a, ep_a), additive_value), ("b", (inst.gen, inst.ep), true_value))
    for tag, (gen, ep), value in problems:
        ours = solve_orienteer(gen, ep)
        if ours.valid:
            ours.valid, ours.why = valid(inst, ours.order)
        ours.value = value(inst, ours.order) if ours.valid else 0.0
        unit = additive(inst)[2] if tag == "a" else 1.0
        out: dict[str, Any] = {"ours": ours.value, "our_s": ours.seconds, "our_valid": ours.valid,
                               "metric_diff": abs(ours.metric * unit - ours.value) if ours.metric else None}
        times = [("eq", _peer_time(ours.seconds))] + ([("long", long_s)] if long_s else [])
        for when, secs in times:
            out[f"peer_s_{when}"] = secs
            for name in PEERS:
                run = peer(name, secs)
                if run is None:
                    out[f"{name}_{when}"] = None
                    continue
                out[f"{name}_{when}"] = value(inst, run.order) if run.valid else 0.0
                out[f"{name}_{when}_valid"] = run.valid
                if not run.valid:
                    out[f"{name}_{when}_why"] = run.why
            best = [out[f"{n}_{when}"] for n in PEERS if out.get(f"{n}_{when}") is not None]
            out[f"ratio_{when}"] = ours.value / max(best) if best and max(best) > 0 else None
        row[tag] = out
    return row


def tiny(inst: Instance, have: dict[str, bool], osp: bool = True) -> dict[str, Any]:
    """The engine, the exact optimum and the OversubscriptionPlanner on a tiny episode."""
    r = routing(inst)
    best, chosen, heavier = optimum(r)
    gen, ep, _ = additive(inst)
    ours = solve_orienteer(gen, ep)
    ok, _ = valid(inst, ours.order)
    prize = additive_prizes(inst)
    got = int(sum(int(prize[p]) for p in ours.order)) if ok else 0
    row: dict[str, Any] = {"instance": inst.label, "candidates": int(len(r.plots)), "heavier": heavier,
                           "optimum": int(best), "ours": got,
                           "our_valid": ok, "osp": None, "osp_status": None}
    if not have["enhsp"]:
        row["osp_status"] = "not installed"
    elif not osp or heavier > OSP_MAX_HEAVIER:
        row["osp_status"] = f"skipped ({heavier} heavier subsets)"
    else:
        run = solve_oversubscription(inst)
        row["osp_status"], row["osp_s"] = run.status, run.seconds
        if run.valid:
            okr, _ = valid(inst, run.order)
            row["osp"] = int(sum(int(prize[p]) for p in run.order)) if okr else 0
            row["osp_valid"] = okr
    return row


def summary(ratios: Sequence[float | None]) -> dict[str, Any]:
    """Mean, min, standard error and count of the ratios measured."""
    xs = [x for x in ratios if x is not None]
    if not xs:
        return {"n": 0}
    se = statistics.stdev(xs) / math.sqrt(len(xs)) if len(xs) > 1 else 0.0
    return {"n": len(xs), "mean": statistics.fmean(xs), "min": min(xs), "se": se}


def _v(x: Any, w: int = 9, digits: int = 3) -> str:
    if x is None:
        return f"{'not installed' if w >= 13 else '-':>{w}}"
    if isinstance(x, float):
        return f"{x:{w}.{digits}f}"
    return f"{x!s:>{w}}"


def print_tables(rows: list[dict[str, Any]], tinies: list[dict[str, Any]], have: dict[str, bool],
                 long_s: float | None) -> None:
    """The per-instance tables and their summaries (see the module doc for what is compared)."""
    missing = [n for n, ok in have.items() if not ok]
    if missing:
        print(f"not installed: {', '.join(missing)} (pip install -e '.[engines]'; ENHSP needs Java)")
    titles = {"a": "(a) ADDITIVE objective: every solver maximises the same sum of prizes exactly (headline)",
              "b": "(b) TRUE objective: ours plans the mission's problem; peers plan the additive prizes, "
                   "their routes valued by the true effects"}
    for tag in ("a", "b"):
        print()
        print(titles[tag])
        wo, wp = (8 if have["ortools"] else 13), (8 if have["pyvrp"] else 13)
        head = f"{'instance':34s} {'cand':>4s} {'our s':>6s} {'peer s':>6s} {'ours':>8s} " \
               f"{'ortools':>{wo}s} {'pyvrp':>{wp}s} {'ratio':>6s}"
        if long_s:
            head += f" | {'ortools':>{wo}s} {'pyvrp':>{wp}s} {'ratio':>6s}  (peers {long_s:g} s)"
        print(head)
        for row in rows:
            o = row[tag]
            bad = [f"{n}@{w}" for n in PEERS for w in ("eq", "long") if o.get(f"{n}_{w}_valid") is False]
            if not o["our_valid"]:
                bad.append("ours")
            line = (f"{row['instance']:34s} {row['candidates']:4d} {o['our_s']:6.2f} {o['peer_s_eq']:6.2f} "
                    f"{o['ours']:8.3f} {_v(o['ortools_eq'], wo)} {_v(o['pyvrp_eq'], wp)} "
                    f"{_v(o['ratio_eq'], 6)}")
            if long_s:
                line += f" | {_v(o['ortools_long'], wo)} {_v(o['pyvrp_long'], wp)} {_v(o['ratio_long'], 6)}"
            if bad:
                line += "  invalid, valued 0: " + ", ".join(bad)
            print(line)
        for when, what in (("eq", "equal time"), ("long", f"peers {long_s or 0:g} s")):
            if when == "long" and not long_s:
                continue
            s = summary([row[tag][f"ratio_{when}"] for row in rows])
            secs = statistics.fmean(row[tag]["our_s"] for row in rows)
            if s["n"]:
                print(f"  ours / best peer, {what}: mean {s['mean']:.4f}  min {s['min']:.4f}  "
                      f"SE {s['se']:.4f}  n {s['n']}  (ours {secs:.2f} s mean; peers "
                      f"{statistics.fmean(row[tag][f'peer_s_{when}'] for row in rows):.2f} s mean)")
            else:
                print(f"  ours / best peer, {what}: no peer installed")
        diffs = [row[tag]["metric_diff"] for row in rows if row[tag]["metric_diff"] is not None]
        if diffs:
            print(f"  the engine's own metric and this replay of its route differ by at most "
                  f"{max(diffs):.2g}")
    if tinies:
        print()
        print(f"Tiny episodes, ADDITIVE objective: ours, the exact optimum (Held-Karp over subsets) and UP's "
              f"OversubscriptionPlanner[enhsp] (run where <= {OSP_MAX_HEAVIER} subsets weigh more)")
        print(f"{'instance':34s} {'cand':>4s} {'heavier':>7s} {'optimum':>8s} {'ours':>8s} {'gap %':>6s} "
              f"{'OSP':>8s} {'OSP s':>6s}  OSP status")
        for t in tinies:
            gap = 100.0 * (1 - t["ours"] / t["optimum"]) if t["optimum"] else 0.0
            osp = "" if t["osp"] is None else str(t["osp"])
            print(f"{t['instance']:34s} {t['candidates']:4d} {t['heavier']:7d} {t['optimum']:8d} "
                  f"{t['ours']:8d} {gap:6.2f} {osp:>8s} {t.get('osp_s', 0.0):6.1f}  {t['osp_status']}")
        eq = sum(1 for t in tinies if t["ours"] == t["optimum"])
        ran = [t for t in tinies if t["osp"] is not None]
        agree = sum(1 for t in ran if t["osp"] == t["optimum"])
        ours_osp = sum(1 for t in ran if t["ours"] == t["osp"])
        s = summary([t["ours"] / t["optimum"] for t in tinies if t["optimum"]])
        print(f"  ours = exact optimum on {eq} of {len(tinies)} episodes; ours / optimum mean "
              f"{s.get('mean', math.nan):.4f} min {s.get('min', math.nan):.4f} SE {s.get('se', 0.0):.4f}")
        print(f"  OversubscriptionPlanner ran on {len(ran)}: it equals the exact optimum on {agree}, "
              f"ours equals it on {ours_osp}")


def run(args: argparse.Namespace) -> int:
    """``uavmap bench peers``: build the instances, run every solver, print the tables."""
    import json

    from uavmap.errors import InputError

    for opt in ("strategies", "fields", "plot_size", "folder", "engines", "instances", "timeout"):
        if getattr(args, opt, None) is not None:
            raise InputError("bench peers takes --quick and --json only", field="--" + opt.replace("_", "-"))
    have = installed()
    quick = bool(getattr(args, "quick", False))
    long_s = None if quick else LONG_S
    t0 = time.perf_counter()
    print(f"uavmap bench peers{' --quick' if quick else ''}: load average "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        insts = [i for spec in (QUICK if quick else FULL) for i in mission_instances(spec, folder)]
        rows = [compare(i, long_s, have) for i in insts]
        small = [i for spec in (TINY_QUICK if quick else TINY) for i in mission_instances(spec, folder)]
        small = [i for i in small if 3 <= len(i.candidates) <= 12 or quick]
        tinies = [tiny(i, have) for i in small]
    if getattr(args, "json", False):
        print(json.dumps({"rows": rows, "tiny": tinies, "installed": have}, indent=1, default=str))
    else:
        print_tables(rows, tinies, have, long_s)
    print(f"\n{time.perf_counter() - t0:.0f} s wall; load average "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return 0
