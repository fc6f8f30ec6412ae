"""Width-based search over a grounded :class:`planners.task.Task`.

* :func:`iw` -- Iterated Width IW(k), k = 1 or 2: a cost-ordered search that
  prunes every generated state that makes no new fact (k=1) or fact pair (k=2)
  true (Lipovetzky & Geffner 2012).
* :func:`siw` -- Serialized IW: from the current state, IW until one more goal
  fact holds with all goals achieved so far kept, then restart from there.
* numeric pruning: an action whose numeric preconditions fail is not applicable
  and a successor that violates a global numeric constraint is discarded (the
  paper's budget pruning, Ivankovic et al. 2014 style state constraints).
* :func:`beam_improve` -- the improvement phase run by :func:`solve`: an anytime,
  cost-bounded beam search whose successors are the cheapest IW(1) target states
  (subgoal states, possibly with several goals achieved as side effects), layered
  by the number of goals achieved, for growing beam widths within a time slice;
  kept only when strictly cheaper than the first plan.
* :func:`improve` -- an older, optional improvement (not run by :func:`solve`): a
  goal-to-goal cost matrix measured by IW probes, a 2-opt / or-opt tour over it,
  and a re-serialisation in the new goal order, kept only if valid and cheaper.
* IW(1) runs in compiled code (:mod:`planners.fast`, numba) with the same
  semantics; IW(2) and the complete fallback stay in Python.
* :func:`complete_search` -- greedy best-first search with duplicate detection,
  the complete fallback used when SIW's serialisation fails (e.g. a greedy goal
  order that exhausts the budget).

States are ``(facts: int bitset, values: tuple of float)``.

Examples
--------
>>> from planners.grounding import ground  # doctest: +SKIP
>>> result = solve(ground(problem))  # doctest: +SKIP
>>> result.status, result.cost, [task.actions[i].label for i in result.plan]  # doctest: +SKIP
"""

from __future__ import annotations

import heapq
import time
from dataclasses import dataclass, field

import numpy as np

from planners.fast import FastTask
from planners.task import EPS, LinearCondition, LinearExpr, Task, compare, indices

INF = float("inf")
_KINDS = {"assign": 0, "increase": 1, "decrease": -1}
_OPS = {"<=": 0, "<": 1, ">=": 2, ">": 3, "==": 4, "!=": 5}


class SearchTimeout(Exception):
    """Raised inside the search when the deadline passes."""


# ----------------------------------------------------------------------------- compiled task

def _terms(expr: LinearExpr) -> tuple[tuple[tuple[int, float], ...], float]:
    return tuple(expr.coefs.items()), expr.const


def _cond(c: LinearCondition) -> tuple:
    terms, const = _terms(c.expr)
    return terms, const, _OPS[c.op]


def _holds(conds: tuple, values: tuple[float, ...]) -> bool:
    """Evaluate compiled linear conditions."""
    for terms, const, op in conds:
        v = const
        for var, coef in terms:
            v += coef * values[var]
        if not compare(v, op):
            return False
    return True


def _backtrack(nodes: list[tuple], idx: int) -> list[int]:
    """The actions from the root to node ``idx``; a node is ``(facts, values, g, parent, action)``."""
    plan = []
    while nodes[idx][3] >= 0:
        plan.append(nodes[idx][4])
        idx = nodes[idx][3]
    plan.reverse()
    return plan


#: Compiled actions keyed on the (shared) action list of a cached grounding.
_OPS_CACHE: dict[int, tuple] = {}


