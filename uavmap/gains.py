"""Expected quality gain (the paper's Eq. 4) of observing each plot, and the choice of goal plots.

For an unobserved plot ``i`` with neighbourhood ``R(i) = {j : dist(i, j) <= r}`` (``i`` included),

    gain(i) = max_k sum_{j in R(i)} max_{x_j} P(x_j | X_i = k, x_A)  -  sum_{j in R(i)} max_{x_j} P(x_j | x_A)

an optimistic estimate of the *increase* ``U(A + {i}) - U(A)`` of the map quality (Eq. 2) restricted
to the plots near ``i``. The paper prints Eq. 4 with a ``+`` between the two sums, but its text defines
the gain as an increase; we implement the difference (the ranking of plots is the same only for the
difference, as the second sum varies from plot to plot).

Fast sweep. Clamping ``X_i = k`` and rerunning LBP on the whole model for every plot and class costs
``N K`` full runs. :func:`expected_gains` instead reruns LBP on a *window* (plots within ``window_m``
of ``i``, default ``r + 2`` plot sides), starting from the global messages, with the messages that
enter the window from outside held at their global values; only the window's inner messages move,
and the scores come from its inner plots ``R(i)``. One numba kernel does all plots x classes.
Tolerance: the window ignores the feedback of the clamp through plots beyond ``window_m``, which is
exponentially small in the margin; on the paper's models the fast gains match the full-LBP reference
(:func:`direct_gains`) to within :data:`WINDOW_TOL` (measured <= 0.009 for M1 and M2 with 40
observations, gains being of order 1; the tests check it).

Distances are Euclidean between plot centres for models on a field, and graph hops times
:data:`uavmap.mrf.HOP_M` metres (one hop = one 3 m paper plot) for models without geometry (UAI).

Examples
--------
>>> from uavmap.belief import Belief
>>> from uavmap.mrf import m1
>>> b = Belief(m1())
>>> g = expected_gains(b)
>>> len(best_plots(g, b.mrf, observed=[]))
21
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from uavmap.belief import HAVE_NUMBA, Belief, njit
from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.mrf import HOP_M, PairwiseMRF

DEFAULT_RADIUS_M = 12.0
"""The paper's radius r of Eq. 4 and of the update rule (12 m)."""

WINDOW_TOL = 0.02
"""Stated bound on ``|fast - direct|`` gain (in expected well-classified plots) with the default window."""

LOCAL_TOL = 1e-5
"""Convergence tolerance of the windowed LBP runs."""


@dataclass(frozen=True)
class Neighbourhoods:
    """Per plot, the plots of its window sorted by distance, the first ``n_score`` within the radius.

    ``nodes[ptr[i]:ptr[i+1]]`` is plot ``i``'s window (``i`` first); ``nodes[ptr[i]:ptr[i]+n_score[i]]``
    is ``R(i)``.
    """

    ptr: np.ndarray
    nodes: np.ndarray
    n_score: np.ndarray
    radius_m: float
    window_m: float

    def score_set(self, i: int) -> np.ndarray:
        """``R(i)``: the plots within the radius of plot ``i``."""
        return self.nodes[self.ptr[i]:self.ptr[i] + self.n_score[i]]

    def window(self, i: int) -> np.ndarray:
        """The plots of plot ``i``'s LBP window."""
        return self.nodes[self.ptr[i]:self.ptr[i + 1]]


