"""``uavmap bench camera``: one planning episode with altitude choice on the paper's field, timed.

Target (issue 16): a planning episode with altitude choice (picture gains, goal choice, problem,
SIW, plan validation) on the 425-plot field in <= 0.5 s. Episodes are taken from real missions
(the ``rgb`` camera, hover cost model, 2000 m, M1 and M2, seeds 0..S-1); the covering lawnmower
pass each mission starts with is not a planning episode and is not counted (its journal says which
episodes were planned); the first mission of the process pays the domain parse and numba's cache
load and is reported apart ("cold").
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

from uavmap.mission import MissionConfig, run_mission
from uavmap.mission.journal import read_journal


def run(args: argparse.Namespace) -> int:
    """Time a camera planning episode and print its figures (a table, or JSON with ``--json``)."""
    seeds = range(1 if args.quick else max(1, args.seeds))
    t = time.perf_counter()
    run_mission(MissionConfig(strategy="planning", camera="rgb", cost_model="hover", budget_m=300.0))
    cold = time.perf_counter() - t
    rows: list[dict[str, Any]] = []
    for model in ("M1", "M2"):
        gains, plans, episodes = [], [], 0
        for s in seeds:
            with tempfile.TemporaryDirectory() as tmp:
                journal = Path(tmp) / "journal.jsonl"
                r = run_mission(MissionConfig(model=model, seed=s, strategy="planning", camera="rgb",
                                              cost_model="hover", budget_m=2000.0), journal=journal)
                # the covering pass is an episode without gains or planning: not counted
                episodes += max(1, sum(1 for e in read_journal(journal)
                                       if e["event"] == "episode" and e["source"] != "survey"))
            gains.append(r.timings["gains"])
            plans.append(r.timings["planning"])
        rows.append({"model": model, "missions": len(gains), "episodes": episodes,
                     "gains_s_per_episode": sum(gains) / episodes,
                     "plan_s_per_episode": sum(plans) / episodes,
                     "episode_s": (sum(gains) + sum(plans)) / episodes})
    if args.json:
        print(json.dumps({"cold_mission_s": cold, "rows": rows}))
        return 0
    print(f"first mission of the process (cold, 300 m): {cold:.2f} s")
    print(f"{'model':>5} {'missions':>8} {'episodes':>8} {'gains s/ep':>10} {'plan s/ep':>9} "
          f"{'episode s':>9}")
    for row in rows:
        print(f"{row['model']:>5} {row['missions']:>8d} {row['episodes']:>8d} "
              f"{row['gains_s_per_episode']:>10.3f} {row['plan_s_per_episode']:>9.3f} "
              f"{row['episode_s']:>9.3f}")
    print(f"mean episode: {statistics.mean(row['episode_s'] for row in rows):.3f} s (target <= 0.5 s)")
    return 0