class Compiled:
    """A :class:`Task` compiled to tuples for the search loop.

    Parameters
    ----------
    task : Task
        The grounded task of the episode.
    """

    def __init__(self, task: Task, fast: bool = True) -> None:
        self.task = task
        self.fast = FastTask(task) if fast else None
        init_values = tuple(task.init_numeric)
        self.constraints = tuple(_cond(c) for c in task.constraints)
        self.metric = task.metric
        self.metric_terms = _terms(task.metric_expr) if task.metric_expr is not None else None
        self.metric0 = self._metric_value(init_values)
        hit = _OPS_CACHE.get(id(task.actions))
        if hit is None or hit[0] is not task.actions:
            self._build_ops(task)
            _OPS_CACHE[id(task.actions)] = (task.actions, self.ops, self.groups, self.always, self.keymask)
            while len(_OPS_CACHE) > 8:
                _OPS_CACHE.pop(next(iter(_OPS_CACHE)))
        else:
            _, self.ops, self.groups, self.always, self.keymask = hit
        self.goal = task.goal
        self.goal_neg = task.goal_neg
        self.goal_numeric = tuple(_cond(c) for c in task.goal_numeric)

    def _build_ops(self, task: Task) -> None:
        """Compile the actions (shared by the episodes of one grounding) into tuples."""
        self.ops = []
        for a in task.actions:
            cost_terms = None
            cost = a.cost
            if a.cost_expr is not None:
                cost_terms = _terms(a.cost_expr)
            effs = tuple((e.var, _KINDS[e.kind], *_terms(e.expr)) for e in a.numeric_eff)
            conds = tuple((ce.pos, ce.neg, ce.add, ce.delete, tuple(_cond(c) for c in ce.numeric_pre),
                           tuple((e.var, 0 if e.kind == "assign" else 1 if e.kind == "increase" else -1,
                                  *_terms(e.expr)) for e in ce.numeric_eff))
                          for ce in a.conditional)
            self.ops.append((a.pre, a.neg_pre, a.add, a.delete, tuple(_cond(c) for c in a.numeric_pre),
                             effs, conds, cost, cost_terms))
        # successor generator: each action keyed on its most selective precondition fact
        count: dict[int, int] = {}
        for a in task.actions:
            for f in indices(a.pre):
                count[f] = count.get(f, 0) + 1
        self.groups: dict[int, list[int]] = {}
        self.always: list[int] = []
        for i, a in enumerate(task.actions):
            pre = indices(a.pre)
            if not pre:
                self.always.append(i)
                continue
            key = min(pre, key=lambda f: count[f])
            self.groups.setdefault(key, []).append(i)
        self.keymask = 0
        for f in self.groups:
            self.keymask |= 1 << f

    def _metric_value(self, values: tuple[float, ...]) -> float:
        if self.metric_terms is None:
            return 0.0
        terms, const = self.metric_terms
        return const + sum(c * values[v] for v, c in terms)

    def is_goal(self, facts: int, values: tuple[float, ...]) -> bool:
        """Whether ``(facts, values)`` satisfies the whole goal."""
        return (facts & self.goal == self.goal and not facts & self.goal_neg
                and _holds(self.goal_numeric, values))

    def successors(self, facts: int, values: tuple[float, ...], g: float):
        """Yield ``(action id, facts', values', g')`` for every applicable action."""
        m = facts & self.keymask
        cands: list[int] = list(self.always)
        groups = self.groups
        while m:
            low = m & -m
            cands.extend(groups[low.bit_length() - 1])
            m ^= low
        ops = self.ops
        for i in cands:
            pre, neg, add, dele, npre, effs, conds, cost, cost_terms = ops[i]
            if facts & pre != pre or facts & neg:
                continue
            if npre and not _holds(npre, values):
                continue
            nv = values
            if effs or conds:
                nv = list(values)
                for var, kind, terms, const in effs:
                    v = const
                    for w, c in terms:
                        v += c * values[w]
                    nv[var] = v if kind == 0 else nv[var] + kind * v
            for cpos, cneg, cadd, cdel, cnum, ceffs in conds:
                if facts & cpos == cpos and not facts & cneg and (not cnum or _holds(cnum, values)):
                    add |= cadd
                    dele |= cdel
                    for var, kind, terms, const in ceffs:
                        v = const
                        for w, c in terms:
                            v += c * values[w]
                        nv[var] = v if kind == 0 else nv[var] + kind * v
            if nv is not values:
                nv = tuple(nv)
                if self.constraints and not _holds(self.constraints, nv):
                    continue
            nf = (facts & ~dele) | add
            if self.metric == "final-value":
                ng = self._metric_value(nv) - self.metric0
            elif self.metric == "action-costs":
                if cost_terms is not None:
                    terms, const = cost_terms
                    ng = g + const + sum(c * values[v] for v, c in terms)
                else:
                    ng = g + cost
            else:
                ng = g + 1.0
            yield i, nf, nv, ng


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
        Plan cost under the task's metric.
    expanded, generated : int
        Search statistics.
    complete : bool
        For ``"unsolvable"``: whether the proof comes from a complete search.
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
    facts: int
    values: tuple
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


