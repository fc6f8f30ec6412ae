"""Expected quality gain (the paper's Eq. 4) of observing each plot, and the choice of goal plots.

For an unobserved plot ``i`` with neighbourhood ``R(i) = {j : dist(i, j) <= r}`` (``i`` included),

    gain(i) = max_k sum_{j in R(i)} max_{x_j} P(x_j | X_i = k, x_A)  -  sum_{j in R(i)} max_{x_j} P(x_j | x_A)

an optimistic estimate of the *increase* ``U(A + {i}) - U(A)`` of the map quality (Eq. 2) restricted
to the plots near ``i``. The paper prints Eq. 4 with a ``+`` between the two sums, but its text defines
the gain as an increase; we implement the difference (the ranking of plots is the same only for the
difference, as the second sum varies from plot to plot).

Fast sweep. Clamping ``X_i = k`` and rerunning LBP on the whole model for every plot and class costs
``N K`` full runs. :func:`expected_gains` instead reruns LBP on a *window* around ``i``, starting from
the global messages, with the messages that enter the window from outside held at their global
values; only the window's inner messages move, and the scores come from its inner plots ``R(i)``.
The window is ``R(i)`` plus a margin measured in *influence*: an edge is ``-log`` of its
contraction coefficient long (:func:`edge_contraction`), so the margin reaches far along strong
couplings (five plots along M2's tillage) and little across weak ones (one plot); M1 gets two.
One numba kernel runs all ``K`` clampings of a plot together over a precomputed local message layout
(no global index in the hot loop), with unrolled code for the paper's ``K = 4``.
Tolerance: the window ignores the feedback of the clamp through plots beyond it, which is
exponentially small in the margin; on the paper's field with 40 observations the fast gains match
the full-LBP reference (:func:`direct_gains`) to within 0.008 (M1) and 0.004 (M2), gains being of
order 1; :data:`WINDOW_TOL` is the stated bound the tests check.

``form="printed"`` reads Eq. 4 as printed, ``max_k sum_j max P(x_j | X_i=k, x_A) + sum_j max P(x_j | x_A)``
(an ablation of ``uavmap benchmark --ablation eq4-plus``): the increase plus twice the current sum,
so plots whose neighbourhood is already well known (near observations) and plots with more
neighbours within r (away from the border) rank higher.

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

import dataclasses
import heapq
import os
import weakref
from collections.abc import Iterable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np

from uavmap.belief import Belief
from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.kernels import HAVE_NUMBA, njit
from uavmap.mrf import HOP_M, PairwiseMRF

DEFAULT_RADIUS_M = 12.0
"""The paper's radius r of Eq. 4 and of the update rule (12 m)."""

WINDOW_TOL = 0.02
"""Stated bound on ``|fast - direct|`` gain (in expected well-classified plots) with the default window."""

LOCAL_TOL = 1e-5
"""Convergence tolerance of the windowed LBP runs."""


INFLUENCE_MARGIN = 1.6
"""Default window margin, in influence lengths (``-log`` contraction) beyond the score set R(i).

A clamp's effect that leaves R(i) and comes back is damped by at least ``exp(-2 margin)``; 1.6 gives
two plot sides of margin on M1, five along the tillage and one across on M2."""

MAX_EXTRA_HOPS = 8
"""Cap on the window's margin in graph hops, for near-deterministic couplings."""


@dataclasses.dataclass(frozen=True)
class Neighbourhoods:
    """Per plot, its LBP window: first ``R(i)`` sorted by distance (``i`` first), then the margin.

    ``nodes[ptr[i]:ptr[i+1]]`` is plot ``i``'s window; ``nodes[ptr[i]:ptr[i]+n_score[i]]`` is ``R(i)``.
    ``window_m`` is the metric window radius, or ``None`` for an influence window (``margin``).
    """

    ptr: np.ndarray
    nodes: np.ndarray
    n_score: np.ndarray
    radius_m: float
    window_m: float | None
    margin: float | None = None
    plan: tuple[np.ndarray, ...] = dataclasses.field(default=(), repr=False, compare=False)

    def score_set(self, i: int) -> np.ndarray:
        """``R(i)``: the plots within the radius of plot ``i``."""
        return self.nodes[self.ptr[i]:self.ptr[i] + self.n_score[i]]

    def window(self, i: int) -> np.ndarray:
        """The plots of plot ``i``'s LBP window."""
        return self.nodes[self.ptr[i]:self.ptr[i + 1]]