def neighbourhoods(mrf: PairwiseMRF, radius_m: float = DEFAULT_RADIUS_M,
                   window_m: float | None = None) -> Neighbourhoods:
    """Windows and score sets of every plot (linear in the number of plots).

    Parameters
    ----------
    mrf : PairwiseMRF
        The model; its field gives metric distances, else graph hops of :data:`HOP_M` metres.
    radius_m : float
        The radius r of Eq. 4.
    window_m : float, optional
        The LBP window radius, at least ``radius_m``; default ``radius_m`` plus two plot sides
        (three hops for models without geometry).
    """
    if not (radius_m >= 0 and np.isfinite(radius_m)):
        raise InputError(f"radius must be a non-negative number of metres, got {radius_m}", field="--radius")
    f = mrf.field
    step = f.plot_size if f is not None else HOP_M
    margin = 2 * step if f is not None else 3 * step  # hop windows (diamonds) are smaller than disks
    window_m = radius_m + margin if window_m is None else max(float(window_m), radius_m)
    key = ("_hoods", float(radius_m), float(window_m))
    cache = mrf.__dict__.setdefault("_gain_cache", {})
    if key in cache:
        return cache[key]
    if f is not None:
        hoods = _lattice_hoods(f, radius_m, window_m)
    else:
        hoods = _hop_hoods(mrf, radius_m, window_m)
    cache[key] = hoods
    return hoods


def _lattice_hoods(f: Field, radius_m: float, window_m: float) -> Neighbourhoods:
    reach = int(np.floor(window_m / f.plot_size + 1e-9))
    dc, dr = np.meshgrid(np.arange(-reach, reach + 1), np.arange(-reach, reach + 1))
    dc, dr = dc.ravel(), dr.ravel()
    dist = f.plot_size * np.hypot(dc, dr)
    keep = dist <= window_m + 1e-9
    dc, dr, dist = dc[keep], dr[keep], dist[keep]
    order = np.lexsort((dc, dr, dist))
    dc, dr, dist = dc[order], dr[order], dist[order]
    grid = np.full((f.height + 2 * reach, f.width + 2 * reach), -1, dtype=np.int64)
    grid[f.rows + reach, f.cols + reach] = np.arange(f.n_plots)
    table = grid[f.rows[:, None] + reach + dr[None, :], f.cols[:, None] + reach + dc[None, :]]
    valid = table >= 0
    counts = valid.sum(axis=1)
    ptr = np.zeros(f.n_plots + 1, dtype=np.int64)
    np.cumsum(counts, out=ptr[1:])
    n_score = (valid & (dist[None, :] <= radius_m + 1e-9)).sum(axis=1).astype(np.int64)
    return Neighbourhoods(ptr, table[valid].astype(np.int64), n_score, radius_m, window_m)


def _hop_hoods(mrf: PairwiseMRF, radius_m: float, window_m: float) -> Neighbourhoods:
    r_hops = int(np.floor(radius_m / HOP_M + 1e-9))
    w_hops = int(np.floor(window_m / HOP_M + 1e-9))
    nodes: list[np.ndarray] = []
    n_score = np.zeros(mrf.n_vars, dtype=np.int64)
    for i in range(mrf.n_vars):
        d = mrf.hops(i, w_hops)
        reached = np.flatnonzero(d >= 0)
        reached = reached[np.lexsort((reached, d[reached]))]
        nodes.append(reached)
        n_score[i] = int(np.sum(d[reached] <= r_hops))
    ptr = np.zeros(mrf.n_vars + 1, dtype=np.int64)
    np.cumsum([len(x) for x in nodes], out=ptr[1:])
    return Neighbourhoods(ptr, np.concatenate(nodes).astype(np.int64), n_score, radius_m, window_m)


