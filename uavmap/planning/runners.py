"""Running an engine on an episode: in process (our SIW) or on PDDL files already written.

Whatever happens, a run returns an :class:`Outcome` (``solved``, ``unsolvable``, ``timeout`` or
``error``, the plan, a message); a crashing engine is a result, not an exception.
"""

from __future__ import annotations

import os
import re
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from unified_planning.engines import Engine, PDDLPlanner
    from unified_planning.model import Problem
    from unified_planning.plans import SequentialPlan


@dataclass
class Outcome:
    """An engine call: our status, the UP plan (or None), a message."""

    status: str
    plan: SequentialPlan | None = None
    message: str = ""
    metrics: dict[str, str] = field(default_factory=dict)


_MAP = {
    "SOLVED_SATISFICING": "solved", "SOLVED_OPTIMALLY": "solved",
    "UNSOLVABLE_PROVEN": "unsolvable", "UNSOLVABLE_INCOMPLETELY": "unsolvable",
    "TIMEOUT": "timeout", "MEMOUT": "error", "INTERNAL_ERROR": "error",
    "UNSUPPORTED_PROBLEM": "error", "INTERMEDIATE": "solved",
}


def _status(up_status: Any) -> str:
    return _MAP.get(getattr(up_status, "name", str(up_status)), "error")


def parse_plan_text(problem: Problem, text: str) -> SequentialPlan:
    """A ``SequentialPlan`` from a planner's plan file (``(act a b)`` lines; ``;`` comments skipped).

    Raises
    ------
    ValueError
        On an action or object the problem does not have.
    """
    from unified_planning.plans import ActionInstance, SequentialPlan

    actions = {a.name.lower(): a for a in problem.actions}
    objects = {o.name.lower(): o for o in problem.all_objects}
    steps = []
    for line in text.splitlines():
        line = line.split(";", 1)[0]
        m = re.search(r"\(([^()]*)\)", line)
        if not m:
            continue
        parts = m.group(1).lower().split()
        if not parts:
            continue
        if parts[0] not in actions:
            raise ValueError(f"the plan names unknown action {parts[0]!r}")
        try:
            args = [objects[p] for p in parts[1:]]
        except KeyError as e:
            raise ValueError(f"the plan names unknown object {e.args[0]!r}") from None
        steps.append(ActionInstance(actions[parts[0]], args))
    return SequentialPlan(steps, problem.environment)


def solve_files(engine: PDDLPlanner, problem: Problem, domain_path: str | Path, problem_path: str | Path,
                timeout: float | None) -> Outcome:
    """Run a PDDL-file engine on files already written, skipping unified-planning's writer.

    ``engine`` is a :class:`~unified_planning.engines.PDDLPlanner` instance (Fast Downward, SymK,
    ENHSP, our LAPKT wrapper); this does what its ``_solve`` does (command line from ``_get_cmd``,
    ``run_command`` with the time limit, exit codes through ``_result_status``) except writing PDDL,
    so a plug-in only says how to build its command line and read its exit codes. The plan is read
    back against ``problem`` (which must name the same objects). The one copy of this logic: the
    mission planner and ``uavmap plan`` both call it.
    """
    from unified_planning.engines.pddl_planner import run_command

    with tempfile.TemporaryDirectory() as tmp:
        plan_file = os.path.join(tmp, "plan.txt")
        cmd = engine._get_cmd(str(domain_path), str(problem_path), plan_file)
        try:
            timed_out, (out, err), ret = run_command(engine, cmd, timeout=timeout)
        except Exception as e:  # noqa: BLE001 - a crashing engine is a result, not an exception
            return Outcome("error", None, f"{engine.name} failed to run: {one_line(e)}")
        plan = None
        if os.path.isfile(plan_file):
            try:
                with open(plan_file, encoding="utf-8-sig") as fh:
                    plan = parse_plan_text(problem, fh.read())
            except ValueError as e:
                return Outcome("error", None, f"{engine.name}: {e}")
    if timed_out:
        return Outcome("timeout", None, f"{engine.name}: no plan within {timeout:g} s")
    try:
        st = engine._result_status(problem, plan, ret, None)
    except TypeError:
        st = engine._result_status(problem, plan)
    status = _status(st)
    if status == "solved" and plan is None:
        status = "error"
    msg = "" if status == "solved" else f"{engine.name}: {st.name.lower()} (exit code {ret})"
    if status == "error":
        tail = " ".join(("".join(err) or "".join(out)).split())[-300:]
        msg += f": {tail}" if tail else ""
    return Outcome(status, plan, msg)


def solve_in_process(engine: Engine, problem: Problem, timeout: float | None) -> Outcome:
    """Call an in-process UP engine's ``solve`` (our SIW), turning exceptions into ``error``."""
    t0 = time.perf_counter()
    try:
        res = engine.solve(problem, timeout=timeout)
    except Exception as e:  # noqa: BLE001 - Planner.plan never raises for engine failures
        return Outcome("error", None, f"{getattr(engine, 'name', 'engine')} crashed: {one_line(e)}")
    status = _status(res.status)
    if status != "solved" and timeout is not None and time.perf_counter() - t0 > timeout:
        status = "timeout"
    if status == "solved" and res.plan is None:
        status = "error"
    msg = "" if status == "solved" else f"{engine.name}: {res.status.name.lower()}"
    if status != "solved":
        why = "; ".join(m.message for m in getattr(res, "log_messages", None) or []
                        if getattr(m.level, "name", "") == "ERROR")
        msg += f" ({one_line(Exception(why))})" if why else ""
    return Outcome(status, res.plan, msg, dict(getattr(res, "metrics", None) or {}))


def one_line(e: BaseException) -> str:
    """An exception's message on one line."""
    s = " ".join(str(e).split())
    return s or type(e).__name__
