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
from dataclasses import dataclass
from typing import Any

import numpy as np

from uavmap.field import Field
from uavmap.movement import Movement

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


_INFLUENCES: dict[tuple[Any, ...], Kernel] = {}


def influence_kernel(mrf: Any, reach: int = KERNEL_REACH) -> Kernel:
    """:func:`measure_influence`, kept per model for the life of the process (a pure function of the
    model: the cache never changes an answer)."""
    key = _model_key(mrf, reach) + (mrf.unary.tobytes(),)
    if key not in _INFLUENCES:
        _INFLUENCES[key] = measure_influence(mrf, reach)
    return _INFLUENCES[key]


def measure_influence(mrf: Any, reach: int = KERNEL_REACH) -> Kernel:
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
    p = prior.marginals[c]
    after = np.zeros(field.n_plots)
    for k in range(mrf.n_classes):
        if p[k] > 0:
            after += p[k] * (1.0 - prior.copy().observe(c, k).marginals.max(axis=1))
    rho = np.where(u0 > 1e-12, 1.0 - after / np.maximum(u0, 1e-12), 0.0).clip(0.0, 1.0)
    rho[c] = 1.0
    return _lay(field, c, rho, reach, KERNEL_FLOOR)


_DISCOUNTS: dict[tuple[Any, ...], Kernel] = {}


def _model_key(mrf: Any, reach: int) -> tuple[Any, ...]:
    import hashlib

    h = hashlib.sha256()
    for a in (mrf.edges, mrf.pairwise):
        h.update(np.ascontiguousarray(a).tobytes())
    return (mrf.field.fingerprint(), h.hexdigest(), reach)


def discount_kernel(mrf: Any, reach: int = DISCOUNT_REACH) -> Kernel:
    """:func:`measure_discount`, kept per model and field for the life of the process (it is a pure
    function of the pairwise potentials, so the cache never changes an answer)."""
    key = _model_key(mrf, reach)
    if key not in _DISCOUNTS:
        _DISCOUNTS[key] = measure_discount(mrf, reach)
    return _DISCOUNTS[key]


def measure_discount(mrf: Any, reach: int = DISCOUNT_REACH) -> Kernel:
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
    p = prior.marginals[c]
    after = np.zeros(field.n_plots)
    for k in range(flat.n_classes):
        if p[k] > 0:
            gk = expected_gains(prior.copy().observe(c, k), plots=near)
            after += p[k] * np.nan_to_num(gk, nan=0.0, neginf=0.0, posinf=0.0)
    share = np.zeros(field.n_plots)
    ok = g0[near] > 1e-9
    share[near[ok]] = (1.0 - after[near[ok]] / g0[near[ok]]).clip(0.0, 1.0)
    share[c] = 1.0
    return _lay(field, c, share, reach, DISCOUNT_FLOOR)


def _centre(field: Field) -> int:
    cc = np.array([np.median(field.cols), np.median(field.rows)])
    return int(np.argmin(np.abs(field.cols - cc[0]) + np.abs(field.rows - cc[1])))


def _lay(field: Field, c: int, share: np.ndarray, reach: int, floor: float) -> Kernel:
    """Lay the per-offset values ``share`` measured around plot ``c`` on every plot of the field."""
    dcol = field.cols - field.cols[c]
    drow = field.rows - field.rows[c]
    keep = (np.abs(dcol) <= reach) & (np.abs(drow) <= reach) & (share >= floor)
    rows, cols, vals = [], [], []
    lookup = field.to_grid(np.arange(field.n_plots), fill=-1).astype(np.int64)
    for dc, dr, r in zip(dcol[keep].tolist(), drow[keep].tolist(), share[keep].tolist()):
        tc, tr = field.cols + dc, field.rows + dr
        ok = (tc >= 0) & (tc < field.width) & (tr >= 0) & (tr < field.height)
        src = np.flatnonzero(ok)
        dst = lookup[tr[ok], tc[ok]]
        good = dst >= 0
        rows.append(src[good])
        cols.append(dst[good])
        vals.append(np.full(int(good.sum()), r))
    return Kernel(np.concatenate(rows), np.concatenate(cols), np.concatenate(vals), field.n_plots)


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
    """Column indices and values of row ``i`` of a CSR matrix (without building a row matrix)."""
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
    """

    def __init__(self, u: np.ndarray, influence: Any, discount: Any | None = None) -> None:
        self.u = np.asarray(u, dtype=float).copy()
        self.R = influence
        small = influence.shape[0] <= DENSE_MAX
        self.dense_t = np.ascontiguousarray(influence.toarray().T) if small else None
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
        if self.dense_t is not None:
            self.raw -= du @ self.dense_t[idx]
        else:
            full = np.zeros(len(self.u))
            full[idx] = du
            self.raw -= np.asarray(self.R @ full, dtype=float)
        if self.D is not None:
            didx, dval = _row(self.D, i)
            self.factor[didx] *= 1.0 - dval
        self.v[:] = self.raw * self.factor
        self.v[i] = 0.0


def plan_tour(field: Field, values: Any, discount: Any, start_xy: tuple[float, float],
              home_xy: tuple[float, float], budget_m: float, obs_cost_m: float, movement: str = "direct",
              exclude: set[int] | None = None, max_goals: int | None = None, min_value: float = 1e-4,
              two_opt: bool = True, travel_weight: float = 1.0) -> Tour:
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
    """
    n = field.n_plots
    between = Movement(field, movement).between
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
        det = dist(which, fr) + dist(which, to) - legs_of(fr, to)[None]
        e = det.argmin(axis=1)
        best_extra[which] = det[np.arange(len(which)), e]
        best_from[which] = fr[e]

    def offer(a: int, b: int) -> None:
        """Candidates may now insert on the new edge ``a -> b``."""
        ab = np.array([a, b])
        d = dense[:n, ab] if dense is not None else dist(plots_all, ab)
        det = d[:, 0] + d[:, 1] - float(legs_of(ab[:1], ab[1:])[0])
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
        tour[:] = [tour[k] for k in _two_opt(dist(nodes, nodes))]
        pts = pos[np.array(tour)]
        state["legs"] = float(between(pts[:-1], pts[1:]).sum())
        refresh(np.flatnonzero(cand))
        insert_all()
    plots = tour[1:-1]
    return Tour(plots, state["legs"] + obs_cost_m * len(plots), float(base[plots].sum()) if plots else 0.0)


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
