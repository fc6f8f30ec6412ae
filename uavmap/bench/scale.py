"""``uavmap bench scale``: missions on fields of 425 to 40,000 plots, side by side, per strategy.

By default the default strategy (``planning``, the budget-aware tour) and ``planning-paper`` (the PDDL
strategy with the budget horizon); ``--strategies`` names others (``planning-sweep``, ``static``...)
and ``--fields`` a subset of the fields (``100x100`` ...).

Targets (issue 10): planning per episode <= 1 s median and <= 3 s max at every size; 100 x 100 at
9000 m in <= 30 s and <= 1 GB; 200 x 200 at 20000 m in <= 120 s and <= 2 GB; wall time per
observation at most linear in the plots.

Each field's mission runs in its own child process, so its peak memory (``ru_maxrss`` of the child)
is its own; the child first flies a short mission on the paper field to load numba's cache and
unified-planning, which the figures leave out. Planning time per episode is read from the mission's
journal: the wall time the strategy took to decide each episode (goal choice, tour or planner
calls, everything the UAV waits for between episodes).
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import resource
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

EXTRA_STRATEGY = "planning-paper"
"""Measured after the default strategy: the PDDL one (goals by expected gain, planned by SIW), with the
budget horizon."""
FIELDS = ((25, 17, 4500.0), (50, 50, 9000.0), (100, 100, 9000.0), (200, 200, 20000.0))
"""(width, height, budget in metres) of each field measured; 25 x 17 is the paper's field."""


def field_toml(width: int, height: int, folder: Path) -> str | None:
    """A field TOML of ``width x height`` 3 m plots in ``folder`` (``None``: the paper's own field)."""
    if (width, height) == (25, 17):
        return None
    path = folder / f"field-{width}x{height}.toml"
    path.write_text(f'[field]\nname = "grid-{width}x{height}"\nplot_size = 3.0\n'
                    f"width = {width}\nheight = {height}\n")
    return str(path)


def episode_seconds(journal: Path) -> list[dict[str, Any]]:
    """Per episode of a journal: the seconds the strategy took to decide it, and its goals."""
    from uavmap.mission import read_journal

    out = []
    for e in read_journal(journal):
        if e["event"] == "episode" and e.get("seconds") is not None:
            out.append({"seconds": float(e["seconds"]), "goals": len(e["goals"])})
    return out


def default_strategy() -> str:
    """The strategy measured first: ``planning-choice``, the default before the PDDL road (whose
    problem holds every plot and is bounded at :data:`uavmap.mission.coverage.ROAD_MAX_PLOTS`, below
    this benchmark's larger fields)."""
    return "planning-choice"


def measure(width: int, height: int, budget_m: float, seed: int, folder: str,
            strategy: str) -> dict[str, Any]:
    """One mission (hover cost model, SIW, direct movement) and its figures (in a child)."""
    from uavmap.mission import MissionConfig, run_mission

    for warm in dict.fromkeys((strategy, "planning-paper")):  # numba caches, unified-planning
        run_mission(MissionConfig(seed=0, budget_m=300.0, strategy=warm))
    journal = Path(folder) / f"journal-{strategy}-{width}x{height}-{seed}.jsonl"
    cfg = MissionConfig(field=field_toml(width, height, Path(folder)), seed=seed, cost_model="hover",
                        budget_m=budget_m, strategy=strategy)
    t, cpu = time.perf_counter(), time.process_time()
    r = run_mission(cfg, journal=journal)
    wall, cpu = time.perf_counter() - t, time.process_time() - cpu
    eps = episode_seconds(journal)
    plan = [e["seconds"] for e in eps] or [0.0]
    return {"strategy": strategy, "field": f"{width}x{height}", "plots": width * height, "budget_m": budget_m,
            "wall_s": wall, "cpu_s": cpu, "s_per_obs": wall / max(1, len(r.observed)),
            "plan_median_s": statistics.median(plan), "plan_max_s": max(plan),
            "episodes": len(eps), "max_goals": max((e["goals"] for e in eps), default=0),
            "gains_s": r.timings["gains"], "belief_s": r.timings["belief"],
            "planning_s": r.timings["planning"],
            "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
            "observed": len(r.observed), "distance_m": r.distance_m, "ces": r.ces,
            "prior_ces": r.prior_ces, "stop": r.stop_reason}


