"""``uavmap bench mission``: whole missions on the paper's field, with the per-phase time split.

Target (issue 4): one planning-strategy mission on the 425-plot field to the 4500 m budget in <= 5 s
with our engine. ``planning`` (every episode an engine's plan) and ``planning-choice`` (the default
before it) are flown side by side in one run, so their ratio is measured on one machine state. The
first mission of a process also pays numba's cache load and the domain parse; it is reported apart
("cold") from the following ones ("warm").
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from typing import Any

from uavmap.mission import MissionConfig, run_mission
from uavmap.mission.strategies import strategy_class

ROWS = (("planning", None, "paper"), ("planning-choice", None, "paper"), ("planning", None, "hover"),
        ("planning-choice", None, "hover"), ("planning-tour", None, "hover"),
        ("planning-sweep", None, "hover"), ("planning-paper", "siw", "paper"),
        ("planning-paper", "siw", "hover"), ("greedy-constrained", None, "paper"), ("static", None, "paper"),
        ("random", None, "paper"))


def run(args: argparse.Namespace) -> int:
    """Fly whole missions per strategy and cost model and print their times and map quality."""
    seeds = range(1 if args.quick else max(1, args.seeds))
    t = time.perf_counter()
    run_mission(MissionConfig(seed=0, budget_m=300.0))
    cold = time.perf_counter() - t
    rows: list[dict[str, Any]] = []
    for strategy, planner, cost_model in ROWS:
        results = [run_mission(MissionConfig(seed=s, strategy=strategy, planner=planner,
                                             cost_model=cost_model)) for s in seeds]
        timings = {k: statistics.mean(r.timings[k] for r in results)
                   for k in ("total", "belief", "gains", "planning", "flight")}
        rows.append({"strategy": strategy, "cost_model": cost_model, "missions": len(results),
                     "observed": statistics.mean(len(r.observed) for r in results),
                     "distance_m": statistics.mean(r.distance_m for r in results),
                     "replans": statistics.mean(r.replans for r in results)
                     if strategy_class(strategy).counts_replans else None,
                     "ces": statistics.mean(r.ces for r in results),
                     "eps_per_plot": statistics.mean(r.eps_per_plot for r in results),
                     "seconds": timings})
    ratio = default_ratio(rows)
    if args.json:
        print(json.dumps({"cold_start_s": cold, "rows": rows, "planning_over_choice": ratio}, indent=1))
        return 0
    print(f"missions on the paper's 425-plot M1 field, 4500 m budget, {len(seeds)} seed(s) each")
    print(f"first (cold) short mission in this process: {cold:.2f} s (numba cache load, domain parse)\n")
    head = (f"{'strategy':<20}{'cost':<7}{'obs':>6}{'dist m':>9}{'replans':>8}{'CES':>7}{'eps/N':>7}"
            f"{'total s':>9}{'belief':>8}{'gains':>8}{'plan':>8}{'flight':>8}")
    print(head)
    print("-" * len(head))
    for r in rows:
        s = r["seconds"]
        replans = "-" if r["replans"] is None else f"{r['replans']:.1f}"
        print(f"{r['strategy']:<20}{r['cost_model']:<7}{r['observed']:>6.0f}{r['distance_m']:>9.0f}"
              f"{replans:>8}{r['ces']:>7.3f}{r['eps_per_plot']:>7.3f}{s['total']:>9.2f}"
              f"{s['belief']:>8.2f}{s['gains']:>8.2f}{s['planning']:>8.2f}{s['flight']:>8.2f}")
    if ratio is not None:
        print(f"\nplanning / planning-choice, total s over both cost models: {ratio:.2f}x (target <= 2x)")
    return 0


def default_ratio(rows: list[dict[str, Any]]) -> float | None:
    """Total seconds of ``planning`` over ``planning-choice``, summed over the cost models both flew."""
    total: dict[tuple[str, str], float] = {(r["strategy"], r["cost_model"]): r["seconds"]["total"]
                                           for r in rows}
    models = [c for s, c in total if s == "planning" and ("planning-choice", c) in total]
    if not models:
        return None
    ours = sum(total["planning", c] for c in models)
    return ours / max(1e-9, sum(total["planning-choice", c] for c in models))
