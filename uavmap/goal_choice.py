"""Budget-aware goal choice: a tour of observations for the whole remaining budget, chosen for gain.

The paper's goal choice takes the n plots of highest expected gain, wherever they are, and a planner
then tours them; the next episode's goals lie elsewhere, so the UAV crosses the field again and again
(16 m of flight per observation under the hover cost model, against a lattice's 9 m). Here goals
are chosen *with* their cost, for the whole budget that is left:

1. **Value of a plot.** ``value(i) = sum_j rho(i, j) u_j``: the uncertainty ``u_j = 1 - max_k
   P(x_j | x_A)`` that observing ``i`` is expected to remove around it, ``rho(i, j)`` being the
   share of ``j``'s uncertainty an observation of ``i`` removes in the prior model
   (:func:`influence_kernel`: four LBP runs, measured per offset, anisotropic on M2). Any other
   value per plot (Eq. 4's gain, the expected gain) can be given instead; it is then spread by the
   :func:`discount_kernel` (what an observation takes of its neighbours' gain).
2. **Spread by hallucination.** Once ``i`` is chosen its observation is taken as made:
   ``u_j <- u_j (1 - rho(i, j))`` near ``i``, so plots near a chosen goal lose value (goals spread out
   like a lattice where the belief is uniform, and crowd where it is uncertain).
3. **Orienteering by insertion.** Starting from the tour ``position -> home``, repeatedly insert the
   plot of highest value per metre of detour (its cheapest insertion into the tour plus its
   observation), while the whole tour, observations and the way home still fit the budget; a 2-opt
   pass then shortens the tour and insertion resumes in the metres it freed.

On large fields the work per insertion must not grow with the field: :func:`plan_tour` builds the
tour over at most :func:`candidate_count` candidates (bounded by the observations the budget affords,
never fewer than :data:`CANDIDATE_FLOOR`, so the paper's field cuts nothing and its tours are the
reference path's, bit for bit), with a candidate-to-tour-node distance table and compiled steps.

The strategy (:class:`uavmap.mission.strategies.BudgetTourStrategy`) flies the first goals of this tour and
plans again with the new observations: a receding horizon over the whole budget.

Examples
--------
>>> from uavmap.belief import Belief
>>> from uavmap.mrf import m1
>>> mrf = m1()
>>> u = 1.0 - Belief(mrf).marginals.max(axis=1)
>>> values = Uncertainty(u, influence_kernel(mrf).matrix())
>>> tour = plan_tour(mrf.field, values, None, (1.5, 1.5), (1.5, 1.5), 1000.0, 20.0)
>>> 25 <= len(tour.plots) and tour.cost_m <= 1000.0
True
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from uavmap.field import Field
from uavmap.kernels import njit
from uavmap.movement import MovementLike, as_movement

KERNEL_REACH = 5
"""Offsets (in plots, per axis) the influence kernel is measured over."""

KERNEL_FLOOR = 0.01
"""Influence below this is dropped from the kernel."""

DISCOUNT_REACH = 6
"""Offsets (in plots, per axis) the discount kernel is measured over."""

DISCOUNT_FLOOR = 0.02
"""Discounts below this are dropped."""


@dataclass(frozen=True)
class Kernel:
    """``rho`` as a sparse ``(N, N)`` matrix: row ``i`` = shares of uncertainty observing ``i`` removes.

    Parameters
    ----------
    rows, cols, vals : numpy.ndarray
        Coordinate form; ``rho[rows[t], cols[t]] = vals[t]``.
    n : int
        Number of plots.
    """

    rows: np.ndarray
    cols: np.ndarray
    vals: np.ndarray
    n: int

    def matrix(self) -> Any:
        """The kernel as a SciPy CSR matrix."""
        from scipy.sparse import csr_matrix

        return csr_matrix((self.vals, (self.rows, self.cols)), shape=(self.n, self.n))


_INFLUENCES: dict[tuple[Any, ...], Kernel | StencilKernel] = {}


def influence_kernel(mrf: Any, reach: int = KERNEL_REACH) -> Kernel | StencilKernel:
    """:func:`measure_influence`, kept per model for the life of the process (a pure function of the
    model: the cache never changes an answer)."""
    key = _model_key(mrf, reach) + (mrf.unary.tobytes(),)
    if key not in _INFLUENCES:
        _INFLUENCES[key] = measure_influence(mrf, reach)
    return _INFLUENCES[key]


def measure_influence(mrf: Any, reach: int = KERNEL_REACH) -> Kernel | StencilKernel:
    """Measure ``rho(offset)``: the share of a plot's prior uncertainty an observation removes.

    The centre plot of the field is observed in each class in turn (weighted by its prior marginal)
    in a copy of the prior belief; ``rho`` at offset ``(dc, dr)`` is ``1 - E_k[u_j | x_c = k] / u_j``
    for the plot ``j`` at that offset. The kernel is then laid on every plot of the field.

    Parameters
    ----------
    mrf : PairwiseMRF
        A model on a field.
    reach : int
        Largest offset per axis, plots.
    """
    from uavmap.belief import Belief

    field: Field = mrf.field
    c = _centre(field)
    prior = Belief(mrf)
    u0 = 1.0 - prior.marginals.max(axis=1)
    after = _expected_after(prior, c, lambda b: 1.0 - b.marginals.max(axis=1))
    rho = np.where(u0 > 1e-12, 1.0 - after / np.maximum(u0, 1e-12), 0.0).clip(0.0, 1.0)
    rho[c] = 1.0
    return _lay(field, c, rho, reach, KERNEL_FLOOR)


def _expected_after(prior: Any, c: int, value: Callable[[Any], np.ndarray]) -> np.ndarray:
    """``E_k[value(belief | x_c = k)]`` over the prior marginal of plot ``c``: what a per-plot
    quantity is expected to be once ``c`` has been observed (both kernels are measured this way)."""
    p = prior.marginals[c]
    after = np.zeros(prior.marginals.shape[0])
    for k in range(p.shape[0]):
        if p[k] > 0:
            after += p[k] * value(prior.copy().observe(c, k))
    return after


_DISCOUNTS: dict[tuple[Any, ...], Kernel | StencilKernel] = {}


def _model_key(mrf: Any, reach: int) -> tuple[Any, ...]:
    import hashlib

    h = hashlib.sha256()
    for a in (mrf.edges, mrf.pairwise):
        h.update(np.ascontiguousarray(a).tobytes())
    return (mrf.field.fingerprint(), h.hexdigest(), reach)


def discount_kernel(mrf: Any, reach: int = DISCOUNT_REACH) -> Kernel | StencilKernel:
    """:func:`measure_discount`, kept per model and field for the life of the process (it is a pure
    function of the pairwise potentials, so the cache never changes an answer)."""
    key = _model_key(mrf, reach)
    if key not in _DISCOUNTS:
        _DISCOUNTS[key] = measure_discount(mrf, reach)
    return _DISCOUNTS[key]


def measure_discount(mrf: Any, reach: int = DISCOUNT_REACH) -> Kernel | StencilKernel:
    """Measure how much an observation lowers the expected gain of the plots around it.

    On the model's pairwise part with flat unary potentials (so the kernel depends only on the spatial
    coupling: a model whose prior favours a class, like M3, still spreads its goals by its patch
    size), the centre plot is observed in each class in turn; ``D(offset) = 1 - E_k[gain(j) | x_c = k]
    / gain(j)`` for the plot ``j`` at that offset. On M1 an observation takes 49 % of a neighbour's
    gain and 18 % at three plots; on M2 67 % along the tillage and 42 % across.

    Parameters
    ----------
    mrf : PairwiseMRF
        A model on a field.
    reach : int
        Largest offset per axis, plots.
    """
    from uavmap.belief import Belief
    from uavmap.gains import expected_gains
    from uavmap.mrf import PairwiseMRF

    field: Field = mrf.field
    flat = PairwiseMRF(np.ones_like(mrf.unary), mrf.edges, mrf.pairwise, field, mrf.name)
    c = _centre(field)
    near = np.flatnonzero((np.abs(field.cols - field.cols[c]) <= reach)
                          & (np.abs(field.rows - field.rows[c]) <= reach))
    prior = Belief(flat)
    g0 = expected_gains(prior, plots=near)
    after = _expected_after(prior, c, lambda b: np.nan_to_num(
        expected_gains(b, plots=near), nan=0.0, neginf=0.0, posinf=0.0))
    share = np.zeros(field.n_plots)
    ok = g0[near] > 1e-9
    share[near[ok]] = (1.0 - after[near[ok]] / g0[near[ok]]).clip(0.0, 1.0)
    share[c] = 1.0
    return _lay(field, c, share, reach, DISCOUNT_FLOOR)


def _centre(field: Field) -> int:
    cc = np.array([np.median(field.cols), np.median(field.rows)])
    return int(np.argmin(np.abs(field.cols - cc[0]) + np.abs(field.rows - cc[1])))


def _lay(field: Field, c: int, share: np.ndarray, reach: int, floor: float) -> Kernel | StencilKernel:
    """Lay the per-offset values ``share`` measured around plot ``c`` on every plot of the field.

    On a field of more than :data:`STENCIL_MIN_PLOTS` plots numbered row by row, the kernel stays one
    share per offset (:class:`StencilKernel`), never laid out as an ``(N, N)`` matrix.
    """
    dcol = field.cols - field.cols[c]
    drow = field.rows - field.rows[c]
    keep = (np.abs(dcol) <= reach) & (np.abs(drow) <= reach) & (share >= floor)
    lookup = field.to_grid(np.arange(field.n_plots), fill=-1).astype(np.int64)
    if field.n_plots > STENCIL_MIN_PLOTS and _row_major(field):
        return StencilKernel(field, dcol[keep].astype(np.int64), drow[keep].astype(np.int64),
                             share[keep].astype(np.float64))
    rows, cols, vals = _lay_offsets(field.cols.astype(np.int64), field.rows.astype(np.int64), lookup,
                                    dcol[keep].astype(np.int64), drow[keep].astype(np.int64),
                                    share[keep].astype(np.float64))
    return Kernel(rows, cols, vals, field.n_plots)


@njit(cache=True)
def _lay_offsets(pc: np.ndarray, pr: np.ndarray, lookup: np.ndarray, dcs: np.ndarray, drs: np.ndarray,
                 shares: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every (plot, plot at an offset, share) triple, offset by offset, plots in index order."""
    height, width = lookup.shape
    total = 0
    for k in range(dcs.shape[0]):
        for i in range(pc.shape[0]):
            tc, tr = pc[i] + dcs[k], pr[i] + drs[k]
            if 0 <= tc < width and 0 <= tr < height and lookup[tr, tc] >= 0:
                total += 1
    rows = np.empty(total, np.int64)
    cols = np.empty(total, np.int64)
    vals = np.empty(total, np.float64)
    n = 0
    for k in range(dcs.shape[0]):
        for i in range(pc.shape[0]):
            tc, tr = pc[i] + dcs[k], pr[i] + drs[k]
            if 0 <= tc < width and 0 <= tr < height and lookup[tr, tc] >= 0:
                rows[n] = i
                cols[n] = lookup[tr, tc]
                vals[n] = shares[k]
                n += 1
    return rows, cols, vals


