"""Exact orienteering over few events: every subset valued, every subset routed (Held-Karp).

:class:`planners.orienteer.Route` calls :func:`best_subset` when an episode has at most
:data:`EXACT_MAX` candidate events. It is exact for the objective the engine maximises when the
value of a set of events does not depend on the order they are taken in: when no event changes
a fact another reads (:func:`facts_commute`) and every two events' numeric effects commute
(:func:`commute`).

1. **Values.** Every subset's value is what its events collect from the initial state, each
   valued in the state the ones before left (:func:`subset_values`, a depth-first walk over the
   subsets that applies one event per step and undoes it after). With order-free events, that is
   the subset's value in any order.
2. **Costs.** Every subset's cheapest route from the start through all its events to the end
   (Held and Karp 1962: the least cost of a path from the start through a subset ending at one of
   its events, by increasing subsets; :func:`_held_karp`), events' own costs included.
3. **The best.** The subset of largest value whose route fits the bound (the engine's own test,
   ``cost <= limit + 1e-9``) and holds every required event; ties go to the cheaper route.

Time and memory grow as ``2^n n^2`` and ``2^n n``: :data:`EXACT_MAX` keeps the search to a few
tens of milliseconds.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from planners.orienteer import _apply_kernel
from planners.task import Action

EXACT_MAX = 14
"""The most candidate events solved exactly (2^14 subsets: about 10 ms here; see :func:`best_subset`)."""

COMMUTE_POINTS = 3
"""Random states at which every two events' numeric effects are composed both ways (:func:`commute`)."""

COMMUTE_TOL = 1e-9
"""Relative difference below which the two compositions are taken as equal."""


def facts_commute(a: Action, b: Action) -> bool:
    """Whether ``a`` and ``b`` can be taken in either order as far as facts go: neither changes a
    fact the other requires true or false, and neither has a conditional effect.

    Examples
    --------
    >>> facts_commute(Action("a", pre=0b01, add=0b10), Action("b", pre=0b01, add=0b100))
    True
    >>> facts_commute(Action("a", pre=0b01, add=0b10), Action("b", neg_pre=0b10, add=0b10))
    False
    """
    if a.conditional or b.conditional:
        return False
    return not ((a.add | a.delete) & (b.pre | b.neg_pre) or (b.add | b.delete) & (a.pre | a.neg_pre))


def commute(ev: np.ndarray, n_vars: int, ptr: np.ndarray, tv: np.ndarray, sign: np.ndarray,
            cptr: np.ndarray, cvar: np.ndarray, cval: np.ndarray, const: np.ndarray) -> np.ndarray:
    """``(n, n)``: whether the numeric effects of events ``ev[i]`` and ``ev[j]`` commute.

    Each event's effects are an affine map of the state; two affine maps that differ agree only on
    a proper affine subspace, so composing them both ways at :data:`COMMUTE_POINTS` random states
    (a fixed seed) tells them apart almost surely. Arguments as in
    :class:`planners.orienteer._Flat`.
    """
    rng = np.random.default_rng(0)
    xs = rng.uniform(0.5, 1.5, size=(COMMUTE_POINTS, n_vars))
    return _commute_kernel(np.asarray(ev, dtype=np.int64), xs, ptr, tv, sign, cptr, cvar, cval, const,
                           COMMUTE_TOL)


@njit(cache=True)
def _commute_kernel(ev, xs, ptr, tv, sign, cptr, cvar, cval, const, tol):  # pragma: no cover - compiled
    n = ev.shape[0]
    out = np.ones((n, n), dtype=np.bool_)
    for p in range(xs.shape[0]):
        for i in range(n):
            for j in range(i + 1, n):
                if not out[i, j]:
                    continue
                x1 = xs[p].copy()
                _apply(ev[i], x1, ptr, tv, sign, cptr, cvar, cval, const)
                _apply(ev[j], x1, ptr, tv, sign, cptr, cvar, cval, const)
                x2 = xs[p].copy()
                _apply(ev[j], x2, ptr, tv, sign, cptr, cvar, cval, const)
                _apply(ev[i], x2, ptr, tv, sign, cptr, cvar, cval, const)
                same = True
                for e in (ev[i], ev[j]):
                    for r in range(ptr[e], ptr[e + 1]):
                        t = tv[r]
                        if abs(x1[t] - x2[t]) > tol * (1.0 + abs(x1[t])):
                            same = False
                if not same:
                    out[i, j] = False
                    out[j, i] = False
    return out