@njit(cache=True, nogil=True, fastmath=True)
def _sweep_kernel(cands, win_ptr, win_nodes, n_score, unary, pairwise, ptr, nbr, msg_in, msg_out, msgs,
                  base_max, tol, max_iter, out):
    """For each candidate: clamp each class, rerun LBP inside its window, score; see module doc.

    ``unary`` and ``msgs`` are modified during the run and restored before returning.
    """
    n, k = unary.shape
    stamp = np.full(n, -1, dtype=np.int64)
    dirty = np.zeros(n, dtype=np.bool_)
    maxdeg = 0
    for i in range(n):
        maxdeg = max(maxdeg, ptr[i + 1] - ptr[i])
    maxwin = 0
    for i in range(n):
        maxwin = max(maxwin, win_ptr[i + 1] - win_ptr[i])
    saved = np.empty((maxwin * maxdeg, k))
    row = np.empty(k)
    cav = np.empty(k)
    new = np.empty(k)
    for ci in range(cands.shape[0]):
        c = cands[ci]
        w0, w1 = win_ptr[c], win_ptr[c + 1]
        for t in range(w0, w1):
            stamp[win_nodes[t]] = ci
        ns = 0
        for t in range(w0, w1):
            i = win_nodes[t]
            for s in range(ptr[i], ptr[i + 1]):
                if stamp[nbr[s]] == ci:
                    for b in range(k):
                        saved[ns, b] = msgs[msg_out[s], b]
                    ns += 1
        base = 0.0
        for t in range(w0, w0 + n_score[c]):
            base += base_max[win_nodes[t]]
        for b in range(k):
            row[b] = unary[c, b]
        best = -np.inf
        for x in range(k):
            if row[x] <= 0.0:
                continue
            for b in range(k):
                unary[c, b] = 0.0
            unary[c, x] = 1.0
            dirty[c] = True
            for it in range(max_iter):
                busy = False
                for tt in range(w0, w1):
                    t = tt if it % 2 == 0 else w0 + w1 - 1 - tt
                    i = win_nodes[t]
                    if not dirty[i]:
                        continue
                    dirty[i] = False
                    p0, p1 = ptr[i], ptr[i + 1]
                    for s in range(p0, p1):
                        j = nbr[s]
                        if stamp[j] != ci:
                            continue
                        for a in range(k):
                            cav[a] = unary[i, a]
                        for u in range(p0, p1):
                            if u != s:
                                m = msg_in[u]
                                for a in range(k):
                                    cav[a] *= msgs[m, a]
                        d = msg_out[s]
                        e = d >> 1
                        total = 0.0
                        if d & 1 == 0:
                            for b in range(k):
                                acc = 0.0
                                for a in range(k):
                                    acc += cav[a] * pairwise[e, a, b]
                                new[b] = acc
                                total += acc
                        else:
                            for b in range(k):
                                acc = 0.0
                                for a in range(k):
                                    acc += cav[a] * pairwise[e, b, a]
                                new[b] = acc
                                total += acc
                        inv = 1.0 / total if total > 0.0 else 0.0
                        diff = 0.0
                        for b in range(k):
                            v = new[b] * inv if total > 0.0 else 1.0 / k
                            diff = max(diff, abs(v - msgs[d, b]))
                            msgs[d, b] = v
                        if diff > tol:
                            dirty[j] = True
                            busy = True
                if not busy:
                    break
            score = 0.0
            for t in range(w0, w0 + n_score[c]):
                i = win_nodes[t]
                top = 0.0
                total = 0.0
                for a in range(k):
                    v = unary[i, a]
                    for u in range(ptr[i], ptr[i + 1]):
                        v *= msgs[msg_in[u], a]
                    total += v
                    top = max(top, v)
                score += top / total if total > 0.0 else 1.0 / k
            best = max(best, score)
            ns = 0
            for t in range(w0, w1):
                i = win_nodes[t]
                dirty[i] = False
                for s in range(ptr[i], ptr[i + 1]):
                    if stamp[nbr[s]] == ci:
                        for b in range(k):
                            msgs[msg_out[s], b] = saved[ns, b]
                        ns += 1
        for b in range(k):
            unary[c, b] = row[b]
        out[ci] = best - base
    for t in range(n):
        stamp[t] = -1


def _candidates(belief: Belief, plots: Iterable[int] | None) -> np.ndarray:
    observed = belief.evidence
    pool = range(belief.mrf.n_vars) if plots is None else plots
    return np.array(sorted({int(p) for p in pool if int(p) not in observed}), dtype=np.int64)