STENCIL_MIN_PLOTS = 250_000
"""Fields of more than this many plots keep the influence and discount kernels as stencils (one share
per offset, :class:`Stencil`): laid as a matrix on a million plots, the 121 offsets of the influence
kernel are 121 million stored entries, 1.5 GB in CSR, its transpose as much again and 2.9 GB more
while they are built. Smaller fields keep the CSR matrices (the same numbers, bit for bit)."""


def _row_major(field: Field) -> bool:
    """Whether the plots are numbered row by row, left to right (then ascending plot index in a row of
    the kernel is ascending ``(row offset, column offset)``, the order the stencil sums in)."""
    key = field.rows.astype(np.int64) * (field.width + 1) + field.cols.astype(np.int64)
    return bool(np.all(key[1:] > key[:-1]))


class StencilKernel:
    """A kernel measured per offset and laid on every plot, stored as the offsets (see :class:`Stencil`).

    Parameters
    ----------
    field : Field
        The plots (numbered row by row).
    dcs, drs : numpy.ndarray
        Column and row offsets, in ascending ``(row, column)`` order.
    vals : numpy.ndarray
        The share at each offset.
    """

    def __init__(self, field: Field, dcs: np.ndarray, drs: np.ndarray, vals: np.ndarray) -> None:
        self.n = field.n_plots
        self._stencil = Stencil(field, dcs, drs, vals)

    def matrix(self) -> Stencil:
        """The kernel as a :class:`Stencil` (the same object on every call, so its product memo is shared)."""
        return self._stencil


