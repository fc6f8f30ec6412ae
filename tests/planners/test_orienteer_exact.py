"""``orienteer`` on small episodes: exactly the brute-force optimum, on both objectives.

Real episode problems of the default mission's domain (:class:`~uavmap.pddl.coverage.CoverageGenerator`
as ``uavmap bench peers`` builds them): the first episode and hand-made mid-mission states (the UAV
away from home, plots observed, budget spent). The brute force below knows nothing of the engine: it
tries every subset of candidates by decreasing value and every order of a subset until one fits the
budget in the integer units every solver of the bench sees.
"""

from __future__ import annotations

import itertools
import time
from pathlib import Path

import numpy as np
import pytest
from scipy.sparse import csr_matrix

from planners.exact import EXACT_MAX, best_subset, commute, facts_commute
from planners.grounding import SHARED
from planners.orienteer import Route, _Flat
from planners.task import Action, LinearExpr, NumericEffect, Task
from uavmap.bench import peers as P
from uavmap.pddl.coverage import CoverageEpisode

# (width, height, model, budget, movement, mid-mission state), each a case where the heuristic alone
# misses the optimum on at least one objective
CASES = [(3, 3, "M1", 30.0, "direct", True), (4, 2, "M1", 30.0, "direct", True),
         (3, 3, "M3", 50.0, "grid", True), (4, 2, "M3", 40.0, "grid", False)]


def _instance(case: tuple, folder: Path) -> P.Instance:
    w, h, model, budget, movement, mid = case
    inst = P.mission_instances(P.Spec(w, h, model, "paper", budget, (0,), seed=3, movement=movement),
                               folder)[0]
    if not mid:
        return inst
    u = inst.ep.uncertainty.copy()
    u[[1, 2]] = 0.0
    ep = CoverageEpisode(w * h - 1, inst.ep.home, {1, 2}, u, 0.8 * budget)
    return P.instance("mid", inst.gen, ep)


@pytest.fixture(scope="module", params=CASES, ids=lambda c: f"{c[0]}x{c[1]}-{c[2]}-{c[3]:g}m-{c[4]}"
                + ("-mid" if c[5] else ""))
