"""Any PDDL pair with any engine (``uavmap plan``), and the engine table (``uavmap planners``).

The same engines, runners and validator as a mission's, on files a user wrote in any vocabulary:
the pair is checked with line numbers first (:mod:`uavmap.pddl.domain`), then read by
unified-planning, an engine is chosen from the problem's kind, and the plan is validated.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.pddl.domain import check_problem_file, domain_info
from uavmap.planning.engines import (
    PRESETS,
    EngineSpec,
    available_engines,
    effective_kind,
    engine_class,
    environment,
    missing_features,
    new_engine,
    preferred_engines,
    spec_for,
    supports,
)
from uavmap.planning.planner import EpisodeDomains
from uavmap.planning.result import PlanResult
from uavmap.planning.runners import Outcome, one_line, solve_files, solve_in_process
from uavmap.planning.validation import action_text, validate

if TYPE_CHECKING:
    from unified_planning.model import Problem, ProblemKind


def load_pddl(domain: str | Path, problem: str | Path) -> Problem:
    """Check then parse a user's PDDL pair into a unified-planning problem.

    Our reader (:func:`uavmap.pddl.reader.read_problem`, seconds on the 425-plot grid where
    unified-planning's takes tens) reads what it can; anything outside its fragment goes to
    unified-planning's reader.

    Raises
    ------
    InputError
        Syntax errors, undeclared predicates and unknown objects with file and line.
    """
    info = domain_info(domain)
    root = check_problem_file(problem, info)
    from unified_planning.io import PDDLReader

    from uavmap.pddl.reader import read_problem

    try:
        ours = read_problem(domain, problem, environment(), root)
    except Exception:  # noqa: BLE001 - unified-planning's reader gives the error, with its wording
        ours = None
    if ours is not None:
        return ours
    try:
        return PDDLReader(environment()).parse_problem(str(domain), str(problem))
    except Exception as pe:  # noqa: BLE001
        e: BaseException = pe
        blamed: str | Path = problem
        try:  # whose line is it? the domain read alone tells
            PDDLReader(environment()).parse_problem(str(domain))
        except Exception as de:  # noqa: BLE001
            e, blamed = de, domain
        line = getattr(e, "lineno", None)
        raise InputError(f"unified-planning cannot read it: {one_line(e)}", blamed, line) from None


def choose_engine(kind: ProblemKind, name: str | None = None, maximise: bool = False) -> str:
    """An engine for a problem kind: ``name`` if it supports it, else the first preferred one that does.

    With ``maximise`` (the metric maximises a final value: an oversubscription problem, whose goal
    may hold already) the ``net-benefit`` engine comes first: the satisficing engines may return the
    empty plan there, which is valid but collects nothing.

    Raises
    ------
    InputError
        Unknown name, or an engine (or no engine) that supports the problem, naming what is missing.
    """
    return candidate_engines(kind, name, maximise)[0]


def candidate_engines(kind: ProblemKind, name: str | None = None, maximise: bool = False) -> list[str]:
    """The engines to try, in order: ``[name]`` when named, else every installed one that supports
    the problem, in the preference order (:func:`choose_engine` takes the first).

    Raises
    ------
    InputError
        As :func:`choose_engine`.
    """
    if name and name != "auto":
        spec_for(name)
        if not supports(name, kind, maximise):
            hint = ""
            try:
                variant = EpisodeDomains(Field.grid(3, 3, 3.0), "direct", 3.6).variant_for(name)
            except Exception:  # noqa: BLE001
                variant = None
            if variant:
                hint = (f"; for the uavmap domains it takes the {variant} variant: "
                        f"uavmap pddl ... --planner {name} (or --variant {variant})")
            raise InputError(f"planner {name!r} does not support this problem (lacks "
                             + ", ".join(missing_features(name, kind, maximise)) + ")" + hint,
                             field="--planner")
        return [name]
    order = preferred_engines()
    if maximise and "net-benefit" in order:
        order = ["net-benefit"] + [n for n in order if n != "net-benefit"]
    found = [n for n in order if supports(n, kind, maximise)]
    if not found:
        raise InputError("no installed planner supports this problem", field="--planner")
    return found


def _maximises(problem: Problem) -> bool:
    """Whether a problem's metric maximises a final value."""
    from unified_planning.model.metrics import MaximizeExpressionOnFinalState

    return any(isinstance(m, MaximizeExpressionOnFinalState) for m in problem.quality_metrics)


def _stderr(line: str) -> None:
    sys.stderr.write(line + "\n")


HARD_GRACE_S = 1.0
"""Seconds past ``timeout_s`` after which :func:`solve_pddl` stops whatever it is doing (reading,
grounding, validating): the engines get what is left of ``timeout_s`` and end by themselves first."""


class TimeUp(BaseException):
    """The hard limit of :func:`solve_pddl` passed (a ``BaseException``: no ``except Exception`` on
    the way, in unified-planning or an engine, can swallow it)."""


@contextmanager
def hard_limit(seconds: float) -> Iterator[bool]:
    """Raise :class:`TimeUp` in the main thread once ``seconds`` pass; yield whether it is armed.

    An interval timer (``SIGALRM``) interrupts pure-Python work of any length (unified-planning's
    reader, a grounder, a validator); compiled code is interrupted when it returns to Python, and
    our compiled searches watch the same deadline. It is armed only in the main thread and only
    when no one else handles ``SIGALRM`` (a caller's own alarm is left alone); the previous
    handler and timer are put back on the way out.
    """
    import signal
    import threading

    armed = (hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
             and signal.getsignal(signal.SIGALRM) in (signal.SIG_DFL, None)
             and signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0))
    if not armed:
        yield False
        return

    def ring(signum: int, frame: Any) -> None:
        raise TimeUp

    signal.signal(signal.SIGALRM, ring)
    signal.setitimer(signal.ITIMER_REAL, max(seconds, 1e-3))
    try:
        yield True
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, signal.SIG_DFL)


