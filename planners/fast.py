"""Numba kernels for the width-based search: a :class:`~planners.task.Task` as flat arrays.

A state is a row of ``W`` 64-bit words (fact ``i`` is bit ``i % 64`` of word ``i // 64``) and a
vector of ``V`` floats. :class:`FastTask` packs every ground action (bitset preconditions and
effects, linear numeric conditions and effects, conditional effects, costs) into numpy arrays once
per task, and :func:`iw1` runs the cost-ordered IW(1) of :func:`planners.search.iw` (same successor
semantics, same cost-aware novelty test) in compiled code. Unlike :func:`planners.search.iw`, it
can go on after the first target state and return up to ``max_targets`` distinct target states, the
successors that :func:`planners.search.beam_improve` branches on.

Examples
--------
>>> ft = FastTask(task)  # doctest: +SKIP
>>> out = ft.iw1(ft.pack(task.init), values, 0.0, keep=ft.pack(0), need=1)  # doctest: +SKIP
"""

from __future__ import annotations

import numba as nb
import numpy as np

from planners.task import EPS, LinearCondition, LinearExpr, Task, compare, indices

_OPS = {"<=": 0, "<": 1, ">=": 2, ">": 3, "==": 4, "!=": 5}
_KINDS = {"assign": 0, "increase": 1, "decrease": -1}
_METRICS = {"plan-length": 0, "action-costs": 1, "final-value": 2}
#: Packed action tables keyed on the (shared) action list of a cached grounding.
_CACHE: dict[tuple, tuple[list, FastTask]] = {}


# ----------------------------------------------------------------------------- packing

class _Terms:
    """Growing CSR table of linear expressions (terms + constant)."""

    def __init__(self) -> None:
        self.ptr = [0]
        self.var: list[int] = []
        self.coef: list[float] = []
        self.const: list[float] = []

    def add(self, expr: LinearExpr) -> int:
        for v, c in expr.coefs.items():
            self.var.append(v)
            self.coef.append(c)
        self.ptr.append(len(self.var))
        self.const.append(expr.const)
        return len(self.const) - 1