def fast_iw(ct: Compiled, facts: int, values: tuple, g0: float, keep: int, need: int, full: bool,
            max_targets: int = 1, stats: list | None = None) -> list[_Segment]:
    """IW(1) of :func:`iw` in compiled code (:mod:`planners.fast`), up to ``max_targets`` targets.

    A target state contains every fact of ``keep``, at least ``need`` goal facts and, when ``full``,
    satisfies the whole goal. Returns the segments to the targets, cheapest first (empty when IW(1)
    pruned every path to a target).
    """
    ft = ct.fast
    out = ft.iw1(ft.pack(facts), np.asarray(values, dtype=np.float64), g0, ct.metric0, ft.pack(keep),
                 need, full, max_targets)
    targets, nf, nv, ng, parent, action, expanded, generated = out
    if stats is not None:
        stats[0] += int(expanded)
        stats[1] += int(generated)
    return [_Segment(_path(parent, action, int(t)), ft.unpack(nf[t]), tuple(float(x) for x in nv[t]),
                     float(ng[t])) for t in targets]


# ----------------------------------------------------------------------------- IW

def iw(ct: Compiled, facts: int, values: tuple, g0: float, is_target, k: int = 1,
       deadline: float | None = None, stats: list | None = None) -> _Segment | None:
    """Cost-ordered IW(k) from ``(facts, values)`` to the cheapest state passing ``is_target``.

    Parameters
    ----------
    ct : Compiled
        Compiled task.
    facts, values, g0 : int, tuple, float
        Start state and its accumulated cost.
    is_target : callable
        ``is_target(facts, values) -> bool``.
    k : int
        Width bound (1 or 2).
    deadline : float or None
        ``time.perf_counter()`` limit.
    stats : list or None
        ``[expanded, generated]`` counters updated in place.

    Returns
    -------
    _Segment or None
        The plan segment reaching the target, or ``None`` if IW(k) pruned all paths.
    """
    _check_deadline(deadline)
    seen = facts
    best_g: dict[int, float] = {}
    pairs: set[tuple[int, int]] = set()
    if k >= 2:
        fl = indices(facts)
        pairs = {(a, b) for a in fl for b in fl if a < b}
    nodes = [(facts, values, g0, -1, -1)]
    heap = [(g0, 0)]
    counter = 0
    expanded = generated = 0
    while heap:
        g, idx = heapq.heappop(heap)
        f, v, _, _, _ = nodes[idx]
        if is_target(f, v):
            plan = _backtrack(nodes, idx)
            if stats is not None:
                stats[0] += expanded
                stats[1] += generated
            return _Segment(plan, f, v, g)
        expanded += 1
        if expanded & 255 == 0:
            _check_deadline(deadline)
        for a, nf, nv, ng in ct.successors(f, v, g):
            generated += 1
            new = nf & ~seen
            novel = bool(new)
            if not novel:
                # cost-aware novelty: a fact reached again, more cheaply than before, counts as new
                added = nf & ~f
                while added:
                    low = added & -added
                    if ng < best_g.get(low, INF) - EPS:
                        novel = True
                        break
                    added ^= low
            if novel:
                added = nf & ~f
                while added:
                    low = added & -added
                    if ng < best_g.get(low, INF):
                        best_g[low] = ng
                    added ^= low
            if k >= 2 and not novel:
                fresh = indices(nf & ~f)
                if fresh:
                    fl = indices(nf)
                    for x in fresh:
                        for y in fl:
                            p = (x, y) if x < y else (y, x)
                            if x != y and p not in pairs:
                                pairs.add(p)
                                novel = True
            elif k >= 2 and novel:
                fl = indices(nf)
                for x in indices(nf & ~f):
                    for y in fl:
                        if x != y:
                            pairs.add((x, y) if x < y else (y, x))
            if not novel:
                continue
            seen |= nf
            counter += 1
            nodes.append((nf, nv, ng, idx, a))
            heapq.heappush(heap, (ng, counter))
    if stats is not None:
        stats[0] += expanded
        stats[1] += generated
    return None