def expected_gains(belief: Belief, radius_m: float = DEFAULT_RADIUS_M, plots: Iterable[int] | None = None,
                   window_m: float | None = None, tol: float = LOCAL_TOL, max_iter: int = 100) -> np.ndarray:
    """Eq. 4 (as an increase, see the module doc) for every unobserved plot, by the windowed sweep.

    Parameters
    ----------
    belief : Belief
        Current posterior; its messages seed every windowed run (it is left unchanged).
    radius_m : float
        Radius r of Eq. 4 (paper: 12 m).
    plots : iterable of int, optional
        Only compute these plots (others are NaN); default all.
    window_m : float, optional
        LBP window radius, default ``radius_m`` plus two plot sides.
    tol, max_iter : float, int
        Convergence of the windowed LBP runs.

    Returns
    -------
    numpy.ndarray
        ``(N,)`` gains; ``-inf`` for observed plots, NaN for plots not asked for.
    """
    mrf = belief.mrf
    hoods = neighbourhoods(mrf, radius_m, window_m)
    gains = np.full(mrf.n_vars, np.nan)
    gains[list(belief.evidence)] = -np.inf
    cands = _candidates(belief, plots)
    if len(cands):
        gains[cands] = _sweep(belief, hoods, cands, tol, max_iter)
    return gains


def _sweep(belief: Belief, hoods: Neighbourhoods, cands: np.ndarray, tol: float, max_iter: int,
           workers: int | None = None) -> np.ndarray:
    """Run the kernel over ``cands``, split across threads (the kernel releases the GIL)."""
    g = belief.mrf.graph
    base_max = belief.marginals.max(axis=1)
    out = np.empty(len(cands))
    if workers is None:
        workers = min(os.cpu_count() or 1, 4) if len(cands) >= 64 and HAVE_NUMBA else 1
    workers = max(1, min(int(workers), len(cands)))

    def run(part: int) -> None:
        sel = np.arange(part, len(cands), workers)
        res = np.empty(len(sel))
        _sweep_kernel(np.ascontiguousarray(cands[sel]), hoods.ptr, hoods.nodes, hoods.n_score,
                      belief.unary.copy(), belief.pairwise, g.ptr, g.nbr, g.msg_in, g.msg_out,
                      belief.messages.copy(), base_max, float(tol), int(max_iter), res)
        out[sel] = res

    if workers == 1:
        run(0)
    else:
        with ThreadPoolExecutor(workers) as pool:
            list(pool.map(run, range(workers)))
    return out


def direct_gains(belief: Belief, radius_m: float = DEFAULT_RADIUS_M, plots: Iterable[int] | None = None,
                 tol: float = 1e-8) -> np.ndarray:
    """Eq. 4 computed directly: clamp each class of each plot and rerun LBP on the whole model.

    The slow reference for :func:`expected_gains` (``N K`` full LBP runs); same return convention.
    """
    mrf = belief.mrf
    hoods = neighbourhoods(mrf, radius_m)
    ref = Belief(mrf, belief.evidence, tol=tol, max_iter=10 * belief.max_iter, damping=belief.damping,
                 engine=belief.engine)
    base = ref.marginals.max(axis=1)
    gains = np.full(mrf.n_vars, np.nan)
    gains[list(belief.evidence)] = -np.inf
    for c in _candidates(belief, plots):
        r = hoods.score_set(int(c))
        best = -np.inf
        for x in range(mrf.n_classes):
            if mrf.unary[c, x] <= 0:
                continue
            b = ref.copy().observe(int(c), x)
            best = max(best, float(b.marginals[r].max(axis=1).sum()))
        gains[c] = best - float(base[r].sum())
    return gains


def default_n(n_plots: int) -> int:
    """The paper's number of goals: 5% of the plots, at least one (21 for 425)."""
    return max(1, int(round(0.05 * n_plots)))


