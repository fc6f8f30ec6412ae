"""SIW against Fast Downward (lama-first) on the IPC-style instances of issue 13; prints the figures.

    .venv/bin/python tests/planners/bench_ipc.py [--timeout 60] [--json]

Both engines go through unified-planning (FD in its own process, as the bridge runs it; SIW in
this one, after a warm-up). Reported per instance: wall seconds, plan length (unit costs), the
ratios SIW / FD, and whether unified-planning's validator accepts each plan. Targets: time within
10x and cost within 1.2x of FD's.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import unified_planning.shortcuts as ups
from unified_planning.engines.plan_validator import SequentialPlanValidator
from unified_planning.io import PDDLReader

sys.path.insert(0, str(Path(__file__).parent))
import ipc  # noqa: E402

import planners  # noqa: E402,F401  (registers siw)
from planners.search import warm_up  # noqa: E402

INSTANCES = {
    "blocksworld-25": ipc.blocksworld(25, seed=0),
    "blocksworld-35": ipc.blocksworld(35, seed=1),
    "gripper-60": ipc.gripper(60),
    "logistics-6x4-12": ipc.logistics(6, 4, 12, 2, seed=0),
    "logistics-8x4-20": ipc.logistics(8, 4, 20, 3, seed=1),
}


def run(engine: str, texts: tuple[str, str], timeout: float) -> dict:
    """Solve one instance with ``engine``: seconds, status, plan length, validity."""
    problem = PDDLReader().parse_problem_string(*texts)
    start = time.perf_counter()
    with ups.OneshotPlanner(name=engine) as planner:
        result = planner.solve(problem, timeout=timeout)
    seconds = time.perf_counter() - start
    plan = result.plan
    valid = plan is not None and SequentialPlanValidator().validate(problem, plan).status.name == "VALID"
    return {"status": result.status.name, "seconds": round(seconds, 3),
            "length": len(plan.actions) if plan is not None else None, "valid": valid}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    ups.get_environment().credits_stream = None
    warm_up()
    rows = []
    for name, texts in INSTANCES.items():
        fd = run("fast-downward", texts, args.timeout)
        siw = run("siw", texts, args.timeout)
        row = {"instance": name, "fd": fd, "siw": siw}
        if fd["length"] and siw["length"]:
            row["time_ratio"] = round(siw["seconds"] / fd["seconds"], 2)
            row["cost_ratio"] = round(siw["length"] / fd["length"], 3)
        rows.append(row)
    if args.json:
        print(json.dumps(rows, indent=1))
        return
    print(f"{'instance':18} {'FD s':>7} {'FD len':>6} {'SIW s':>7} {'SIW len':>7} {'time x':>7} "
          f"{'cost x':>7} valid")
    for r in rows:
        fd, siw = r["fd"], r["siw"]
        print(f"{r['instance']:18} {fd['seconds']:7.2f} {fd['length'] or '-':>6} {siw['seconds']:7.2f} "
              f"{siw['length'] or siw['status']:>7} {r.get('time_ratio', '-'):>7} "
              f"{r.get('cost_ratio', '-'):>7} {fd['valid']}/{siw['valid']}")


if __name__ == "__main__":
    main()
