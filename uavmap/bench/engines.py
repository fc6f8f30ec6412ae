"""``uavmap bench engines``: engines side by side on a folder of PDDL benchmarks nobody here wrote.

    uavmap bench engines --folder ../shared/benchmarks/ipc2023-numeric --engines siw enhsp \\
        --instances pfile1 pfile2 --timeout 60

A folder holds either one domain per sub-folder with ``domain.pddl`` and ``instances/*.pddl`` (the
IPC 2023 numeric track's layout) or one instance per sub-folder with ``domain.pddl`` and
``problem.pddl`` (Fast Downward's benchmark collection). Every (engine, instance) runs alone, one
after the other, in a fresh Python process (so a crash, a memory blow-up or an overrun stays there),
through unified-planning's ``OneshotPlanner`` with the same limit; ``seconds`` is the wall time of
``solve`` (parsing excluded). Every plan is checked by unified-planning's ``SequentialPlanValidator``;
a plan it refuses only because a write-only fluent (``total-cost`` without a metric) has no
initial value is checked again with that fluent at 0, the IPC convention, and counted as valid
"by convention" (``valid0``). Coverage counts valid plans only. Cost is the metric's value, else
the plan's length.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

DEFAULT_ENGINES = ("siw", "enhsp")
GRACE_S = 60.0
"""Seconds a run may take beyond its limit (start-up, validation) before its process is killed."""


def instances(folder: Path, names: list[str] | None = None) -> list[tuple[str, Path, Path]]:
    """``(label, domain, problem)`` of every instance under ``folder`` (see the module docstring).

    Parameters
    ----------
    folder : Path
        A benchmark folder.
    names : list of str, optional
        Instance file stems to keep (``pfile1``); default all.

    Returns
    -------
    list of (str, Path, Path)
        Sorted by domain, then instance number.
    """
    def number(p: Path) -> tuple[int, str]:
        digits = "".join(c for c in p.stem if c.isdigit())
        return (int(digits) if digits else 0, p.stem)

    out = []
    for sub in sorted(p for p in folder.iterdir() if p.is_dir()):
        domain = sub / "domain.pddl"
        if not domain.is_file():
            continue
        if (sub / "instances").is_dir():
            for prob in sorted((sub / "instances").glob("*.pddl"), key=number):
                if names is None or prob.stem in names:
                    out.append((f"{sub.name}/{prob.stem}", domain, prob))
        elif (sub / "problem.pddl").is_file() and names is None:
            out.append((sub.name, domain, sub / "problem.pddl"))
    return out


def solve_one(engine: str, domain: Path, problem: Path, timeout: float) -> dict[str, Any]:
    """Read, solve with ``engine`` through unified-planning, validate: one result row.

    Parameters
    ----------
    engine : str
        A unified-planning engine name (ours are registered by ``import planners``).
    domain, problem : Path
        The PDDL pair.
    timeout : float
        The limit given to ``solve``, seconds.

    Returns
    -------
    dict
        ``status``, ``seconds`` (of ``solve``), ``length``, ``cost``, ``valid``, ``valid0``, ``message``.
    """
    import unified_planning.shortcuts as ups
    from unified_planning.io import PDDLReader

    import planners  # noqa: F401  (registers siw)

    ups.get_environment().credits_stream = None
    row: dict[str, Any] = {"status": "error", "seconds": None, "length": None, "cost": None,
                           "valid": False, "valid0": False, "message": ""}
    try:
        pb = PDDLReader().parse_problem(str(domain), str(problem))
    except Exception as e:  # noqa: BLE001 - a reader's refusal is a result
        row.update(status="unreadable", message=" ".join(str(e).split())[:160])
        return row
    try:
        with ups.OneshotPlanner(name=engine) as planner:
            planner.error_on_failed_checks = False
            t = time.perf_counter()
            res = planner.solve(pb, timeout=timeout)
            row["seconds"] = round(time.perf_counter() - t, 3)
    except Exception as e:  # noqa: BLE001
        row["message"] = " ".join(str(e).split())[:160]
        return row
    row["status"] = res.status.name.lower()
    errors = [m.message for m in res.log_messages or [] if m.level.name in ("ERROR", "WARNING")]
    row["message"] = " ".join(" ".join(errors).split())[:160]
    if res.plan is not None:
        row["length"] = len(res.plan.actions)
        row.update(_validity(pb, res.plan))
    return row


def _validity(problem: Any, plan: Any) -> dict[str, Any]:
    """``valid``, ``valid0`` (valid once write-only fluents without a value start at 0) and ``cost``."""
    from unified_planning.engines.plan_validator import SequentialPlanValidator

    from planners.grounding import write_only_fluents

    def check(pb: Any) -> Any:
        validator = SequentialPlanValidator()
        validator.skip_checks = True
        try:
            return validator.validate(pb, plan)
        except Exception:  # noqa: BLE001 - a validator that cannot check accepts nothing
            return None

    out: dict[str, Any] = {"valid": False, "valid0": False}
    result = check(problem)
    if result is not None and result.status.name == "VALID":
        out["valid"] = True
    else:
        zeroed = problem.clone()
        for name in write_only_fluents(problem):
            f = zeroed.fluent(name)
            if f.arity == 0 and f() not in zeroed.explicit_initial_values:
                zeroed.set_initial_value(f(), 0)
        result = check(zeroed)
        out["valid0"] = result is not None and result.status.name == "VALID"
    if out["valid"] or out["valid0"]:
        values = list((getattr(result, "metric_evaluations", None) or {}).values())
        out["cost"] = float(values[0]) if values else float(len(plan.actions))
    return out


def _run_isolated(engine: str, domain: Path, problem: Path, timeout: float) -> dict[str, Any]:
    """:func:`solve_one` in a fresh interpreter, killed ``GRACE_S`` after the limit."""
    cmd = [sys.executable, "-m", "uavmap.bench.engines", engine, str(domain), str(problem), str(timeout)]
    t = time.perf_counter()
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout + GRACE_S)
    except subprocess.TimeoutExpired:
        return {"status": "killed", "seconds": round(time.perf_counter() - t, 3), "length": None,
                "cost": None, "valid": False, "valid0": False, "message": "no answer within the grace"}
    lines = done.stdout.strip().splitlines()
    try:
        return dict(json.loads(lines[-1]))
    except (IndexError, ValueError):
        tail = " ".join(done.stderr.split())[-160:]
        return {"status": "crashed", "seconds": round(time.perf_counter() - t, 3), "length": None,
                "cost": None, "valid": False, "valid0": False, "message": tail}


def _solved(row: dict[str, Any]) -> bool:
    return bool(row.get("valid") or row.get("valid0"))


def _geomean(xs: list[float]) -> float | None:
    xs = [x for x in xs if x > 0]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else None


def summary(rows: list[dict[str, Any]], engines: list[str]) -> dict[str, Any]:
    """Coverage per engine and, against the first engine, the geometric-mean cost and time ratios
    on the instances both solve."""
    by: dict[str, dict[str, dict[str, Any]]] = {}
    for r in rows:
        by.setdefault(r["instance"], {})[r["engine"]] = r
    coverage = {e: sum(_solved(v[e]) for v in by.values() if e in v) for e in engines}
    out: dict[str, Any] = {"instances": len(by), "coverage": coverage}
    base = engines[0]
    for other in engines[1:]:
        both = [v for v in by.values() if base in v and other in v and _solved(v[base]) and _solved(v[other])]
        costs = [v[base]["cost"] / v[other]["cost"] for v in both if v[other]["cost"]]
        times = [max(v[base]["seconds"], 0.01) / max(v[other]["seconds"], 0.01) for v in both]
        g_cost, g_time = _geomean(costs), _geomean(times)
        out[f"{base}/{other}"] = {"both": len(both),
                                  "cost_ratio": None if g_cost is None else round(g_cost, 3),
                                  "time_ratio": None if g_time is None else round(g_time, 3)}
    return out


def run(args: argparse.Namespace) -> int:
    """Run every engine on every instance; print the table (or ``--json``)."""
    from uavmap.errors import InputError

    folder = Path(args.folder) if args.folder else None
    if folder is None:
        raise InputError("bench engines needs --folder, a benchmark folder", field="--folder")
    if not folder.is_dir():
        what = "no such folder" if not folder.exists() else "not a folder"
        raise InputError(f"{what}: --folder names a benchmark folder (DOMAIN/domain.pddl and its "
                         "problems)", folder, field="--folder")
    engines = list(args.engines or DEFAULT_ENGINES)
    timeout = float(args.timeout or (10.0 if args.quick else 60.0))
    picked = instances(folder, args.instances or (["pfile1"] if args.quick else None))
    if not picked:
        raise InputError(f"no instance under {folder}", field="--folder")
    rows = []
    for label, domain, problem in picked:
        for engine in engines:
            row = {"instance": label, "engine": engine, **_run_isolated(engine, domain, problem, timeout)}
            rows.append(row)
            print(_line(row), flush=True, file=sys.stderr if args.json else sys.stdout)
    total = summary(rows, engines)
    if args.json:
        print(json.dumps({"timeout_s": timeout, "rows": rows, "summary": total}, indent=1))
        return 0
    print(f"\n{total['instances']} instances, {timeout:g} s each; valid plans: "
          + ", ".join(f"{e} {n}" for e, n in total["coverage"].items()))
    for key, v in total.items():
        if "/" in key:
            print(f"{key} on the {v['both']} both solve: cost x{v['cost_ratio']}, time x{v['time_ratio']} "
                  "(geometric means)")
    return 0


def _line(r: dict[str, Any]) -> str:
    valid = "valid" if r.get("valid") else "valid0" if r.get("valid0") else "-"
    secs = "-" if r.get("seconds") is None else f"{r['seconds']:.2f}"
    cost = "-" if r.get("cost") is None else f"{r['cost']:g}"
    return (f"{r['instance']:<32} {r['engine']:<14} {r['status']:<24} {secs:>7} {cost:>9} {valid:<6} "
            f"{r.get('message', '')[:70]}")


if __name__ == "__main__":
    print(json.dumps(solve_one(sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]), float(sys.argv[4]))))