_HOODS: weakref.WeakKeyDictionary[PairwiseMRF, dict[tuple[Any, ...], Neighbourhoods]] = \
    weakref.WeakKeyDictionary()
"""Neighbourhoods per model and parameters: a frozen model holds no caches, this one dies with it."""


def neighbourhoods(mrf: PairwiseMRF, radius_m: float = DEFAULT_RADIUS_M, window_m: float | None = None,
                   margin: float = INFLUENCE_MARGIN) -> Neighbourhoods:
    """Windows and score sets of every plot (linear in the number of plots), cached on the model.

    Parameters
    ----------
    mrf : PairwiseMRF
        The model; its field gives metric distances, else graph hops of :data:`HOP_M` metres.
    radius_m : float
        The radius r of Eq. 4.
    window_m : float, optional
        A metric (hop, without geometry) LBP window radius, at least ``radius_m``. By default the
        window is R(i) plus the plots within influence distance ``margin`` of it (see
        :func:`edge_contraction`), so it reaches farther along strong couplings (M2's tillage)
        and stays small across weak ones.
    margin : float
        Influence margin of the default window (:data:`INFLUENCE_MARGIN`).

    Returns
    -------
    Neighbourhoods
        With the windows' local message layout precomputed for the sweep kernel.
    """
    if not (radius_m >= 0 and np.isfinite(radius_m)):
        raise InputError(f"radius must be a non-negative number of metres, got {radius_m}", field="--radius")
    span = span_m(mrf)
    radius_m = min(float(radius_m), span)
    if window_m is not None:
        window_m = min(max(float(window_m), float(radius_m)), span)
    if not (margin >= 0 and np.isfinite(margin)):
        raise InputError(f"window margin must be a non-negative number, got {margin}", field="margin")
    key = ("_hoods", float(radius_m), window_m, None if window_m is not None else float(margin))
    cache = _HOODS.setdefault(mrf, {})
    if key in cache:
        return cache[key]
    f = mrf.field
    outer = float(radius_m) if window_m is None else window_m
    hoods = _lattice_hoods(f, radius_m, outer) if f is not None else _hop_hoods(mrf, radius_m, outer)
    g = mrf.graph
    if window_m is None:
        length = -np.log(np.clip(edge_contraction(mrf), 1e-300, 1.0))
        length = np.maximum(length, margin / MAX_EXTRA_HOPS if margin > 0 else 0.0)
        ptr, nodes = _influence_windows(hoods.ptr, hoods.nodes, g.ptr, g.nbr, g.msg_out, length,
                                        float(margin))
        hoods = Neighbourhoods(ptr, nodes, hoods.n_score, float(radius_m), None, float(margin))
    plan = _window_plan(hoods.ptr, hoods.nodes, g.ptr, g.nbr, g.msg_in, g.msg_out)
    hoods = dataclasses.replace(hoods, plan=tuple(plan))
    cache[key] = hoods
    return hoods


def span_m(mrf: PairwiseMRF) -> float:
    """The largest distance between two plots, metres (graph hops of :data:`HOP_M` without geometry).

    A radius beyond it reaches every plot, so radii are clamped to it: the answer is the same and the
    windows stay the size of the field, however large the radius asked for.
    """
    f = mrf.field
    if f is not None:
        return float(f.plot_size * np.hypot(f.width, f.height))
    return float(HOP_M * mrf.n_vars)


