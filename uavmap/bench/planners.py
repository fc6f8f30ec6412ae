"""``uavmap bench planners``: the same episodes through every installed engine, side by side.

Episodes: the paper's field (425 plots), model M1, 21 goals by expected quality gain, one episode per
seed (:func:`uavmap.pddl.first_episode`), both movement models. Per engine: wall time of
:meth:`uavmap.planning.Planner.plan` (the first call includes grounding/parsing; later calls are
reported separately when the engine re-uses it), the plan's metres, and its ratio to the reference:
SymK's optimum where it finishes within the cap (cost variant: no budget, so a lower bound when the
budget binds) and, on the direct model, LKH (elkai) on the open tour position -> goals.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from typing import Any

ENGINE_CAP_S = {"symk": 60.0, "enhsp": 30.0}
"""Per-call time caps, seconds (others: :data:`DEFAULT_CAP_S`)."""
DEFAULT_CAP_S = 30.0
QUICK_CAP_S = 10.0
BUDGET_M = 4500.0
N_GOALS = 21


def lkh_reference(planner: Any, state: Any) -> float:
    """Metres of LKH's (elkai) best open tour from the UAV over every goal, observations included.

    Observing a goal's neighbour instead is not considered, so this is a reference, not a bound.
    """
    import elkai
    import numpy as np

    gen = planner.generator("numeric")
    nodes = [state.position, *state.goals]
    n = len(nodes)
    scale = 10.0
    m = np.zeros((n + 1, n + 1), dtype=int)  # node n: dummy end, free to reach, free to leave to start
    for a in range(n):
        for b in range(n):
            if a != b:
                m[a, b] = int(round(gen.flight_m(nodes[a], nodes[b]) * scale))
    for a in range(1, n):
        m[a, n] = 0
    m[0, n] = 100_000
    m[n, 0] = 0
    for b in range(1, n):
        m[n, b] = 100_000
    tour = elkai.DistanceMatrix(m.tolist()).solve_tsp(runs=4)
    order = tour[:-1] if tour[0] == tour[-1] else tour
    i = order.index(0)
    order = order[i:] + order[:i]
    path = [nodes[k] for k in order if k != n]
    fly = sum(gen.flight_m(a, b) for a, b in zip(path, path[1:]))
    return fly + len(state.goals) * planner.obs_cost_m


def run(args: argparse.Namespace) -> int:
    """Print (or ``--json``) time, cost and cost ratio per engine, movement and seed."""
    from uavmap.pddl import first_episode
    from uavmap.planning import PRESETS, Planner, available_engines

    seeds = list(range(1 if args.quick else max(1, args.seeds)))
    installed = available_engines()
    engines = [e for e in PRESETS if e in installed and e != "iw"]
    rows: list[dict[str, Any]] = []
    episodes = [first_episode("M1", s, N_GOALS, BUDGET_M) for s in seeds]
    for movement in ("direct", "grid"):
        planners: dict[str, Planner] = {}
        for seed, (field, state) in zip(seeds, episodes):
            refs: dict[str, float] = {}
            if movement == "direct":
                p = planners.get("siw") or Planner(field, engine=engines[0], movement=movement,
                                                   fallbacks=())
                refs["lkh"] = lkh_reference(p, state)
            for name in engines:
                cap = QUICK_CAP_S if args.quick else ENGINE_CAP_S.get(name, DEFAULT_CAP_S)
                if name not in planners:
                    planners[name] = Planner(field, engine=name, movement=movement, fallbacks=(),
                                             timeout_s=cap)
                t = time.perf_counter()
                r = planners[name].plan(state)
                dt = time.perf_counter() - t
                row = {"movement": movement, "seed": seed, "engine": name, "status": r.status,
                       "seconds": round(dt, 3),
                       "cost_m": None if math.isnan(r.cost_m) else round(r.cost_m, 1),
                       "goals": len(r.goals), "variant": r.variant,
                       "message": r.message[:80]}
                if name in ("siw",) and r.status == "solved":
                    t = time.perf_counter()
                    planners[name].plan(state)
                    row["again_s"] = round(time.perf_counter() - t, 3)
                if name == "symk" and r.status == "solved" and len(r.goals) == N_GOALS:
                    refs["symk"] = r.cost_m
                rows.append(row)
            for row in rows:
                if row["movement"] == movement and row["seed"] == seed:
                    ref = refs.get("symk", refs.get("lkh"))
                    row["reference"] = "symk" if "symk" in refs else ("lkh" if "lkh" in refs else None)
                    row["ref_m"] = None if ref is None else round(ref, 1)
                    row["ratio"] = (round(row["cost_m"] / ref, 3) if ref and row["cost_m"] is not None
                                    and row["goals"] == N_GOALS else None)
                    if "lkh" in refs:
                        row["lkh_m"] = round(refs["lkh"], 1)
        for pl in planners.values():
            pl.close()
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    print(f"planners: paper field (425 plots), M1, {N_GOALS} goals, budget {BUDGET_M:g} m, "
          f"seeds {seeds}; ratio = cost / reference (SymK optimum, else LKH on direct)")
    head = f"{'movement':<8} {'seed':>4} {'engine':<14} {'status':<10} {'time s':>8} {'again s':>8} " \
           f"{'cost m':>8} {'goals':>5} {'ref':>5} {'ref m':>8} {'ratio':>6}"
    print(head)
    for r in rows:
        def f(v: Any, w: int, fmt: str = "") -> str:
            return f"{'-' if v is None else format(v, fmt):>{w}}"
        print(f"{r['movement']:<8} {r['seed']:>4} {r['engine']:<14} {r['status']:<10} "
              f"{f(r['seconds'], 8, '.2f')} {f(r.get('again_s'), 8, '.3f')} {f(r['cost_m'], 8, '.1f')} "
              f"{r['goals']:>5} {r['reference'] or '-':>5} {f(r['ref_m'], 8, '.1f')} "
              f"{f(r['ratio'], 6, '.3f')}")
    return 0