class Stencil:
    """A kernel laid on every plot, one share per offset, used as the ``(N, N)`` CSR matrix it stands for.

    Row ``i`` holds ``vals[k]`` at the plot ``offsets[k]`` away from ``i`` (when that cell is a plot),
    in ascending plot order: the CSR matrix's entries in its order, so ``stencil @ u``, :meth:`row`
    and the transposed stencil's updates give that matrix's numbers bit for bit (the tests check it).
    Memory is ``O(N)`` (the field's lookup grid), whatever the kernel's reach.

    ``stencil @ u`` remembers its last ``u`` and product: the next product recomputes only the rows
    within reach of the entries of ``u`` that changed (each row summed alone, in the same order), so a
    belief that moved around a few observations costs what moved, not a pass over the field.
    """

    def __init__(self, field: Field, dcs: np.ndarray, drs: np.ndarray, vals: np.ndarray,
                 lookup: np.ndarray | None = None) -> None:
        self.dcs = np.ascontiguousarray(dcs, dtype=np.int64)
        self.drs = np.ascontiguousarray(drs, dtype=np.int64)
        self.vals = np.ascontiguousarray(vals, dtype=np.float64)
        self.field = field
        self.lookup = (field.to_grid(np.arange(field.n_plots), fill=-1).astype(np.int64)
                       if lookup is None else lookup)
        self.pc = field.cols.astype(np.int64)
        self.pr = field.rows.astype(np.int64)
        self.shape = (field.n_plots, field.n_plots)
        self._t: Stencil | None = None
        self._memo: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def T(self) -> Stencil:
        """The transposed kernel (offsets negated, in the order that keeps rows ascending)."""
        if self._t is None:
            self._t = Stencil(self.field, -self.dcs[::-1], -self.drs[::-1], self.vals[::-1], self.lookup)
            self._t._t = self
        return self._t

    def tocsr(self) -> Stencil:
        """Itself (what ``matrix.T.tocsr()`` gives a CSR caller)."""
        return self

    def row(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        """Column indices and values of row ``i`` (ascending columns)."""
        return _stencil_row(self.lookup, self.pc, self.pr, self.dcs, self.drs, self.vals, int(i))

    def __matmul__(self, u: np.ndarray) -> np.ndarray:
        u = np.asarray(u, dtype=np.float64)
        n = self.shape[0]
        if self._memo is not None and self._memo[0].shape == u.shape:
            last, raw = self._memo
            changed = np.flatnonzero(last != u)
            if len(changed) <= n // 8:
                t = self.T
                rows = _stencil_reach(t.lookup, t.pc, t.pr, t.dcs, t.drs, changed)
                _stencil_rows(self.lookup, self.pc, self.pr, self.dcs, self.drs, self.vals, u, rows, raw)
                last[changed] = u[changed]
                return raw.copy()
        raw = np.zeros(n)
        _stencil_rows(self.lookup, self.pc, self.pr, self.dcs, self.drs, self.vals, u,
                      np.arange(n, dtype=np.int64), raw)
        self._memo = (u.copy(), raw)
        return raw.copy()


@njit(cache=True, nogil=True)
def _stencil_row(lookup: np.ndarray, pc: np.ndarray, pr: np.ndarray, dcs: np.ndarray, drs: np.ndarray,
                 vals: np.ndarray, i: int) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """Row ``i`` of a stencil: the plots at its offsets and their shares."""
    h, w = lookup.shape
    idx = np.empty(dcs.shape[0], np.int64)
    val = np.empty(dcs.shape[0], np.float64)
    n = 0
    for k in range(dcs.shape[0]):
        c, r = pc[i] + dcs[k], pr[i] + drs[k]
        if 0 <= c < w and 0 <= r < h and lookup[r, c] >= 0:
            idx[n] = lookup[r, c]
            val[n] = vals[k]
            n += 1
    return idx[:n], val[:n]


@njit(cache=True, nogil=True)
def _stencil_rows(lookup: np.ndarray, pc: np.ndarray, pr: np.ndarray, dcs: np.ndarray, drs: np.ndarray,
                  vals: np.ndarray, u: np.ndarray, rows: np.ndarray,
                  out: np.ndarray) -> None:  # pragma: no cover - compiled
    """``out[i] = sum_k vals[k] u[plot at offset k from i]`` for ``i`` in ``rows`` (in offset order,
    from 0.0: CSR's ``matvec`` arithmetic)."""
    h, w = lookup.shape
    for t in range(rows.shape[0]):
        i = rows[t]
        acc = 0.0
        for k in range(dcs.shape[0]):
            c, r = pc[i] + dcs[k], pr[i] + drs[k]
            if 0 <= c < w and 0 <= r < h:
                j = lookup[r, c]
                if j >= 0:
                    acc += vals[k] * u[j]
        out[i] = acc


@njit(cache=True, nogil=True)
def _stencil_reach(lookup: np.ndarray, pc: np.ndarray, pr: np.ndarray, dcs: np.ndarray, drs: np.ndarray,
                   plots: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """The plots at an offset of ``plots`` (ascending, each once)."""
    h, w = lookup.shape
    mark = np.zeros(pc.shape[0], np.bool_)
    count = 0
    for t in range(plots.shape[0]):
        i = plots[t]
        for k in range(dcs.shape[0]):
            c, r = pc[i] + dcs[k], pr[i] + drs[k]
            if 0 <= c < w and 0 <= r < h:
                j = lookup[r, c]
                if j >= 0 and not mark[j]:
                    mark[j] = True
                    count += 1
    out = np.empty(count, np.int64)
    n = 0
    for j in range(pc.shape[0]):
        if mark[j]:
            out[n] = j
            n += 1
    return out


@njit(cache=True, nogil=True)
def _scatter_sub_stencil(raw: np.ndarray, v: np.ndarray, factor: np.ndarray, lookup: np.ndarray,
                         pc: np.ndarray, pr: np.ndarray, dcs: np.ndarray, drs: np.ndarray, vals: np.ndarray,
                         idx: np.ndarray, du: np.ndarray) -> None:  # pragma: no cover - compiled
    """:func:`_scatter_sub` with the transposed kernel as a stencil (the same updates, in the same order)."""
    h, w = lookup.shape
    hit = np.empty(len(idx) * dcs.shape[0], np.int64)  # the plots whose raw value moved, in order
    n = 0
    for t in range(len(idx)):
        k = idx[t]
        for s in range(dcs.shape[0]):
            c, r = pc[k] + dcs[s], pr[k] + drs[s]
            if 0 <= c < w and 0 <= r < h:
                j = lookup[r, c]
                if j >= 0:
                    raw[j] -= du[t] * vals[s]
                    hit[n] = j
                    n += 1
    for t in range(n):
        v[hit[t]] = raw[hit[t]] * factor[hit[t]]


@dataclass(frozen=True)
class Tour:
    """A planned tour: plots in flight order and its energy (observations and the way home included)."""

    plots: list[int]
    cost_m: float
    value: float


class Discounted:
    """Values that lose ``discount[i, j]`` of themselves once ``i`` is chosen (:func:`discount_kernel`)."""

    def __init__(self, values: np.ndarray, discount: Any) -> None:
        self.v = np.where(np.isfinite(values), np.maximum(values, 0.0), 0.0).astype(float)
        self.discount = discount

    def choose(self, i: int) -> None:
        """Take ``i``'s observation as made."""
        idx, val = _row(self.discount, i)
        self.v[idx] *= 1.0 - val
        self.v[i] = 0.0


DENSE_MAX = 3000
"""Fields of at most this many plots keep dense distance and kernel matrices (faster); larger ones
compute distances on demand and use sparse products."""


def _row(m: Any, i: int) -> tuple[np.ndarray, np.ndarray]:
    """Column indices and values of row ``i`` of a CSR matrix (without building a row matrix) or a
    :class:`Stencil`."""
    if isinstance(m, Stencil):
        return m.row(i)
    a, b = m.indptr[i], m.indptr[i + 1]
    return m.indices[a:b], m.data[a:b]


class Uncertainty:
    """Value = uncertainty removed, ``R @ u``; choosing ``i`` removes ``R[i, j]`` of each ``u_j``.

    Parameters
    ----------
    u : numpy.ndarray
        ``(N,)`` uncertainty ``1 - max_k P(x_j = k | x_A)`` (0 on observed plots).
    influence : scipy.sparse matrix
        :func:`influence_kernel` as a CSR matrix.
    discount : scipy.sparse matrix, optional
        :func:`discount_kernel`: the value is also multiplied by ``1 - discount[i, j]`` for every
        chosen ``i`` (spreads goals where the uncertainty update alone would let them crowd).
    influence_t : scipy.sparse matrix, optional
        ``influence.T`` as CSR (fields of more than :data:`DENSE_MAX` plots; built here when not
        given): a choice then updates only the values it changes, the plots within the kernel's
        reach of the uncertainties it lowered, instead of a product over the whole field.
    """

    def __init__(self, u: np.ndarray, influence: Any, discount: Any | None = None,
                 influence_t: Any | None = None) -> None:
        self.u = np.asarray(u, dtype=float).copy()
        self.R = influence
        small = influence.shape[0] <= DENSE_MAX
        self.small_t = _small_transpose(influence) if small else None
        self.Rt = None if small else (influence.T.tocsr() if influence_t is None else influence_t)
        self.D = discount
        self.raw = np.asarray(influence @ self.u, dtype=float)
        self.factor = np.ones(len(self.u))
        self.v = self.raw.copy()

    def choose(self, i: int) -> None:
        """Take ``i``'s observation as made."""
        idx, val = _row(self.R, i)
        du = self.u[idx] * val
        du[idx == i] = self.u[i]
        self.u[idx] -= du
        if self.small_t is not None:
            t = self.small_t
            self.raw -= du @ (t[idx] if isinstance(t, np.ndarray) else t[idx].toarray())
            if self.D is not None:
                didx, dval = _row(self.D, i)
                self.factor[didx] *= 1.0 - dval
            self.v[:] = self.raw * self.factor
        else:
            if self.D is not None:
                didx, dval = _row(self.D, i)
                self.factor[didx] *= 1.0 - dval
                self.v[didx] = self.raw[didx] * self.factor[didx]
            rt: Any = self.Rt
            if isinstance(rt, Stencil):
                _scatter_sub_stencil(self.raw, self.v, self.factor, rt.lookup, rt.pc, rt.pr, rt.dcs, rt.drs,
                                     rt.vals, idx, du)
            else:
                _scatter_sub(self.raw, self.v, self.factor, rt.indptr, rt.indices, rt.data, idx, du)
        self.v[i] = 0.0


def _small_transpose(m: Any) -> Any:
    """``m.T``, whose rows ``idx`` a choice gathers dense: the CSR transpose (``t[idx].toarray()`` holds
    the numbers ``m.toarray().T[idx]`` holds, so the product is the same), or that dense array when
    ``m`` stores duplicates (summed as ``toarray`` sums them).

    A dense ``(N, N)`` transpose took 0.5-1 s to build on 2,500 plots (50 MB written) for a tour
    that reads a few hundred of its rows.
    """
    t = m.T.tocsr()
    if m.has_canonical_format and t.has_canonical_format:
        return t
    return np.ascontiguousarray(m.toarray().T)


@njit(cache=True, nogil=True)
def _scatter_sub(raw: np.ndarray, v: np.ndarray, factor: np.ndarray, indptr: np.ndarray, indices: np.ndarray,
                 data: np.ndarray, idx: np.ndarray, du: np.ndarray) -> None:  # pragma: no cover - compiled
    """``raw -= Rt[idx].T @ du`` over the stored entries only, and ``v = raw * factor`` where it changed."""
    for t in range(len(idx)):
        k = idx[t]
        for s in range(indptr[k], indptr[k + 1]):
            raw[indices[s]] -= du[t] * data[s]
    for t in range(len(idx)):
        k = idx[t]
        for s in range(indptr[k], indptr[k + 1]):
            j = indices[s]
            v[j] = raw[j] * factor[j]


def plan_tour(field: Field, values: Any, discount: Any, start_xy: tuple[float, float],
              home_xy: tuple[float, float], budget_m: float, obs_cost_m: float,
              movement: MovementLike = "direct",
              exclude: set[int] | None = None, max_goals: int | None = None, min_value: float = 1e-4,
              two_opt: bool = True, travel_weight: float = 1.0, local: bool = True,
              max_candidates: int | None = None, keep_edges: int | None = None) -> Tour:
    """Choose and order observations for the whole budget (see the module doc).

    Parameters
    ----------
    field : Field
        The plots.
    values : numpy.ndarray or Uncertainty
        ``(N,)`` value of observing each plot now (expected gains; ``-inf``/NaN never chosen), or a
        value model with ``v`` and ``choose(i)``.
    discount : scipy.sparse matrix
        ``(N, N)``: once ``i`` is chosen, ``values[j] *= 1 - discount[i, j]`` (:func:`discount_kernel`);
        unused with a value model.
    start_xy, home_xy : tuple of float
        Where the tour starts and where it must end.
    budget_m : float
        Energy left, the way home included; ``inf`` is allowed (``max_goals`` then bounds the tour).
    obs_cost_m : float
        Energy per observation.
    movement : str
        ``direct`` or ``grid``.
    exclude : set of int, optional
        Plots never chosen (observed ones, typically).
    max_goals : int, optional
        At most this many plots.
    min_value : float
        Plots worth less than this are never chosen.
    two_opt : bool
        Shorten the tour with 2-opt and insert again into the metres freed.
    travel_weight : float
        Weight of the detour against the observation in the ratio ``value / (observation + w
        detour)``: above 1 favours cheap plots (more observations per metre).
    local : bool
        Build the tour over a bounded candidate set with cached distances and compiled insertion
        steps (:func:`_plan_tour_local`, the default); ``False``: the reference path over every plot
        and every edge. With every plot a candidate (fields of up to :data:`CANDIDATE_FLOOR` plots)
        both give the same tour, bit for bit.
    max_candidates : int, optional
        Candidates of the local path (default :func:`candidate_count`).
    keep_edges : int, optional
        Insertion edges each candidate of the local path keeps (default :data:`KEEP_EDGES` when the
        candidates were cut, else 0: every broken best edge refreshed over the whole tour).
    """
    if local and as_movement(field, movement).calm:  # the compiled path assumes symmetric legs
        return _plan_tour_local(field, values, discount, start_xy, home_xy, budget_m, obs_cost_m, movement,
                                exclude, max_goals, min_value, two_opt, travel_weight, max_candidates,
                                keep_edges)
    return _plan_tour_exact(field, values, discount, start_xy, home_xy, budget_m, obs_cost_m, movement,
                            exclude, max_goals, min_value, two_opt, travel_weight)


def _plan_tour_exact(field: Field, values: Any, discount: Any, start_xy: tuple[float, float],
                     home_xy: tuple[float, float], budget_m: float, obs_cost_m: float, movement: MovementLike,
                     exclude: set[int] | None, max_goals: int | None, min_value: float, two_opt: bool,
                     travel_weight: float) -> Tour:
    """:func:`plan_tour` over every plot, every insertion over every edge: the reference the local path
    is checked against (its work per insertion grows with the field)."""
    n = field.n_plots
    between = as_movement(field, movement).between
    calm = as_movement(field, movement).calm  # symmetric legs: the sums of before, to the last bit
    model = values if isinstance(values, (Discounted, Uncertainty)) else Discounted(values, discount)
    v = model.v
    base = v.copy()
    cand = v > min_value
    if exclude:
        cand[list(exclude)] = False
    xy = field.centers
    start = np.asarray(start_xy, dtype=float)
    home = np.asarray(home_xy, dtype=float)
    cap = n if max_goals is None else max_goals
    # the tour is a list of node ids: plots 0..n-1, start n, home n+1
    pos = np.vstack([xy, start[None], home[None]])
    dense = between(pos[:, None, :], pos[None]) if n + 2 <= DENSE_MAX else None

    def dist(rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """Distances between node sets (``len(rows) x len(cols)``)."""
        if dense is not None:
            return dense[np.ix_(rows, cols)]
        return between(pos[rows][:, None, :], pos[cols][None])

    def legs_of(fr: np.ndarray, to: np.ndarray) -> np.ndarray:
        """Length of each edge ``fr[k] -> to[k]``."""
        return dense[fr, to] if dense is not None else between(pos[fr], pos[to])

    tour = [n, n + 1]
    state = {"legs": float(between(start, home)), "chosen": 0}
    best_extra = np.full(n, np.inf)
    best_from = np.full(n, -1, dtype=np.int64)
    plots_all = np.arange(n)

    def refresh(which: np.ndarray) -> None:
        """Best insertion of the plots ``which`` over every edge of the tour."""
        if len(which) == 0:
            return
        fr, to = np.array(tour[:-1]), np.array(tour[1:])
        into = dist(which, fr) if calm else dist(fr, which).T
        det = into + dist(which, to) - legs_of(fr, to)[None]  # fr -> w -> to
        e = det.argmin(axis=1)
        best_extra[which] = det[np.arange(len(which)), e]
        best_from[which] = fr[e]

    def offer(a: int, b: int) -> None:
        """Candidates may now insert on the new edge ``a -> b``."""
        ab = np.array([a, b])
        if calm:
            d_in = dense[:n, a] if dense is not None else dist(plots_all, ab[:1])[:, 0]
        else:
            d_in = dense[a, :n] if dense is not None else dist(ab[:1], plots_all)[0]
        d_out = dense[:n, b] if dense is not None else dist(plots_all, ab[1:])[:, 0]
        det = d_in + d_out - float(legs_of(ab[:1], ab[1:])[0])
        better = det < best_extra
        best_extra[better] = det[better]
        best_from[better] = a

    def insert_all() -> None:
        while state["chosen"] < cap:
            spare = budget_m - state["legs"] - obs_cost_m * (state["chosen"] + 1)
            ok = cand & (best_extra <= spare + 1e-6)
            if not ok.any():
                break
            ratio = np.where(ok, v / np.maximum(travel_weight * best_extra + obs_cost_m, 1e-9), -np.inf)
            i = int(np.argmax(ratio))
            a = int(best_from[i])
            k = tour.index(a)
            b = tour[k + 1]
            tour.insert(k + 1, i)
            state["legs"] += float(best_extra[i])
            state["chosen"] += 1
            cand[i] = False
            model.choose(i)
            stale = np.flatnonzero(cand & (best_from == a))
            best_extra[stale] = np.inf
            offer(a, i)
            offer(i, b)
            refresh(stale)
            cand[v <= min_value] = False

    refresh(np.arange(n))
    insert_all()
    if two_opt and state["chosen"] > 2:
        nodes = np.array(tour)
        before = list(tour), state["legs"]
        tour[:] = [tour[k] for k in _two_opt(dist(nodes, nodes))]
        pts = pos[np.array(tour)]
        state["legs"] = float(between(pts[:-1], pts[1:]).sum())
        if not calm and state["legs"] > before[1]:  # 2-opt reverses legs: in a wind that may cost more
            tour[:], state["legs"] = before
        refresh(np.flatnonzero(cand))
        insert_all()
    plots = tour[1:-1]
    return Tour(plots, state["legs"] + obs_cost_m * len(plots), float(base[plots].sum()) if plots else 0.0)



CANDIDATE_FLOOR = DENSE_MAX
"""The local tour keeps at least this many candidates, so it bounds nothing on fields of up to
:data:`DENSE_MAX` plots (the paper's field keeps its exact tours)."""

CANDIDATE_FACTOR = 4
"""Candidates per observation the budget affords (the budget over the observation cost)."""

KEEP_EDGES = 8
"""Cheapest insertion edges each candidate keeps when candidates were cut (see :func:`_plan_tour_local`)."""

NEAR_SHARE = 0.25
"""Share of the candidates taken as the plots nearest the tour's start (the goals flown next)."""


def candidate_count(n_eligible: int, budget_m: float, obs_cost_m: float, max_goals: int | None) -> int:
    """How many plots the local tour considers: ``CANDIDATE_FACTOR`` per affordable observation, at
    least :data:`CANDIDATE_FLOOR`, at most the eligible plots."""
    affordable = float("inf") if obs_cost_m <= 0 else budget_m / obs_cost_m
    if max_goals is not None:
        affordable = min(affordable, float(max_goals))
    want = CANDIDATE_FACTOR * affordable
    return int(min(n_eligible, max(CANDIDATE_FLOOR, want if math.isfinite(want) else n_eligible)))


_SPREAD: dict[str, np.ndarray] = {}
_SPREAD_LAST: list[Any] = []


def spread_rank(field: Field) -> np.ndarray:
    """A rank per plot that visits the field coarse to fine (bit-reversed Morton code of column and row).

    Used to break ties between equal values when candidates are cut: the first ``k`` plots of this
    order are spread evenly over the field at any ``k``, never the first rows.
    """
    if _SPREAD_LAST and _SPREAD_LAST[0] is field:
        return _SPREAD_LAST[1]
    key = field.fingerprint()
    if key not in _SPREAD:
        c = field.cols.astype(np.uint64)
        r = field.rows.astype(np.uint64)
        code = np.zeros(field.n_plots, dtype=np.uint64)
        for bit in range(16):
            code |= ((c >> np.uint64(bit)) & np.uint64(1)) << np.uint64(2 * bit)
            code |= ((r >> np.uint64(bit)) & np.uint64(1)) << np.uint64(2 * bit + 1)
        rev = np.zeros(field.n_plots, dtype=np.uint64)
        for bit in range(32):
            rev |= ((code >> np.uint64(bit)) & np.uint64(1)) << np.uint64(31 - bit)
        _SPREAD[key] = np.argsort(np.argsort(rev, kind="stable"), kind="stable")
    _SPREAD_LAST[:] = [field, _SPREAD[key]]  # the field asked last: no fingerprint at every decision
    return _SPREAD[key]


def choose_candidates(field: Field, v: np.ndarray, eligible: np.ndarray, start_xy: tuple[float, float],
                      between: Any, m: int) -> np.ndarray:
    """At most ``m`` eligible plots, ascending: the nearest to the start, then the most valuable.

    ``NEAR_SHARE`` of them are the eligible plots nearest ``start_xy`` (where the next goals are);
    the rest the highest values, equal values (to 1e-6 of the largest) taken in :func:`spread_rank`
    order.
    """
    idx = np.flatnonzero(eligible)
    if len(idx) <= m:
        return idx
    d = between(field.centers[idx], np.asarray(start_xy, dtype=float)[None])
    k = int(NEAR_SHARE * m)
    pick = _first_smallest(d, k)  # the first k of a stable argsort, as a set
    left = np.ones(len(idx), dtype=bool)
    left[pick] = False
    near, rest = idx[pick], idx[left]
    top = float(v[rest].max()) if len(rest) else 0.0
    q = np.floor(v[rest] / max(top * 1e-6, 1e-300))
    best = _first_smallest(-q, m - k, spread_rank(field)[rest])  # the first m - k of the lexsort
    return np.sort(np.concatenate([near, rest[best]]))


def _first_smallest(key: np.ndarray, k: int, tie: np.ndarray | None = None) -> np.ndarray:
    """Positions of the ``k`` smallest ``key``, equal keys taken by smallest ``tie`` (default: position),
    in no particular order: the set ``np.lexsort((tie, key))[:k]`` holds (``tie`` distinct), found by
    partitioning instead of sorting the whole array (a million plots at every decision)."""
    n = len(key)
    if k <= 0:
        return np.zeros(0, dtype=np.int64)
    if k >= n:
        return np.arange(n, dtype=np.int64)
    thr = np.partition(key, k - 1)[k - 1]
    below = np.flatnonzero(key < thr)
    equal = np.flatnonzero(key == thr)
    need = k - len(below)
    if tie is not None and need < len(equal):
        equal = equal[np.argpartition(tie[equal], need - 1)[:need]]
    return np.concatenate([below, equal[:need]]).astype(np.int64)


def _plan_tour_local(field: Field, values: Any, discount: Any, start_xy: tuple[float, float],
                     home_xy: tuple[float, float], budget_m: float, obs_cost_m: float, movement: MovementLike,
                     exclude: set[int] | None, max_goals: int | None, min_value: float, two_opt: bool,
                     travel_weight: float, max_candidates: int | None, keep_edges: int | None) -> Tour:
    """:func:`plan_tour` over a bounded candidate set: work per insertion that does not grow with the field.

    The same insertion rule as the all-plots path (same ratio, same first-in-tour-order ties), on
    ``m`` candidates (:func:`choose_candidates`); distances from every candidate to every tour node
    are computed once, when the node joins the tour, into an ``(m, goals + 2)`` table, and the
    best-insertion refresh and the offer of new edges run compiled over that table. Memory is
    ``O(m x goals)``, never ``O(N^2)``.

    With ``keep_edges = K > 0`` (default when candidates were cut) each candidate also keeps its ``K``
    cheapest insertion edges: when an insertion breaks its best edge, the next one still in the tour
    is its best (exact: an edge left out of the list costs at least every edge kept), and only a
    candidate whose ``K`` edges are all broken is refreshed over the whole tour. Equal detours may
    then resolve to another edge than the all-plots path's first in tour order.
    """
    n = field.n_plots
    between = as_movement(field, movement).between
    grid = as_movement(field, movement).grid
    model = values if isinstance(values, (Discounted, Uncertainty)) else Discounted(values, discount)
    v = model.v
    base = v.copy()
    eligible = v > min_value
    if exclude:
        eligible[list(exclude)] = False
    cap = n if max_goals is None else max_goals
    m = max_candidates if max_candidates is not None else candidate_count(int(eligible.sum()), budget_m,
                                                                           obs_cost_m, max_goals)
    cidx = choose_candidates(field, v, eligible, start_xy, between, max(1, m))
    mc = len(cidx)
    keep = (KEEP_EDGES if mc < int(eligible.sum()) else 0) if keep_edges is None else int(keep_edges)
    topd = np.full((mc, max(keep, 1)), np.inf)
    topf = np.full((mc, max(keep, 1)), -1, dtype=np.int64)
    topt = np.full((mc, max(keep, 1)), -1, dtype=np.int64)
    nxt = np.full(n + 2, -1, dtype=np.int64)
    cand = np.ones(mc, dtype=bool)
    pos = np.vstack([field.centers, np.asarray(start_xy, dtype=float)[None],
                     np.asarray(home_xy, dtype=float)[None]])
    cpos = pos[cidx]
    most = min(mc, cap, int(budget_m // obs_cost_m) + 1 if obs_cost_m > 0 and math.isfinite(budget_m) else mc)
    table = np.empty((mc, most + 2), order="F")  # a column per tour node, written once
    slot = np.full(n + 2, -1, dtype=np.int64)
    joined = [0]

    def join(node: int) -> None:
        """Distances from every candidate to a node joining the tour (its column of the table)."""
        slot[node] = joined[0]
        _column(table, joined[0], cpos, float(pos[node, 0]), float(pos[node, 1]), grid)
        joined[0] += 1

    tour = [n, n + 1]
    join(n)
    join(n + 1)
    state = {"legs": float(between(pos[n], pos[n + 1])), "chosen": 0}
    best_extra = np.full(mc, np.inf)
    best_from = np.full(mc, -1, dtype=np.int64)

    def refresh(rows: np.ndarray) -> None:
        """Best insertion of the candidates ``rows`` over every edge of the tour."""
        if len(rows) == 0:
            return
        nodes = np.array(tour)
        legs = between(pos[nodes[:-1]], pos[nodes[1:]])
        if keep:
            _keep_edges(table, rows, slot[nodes[:-1]], slot[nodes[1:]], nodes[:-1], nodes[1:], legs, topd,
                        topf, topt, best_extra, best_from)
        else:
            _best_edges(table, rows, slot[nodes[:-1]], slot[nodes[1:]], nodes[:-1], legs, best_extra,
                        best_from)

    def insert_all() -> None:
        while state["chosen"] < cap:
            spare = budget_m - state["legs"] - obs_cost_m * (state["chosen"] + 1)
            r = _pick(v, cidx, cand, best_extra, spare + 1e-6, travel_weight, obs_cost_m)
            if r < 0:
                break
            i = int(cidx[r])
            a = int(best_from[r])
            k = tour.index(a)
            b = tour[k + 1]
            tour.insert(k + 1, i)
            state["legs"] += float(best_extra[r])
            state["chosen"] += 1
            cand[r] = False
            model.choose(i)
            join(i)
            stale = _rows_from(cand, best_from, a)
            nxt[a], nxt[i] = i, b
            if keep:
                stale = stale[_next_kept(stale, nxt, topd, topf, topt, best_extra, best_from)]
            else:
                best_extra[stale] = np.inf
            legs = between(pos[[a, i]], pos[[i, b]])
            for x, y, leg in ((a, i, float(legs[0])), (i, b, float(legs[1]))):
                if keep:
                    _offer_kept(table, int(slot[x]), int(slot[y]), leg, x, y, topd, topf, topt, best_extra,
                                best_from)
                else:
                    _offer(table, int(slot[x]), int(slot[y]), leg, x, best_extra, best_from)
            refresh(stale)
            _prune(v, cidx, cand, min_value)

    nxt[n] = n + 1
    refresh(np.arange(mc))
    insert_all()
    if two_opt and state["chosen"] > 2:
        nodes = np.array(tour)
        pts = pos[nodes]
        tour[:] = [tour[k] for k in _two_opt_kernel(between(pts[:, None, :], pts[None]), 4)]
        nxt[np.array(tour[:-1])] = tour[1:]
        pts = pos[np.array(tour)]
        state["legs"] = float(between(pts[:-1], pts[1:]).sum())
        refresh(np.flatnonzero(cand))
        insert_all()
    plots = tour[1:-1]
    return Tour(plots, state["legs"] + obs_cost_m * len(plots), float(base[plots].sum()) if plots else 0.0)


@njit(cache=True, nogil=True)
def _pick(v: np.ndarray, cidx: np.ndarray, cand: np.ndarray, best_extra: np.ndarray, spare: float,
          weight: float, obs: float) -> int:  # pragma: no cover - compiled
    """The candidate row of highest ``value / max(weight detour + obs, 1e-9)`` whose detour fits
    ``spare`` (the first on ties), or -1."""
    r = -1
    best = -np.inf
    for t in range(len(cidx)):
        if cand[t] and best_extra[t] <= spare:
            x = v[cidx[t]] / max(weight * best_extra[t] + obs, 1e-9)
            if r < 0 or x > best:
                best = x
                r = t
    return r


@njit(cache=True, nogil=True)
def _rows_from(cand: np.ndarray, best_from: np.ndarray, a: int) -> np.ndarray:  # pragma: no cover
    """Candidate rows whose best insertion edge starts at node ``a``."""
    out = np.empty(len(cand), dtype=np.int64)
    n = 0
    for t in range(len(cand)):
        if cand[t] and best_from[t] == a:
            out[n] = t
            n += 1
    return out[:n]


@njit(cache=True, nogil=True)
def _prune(v: np.ndarray, cidx: np.ndarray, cand: np.ndarray, min_value: float) -> None:  # pragma: no cover
    """Candidates worth at most ``min_value`` now are dropped."""
    for t in range(len(cidx)):
        if v[cidx[t]] <= min_value:
            cand[t] = False


@njit(cache=True, nogil=True)
def _best_edges(table: np.ndarray, rows: np.ndarray, fr: np.ndarray, to: np.ndarray, fr_nodes: np.ndarray,
                legs: np.ndarray, best_extra: np.ndarray, best_from: np.ndarray) -> None:  # pragma: no cover
    """For each candidate row, its cheapest insertion over the edges ``fr[e] -> to[e]`` (first on ties)."""
    for t in range(len(rows)):
        w = rows[t]
        best = np.inf
        arg = 0
        for e in range(len(fr)):
            det = table[w, fr[e]] + table[w, to[e]] - legs[e]
            if det < best:
                best = det
                arg = e
        best_extra[w] = best
        best_from[w] = fr_nodes[arg]


@njit(cache=True, nogil=True)
def _offer(table: np.ndarray, sa: int, sb: int, leg: float, a: int, best_extra: np.ndarray,
           best_from: np.ndarray) -> None:  # pragma: no cover - compiled
    """Candidates whose insertion on the new edge ``a -> b`` (table columns ``sa``, ``sb``) is cheaper."""
    for w in range(table.shape[0]):
        det = table[w, sa] + table[w, sb] - leg
        if det < best_extra[w]:
            best_extra[w] = det
            best_from[w] = a


@njit(cache=True, nogil=True)
def _keep_edges(table: np.ndarray, rows: np.ndarray, fr: np.ndarray, to: np.ndarray, fr_nodes: np.ndarray,
                to_nodes: np.ndarray, legs: np.ndarray, topd: np.ndarray, topf: np.ndarray, topt: np.ndarray,
                best_extra: np.ndarray, best_from: np.ndarray) -> None:  # pragma: no cover - compiled
    """:func:`_best_edges`, also keeping each row's ``K`` cheapest edges, cheapest first (earlier on ties)."""
    kk = topd.shape[1]
    for t in range(len(rows)):
        w = rows[t]
        for k in range(kk):
            topd[w, k] = np.inf
            topf[w, k] = -1
            topt[w, k] = -1
        for e in range(len(fr)):
            det = table[w, fr[e]] + table[w, to[e]] - legs[e]
            if det < topd[w, kk - 1]:
                _keep(topd, topf, topt, w, det, fr_nodes[e], to_nodes[e])
        best_extra[w] = topd[w, 0]
        best_from[w] = topf[w, 0]


@njit(cache=True, nogil=True, inline="always")
def _keep(topd: np.ndarray, topf: np.ndarray, topt: np.ndarray, w: int, det: float, a: int,
          b: int) -> None:  # pragma: no cover - compiled
    """Put edge ``a -> b`` (detour ``det``) into row ``w``'s sorted list, after equal detours."""
    p = topd.shape[1] - 1
    while p > 0 and det < topd[w, p - 1]:
        topd[w, p] = topd[w, p - 1]
        topf[w, p] = topf[w, p - 1]
        topt[w, p] = topt[w, p - 1]
        p -= 1
    topd[w, p] = det
    topf[w, p] = a
    topt[w, p] = b


@njit(cache=True, nogil=True)
def _offer_kept(table: np.ndarray, sa: int, sb: int, leg: float, a: int, b: int, topd: np.ndarray,
                topf: np.ndarray, topt: np.ndarray, best_extra: np.ndarray,
                best_from: np.ndarray) -> None:  # pragma: no cover - compiled
    """:func:`_offer`, also keeping the new edge in each row's list when it is among its cheapest."""
    kk = topd.shape[1]
    for w in range(table.shape[0]):
        det = table[w, sa] + table[w, sb] - leg
        if det < topd[w, kk - 1]:
            _keep(topd, topf, topt, w, det, a, b)
        if det < best_extra[w]:
            best_extra[w] = det
            best_from[w] = a


@njit(cache=True, nogil=True)
def _next_kept(rows: np.ndarray, nxt: np.ndarray, topd: np.ndarray, topf: np.ndarray, topt: np.ndarray,
               best_extra: np.ndarray, best_from: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """Rows whose best edge broke take their next kept edge still in the tour; returns a mask of the
    rows with none left (to refresh over the whole tour)."""
    lost = np.zeros(len(rows), dtype=np.bool_)
    for t in range(len(rows)):
        w = rows[t]
        lost[t] = True
        for k in range(topd.shape[1]):
            f = topf[w, k]
            if f >= 0 and nxt[f] == topt[w, k]:
                best_extra[w] = topd[w, k]
                best_from[w] = f
                lost[t] = False
                break
    return lost


@njit(cache=True, nogil=True)
def _column(table: np.ndarray, s: int, cpos: np.ndarray, x: float, y: float,
            grid: bool) -> None:  # pragma: no cover - compiled
    """``table[:, s]`` = metres from each candidate to ``(x, y)`` (:meth:`Movement.between`'s formula)."""
    for w in range(cpos.shape[0]):
        dx = abs(cpos[w, 0] - x)
        dy = abs(cpos[w, 1] - y)
        table[w, s] = dx + dy if grid else np.hypot(dx, dy)


@njit(cache=True, nogil=True)
def _two_opt_kernel(d: np.ndarray, rounds: int) -> np.ndarray:  # pragma: no cover - compiled
    """:func:`_two_opt` compiled (the same passes, gains and first-best ties)."""
    n = d.shape[0]
    order = np.arange(n)
    for _ in range(rounds):
        improved = False
        for i in range(1, n - 2):
            a = order[i - 1]
            b = order[i]
            best = -np.inf
            arg = -1
            for j in range(n - i - 2):
                c = order[i + 1 + j]
                e = order[i + 2 + j]
                g = d[a, b] + d[c, e] - d[a, c] - d[b, e]
                if arg < 0 or g > best:
                    best = g
                    arg = j
            if arg >= 0 and best > 1e-9:
                jj = i + 1 + arg
                order[i:jj + 1] = order[i:jj + 1][::-1].copy()
                improved = True
        if not improved:
            break
    return order


def _two_opt(d: np.ndarray, rounds: int = 4) -> list[int]:
    """2-opt on an open path ``0 -> n-1`` with distance matrix ``d``; returns the new order.

    Reverses segments while that shortens the path (the ends stay put), at most ``rounds`` passes.
    """
    order = np.arange(len(d))
    for _ in range(rounds):
        improved = False
        for i in range(1, len(order) - 2):
            a, b = order[i - 1], order[i]
            c, e = order[i + 1:-1], order[i + 2:]
            gain = d[a, b] + d[c, e] - d[a, c] - d[b, e]
            j = int(np.argmax(gain))
            if gain[j] > 1e-9:
                jj = i + 1 + j
                order[i:jj + 1] = order[i:jj + 1][::-1].copy()
                improved = True
        if not improved:
            break
    return [int(k) for k in order]


def tour_is_feasible(tour: Tour, budget_m: float) -> bool:
    """Whether a tour's energy fits the budget (the way home included)."""
    return tour.cost_m <= budget_m + 1e-6 and math.isfinite(tour.cost_m)