def _lattice_hoods(f: Field, radius_m: float, window_m: float) -> Neighbourhoods:
    reach = int(np.floor(window_m / f.plot_size + 1e-9))
    grid_c, grid_r = np.meshgrid(np.arange(-reach, reach + 1), np.arange(-reach, reach + 1))
    dc, dr = grid_c.ravel(), grid_r.ravel()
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


@njit(cache=True, nogil=True)
def _window_plan(win_ptr, win_nodes, ptr, nbr, msg_in, msg_out):  # pragma: no cover - numba
    """Local message layout of every window, so the sweep kernel touches no global index.

    Window ``c`` owns the slot range ``sptr[win_ptr[c]] : sptr[win_ptr[c + 1]]``: one slot per
    (window node, incident edge), holding the message coming *into* the node along that edge.
    Per slot ``q``: ``src[q]`` the global message that starts it, ``mat[q]`` the directed message id
    of the opposite direction (node -> neighbour, whose matrix the node uses to send),
    ``dest[q]`` the window-relative slot that message lands in (``-1``: the neighbour is outside,
    the message is not needed) and ``lnbr[q]`` the neighbour's window-relative index.
    """
    n = ptr.shape[0] - 1
    total = win_ptr[n]
    sptr = np.zeros(total + 1, dtype=np.int64)
    acc = 0
    for t in range(total):
        i = win_nodes[t]
        sptr[t] = acc
        acc += ptr[i + 1] - ptr[i]
    sptr[total] = acc
    src = np.empty(acc, dtype=np.int32)
    mat = np.empty(acc, dtype=np.int32)
    dest = np.full(acc, -1, dtype=np.int32)
    lnbr = np.full(acc, -1, dtype=np.int32)
    local = np.full(n, -1, dtype=np.int64)
    for c in range(n):
        h0, h1 = win_ptr[c], win_ptr[c + 1]
        for u in range(h1 - h0):
            local[win_nodes[h0 + u]] = u
        q0 = sptr[h0]
        for u in range(h1 - h0):
            i = win_nodes[h0 + u]
            for s in range(ptr[i], ptr[i + 1]):
                q = sptr[h0 + u] + s - ptr[i]
                src[q] = msg_in[s]
                mat[q] = msg_out[s]
                v = local[nbr[s]]
                if v >= 0:
                    lnbr[q] = v
                    j = nbr[s]
                    for s2 in range(ptr[j], ptr[j + 1]):
                        if nbr[s2] == i:
                            dest[q] = sptr[h0 + v] + s2 - ptr[j] - q0
                            break
        for u in range(h1 - h0):
            local[win_nodes[h0 + u]] = -1
    return sptr, src, mat, dest, lnbr