def solve_pddl(domain: str | Path, problem: str | Path, planner: str | None = None,
               timeout_s: float = 60.0, notify: Callable[[str], None] | None = _stderr) -> PlanResult:
    """Solve any PDDL pair with any engine; the plan is validated, its cost is the metric's value.

    Without ``planner``, an engine that errs (crashes, refuses the problem once it has read it, or
    returns a plan the validator refuses) hands over to the next installed engine that supports
    the problem's kind, within what is left of ``timeout_s``; ``notify`` is told so in one line.

    ``timeout_s`` counts from the call: reading the files is part of it, and a problem too large to
    read and ground in time ends as ``timeout`` by ``timeout_s +`` :data:`HARD_GRACE_S` at the
    latest, whatever its size (:func:`hard_limit`; in the main thread).

    Parameters
    ----------
    domain, problem : str or Path
        PDDL files (any vocabulary; the uavmap one is not required).
    planner : str, optional
        An engine name; default: chosen from the problem's kind.
    timeout_s : float
        Time limit (of all the engines tried).
    notify : callable or None
        Gets one line per hand-over (default: written to stderr; ``None``: silent).

    Returns
    -------
    PlanResult
        ``steps`` is empty (the objects need not be plots); ``actions`` holds the plan. ``message``
        names the engines that erred before the one that answered.
    """
    t0 = time.perf_counter()
    if planner and planner != "auto":
        spec_for(planner)  # an unknown engine is refused before the files are read
    stage = ["reading the problem", planner or "auto"]
    try:
        with hard_limit(timeout_s + HARD_GRACE_S):
            return _solve_pddl(domain, problem, planner, timeout_s, notify, t0, stage)
    except TimeUp:
        return PlanResult("timeout", [], [], math.nan, stage[1], time.perf_counter() - t0,
                          f"no plan within {timeout_s:g} s (--timeout): still {stage[0]}")


def _solve_pddl(domain: str | Path, problem: str | Path, planner: str | None, timeout_s: float,
                notify: Callable[[str], None] | None, t0: float, stage: list[str]) -> PlanResult:
    """:func:`solve_pddl` under its hard limit; ``stage`` is kept up to date for the timeout's message."""
    pb = load_pddl(domain, problem)
    parse_s = time.perf_counter() - t0
    stage[0] = "choosing an engine"
    names = candidate_engines(effective_kind(pb), planner, maximise=_maximises(pb))
    failed: list[str] = []
    for i, name in enumerate(names):
        left = timeout_s - (time.perf_counter() - t0)
        if left <= 0:
            return PlanResult("timeout", [], [], math.nan, name, time.perf_counter() - t0,
                              f"no plan within {timeout_s:g} s (--timeout): reading the problem took "
                              f"{parse_s:.1f} s", timings={"parse": parse_s})
        stage[:] = [f"grounding or searching with {name}", name]
        out, cost, actions, timings = _run(name, pb, domain, problem, left, stage)
        if out.status != "error" or i + 1 == len(names) or left - timings["engine"] <= 0:
            break
        failed.append(out.message or f"{name}: error")  # messages start with the engine's name
        if notify is not None:
            notify(f"uavmap plan: {failed[-1]}; trying {names[i + 1]}")
    timings["parse"] = parse_s
    message = "; ".join(([out.message] if out.message else []) + [f"after {f}" for f in failed])
    return PlanResult(out.status, [], actions, cost, name, time.perf_counter() - t0, message,
                      timings=timings)