def best_plots(gains: np.ndarray, field_or_mrf: Field | PairwiseMRF, observed: Iterable[int],
               n: int | None = None) -> list[int]:
    """The ``n`` plots of highest gain, skipping observed plots and their neighbours.

    Parameters
    ----------
    gains : numpy.ndarray
        ``(N,)`` gains (``-inf`` / NaN entries are never chosen).
    field_or_mrf : Field or PairwiseMRF
        Gives the neighbours (the coverage rule: observing a plot covers its neighbours).
    observed : iterable of int
        Plots already observed.
    n : int, optional
        How many; default 5% of the plots (:func:`default_n`).

    Returns
    -------
    list of int
        Up to ``n`` plots, highest gain first (ties by plot index).
    """
    gains = np.asarray(gains, dtype=float)
    nbrs = field_or_mrf.neighbours
    if len(gains) != len(nbrs):
        raise InputError(f"{len(gains)} gains for {len(nbrs)} plots", field="gains")
    n = default_n(len(gains)) if n is None else int(n)
    if n < 0:
        raise InputError(f"n must be >= 0, got {n}", field="--n")
    banned = np.zeros(len(gains), dtype=bool)
    for p in observed:
        banned[int(p)] = True
        banned[nbrs[int(p)]] = True
    ok = ~banned & np.isfinite(gains)
    idx = np.flatnonzero(ok)
    order = idx[np.lexsort((idx, -gains[idx]))]
    return [int(i) for i in order[:n]]


class GainTracker:
    """Expected gains kept up to date as observations arrive, recomputing only plots near them.

    After an observation, the plots whose maximum marginal moved by more than ``tol`` (the paper's
    1% rule, about 12 m on its fields) are found, and only the candidates within ``radius_m`` of one
    of them (whose Eq. 4 sum contains it) are recomputed. Gains farther away keep their values, an
    approximation of the size of ``tol`` per moved plot.

    Parameters
    ----------
    belief : Belief
        The posterior to follow; call :meth:`update` after each ``belief.observe``.
    radius_m : float
        Radius r of Eq. 4.
    tol : float
        Marginal change (any class) that makes a plot count as affected.
    window_m : float, optional
        LBP window radius of the sweep.

    Examples
    --------
    >>> from uavmap.mrf import m1
    >>> b = Belief(m1())
    >>> tr = GainTracker(b)
    >>> b.observe(100, 2)  # doctest: +ELLIPSIS
    <uavmap.belief.Belief object at ...>
    >>> bool(len(tr.update(100)) < 425)
    True
    """

    def __init__(self, belief: Belief, radius_m: float = DEFAULT_RADIUS_M, tol: float = 0.01,
                 window_m: float | None = None) -> None:
        self.belief = belief
        self.radius_m = float(radius_m)
        self.tol = float(tol)
        self.window_m = window_m
        self.hoods = neighbourhoods(belief.mrf, radius_m, window_m)
        self._marginals = belief.marginals.copy()
        self._observed = set(belief.evidence)
        self.gains = expected_gains(belief, radius_m, window_m=window_m)
        self.recomputed = int(np.isfinite(self.gains).sum())

    def update(self, plot: int | Iterable[int] | None = None) -> np.ndarray:
        """Refresh the gains after new observations; returns the plots recomputed.

        Parameters
        ----------
        plot : int or iterable of int, optional
            The plot(s) just observed; new evidence in the belief is found anyway.
        """
        new = self.belief.marginals
        evidence = self.belief.evidence
        fresh = set(evidence) - self._observed
        if plot is not None:
            fresh |= {int(plot)} if isinstance(plot, (int, np.integer)) else {int(p) for p in plot}
        moved = np.flatnonzero(np.abs(new.max(axis=1) - self._marginals.max(axis=1)) > self.tol)
        sources = np.union1d(moved, np.array(sorted(fresh), dtype=np.int64))
        hit = np.zeros(len(new), dtype=bool)
        for s in sources.tolist():
            hit[self.hoods.score_set(s)] = True
        for p in evidence:
            hit[p] = False
            self.gains[p] = -np.inf
        cands = np.flatnonzero(hit)
        if len(cands):
            self.gains[cands] = _sweep(self.belief, self.hoods, cands, LOCAL_TOL, 100)
        self._marginals = new.copy()
        self._observed = set(evidence)
        self.recomputed = len(cands)
        return cands