@njit(cache=True, nogil=True, fastmath=True, inline="always")
def _sweep_body(k, cands, win_ptr, n_score, win_nodes, sptr, src, mat, dest, lnbr, mdir, unary, msgs,
                base_max, weights, tol, max_iter, out):  # pragma: no cover - numba
    """The windowed sweep for ``k`` classes (inlined, so a literal ``k`` unrolls the inner loops).

    All ``k`` clampings of a candidate run together as one LBP over its window: a slot holds a
    ``(k, k)`` block, row ``x`` the message under ``X_c = x``. A node is re-sent when any row of
    an incoming message moved by more than ``tol``; messages entering the window from outside
    stay at their global values. The global ``unary`` and ``msgs`` are only read. With an empty
    ``weights`` the score is the best clamping's (Eq. 4); with ``(N, K)`` weights (the marginals) it
    is their weighted mean (the expected gain).
    """
    maxq = 1
    maxn = 1
    for ci in range(cands.shape[0]):
        c = cands[ci]
        maxq = max(maxq, sptr[win_ptr[c + 1]] - sptr[win_ptr[c]])
        maxn = max(maxn, win_ptr[c + 1] - win_ptr[c])
    buf = np.empty((maxq, k, k))
    lun = np.empty((maxn, k))
    dirty = np.zeros(maxn, dtype=np.bool_)
    cav = np.empty((k, k))
    new = np.empty((k, k))
    for ci in range(cands.shape[0]):
        c = cands[ci]
        h0, h1 = win_ptr[c], win_ptr[c + 1]
        nw = h1 - h0
        q0 = sptr[h0]
        for q in range(sptr[h1] - q0):
            m = src[q0 + q]
            for x in range(k):
                for b in range(k):
                    buf[q, x, b] = msgs[m, b]
        for u in range(nw):
            i = win_nodes[h0 + u]
            for b in range(k):
                lun[u, b] = unary[i, b]
            dirty[u] = False
        dirty[0] = True  # the candidate itself (first in its window): row x clamped to class x
        for it in range(max_iter):
            busy = False
            for uu in range(nw):
                u = uu if it % 2 == 0 else nw - 1 - uu
                if not dirty[u]:
                    continue
                dirty[u] = False
                a0 = sptr[h0 + u] - q0
                a1 = sptr[h0 + u + 1] - q0
                for s in range(a0, a1):
                    dq = dest[q0 + s]
                    if dq < 0:
                        continue
                    if u == 0:
                        for x in range(k):
                            for a in range(k):
                                cav[x, a] = 1.0 if a == x else 0.0
                    else:
                        for x in range(k):
                            for a in range(k):
                                cav[x, a] = lun[u, a]
                    for t in range(a0, a1):
                        if t != s:
                            for x in range(k):
                                for a in range(k):
                                    cav[x, a] *= buf[t, x, a]
                    d = mat[q0 + s]
                    for x in range(k):
                        for b in range(k):
                            new[x, b] = 0.0
                        for a in range(k):
                            ca = cav[x, a]
                            for b in range(k):
                                new[x, b] += ca * mdir[d, a, b]
                    diff = 0.0
                    for x in range(k):
                        total = 0.0
                        for b in range(k):
                            total += new[x, b]
                        inv = 1.0 / total if total > 0.0 else 0.0
                        for b in range(k):
                            v = new[x, b] * inv if total > 0.0 else 1.0 / k
                            diff = max(diff, abs(v - buf[dq, x, b]))
                            buf[dq, x, b] = v
                    if diff > tol:
                        dirty[lnbr[q0 + s]] = True
                        busy = True
            if not busy:
                break
        base = 0.0
        for u in range(n_score[c]):
            base += base_max[win_nodes[h0 + u]]
        best = -np.inf
        mean = 0.0
        for x in range(k):
            if unary[c, x] <= 0.0:
                continue
            score = 1.0  # the candidate, clamped
            for u in range(1, n_score[c]):
                a0 = sptr[h0 + u] - q0
                a1 = sptr[h0 + u + 1] - q0
                top = 0.0
                total = 0.0
                for a in range(k):
                    v = lun[u, a]
                    for t in range(a0, a1):
                        v *= buf[t, x, a]
                    total += v
                    top = max(top, v)
                score += top / total if total > 0.0 else 1.0 / k
            best = max(best, score)
            if weights.shape[0] > 0:
                mean += weights[c, x] * score
        out[ci] = (best if weights.shape[0] == 0 else mean) - base


@njit(cache=True, nogil=True, fastmath=True)
def _sweep_kernel(cands, win_ptr, n_score, win_nodes, sptr, src, mat, dest, lnbr, mdir, unary, msgs,
                  base_max, weights, tol, max_iter, out):  # pragma: no cover - numba
    """Gains of ``cands`` into ``out`` (see :func:`_sweep_body`); the paper's K = 4 gets unrolled code."""
    if unary.shape[1] == 4:
        _sweep_body(4, cands, win_ptr, n_score, win_nodes, sptr, src, mat, dest, lnbr, mdir, unary, msgs,
                    base_max, weights, tol, max_iter, out)
    else:
        _sweep_body(unary.shape[1], cands, win_ptr, n_score, win_nodes, sptr, src, mat, dest, lnbr, mdir,
                    unary, msgs, base_max, weights, tol, max_iter, out)