def _child(conn: Any, *args: Any) -> None:
    try:
        conn.send(measure(*args))
    except BaseException as e:  # noqa: BLE001 - reported in the parent's table
        conn.send({"error": f"{type(e).__name__}: {e}"})
    finally:
        conn.close()


def in_child(width: int, height: int, budget_m: float, seed: int, folder: str,
             strategy: str) -> dict[str, Any]:
    """:func:`measure` in a fresh (spawned) process, so peak memory is that mission's alone."""
    ctx = mp.get_context("spawn")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_child, args=(child, width, height, budget_m, seed, folder, strategy))
    proc.start()
    child.close()
    try:
        row = parent.recv()
    except EOFError:
        row = {"error": f"child died (exit code {proc.exitcode})"}
    proc.join()
    row.setdefault("field", f"{width}x{height}")
    row.setdefault("strategy", strategy)
    return dict(row)


def chosen(args: argparse.Namespace) -> tuple[list[str], list[tuple[int, int, float]]]:
    """The strategies and fields to measure (``--strategies``, ``--fields``, ``--quick``).

    Raises
    ------
    InputError
        For an unknown strategy or field.
    """
    from uavmap.errors import InputError
    from uavmap.mission.strategies import STRATEGIES

    names = list(getattr(args, "strategies", None) or dict.fromkeys((default_strategy(), EXTRA_STRATEGY)))
    for name in names:
        if name not in STRATEGIES:
            raise InputError(f"unknown strategy {name!r} (choose from {', '.join(STRATEGIES)})",
                             field="--strategies")
    known = {f"{w}x{h}": (w, h, b) for w, h, b in FIELDS}
    wanted = getattr(args, "fields", None)
    if wanted:
        for name in wanted:
            if name not in known:
                raise InputError(f"unknown field {name!r} (choose from {', '.join(known)})", field="--fields")
        return names, [known[n] for n in wanted]
    return names, list(FIELDS[:2] if args.quick else FIELDS)


def run(args: argparse.Namespace) -> int:
    names, fields = chosen(args)
    load = os.getloadavg()[0]
    rows = []
    with tempfile.TemporaryDirectory(prefix="uavmap-scale-") as folder:
        for w, h, budget in fields:
            for name in names:
                rows.append(in_child(w, h, budget, 0, folder, name))
    load_after = os.getloadavg()[0]
    if args.json:
        print(json.dumps({"load_average": [load, load_after], "rows": rows}, indent=1))
        return 0
    print(f"missions, hover cost model (observe = 20 m), SIW where a strategy plans with it, direct "
          f"movement, seed 0; one child process per mission; load average {load:.1f} before, "
          f"{load_after:.1f} after, on {os.cpu_count()} cores (cpu s: the mission's own processor time; "
          "plan: seconds to decide an episode)")
    head = (f"{'field':<9}{'strategy':<16}{'plots':>7}{'budget':>7}{'wall s':>8}{'cpu s':>7}{'s/obs':>7}"
            f"{'plan med':>9}{'plan max':>9}{'eps':>5}{'goals':>6}{'gains s':>8}{'belief s':>9}{'peak MB':>8}"
            f"{'obs':>5}{'CES':>7}{'prior':>7}")
    print(head)
    print("-" * len(head))
    for r in rows:
        if "error" in r:
            print(f"{r['field']:<9}{r['strategy']:<16} failed: {r['error']}")
            continue
        print(f"{r['field']:<9}{r['strategy']:<16}{r['plots']:>7}{r['budget_m']:>7.0f}{r['wall_s']:>8.1f}"
              f"{r['cpu_s']:>7.1f}{r['s_per_obs']:>7.3f}"
              f"{r['plan_median_s']:>9.2f}{r['plan_max_s']:>9.2f}{r['episodes']:>5}{r['max_goals']:>6}"
              f"{r['gains_s']:>8.1f}{r['belief_s']:>9.2f}{r['peak_mb']:>8.0f}{r['observed']:>5}"
              f"{r['ces']:>7.3f}{r['prior_ces']:>7.3f}")
    return 0