def inst(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> P.Instance:
    return _instance(request.param, tmp_path_factory.mktemp("f"))


def _brute(inst: P.Instance, value) -> tuple[float, list[int]]:  # type: ignore[no-untyped-def]
    """The best value of a route within the budget, and one such route (plots in order)."""
    r = P.routing(inst)
    n = len(r.plots)
    subsets = [s for k in range(n + 1) for s in itertools.combinations(range(n), k)]
    worth = {s: value(inst, [int(r.plots[j]) for j in s]) for s in subsets}
    for s in sorted(subsets, key=lambda s: -worth[s]):
        for perm in itertools.permutations(s):
            loc = [0] + [2 + j for j in perm] + [1]
            if sum(int(r.transit[a, b]) for a, b in zip(loc[:-1], loc[1:])) <= r.budget:
                return worth[s], [int(r.plots[j]) for j in perm]
    raise AssertionError("not even the empty route fits")


def _heuristic(gen, ep) -> float:  # type: ignore[no-untyped-def]
    """What the engine's insertion and ruin and recreate alone (no polish, no exact search) collect."""
    problem = gen.problem(ep)
    task = SHARED.domain(problem).episode(problem)
    route = Route.of(task)
    route.exact = route.polish = False
    assert route.plan(task, time.perf_counter() + 10.0, [])
    assert route.collected is not None
    return route.collected


def test_orienteer_is_the_brute_force_optimum_on_both_objectives(inst: P.Instance) -> None:
    assert 5 <= len(inst.candidates) <= 8 < EXACT_MAX
    problems = (("additive", P.additive(inst)[:2], P.additive_value, P.additive(inst)[2]),
                ("true", (inst.gen, inst.ep), P.true_value, 1.0))
    missed = []
    for name, (gen, ep), value, unit in problems:
        best, route = _brute(inst, value)
        assert P.valid(inst, route) == (True, "")
        ours = P.solve_orienteer(gen, ep)
        assert P.valid(inst, ours.order) == (True, ""), name
        assert value(inst, ours.order) == pytest.approx(best, rel=1e-9, abs=1e-12), name
        assert ours.metric is not None and ours.metric * unit == pytest.approx(best, rel=1e-6)
        if _heuristic(gen, ep) * unit < best * (1 - 1e-9):
            missed.append(name)
    assert missed, "the heuristic alone was already optimal here: the case tests nothing"


def test_the_exact_search_never_breaks_the_budget_and_never_loses_to_the_heuristic(
        tmp_path: Path) -> None:
    """Budgets from nothing to everything on one field: the route replays, and collects at least
    what the heuristic alone collects."""
    base = _instance((3, 3, "M1", 30.0, "grid", False), tmp_path)
    home = float(base.dist[4, base.gen.home]) / P.UNIT
    for extra in (0.0, 3.0, 7.5, 15.0, 30.0, 80.0):
        budget = home + extra
        ep = CoverageEpisode(4, base.ep.home, {0}, np.where(np.arange(9) == 0, 0.0, base.ep.uncertainty),
                             budget)
        inst = P.instance("b", base.gen, ep)
        ours = P.solve_orienteer(inst.gen, ep)
        assert P.valid(inst, ours.order) == (True, ""), budget
        assert P.true_value(inst, ours.order) >= _heuristic(inst.gen, ep) - 1e-12


def test_best_subset_routes_the_best_affordable_set() -> None:
    rng = np.random.default_rng(4)
    n = 7
    pts = rng.uniform(0, 10, (n + 1, 2))
    d = np.linalg.norm(pts[:, None] - pts[None], axis=2)
    first, legs, last = d[0, 1:] + 1.0, d[1:, 1:] + 1.0, d[1:, 0]
    prize = rng.uniform(1, 2, n)
    values = np.array([sum(prize[j] for j in range(n) if m >> j & 1) for m in range(1 << n)])
    def cost(p: tuple[int, ...] | list[int]) -> float:
        if not p:
            return 0.0
        return float(first[p[0]] + sum(legs[a, b] for a, b in zip(p, p[1:])) + last[p[-1]])

    for limit in (0.0, 8.0, 20.0, 35.0, 100.0):
        got = best_subset(first, legs, last, 0.0, limit, 0, values)
        assert got is not None
        order, value, total = got
        assert cost(order) == pytest.approx(total) and total <= limit + 1e-9
        brute = max((sum(prize[list(s)]) for k in range(1, n + 1) for s in itertools.combinations(range(n), k)
                     if any(cost(p) <= limit for p in itertools.permutations(s))), default=0.0)
        assert value == pytest.approx(brute)
    # a required event is in the route even when it is not worth its detour
    worthless = np.where(np.arange(1 << n) & 8, 0.0, 1.0)
    assert best_subset(first, legs, last, 0.0, 100.0, 1 << 3, worthless) == ([3], 0.0, first[3] + last[3])
    assert best_subset(first, legs, last, 5.0, 1.0, 0, values) is None  # nothing fits, not even no event


def test_order_dependent_effects_are_not_taken_as_order_free() -> None:
    """Halving what is left commutes with halving it again; doubling it after halving does not
    (nor does a fact one event adds and another forbids)."""
    half = LinearExpr({1: 0.5})
    take = [NumericEffect(0, "increase", half), NumericEffect(1, "decrease", half)]
    events = [Action("a", numeric_eff=take), Action("b", numeric_eff=take),
              Action("c", numeric_eff=[NumericEffect(1, "assign", LinearExpr({1: 2}, 1))])]
    task = Task(facts=["(f)"], numeric_names=["(collected)", "(left)"], actions=events,
                init_numeric=[0, 1], metric="final-value", metric_expr=LinearExpr({0: -1}))
    gain = csr_matrix(np.array([[0.0, 0.5], [0.0, 0.5], [0.0, 0.0]]))
    f = _Flat.of(task, [0, 1, 2], gain, np.zeros(3))
    ok = commute(np.arange(3), 2, f.ptr, f.tv, f.sign, f.cptr, f.cvar, f.cval, f.const)
    assert ok[0, 1] and ok[1, 0] and not ok[0, 2] and not ok[2, 1]
    assert not facts_commute(Action("a", add=1), Action("b", neg_pre=1))