@njit(cache=True, nogil=True)
def _influence_windows(score_ptr, score_nodes, ptr, nbr, msg_out, length, margin):  # pragma: no cover
    """Per plot, its score set followed by the plots within influence distance ``margin`` of it.

    Multi-source Dijkstra from the score set over edge lengths ``length`` (``-log`` of each edge's
    contraction coefficient): a perturbation of the clamp's effect at distance ``L`` is damped by
    at most ``exp(-L)`` on its way out and back. Extra plots come in order of that distance.
    """
    n = ptr.shape[0] - 1
    dist = np.full(n, np.inf)
    member = np.zeros(n, dtype=np.bool_)
    out_ptr = np.zeros(n + 1, dtype=np.int64)
    chunks = []
    for c in range(n):
        order = [score_nodes[t] for t in range(score_ptr[c], score_ptr[c + 1])]
        heap = [(0.0, score_nodes[score_ptr[c]])]
        heap.pop()
        for j in order:
            dist[j] = 0.0
            member[j] = True
            heapq.heappush(heap, (0.0, j))
        while len(heap):
            d, i = heapq.heappop(heap)
            if d > dist[i]:
                continue
            if not member[i]:
                member[i] = True
                order.append(i)
            for s in range(ptr[i], ptr[i + 1]):
                j = nbr[s]
                nd = d + length[msg_out[s] >> 1]
                if nd <= margin and nd < dist[j]:
                    dist[j] = nd
                    heapq.heappush(heap, (nd, j))
        arr = np.empty(len(order), dtype=np.int64)
        for t in range(len(order)):
            arr[t] = order[t]
            dist[order[t]] = np.inf
            member[order[t]] = False
        chunks.append(arr)
        out_ptr[c + 1] = out_ptr[c] + len(order)
    nodes = np.empty(out_ptr[n], dtype=np.int64)
    for c in range(n):
        nodes[out_ptr[c]:out_ptr[c + 1]] = chunks[c]
    return out_ptr, nodes


@njit(cache=True, nogil=True)
def _score_sums(win_ptr, n_score, win_nodes, values, out):  # pragma: no cover - numba
    """``out[c] = sum(values[R(c)])`` for every plot ``c``."""
    for c in range(n_score.shape[0]):
        acc = 0.0
        for t in range(win_ptr[c], win_ptr[c] + n_score[c]):
            acc += values[win_nodes[t]]
        out[c] = acc


def edge_contraction(mrf: PairwiseMRF) -> np.ndarray:
    """``(E,)`` Dobrushin contraction coefficient of each edge, in ``[0, 1]``.

    The largest total-variation distance between two rows of the edge's row-normalised potential
    (either orientation): how much of a change at one end can reach the other. ``0`` for an
    independent pair; M1 (beta 2) has 0.46, M2 0.76 along the tillage and 0.24 across.
    """
    pw = mrf.pairwise
    out = np.zeros(len(pw))
    for mats in (pw, pw.transpose(0, 2, 1)):
        rows = mats / mats.sum(axis=2, keepdims=True).clip(1e-300)
        tv = 0.5 * np.abs(rows[:, :, None, :] - rows[:, None, :, :]).sum(axis=3)
        out = np.maximum(out, tv.max(axis=(1, 2)))
    return out.clip(0.0, 1.0)


def _candidates(belief: Belief, plots: Iterable[int] | None) -> np.ndarray:
    observed = belief.evidence
    pool = range(belief.mrf.n_vars) if plots is None else plots
    return np.array(sorted({int(p) for p in pool if int(p) not in observed}), dtype=np.int64)


