"""``orienteer``'s local search on large episodes: it never returns a worse route, nor one over budget.

The moves' kernels are checked against brute force on random routes (or-opt never lengthens a
route; an exchange of a free event for one or two of the route's predicts the cost of the best
route it stands for), and the whole
polish on real episode problems of the default mission (both objectives, a first episode and a
hand-made mid-mission state): the route it returns replays within the budget and collects at least
what the route before it collected.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from planners.grounding import SHARED
from planners.orienteer import _exchanged, _or_opt_kernel, _swap_kernel, _Tour, _two_opt_kernel
from uavmap.bench import peers as P
from uavmap.pddl.coverage import CoverageEpisode


def _length(p: np.ndarray, s: np.ndarray) -> float:
    return float(sum(p[a, b] for a, b in zip(s[:-1], s[1:])))


@pytest.mark.parametrize("seed", range(6))
def test_or_opt_is_a_permutation_that_never_lengthens_the_route(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = int(rng.integers(5, 40))
    p = rng.uniform(1, 10, (n, n))
    if seed % 2:
        p = np.linalg.norm(rng.uniform(0, 10, (n, 2))[:, None] - rng.uniform(0, 10, (n, 2))[None], axis=2)
    if seed % 3 == 0:
        p[:, -1] = 0.0  # an open route: the leg into the free end costs nothing
    for start in (np.arange(n), _two_opt_kernel(np.ascontiguousarray(p))):
        q = np.ascontiguousarray(p[np.ix_(start, start)])
        s = _or_opt_kernel(q)
        assert sorted(s.tolist()) == list(range(n)) and s[0] == 0 and s[-1] == n - 1
        assert _length(q, s) <= _length(q, np.arange(n)) + 1e-9
    assert _length(p, _or_opt_kernel(np.ascontiguousarray(p))) < _length(p, np.arange(n)) - 1e-9


@pytest.mark.parametrize("closed", [True, False])
@pytest.mark.parametrize("span", [1, 2])
def test_an_exchange_costs_what_its_best_route_costs(closed: bool, span: int) -> None:
    rng = np.random.default_rng(7 if closed else 8)
    places = 40
    pts = rng.uniform(0, 20, (places, 2))
    d = np.linalg.norm(pts[:, None] - pts[None], axis=2)
    place = np.arange(1, places)  # event i at place i + 1; place 0 the start and end
    cost = rng.uniform(0, 2, len(place))
    route = [int(i) for i in rng.choice(len(place), 12, replace=False)]
    free = np.array([i for i in range(len(place)) if i not in route])
    tour = _Tour.following(d, place, 0, 0, closed, route, cost)
    limit = tour.total + 3.0
    rp = np.concatenate([[0], place[route], [0]]).astype(np.int64)
    movable = np.ones(len(route), dtype=np.bool_)
    movable[4] = False
    gain, edge, more = _swap_kernel(d, rp, closed, place[free], cost[free], np.ones(len(free)),
                                    cost[route], np.zeros(len(route)), movable, tour.total, limit, span)
    fits = 0
    for a, u in enumerate(free.tolist()):
        for k in range(len(route)):
            if k + span > len(route):
                assert gain[a, k] == -np.inf
                continue
            rest = route[:k] + route[k + span:]
            best = min(_Tour.following(d, place, 0, 0, closed, rest[:j] + [u] + rest[j:], cost).total
                       for j in range(len(rest) + 1))
            if not movable[k:k + span].all():
                assert gain[a, k] == -np.inf
            elif best <= limit + 1e-9:
                fits += 1
                assert np.isfinite(gain[a, k])
                assert tour.total + more[a, k] == pytest.approx(best)
                got = _exchanged(route, k, u, int(edge[a, k]), span)
                assert _Tour.following(d, place, 0, 0, closed, got, cost).total == pytest.approx(best)
            else:
                assert gain[a, k] == -np.inf
    assert 0 < fits < len(free) * (len(route) - span)


# (width, height, model, cost model, budget, mid-mission state)
CASES = [(9, 7, "M1", "paper", 150.0, False), (9, 7, "M1", "paper", 150.0, True),
         (10, 8, "M2", "hover", 400.0, False)]


@pytest.fixture(scope="module")
def episodes(tmp_path_factory: pytest.TempPathFactory) -> list[P.Instance]:
    out = []
    for w, h, model, cost_model, budget, mid in CASES:
        spec = P.Spec(w, h, model, cost_model, budget, (0,))
        inst = P.mission_instances(spec, tmp_path_factory.mktemp("f"))[0]
        if mid:
            seen = set(range(0, w * h, 5))
            u = np.where(np.isin(np.arange(w * h), sorted(seen)), 0.0, inst.ep.uncertainty)
            ep = CoverageEpisode(w * h // 2, inst.ep.home, seen, u, 0.6 * budget)
            inst = P.instance("mid", inst.gen, ep)
        out.append(inst)
    return out


def test_polish_never_returns_a_worse_route_nor_one_over_budget(episodes: list[P.Instance]) -> None:
    from planners.orienteer import Route

    gains = []
    for inst in episodes:
        assert len(inst.candidates) > 14  # past the exact search: the heuristic's own route
        problems = ((P.additive(inst)[:2], P.additive_value), ((inst.gen, inst.ep), P.true_value))
        for (gen, ep), value in problems:
            problem = gen.problem(ep)
            task = SHARED.domain(problem).episode(problem)
            route = Route.of(task)
            got = {}
            for polish in (False, True):
                route.polish = polish
                log: list[str] = []
                plan = route.plan(task, time.perf_counter() + 30.0, log)
                assert route.check(task, plan) == (True, "")
                order = [int(task.actions[i].args[0][1:]) for i in plan if task.actions[i].name == "observe"]
                assert P.valid(inst, order) == (True, "")  # the mission's own replay: budget, way home
                got[polish] = value(inst, order)
                assert any("polish" in m for m in log) == polish
            assert got[True] >= got[False] - 1e-12
            gains.append(got[True] - got[False])
    assert max(gains) > 1e-6, "the polish improved no route here: the cases test nothing"