def _goal_count(ct: Compiled, facts: int) -> int:
    return (facts & ct.goal).bit_count()


def siw(ct: Compiled, deadline: float | None = None, order: list[int] | None = None,
        max_k: int = 2, stats: list | None = None) -> tuple[list[_Segment], int] | None:
    """Serialized IW.

    Parameters
    ----------
    ct : Compiled
        Compiled task.
    deadline : float or None
        Time limit (``time.perf_counter()``).
    order : list of int or None
        If given, the goal facts are achieved in this order (used by
        :func:`improve`); otherwise any one more goal at a time.
    max_k : int
        Largest width tried per subgoal.
    stats : list or None
        ``[expanded, generated]`` counters.

    Returns
    -------
    (list of _Segment, int) or None
        The segments of the plan and the number of subgoals, or ``None`` if a
        subgoal could not be reached within width ``max_k``.
    """
    task = ct.task
    facts = task.init
    values = tuple(task.init_numeric)
    g = 0.0
    segments: list[_Segment] = []
    todo = list(order) if order is not None else None
    while not ct.is_goal(facts, values):
        achieved = facts & ct.goal
        n = achieved.bit_count()
        if todo is not None:
            while todo and facts >> todo[0] & 1:
                todo.pop(0)
        if todo:
            want = achieved | (1 << todo[0])

            def target(f: int, v: tuple, want: int = want) -> bool:
                return f & want == want
        elif n < ct.goal.bit_count():

            def target(f: int, v: tuple, achieved: int = achieved, n: int = n) -> bool:
                return f & achieved == achieved and (f & ct.goal).bit_count() > n
        else:
            target = ct.is_goal
        seg = None
        for k in range(1, max_k + 1):
            if k == 1 and ct.fast is not None:
                _check_deadline(deadline)
                if todo:
                    keep, need, full = want, 0, False
                elif n < ct.goal.bit_count():
                    keep, need, full = achieved, n + 1, False
                else:
                    keep, need, full = 0, 0, True
                found = fast_iw(ct, facts, values, g, keep, need, full, 1, stats)
                seg = found[0] if found else None
            else:
                seg = iw(ct, facts, values, g, target, k, deadline, stats)
            if seg is not None:
                break
        if seg is None:
            return None
        segments.append(seg)
        facts, values, g = seg.facts, seg.values, seg.g
    return segments, len(segments)


def _flatten(segments: list[_Segment]) -> list[int]:
    return [a for s in segments for a in s.plan]


# ----------------------------------------------------------------------------- improvement

def _probe(ct: Compiled, facts: int, values: tuple, goals: list[int],
           deadline: float | None) -> dict[int, float]:
    """Cost from ``(facts, values)`` to the first state where each goal fact holds (IW(1))."""
    found: dict[int, float] = {}
    remaining = {gf for gf in goals if not facts >> gf & 1}
    for gf in goals:
        if facts >> gf & 1:
            found[gf] = 0.0
    g0 = ct._metric_value(values) - ct.metric0 if ct.metric == "final-value" else 0.0
    seen = facts
    best_g: dict[int, float] = {}
    heap = [(g0, 0)]
    nodes = [(facts, values)]
    counter = 0
    while heap and remaining:
        g, idx = heapq.heappop(heap)
        f, v = nodes[idx]
        for gf in list(remaining):
            if f >> gf & 1:
                remaining.discard(gf)
                found[gf] = g - g0
        if not remaining:
            break
        if counter & 255 == 0:
            _check_deadline(deadline)
        for _, nf, nv, ng in ct.successors(f, v, g):
            novel = bool(nf & ~seen)
            added = nf & ~f
            while added:
                low = added & -added
                if ng < best_g.get(low, INF) - EPS:
                    best_g[low] = ng
                    novel = True
                added ^= low
            if novel:
                seen |= nf
                counter += 1
                nodes.append((nf, nv))
                heapq.heappush(heap, (ng, counter))
    return found