def expected_gains(belief: Belief, radius_m: float = DEFAULT_RADIUS_M, plots: Iterable[int] | None = None,
                   window_m: float | None = None, tol: float = LOCAL_TOL, max_iter: int = 100,
                   workers: int | None = None, kind: str = "max", form: str = "increase") -> np.ndarray:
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
        Metric LBP window radius; default an influence window (see :func:`neighbourhoods`).
    tol, max_iter : float, int
        Convergence of the windowed LBP runs.
    workers : int, optional
        Threads; default :func:`sweep_workers` (one for small candidate sets).
    kind : {"max", "mean"}
        ``max``: Eq. 4 (the best clamping); ``mean``: the clampings weighted by the plot's marginal,
        the expected increase of the summed maximum marginals (the expected CES gain).
    form : {"increase", "printed"}
        Eq. 4 as an increase, or as printed with a ``+`` (:func:`as_printed`).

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
        gains[cands] = _sweep(belief, hoods, cands, tol, max_iter, workers, _check_kind(kind))
        if _check_form(form) == "printed":
            gains[cands] = as_printed(belief, hoods, cands, gains[cands])
    return gains


GAIN_KINDS = ("max", "mean")
GAIN_FORMS = ("increase", "printed")
"""Eq. 4 as the increase we implement, or as printed with a ``+`` (module doc)."""
GAIN_RULES = ("sum", "plot")
"""The tracker's update rules (:class:`GainTracker`)."""


@dataclasses.dataclass(frozen=True)
class GainSettings:
    """The choices the paper leaves open in Eq. 4 and its updates (defaults: uavmap's).

    Parameters
    ----------
    form : {"increase", "printed"}
        Eq. 4 as an increase, or as printed with a ``+``.
    window_m : float, optional
        Metric LBP window of the sweep (default: the influence window).
    rule : {"sum", "plot"}
        Which plots a :class:`GainTracker` recomputes after an observation (``plot``: the paper's 1 %).
    cover : bool
        :func:`best_plots` skips the neighbours of observed plots (the paper's coverage rule).
    """

    form: str = "increase"
    window_m: float | None = None
    rule: str = "sum"
    cover: bool = True

    def __post_init__(self) -> None:
        if self.form not in GAIN_FORMS:
            raise InputError(f"unknown Eq. 4 form {self.form!r} (known: {', '.join(GAIN_FORMS)})",
                             field="eq4")
        if self.rule not in GAIN_RULES:
            raise InputError(f"unknown gain update rule {self.rule!r} (known: sum, plot)", field="rule")
        if self.window_m is not None and not (self.window_m >= 0 and np.isfinite(self.window_m)):
            raise InputError(f"window must be a non-negative number of metres, got {self.window_m}",
                             field="window")


def _check_form(form: str) -> str:
    GainSettings(form=form)
    return form


def as_printed(belief: Belief, hoods: Neighbourhoods, cands: np.ndarray, increase: np.ndarray) -> np.ndarray:
    """Eq. 4 as printed from the increase: add the current sum ``sum_{j in R(i)} max P(x_j | x_A)`` twice."""
    sums = np.empty(belief.mrf.n_vars)
    _score_sums(hoods.ptr, hoods.n_score, hoods.nodes, belief.marginals.max(axis=1), sums)
    return increase + 2.0 * sums[cands]


def _check_kind(kind: str) -> str:
    if kind not in GAIN_KINDS:
        raise InputError(f"unknown gain kind {kind!r} (known: {', '.join(GAIN_KINDS)})", field="gain")
    return kind


PARALLEL_MIN = 128
"""Fewest candidates for which :func:`expected_gains` splits the sweep across threads by default."""


def sweep_workers(n_cands: int, workers: int | None = None) -> int:
    """Threads for a sweep over ``n_cands`` candidates.

    ``workers`` if given; else the environment's ``UAVMAP_GAIN_THREADS``; else one thread below
    :data:`PARALLEL_MIN` candidates (a tracker update: thread start-up would cost more than it saves)
    and up to four (the CPUs this process may use) above. Campaigns that run one mission process per
    core should set ``UAVMAP_GAIN_THREADS=1``, so sweeps do not oversubscribe the cores.
    """
    if workers is None:
        env = os.environ.get("UAVMAP_GAIN_THREADS", "").strip()
        if env:
            workers = int(env) if env.isdigit() else 1
        elif n_cands >= PARALLEL_MIN and HAVE_NUMBA:
            try:
                cpus = len(os.sched_getaffinity(0))
            except AttributeError:  # pragma: no cover - not on Linux
                cpus = os.cpu_count() or 1
            workers = min(cpus, 4)
        else:
            workers = 1
    return max(1, min(int(workers), n_cands))


