"""``uavmap bench scale``: missions on fields of 425 to a million plots, side by side, per strategy.

By default the default strategy (``planning``, the PDDL road) beside the former default
(``planning-choice``, the budget-aware tour or sweep) with their ratio, and ``planning-paper`` (the
paper's PDDL strategy with the budget horizon) on fields of at most 40,000 plots; ``--strategies``
names others (``planning-sweep``, ``static``...)
and ``--fields`` a subset of the fields (``100x100`` ...).

Targets (issue 10): planning per episode <= 1 s median and <= 3 s max at every size; 100 x 100 at
9000 m in <= 30 s and <= 1 GB; 200 x 200 at 20000 m in <= 120 s and <= 2 GB; wall time per
observation at most linear in the plots. Issue 27: 1000 x 1000 plots of 1 m (100 ha) at 20000 m in
<= 60 s and <= 2 GB, <= 2 s per decision and <= 5 s for the first one (see ``docs/scale.md``).

The fields are rectangles of 3 m plots, except 1000 x 1000 (1 m); ``--plot-size`` sets another size
for every field measured (the paper's own field is flown only at 3 m). The wall time includes the
simulated ground truth (one Gibbs map of the model, :func:`uavmap.mission.executor.truth_map`), which
a real mission does not have; its seconds are shown apart (``truth s``).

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
EXTRA_MAX_PLOTS = 40_000
"""Fields of more plots fly :data:`EXTRA_STRATEGY` only when ``--strategies`` names it."""

FIELDS = ((25, 17, 4500.0, 3.0), (50, 50, 9000.0, 3.0), (100, 100, 9000.0, 3.0), (200, 200, 20000.0, 3.0),
          (1000, 1000, 20000.0, 1.0))
"""(width, height, budget in metres, plot size in metres) of each field measured; 25 x 17 is the paper's
field, 1000 x 1000 a 100-hectare field at 1 m (``examples/field_100ha.toml``)."""


def field_toml(width: int, height: int, folder: Path, plot_size: float = 3.0) -> str | None:
    """A field TOML of ``width x height`` plots of ``plot_size`` m in ``folder`` (``None``: the paper's
    own field, 25 x 17 plots of 3 m)."""
    if (width, height, plot_size) == (25, 17, 3.0):
        return None
    path = folder / f"field-{width}x{height}-{plot_size:g}m.toml"
    path.write_text(f'[field]\nname = "grid-{width}x{height}"\nplot_size = {plot_size:g}\n'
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


DEFAULT_STRATEGIES = ("planning", "planning-choice")
"""Measured first, side by side: the default (the PDDL road; above
:data:`uavmap.mission.coverage.WINDOWED_ABOVE` plots each episode a window of the field) and the
default before it, whose ratio issue 22 bounds (200 x 200 within 2x)."""


def default_strategy() -> str:
    """The strategy measured first: the default, ``planning``."""
    return DEFAULT_STRATEGIES[0]


def measure(width: int, height: int, budget_m: float, seed: int, folder: str,
            strategy: str, plot_size: float = 3.0) -> dict[str, Any]:
    """One mission (hover cost model, SIW, direct movement) and its figures (in a child)."""
    from uavmap.mission import MissionConfig, executor, run_mission

    for warm in dict.fromkeys((strategy, "planning-paper")):  # numba caches, unified-planning
        run_mission(MissionConfig(seed=0, budget_m=300.0, strategy=warm))
    journal = Path(folder) / f"journal-{strategy}-{width}x{height}-{seed}.jsonl"
    cfg = MissionConfig(field=field_toml(width, height, Path(folder), plot_size), seed=seed,
                        cost_model="hover", budget_m=budget_m, strategy=strategy)
    truth_s = [0.0]
    simulate = executor.truth_map

    def timed_truth(*a: Any, **kw: Any) -> Any:  # the simulator's ground truth, timed apart
        t0 = time.perf_counter()
        try:
            return simulate(*a, **kw)
        finally:
            truth_s[0] += time.perf_counter() - t0

    executor.truth_map = timed_truth  # type: ignore[assignment]
    try:
        t, cpu = time.perf_counter(), time.process_time()
        r = run_mission(cfg, journal=journal)
        wall, cpu = time.perf_counter() - t, time.process_time() - cpu
    finally:
        executor.truth_map = simulate  # type: ignore[assignment]
    eps = episode_seconds(journal)
    plan = [e["seconds"] for e in eps] or [0.0]
    return {"strategy": strategy, "field": f"{width}x{height}", "plot_size_m": plot_size,
            "plots": width * height, "budget_m": budget_m,
            "wall_s": wall, "cpu_s": cpu, "truth_s": truth_s[0],
            "s_per_obs": wall / max(1, len(r.observed)),
            "plan_first_s": plan[0], "plan_median_s": statistics.median(plan), "plan_max_s": max(plan),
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
             strategy: str, plot_size: float = 3.0) -> dict[str, Any]:
    """:func:`measure` in a fresh (spawned) process, so peak memory is that mission's alone."""
    ctx = mp.get_context("spawn")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_child,
                       args=(child, width, height, budget_m, seed, folder, strategy, plot_size))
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