class FastTask:
    """A task's actions, goal and constraints as numpy arrays for the compiled kernels.

    Parameters
    ----------
    task : Task
        The grounded task (only its actions, goal and constraints are read; the initial state is
        passed to each search call).
    """

    def __new__(cls, task: Task) -> FastTask:
        w = (max(task.n_facts, 1) + 63) // 64
        key = (id(task.actions), len(task.actions), w, repr(task.constraints), repr(task.goal_numeric),
               repr(task.metric_expr), task.metric)
        hit = _CACHE.get(key)
        if hit is not None and hit[0] is task.actions:
            base = hit[1]
        else:
            base = object.__new__(cls)
            base._build(task, w)
            _CACHE[key] = (task.actions, base)
            while len(_CACHE) > 8:
                _CACHE.pop(next(iter(_CACHE)))
        self = object.__new__(cls)
        self.__dict__.update(base.__dict__)
        self.goal = self.pack(task.goal)
        self.goal_neg = self.pack(task.goal_neg)
        return self

    def __init__(self, task: Task) -> None:
        pass

    def _build(self, task: Task, w: int) -> None:
        """Pack the episode-independent part (actions, constraints, metric, numeric goal)."""
        self.n_words = w
        self.n_vars = len(task.numeric_names)
        acts = task.actions
        n = len(acts)
        self.pre = np.zeros((n, w), np.uint64)
        self.neg = np.zeros((n, w), np.uint64)
        self.add = np.zeros((n, w), np.uint64)
        self.dele = np.zeros((n, w), np.uint64)
        exprs = _Terms()
        cond_expr: list[int] = []
        cond_op: list[int] = []

        def cond(c: LinearCondition) -> int:
            cond_expr.append(exprs.add(c.expr))
            cond_op.append(_OPS[c.op])
            return len(cond_op) - 1

        eff_var: list[int] = []
        eff_kind: list[int] = []
        eff_expr: list[int] = []
        npre_ptr, npre_ids = [0], []
        eff_ptr = [0]
        ce_ptr = [0]
        ce_bits: list[tuple[int, int, int, int]] = []
        ce_npre_ptr, ce_npre_ids = [0], []
        ce_eff_ptr = [0]
        cost_const = np.zeros(n)
        cost_expr = np.full(n, -1, np.int64)
        def add_effects(effects: list) -> None:
            for e in effects:
                eff_var.append(e.var)
                eff_kind.append(_KINDS[e.kind])
                eff_expr.append(exprs.add(e.expr))

        for i, a in enumerate(acts):
            self.pre[i] = self.pack(a.pre)
            self.neg[i] = self.pack(a.neg_pre)
            self.add[i] = self.pack(a.add)
            self.dele[i] = self.pack(a.delete)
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
            cost_const[i] = a.cost
            if a.cost_expr is not None:
                cost_expr[i] = exprs.add(a.cost_expr)
        self.ce = np.zeros((4, max(len(ce_bits), 1), w), np.uint64)
        for j, bits4 in enumerate(ce_bits):
            for k in range(4):
                self.ce[k, j] = self.pack(bits4[k])
        cons_ids = [cond(c) for c in task.constraints]
        goal_num_ids = [cond(c) for c in task.goal_numeric]
        self.metric = _METRICS[task.metric]
        self.metric_expr = exprs.add(task.metric_expr) if task.metric_expr is not None else -1
        i64 = np.int64
        self.arrays = (
            self.pre, self.neg, self.add, self.dele,
            np.array(npre_ptr, i64), np.array(npre_ids, i64),
            np.array(eff_ptr, i64), np.array(eff_var, i64), np.array(eff_kind, i64), np.array(eff_expr, i64),
            np.array(ce_ptr, i64), self.ce, np.array(ce_npre_ptr, i64), np.array(ce_npre_ids, i64),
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
            pre = indices(a.pre)
            if pre:
                keyed.setdefault(min(pre, key=lambda f: count[f]), []).append(i)
            else:
                always.append(i)
        key_ptr = [0]
        key_act: list[int] = []
        for f in range(w * 64):
            key_act.extend(keyed.get(f, ()))
            key_ptr.append(len(key_act))
        self.index = (np.array(key_ptr, i64), np.array(key_act, i64), np.array(always, i64),
                      self.pack(sum(1 << f for f in keyed)))
        self.goal_num = np.array(goal_num_ids, i64)

    def pack(self, bitset: int) -> np.ndarray:
        """Words of a Python ``int`` bitset."""
        return np.frombuffer(bitset.to_bytes(self.n_words * 8, "little"), dtype=np.uint64).copy()

    @staticmethod
    def unpack(words: np.ndarray) -> int:
        """Python ``int`` bitset of a row of words."""
        return int.from_bytes(np.ascontiguousarray(words).tobytes(), "little")

    def metric_value(self, values: np.ndarray) -> float:
        """Value of the final-value metric expression on ``values`` (0 for other metrics)."""
        if self.metric_expr < 0:
            return 0.0
        ptr, var, coef, const = self.arrays[17:21]
        e = self.metric_expr
        return float(const[e] + sum(coef[t] * values[var[t]] for t in range(ptr[e], ptr[e + 1])))

    def iw1(self, facts: np.ndarray, values: np.ndarray, g0: float, metric0: float, keep: np.ndarray,
            need: int = 0, full: bool = False, max_targets: int = 1, max_nodes: int = 1_000_000
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, int, int]:
        """Cost-ordered IW(1) from ``(facts, values)``; see :func:`_iw1`.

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
        max_nodes : int
            Node limit.

        Returns
        -------
        tuple
            ``(targets, node_facts, node_values, node_g, parent, action, expanded, generated)``;
            ``targets`` are node ids in increasing cost order.
        """
        return _iw1(self.arrays, self.index, self.goal, self.goal_neg, self.goal_num, self.metric,
                    self.metric_expr, metric0, facts, values, g0, keep, np.int64(need), bool(full),
                    np.int64(max_targets), np.int64(max_nodes))


# ----------------------------------------------------------------------------- kernels

_compare = nb.njit(cache=True, inline="always")(compare)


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
           const: np.ndarray) -> bool:
    for j in range(lo, hi):
        c = ids[j]
        v = _expr(cond_expr[c], values, ptr, var, coef, const)
        if not _compare(v, cond_op[c]):
            return False
    return True


