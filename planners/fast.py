"""Numba kernels of the search: a :class:`~planners.task.Task` as flat arrays, one compiled search.

A state is a row of ``W`` 64-bit words (fact ``i`` is bit ``i % 64`` of word ``i // 64``) and a
vector of ``V`` floats (NaN: undefined). :class:`FastTask` packs every ground action (bitset
preconditions and effects, linear numeric conditions and effects, conditional effects, costs), the
state invariants and the numeric goal into numpy arrays once per grounding, and :func:`_search`
runs, in compiled code, one of three searches over them (``width``):

* ``1`` or ``2``: cost-ordered IW(k) (Lipovetzky & Geffner 2012): a generated state is kept only
  if it is *novel*: it makes a fact (k=1) or a pair of facts (k=2) true for the first time, makes a
  fact true more cheaply than before, or makes progress on a numeric resource (see below);
* ``0``, ``3``, ``4``: best-first searches with duplicate detection (complete): greedy on the
  number of unachieved goal facts (``0``), the same with novelty first as in best-first width
  search (``3``, BFWS), greedy on the additive heuristic h_add of the delete relaxation (``4``).

Numeric progress is visible to novelty: each numeric variable read by a condition gets a
preferred direction (a variable that conditions only want smaller, such as a distance flown, or
only larger, such as a battery), and a state is also novel when it brings such a variable to a
better value than any state so far, or makes a fact true with a better value of it than the
states that made the fact true before (a battery swapped at home makes the plots beyond reach
novel again). A variable conditions pull both ways (or test with ``==``) has no direction.

Examples
--------
>>> ft = FastTask(task)  # doctest: +SKIP
>>> out = ft.search(ft.pack(task.init), values, 0.0, keep=ft.pack(0), need=1)  # doctest: +SKIP
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from typing import Any

import numba as nb
import numpy as np
from llvmlite import ir
from numba.core import cgutils
from numba.extending import intrinsic

from planners.grounding import check_time
from planners.task import EPS, OPERATORS, Action, LinearCondition, LinearExpr, Task, compare, indices

#: Operator codes of :func:`planners.task.compare`, effect kinds and metrics as the kernels see them.
OPS = {op: i for i, op in enumerate(OPERATORS)}
KINDS = {"assign": 0, "increase": 1, "decrease": -1}
METRICS = {"plan-length": 0, "action-costs": 1, "final-value": 2}
#: Search outcomes of :func:`_search`.
EXHAUSTED, FOUND, TIMEOUT, NODE_LIMIT = 0, 1, 2, 3
#: Largest pair table of IW(2) (facts squared); beyond it IW(2) is skipped.
MAX_PAIR_TABLE = 40_000_000
#: Packed tables keyed on the (shared) action list of a cached grounding.
_CACHE: dict[tuple, tuple[list[Action], _Packed]] = {}


# ----------------------------------------------------------------------------- packing

class _Terms:
    """Growing CSR table of linear expressions (terms + constant), in floating point."""

    def __init__(self) -> None:
        self.ptr = [0]
        self.var: list[int] = []
        self.coef: list[float] = []
        self.const: list[float] = []

    def add(self, expr: LinearExpr) -> int:
        for v, c in expr.coefs.items():
            self.var.append(v)
            self.coef.append(float(c))
        self.ptr.append(len(self.var))
        self.const.append(float(expr.const))
        return len(self.const) - 1


def directions(task: Task) -> np.ndarray:
    """Preferred direction of each numeric variable: -1 smaller is better, +1 larger, 0 neither.

    Read from every numeric condition (preconditions, conditional-effect conditions, invariants,
    numeric goal) written as ``expr OP 0``: a positive coefficient in a ``<=``/``<`` test prefers
    smaller values, in a ``>=``/``>`` test larger ones; ``==``/``!=`` and mixed uses give 0.
    """
    seen: dict[int, set[int]] = {}
    conds: list[LinearCondition] = list(task.constraints) + list(task.goal_numeric)
    for a in task.actions:
        conds.extend(a.numeric_pre)
        for ce in a.conditional:
            conds.extend(ce.numeric_pre)
    for c in conds:
        for v, coef in c.expr.coefs.items():
            if c.op in ("==", "!="):
                d = 0
            else:
                d = -1 if (coef > 0) == (c.op in ("<=", "<")) else 1
            seen.setdefault(v, set()).add(d)
    out = np.zeros(len(task.numeric_names), np.int64)
    for v, ds in seen.items():
        if len(ds) == 1:
            out[v] = ds.pop()
    return out


BIG = 1000.0
"""Numeric cost of a violated condition no single action improves in the current state."""
IMPROVEMENT_ENTRIES = 2_000_000
"""Largest improvement table built for preconditions too (else the numeric goal only)."""
_NO_IMP = (np.zeros(1, np.int64), np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, np.float64))
_IMP_CACHE: dict[tuple[int, str, str], tuple[Any, tuple[tuple[np.ndarray, ...], bool]]] = {}


def improvements(task: Task) -> tuple[tuple[np.ndarray, ...], bool]:
    """Which effects move each numeric condition of the packing of ``task``, for :func:`_hnum`.

    Conditions are numbered as :func:`_build` numbers them. For condition ``c``, entries
    ``ptr[c]..ptr[c+1]`` give ``(action, effect id, coefficient of the effect's variable in c)``,
    grouped by action (conditional effects are left out). Built for the numeric goal and, when
    the table stays under :data:`IMPROVEMENT_ENTRIES` entries, for every action's numeric
    preconditions (the second value says so).
    """
    key = (id(task.actions), repr(task.constraints), repr(task.goal_numeric))
    hit = _IMP_CACHE.get(key)
    if hit is not None and hit[0] is task.actions:
        return hit[1]
    effects_of: dict[int, list[tuple[int, int]]] = {}
    conds: list[LinearCondition] = []
    eff_id = 0
    for i, a in enumerate(task.actions):
        conds.extend(a.numeric_pre)
        for e in a.numeric_eff:
            effects_of.setdefault(e.var, []).append((i, eff_id))
            eff_id += 1
        for ce in a.conditional:
            conds.extend(ce.numeric_pre)
            eff_id += len(ce.numeric_eff)
    n_pre = len(conds)
    conds.extend(task.constraints)
    first_goal = len(conds)
    conds.extend(task.goal_numeric)

    def entries(c: LinearCondition) -> list[tuple[int, int, float]]:
        out = [(i, f, float(k)) for v, k in c.expr.coefs.items() for i, f in effects_of.get(v, ())]
        return sorted(out)

    total = sum(len(effects_of.get(v, ())) for c in conds[:n_pre] for v in c.expr.coefs)
    with_pre = total <= IMPROVEMENT_ENTRIES
    ptr = [0]
    act: list[int] = []
    eff: list[int] = []
    coef: list[float] = []
    for k, c in enumerate(conds):
        if k >= first_goal or (with_pre and k < n_pre):
            for i, f, x in entries(c):
                act.append(i)
                eff.append(f)
                coef.append(x)
        ptr.append(len(act))
    i64 = np.int64
    out = ((np.array(ptr, i64), np.array(act, i64), np.array(eff, i64), np.array(coef, np.float64)), with_pre)
    _IMP_CACHE.clear()
    _IMP_CACHE[key] = (task.actions, out)
    return out


@dataclass
class _Packed:
    """The episode-independent arrays of a grounding (actions, invariants, metric, numeric goal)."""

    n_words: int
    n_facts: int
    n_vars: int
    arrays: tuple
    index: tuple
    goal_num: np.ndarray
    metric: int
    metric_expr: int
    prefs: tuple[np.ndarray, np.ndarray]
    forbid: tuple[np.ndarray, np.ndarray]
    relaxed: tuple[np.ndarray, ...]
    op_action: np.ndarray


def _pack(bitset: int, w: int) -> np.ndarray:
    return np.frombuffer(bitset.to_bytes(w * 8, "little"), dtype=np.uint64).copy()


def _build(task: Task, w: int) -> _Packed:
    """Pack the episode-independent part of ``task``."""
    acts = task.actions
    n = len(acts)
    pre = np.zeros((n, w), np.uint64)
    neg = np.zeros((n, w), np.uint64)
    add = np.zeros((n, w), np.uint64)
    dele = np.zeros((n, w), np.uint64)
    exprs = _Terms()
    cond_expr: list[int] = []
    cond_op: list[int] = []

    def cond(c: LinearCondition) -> int:
        cond_expr.append(exprs.add(c.expr))
        cond_op.append(OPS[c.op])
        return len(cond_op) - 1

    eff_var: list[int] = []
    eff_kind: list[int] = []
    eff_expr: list[int] = []
    npre_ptr: list[int] = [0]
    npre_ids: list[int] = []
    eff_ptr = [0]
    ce_ptr = [0]
    ce_bits: list[tuple[int, int, int, int]] = []
    ce_npre_ptr: list[int] = [0]
    ce_npre_ids: list[int] = []
    ce_eff_ptr = [0]
    cost_const = np.zeros(n)
    cost_expr = np.full(n, -1, np.int64)

    def add_effects(effects: list) -> None:
        for e in effects:
            eff_var.append(e.var)
            eff_kind.append(KINDS[e.kind])
            eff_expr.append(exprs.add(e.expr))

    for i, a in enumerate(acts):
        if i & 255 == 0:
            check_time()  # a search's time limit holds while its task is packed (about 1 s for 10^4 actions)
        pre[i] = _pack(a.pre, w)
        neg[i] = _pack(a.neg_pre, w)
        add[i] = _pack(a.add, w)
        dele[i] = _pack(a.delete, w)
        npre_ids.extend(cond(c) for c in a.numeric_pre)
        npre_ptr.append(len(npre_ids))
        add_effects(a.numeric_eff)
        eff_ptr.append(len(eff_var))
        for ce in a.conditional:
            ce_bits.append((ce.pos, ce.neg, ce.add, ce.delete))
            ce_npre_ids.extend(cond(c) for c in ce.numeric_pre)
            ce_npre_ptr.append(len(ce_npre_ids))
            add_effects(ce.numeric_eff)
            ce_eff_ptr.append(len(eff_var))
        ce_ptr.append(len(ce_bits))
        cost_const[i] = float(a.cost)
        if a.cost_expr is not None:
            cost_expr[i] = exprs.add(a.cost_expr)
    ce_arr = np.zeros((4, max(len(ce_bits), 1), w), np.uint64)
    for j, bits4 in enumerate(ce_bits):
        for k in range(4):
            ce_arr[k, j] = _pack(bits4[k], w)
    cons_ids = [cond(c) for c in task.constraints]
    goal_num_ids = [cond(c) for c in task.goal_numeric]
    metric_expr = exprs.add(task.metric_expr) if task.metric_expr is not None else -1
    i64 = np.int64
    arrays = (
        pre, neg, add, dele,
        np.array(npre_ptr, i64), np.array(npre_ids, i64),
        np.array(eff_ptr, i64), np.array(eff_var, i64), np.array(eff_kind, i64), np.array(eff_expr, i64),
        np.array(ce_ptr, i64), ce_arr, np.array(ce_npre_ptr, i64), np.array(ce_npre_ids, i64),
        np.array(ce_eff_ptr, i64),
        np.array(cond_expr, i64), np.array(cond_op, i64),
        np.array(exprs.ptr, i64), np.array(exprs.var, i64), np.array(exprs.coef, np.float64),
        np.array(exprs.const, np.float64),
        cost_const, cost_expr, np.array(cons_ids, i64),
    )
    # successor index: each action keyed on its rarest precondition fact
    count: dict[int, int] = {}
    for a in acts:
        for f in indices(a.pre):
            count[f] = count.get(f, 0) + 1
    keyed: dict[int, list[int]] = {}
    always: list[int] = []
    for i, a in enumerate(acts):
        fs = indices(a.pre)
        if fs:
            keyed.setdefault(min(fs, key=lambda f: count[f]), []).append(i)
        else:
            always.append(i)
    key_ptr = [0]
    key_act: list[int] = []
    for f in range(w * 64):
        key_act.extend(keyed.get(f, ()))
        key_ptr.append(len(key_act))
    index = (np.array(key_ptr, i64), np.array(key_act, i64), np.array(always, i64),
             _pack(sum(1 << f for f in keyed), w))
    dirs = directions(task)
    pvar = np.flatnonzero(dirs).astype(i64)
    forbid_p = np.zeros((len(task.forbidden), w), np.uint64)
    forbid_a = np.zeros((len(task.forbidden), w), np.uint64)
    for j, (p, q) in enumerate(task.forbidden):
        forbid_p[j] = _pack(p, w)
        forbid_a[j] = _pack(q, w)
    return _Packed(w, max(task.n_facts, 1), len(task.numeric_names), arrays, index,
                   np.array(goal_num_ids, i64), METRICS[task.metric], metric_expr,
                   (pvar, dirs[pvar].astype(np.float64)), (forbid_p, forbid_a), *_relaxed(task))


def _relaxed(task: Task) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """Delete relaxation of ``task`` for the additive heuristic: unit-cost operators as CSR tables.

    Each action gives one operator (its positive preconditions, its adds) and each conditional
    effect one more (with the effect's condition added); numeric conditions are ignored (a
    relaxation). Returns ``(op_of_fact_ptr, op_of_fact, n_pre, add_ptr, add_ids, pre_ptr, pre_ids)``
    and the action of each operator.
    """
    pres: list[list[int]] = []
    adds: list[list[int]] = []
    owner: list[int] = []
    for i, a in enumerate(task.actions):
        pres.append(indices(a.pre))
        adds.append(indices(a.add))
        owner.append(i)
        for ce in a.conditional:
            if ce.add:
                pres.append(sorted(set(indices(a.pre)) | set(indices(ce.pos))))
                adds.append(indices(ce.add))
                owner.append(i)
    n_facts = max(task.n_facts, 1)
    by_fact: list[list[int]] = [[] for _ in range(n_facts)]
    for r, pre in enumerate(pres):
        for f in pre:
            by_fact[f].append(r)
    i64 = np.int64
    of_ptr = np.cumsum([0] + [len(x) for x in by_fact]).astype(i64)
    add_ptr = np.cumsum([0] + [len(x) for x in adds]).astype(i64)
    pre_ptr = np.cumsum([0] + [len(x) for x in pres]).astype(i64)
    return ((of_ptr, np.array([r for x in by_fact for r in x], i64), np.array([len(p) for p in pres], i64),
             add_ptr, np.array([f for x in adds for f in x], i64), pre_ptr,
             np.array([f for x in pres for f in x], i64)), np.array(owner, i64))


LANDMARK_WORK = 3_000_000
"""Work budget (precondition unions) of the landmark computation (:func:`landmarks`): a task that
needs more is searched without landmarks, the same way on every machine."""

_NO_LM = (np.zeros(0, np.int64), np.zeros((0, 1), np.uint64))


def landmarks(relaxed: tuple[np.ndarray, ...], n_facts: int, init: int, goal: int, w: int
              ) -> tuple[np.ndarray, np.ndarray]:
    """Fact landmarks of the delete relaxation from ``init`` (Zhu & Givan 2003; Keyder, Richter &
    Helmert 2010): ``LM(f)``, the facts every relaxed plan reaching ``f`` makes true, is the fixpoint
    of ``LM(f) = {f} | intersection over the operators adding f of (union of LM(p), p a
    precondition)``; the goal's landmarks are the union of its facts' ``LM``. Every plan of the
    task makes each of them true at some point (a relaxed plan does, and each plan's relaxation is
    one).

    Returns ``(ids, before)``: the landmarks' fact ids and, for each, the landmarks that are
    preconditions of every operator adding it (as fact words: an approximation of LAMA's
    greedy-necessary orderings, used to count a landmark needed again). Empty when the goal is
    relaxed-unreachable or the work budget :data:`LANDMARK_WORK` is exceeded.
    """
    of_ptr, of_ops, n_pre, add_ptr, add_ids, pre_ptr, pre_ids = (x.tolist() for x in relaxed)
    n_ops = len(n_pre)
    lm: list[int | None] = [None] * n_facts  # None: not reached yet (the top element)
    unsat = list(n_pre)
    pending: list[int] = [r for r in range(n_ops) if unsat[r] == 0]
    queued = [False] * n_ops
    for r in pending:
        queued[r] = True
    f = 0
    x = init
    while x:
        if x & 1:
            lm[f] = 1 << f
            for t in range(of_ptr[f], of_ptr[f + 1]):
                r = of_ops[t]
                unsat[r] -= 1
                if unsat[r] == 0 and not queued[r]:
                    queued[r] = True
                    pending.append(r)
        x >>= 1
        f += 1
    work = 0
    head = 0
    while head < len(pending):
        r = pending[head]
        head += 1
        queued[r] = False
        union = 0
        for t in range(pre_ptr[r], pre_ptr[r + 1]):
            union |= lm[pre_ids[t]] or 0
        work += pre_ptr[r + 1] - pre_ptr[r] + add_ptr[r + 1] - add_ptr[r]
        if work > LANDMARK_WORK:
            return _NO_LM
        for t in range(add_ptr[r], add_ptr[r + 1]):
            f = add_ids[t]
            old = lm[f]
            new = union | (1 << f) if old is None else old & (union | (1 << f))
            if new == old:
                continue
            lm[f] = new
            for u in range(of_ptr[f], of_ptr[f + 1]):
                r2 = of_ops[u]
                if old is None:
                    unsat[r2] -= 1
                if unsat[r2] == 0 and not queued[r2]:
                    queued[r2] = True
                    pending.append(r2)
        if head > 1 << 16:  # drop the processed part of the queue now and then
            pending = pending[head:]
            head = 0
    found = 0
    for f in indices(goal):
        if lm[f] is None:
            return _NO_LM
        found |= lm[f]  # type: ignore[operator]
    ids = indices(found)
    pos = {f: k for k, f in enumerate(ids)}
    common: list[int | None] = [None] * len(ids)
    for r in range(n_ops):
        if unsat[r] != 0:
            continue
        pre = 0
        for t in range(pre_ptr[r], pre_ptr[r + 1]):
            pre |= 1 << pre_ids[t]
        for t in range(add_ptr[r], add_ptr[r + 1]):
            k = pos.get(add_ids[t])
            if k is not None:
                c = common[k]
                common[k] = pre if c is None else c & pre
    before = np.zeros((max(len(ids), 1), w), np.uint64)
    for k, c in enumerate(common):
        if c:
            before[k] = _pack(c & found, w)
    return np.array(ids, np.int64), before


class FastTask:
    """A task's actions, goal, invariants and numeric goal as numpy arrays for :func:`_search`.

    Parameters
    ----------
    task : Task
        The grounded task (only its actions, goal, invariants and metric are read; the initial
        state is passed to each search call). The packing of the actions is shared by the episodes
        of one cached grounding.
    """

    def __init__(self, task: Task) -> None:
        self.task = task
        w = (max(task.n_facts, 1) + 63) // 64
        key = (id(task.actions), len(task.actions), w, repr(task.constraints), repr(task.goal_numeric),
               repr(task.metric_expr), task.metric, tuple(task.forbidden))
        hit = _CACHE.get(key)
        if hit is not None and hit[0] is task.actions:
            packed = hit[1]
        else:
            packed = _build(task, w)
            _CACHE[key] = (task.actions, packed)
            while len(_CACHE) > 8:
                _CACHE.pop(next(iter(_CACHE)))
        self.packed = packed
        self.index = packed.index
        self.n_words = w
        self.goal = self.pack(task.goal)
        self.goal_neg = self.pack(task.goal_neg)

    def restrict(self, init: np.ndarray) -> int:
        """Leave out of the successor index the actions no state reachable from ``init`` can apply.

        A cached grounding keeps every action of its objects, so that other episodes (other
        initial states) can reuse it; from one initial state, an action whose positive
        preconditions are not all reachable in the delete relaxation (every conditional add
        counted) is never applicable, so leaving it out changes no search, only its speed.
        Returns the number of actions kept.
        """
        p = self.packed
        pre, add, ce_ptr, ce = p.arrays[0], p.arrays[2], p.arrays[10], p.arrays[11]
        ok = _relaxed_applicable(pre, add, ce_ptr, ce, init)
        key_ptr, key_act, always, keymask = p.index
        keep = ok[key_act]
        new_ptr = np.concatenate(([0], np.cumsum(keep))).astype(np.int64)[key_ptr]  # kept before each group
        self.index = (new_ptr, key_act[keep], always[ok[always]], keymask)
        return int(ok.sum())

    def pack(self, bitset: int) -> np.ndarray:
        """Words of a Python ``int`` bitset."""
        return _pack(bitset, self.n_words)

    @staticmethod
    def unpack(words: np.ndarray) -> int:
        """Python ``int`` bitset of a row of words."""
        return int.from_bytes(np.ascontiguousarray(words).tobytes(), "little")

    def values(self, numeric: list[Any] | tuple[Any, ...]) -> np.ndarray:
        """Float vector of exact values (``None`` -> NaN, undefined)."""
        return np.array([np.nan if x is None else float(x) for x in numeric], dtype=np.float64)

    def metric_value(self, values: np.ndarray) -> float:
        """Value of the final-value metric expression on ``values`` (0 for other metrics)."""
        p = self.packed
        if p.metric_expr < 0:
            return 0.0
        ptr, var, coef, const = p.arrays[17:21]
        e = p.metric_expr
        return float(const[e] + sum(coef[t] * values[var[t]] for t in range(ptr[e], ptr[e + 1])))

    def trajectory(self, facts: np.ndarray, values: np.ndarray, metric0: float, plan: list[int],
                   tol: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
        """States (words, values) and costs along ``plan`` (:func:`_trajectory`), and how many."""
        p = self.packed
        return _trajectory(p.arrays, p.metric, p.metric_expr, metric0, facts, values,
                           np.array(plan, np.int64), p.forbid[0], p.forbid[1], float(tol))

    def eliminate(self, facts: np.ndarray, values: np.ndarray, metric0: float, plan: list[int],
                  tol: float = 0.0) -> list[int]:
        """``plan`` after greedy action elimination (:func:`_eliminate`) from ``(facts, values)``."""
        p = self.packed
        arr = np.array(plan, np.int64)
        kept = _eliminate(p.arrays, self.goal, self.goal_neg, p.goal_num, p.metric, p.metric_expr, metric0,
                          facts, values, arr, p.forbid[0], p.forbid[1], float(tol))
        return [int(a) for a in arr[kept]]

    def gbfs(self, facts: np.ndarray, values: np.ndarray, g0: float, metric0: float,
             deadline: float | None = None, tol: float = 0.0, max_nodes: int = 4_000_000,
             bound: float = np.inf, boost: int = 1000, numeric: bool = False,
             use_landmarks: bool = False) -> tuple[np.ndarray, ...]:
        """Greedy best-first search on h_FF with preferred operators (:func:`_gbfs`) to the goal.

        ``bound``: successors costing this much or more are not generated; ``boost``: extra turns
        of the preferred queue after each new best h; ``numeric``: add the numeric conditions' cost
        (:func:`_hnum`) to h_FF; ``use_landmarks``: alternate with the landmark count of
        :func:`landmarks` from ``facts`` (two more queues, as LAMA does), and queue a duplicate
        again from a better parent (``requeue`` of :func:`_gbfs`). Returns what :meth:`search`
        returns.
        """
        p = self.packed
        imp, num_pre = improvements(self.task) if numeric else (_NO_IMP, False)
        lm_ids, lm_before = _NO_LM
        if use_landmarks:
            lm_ids, lm_before = landmarks(p.relaxed, p.n_facts, self.unpack(facts),
                                          self.task.goal, self.n_words)
        return _gbfs(p.arrays, self.index, self.goal, self.goal_neg, p.goal_num, p.metric, p.metric_expr,
                     metric0, facts, values, float(g0), np.int64(max_nodes), float(tol), p.forbid[0],
                     p.forbid[1], np.int64(p.n_facts), np.inf if deadline is None else float(deadline),
                     p.relaxed, p.op_action, float(bound), np.int64(boost), imp,
                     float(BIG if numeric else 0.0), bool(num_pre), lm_ids, lm_before, bool(use_landmarks))

    def search(self, facts: np.ndarray, values: np.ndarray, g0: float, metric0: float, keep: np.ndarray,
               need: int = 0, full: bool = False, max_targets: int = 1, width: int = 1,
               deadline: float | None = None, tol: float = 0.0, max_nodes: int = 4_000_000,
               target: tuple[int, int] | None = None, bound: float = np.inf, protect: int = 0
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                          int, int, int]:
        """Run :func:`_search` from ``(facts, values)``.

        Parameters
        ----------
        facts, values : numpy.ndarray
            Start state (words, floats).
        g0 : float
            Cost so far.
        metric0 : float
            Metric value of the task's initial state (final-value metrics count from it).
        keep : numpy.ndarray
            Facts every target state must contain.
        need : int
            Minimum number of goal facts in a target state.
        full : bool
            Targets must satisfy the whole goal.
        max_targets : int
            Stop after this many target states.
        width : int
            1 or 2: IW(width); 0: greedy best-first search with duplicate detection.
        deadline : float or None
            ``time.perf_counter()`` limit.
        tol : float
            Tolerance of the numeric conditions (0: exact; negative: a safety margin).
        max_nodes : int
            Node limit.
        target : (int, int) or None
            Facts that must hold and facts that must not hold (bitsets) in a ``full`` target state
            instead of the task's goal (whose numeric part is then not required either).
        bound : float
            Successors costing this much or more are not generated (branch and bound).
        protect : int
            Facts (bitset) no successor may lose: successors that delete one are not generated.

        Returns
        -------
        tuple
            ``(targets, node_facts, node_values, node_g, parent, action, expanded, generated,
            outcome)``; ``targets`` are node ids in the order found (increasing cost for IW),
            ``outcome`` one of :data:`EXHAUSTED`, :data:`FOUND`, :data:`TIMEOUT`, :data:`NODE_LIMIT`.
        """
        p = self.packed
        if width == 2 and p.n_facts ** 2 > MAX_PAIR_TABLE:
            empty = np.empty(0, np.int64)
            return (empty, facts[None, :], values[None, :], np.array([g0]), np.array([-1]), np.array([-1]),
                    0, 0, NODE_LIMIT)
        goal, goal_neg, goal_num = self.goal, self.goal_neg, p.goal_num
        if target is not None:
            goal, goal_neg, goal_num = self.pack(target[0]), self.pack(target[1]), goal_num[:0]
        rplan = (_relaxed_plan(facts, goal, np.int64(p.n_facts), p.relaxed) if width == 5
                 else np.zeros(self.n_words, np.uint64))
        return _search(p.arrays, self.index, goal, goal_neg, goal_num, p.metric, p.metric_expr,
                       metric0, facts, values, float(g0), keep, np.int64(need), bool(full),
                       np.int64(max_targets), np.int64(max_nodes), np.int64(width), float(tol),
                       p.prefs[0], p.prefs[1], p.forbid[0], p.forbid[1], np.int64(p.n_facts),
                       np.inf if deadline is None else float(deadline), p.relaxed, rplan, float(bound),
                       self.pack(protect))


# ----------------------------------------------------------------------------- kernels

_compare = nb.njit(cache=True, inline="always")(compare)


if sys.platform.startswith("linux"):
    @intrinsic
    def _monotonic(typingctx: Any) -> Any:
        """``clock_gettime(CLOCK_MONOTONIC)`` in seconds: the clock of ``time.perf_counter()`` on Linux.

        Called by symbol name, so a kernel using it is cached by numba like any other (an
        ``objmode`` block is compiled again in every process, about 0.2 s).
        """
        def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
            i32, i64, f64 = ir.IntType(32), ir.IntType(64), ir.DoubleType()
            spec = ir.LiteralStructType([i64, i64])
            fnty = ir.FunctionType(i32, [i32, spec.as_pointer()])
            fn = cgutils.get_or_insert_function(builder.module, fnty, "clock_gettime")
            ts = cgutils.alloca_once(builder, spec)
            builder.call(fn, [ir.Constant(i32, 1), ts])  # CLOCK_MONOTONIC
            sec = builder.sitofp(builder.load(cgutils.gep_inbounds(builder, ts, 0, 0)), f64)
            nsec = builder.sitofp(builder.load(cgutils.gep_inbounds(builder, ts, 0, 1)), f64)
            return builder.fadd(sec, builder.fmul(nsec, ir.Constant(f64, 1e-9)))
        return nb.types.float64(), codegen

    @nb.njit(cache=True)
    def _now() -> float:
        return _monotonic()  # type: ignore[call-arg]  # numba supplies typingctx
else:
    @nb.njit(cache=True)
    def _now() -> float:
        with nb.objmode(t="float64"):
            t = time.perf_counter()
        return t


@nb.njit(cache=True, inline="always")
def _popcount(x: np.uint64) -> int:
    x = x - ((x >> np.uint64(1)) & np.uint64(0x5555555555555555))
    x = (x & np.uint64(0x3333333333333333)) + ((x >> np.uint64(2)) & np.uint64(0x3333333333333333))
    x = (x + (x >> np.uint64(4))) & np.uint64(0x0F0F0F0F0F0F0F0F)
    return int((x * np.uint64(0x0101010101010101)) >> np.uint64(56))


@nb.njit(cache=True)
def _expr(e: int, values: np.ndarray, ptr: np.ndarray, var: np.ndarray, coef: np.ndarray,
          const: np.ndarray) -> float:
    v = const[e]
    for t in range(ptr[e], ptr[e + 1]):
        v += coef[t] * values[var[t]]
    return v


@nb.njit(cache=True)
def _holds(ids: np.ndarray, lo: int, hi: int, values: np.ndarray, cond_expr: np.ndarray,
           cond_op: np.ndarray, ptr: np.ndarray, var: np.ndarray, coef: np.ndarray,
           const: np.ndarray, tol: float) -> bool:
    for j in range(lo, hi):
        c = ids[j]
        v = _expr(cond_expr[c], values, ptr, var, coef, const)
        if not _compare(v, cond_op[c], tol):
            return False
    return True


@nb.njit(cache=True)
def _less(a1: float, a2: float, ai: int, b1: float, b2: float, bi: int) -> bool:
    if a1 != b1:
        return a1 < b1
    if a2 != b2:
        return a2 < b2
    return ai < bi


@nb.njit(cache=True)
def _state_hash(words: np.ndarray, values: np.ndarray) -> np.int64:
    h = np.uint64(1469598103934665603)
    for j in range(words.shape[0]):
        h = (h ^ words[j]) * np.uint64(1099511628211)
    bits = values.view(np.uint64)
    for j in range(bits.shape[0]):
        h = (h ^ bits[j]) * np.uint64(1099511628211)
    return np.int64(h >> np.uint64(1))


@nb.njit(cache=True)
def _hadd(words, n_facts, of_ptr, of_ops, n_pre, add_ptr, add_ids, goal_ids, cost, unsat, opsum, qc, qf, sup):
    """Additive heuristic (Bonet & Geffner 2001) of a state: the sum of the goal facts' relaxed costs.

    ``sup[f]`` receives the operator that reaches fact ``f`` most cheaply (-1: true in the state).
    """
    n_ops = n_pre.shape[0]
    for f in range(n_facts):
        cost[f] = np.inf
        sup[f] = -1
    qn = 0
    for j in range(words.shape[0]):
        x = words[j]
        while x != 0:
            low = x & (~x + np.uint64(1))
            f = j * 64 + _popcount(low - np.uint64(1))
            if f < n_facts:
                cost[f] = 0.0
                qc[qn] = 0.0
                qf[qn] = f
                qn += 1
            x ^= low
    for r in range(n_ops):
        unsat[r] = n_pre[r]
        opsum[r] = 0.0
    # operators without preconditions fire at once
    for r in range(n_ops):
        if n_pre[r] == 0:
            for t in range(add_ptr[r], add_ptr[r + 1]):
                a = add_ids[t]
                if 1.0 < cost[a]:
                    cost[a] = 1.0
                    sup[a] = r
                    qc[qn] = 1.0
                    qf[qn] = a
                    qn += 1
    # a binary heap over (cost, fact); stale entries are skipped
    for i in range(qn - 1, -1, -1):
        _sift_down(qc, qf, i, qn)
    while qn > 0:
        c = qc[0]
        f = qf[0]
        qn -= 1
        if qn > 0:
            qc[0] = qc[qn]
            qf[0] = qf[qn]
            _sift_down(qc, qf, 0, qn)
        if c > cost[f]:
            continue
        for t in range(of_ptr[f], of_ptr[f + 1]):
            r = of_ops[t]
            unsat[r] -= 1
            opsum[r] += c
            if unsat[r] == 0:
                v = opsum[r] + 1.0
                for u in range(add_ptr[r], add_ptr[r + 1]):
                    a = add_ids[u]
                    if v < cost[a]:
                        cost[a] = v
                        sup[a] = r
                        if qn < qc.shape[0]:
                            k = qn
                            qn += 1
                            while k > 0 and qc[(k - 1) >> 1] > v:
                                qc[k] = qc[(k - 1) >> 1]
                                qf[k] = qf[(k - 1) >> 1]
                                k = (k - 1) >> 1
                            qc[k] = v
                            qf[k] = a
    h = 0.0
    for i in range(goal_ids.shape[0]):
        h += cost[goal_ids[i]]
    return h


@nb.njit(cache=True)
def _relaxed_plan(words, goal, n_facts, relaxed):
    """Facts added by a relaxed plan from state ``words`` to ``goal`` (h_add's best supporters).

    The plan is extracted backwards from the goal facts (Hoffmann & Nebel 2001, with the supporters
    of h_add); facts already true are left out. Returns a row of words.
    """
    of_ptr, of_ops, n_pre, add_ptr, add_ids, pre_ptr, pre_ids = relaxed
    n_ops = n_pre.shape[0]
    w = words.shape[0]
    cost = np.empty(n_facts, np.float64)
    sup = np.empty(n_facts, np.int64)
    unsat = np.empty(n_ops, np.int64)
    opsum = np.empty(n_ops, np.float64)
    qc = np.empty(add_ids.shape[0] + n_facts + 1, np.float64)
    qf = np.empty(add_ids.shape[0] + n_facts + 1, np.int64)
    stack = np.empty(n_facts + pre_ids.shape[0] + 1, np.int64)
    ns = 0
    for j in range(w):
        x = goal[j]
        while x != 0:
            low = x & (~x + np.uint64(1))
            stack[ns] = j * 64 + _popcount(low - np.uint64(1))
            ns += 1
            x ^= low
    goal_ids = stack[:ns].copy()
    _hadd(words, n_facts, of_ptr, of_ops, n_pre, add_ptr, add_ids, goal_ids, cost, unsat, opsum, qc, qf, sup)
    out = np.zeros(w, np.uint64)
    done = np.zeros(n_facts, np.bool_)
    used = np.zeros(max(n_ops, 1), np.bool_)
    while ns > 0:
        ns -= 1
        f = stack[ns]
        if f >= n_facts or done[f] or cost[f] == np.inf:
            continue
        done[f] = True
        r = sup[f]
        if r < 0 or used[r]:
            continue
        used[r] = True
        for t in range(add_ptr[r], add_ptr[r + 1]):
            a = add_ids[t]
            out[a >> 6] |= np.uint64(1) << np.uint64(a & 63)
        for t in range(pre_ptr[r], pre_ptr[r + 1]):
            stack[ns] = pre_ids[t]
            ns += 1
    for j in range(w):
        out[j] &= ~words[j]
    return out


@nb.njit(cache=True, inline="always")
def _pair_seen(pbits, mask, pk, a, b, n_facts):
    """Mark the pair ``{a, b}`` seen in partition ``pk`` of a hashed bit table; whether it was new."""
    if a > b:
        a, b = b, a
    h = np.uint64((pk * n_facts + a) * n_facts + b) * np.uint64(0x9E3779B97F4A7C15)
    h = (h ^ (h >> np.uint64(29))) & mask
    wd = h >> np.uint64(6)
    bit = np.uint64(1) << (h & np.uint64(63))
    if pbits[wd] & bit != 0:
        return False
    pbits[wd] |= bit
    return True


@nb.njit(cache=True)
def _sift_down(qc, qf, k, n):
    c0 = qc[k]
    f0 = qf[k]
    while True:
        c = 2 * k + 1
        if c >= n:
            break
        if c + 1 < n and qc[c + 1] < qc[c]:
            c += 1
        if qc[c] < c0:
            qc[k] = qc[c]
            qf[k] = qf[c]
            k = c
        else:
            break
    qc[k] = c0
    qf[k] = f0


@nb.njit(cache=True, inline="always")
def _same_state(nf, nvals, o, res, vals, w, nv):
    """Whether stored node ``o`` is the state (``res``, ``vals``): the same facts and numeric values
    bit for bit (so -0.0 and 0.0, or two NaNs, are told apart exactly as the hash does)."""
    for j in range(w):
        if nf[o, j] != res[j]:
            return False
    ob = nvals[o].view(np.uint64)
    vb = vals.view(np.uint64)
    for j in range(nv):
        if ob[j] != vb[j]:
            return False
    return True


@nb.njit(cache=True, inline="always")
def _candidates(cur, w, always, keymask, key_ptr, key_act, cands):
    """Fill ``cands`` with the actions worth trying in state ``cur``: the always-list, then every keyed
    group whose key fact holds; return how many."""
    nc = 0
    for t in range(always.shape[0]):
        cands[nc] = always[t]
        nc += 1
    for wd in range(w):
        x = cur[wd] & keymask[wd]
        while x != 0:
            low = x & (~x + np.uint64(1))
            gi = wd * 64 + _popcount(low - np.uint64(1))
            for t in range(key_ptr[gi], key_ptr[gi + 1]):
                cands[nc] = key_act[t]
                nc += 1
            x ^= low
    return nc


@nb.njit(cache=True, inline="always")
def _successor(a, cur, values, g, res, vals, addw, delw, arrays, forbid_p, forbid_a, metric, metric_expr,
               metric0, tol):
    """Apply action ``a`` to ``(cur, values)`` with cost so far ``g``: the successor goes to ``res`` and
    ``vals``; returns ``(ok, cost)``, ``ok`` false when ``a`` is not applicable, reads an undefined
    value, or leads to a state that breaks an invariant."""
    (pre, neg, add, dele, npre_ptr, npre_ids, eff_ptr, eff_var, eff_kind, eff_expr, ce_ptr, ce,
     ce_npre_ptr, ce_npre_ids, ce_eff_ptr, cond_expr, cond_op, ptr, var, coef, const, cost_const,
     cost_expr, cons_ids) = arrays
    w = cur.shape[0]
    nv = values.shape[0]
    n_cons = cons_ids.shape[0]
    n_forbid = forbid_p.shape[0]
    for j in range(w):
        if cur[j] & pre[a, j] != pre[a, j] or cur[j] & neg[a, j] != 0:
            return False, 0.0
    if npre_ptr[a + 1] > npre_ptr[a] and not _holds(
            npre_ids, npre_ptr[a], npre_ptr[a + 1], values, cond_expr, cond_op, ptr, var, coef,
            const, tol):
        return False, 0.0
    for j in range(w):
        addw[j] = add[a, j]
        delw[j] = dele[a, j]
    for j in range(nv):
        vals[j] = values[j]
    changed = False
    undefined = False
    for e in range(eff_ptr[a], eff_ptr[a + 1]):
        v = _expr(eff_expr[e], values, ptr, var, coef, const)
        v = v if eff_kind[e] == 0 else vals[eff_var[e]] + eff_kind[e] * v
        undefined = undefined or v != v
        vals[eff_var[e]] = v
        changed = True
    for c in range(ce_ptr[a], ce_ptr[a + 1]):
        fire = True
        for j in range(w):
            if cur[j] & ce[0, c, j] != ce[0, c, j] or cur[j] & ce[1, c, j] != 0:
                fire = False
                break
        if fire and ce_npre_ptr[c + 1] > ce_npre_ptr[c]:
            fire = _holds(ce_npre_ids, ce_npre_ptr[c], ce_npre_ptr[c + 1], values, cond_expr,
                          cond_op, ptr, var, coef, const, tol)
        if fire:
            for j in range(w):
                addw[j] |= ce[2, c, j]
                delw[j] |= ce[3, c, j]
            for e in range(ce_eff_ptr[c], ce_eff_ptr[c + 1]):
                v = _expr(eff_expr[e], values, ptr, var, coef, const)
                v = v if eff_kind[e] == 0 else vals[eff_var[e]] + eff_kind[e] * v
                undefined = undefined or v != v
                vals[eff_var[e]] = v
                changed = True
    if undefined:
        return False, 0.0  # an effect read an undefined value: not applicable
    if changed and n_cons > 0 and not _holds(cons_ids, 0, n_cons, vals, cond_expr, cond_op, ptr,
                                             var, coef, const, tol):
        return False, 0.0
    for j in range(w):
        res[j] = (cur[j] & ~delw[j]) | addw[j]
    for q in range(n_forbid):
        hit = True
        for j in range(w):
            if res[j] & forbid_p[q, j] != forbid_p[q, j] or res[j] & forbid_a[q, j] != 0:
                hit = False
                break
        if hit:
            return False, 0.0
    if metric == 2:
        return True, _expr(metric_expr, vals, ptr, var, coef, const) - metric0
    if metric == 1:
        if cost_expr[a] >= 0:
            return True, g + _expr(cost_expr[a], values, ptr, var, coef, const)
        return True, g + cost_const[a]
    return True, g + 1.0


@nb.njit(cache=True)
def _relaxed_applicable(pre, add, ce_ptr, ce, init):
    """Which actions can become applicable from ``init`` in the delete relaxation (a fixpoint)."""
    n, w = pre.shape
    reach = init.copy()
    ok = np.zeros(n, np.bool_)
    changed = True
    while changed:
        changed = False
        for a in range(n):
            if ok[a]:
                continue
            app = True
            for j in range(w):
                if reach[j] & pre[a, j] != pre[a, j]:
                    app = False
                    break
            if not app:
                continue
            ok[a] = True
            changed = True
            for j in range(w):
                reach[j] |= add[a, j]
            for c in range(ce_ptr[a], ce_ptr[a + 1]):
                for j in range(w):
                    reach[j] |= ce[2, c, j]
    return ok


@nb.njit(cache=True)
def _trajectory(arrays, metric, metric_expr, metric0, facts0, values0, plan, forbid_p, forbid_a, tol):
    """The states and costs along ``plan`` from ``(facts0, values0)``; stops early where an action
    is not applicable (the number of states reached is returned too)."""
    n = plan.shape[0]
    w = facts0.shape[0]
    nv = values0.shape[0]
    facts = np.empty((n + 1, w), np.uint64)
    values = np.empty((n + 1, nv), np.float64)
    g = np.zeros(n + 1, np.float64)
    facts[0] = facts0
    values[0] = values0
    addw = np.empty(w, np.uint64)
    delw = np.empty(w, np.uint64)
    for k in range(n):
        ok, g2 = _successor(plan[k], facts[k], values[k], g[k], facts[k + 1], values[k + 1], addw, delw,
                            arrays, forbid_p, forbid_a, metric, metric_expr, metric0, tol)
        if not ok:
            return facts, values, g, k + 1
        g[k + 1] = g2
    return facts, values, g, n + 1


@nb.njit(cache=True)
def _eliminate(arrays, goal, goal_neg, goal_num, metric, metric_expr, metric0, facts0, values0, plan,
               forbid_p, forbid_a, tol):
    """Greedy action elimination (Fink & Yang 1992; Nakhost & Mueller 2010) of ``plan``.

    For each action in turn: drop it, replay the rest and drop every action that is no longer
    applicable; keep the drops when the goal still holds at the end at no higher cost. Returns the
    mask of the actions kept.
    """
    (pre, neg, add, dele, npre_ptr, npre_ids, eff_ptr, eff_var, eff_kind, eff_expr, ce_ptr, ce,
     ce_npre_ptr, ce_npre_ids, ce_eff_ptr, cond_expr, cond_op, ptr, var, coef, const, cost_const,
     cost_expr, cons_ids) = arrays
    n = plan.shape[0]
    w = facts0.shape[0]
    nv = values0.shape[0]
    kept = np.ones(n, np.bool_)
    trial = np.empty(n, np.bool_)
    cur = np.empty(w, np.uint64)
    res = np.empty(w, np.uint64)
    addw = np.empty(w, np.uint64)
    delw = np.empty(w, np.uint64)
    values = np.empty(nv, np.float64)
    vals = np.empty(nv, np.float64)
    best = np.inf
    for i in range(-1, n):  # i = -1: the cost of the plan as given
        if i >= 0 and not kept[i]:
            continue
        trial[:] = kept
        if i >= 0:
            trial[i] = False
        cur[:] = facts0
        values[:] = values0
        g = 0.0
        for k in range(n):
            if not trial[k]:
                continue
            ok, g2 = _successor(plan[k], cur, values, g, res, vals, addw, delw, arrays, forbid_p, forbid_a,
                                metric, metric_expr, metric0, tol)
            if not ok:
                trial[k] = False
                continue
            cur[:] = res
            values[:] = vals
            g = g2
        ok = True
        for j in range(w):
            if cur[j] & goal[j] != goal[j] or cur[j] & goal_neg[j] != 0:
                ok = False
                break
        if ok and goal_num.shape[0] > 0:
            ok = _holds(goal_num, 0, goal_num.shape[0], values, cond_expr, cond_op, ptr, var, coef, const,
                        tol)
        if i < 0:
            if not ok:
                return kept  # the plan itself fails in floating point: leave it to the exact check
            best = g
        elif ok and g <= best + EPS:
            kept[:] = trial
            best = g
    return kept


@nb.njit(cache=True)
def _search(arrays, index, goal, goal_neg, goal_num, metric, metric_expr, metric0, facts0, values0, g0,
            keep, need, full, max_targets, max_nodes, width, tol, pvar, pdir, forbid_p, forbid_a, n_facts,
            deadline, relaxed, rplan, bound, protect):
    (pre, neg, add, dele, npre_ptr, npre_ids, eff_ptr, eff_var, eff_kind, eff_expr, ce_ptr, ce,
     ce_npre_ptr, ce_npre_ids, ce_eff_ptr, cond_expr, cond_op, ptr, var, coef, const, cost_const,
     cost_expr, cons_ids) = arrays
    key_ptr, key_act, always, keymask = index
    w = facts0.shape[0]
    nv = values0.shape[0]
    cap = 1024
    nf = np.empty((cap, w), np.uint64)
    nvals = np.empty((cap, nv), np.float64)
    ng = np.empty(cap, np.float64)
    parent = np.empty(cap, np.int64)
    action = np.empty(cap, np.int64)
    chain = np.empty(cap, np.int64)
    nf[0] = facts0
    nvals[0] = values0
    ng[0] = g0
    parent[0] = -1
    action[0] = -1
    chain[0] = -1
    n_nodes = 1
    # novelty tables (IW) and the closed list (best-first)
    seen = facts0.copy()
    best_g = np.full(w * 64, np.inf)
    pairs = np.zeros((n_facts if width == 2 else 1, n_facts if width == 2 else 1), np.bool_)
    fl = np.empty(w * 64, np.int64)
    n_fl = 0
    np_ = pvar.shape[0]
    fact_best = np.full((w * 64 if np_ > 0 and width > 0 else 1, max(np_, 1)), -np.inf)
    var_best = np.empty(max(np_, 1), np.float64)
    for t in range(np_):
        var_best[t] = pdir[t] * values0[pvar[t]]
    if width == 2 or (np_ > 0 and width > 0):
        for j in range(w):
            x = facts0[j]
            while x != 0:
                low = x & (~x + np.uint64(1))
                fl[n_fl] = j * 64 + _popcount(low - np.uint64(1))
                n_fl += 1
                x ^= low
        for a_ in range(n_fl):
            if width == 2:
                for b_ in range(n_fl):
                    pairs[fl[a_], fl[b_]] = True
            for t in range(np_):
                fact_best[fl[a_], t] = var_best[t]
    closed = nb.typed.Dict.empty(key_type=nb.types.int64, value_type=nb.types.int64)
    best_first = width == 0 or width == 3 or width == 4 or width == 5
    of_ptr, of_ops, n_pre, add_ptr, add_ids, pre_ptr, pre_ids = relaxed
    n_ops = n_pre.shape[0]
    hw = width == 4  # the additive heuristic's work arrays, sized only when it is used
    hcost = np.empty(n_facts if hw else 1, np.float64)
    hsup = np.empty(n_facts if hw else 1, np.int64)
    unsat = np.empty(n_ops if hw else 1, np.int64)
    opsum = np.empty(n_ops if hw else 1, np.float64)
    qc = np.empty(add_ids.shape[0] + n_facts + 1 if hw else 1, np.float64)
    qf = np.empty(add_ids.shape[0] + n_facts + 1 if hw else 1, np.int64)
    goal_ids = np.empty(w * 64, np.int64)
    n_gi = 0
    for j in range(w):
        x = goal[j]
        while x != 0:
            low = x & (~x + np.uint64(1))
            goal_ids[n_gi] = j * 64 + _popcount(low - np.uint64(1))
            n_gi += 1
            x ^= low
    n_goal = 0
    for j in range(w):
        n_goal += _popcount(goal[j])
    # BFWS: facts seen among the states with the same number of unachieved goals
    seen_h = np.zeros((n_goal + 1 if width == 3 else 1, w), np.uint64)
    # BFWS(f5): per node the relaxed-plan facts made true on its path and its partition (#g, #r); per
    # partition the facts seen (exact) and the pairs seen (a hashed bit table: a collision can only
    # make a novel node look older, which changes the order of the search, never its completeness)
    bfws = width == 5
    racc = np.zeros((cap if bfws else 1, w), np.uint64)
    npk = np.zeros(cap if bfws else 1, np.int64)
    nanc = np.zeros(cap if bfws else 1, np.int64)
    # relaxed plans: of the start state, and of each state that achieves a goal its parent lacked
    rtab = np.zeros((16 if bfws else 1, w), np.uint64)
    rtab[0] = rplan
    n_rtab = 1
    n_r = n_facts
    slots = nb.typed.Dict.empty(key_type=nb.types.int64, value_type=nb.types.int64)
    seen1 = np.zeros((64 if bfws else 1, w), np.uint64)
    pbits_n = 1 << 16
    while bfws and pbits_n < 16 * n_facts * n_facts and pbits_n < (1 << 26):
        pbits_n <<= 1
    pbits = np.zeros(pbits_n // 64 if bfws else 1, np.uint64)
    pmask = np.uint64(pbits_n - 1)
    nw = np.empty(w * 64, np.int64)
    if best_first:
        closed[_state_hash(facts0, values0)] = 0
        h0 = 0
        for j in range(w):
            h0 += _popcount(goal[j] & ~facts0[j])
        if width == 3:
            for j in range(w):
                seen_h[h0, j] = facts0[j]
        if bfws:
            npk[0] = h0 * (n_r + 1)
            slots[npk[0]] = 0
            for j in range(w):
                seen1[0, j] = facts0[j]
            n_fl = 0
            for j in range(w):
                x = facts0[j]
                while x != 0:
                    low = x & (~x + np.uint64(1))
                    fl[n_fl] = j * 64 + _popcount(low - np.uint64(1))
                    n_fl += 1
                    x ^= low
            for t in range(n_fl):
                for u in range(t + 1, n_fl):
                    _pair_seen(pbits, pmask, npk[0], fl[t], fl[u], n_facts)
    heap_a = np.empty(cap, np.float64)
    heap_b = np.empty(cap, np.float64)
    heap_i = np.empty(cap, np.int64)
    if best_first:
        heap_a[0] = h0
        heap_b[0] = g0
    else:
        heap_a[0] = g0
        heap_b[0] = 0.0
    heap_i[0] = 0
    hn = 1
    targets = np.empty(max_targets, np.int64)
    nt = 0
    expanded = 0
    generated = 0
    outcome = 0
    cur = np.empty(w, np.uint64)
    addw = np.empty(w, np.uint64)
    delw = np.empty(w, np.uint64)
    res = np.empty(w, np.uint64)
    vals = np.empty(nv, np.float64)
    cands = np.empty(pre.shape[0] + 1, np.int64)
    while hn > 0:
        # pop the smallest key (ties: the oldest node)
        idx = heap_i[0]
        hn -= 1
        if hn > 0:
            la = heap_a[hn]
            lb = heap_b[hn]
            li = heap_i[hn]
            k = 0
            while True:
                c = 2 * k + 1
                if c >= hn:
                    break
                if c + 1 < hn and _less(heap_a[c + 1], heap_b[c + 1], heap_i[c + 1], heap_a[c], heap_b[c],
                                        heap_i[c]):
                    c += 1
                if _less(heap_a[c], heap_b[c], heap_i[c], la, lb, li):
                    heap_a[k] = heap_a[c]
                    heap_b[k] = heap_b[c]
                    heap_i[k] = heap_i[c]
                    k = c
                else:
                    break
            heap_a[k] = la
            heap_b[k] = lb
            heap_i[k] = li
        g = ng[idx]
        for j in range(w):
            cur[j] = nf[idx, j]
        values = nvals[idx]
        # target test
        ok = True
        for j in range(w):
            if cur[j] & keep[j] != keep[j]:
                ok = False
                break
        if ok and need > 0:
            cnt = 0
            for j in range(w):
                cnt += _popcount(cur[j] & goal[j])
            ok = cnt >= need
        if ok and full:
            for j in range(w):
                if cur[j] & goal[j] != goal[j] or cur[j] & goal_neg[j] != 0:
                    ok = False
                    break
            if ok and goal_num.shape[0] > 0:
                ok = _holds(goal_num, 0, goal_num.shape[0], values, cond_expr, cond_op, ptr, var, coef, const,
                            tol)
        if ok:
            targets[nt] = idx
            nt += 1
            if idx == 0 or nt >= max_targets:
                outcome = 1
                break
            continue
        if n_nodes >= max_nodes:
            outcome = 3
            break
        expanded += 1
        if expanded & 15 == 0 and _now() > deadline:
            outcome = 2
            break
        nc = _candidates(cur, w, always, keymask, key_ptr, key_act, cands)
        for ci in range(nc):
            a = cands[ci]
            lost = False
            for j in range(w):
                if dele[a, j] & protect[j] != 0:
                    lost = True
                    break
            if lost:
                continue
            ok, g2 = _successor(a, cur, values, g, res, vals, addw, delw, arrays, forbid_p, forbid_a, metric,
                                metric_expr, metric0, tol)
            if not ok or g2 >= bound - EPS:
                continue
            lost = False
            for j in range(w):
                if res[j] & protect[j] != protect[j]:
                    lost = True
                    break
            if lost:
                continue
            generated += 1
            if best_first:
                hkey = _state_hash(res, vals)
                dup = False
                first = -1
                if hkey in closed:
                    first = closed[hkey]
                    o = first
                    while o >= 0:
                        same = _same_state(nf, nvals, o, res, vals, w, nv)
                        if same and (bound == np.inf or ng[o] <= g2 + EPS):
                            dup = True  # under a cost bound a cheaper path to a state is kept (reopened)
                            break
                        o = chain[o]
                if dup:
                    continue
            else:
                novel = False
                for j in range(w):
                    if res[j] & ~seen[j] != 0:
                        novel = True
                        break
                if not novel:
                    # cost-aware novelty: an added fact reached more cheaply than before counts as new
                    for j in range(w):
                        x = res[j] & ~cur[j]
                        while x != 0:
                            low = x & (~x + np.uint64(1))
                            b = j * 64 + _popcount(low - np.uint64(1))
                            if g2 < best_g[b] - EPS:
                                novel = True
                                break
                            for t in range(np_):
                                if pdir[t] * vals[pvar[t]] > fact_best[b, t] + EPS:
                                    novel = True
                                    break
                            if novel:
                                break
                            x ^= low
                        if novel:
                            break
                if not novel:
                    # numeric progress: a resource brought to a better value than ever before
                    for t in range(np_):
                        if pdir[t] * vals[pvar[t]] > var_best[t] + EPS:
                            novel = True
                            break
                if width == 2:
                    n_fl = 0
                    for j in range(w):
                        x = res[j]
                        while x != 0:
                            low = x & (~x + np.uint64(1))
                            fl[n_fl] = j * 64 + _popcount(low - np.uint64(1))
                            n_fl += 1
                            x ^= low
                if width == 2 and not novel:
                    for j in range(w):
                        x = res[j] & ~cur[j]
                        while x != 0 and not novel:
                            low = x & (~x + np.uint64(1))
                            b = j * 64 + _popcount(low - np.uint64(1))
                            for t in range(n_fl):
                                if not pairs[b, fl[t]]:
                                    novel = True
                                    break
                            x ^= low
                        if novel:
                            break
                if not novel:
                    continue
                for t in range(np_):
                    s = pdir[t] * vals[pvar[t]]
                    if s > var_best[t]:
                        var_best[t] = s
                for j in range(w):
                    x = res[j] & ~cur[j]
                    while x != 0:
                        low = x & (~x + np.uint64(1))
                        b = j * 64 + _popcount(low - np.uint64(1))
                        if g2 < best_g[b]:
                            best_g[b] = g2
                        for t in range(np_):
                            s = pdir[t] * vals[pvar[t]]
                            if s > fact_best[b, t]:
                                fact_best[b, t] = s
                        if width == 2:
                            for t in range(n_fl):
                                pairs[b, fl[t]] = True
                                pairs[fl[t], b] = True
                        x ^= low
                    seen[j] |= res[j]
            if n_nodes >= nf.shape[0]:
                cap2 = nf.shape[0] * 2
                nf2 = np.empty((cap2, w), np.uint64)
                nf2[:n_nodes] = nf[:n_nodes]
                nf = nf2
                nv2 = np.empty((cap2, nv), np.float64)
                nv2[:n_nodes] = nvals[:n_nodes]
                nvals = nv2
                ng2 = np.empty(cap2, np.float64)
                ng2[:n_nodes] = ng[:n_nodes]
                ng = ng2
                p2 = np.empty(cap2, np.int64)
                p2[:n_nodes] = parent[:n_nodes]
                parent = p2
                a2 = np.empty(cap2, np.int64)
                a2[:n_nodes] = action[:n_nodes]
                action = a2
                c2 = np.empty(cap2, np.int64)
                c2[:n_nodes] = chain[:n_nodes]
                chain = c2
                if bfws:
                    r2 = np.empty((cap2, w), np.uint64)
                    r2[:n_nodes] = racc[:n_nodes]
                    racc = r2
                    k2 = np.empty(cap2, np.int64)
                    k2[:n_nodes] = npk[:n_nodes]
                    npk = k2
                    k3 = np.empty(cap2, np.int64)
                    k3[:n_nodes] = nanc[:n_nodes]
                    nanc = k3
                values = nvals[idx]
            if hn >= heap_a.shape[0]:
                ha2 = np.empty(heap_a.shape[0] * 2, np.float64)
                ha2[:hn] = heap_a[:hn]
                heap_a = ha2
                hb2 = np.empty(heap_b.shape[0] * 2, np.float64)
                hb2[:hn] = heap_b[:hn]
                heap_b = hb2
                hi2 = np.empty(heap_i.shape[0] * 2, np.int64)
                hi2[:hn] = heap_i[:hn]
                heap_i = hi2
            nid = n_nodes
            n_nodes += 1
            nf[nid] = res
            nvals[nid] = vals
            ng[nid] = g2
            parent[nid] = idx
            action[nid] = a
            chain[nid] = -1
            if best_first:
                if first >= 0:
                    chain[nid] = first
                closed[hkey] = nid
                hh = 0
                for j in range(w):
                    hh += _popcount(goal[j] & ~res[j])
                ka = float(hh)
                kb = g2
                if width == 4:
                    ka = _hadd(res, n_facts, of_ptr, of_ops, n_pre, add_ptr, add_ids, goal_ids[:n_gi], hcost,
                               unsat, opsum, qc, qf, hsup)
                    if ka == np.inf:
                        continue  # a relaxed dead end: kept as a duplicate, never expanded
                if width == 3:
                    # novelty 1 (some fact new among states with this many unachieved goals) first
                    novel1 = False
                    for j in range(w):
                        if res[j] & ~seen_h[hh, j] != 0:
                            novel1 = True
                        seen_h[hh, j] |= res[j]
                    ka = float(hh) + (0.0 if novel1 else n_goal + 1.0)
                if bfws:
                    # f5 = <w_{#g,#r}, #g> (Lipovetzky & Geffner 2017), ties broken by cost so far
                    # #r: facts of the relaxed plan of the last state on the path that achieved a goal
                    nr = 0
                    if hh < npk[idx] // (n_r + 1):
                        if n_rtab >= rtab.shape[0]:
                            t2 = np.zeros((rtab.shape[0] * 2, w), np.uint64)
                            t2[:n_rtab] = rtab[:n_rtab]
                            rtab = t2
                        rtab[n_rtab] = _relaxed_plan(res, goal, n_facts, relaxed)
                        nanc[nid] = n_rtab
                        n_rtab += 1
                        for j in range(w):
                            racc[nid, j] = 0
                    else:
                        an = nanc[idx]
                        nanc[nid] = an
                        for j in range(w):
                            racc[nid, j] = racc[idx, j] | (res[j] & rtab[an, j])
                            nr += _popcount(racc[nid, j])
                    pk = hh * (n_r + 1) + nr
                    npk[nid] = pk
                    if pk in slots:
                        sl = slots[pk]
                    else:
                        sl = len(slots)
                        slots[pk] = sl
                        if sl >= seen1.shape[0]:
                            s2 = np.zeros((seen1.shape[0] * 2, w), np.uint64)
                            s2[:sl] = seen1[:sl]
                            seen1 = s2
                    novel1 = False
                    for j in range(w):
                        if res[j] & ~seen1[sl, j] != 0:
                            novel1 = True
                        seen1[sl, j] |= res[j]
                    n_fl = 0
                    n_nw = 0
                    for j in range(w):
                        x = res[j]
                        y = res[j] & ~cur[j]
                        while x != 0:
                            low = x & (~x + np.uint64(1))
                            fl[n_fl] = j * 64 + _popcount(low - np.uint64(1))
                            if low & y != 0:
                                nw[n_nw] = fl[n_fl]
                                n_nw += 1
                            n_fl += 1
                            x ^= low
                    # novelty 2 is judged (only when novelty 1 fails) on the pairs with a fact the
                    # action added: in the parent's partition the parent's own pairs are registered
                    # already; elsewhere this underestimates novelty (a cheaper test that can only
                    # reorder the search)
                    novel2 = False
                    for t in range(0 if novel1 else n_nw):
                        for u in range(n_fl):
                            if fl[u] != nw[t] and _pair_seen(pbits, pmask, pk, nw[t], fl[u], n_facts):
                                novel2 = True
                    wv = 1 if novel1 else (2 if novel2 else 3)
                    ka = float(wv * (n_goal + 1) + hh)
            else:
                ka = g2
                kb = 0.0
            # push (sift up)
            k = hn
            hn += 1
            while k > 0:
                p = (k - 1) >> 1
                if _less(ka, kb, nid, heap_a[p], heap_b[p], heap_i[p]):
                    heap_a[k] = heap_a[p]
                    heap_b[k] = heap_b[p]
                    heap_i[k] = heap_i[p]
                    k = p
                else:
                    break
            heap_a[k] = ka
            heap_b[k] = kb
            heap_i[k] = nid
    return (targets[:nt], nf[:n_nodes], nvals[:n_nodes], ng[:n_nodes], parent[:n_nodes],
            action[:n_nodes], expanded, generated, outcome)


# ----------------------------------------------------------------------------- greedy search on h_FF

@nb.njit(cache=True)
def _hff(words, n_facts, relaxed, goal_ids, cost, sup, unsat, opsum, qc, qf, stack, fstamp, ostamp, stamp,
         ops_out):
    """FF's heuristic (Hoffmann & Nebel 2001) of a state: the operators of a relaxed plan.

    The plan is extracted backwards from the goal facts through h_add's best supporters
    (:func:`_hadd`); its operators go to ``ops_out``. ``fstamp``/``ostamp`` mark facts and operators
    already taken with ``stamp`` (no clearing between calls). Returns ``(h, n)``: the number ``n`` of
    operators, and ``h = n`` or infinity when a goal fact is unreachable in the relaxation.
    """
    of_ptr, of_ops, n_pre, add_ptr, add_ids, pre_ptr, pre_ids = relaxed
    _hadd(words, n_facts, of_ptr, of_ops, n_pre, add_ptr, add_ids, goal_ids, cost, unsat, opsum, qc, qf, sup)
    ns = 0
    for i in range(goal_ids.shape[0]):
        if cost[goal_ids[i]] == np.inf:
            return np.inf, 0
        stack[ns] = goal_ids[i]
        ns += 1
    n = 0
    while ns > 0:
        ns -= 1
        f = stack[ns]
        if fstamp[f] == stamp:
            continue
        fstamp[f] = stamp
        r = sup[f]
        if r < 0 or ostamp[r] == stamp:
            continue
        ostamp[r] = stamp
        ops_out[n] = r
        n += 1
        for t in range(pre_ptr[r], pre_ptr[r + 1]):
            stack[ns] = pre_ids[t]
            ns += 1
    return float(n), n


@nb.njit(cache=True)
def _hnum(values, ids, lo, hi, arrays, imp, tol, pstamp, stamp, big):
    """Numeric part of the heuristic: for each condition ``ids[lo:hi]`` that ``values`` violate,
    the number of applications of the single action that improves it most in this state (its
    violation over the improvement, rounded up), or ``big`` when no action improves it now (an
    increment by a rate still 0). The improving actions are marked helpful (``pstamp``)."""
    cond_expr, cond_op, ptr, var, coef, const = (arrays[15], arrays[16], arrays[17], arrays[18],
                                                 arrays[19], arrays[20])
    eff_var, eff_kind, eff_expr = arrays[7], arrays[8], arrays[9]
    imp_ptr, imp_act, imp_eff, imp_coef = imp
    h = 0.0
    for j in range(lo, hi):
        c = ids[j]
        e = _expr(cond_expr[c], values, ptr, var, coef, const)
        op = cond_op[c]
        if _compare(e, op, tol):
            continue
        if e != e:  # reads a value not set yet (an effect may set it): no dead end
            h += big
            continue
        if op == 5:
            h += 1.0
            continue
        sign = -1.0 if (op == 0 or op == 1 or (op == 4 and e > 0)) else 1.0
        need = abs(e) if abs(e) > 1e-9 else 1e-9
        best = 0.0
        best_a = -1
        cur_a = -1
        acc = 0.0
        for t in range(imp_ptr[c], imp_ptr[c + 1] + 1):
            a = imp_act[t] if t < imp_ptr[c + 1] else -2
            if a != cur_a:
                if cur_a >= 0 and acc > best:
                    best = acc
                    best_a = cur_a
                cur_a = a
                acc = 0.0
            if a < 0:
                break
            f = imp_eff[t]
            dv = _expr(eff_expr[f], values, ptr, var, coef, const)
            if eff_kind[f] == 0:
                dv = dv - values[eff_var[f]]
            else:
                dv = eff_kind[f] * dv
            if dv == dv:
                acc += sign * imp_coef[t] * dv
        if best > 1e-12:
            h += np.ceil(need / best - 1e-9)
            pstamp[best_a] = stamp
        else:
            h += big
    return h


@nb.njit(cache=True, inline="always")
def _heap_push(hk, hi, n, key, node):
    """Push ``(key, node)`` on the binary heap ``hk``/``hi`` of ``n`` entries (capacity checked by the
    caller); ties go to the older node."""
    k = n
    while k > 0:
        p = (k - 1) >> 1
        if hk[p] < key or (hk[p] == key and hi[p] < node):
            break
        hk[k] = hk[p]
        hi[k] = hi[p]
        k = p
    hk[k] = key
    hi[k] = node


@nb.njit(cache=True, inline="always")
def _heap_pop(hk, hi, n):
    """Remove the smallest entry of a heap of ``n`` entries; returns its node."""
    top = hi[0]
    n -= 1
    if n > 0:
        lk = hk[n]
        li = hi[n]
        k = 0
        while True:
            c = 2 * k + 1
            if c >= n:
                break
            if c + 1 < n and (hk[c + 1] < hk[c] or (hk[c + 1] == hk[c] and hi[c + 1] < hi[c])):
                c += 1
            if hk[c] < lk or (hk[c] == lk and hi[c] < li):
                hk[k] = hk[c]
                hi[k] = hi[c]
                k = c
            else:
                break
        hk[k] = lk
        hi[k] = li
    return top


@nb.njit(cache=True)
def _is_goal(words, values, goal, goal_neg, goal_num, cond_expr, cond_op, ptr, var, coef, const, tol):
    """Whether a state satisfies the goal (facts true and false, numeric conditions)."""
    for j in range(words.shape[0]):
        if words[j] & goal[j] != goal[j] or words[j] & goal_neg[j] != 0:
            return False
    if goal_num.shape[0] > 0:
        return _holds(goal_num, 0, goal_num.shape[0], values, cond_expr, cond_op, ptr, var, coef, const, tol)
    return True


@nb.njit(cache=True)
def _grow_f(a, n):
    out = np.empty(a.shape[0] * 2, a.dtype)
    out[:n] = a[:n]
    return out


@nb.njit(cache=True)
def _gbfs(arrays, index, goal, goal_neg, goal_num, metric, metric_expr, metric0, facts0, values0, g0,
          max_nodes, tol, forbid_p, forbid_a, n_facts, deadline, relaxed, op_action, bound, boost, imp, big,
          num_pre, lm_ids, lm_before, requeue):
    """Lazy greedy best-first search on h_FF with preferred operators (a dual queue), as in FD's
    lama-first without landmarks (Richter & Helmert 2009): a node enters the queues with its
    parent's h and is evaluated when it is taken out; the successors through a helpful action
    (an action of the parent's relaxed plan applicable in the parent, Hoffmann & Nebel 2001) enter
    the preferred queue too; the queues alternate, and each new best h gives the preferred queue
    ``boost`` more turns. Duplicates (same facts and values) are dropped when generated; states
    whose relaxed plan does not exist are dead ends. Same outputs as :func:`_search`.

    With ``big > 0`` the heuristic adds the numeric cost (:func:`_hnum`, tables ``imp``) of the
    numeric goal and, with ``num_pre``, of the numeric preconditions of the relaxed plan's actions,
    which h_FF ignores; the actions that improve a violated condition most are helpful too.

    With landmarks (``lm_ids``, ``lm_before`` of :func:`landmarks`), as in LAMA (Richter & Westphal
    2010) two more queues order the nodes by the landmark count: the landmarks not accepted yet (made
    true somewhere on the node's path) plus the accepted ones false now that the goal or an
    unaccepted landmark needs (``lm_before``); the four queues alternate, and a new best value of
    either heuristic boosts both preferred queues.

    With ``requeue``, a duplicate reached again, not expanded yet, from a parent of lower h (or
    landmark count) than the one it was queued with takes that parent and is queued again with the
    lower value: the entries of Fast Downward's lazy search, which queues (parent, action) pairs and
    drops a state only once it is expanded.
    """
    (pre, neg, add, dele, npre_ptr, npre_ids, eff_ptr, eff_var, eff_kind, eff_expr, ce_ptr, ce,
     ce_npre_ptr, ce_npre_ids, ce_eff_ptr, cond_expr, cond_op, ptr, var, coef, const, cost_const,
     cost_expr, cons_ids) = arrays
    key_ptr, key_act, always, keymask = index
    of_ptr, of_ops, n_pre, add_ptr, add_ids, pre_ptr, pre_ids = relaxed
    w = facts0.shape[0]
    nv = values0.shape[0]
    n_ops = n_pre.shape[0]
    cap = 1024
    nf = np.empty((cap, w), np.uint64)
    nvals = np.empty((cap, nv), np.float64)
    ng = np.empty(cap, np.float64)
    parent = np.empty(cap, np.int64)
    action = np.empty(cap, np.int64)
    nh = np.empty(cap, np.int64)  # state hash of each node
    nkey = np.full(cap, np.inf)  # the lowest h (and landmark count) each node is queued with
    nkey_lm = np.full(cap, np.inf)
    done = np.zeros(cap, np.bool_)
    nf[0] = facts0
    nvals[0] = values0
    ng[0] = g0
    parent[0] = -1
    action[0] = -1
    n_nodes = 1
    # duplicate detection: an open-addressing table of node ids keyed on the state hash (half full at most)
    tab = np.full(1 << 12, -1, np.int64)
    nh[0] = _state_hash(facts0, values0)
    tab[nh[0] & (tab.shape[0] - 1)] = 0
    # heuristic work arrays
    cost = np.empty(n_facts, np.float64)
    sup = np.empty(n_facts, np.int64)
    unsat = np.empty(max(n_ops, 1), np.int64)
    opsum = np.empty(max(n_ops, 1), np.float64)
    qc = np.empty(add_ids.shape[0] + n_facts + 1, np.float64)
    qf = np.empty(add_ids.shape[0] + n_facts + 1, np.int64)
    stack = np.empty(n_facts + pre_ids.shape[0] + 1, np.int64)
    fstamp = np.zeros(n_facts, np.int64)
    ostamp = np.zeros(max(n_ops, 1), np.int64)
    ops_out = np.empty(max(n_ops, 1), np.int64)
    pstamp = np.zeros(pre.shape[0], np.int64)
    goal_ids = np.empty(w * 64, np.int64)
    n_gi = 0
    for j in range(w):
        x = goal[j]
        while x != 0:
            low = x & (~x + np.uint64(1))
            goal_ids[n_gi] = j * 64 + _popcount(low - np.uint64(1))
            n_gi += 1
            x ^= low
    gids = goal_ids[:n_gi].copy()
    # landmarks: their fact words, each node's accepted ones (facts words), the work arrays
    n_lm = lm_ids.shape[0]
    lmask = np.zeros(w, np.uint64)
    for k in range(n_lm):
        lmask[lm_ids[k] >> 6] |= np.uint64(1) << np.uint64(lm_ids[k] & 63)
    acc = np.empty((cap if n_lm > 0 else 1, w), np.uint64)
    for j in range(w):
        acc[0, j] = facts0[j] & lmask[j]
    need = np.empty(w, np.uint64)
    best_lm = np.inf
    h_lm = 0.0
    # the queues: all successors on h_FF (0), preferred ones (1); on the landmark count (2, 3)
    hk0 = np.empty(cap, np.float64)
    hi0 = np.empty(cap, np.int64)
    hk1 = np.empty(cap, np.float64)
    hi1 = np.empty(cap, np.int64)
    hk2 = np.empty(cap if n_lm > 0 else 1, np.float64)
    hi2 = np.empty(cap if n_lm > 0 else 1, np.int64)
    hk3 = np.empty(cap if n_lm > 0 else 1, np.float64)
    hi3 = np.empty(cap if n_lm > 0 else 1, np.int64)
    n0 = 0
    n1 = 0
    n2 = 0
    n3 = 0
    prio0 = 0
    prio1 = 0
    prio2 = 0
    prio3 = 0
    targets = np.empty(1, np.int64)
    nt = 0
    expanded = 0
    generated = 0
    outcome = 0
    stamp = 0
    best_h = np.inf
    cur = np.empty(w, np.uint64)
    addw = np.empty(w, np.uint64)
    delw = np.empty(w, np.uint64)
    res = np.empty(w, np.uint64)
    vals = np.empty(nv, np.float64)
    cands = np.empty(pre.shape[0] + 1, np.int64)

    if _is_goal(facts0, values0, goal, goal_neg, goal_num, cond_expr, cond_op, ptr, var, coef, const, tol):
        targets[0] = 0
        return (targets, nf[:1], nvals[:1], ng[:1], parent[:1], action[:1], 0, 0, 1)
    _heap_push(hk0, hi0, n0, 0.0, 0)
    n0 += 1
    if n_lm > 0:
        _heap_push(hk2, hi2, n2, 0.0, 0)
        n2 += 1
    while n0 + n1 + n2 + n3 > 0:
        # the non-empty queue with the fewest turns (ties: preferred first, h_FF before landmarks)
        q = -1
        best_p = 0
        if n1 > 0:
            q, best_p = 1, prio1
        if n0 > 0 and (q < 0 or prio0 < best_p):
            q, best_p = 0, prio0
        if n3 > 0 and (q < 0 or prio3 < best_p):
            q, best_p = 3, prio3
        if n2 > 0 and (q < 0 or prio2 < best_p):
            q, best_p = 2, prio2
        if q == 1:
            idx = _heap_pop(hk1, hi1, n1)
            n1 -= 1
            prio1 += 1
        elif q == 0:
            idx = _heap_pop(hk0, hi0, n0)
            n0 -= 1
            prio0 += 1
        elif q == 3:
            idx = _heap_pop(hk3, hi3, n3)
            n3 -= 1
            prio3 += 1
        else:
            idx = _heap_pop(hk2, hi2, n2)
            n2 -= 1
            prio2 += 1
        if done[idx]:
            continue
        done[idx] = True
        for j in range(w):
            cur[j] = nf[idx, j]
        values = nvals[idx]
        g = ng[idx]
        stamp += 1
        h, n_rp = _hff(cur, n_facts, relaxed, gids, cost, sup, unsat, opsum, qc, qf, stack, fstamp, ostamp,
                       stamp, ops_out)
        if h == np.inf:
            continue
        if big > 0:
            h += _hnum(values, goal_num, 0, goal_num.shape[0], arrays, imp, tol, pstamp, stamp, big)
            if num_pre:
                for t in range(n_rp):
                    a_ = op_action[ops_out[t]]
                    h += _hnum(values, npre_ids, npre_ptr[a_], npre_ptr[a_ + 1], arrays, imp, tol, pstamp,
                               stamp, big)
            if h == np.inf:
                continue
        if n_lm > 0:
            # landmark count: not accepted yet, plus accepted but false and needed again
            for j in range(w):
                need[j] = goal[j]
            unacc = 0
            for k in range(n_lm):
                f = lm_ids[k]
                if acc[idx, f >> 6] & (np.uint64(1) << np.uint64(f & 63)) == 0:
                    unacc += 1
                    for j in range(w):
                        need[j] |= lm_before[k, j]
            again = 0
            for j in range(w):
                again += _popcount(need[j] & acc[idx, j] & ~cur[j])
            h_lm = float(unacc + again)
            if h_lm < best_lm:
                best_lm = h_lm
                prio1 -= boost
                prio3 -= boost
        if h < best_h:
            best_h = h
            prio1 -= boost
            if n_lm > 0:
                prio3 -= boost
        for t in range(n_rp):
            r = ops_out[t]
            ok = True
            for u in range(pre_ptr[r], pre_ptr[r + 1]):
                f = pre_ids[u]
                if cur[f >> 6] & (np.uint64(1) << np.uint64(f & 63)) == 0:
                    ok = False
                    break
            if ok:
                pstamp[op_action[r]] = stamp
        if n_nodes >= max_nodes:
            outcome = 3
            break
        expanded += 1
        if _now() > deadline:  # every node: one node evaluates h_FF for all its successors (ms each)
            outcome = 2
            break
        nc = _candidates(cur, w, always, keymask, key_ptr, key_act, cands)
        for ci in range(nc):
            a = cands[ci]
            ok, g2 = _successor(a, cur, values, g, res, vals, addw, delw, arrays, forbid_p, forbid_a, metric,
                                metric_expr, metric0, tol)
            if not ok or g2 >= bound - EPS:
                continue
            generated += 1
            hkey = _state_hash(res, vals)
            tmask = tab.shape[0] - 1
            slot = hkey & tmask
            dup = False
            while tab[slot] >= 0:
                o = tab[slot]
                if nh[o] == hkey and _same_state(nf, nvals, o, res, vals, w, nv):
                    dup = True
                    break
                slot = (slot + 1) & tmask
            if dup:
                if requeue and not done[o] and (h < nkey[o] or (n_lm > 0 and h_lm < nkey_lm[o])):
                    parent[o] = idx
                    action[o] = a
                    ng[o] = g2
                    if n_lm > 0:
                        for j in range(w):
                            acc[o, j] = acc[idx, j] | (res[j] & lmask[j])
                    if h < nkey[o]:
                        nkey[o] = h
                        if n0 >= hk0.shape[0]:
                            hk0 = _grow_f(hk0, n0)
                            hi0 = _grow_f(hi0, n0)
                        _heap_push(hk0, hi0, n0, h, o)
                        n0 += 1
                        if pstamp[a] == stamp:
                            if n1 >= hk1.shape[0]:
                                hk1 = _grow_f(hk1, n1)
                                hi1 = _grow_f(hi1, n1)
                            _heap_push(hk1, hi1, n1, h, o)
                            n1 += 1
                    if n_lm > 0 and h_lm < nkey_lm[o]:
                        nkey_lm[o] = h_lm
                        if n2 >= hk2.shape[0]:
                            hk2 = _grow_f(hk2, n2)
                            hi2 = _grow_f(hi2, n2)
                        _heap_push(hk2, hi2, n2, h_lm, o)
                        n2 += 1
                        if pstamp[a] == stamp:
                            if n3 >= hk3.shape[0]:
                                hk3 = _grow_f(hk3, n3)
                                hi3 = _grow_f(hi3, n3)
                            _heap_push(hk3, hi3, n3, h_lm, o)
                            n3 += 1
                continue
            if n_nodes >= nf.shape[0]:
                cap2 = nf.shape[0] * 2
                nf2 = np.empty((cap2, w), np.uint64)
                nf2[:n_nodes] = nf[:n_nodes]
                nf = nf2
                nv2 = np.empty((cap2, nv), np.float64)
                nv2[:n_nodes] = nvals[:n_nodes]
                nvals = nv2
                if n_lm > 0:
                    acc2 = np.empty((cap2, w), np.uint64)
                    acc2[:n_nodes] = acc[:n_nodes]
                    acc = acc2
                ng = _grow_f(ng, n_nodes)
                parent = _grow_f(parent, n_nodes)
                action = _grow_f(action, n_nodes)
                nh = _grow_f(nh, n_nodes)
                nkey = _grow_f(nkey, n_nodes)
                nkey_lm = _grow_f(nkey_lm, n_nodes)
                d2 = np.zeros(cap2, np.bool_)
                d2[:n_nodes] = done[:n_nodes]
                done = d2
                values = nvals[idx]
            nid = n_nodes
            n_nodes += 1
            nf[nid] = res
            nvals[nid] = vals
            ng[nid] = g2
            parent[nid] = idx
            action[nid] = a
            nh[nid] = hkey
            nkey[nid] = h
            nkey_lm[nid] = h_lm
            if n_lm > 0:
                for j in range(w):
                    acc[nid, j] = acc[idx, j] | (res[j] & lmask[j])
            tab[slot] = nid
            if 2 * n_nodes > tab.shape[0]:
                tab = np.full(tab.shape[0] * 2, -1, np.int64)
                tmask = tab.shape[0] - 1
                for o in range(n_nodes):
                    slot = nh[o] & tmask
                    while tab[slot] >= 0:
                        slot = (slot + 1) & tmask
                    tab[slot] = o
            if _is_goal(res, vals, goal, goal_neg, goal_num, cond_expr, cond_op, ptr, var, coef, const, tol):
                targets[0] = nid
                nt = 1
                outcome = 1
                break
            if n0 >= hk0.shape[0]:
                hk0 = _grow_f(hk0, n0)
                hi0 = _grow_f(hi0, n0)
            _heap_push(hk0, hi0, n0, h, nid)
            n0 += 1
            if pstamp[a] == stamp:
                if n1 >= hk1.shape[0]:
                    hk1 = _grow_f(hk1, n1)
                    hi1 = _grow_f(hi1, n1)
                _heap_push(hk1, hi1, n1, h, nid)
                n1 += 1
            if n_lm > 0:
                if n2 >= hk2.shape[0]:
                    hk2 = _grow_f(hk2, n2)
                    hi2 = _grow_f(hi2, n2)
                _heap_push(hk2, hi2, n2, h_lm, nid)
                n2 += 1
                if pstamp[a] == stamp:
                    if n3 >= hk3.shape[0]:
                        hk3 = _grow_f(hk3, n3)
                        hi3 = _grow_f(hi3, n3)
                    _heap_push(hk3, hi3, n3, h_lm, nid)
                    n3 += 1
        if nt > 0:
            break
    return (targets[:nt], nf[:n_nodes], nvals[:n_nodes], ng[:n_nodes], parent[:n_nodes],
            action[:n_nodes], expanded, generated, outcome)
