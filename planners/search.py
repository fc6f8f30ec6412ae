"""Width-based search over a grounded :class:`planners.task.Task`.

* :func:`siw` -- Serialized IW (Lipovetzky & Geffner 2012): from the current state, cost-ordered
  IW(1), then IW(2), until one more goal fact holds with all goals achieved so far kept; then
  restart from there.
* :func:`beam_improve` -- the improvement phase run by :func:`solve`: an anytime, cost-bounded
  beam search whose successors are the cheapest IW(1) target states (subgoal states, possibly with
  several goals achieved as side effects), layered by the number of goals achieved, for growing
  beam widths within a work budget; kept only when strictly cheaper than the first plan.
* :func:`complete_search` -- greedy best-first search with duplicate detection, the complete
  fallback used when SIW's serialisation fails (e.g. a greedy goal order that exhausts the budget).
* numeric pruning: an action whose numeric preconditions fail is not applicable and a successor
  that violates a state invariant (numeric, Boolean or a bounded type's range) is discarded (the
  paper's budget pruning, Ivankovic et al. 2014 style state constraints).

Every search runs in compiled code (:mod:`planners.fast`) in floating point; :func:`solve` replays
the plan it returns in exact arithmetic (:func:`planners.task.check_plan`) and, if floating point
misjudged a condition, searches again with a safety margin, so a returned plan is always valid.

Examples
--------
>>> from planners.grounding import ground  # doctest: +SKIP
>>> result = solve(ground(problem))  # doctest: +SKIP
>>> result.status, result.cost, [task.actions[i].label for i in result.plan]  # doctest: +SKIP
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np

from planners.fast import EXHAUSTED, TIMEOUT, FastTask
from planners.grounding import GroundingTimeout, time_limit
from planners.task import (
    EPS,
    Action,
    LinearCondition,
    LinearExpr,
    NumericEffect,
    Task,
    check_plan,
    plan_cost,
)

#: Safety margin of the second attempt when floating point misjudged a condition.
MARGIN = 1e-7
#: Smallest work budget (generated nodes) of :func:`shorten` after a search.
SHORTEN_MIN_WORK = 100_000
#: Node limit of the greedy search on h_FF that opens the portfolio on tasks without numeric conditions.
GBFS_NODES = 500_000
#: Work budget (generated nodes) of SIW after that search has found a plan: ``SIW_AFTER_GBFS_FACTOR``
#: times the greedy search's, within ``SIW_AFTER_GBFS_MIN`` and ``SIW_AFTER_GBFS_NODES``; and the
#: node limit of each subgoal's BFWS(f5) there (SIW then either finds its plan quickly or gives up
#: quickly). On the 28 classical IPC instances SIW's successful runs took 0.3k-202k nodes; its
#: failures 0.26-1.4M (woodworking 0.99M, 4.5 s).
SIW_AFTER_GBFS_NODES = 1_000_000
SIW_AFTER_GBFS_MIN = 250_000
SIW_AFTER_GBFS_FACTOR = 10
SIW_AFTER_GBFS_BFWS = 30_000
#: Node limit and share of the remaining time of the numeric greedy search that opens the portfolio
#: on a task with a numeric goal (SIW next, then the complete search if SIW fails).
NUMERIC_FIRST_NODES = 200_000
NUMERIC_FIRST_SHARE = 0.25
#: Node limit of the BFWS(f5) of the quick round after SIW fails on a numeric task.
QUICK_BFWS_NODES = 30_000


class SearchTimeout(Exception):
    """Raised inside the search when the deadline passes."""


# ----------------------------------------------------------------------------- compiled task

class Compiled:
    """A :class:`Task` with its compiled arrays (:class:`~planners.fast.FastTask`).

    Parameters
    ----------
    task : Task
        The grounded task of the episode.
    tol : float
        Tolerance of numeric conditions in the search (0: exact; negative: a safety margin).
    """

    def __init__(self, task: Task, tol: float = 0.0) -> None:
        self.task = task
        self.fast = FastTask(task)
        self.tol = tol
        self.goal = task.goal
        self.init = self.fast.pack(task.init)
        self.fast.restrict(self.init)
        self.init_values = self.fast.values(task.init_numeric)
        self.metric0 = self.fast.metric_value(self.init_values)
        self.n_goal = task.goal.bit_count()


# ----------------------------------------------------------------------------- results

@dataclass
class SearchResult:
    """Outcome of a search.

    Parameters
    ----------
    status : str
        ``"solved"``, ``"unsolvable"`` (search space exhausted, possibly incompletely)
        or ``"timeout"``.
    plan : list of int
        Action ids.
    cost : float
        Plan cost under the task's metric (exact).
    expanded, generated : int
        Search statistics.
    complete : bool
        For ``"unsolvable"``: whether the proof comes from a complete search.
    log : list of str
        What the search did.
    """

    status: str
    plan: list[int] = field(default_factory=list)
    cost: float = 0.0
    expanded: int = 0
    generated: int = 0
    complete: bool = False
    log: list[str] = field(default_factory=list)


@dataclass
class _Segment:
    plan: list[int]
    facts: np.ndarray
    values: np.ndarray
    g: float


def _check_deadline(deadline: float | None) -> None:
    if deadline is not None and time.perf_counter() > deadline:
        raise SearchTimeout


def _path(parent: np.ndarray, action: np.ndarray, node: int) -> list[int]:
    plan = []
    while parent[node] >= 0:
        plan.append(int(action[node]))
        node = int(parent[node])
    plan.reverse()
    return plan


def run_search(ct: Compiled, facts: np.ndarray, values: np.ndarray, g0: float, keep: np.ndarray, need: int,
               full: bool, width: int = 1, max_targets: int = 1, deadline: float | None = None,
               stats: list[int] | None = None, max_nodes: int = 4_000_000) -> tuple[list[_Segment], int]:
    """One compiled search (:meth:`FastTask.search`) from a state, as plan segments.

    A target state contains every fact of ``keep``, at least ``need`` goal facts and, when ``full``,
    satisfies the whole goal. Returns the segments to the targets (cheapest first for IW) and the
    search's outcome; raises :class:`SearchTimeout` at the deadline.
    """
    _check_deadline(deadline)
    out = ct.fast.search(facts, values, g0, ct.metric0, keep, need, full, max_targets, width, deadline,
                         ct.tol, max_nodes)
    return _segments(out, stats)


def _segments(out: tuple[Any, ...], stats: list[int] | None) -> tuple[list[_Segment], int]:
    """A search kernel's result read: one segment per goal node found, and the outcome; adds the
    node counts to ``stats``; raises :class:`SearchTimeout` if the search timed out."""
    targets, nf, nv, ng, parent, action, expanded, generated, outcome = out
    if stats is not None:
        stats[0] += int(expanded)
        stats[1] += int(generated)
    if outcome == TIMEOUT:
        raise SearchTimeout
    segs = [_Segment(_path(parent, action, int(t)), nf[t].copy(), nv[t].copy(), float(ng[t]))
            for t in targets]
    return segs, int(outcome)


# ----------------------------------------------------------------------------- SIW

def _goal_count(ct: Compiled, facts: np.ndarray) -> int:
    return FastTask.unpack(facts & ct.fast.goal).bit_count()


def siw(ct: Compiled, deadline: float | None = None, max_k: int = 2,
        stats: list[int] | None = None, bfws_nodes: int | None = None,
        max_generated: int | None = None) -> list[_Segment] | None:
    """Serialized IW: one more goal fact at a time, goals achieved so far kept.

    Parameters
    ----------
    ct : Compiled
        Compiled task.
    deadline : float or None
        Time limit (``time.perf_counter()``).
    max_k : int
        Largest width tried per subgoal.
    stats : list or None
        ``[expanded, generated]`` counters.
    bfws_nodes : int or None
        When IW(1..max_k) misses a subgoal, a best-first width search BFWS(f5) (Lipovetzky &
        Geffner 2017: novelty over the partitions of unachieved goals and relaxed-plan progress, then
        unachieved goals) looks for it, up to this many nodes; ``None``: no such search.
    max_generated : int or None
        Give up (``None``) once the subgoal searches have generated this many nodes (deterministic).

    Returns
    -------
    list of _Segment or None
        The segments of the plan, or ``None`` if a subgoal could not be reached.
    """
    facts, values, g = ct.init, ct.init_values, 0.0
    segments: list[_Segment] = []
    empty = ct.fast.pack(0)
    stats = stats if stats is not None else [0, 0]
    start = stats[1]
    while True:
        if max_generated is not None and stats[1] - start >= max_generated:
            return None
        n = _goal_count(ct, facts)
        if n < ct.n_goal:
            keep, need, full = facts & ct.fast.goal, n + 1, False
        else:
            keep, need, full = empty, 0, True
        seg = None
        for k in [*range(1, max_k + 1), *([5] if bfws_nodes else [])]:
            found, _ = run_search(ct, facts, values, g, keep, need, full, k, 1, deadline, stats,
                                  bfws_nodes or 4_000_000)
            if found:
                seg = found[0]
                break
        if seg is None:
            return None
        if not seg.plan:
            return segments  # the start state is a goal state
        segments.append(seg)
        facts, values, g = seg.facts, seg.values, seg.g


def iw_plan(ct: Compiled, deadline: float | None = None, max_k: int = 2,
            stats: list[int] | None = None) -> list[_Segment] | None:
    """IW(1), then IW(2), on the whole goal (no serialisation): the ``"iw"`` engine."""
    for k in range(1, max_k + 1):
        found, _ = run_search(ct, ct.init, ct.init_values, 0.0, ct.fast.pack(0), 0, True, k, 1, deadline,
                              stats)
        if found:
            return found[:1]
    return None


def _flatten(segments: list[_Segment]) -> list[int]:
    return [a for s in segments for a in s.plan]


# ----------------------------------------------------------------------------- improvement

@dataclass
class _BeamNode:
    g: float
    facts: np.ndarray
    values: np.ndarray
    parent: _BeamNode | None
    plan: list[int]


def _beam_plan(node: _BeamNode | None) -> list[int]:
    parts = []
    while node is not None:
        parts.append(node.plan)
        node = node.parent
    return [a for part in reversed(parts) for a in part]


def beam_improve(ct: Compiled, segments: list[_Segment], deadline: float | None,
                 widths: tuple[int, ...] = (1, 4, 16, 64, 256), branching: int = 6,
                 log: list[str] | None = None, stats: list[int] | None = None,
                 max_expanded: int | None = None) -> list[_Segment]:
    """Anytime beam search over SIW's serialisations, bounded by the best plan's cost.

    SIW (Lipovetzky & Geffner 2012) commits, from each state, to the *first* (cheapest) state
    that IW(1) finds with one more goal fact true and the achieved goal facts kept. This phase
    searches over that choice instead: a node is such a subgoal state, its successors are the
    ``branching`` cheapest distinct target states of one IW(1) run from it (so a subgoal may come
    with others achieved as a side effect, e.g. one action making several goal facts true), and
    nodes are layered by the number of goal facts true. Each layer keeps its ``width`` cheapest
    nodes (a restricted dynamic programme; nodes with the same facts are merged, keeping the
    cheaper), and a node or successor whose cost reaches the incumbent's is pruned (branch and
    bound). The search is run for growing widths until ``deadline``; every plan it returns is a
    real path of the task (all numeric preconditions and constraints checked by IW), and it
    replaces the incumbent only when strictly cheaper, so the result is never costlier than the
    first plan.

    Parameters
    ----------
    ct : Compiled
        Compiled task.
    segments : list of _Segment
        The first plan.
    deadline : float or None
        ``time.perf_counter()`` limit; on timeout the best plan so far is returned.
    widths : tuple of int
        Beam widths tried in turn.
    branching : int
        Target states taken from each IW(1) run.
    log : list of str or None
        Messages appended here.
    stats : list or None
        ``[expanded, generated]`` counters.
    max_expanded : int or None
        Work budget: stop once the IW(1) runs of this phase reach this much work, counted as
        ``12 * expanded + generated`` nodes (about 0.08 s here on both UAV models). Unlike
        the deadline it makes the result independent of the machine's speed (reproducible
        missions); ``None`` for the deadline alone.

    Returns
    -------
    list of _Segment
        The cheapest plan found, as one segment per improvement (or ``segments``).
    """
    best_cost = segments[-1].g if segments else 0.0
    best: list[_Segment] = segments
    if not segments:
        return best
    ft = ct.fast
    goal = ft.goal
    root = _BeamNode(0.0, ct.init, ct.init_values, None, [])
    c0 = _goal_count(ct, root.facts)
    work = 0
    local = [0, 0]
    t0 = time.perf_counter()
    try:
        for width in widths:
            layers: list[dict[bytes, _BeamNode]] = [{} for _ in range(ct.n_goal + 1)]
            layers[c0][root.facts.tobytes()] = root
            for level in range(c0, ct.n_goal + 1):
                nodes = sorted(layers[level].values(), key=lambda nd: nd.g)[:width]
                layers[level] = {}
                for node in nodes:
                    if max_expanded is not None and work >= max_expanded:
                        raise SearchTimeout
                    if node.g >= best_cost - EPS:
                        break
                    before = list(local)
                    if level == ct.n_goal:
                        found, _ = run_search(ct, node.facts, node.values, node.g, ft.pack(0), 0, True, 1, 1,
                                              deadline, local)
                    else:
                        found, _ = run_search(ct, node.facts, node.values, node.g, node.facts & goal,
                                              level + 1, False, 1, branching, deadline, local)
                    work += 12 * (local[0] - before[0]) + (local[1] - before[1])
                    for seg in found:
                        if seg.g >= best_cost - EPS:
                            break
                        child = _BeamNode(seg.g, seg.facts, seg.values, node, seg.plan)
                        if level == ct.n_goal:
                            best = [_Segment(_beam_plan(child), seg.facts, seg.values, seg.g)]
                            best_cost = seg.g
                            continue
                        key = child.facts.tobytes()
                        lvl = _goal_count(ct, child.facts)
                        old = layers[lvl].get(key)
                        if old is None or seg.g < old.g - EPS:
                            layers[lvl][key] = child
            if log is not None:
                log.append(f"beam: width {width}: best cost {best_cost:.3f} "
                           f"({time.perf_counter() - t0:.2f} s)")
    except SearchTimeout:
        if log is not None:
            log.append("beam: stopped at the deadline or work budget")
    if stats is not None:
        stats[0] += local[0]
        stats[1] += local[1]
    return best


# ----------------------------------------------------------------------------- plan shortening

def _regressions(task: Task, states: list[int], plan: list[int]) -> list[tuple[int, int]]:
    """What the rest of ``plan`` needs after each step: ``(facts true, facts false)`` bitsets.

    Backwards from the goal, each step removes what its action adds (deletes) and adds its
    preconditions; a conditional effect that fired on the way (``states[k]`` is the state before step
    ``k``) and adds a needed fact needs its conditions too. Numeric conditions are left out: a
    shortened plan is replayed in full before it is kept.
    """
    need, neg = task.goal, task.goal_neg
    out = [(need, neg)]
    for k in range(len(plan) - 1, -1, -1):
        a = task.actions[plan[k]]
        s = states[k]
        add, dele, pos, npos = a.add, a.delete, a.pre, a.neg_pre
        for ce in a.conditional:
            if ce.pos & s == ce.pos and ce.neg & s == 0:
                if ce.add & need or ce.delete & neg:
                    pos |= ce.pos
                    npos |= ce.neg
                add |= ce.add
                dele |= ce.delete
        need = (need & ~add) | pos
        neg = (neg & ~dele) | npos
        out.append((need, neg))
    out.reverse()
    return out


def shorten(ct: Compiled, plan: list[int], deadline: float | None = None, lengths: tuple[int, ...] = (8, 16),
            window_nodes: int = 1500, max_work: int = 3_000_000, log: list[str] | None = None,
            stats: list[int] | None = None, width: int = 0) -> list[int]:
    """A cheaper plan by local re-planning over windows, then greedy action elimination.

    ``width`` picks the window search (0: greedy best-first on the unachieved target facts; 5:
    BFWS(f5)); tests on logistics gave 120 against 119 steps for f5 at twice the time.

    For each window of ``lengths`` steps (sliding by half a window), a greedy best-first search
    with branch and bound looks, from the state before the window, for a state that has what the
    rest of the plan needs (:func:`_regressions`) at a lower cost than the window's, never deleting
    a needed fact the window leaves alone (which keeps the neighbourhood local); a replacement
    is kept only when the whole plan replays to the goal at a lower cost (Balyo, Bartak & Surynek
    2012 re-plan windows optimally; this is the satisficing variant). Then
    :meth:`~planners.fast.FastTask.eliminate` drops actions the goal does not need (Nakhost &
    Mueller 2010). Bounded by ``window_nodes`` per window and ``max_work`` generated nodes in all,
    so the result does not depend on the machine. Never returns a costlier plan (in floating
    point: the caller checks the result exactly).
    """
    ft = ct.fast
    task = ct.task
    work = 0
    t0 = time.perf_counter()

    def replay(p: list[int]) -> tuple[np.ndarray, np.ndarray, np.ndarray, bool]:
        nf, nv, g, reached = ft.trajectory(ct.init, ct.init_values, ct.metric0, p, ct.tol)
        ok = reached == len(p) + 1
        if ok:
            last = nf[len(p)]
            ok = bool(np.all(last & ft.goal == ft.goal) and not np.any(last & ft.goal_neg))
            ok = ok and (not task.goal_numeric or check_plan(task, p)[0])
        return nf, nv, g, ok

    nf, nv, g, ok = replay(plan)
    if not ok:
        return plan
    start_cost = float(g[len(plan)])
    try:
        for length in lengths:
            states = [ft.unpack(nf[k]) for k in range(len(plan) + 1)]
            regress = _regressions(task, states, plan)
            i = 0
            while i + 2 <= len(plan) and work < max_work:
                j = min(i + length, len(plan))
                _check_deadline(deadline)
                touched = 0  # facts the window deletes; the others it needs later stay true inside it
                for a in plan[i:j]:
                    touched |= task.actions[a].delete
                    for ce in task.actions[a].conditional:
                        touched |= ce.delete
                out = ft.search(nf[i], nv[i], float(g[i]), ct.metric0, ft.pack(0), 0, True, 1, width,
                                deadline, ct.tol, window_nodes, target=regress[j], bound=float(g[j]),
                                protect=regress[j][0] & states[i] & ~touched)
                targets, tf, tv, tg, parent, action, expanded, generated, outcome = out
                work += int(generated)
                if stats is not None:
                    stats[0] += int(expanded)
                    stats[1] += int(generated)
                if outcome == TIMEOUT:
                    raise SearchTimeout
                if len(targets):
                    cand = plan[:i] + _path(parent, action, int(targets[0])) + plan[j:]
                    cf, cv, cg, cok = replay(cand)
                    if cok and cg[len(cand)] < g[len(plan)] - EPS:
                        plan, nf, nv, g = cand, cf, cv, cg
                        states = [ft.unpack(nf[k]) for k in range(len(plan) + 1)]
                        regress = _regressions(task, states, plan)
                        continue
                i += max(length // 2, 1)
    except SearchTimeout:
        pass
    shorter = ft.eliminate(ct.init, ct.init_values, ct.metric0, plan, ct.tol)
    nf2, nv2, g2, ok2 = replay(shorter)
    if ok2 and g2[len(shorter)] <= g[len(plan)] + EPS:
        plan, g = shorter, g2
    if log is not None:
        log.append(f"shorten: cost {start_cost:.3f} -> {float(g[len(plan)]):.3f} ({work} nodes, "
                   f"{time.perf_counter() - t0:.2f} s)")
    return plan


# ----------------------------------------------------------------------------- complete fallback

def gbfs_plan(ct: Compiled, deadline: float | None = None, max_nodes: int = 4_000_000,
              stats: list[int] | None = None, numeric: bool = False,
              use_landmarks: bool = False) -> _Segment | None | str:
    """Greedy best-first search on h_FF with preferred operators (:meth:`FastTask.gbfs`) to the goal.

    Complete on finite state spaces: returns the plan's segment, ``None`` after exhausting the
    state space (a proof when the data are exact) or ``"limit"`` at the node limit; raises
    :class:`SearchTimeout` at the deadline. ``numeric``: h_FF plus the cost of the violated
    numeric conditions (:func:`planners.fast._hnum`); ``use_landmarks``: alternating with the
    landmark count (:func:`planners.fast.landmarks`), as LAMA does.
    """
    _check_deadline(deadline)
    out = ct.fast.gbfs(ct.init, ct.init_values, 0.0, ct.metric0, deadline, ct.tol, max_nodes,
                       numeric=numeric, use_landmarks=use_landmarks)
    segs, outcome = _segments(out, stats)
    if segs:
        return segs[0]
    return None if outcome == EXHAUSTED else "limit"


def complete_search(ct: Compiled, deadline: float | None = None, max_nodes: int = 4_000_000,
                    stats: list[int] | None = None, first_nodes: int = 300_000,
                    numeric: bool = False) -> _Segment | None | str:
    """Best-first searches with duplicate detection, the complete fallback of SIW.

    First best-first width search BFWS(f5) (Lipovetzky & Geffner 2017: states of novelty 1, then 2,
    among the states with as many unachieved goals and relaxed-plan facts reached, first; then
    fewer unachieved goals; then cheaper), up to ``first_nodes`` nodes; then greedy best-first
    search on FF's heuristic with preferred operators (:func:`gbfs_plan`), which needs far fewer
    nodes where goals interact (blocksworld, logistics), up to ``max_nodes``. Complete on finite
    state spaces: returns ``None`` only after exhausting one, ``"limit"`` when the node limits are hit.
    ``numeric``: the greedy search adds the numeric conditions' cost to h_FF (:func:`gbfs_plan`).
    """
    _check_deadline(deadline)
    out = ct.fast.search(ct.init, ct.init_values, 0.0, ct.metric0, ct.fast.pack(0), 0, True, 1, 5,
                         deadline, ct.tol, first_nodes)
    segs, outcome = _segments(out, stats)
    if segs:
        return segs[0]
    if outcome == EXHAUSTED:
        return None
    return gbfs_plan(ct, deadline, max_nodes, stats, numeric=numeric)


# ----------------------------------------------------------------------------- entry point

def _exact_in_floats(task: Task) -> bool:
    """Whether floating point decides every condition exactly: integer data only (or none)."""
    def integer(x: int | Fraction) -> bool:
        return Fraction(x).denominator == 1 and abs(Fraction(x)) <= 2 ** 40

    def ints(expr: LinearExpr) -> bool:
        return integer(expr.const) and all(integer(c) for c in expr.coefs.values())

    if not all(integer(x) for x in task.init_numeric if x is not None):
        return False
    conds: list[LinearCondition] = list(task.constraints) + list(task.goal_numeric)
    effects: list[NumericEffect] = []
    for a in task.actions:
        conds.extend(a.numeric_pre)
        effects.extend(a.numeric_eff)
        for ce in a.conditional:
            conds.extend(ce.numeric_pre)
            effects.extend(ce.numeric_eff)
    return all(ints(c.expr) for c in conds) and all(ints(e.expr) for e in effects)


def _capped(deadline: float | None, seconds: float) -> float:
    """The earlier of ``deadline`` and ``seconds`` from now."""
    end = time.perf_counter() + seconds
    return end if deadline is None else min(deadline, end)


def _quick(deadline: float | None, search: Callable[[float | None], _Segment | None | str]
           ) -> _Segment | None | str:
    """``search(end)`` with ``end`` a share (:data:`NUMERIC_FIRST_SHARE`) of the time left; its
    timeout at ``end`` is a ``"limit"`` (what follows gets the rest), at ``deadline`` it is raised."""
    if deadline is None:
        return search(None)
    end = _capped(deadline, NUMERIC_FIRST_SHARE * max(0.0, deadline - time.perf_counter()))
    try:
        return search(end)
    except SearchTimeout:
        if end == deadline:
            raise
        return "limit"


def _numeric_free(task: Task) -> bool:
    """Whether no condition of ``task`` reads a numeric variable (h_FF then sees every condition)."""
    if task.constraints or task.goal_numeric:
        return False
    return not any(a.numeric_pre or any(ce.numeric_pre for ce in a.conditional) for a in task.actions)


def _siw_plan(ct: Compiled, deadline: float | None, improve_s: float | None, improve_plan: bool, max_k: int,
              improve_work: int | None, stats: list[int], log: list[str], bfws_nodes: int | None,
              max_generated: int | None = None) -> tuple[list[int] | None, float | None]:
    """SIW's first plan, then the beam over its serialisations (:func:`beam_improve`); ``None``
    when SIW fails. Returns the plan and the deadline of the improvement phases (``improve_s``
    from the first plan)."""
    t0 = time.perf_counter()
    segments = siw(ct, deadline, max_k, stats, bfws_nodes, max_generated)
    if segments is None:
        return None, deadline
    log.append(f"siw: first plan cost {segments[-1].g if segments else 0.0:.3f} "
               f"({time.perf_counter() - t0:.2f} s)")
    end = _end(deadline, improve_s)
    if improve_plan and segments:
        segments = beam_improve(ct, segments, end, log=log, stats=stats, max_expanded=improve_work)
    return _flatten(segments), end


def _end(deadline: float | None, improve_s: float | None) -> float | None:
    """Deadline of an improvement phase starting now (``improve_s``, a wall-clock cap, makes plans
    depend on the machine's load: off by default)."""
    return deadline if improve_s is None else _capped(deadline, improve_s)


def _shortened(ct: Compiled, plan: list[int], end: float | None, improve_plan: bool, stats: list[int],
               work: int, log: list[str]) -> list[int]:
    """``plan`` after :func:`shorten`, whose budget follows the ``work`` the plan took (deterministic)."""
    if not improve_plan or not plan:
        return plan
    return shorten(ct, plan, end, max_work=max(SHORTEN_MIN_WORK, work), log=log, stats=stats)


def _portfolio(ct: Compiled, deadline: float | None, improve_s: float | None, improve_plan: bool, max_k: int,
               improve_work: int | None, stats: list[int], log: list[str],
               bfws_nodes: int | None, numeric: bool = False) -> tuple[list[int] | None, bool, bool]:
    """On a task without numeric conditions (or with a numeric goal, ``numeric``: h_FF plus the
    numeric conditions' cost): greedy search on h_FF, then SIW, the cheaper plan.

    Returns ``(plan, proof, tried)``: ``proof`` when the greedy search exhausted the state space,
    ``tried`` false when neither found a plan (the caller runs the complete fallback).
    """
    t0 = time.perf_counter()
    work0 = stats[1]
    if numeric:  # a share of the time, then SIW (which may need only a fraction of a second)
        nodes = NUMERIC_FIRST_NODES
        seg = _quick(deadline, lambda end: gbfs_plan(ct, end, nodes, stats, numeric=True))
    else:
        nodes = GBFS_NODES
        seg = gbfs_plan(ct, deadline, nodes, stats, use_landmarks=True)
    greedy_work = stats[1] - work0
    if seg is None:
        log.append("greedy search (h_FF) exhausted the state space")
        return None, True, True
    if not isinstance(seg, _Segment):
        log.append(f"greedy search (h_FF{' + numeric' * numeric}): node or time limit ({nodes} nodes)")
        plan, end = _siw_plan(ct, deadline, improve_s, improve_plan, max_k, improve_work, stats, log,
                              bfws_nodes)
        if plan is None:
            return None, False, False
        return _shortened(ct, plan, end, improve_plan, stats, stats[1], log), False, True
    log.append(f"greedy search (h_FF): plan cost {seg.g:.3f} ({time.perf_counter() - t0:.2f} s)")
    end = _end(deadline, improve_s)
    best = _shortened(ct, seg.plan, end, improve_plan, stats, stats[1], log)
    if not improve_plan:
        return best, False, True
    # SIW (whose serialisation shortens better in some domains, e.g. gripper's trips), within a
    # work budget, then shortened; at the deadline the greedy plan is kept
    try:
        before = stats[1]
        # without the beam: it improved none of the IPC bench's SIW plans here, and shortening does
        limit = min(bfws_nodes, SIW_AFTER_GBFS_BFWS) if bfws_nodes else None
        budget = min(SIW_AFTER_GBFS_NODES, max(SIW_AFTER_GBFS_MIN, SIW_AFTER_GBFS_FACTOR * greedy_work))
        plan, _ = _siw_plan(ct, end, None, False, max_k, improve_work, stats, log, limit, budget)
        if plan is None:
            log.append("siw: no plan within its work budget")
        else:
            plan = _shortened(ct, plan, end, improve_plan, stats, stats[1] - before, log)
            if float(plan_cost(ct.task, plan)) < float(plan_cost(ct.task, best)) - EPS:
                best = plan
    except SearchTimeout:
        log.append("siw: stopped at the deadline; the greedy plan is kept")
    return best, False, True


def _attempt(task: Task, tol: float, deadline: float | None, improve_plan: bool, max_k: int, serialize: bool,
             fallback: bool, improve_s: float | None, improve_work: int | None, stats: list[int],
             log: list[str], bfws_nodes: int | None = None) -> tuple[list[int] | None, bool]:
    """One search with tolerance ``tol``: the plan (or ``None``) and whether failure is a proof.

    SIW, then its improvement phases; on a task without numeric conditions the portfolio of
    :func:`_portfolio` instead (numeric tasks, such as uavmap's, keep SIW alone: h_FF ignores
    their budget); the complete fallback when these fail.
    """
    ct = Compiled(task, tol)
    t0 = time.perf_counter()
    if serialize and (_numeric_free(task) or task.goal_numeric):
        # a numeric goal is no subgoal of SIW's serialisation (goal facts): the numeric greedy search
        # opens the portfolio there (uavmap's goals are facts: SIW alone, as before)
        plan, proof, tried = _portfolio(ct, deadline, improve_s, improve_plan, max_k, improve_work, stats,
                                        log, bfws_nodes, numeric=not _numeric_free(task))
        if tried:
            return plan, proof
    elif serialize:
        plan, end = _siw_plan(ct, deadline, improve_s, improve_plan, max_k, improve_work, stats, log,
                              bfws_nodes)
        if plan is not None:
            return _shortened(ct, plan, end, improve_plan, stats, stats[1], log), False
    else:
        segments = iw_plan(ct, deadline, max_k, stats)
        if segments is not None:
            log.append(f"iw: first plan cost {segments[-1].g if segments else 0.0:.3f} "
                       f"({time.perf_counter() - t0:.2f} s)")
            plan = _flatten(segments)
            return _shortened(ct, plan, _end(deadline, improve_s), improve_plan, stats, stats[1], log), False
    log.append("width-based search failed")
    if not fallback:
        return None, False
    seg: _Segment | None | str = "limit"
    numeric = not _numeric_free(task)
    if numeric:
        # a quick round first (BFWS(f5) on few nodes, then the greedy search that also counts the
        # steps each violated numeric condition needs, on a share of the time), then the full one
        seg = _quick(deadline, lambda end: complete_search(ct, end, NUMERIC_FIRST_NODES, stats,
                                                          QUICK_BFWS_NODES, numeric=True))
    if seg == "limit":
        seg = complete_search(ct, deadline, stats=stats, numeric=numeric)
    if not isinstance(seg, _Segment):
        return None, seg is None
    log.append(f"complete search: plan cost {seg.g:.3f} ({time.perf_counter() - t0:.2f} s)")
    return _shortened(ct, seg.plan, _end(deadline, improve_s), improve_plan, stats, stats[1], log), False


def solve(task: Task, timeout: float | None = None, improve_plan: bool = True, max_k: int = 2,
          serialize: bool = True, fallback: bool = True, improve_s: float | None = None,
          improve_work: int | None = 900_000, bfws_nodes: int | None = None) -> SearchResult:
    """Plan for ``task`` with SIW (or IW when ``serialize`` is false), then improve.

    Parameters
    ----------
    task : Task
        Grounded task.
    timeout : float or None
        Seconds.
    improve_plan : bool
        Run :func:`beam_improve` after the first SIW plan.
    max_k : int
        Largest width.
    serialize : bool
        SIW (true) or a single IW(1..max_k) on the whole goal (false).
    fallback : bool
        Run :func:`complete_search` when the width-based search fails.
    improve_s : float or None
        Optional wall-clock cap of the improvement phase, seconds (``timeout`` caps it too). Off by
        default: a wall-clock cap makes the plan depend on how busy the machine is, while
        ``improve_work`` alone gives the same plan on any machine.
    improve_work : int or None
        Work budget of the improvement phase (IW(1) work units, see :func:`beam_improve`):
        deterministic, so the same episode gives the same plan on any machine.
    bfws_nodes : int or None
        Node limit of the BFWS(f5) search SIW runs for a subgoal IW(1..max_k) misses (see
        :func:`siw`); ``None``: none.

    Returns
    -------
    SearchResult
        Status, plan (action ids) and exact cost; a ``"solved"`` plan has passed
        :func:`planners.task.check_plan`.
    """
    warm_up()  # JIT compilation is not search time: the limit starts once the kernels are ready
    deadline = None if timeout is None else time.perf_counter() + timeout
    if task.unsolvable:
        return SearchResult("unsolvable", complete=True, log=["goal statically false"])
    stats = [0, 0]
    log: list[str] = []
    exact = _exact_in_floats(task)
    # floating point may misjudge a condition either way: a plan it accepts is checked exactly (and
    # searched again with a safety margin if refused); an exhausted search with inexact data is
    # searched again with a looser tolerance, its plan checked exactly too
    tolerances = [0.0]
    try:
        while tolerances:
            tol = tolerances.pop(0)
            limit = time_limit(timeout) if timeout is not None else contextlib.nullcontext()
            with limit:  # packing the task counts against the limit too
                plan, proof = _attempt(task, tol, deadline, improve_plan, max_k, serialize, fallback,
                                       improve_s, improve_work, stats, log, bfws_nodes)
            if plan is None:
                if proof and exact and tol == 0.0:
                    return SearchResult("unsolvable", expanded=stats[0], generated=stats[1], complete=True,
                                        log=log)
                if proof and tol == 0.0:
                    log.append(f"exhausted with inexact data: searching again with a tolerance of {MARGIN:g}")
                    tolerances.append(MARGIN)
                continue
            ok, why = check_plan(task, plan)
            if ok:
                cost = float(plan_cost(task, plan))
                return SearchResult("solved", plan, cost, stats[0], stats[1], log=log)
            log.append(f"exact check refused the plan ({why})")
            if tol == 0.0:
                log.append(f"searching again with a safety margin of {MARGIN:g}")
                tolerances.append(-MARGIN)
        return SearchResult("unsolvable", expanded=stats[0], generated=stats[1], log=log)
    except (SearchTimeout, GroundingTimeout):
        return SearchResult("timeout", expanded=stats[0], generated=stats[1], log=log)


# ----------------------------------------------------------------------------- warm-up

_warm = False


def warm_up() -> None:
    """Compile (or load from numba's disk cache) the search kernels, once per process.

    The engines call it when they are created, so the first episode's time limit is not spent by
    the JIT compiler (about 12 s on a machine whose numba cache is empty, 0.3 s once cached).
    """
    global _warm
    if _warm:
        return
    _warm = True
    # a two-fact task with a numeric precondition, a conditional effect and an invariant
    x = LinearExpr({0: 1}, 0)
    act = Action("a", pre=0b01, add=0b10, numeric_pre=[LinearCondition(x + LinearExpr({}, -5), "<=")],
                 numeric_eff=[NumericEffect(0, "increase", LinearExpr({}, 1))])
    task = Task(facts=["(p)", "(q)"], numeric_names=["(x)"], actions=[act], init=0b01, init_numeric=[0],
                goal=0b10, goal_facts=[1], constraints=[LinearCondition(x + LinearExpr({}, -9), "<=")],
                forbidden=[(0b11, 0)])
    ct = Compiled(task)
    for width in (0, 1, 2, 3, 4, 5):
        ct.fast.search(ct.init, ct.init_values, 0.0, 0.0, ct.fast.pack(0), 0, True, 1, width, None, 0.0)
    ct.fast.gbfs(ct.init, ct.init_values, 0.0, 0.0)
    ct.fast.gbfs(ct.init, ct.init_values, 0.0, 0.0, numeric=True)
    ct.fast.gbfs(ct.init, ct.init_values, 0.0, 0.0, use_landmarks=True)
    shorten(ct, [0, 0], lengths=(2,))  # the replay, window and elimination kernels