def best_subset(first: np.ndarray, legs: np.ndarray, last: np.ndarray, empty: float, limit: float,
                required: int, values: np.ndarray) -> tuple[list[int], float, float] | None:
    """The route of largest value within ``limit`` over ``n`` events (step 3 of the module doc).

    Parameters
    ----------
    first : ndarray
        ``(n,)`` cost from the start to event ``j``, its own cost included.
    legs : ndarray
        ``(n, n)`` cost from event ``i`` on to event ``j``, ``j``'s own cost included.
    last : ndarray
        ``(n,)`` cost from event ``j`` to the end.
    empty : float
        The cost of the route of no event (start to end).
    limit : float
        The bound on the route's cost.
    required : int
        Bitset of the events every route must hold.
    values : ndarray
        ``(2^n,)`` every subset's value (:func:`subset_values`).

    Returns
    -------
    (list of int, float, float) or None
        The events in route order, its value and cost; ``None`` when no subset with the required
        events fits.

    Examples
    --------
    >>> first = np.array([1.0, 1.0]); last = np.array([1.0, 1.0])
    >>> legs = np.array([[0.0, 5.0], [5.0, 0.0]])
    >>> best_subset(first, legs, last, 0.0, 3.0, 0, np.array([0.0, 1.0, 2.0, 3.0]))
    ([1], 2.0, 2.0)
    >>> best_subset(first, legs, last, 0.0, 7.0, 0, np.array([0.0, 1.0, 2.0, 3.0]))
    ([1, 0], 3.0, 7.0)
    """
    n = len(first)
    first, legs, last = (np.ascontiguousarray(a, dtype=np.float64) for a in (first, legs, last))
    prune = bool(np.all(legs + last[None, :] >= last[:, None]))
    cost, parent, total = _held_karp(first, legs, last, limit + 1e-9, prune)
    total[0] = empty
    masks = np.arange(1 << n)
    ok = (total <= limit + 1e-9) & ((masks & required) == required)
    if not ok.any():
        return None
    # the largest value, then the cheapest route, then the smallest bitset: deterministic
    top = np.flatnonzero(ok & (values == values[ok].max()))
    pick = int(top[np.argmin(total[top])])
    order: list[int] = []
    mask, j = pick, int(np.argmin(cost[pick] + last)) if pick else -1
    while mask:
        order.append(j)
        prev = int(parent[mask, j])
        mask ^= 1 << j
        j = prev
    order.reverse()
    return order, float(values[pick]), float(total[pick])


@njit(cache=True)
def _held_karp(first, legs, last, limit, prune):  # pragma: no cover - compiled
    """``cost[S, j]``: the cheapest path from the start through the events of ``S`` ending at
    ``j`` (``inf`` when ``j`` is not in ``S``), ``parent[S, j]`` the event before ``j``, and
    ``total[S]`` the cheapest route through ``S`` to the end.

    With ``prune``, a path whose cost plus the way to the end exceeds ``limit`` is not extended
    (sound when no extension can make the way to the end shorter than the event's own:
    ``legs[k, j] + last[j] >= last[k]``, which the caller checks)."""
    n = first.shape[0]
    full = 1 << n
    cost = np.full((full, n), np.inf)
    parent = np.full((full, n), -1, dtype=np.int8)
    for j in range(n):
        cost[1 << j, j] = first[j]
    total = np.full(full, np.inf)
    for mask in range(1, full):
        for k in range(n):
            c = cost[mask, k]
            if c == np.inf:
                continue
            if c + last[k] < total[mask]:
                total[mask] = c + last[k]
            if prune and c + last[k] > limit:
                continue
            for j in range(n):
                if (mask >> j) & 1:
                    continue
                v = c + legs[k, j]
                m2 = mask | (1 << j)
                if v < cost[m2, j]:
                    cost[m2, j] = v
                    parent[m2, j] = k
    return cost, parent, total


@njit(cache=True)
def subset_values(ev, x, gptr, gidx, gval, gain0, ptr, tv, sign, cptr, cvar, cval,
                  const):  # pragma: no cover - compiled
    """``values[S]``: what the events ``ev[j]``, ``j`` in ``S``, collect from the state ``x`` taken
    by increasing ``j`` (``x`` is left as it was). A depth-first walk: a subset extends its parent
    (itself without its last event) by one event, whose changed variables are saved and restored
    when the walk backs up; arguments as in :class:`planners.orienteer._Flat`."""
    n = ev.shape[0]
    values = np.zeros(1 << n)
    width = 0
    for j in range(n):
        width = max(width, ptr[ev[j] + 1] - ptr[ev[j]])
    saved = np.empty((n + 1, max(width, 1)))
    nxt = np.zeros(n + 2, dtype=np.int64)
    chosen = np.zeros(n + 2, dtype=np.int64)
    acc = np.zeros(n + 2)
    depth = 0
    mask = 0
    while True:
        k = nxt[depth]
        if k < n:
            nxt[depth] = k + 1
            i = ev[k]
            r = gain0[i]
            for g in range(gptr[i], gptr[i + 1]):
                r += gval[g] * x[gidx[g]]
            a = ptr[i]
            for t in range(a, ptr[i + 1]):
                saved[depth, t - a] = x[tv[t]]
            _apply(i, x, ptr, tv, sign, cptr, cvar, cval, const)
            mask |= 1 << k
            acc[depth + 1] = acc[depth] + r
            values[mask] = acc[depth + 1]
            depth += 1
            chosen[depth] = k
            nxt[depth] = k + 1
        else:
            if depth == 0:
                break
            k = chosen[depth]
            depth -= 1
            i = ev[k]
            a = ptr[i]
            for t in range(ptr[i + 1] - 1, a - 1, -1):
                x[tv[t]] = saved[depth, t - a]
            mask ^= 1 << k
    return values


@njit(cache=True)
def _apply(i, x, ptr, tv, sign, cptr, cvar, cval, const):  # pragma: no cover - compiled
    """Event ``i``'s effects on ``x``: :func:`planners.orienteer._apply_kernel` (the one definition of
    what an event does), its record of the changes dropped."""
    w = ptr[i + 1] - ptr[i]
    _apply_kernel(i, x, ptr, tv, sign, cptr, cvar, cval, const, np.empty(w, np.int64), np.empty(w))


__all__ = ["EXACT_MAX", "best_subset", "commute", "facts_commute", "subset_values"]