def _directed(belief: Belief) -> np.ndarray:
    """``(2E, K, K)`` message matrices: ``new[b] = sum_a cav[a] M[d, a, b]`` for message ``d``."""
    cache = belief.__dict__
    mats = cache.get("_gain_mdir")
    if mats is None or mats.shape[0] != 2 * len(belief.pairwise):
        pw = belief.pairwise
        mats = np.empty((2 * len(pw),) + pw.shape[1:])
        mats[0::2] = pw
        mats[1::2] = pw.transpose(0, 2, 1)
        cache["_gain_mdir"] = mats
    return mats


def _sweep(belief: Belief, hoods: Neighbourhoods, cands: np.ndarray, tol: float, max_iter: int,
           workers: int | None = None, kind: str = "max") -> np.ndarray:
    """Run the kernel over ``cands``, split across threads (the kernel releases the GIL)."""
    base_max = belief.marginals.max(axis=1)
    k = belief.unary.shape[1]
    weights = np.ascontiguousarray(belief.marginals) if kind == "mean" else np.zeros((0, k))
    unary, msgs, mdir = belief.unary, belief.messages, _directed(belief)
    sptr, src, mat, dest, lnbr = hoods.plan
    cands = np.ascontiguousarray(cands, dtype=np.int64)
    out = np.empty(len(cands))
    workers = sweep_workers(len(cands), workers)

    def run(part: int) -> None:
        sel = np.arange(part, len(cands), workers)
        res = np.empty(len(sel))
        _sweep_kernel(cands[sel], hoods.ptr, hoods.n_score, hoods.nodes, sptr, src, mat, dest, lnbr, mdir,
                      unary, msgs, base_max, weights, float(tol), int(max_iter), res)
        out[sel] = res

    if workers == 1:
        _sweep_kernel(cands, hoods.ptr, hoods.n_score, hoods.nodes, sptr, src, mat, dest, lnbr, mdir, unary,
                      msgs, base_max, weights, float(tol), int(max_iter), out)
    else:
        with ThreadPoolExecutor(workers) as pool:
            list(pool.map(run, range(workers)))
    return out


def direct_gains(belief: Belief, radius_m: float = DEFAULT_RADIUS_M, plots: Iterable[int] | None = None,
                 tol: float = 1e-8, form: str = "increase") -> np.ndarray:
    """Eq. 4 computed directly: clamp each class of each plot and rerun LBP on the whole model.

    The slow reference for :func:`expected_gains` (``N K`` full LBP runs); same return convention.
    ``form="printed"`` adds the current sum instead of subtracting it (Eq. 4 as printed).
    """
    sign = 1.0 if _check_form(form) == "printed" else -1.0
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
        gains[c] = best + sign * float(base[r].sum())
    return gains


def default_n(n_plots: int) -> int:
    """The paper's number of goals: 5% of the plots, at least one (21 for 425)."""
    return max(1, int(round(0.05 * n_plots)))


def best_plots(gains: np.ndarray, field_or_mrf: Field | PairwiseMRF, observed: Iterable[int],
               n: int | None = None, cover: bool = True) -> list[int]:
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
    cover : bool
        Skip the neighbours of observed plots too (the coverage rule); ``False``: only observed plots.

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
        if cover:
            banned[nbrs[int(p)]] = True
    ok = ~banned & np.isfinite(gains)
    idx = np.flatnonzero(ok)
    order = idx[np.lexsort((idx, -gains[idx]))]
    return [int(i) for i in order[:n]]