def _tour_cost(order: list[int], start_cost: dict[int, float], m: dict[int, dict[int, float]]) -> float:
    total = start_cost.get(order[0], 1e18)
    for a, b in zip(order, order[1:]):
        total += m[a].get(b, 1e18)
    return total


def _two_opt(order: list[int], start_cost: dict[int, float], m: dict[int, dict[int, float]],
             deadline: float | None) -> list[int]:
    """2-opt and or-opt (move one goal) on an open path, best improvement until none."""
    best = list(order)
    best_cost = _tour_cost(best, start_cost, m)
    improved = True
    n = len(best)
    while improved:
        improved = False
        _check_deadline(deadline)
        for i in range(n - 1):
            for j in range(i + 1, n):
                cand = best[:i] + best[i:j + 1][::-1] + best[j + 1:]
                c = _tour_cost(cand, start_cost, m)
                if c < best_cost - 1e-9:
                    best, best_cost, improved = cand, c, True
        for i in range(n):
            for j in range(n):
                if i == j:
                    continue
                cand = best[:i] + best[i + 1:]
                cand.insert(j, best[i])
                c = _tour_cost(cand, start_cost, m)
                if c < best_cost - 1e-9:
                    best, best_cost, improved = cand, c, True
    return best


def _achievement_order(ct: Compiled, segments: list[_Segment]) -> tuple[list[int], list[tuple[int, tuple]]]:
    """Goal facts in the order the plan first makes them true, and the state after each."""
    task = ct.task
    facts = task.init
    order: list[int] = []
    states: list[tuple[int, tuple]] = []
    for seg in segments:
        new = seg.facts & ct.goal & ~facts
        for gf in indices(new):
            if gf not in order:
                order.append(gf)
                states.append((seg.facts, seg.values))
        facts |= seg.facts
    return order, states


def improve(ct: Compiled, segments: list[_Segment], deadline: float | None, rounds: int = 2,
            log: list[str] | None = None) -> list[_Segment]:
    """Improve a SIW plan by re-ordering its goals.

    Parameters
    ----------
    ct : Compiled
        Compiled task.
    segments : list of _Segment
        The first plan.
    deadline : float or None
        Time limit; on timeout the best plan so far is returned.
    rounds : int
        Matrix / tour / re-serialisation rounds.
    log : list of str or None
        Messages appended here.

    Returns
    -------
    list of _Segment
        The cheapest valid plan found.
    """
    best = segments
    best_cost = segments[-1].g if segments else 0.0
    try:
        for _ in range(rounds):
            order, states = _achievement_order(ct, best)
            if len(order) < 3:
                break
            task = ct.task
            start = _probe(ct, task.init, tuple(task.init_numeric), order, deadline)
            probes = {gf: _probe(ct, f, v, order, deadline) for gf, (f, v) in zip(order, states)}
            truth = {gf: f for gf, (f, _) in zip(order, states)}
            # M[a][b] is measured from the state where a was achieved; when b already held
            # there (b came first in this plan), use the reverse measurement (symmetry guess).
            m: dict[int, dict[int, float]] = {}
            for a in order:
                row = {}
                for b in order:
                    if a == b:
                        continue
                    if not truth[a] >> b & 1:
                        row[b] = probes[a].get(b, 1e18)
                    else:
                        row[b] = probes[b].get(a, 1e18) if not truth[b] >> a & 1 else 0.0
                m[a] = row
            new_order = _two_opt(order, start, m, deadline)
            if new_order == order:
                break
            res = siw(ct, deadline, order=new_order, max_k=1)
            if res is None:
                break
            cand = res[0]
            cost = cand[-1].g if cand else 0.0
            if log is not None:
                log.append(f"improve: goal order cost {best_cost:.3f} -> {cost:.3f}")
            if cost < best_cost - 1e-9:
                best, best_cost = cand, cost
            else:
                break
    except SearchTimeout:
        if log is not None:
            log.append("improve: stopped at the deadline")
    return best


