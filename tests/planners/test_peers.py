"""``uavmap bench peers``: our ``orienteer`` against OR-tools, PyVRP and UP's OversubscriptionPlanner.

Real episode problems of the default mission (small fields), real solvers: every route any of them
returns must replay within the budget and the way home; the engine must equal the optimum the
OversubscriptionPlanner (over ENHSP) proves on a tiny episode, and the exact optimum of the bench's
own dynamic programme must equal brute force.
"""

from __future__ import annotations

import itertools
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from uavmap.bench import peers as P

pytest.importorskip("ortools")
pytest.importorskip("pyvrp")

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def small(tmp_path_factory: pytest.TempPathFactory) -> list[P.Instance]:
    """Two episodes of a 6 x 5 mission: the first, and after 4 observations (the UAV away from home)."""
    return P.mission_instances(P.Spec(6, 5, "M1", "paper", 70.0, (0, 4)), tmp_path_factory.mktemp("f"))


def test_every_route_replays_within_budget(small: list[P.Instance]) -> None:
    first, mid = small
    assert mid.ep.position != mid.gen.home and mid.ep.observed  # a mid-mission state
    for inst in small:
        assert 10 <= len(inst.candidates) <= 30
        r = P.routing(inst)
        gen, ep, scale = P.additive(inst)
        routes = {"orienteer (a)": P.solve_orienteer(gen, ep),
                  "orienteer (b)": P.solve_orienteer(inst.gen, inst.ep),
                  "ortools": P.solve_ortools(r, 0.3), "pyvrp": P.solve_pyvrp(r, 0.3)}
        for name, run in routes.items():
            assert run.valid and run.order, (inst.label, name, run.status)
            ok, why = P.valid(inst, run.order)
            assert ok, (inst.label, name, why)
            # the integer problem the peers see charges exactly what the replay charges
            loc = [0] + [2 + int(np.flatnonzero(r.plots == p)[0]) for p in run.order] + [1]
            length = sum(int(r.transit[a, b]) for a, b in zip(loc[:-1], loc[1:]))
            assert length <= r.budget, (inst.label, name)
            assert len(set(run.order)) == len(run.order)
        # the engine's own metric is what the bench's replay of its route collects
        a, b = routes["orienteer (a)"], routes["orienteer (b)"]
        assert a.metric is not None and b.metric is not None
        assert abs(a.metric * scale - P.additive_value(inst, a.order)) < 1e-6 * max(1.0, scale)
        assert abs(b.metric - P.true_value(inst, b.order)) < 1e-6
        # overlap: the true value of a route is below its additive value (shares overlap on M1)
        assert P.true_value(inst, b.order) < P.additive_value(inst, b.order)


def test_optimum_is_brute_force(tmp_path: Path) -> None:
    inst = P.mission_instances(P.Spec(3, 3, "M1", "paper", 60.0, (3,), seed=69, movement="grid"), tmp_path)[0]
    r = P.routing(inst)
    best, chosen, heavier = P.optimum(r)
    n = len(r.plots)
    brute, route = 0, []
    for k in range(n + 1):
        for subset in itertools.combinations(range(n), k):
            prize = sum(int(r.prize[j]) for j in subset)
            if prize <= brute:
                continue
            for perm in itertools.permutations(subset):
                loc = [0] + [2 + j for j in perm] + [1]
                if sum(int(r.transit[a, b]) for a, b in zip(loc[:-1], loc[1:])) <= r.budget:
                    brute, route = prize, [int(r.plots[j]) for j in perm]
                    break
    assert best == brute and 0 < len(chosen) < n and sorted(chosen) == sorted(route)
    assert P.valid(inst, route) == (True, "")  # the optimum's best order flies within the budget
    ours = P.solve_orienteer(*P.additive(inst)[:2])
    assert sum(int(P.additive_prizes(inst)[p]) for p in ours.order) <= best


@pytest.mark.skipif(not P.installed()["enhsp"], reason="ENHSP (up-enhsp and Java) not installed")
def test_orienteer_equals_oversubscription_optimum(tmp_path: Path) -> None:
    inst = P.mission_instances(P.TINY_QUICK[0], tmp_path)[0]
    row = P.tiny(inst, P.installed())
    assert row["osp_status"] == "SOLVED_OPTIMALLY" and row["osp_valid"]
    assert row["osp"] == row["optimum"]  # UP's meta-engine and the dynamic programme agree
    assert row["ours"] == row["osp"]
    assert row["candidates"] >= 8 and row["heavier"] >= 1  # not every plot affordable: a choice


def test_missing_peer_is_a_column_not_a_crash(small: list[P.Instance],
                                              capsys: pytest.CaptureFixture[str]) -> None:
    have = {"ortools": False, "pyvrp": True, "enhsp": False}
    row = P.compare(small[1], None, have)
    assert row["a"]["ortools_eq"] is None and row["a"]["pyvrp_eq"] is not None
    P.print_tables([row], [], have, None)
    out = capsys.readouterr().out
    assert "not installed" in out and "ours / best peer" in out


@pytest.mark.slow
def test_bench_peers_quick_prints_its_tables() -> None:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    res = subprocess.run([sys.executable, "-m", "uavmap", "bench", "peers", "--quick"], capture_output=True,
                         text=True, env=env, timeout=120, cwd=ROOT)
    assert res.returncode == 0, res.stderr[-2000:]
    out = res.stdout
    for text in ("(a) ADDITIVE", "(b) TRUE", "ours / best peer, equal time",
                 "OversubscriptionPlanner ran on 1"):
        assert text in out, out
    assert "invalid" not in out