class GainTracker:
    """Expected gains kept up to date as observations arrive, recomputing only plots near them.

    After an observation, each candidate's Eq. 4 sum ``R(c)`` is checked for how much it moved:
    with ``rule="sum"`` (default) a candidate is recomputed when the changes of the maximum marginal
    over ``R(c)`` add up to more than ``total_tol``; with ``rule="plot"`` (the paper's 1% rule) when
    ``R(c)`` holds any plot whose maximum marginal moved by more than ``tol``. Candidates whose
    ``R(c)`` holds a new observation are always recomputed; other gains keep their values.

    The sum rule follows the gains better for the same work: over 120 greedy steps on the paper's
    field it recomputes 77 (M1) / 90 (M2) plots per step against 82 / 95 for the 1% rule, with the
    largest gap to a full recompute 0.077 / 0.061 against 0.12 / 0.15 (mean over steps 0.015 against
    0.020).

    Parameters
    ----------
    belief : Belief
        The posterior to follow; call :meth:`update` after each ``belief.observe``.
    radius_m : float
        Radius r of Eq. 4.
    tol : float
        Change of a plot's maximum marginal that counts it as moved (``rule="plot"``).
    window_m : float, optional
        Metric LBP window radius of the sweep; default the influence window.
    total_tol : float
        Summed change over ``R(c)`` that makes ``c`` recomputed (``rule="sum"``).
    rule : {"sum", "plot"}
        Which test picks the plots to recompute.
    kind : {"max", "mean"}
        Eq. 4 or the expected gain (see :func:`expected_gains`).
    form : {"increase", "printed"}
        Eq. 4 as an increase or as printed (see :func:`expected_gains`). With ``printed`` a plot's
        gain also moves when its own score set's current sum does, so the same update rules apply.
    workers : int, optional
        Threads of the sweeps; default one, as a tracker serves one mission and campaigns run one
        mission process per core (``None`` = :func:`sweep_workers`' choice).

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
                 window_m: float | None = None, workers: int | None = 1, total_tol: float = 0.05,
                 rule: str = "sum", kind: str = "max", form: str = "increase") -> None:
        if rule not in GAIN_RULES:
            raise InputError(f"unknown gain update rule {rule!r} (known: sum, plot)", field="rule")
        self.rule = rule
        self.kind = _check_kind(kind)
        self.form = _check_form(form)
        self.total_tol = float(total_tol)
        self.belief = belief
        self.radius_m = float(radius_m)
        self.tol = float(tol)
        self.window_m = window_m
        self.workers = workers
        self.hoods = neighbourhoods(belief.mrf, radius_m, window_m)
        self._marginals = belief.marginals.copy()
        self._observed = set(belief.evidence)
        self.gains = expected_gains(belief, radius_m, window_m=window_m, workers=workers, kind=kind,
                                    form=form)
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
        change = np.abs(new.max(axis=1) - self._marginals.max(axis=1))
        hit = np.zeros(len(new), dtype=bool)
        if self.rule == "sum":
            sums = np.empty(len(new))
            _score_sums(self.hoods.ptr, self.hoods.n_score, self.hoods.nodes, change, sums)
            hit |= sums > self.total_tol
            sources = np.array(sorted(fresh), dtype=np.int64)
        else:
            sources = np.union1d(np.flatnonzero(change > self.tol), np.array(sorted(fresh), dtype=np.int64))
        for s in sources.tolist():
            hit[self.hoods.score_set(s)] = True
        for p in evidence:
            hit[p] = False
            self.gains[p] = -np.inf
        cands = np.flatnonzero(hit)
        if len(cands):
            self.gains[cands] = _sweep(self.belief, self.hoods, cands, LOCAL_TOL, 100, self.workers,
                                       self.kind)
            if self.form == "printed":
                self.gains[cands] = as_printed(self.belief, self.hoods, cands, self.gains[cands])
        self._marginals = new.copy()
        self._observed = set(evidence)
        self.recomputed = len(cands)
        return cands
