"""``uavmap bench planners``: the same episodes through every installed engine, side by side.

Episodes: the paper's field (425 plots), model M1, 21 goals by expected quality gain, one episode per
seed (:func:`uavmap.mission.first_episode.first_episode`), both movement models. Per engine: wall time of
:meth:`uavmap.planning.Planner.plan` (the first call includes grounding/parsing; later calls are
reported separately when the engine re-uses it), the plan's metres, and its ratio to the reference:
SymK's optimum where it finishes within the cap (cost variant: no budget, so a lower bound when the
budget binds) and, on the direct model, LKH (elkai) on the open tour position -> goals.

Then the bridge's own cost per episode with our engine, old way against new way in the same run
(:func:`bridge_split`): building the UP problem (``reference_problem``, every expression made anew,
against ``problem``, from per-mission cached pieces), solving it, validating the plan (on the whole
problem against the plan's objects only).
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


def _timed(fn: Any, *args: Any) -> tuple[Any, float]:
    t = time.perf_counter()
    out = fn(*args)
    return out, time.perf_counter() - t


def bridge_split(field: Any, movement: str, states: list[Any], engine: str = "siw") -> list[dict[str, Any]]:
    """Seconds per episode of build / solve / validate, the old way and the new way, side by side.

    Parameters
    ----------
    field : Field
        The field.
    movement : str
        The movement model.
    states : list of EpisodeState
        The episodes (each is run both ways; the first call of each way warms the caches up and is
        timed like the others).
    engine : str
        An in-process engine (ours).

    Returns
    -------
    list of dict
        One row per way: ``{"movement", "way", "build_s", "solve_s", "validate_s", "total_s",
        "valid"}`` (means over the episodes; ``valid``: every plan validated).
    """
    from uavmap.planning import Planner, solve_in_process, validate

    planner = Planner(field, engine=engine, movement=movement, fallbacks=())
    gen = planner.generator(planner.variant_for(engine) or "numeric")
    solver = planner._instance(engine)
    ways = {"old": (gen.reference_problem, False), "new": (gen.problem, True)}
    sums = {w: [0.0, 0.0, 0.0] for w in ways}
    valid = {w: True for w in ways}
    for st in states:
        for way, (build, restrict) in ways.items():
            pb, tb = _timed(build, st)
            out, ts = _timed(solve_in_process, solver, pb, DEFAULT_CAP_S)
            tv = 0.0
            if out.plan is not None:
                (ok, _, _), tv = _timed(validate, pb, out.plan, restrict)
                valid[way] = valid[way] and ok
            for i, x in enumerate((tb, ts, tv)):
                sums[way][i] += x
    planner.close()
    n = max(1, len(states))
    return [{"movement": movement, "way": w, "build_s": round(s[0] / n, 4),
             "solve_s": round(s[1] / n, 4), "validate_s": round(s[2] / n, 4),
             "total_s": round(sum(s) / n, 4), "valid": valid[w]} for w, s in sums.items()]


def run(args: argparse.Namespace) -> int:
    """Print (or ``--json``) time, cost and cost ratio per engine, movement and seed."""
    from uavmap.mission.first_episode import first_episode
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
                row: dict[str, Any] = {"movement": movement, "seed": seed, "engine": name,
                                       "status": r.status,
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
    split = [r for mv in ("direct", "grid") if "siw" in installed
             for r in bridge_split(episodes[0][0], mv, [st for _, st in episodes])]
    if args.json:
        print(json.dumps(rows + [{"kind": "bridge-split", **r} for r in split], indent=2))
        return 0
    print(f"planners: paper field (425 plots), M1, {N_GOALS} goals, budget {BUDGET_M:g} m, "
          f"seeds {seeds}; ratio = cost / reference (SymK optimum, else LKH on direct)")
    head = f"{'movement':<8} {'seed':>4} {'engine':<14} {'status':<10} {'time s':>8} {'again s':>8} " \
           f"{'cost m':>8} {'goals':>5} {'ref':>5} {'ref m':>8} {'ratio':>6}"
    print(head)
    def f(v: Any, w: int, fmt: str = "") -> str:
        return f"{'-' if v is None else format(v, fmt):>{w}}"

    for rec in rows:
        print(f"{rec['movement']:<8} {rec['seed']:>4} {rec['engine']:<14} {rec['status']:<10} "
              f"{f(rec['seconds'], 8, '.2f')} {f(rec.get('again_s'), 8, '.3f')} "
              f"{f(rec['cost_m'], 8, '.1f')} {rec['goals']:>5} {rec['reference'] or '-':>5} "
              f"{f(rec['ref_m'], 8, '.1f')} {f(rec['ratio'], 6, '.3f')}")
    if split:
        print("\nbridge, siw, seconds per episode (old: plain build + whole-problem validation; "
              "new: cached build + plan-object validation)")
        print(f"{'movement':<8} {'way':<4} {'build':>7} {'solve':>7} {'validate':>9} {'total':>7} valid")
        for sp in split:
            print(f"{sp['movement']:<8} {sp['way']:<4} {sp['build_s']:>7.3f} {sp['solve_s']:>7.3f} "
                  f"{sp['validate_s']:>9.3f} {sp['total_s']:>7.3f} {sp['valid']}")
    return 0