NUMBER_REQUIREMENTS = (":numeric-fluents", ":fluents")
"""Requirements that declare numbers; a classical engine's translator refuses them by name."""


def _declares_unused_numbers(domain: str | Path, pb: Problem) -> bool:
    """Whether ``domain`` declares numeric fluents that ``pb`` does not use (static action costs
    only, as the `pddl` parser asks them to be declared): such files go through unified-planning's
    writer, which declares what the problem uses, instead of straight to the engine, so that the
    shortcut never changes an answer."""
    if pb.kind.has_numeric_fluents() or pb.kind.has_int_fluents() or pb.kind.has_real_fluents():
        return False
    from uavmap.pddl.domain import SList, Tok, read_sexpr

    try:
        root = read_sexpr(Path(domain).read_text(encoding="utf-8-sig", errors="replace"), domain)
    except (OSError, InputError):
        return False
    declared = {t.text.lower() for x in root.items if isinstance(x, SList) and x.head() == ":requirements"
                for t in x.items[1:] if isinstance(t, Tok)}
    return bool(declared & set(NUMBER_REQUIREMENTS))


def _run(name: str, pb: Problem, domain: str | Path, problem: str | Path, timeout_s: float,
         stage: list[str] | None = None) -> tuple[Outcome, float, list[str], dict[str, float]]:
    """One engine on the problem: the outcome (``error`` when the validator refuses the plan), the
    plan's cost and actions, and the seconds of its stages."""
    from unified_planning.engines.pddl_planner import PDDLPlanner

    t1 = time.perf_counter()
    cost = math.nan
    actions: list[str] = []
    try:
        engine = new_engine(name)  # ours loads its compiled kernels here
    except Exception as e:  # noqa: BLE001
        return (Outcome("error", None, f"{name} cannot start: {one_line(e)}"), cost, actions,
                {"engine": time.perf_counter() - t1})
    t2 = time.perf_counter()
    if isinstance(engine, PDDLPlanner) and not _declares_unused_numbers(domain, pb):
        out = solve_files(engine, pb, domain, problem, timeout_s)
    else:
        out = solve_in_process(engine, pb, timeout_s)
    timings = {"start": t2 - t1, "engine": time.perf_counter() - t2}
    for key, metric_name in (("ground", "grounding_time"), ("search", "search_time")):
        if metric_name in out.metrics:
            timings[key] = float(out.metrics[metric_name])
    plan = out.plan
    if out.status == "solved" and plan is not None:
        if stage is not None:
            stage[0] = f"validating the plan of {name}"
        t3 = time.perf_counter()
        ok, metric, why = validate(pb, plan, restrict_to_plan=True)
        timings["validate"] = time.perf_counter() - t3
        if not ok:
            out = Outcome("error", None, f"{name}: {why}")
        else:
            cost = metric if metric is not None else float(len(plan.actions))
            actions = [action_text(a) for a in plan.actions]
    return out, cost, actions, timings


def engine_table() -> list[dict[str, Any]]:
    """Engines: our name, UP name, the variant the bridge hands it, a description, and whether it is
    installed; the presets that are not installed come last, with how to get them (``install``)."""
    probe = EpisodeDomains(Field.grid(3, 3, 3.0), "direct", 3.6)
    rows = []
    installed = available_engines()
    for name in installed:
        spec = PRESETS.get(name) or EngineSpec(name, name)
        try:
            variant = probe.variant_for(name)
        except Exception:  # noqa: BLE001
            variant = None
        rows.append({"name": name, "up_name": spec.up_name, "variant": variant,
                     "about": spec.about or engine_class(name).__name__, "installed": True,
                     "install": ""})
    for spec in PRESETS.values():
        if spec.name not in installed:
            rows.append({"name": spec.name, "up_name": spec.up_name, "variant": None, "about": spec.about,
                         "installed": False, "install": spec.install})
    return rows