@dataclass
class _BeamNode:
    g: float
    facts: np.ndarray
    values: np.ndarray
    parent: _BeamNode | None
    plan: list[int]


def _beam_plan(node: _BeamNode) -> list[int]:
    parts = []
    while node is not None:
        parts.append(node.plan)
        node = node.parent
    return [a for part in reversed(parts) for a in part]


def _goal_words_count(facts: np.ndarray, goal: np.ndarray) -> int:
    return FastTask.unpack(facts & goal).bit_count()


def beam_improve(ct: Compiled, segments: list[_Segment], deadline: float | None,
                 widths: tuple[int, ...] = (1, 4, 16, 64, 256), branching: int = 6,
                 log: list[str] | None = None, stats: list | None = None,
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
        Compiled task (with its :class:`~planners.fast.FastTask`).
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
    ft = ct.fast
    task = ct.task
    best_cost = segments[-1].g if segments else 0.0
    best: list[_Segment] = segments
    if ft is None or not segments:
        return best
    goal = ft.goal
    n_goal = ct.goal.bit_count()
    root = _BeamNode(0.0, ft.pack(task.init), np.asarray(task.init_numeric, dtype=np.float64), None, [])
    c0 = _goal_words_count(root.facts, goal)
    work = 0
    try:
        for width in widths:
            layers: list[dict[bytes, _BeamNode]] = [{} for _ in range(n_goal + 1)]
            layers[c0][root.facts.tobytes()] = root
            for level in range(c0, n_goal + 1):
                nodes = sorted(layers[level].values(), key=lambda nd: nd.g)[:width]
                layers[level] = {}
                for node in nodes:
                    _check_deadline(deadline)
                    if max_expanded is not None and work >= max_expanded:
                        raise SearchTimeout
                    if node.g >= best_cost - EPS:
                        break
                    if level == n_goal:
                        out = ft.iw1(node.facts, node.values, node.g, ct.metric0, goal, 0, True, 1)
                    else:
                        out = ft.iw1(node.facts, node.values, node.g, ct.metric0, node.facts & goal,
                                     level + 1, False, branching)
                    targets, nf, nv, ng, parent, action, expanded, generated = out
                    work += 12 * int(expanded) + int(generated)
                    if stats is not None:
                        stats[0] += int(expanded)
                        stats[1] += int(generated)
                    for t in targets:
                        g = float(ng[t])
                        if g >= best_cost - EPS:
                            break
                        child = _BeamNode(g, nf[t], nv[t], node, _path(parent, action, int(t)))
                        if level == n_goal:
                            plan = _beam_plan(child)
                            best = [_Segment(plan, ft.unpack(nf[t]), tuple(float(x) for x in nv[t]), g)]
                            best_cost = g
                            continue
                        key = child.facts.tobytes()
                        lvl = _goal_words_count(child.facts, goal)
                        old = layers[lvl].get(key)
                        if old is None or g < old.g - EPS:
                            layers[lvl][key] = child
            if log is not None:
                log.append(f"beam: width {width}: best cost {best_cost:.3f}")
    except SearchTimeout:
        if log is not None:
            log.append("beam: stopped at the deadline or work budget")
    return best


# ----------------------------------------------------------------------------- complete fallback

def complete_search(ct: Compiled, deadline: float | None = None, max_nodes: int = 2_000_000,
                    stats: list | None = None) -> _Segment | None | str:
    """Greedy best-first search on (unachieved goals, cost) with duplicate detection.

    Complete on finite state spaces: returns ``None`` only after exhausting them,
    ``"limit"`` when ``max_nodes`` is hit.
    """
    task = ct.task
    facts = task.init
    values = tuple(task.init_numeric)
    ngoal = ct.goal.bit_count()
    nodes = [(facts, values, 0.0, -1, -1)]
    closed = {(facts, values)}
    heap = [(ngoal - _goal_count(ct, facts), 0.0, 0)]
    counter = 0
    while heap:
        _, g, idx = heapq.heappop(heap)
        f, v, _, _, _ = nodes[idx]
        if ct.is_goal(f, v):
            return _Segment(_backtrack(nodes, idx), f, v, g)
        if counter & 255 == 0:
            _check_deadline(deadline)
        if stats is not None:
            stats[0] += 1
        for a, nf, nv, ng in ct.successors(f, v, g):
            key = (nf, tuple(round(x, 6) for x in nv))
            if key in closed:
                continue
            closed.add(key)
            counter += 1
            if counter > max_nodes:
                return "limit"
            nodes.append((nf, nv, ng, idx, a))
            heapq.heappush(heap, (ngoal - _goal_count(ct, nf), ng, counter))
    return None


# ----------------------------------------------------------------------------- entry point

def solve(task: Task, timeout: float | None = None, improve_plan: bool = True, max_k: int = 2,
          serialize: bool = True, fallback: bool = True, improve_s: float = 0.25,
          improve_work: int | None = 900_000) -> SearchResult:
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
    improve_s : float
        Time-slice cap of the improvement phase, seconds (``timeout`` caps it too).
    improve_work : int or None
        Work budget of the improvement phase (IW(1) work units, see :func:`beam_improve`):
        deterministic, so the same episode gives the same plan on any machine.

    Returns
    -------
    SearchResult
        Status, plan (action ids) and cost.
    """
    from planners.siw import warm_up

    warm_up()  # JIT compilation is not search time: the limit starts once the kernels are ready
    deadline = None if timeout is None else time.perf_counter() + timeout
    if task.unsolvable:
        return SearchResult("unsolvable", complete=True, log=["goal statically false"])
    ct = Compiled(task)
    stats = [0, 0]
    log: list[str] = []
    try:
        if serialize:
            res = siw(ct, deadline, max_k=max_k, stats=stats)
            segments = res[0] if res is not None else None
        else:
            segments = None
            for k in range(1, max_k + 1):
                seg = iw(ct, task.init, tuple(task.init_numeric), 0.0, ct.is_goal, k, deadline, stats)
                if seg is not None:
                    segments = [seg]
                    break
        if segments is not None:
            log.append(f"{'siw' if serialize else 'iw'}: first plan cost "
                       f"{segments[-1].g if segments else 0.0:.3f}")
            if improve_plan and serialize:
                first_cost = segments[-1].g if segments else 0.0
                slice_end = time.perf_counter() + improve_s
                end = slice_end if deadline is None else min(deadline, slice_end)
                segments = beam_improve(ct, segments, end, log=log, stats=stats, max_expanded=improve_work)
                assert not segments or segments[-1].g <= first_cost + EPS
            plan = _flatten(segments)
            cost = segments[-1].g if segments else 0.0
            return SearchResult("solved", plan, cost, stats[0], stats[1], log=log)
        log.append("width-based search failed")
        if not fallback:
            return SearchResult("unsolvable", expanded=stats[0], generated=stats[1], log=log)
        seg = complete_search(ct, deadline, stats=stats)
        if isinstance(seg, _Segment):
            log.append(f"complete search: plan cost {seg.g:.3f}")
            return SearchResult("solved", seg.plan, seg.g, stats[0], stats[1], log=log)
        return SearchResult("unsolvable", expanded=stats[0], generated=stats[1], complete=seg is None,
                            log=log)
    except SearchTimeout:
        return SearchResult("timeout", expanded=stats[0], generated=stats[1], log=log)