@nb.njit(cache=True)
def _iw1(arrays, index, goal, goal_neg, goal_num, metric, metric_expr, metric0, facts0, values0, g0,
         keep, need, full, max_targets, max_nodes):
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
    nf[0] = facts0
    nvals[0] = values0
    ng[0] = g0
    parent[0] = -1
    action[0] = -1
    n_nodes = 1
    seen = facts0.copy()
    best_g = np.full(w * 64, np.inf)
    heap_g = np.empty(cap, np.float64)
    heap_i = np.empty(cap, np.int64)
    heap_g[0] = g0
    heap_i[0] = 0
    hn = 1
    targets = np.empty(max_targets, np.int64)
    nt = 0
    expanded = 0
    generated = 0
    cur = np.empty(w, np.uint64)
    addw = np.empty(w, np.uint64)
    delw = np.empty(w, np.uint64)
    res = np.empty(w, np.uint64)
    vals = np.empty(nv, np.float64)
    n_cons = cons_ids.shape[0]
    cands = np.empty(pre.shape[0] + 1, np.int64)
    while hn > 0 and nt < max_targets:
        # pop the cheapest (ties: the oldest, as heapq on (g, counter))
        g = heap_g[0]
        idx = heap_i[0]
        hn -= 1
        if hn > 0:
            lg = heap_g[hn]
            li = heap_i[hn]
            k = 0
            while True:
                c = 2 * k + 1
                if c >= hn:
                    break
                if c + 1 < hn and (heap_g[c + 1] < heap_g[c] or
                                   (heap_g[c + 1] == heap_g[c] and heap_i[c + 1] < heap_i[c])):
                    c += 1
                if heap_g[c] < lg or (heap_g[c] == lg and heap_i[c] < li):
                    heap_g[k] = heap_g[c]
                    heap_i[k] = heap_i[c]
                    k = c
                else:
                    break
            heap_g[k] = lg
            heap_i[k] = li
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
                ok = _holds(goal_num, 0, goal_num.shape[0], values, cond_expr, cond_op, ptr, var, coef, const)
        if ok and idx > 0:
            targets[nt] = idx
            nt += 1
            continue
        if ok and idx == 0:
            targets[nt] = 0
            nt += 1
            break
        if n_nodes >= max_nodes:
            break
        expanded += 1
        # candidate actions: the always-list, then every keyed group whose key fact holds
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
        for ci in range(nc):
            a = cands[ci]
            app = True
            for j in range(w):
                if cur[j] & pre[a, j] != pre[a, j] or cur[j] & neg[a, j] != 0:
                    app = False
                    break
            if not app:
                continue
            if npre_ptr[a + 1] > npre_ptr[a] and not _holds(
                    npre_ids, npre_ptr[a], npre_ptr[a + 1], values, cond_expr, cond_op, ptr, var, coef,
                    const):
                continue
            for j in range(w):
                addw[j] = add[a, j]
                delw[j] = dele[a, j]
            for j in range(nv):
                vals[j] = values[j]
            changed = False
            for e in range(eff_ptr[a], eff_ptr[a + 1]):
                v = _expr(eff_expr[e], values, ptr, var, coef, const)
                vals[eff_var[e]] = v if eff_kind[e] == 0 else vals[eff_var[e]] + eff_kind[e] * v
                changed = True
            for c in range(ce_ptr[a], ce_ptr[a + 1]):
                changed = True
                fire = True
                for j in range(w):
                    if cur[j] & ce[0, c, j] != ce[0, c, j] or cur[j] & ce[1, c, j] != 0:
                        fire = False
                        break
                if fire and ce_npre_ptr[c + 1] > ce_npre_ptr[c]:
                    fire = _holds(ce_npre_ids, ce_npre_ptr[c], ce_npre_ptr[c + 1], values, cond_expr,
                                  cond_op, ptr, var, coef, const)
                if fire:
                    for j in range(w):
                        addw[j] |= ce[2, c, j]
                        delw[j] |= ce[3, c, j]
                    for e in range(ce_eff_ptr[c], ce_eff_ptr[c + 1]):
                        v = _expr(eff_expr[e], values, ptr, var, coef, const)
                        vals[eff_var[e]] = v if eff_kind[e] == 0 else vals[eff_var[e]] + eff_kind[e] * v
            if changed and n_cons > 0 and not _holds(cons_ids, 0, n_cons, vals, cond_expr, cond_op, ptr,
                                                     var, coef, const):
                continue
            if metric == 2:
                g2 = _expr(metric_expr, vals, ptr, var, coef, const) - metric0
            elif metric == 1:
                if cost_expr[a] >= 0:
                    g2 = g + _expr(cost_expr[a], values, ptr, var, coef, const)
                else:
                    g2 = g + cost_const[a]
            else:
                g2 = g + 1.0
            generated += 1
            novel = False
            for j in range(w):
                res[j] = (cur[j] & ~delw[j]) | addw[j]
                if res[j] & ~seen[j] != 0:
                    novel = True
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
                        x ^= low
                    if novel:
                        break
            if not novel:
                continue
            for j in range(w):
                x = res[j] & ~cur[j]
                while x != 0:
                    low = x & (~x + np.uint64(1))
                    b = j * 64 + _popcount(low - np.uint64(1))
                    if g2 < best_g[b]:
                        best_g[b] = g2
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
                values = nvals[idx]
            if hn >= heap_g.shape[0]:
                hg2 = np.empty(heap_g.shape[0] * 2, np.float64)
                hg2[:hn] = heap_g[:hn]
                heap_g = hg2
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
            # push (sift up)
            k = hn
            hn += 1
            while k > 0:
                p = (k - 1) >> 1
                if heap_g[p] > g2 or (heap_g[p] == g2 and heap_i[p] > nid):
                    heap_g[k] = heap_g[p]
                    heap_i[k] = heap_i[p]
                    k = p
                else:
                    break
            heap_g[k] = g2
            heap_i[k] = nid
    return (targets[:nt], nf[:n_nodes], nvals[:n_nodes], ng[:n_nodes], parent[:n_nodes],
            action[:n_nodes], expanded, generated)