def chosen(args: argparse.Namespace) -> tuple[list[str], list[tuple[int, int, float, float]]]:
    """The strategies and fields to measure (``--strategies``, ``--fields``, ``--quick``, ``--plot-size``).

    Raises
    ------
    InputError
        For an unknown strategy or field.
    """
    from uavmap.errors import InputError
    from uavmap.mission.strategies import STRATEGIES

    names = list(getattr(args, "strategies", None) or dict.fromkeys((*DEFAULT_STRATEGIES, EXTRA_STRATEGY)))
    for name in names:
        if name not in STRATEGIES:
            raise InputError(f"unknown strategy {name!r} (choose from {', '.join(STRATEGIES)})",
                             field="--strategies")
    known = {f"{w}x{h}": (w, h, b, s) for w, h, b, s in FIELDS}
    wanted = getattr(args, "fields", None)
    size = getattr(args, "plot_size", None)
    if size is not None and not (0.1 <= size <= 100.0):
        raise InputError(f"must be between 0.1 and 100 m, got {size:g}", field="--plot-size")
    if wanted:
        for name in wanted:
            if name not in known:
                raise InputError(f"unknown field {name!r} (choose from {', '.join(known)})", field="--fields")
        fields = [known[n] for n in wanted]
    else:
        fields = list(FIELDS[:2] if args.quick else FIELDS)
    return names, [(w, h, b, s if size is None else float(size)) for w, h, b, s in fields]


def run(args: argparse.Namespace) -> int:
    """Fly missions on fields of growing size, one child process each, and print time and memory."""
    names, fields = chosen(args)
    load = os.getloadavg()[0]
    rows = []
    with tempfile.TemporaryDirectory(prefix="uavmap-scale-") as folder:
        for w, h, budget, size in fields:
            for name in names:
                if name == EXTRA_STRATEGY and w * h > EXTRA_MAX_PLOTS and not getattr(args, "strategies",
                                                                                      None):
                    continue  # not by default on a million plots (its candidates are not bounded there)
                rows.append(in_child(w, h, budget, 0, folder, name, size))
    load_after = os.getloadavg()[0]
    if args.json:
        print(json.dumps({"load_average": [load, load_after], "rows": rows}, indent=1))
        return 0
    print(f"missions, hover cost model (observe = 20 m), SIW where a strategy plans with it, direct "
          f"movement, seed 0; one child process per mission; load average {load:.1f} before, "
          f"{load_after:.1f} after, on {os.cpu_count()} cores (cpu s: the mission's own processor time; "
          "plan: seconds to decide an episode; truth s: the simulated ground truth, part of wall s)")
    head = (f"{'field':<10}{'plot':>5}{'strategy':<16}{'plots':>8}{'budget':>7}{'wall s':>8}{'cpu s':>7}"
            f"{'truth s':>8}{'s/obs':>7}{'plan 1st':>9}{'plan med':>9}{'plan max':>9}{'eps':>5}{'goals':>6}"
            f"{'gains s':>8}{'belief s':>9}{'peak MB':>8}{'obs':>5}{'CES':>7}{'prior':>7}")
    print(head)
    print("-" * len(head))
    for r in rows:
        if "error" in r:
            print(f"{r['field']:<10}{'':>5}{r['strategy']:<16} failed: {r['error']}")
            continue
        print(f"{r['field']:<10}{r['plot_size_m']:>4g}m {r['strategy']:<15}{r['plots']:>8}"
              f"{r['budget_m']:>7.0f}"
              f"{r['wall_s']:>8.1f}{r['cpu_s']:>7.1f}{r['truth_s']:>8.1f}{r['s_per_obs']:>7.3f}"
              f"{r['plan_first_s']:>9.2f}{r['plan_median_s']:>9.2f}{r['plan_max_s']:>9.2f}{r['episodes']:>5}"
              f"{r['max_goals']:>6}"
              f"{r['gains_s']:>8.1f}{r['belief_s']:>9.2f}{r['peak_mb']:>8.0f}{r['observed']:>5}"
              f"{r['ces']:>7.3f}{r['prior_ces']:>7.3f}")
    for line in ratios(rows):
        print(line)
    return 0


def ratios(rows: list[dict[str, Any]]) -> list[str]:
    """One line per field measured with both :data:`DEFAULT_STRATEGIES`: wall and processor time of
    the first over the second, in the same run."""
    a, b = DEFAULT_STRATEGIES
    by = {(r["field"], r["strategy"]): r for r in rows if "error" not in r}
    out = []
    for (fld, name), r in by.items():
        other = by.get((fld, b))
        if name == a and other is not None and other["wall_s"] > 0 and other["cpu_s"] > 0:
            out.append(f"{fld}: {a} / {b}: wall {r['wall_s'] / other['wall_s']:.1f}x, "
                       f"cpu {r['cpu_s'] / other['cpu_s']:.1f}x, CES {r['ces'] - other['ces']:+.3f}")
    return out
