"""Loopy belief propagation (LBP) over a pairwise MRF: marginals, MPM map, uncertainty, quality.

:class:`Belief` holds the evidence ``x_A`` and the LBP messages, and gives the conditional marginals
``P(x_i | x_A)``, the MPM map (their modes), the uncertainty ``1 - max_k P(x_i = k | x_A)`` and the
quality ``U(A, x_A) = sum_i max_k P(x_i = k | x_A)`` of the paper's Eq. 2.

The engine works on the edge list (any graph, the grid is one case). Edge ``e = (i, j)`` carries
message ``2e`` (``i -> j``) and ``2e + 1`` (``j -> i``), each normalised to sum 1. Two kernels:

- ``numba`` (default when numba imports): sequential (Gauss-Seidel) sweeps over the nodes, each node
  sending all its messages from the freshest incoming ones. Compiled once and cached on disk.
- ``numpy`` (fallback, or ``UAVMAP_ENGINE=numpy``): chromatic flooding; all messages leaving the
  nodes of one colour are computed at once with gathers and an ``einsum``.

Both stop when no message entry moves by more than ``tol`` in a sweep, or after ``max_iter`` sweeps.
If that run did not converge, it is rerun from the same start with damping
``m <- (1 - damping) m_new + damping m_old``.

libDAI's schedules (``schedule="seqfix"``, ``"seqrnd"``, ``"parall"``; the paper ran libDAI's BP)
follow libDAI's ``BP::run`` instead: every message is updated in every pass (in a fixed order, in an
order shuffled each pass, or all at once from the previous pass's messages), damping, if any, is
applied to every update (libDAI's default is none), and the run stops when no variable's belief
moved by more than ``tol`` (L-infinity) in a pass, or after ``max_iter`` passes, with no damped
rerun. ``restart=True`` starts every run from uniform messages, as libDAI's ``init()`` does, instead
of warm-starting from the previous observation's messages. :class:`LBPSettings` bundles the choices.

Evidence clamps a variable's unary potential to its
observed class; :meth:`Belief.observe` then restarts LBP from the previous messages (warm start),
which needs few sweeps because only the neighbourhood of the new observation moves.

Soft evidence (a noisy camera): :meth:`Belief.observe_likelihood` multiplies a likelihood vector
``L[k] = P(observed | x_i = k)`` into the variable's unary potential instead of clamping it, so a
plot can be observed again and each picture sharpens it further; LBP then warm-starts the same
way. A likelihood with one positive entry (a perfect camera) *is* the clamp: it takes the hard
path above, so an identity confusion matrix gives exactly the marginals of clamping.

Examples
--------
>>> from uavmap.mrf import m1
>>> b = Belief(m1())
>>> [round(float(p), 2) for p in b.marginals[0]]
[0.19, 0.31, 0.31, 0.19]
>>> int(b.observe(212, 3).mpm()[212])
3
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from uavmap.errors import InputError
from uavmap.kernels import HAVE_NUMBA, check_engine, njit
from uavmap.mrf import PairwiseMRF, greedy_colouring, zero_partition

DEFAULT_TOL = 1e-6
DEFAULT_MAX_ITER = 300
DEFAULT_DAMPING = 0.5
SCHEDULES = ("sym", "seqfix", "seqrnd", "parall")
"""LBP update schedules: ours (symmetric Gauss-Seidel over dirty nodes) and libDAI's three."""
LIBDAI_SEED = 0
"""Seed of the ``seqrnd`` shuffles (libDAI seeds its own generator; any fixed seed is as good)."""


@dataclass(frozen=True)
class LBPSettings:
    """How LBP runs: the knobs of :class:`Belief` as one value (defaults: uavmap's LBP).

    ``LBPSettings(schedule="seqrnd", tol=1e-9, max_iter=10000, damping=0.0, restart=True)`` is LBP
    as libDAI's own example program runs it (libDAI has no default tolerance, iteration cap or
    schedule: its ``BP`` refuses to run without them; damping defaults to 0).

    Examples
    --------
    >>> LBPSettings().kwargs()["schedule"]
    'sym'
    """

    tol: float = DEFAULT_TOL
    max_iter: int = DEFAULT_MAX_ITER
    damping: float = DEFAULT_DAMPING
    schedule: str = "sym"
    restart: bool = False

    def __post_init__(self) -> None:
        if self.schedule not in SCHEDULES:
            raise InputError(f"unknown LBP schedule {self.schedule!r} (known: {', '.join(SCHEDULES)})",
                             field="lbp-schedule")

    def kwargs(self) -> dict[str, Any]:
        """Keyword arguments of :class:`Belief`."""
        return {"tol": self.tol, "max_iter": self.max_iter, "damping": self.damping,
                "schedule": self.schedule, "restart": self.restart}


# ---------------------------------------------------------------------- numba kernels
@njit(cache=True, nogil=True, fastmath=True)
def _lbp_kernel(unary, pairwise, ptr, nbr, msg_in, msg_out, order, msgs, dirty, tol, max_iter, damping,
                touched):
    """Sequential LBP sweeps over ``order``, updating ``msgs`` in place; ``(sweeps, converged)``.

    Sweeps alternate forwards and backwards through ``order`` (symmetric Gauss-Seidel), which
    carries information both ways and roughly halves the sweeps. Only nodes flagged in ``dirty``
    send; a node is flagged again when one of its incoming messages moves by more than ``tol``.
    The run has converged when a sweep leaves no node flagged.
    Message ``d`` of edge ``e = d >> 1`` uses ``pairwise[e]`` forwards (even ``d``) or transposed.
    A node whose incoming message changed at all is marked in ``touched`` (its marginal changed).
    """
    k = unary.shape[1]
    cav = np.empty(k)
    new = np.empty(k)
    for it in range(max_iter):
        busy = False
        n_order = order.shape[0]
        for jj in range(n_order):
            ii = jj if it % 2 == 0 else n_order - 1 - jj
            i = order[ii]
            if not dirty[i]:
                continue
            dirty[i] = False
            p0, p1 = ptr[i], ptr[i + 1]
            for s in range(p0, p1):
                for a in range(k):
                    cav[a] = unary[i, a]
                for t in range(p0, p1):
                    if t != s:
                        m = msg_in[t]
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
                diff = 0.0
                inv = 1.0 / total if total > 0.0 else 0.0
                for b in range(k):
                    v = new[b] * inv if total > 0.0 else 1.0 / k
                    if damping > 0.0:
                        v = (1.0 - damping) * v + damping * msgs[d, b]
                    diff = max(diff, abs(v - msgs[d, b]))
                    msgs[d, b] = v
                if diff > 0.0:
                    touched[nbr[s]] = True
                if diff > tol:
                    dirty[nbr[s]] = True
                    busy = True
        if not busy:
            return it + 1, True
    return max_iter, False


BLOCK_SHIFT = 6
"""Nodes are grouped in blocks of ``2 ** BLOCK_SHIFT`` for the sweeps: a block with no dirty node is
skipped whole, so a warm update costs what it changes, not a pass over every plot."""


@njit(cache=True, nogil=True, fastmath=True)
def _lbp_blocks(unary, pairwise, ptr, nbr, msg_in, msg_out, msgs, dirty, tol, max_iter, damping,
                touched, logged, log_idx, log_val, nlog):  # pragma: no cover - compiled
    """:func:`_lbp_kernel` over every node in index order, skipping blocks without a dirty node.

    The same sweeps, nodes, messages and arithmetic as ``_lbp_kernel(..., order=arange(N), ...)``,
    so the same messages bit for bit; a per-block count of dirty nodes lets a sweep jump over the
    untouched part of the field. With a log (``log_idx`` not empty), the first write of each message
    in the run saves its old value (``logged`` marks it), so the run can be undone without a copy of
    every message; returns ``(sweeps, converged, entries logged)``, the last ``-1`` when the log is
    full (the run stopped at a consistent point: undo it and run again with a larger log).
    """
    n = unary.shape[0]
    k = unary.shape[1]
    nb = (n + (1 << BLOCK_SHIFT) - 1) >> BLOCK_SHIFT
    count = np.zeros(nb, np.int64)
    for i in range(n):
        if dirty[i]:
            count[i >> BLOCK_SHIFT] += 1
    cap = log_idx.shape[0]
    cav = np.empty(k)
    new = np.empty(k)
    for it in range(max_iter):
        busy = False
        for bb in range(nb):
            blk = bb if it % 2 == 0 else nb - 1 - bb
            if count[blk] == 0:
                continue
            lo = blk << BLOCK_SHIFT
            hi = min(lo + (1 << BLOCK_SHIFT), n)
            for jj in range(hi - lo):
                i = lo + jj if it % 2 == 0 else hi - 1 - jj
                if not dirty[i]:
                    continue
                dirty[i] = False
                count[blk] -= 1
                p0, p1 = ptr[i], ptr[i + 1]
                for s in range(p0, p1):
                    for a in range(k):
                        cav[a] = unary[i, a]
                    for t in range(p0, p1):
                        if t != s:
                            m = msg_in[t]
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
                    if cap > 0 and not logged[d]:
                        if nlog == cap:
                            dirty[i] = True  # not sent: the undo restores the start's flags anyway
                            return it + 1, False, -1
                        logged[d] = True
                        log_idx[nlog] = d
                        for b in range(k):
                            log_val[nlog, b] = msgs[d, b]
                        nlog += 1
                    diff = 0.0
                    inv = 1.0 / total if total > 0.0 else 0.0
                    for b in range(k):
                        v = new[b] * inv if total > 0.0 else 1.0 / k
                        if damping > 0.0:
                            v = (1.0 - damping) * v + damping * msgs[d, b]
                        diff = max(diff, abs(v - msgs[d, b]))
                        msgs[d, b] = v
                    if diff > 0.0:
                        touched[nbr[s]] = True
                    if diff > tol:
                        j = nbr[s]
                        if not dirty[j]:
                            dirty[j] = True
                            count[j >> BLOCK_SHIFT] += 1
                        busy = True
        if not busy:
            return it + 1, True, nlog
    return max_iter, False, nlog


@njit(cache=True, nogil=True)
def _undo_log(msgs, logged, log_idx, log_val, nlog, restore):  # pragma: no cover - compiled
    """Put the logged messages back (``restore``) and clear their ``logged`` marks."""
    for t in range(nlog):
        d = log_idx[t]
        if restore:
            for b in range(msgs.shape[1]):
                msgs[d, b] = log_val[t, b]
        logged[d] = False


@njit(cache=True, nogil=True)
def _beliefs_kernel(unary, ptr, msg_in, msgs, out):
    """Normalised beliefs ``unary_i * prod(incoming messages)`` into ``out``."""
    _belief_rows_kernel(unary, ptr, msg_in, msgs, out, np.arange(unary.shape[0]))


@njit(cache=True, nogil=True)
def _belief_rows_kernel(unary, ptr, msg_in, msgs, out, rows):
    """:func:`_beliefs_kernel` for the variables ``rows`` only (the same arithmetic per row)."""
    k = unary.shape[1]
    for r in range(rows.shape[0]):
        i = rows[r]
        total = 0.0
        for a in range(k):
            v = unary[i, a]
            for t in range(ptr[i], ptr[i + 1]):
                v *= msgs[msg_in[t], a]
            out[i, a] = v
            total += v
        for a in range(k):
            out[i, a] = out[i, a] / total if total > 0.0 else 1.0 / k


# ---------------------------------------------------------------------- numpy engine
class _NumpyPlan:
    """Gather tables for chromatic flooding LBP in numpy (built once per model)."""

    def __init__(self, mrf: PairwiseMRF) -> None:
        g = mrf.graph
        n2 = 2 * len(mrf.edges)
        deg = np.diff(g.ptr)
        dmax = int(deg.max()) if len(deg) else 0
        src = np.repeat(np.arange(mrf.n_vars), deg)
        # for slot s (message msg_out[s] leaving src[s]): the other incoming messages of src[s]
        pos = np.arange(len(g.nbr)) - g.ptr[src]
        table = np.full((mrf.n_vars, max(dmax, 1)), n2, dtype=np.int64)
        table[src, pos] = g.msg_in
        others = np.full((len(g.nbr), max(dmax - 1, 1)), n2, dtype=np.int64)
        for c in range(dmax - 1):
            others[:, c] = table[src, c + (c >= pos)]
        self.table = table
        colours = greedy_colouring(mrf)
        self.groups = []
        for c in range(int(colours.max()) + 1 if len(colours) else 0):
            sel = np.flatnonzero(colours[src] == c)
            if len(sel):
                self.groups.append((g.msg_out[sel], src[sel], others[sel]))
        mats = np.empty((n2, mrf.n_classes, mrf.n_classes))
        mats[0::2] = mrf.pairwise
        mats[1::2] = mrf.pairwise.transpose(0, 2, 1)
        self.mats = mats
        self.n2 = n2


def _lbp_numpy(plan: _NumpyPlan, unary: np.ndarray, msgs: np.ndarray, tol: float, max_iter: int,
               damping: float) -> tuple[int, bool]:
    k = unary.shape[1]
    ext = np.vstack([msgs, np.ones((1, k))])
    for it in range(max_iter):
        delta = 0.0
        for out, src, others in plan.groups:
            cav = unary[src] * ext[others].prod(axis=1)
            new = np.einsum("gk,gkl->gl", cav, plan.mats[out])
            total = new.sum(axis=1, keepdims=True)
            new = np.divide(new, total, out=np.full_like(new, 1.0 / k), where=total > 0)
            if damping > 0:
                new = (1.0 - damping) * new + damping * ext[out]
            if len(out):
                delta = max(delta, float(np.abs(new - ext[out]).max()))
            ext[out] = new
        if delta < tol:
            msgs[:] = ext[:-1]
            return it + 1, True
    msgs[:] = ext[:-1]
    return max_iter, False


def _beliefs_numpy(plan: _NumpyPlan, unary: np.ndarray, msgs: np.ndarray) -> np.ndarray:
    ext = np.vstack([msgs, np.ones((1, unary.shape[1]))])
    b = unary.copy()
    for c in range(plan.table.shape[1]):
        b *= ext[plan.table[:, c]]
    total = b.sum(axis=1, keepdims=True)
    return np.divide(b, total, out=np.full_like(b, 1.0 / unary.shape[1]), where=total > 0)


def _normalised(mrf: PairwiseMRF) -> tuple[np.ndarray, np.ndarray]:
    """The unary potentials normalised per variable and the pairwise ones scaled to a maximum of 1.

    The arrays of the model asked last are shared by every belief of it (they are only read): a
    mission's belief and the influence kernel's prior on a million plots would hold 290 MB each.

    Raises
    ------
    InputError
        For a variable whose unary potentials are all 0.
    """
    import weakref

    held = _NORMALISED.get("last")
    if held is not None and held[0]() is mrf:
        return held[1]
    out = _normalise(mrf)
    _NORMALISED["last"] = (weakref.ref(mrf), out)
    return out


_NORMALISED: dict[str, tuple[Any, tuple[np.ndarray, np.ndarray]]] = {}


def _normalise(mrf: PairwiseMRF) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_normalised`, computed."""
    total = mrf.unary.sum(axis=1, keepdims=True)
    if np.any(total <= 0):
        bad = int(np.flatnonzero(total[:, 0] <= 0)[0])
        raise InputError(f"variable {bad} has all-zero unary potentials", mrf.source)
    return mrf.unary / total, mrf.pairwise / mrf.pairwise.max(axis=(1, 2), keepdims=True).clip(1e-300)


# ---------------------------------------------------------------------- public API
class Belief:
    """The posterior ``P(x | x_A)`` of a pairwise MRF given evidence, by loopy belief propagation.

    Parameters
    ----------
    mrf : PairwiseMRF
        The model.
    evidence : mapping of int to int, optional
        Observed ``{variable: class}`` to clamp from the start.
    tol : float
        Convergence tolerance: largest change of any message entry in a sweep.
    max_iter : int
        Sweep cap per run (the damped rerun gets as many again).
    damping : float
        Damping in ``[0, 1)`` of the fallback rerun when the undamped run does not converge;
        ``0`` disables the fallback. With a libDAI schedule: damping of every update.
    engine : {"auto", "numba", "numpy"}
        Kernel; ``auto`` is numba when available.
    schedule : {"sym", "seqfix", "seqrnd", "parall"}
        ``sym``: ours (module doc); the others run libDAI's ``BP`` loop with that update order.
    restart : bool
        Start every run from uniform messages (libDAI's ``init()``) instead of warm.

    Attributes
    ----------
    iterations : int
        Sweeps of the last run (both attempts when damping was needed).
    converged : bool
        Whether the last run met ``tol``.
    damped : bool
        Whether the last run needed the damped fallback.
    """

    def __init__(self, mrf: PairwiseMRF, evidence: Mapping[int, int] | None = None,
                 tol: float = DEFAULT_TOL, max_iter: int = DEFAULT_MAX_ITER,
                 damping: float = DEFAULT_DAMPING, engine: str = "auto", schedule: str = "sym",
                 restart: bool = False) -> None:
        if not (tol > 0 and max_iter >= 1 and 0 <= damping < 1):
            raise InputError(f"need tol > 0, max_iter >= 1 and 0 <= damping < 1, got {tol}, {max_iter}, "
                             f"{damping}", field="belief")
        self.mrf = mrf
        self.tol = float(tol)
        self.max_iter = int(max_iter)
        self.damping = float(damping)
        self.engine = check_engine(engine)
        self.schedule = LBPSettings(schedule=schedule).schedule
        self.restart = bool(restart)
        self._rng = np.random.default_rng(LIBDAI_SEED)
        self._prior, self._pairwise = _normalised(mrf)
        self._unary = self._prior.copy()
        self._evidence: dict[int, int] = {}
        self._soft: dict[int, np.ndarray] = {}
        k = mrf.n_classes
        self._msgs = np.full((2 * len(mrf.edges), k), 1.0 / k)
        self._dirty = np.ones(mrf.n_vars, dtype=np.bool_)
        self._touched = np.ones(mrf.n_vars, dtype=np.bool_)  # marginals to recompute (changed inputs)
        self._marginals: np.ndarray | None = None
        self._previous: np.ndarray | None = None  # the last marginals computed, for a partial update
        self._plan: _NumpyPlan | None = None
        self._log_cap = LOG_START
        self._logged: np.ndarray | None = None  # undo-log marks, one per message (numba runs)
        self._log: tuple[np.ndarray, np.ndarray] | None = None
        self._mpm: np.ndarray | None = None  # the last MPM map (patched row by row)
        self._changed: list[np.ndarray] | None = []  # rows recomputed since ``_mpm`` (None: all)
        self.iterations = 0
        self.converged = True
        self.damped = False
        for i, x in (evidence or {}).items():
            self._clamp(i, x)
        if self._evidence:  # observations a model's zero potentials forbid together: no posterior
            why = zero_partition(mrf.unary, mrf.edges, mrf.pairwise, self._evidence)
            if why is not None:
                raise InputError(f"the evidence is impossible under the model (zero probability): {why}",
                                 field="evidence")
        if not evidence and self._prior_run():
            return
        self.run()

    def _prior_run(self) -> bool:
        """Take up the prior run of a large model from :data:`_PRIORS` (``True``), or run it and keep
        it there (``False`` when not kept: a small model, or settings other than the ``sym`` schedule).

        The first run, from uniform messages with every node dirty and no evidence, is a pure function
        of the model and the LBP settings, so its result copied is the run itself: the mission's prior
        belief and the influence kernel's, on the same model, cost one run instead of two.
        """
        import weakref

        if self.mrf.n_vars < PRIOR_CACHE_MIN or self.schedule != "sym" or self.engine != "numba":
            return False
        key = (self.tol, self.max_iter, self.damping)
        held = _PRIORS.get("last")
        if held is not None and held[0]() is self.mrf and held[1] == key:
            msgs, dirty, it, ok, damped = held[2]
            self._msgs[:] = msgs
            self._dirty[:] = dirty
            self.iterations, self.converged, self.damped = it, ok, damped
            return True
        self.run()
        run = (self._msgs.copy(), self._dirty.copy(), self.iterations, self.converged, self.damped)
        _PRIORS["last"] = (weakref.ref(self.mrf), key, run)
        return True

    # ------------------------------------------------------------------ evidence
    @property
    def evidence(self) -> dict[int, int]:
        """The observed ``{variable: class}`` (a copy)."""
        return dict(self._evidence)

    def _clamp(self, i: int, k: int) -> None:
        n, kk = self.mrf.n_vars, self.mrf.n_classes
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 0 <= i < n:
            raise InputError(f"unknown variable {i!r} (the model has 0..{n - 1})", field="evidence")
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 0 <= k < kk:
            raise InputError(f"class {k!r} of variable {i} is outside 0..{kk - 1}", field="evidence")
        if self._prior[i, k] <= 0:
            raise InputError(f"variable {i} cannot be {k}: its unary potential is 0", field="evidence")
        self._unary[i] = 0.0
        self._unary[i, k] = 1.0
        self._evidence[int(i)] = int(k)
        self._dirty[i] = True
        self._touched[i] = True

    def observe(self, i: int, k: int) -> Belief:
        """Clamp variable ``i`` to class ``k`` and rerun LBP warm-started; returns ``self``."""
        self._clamp(i, k)
        return self.run()

    def observe_many(self, evidence: Mapping[int, int]) -> Belief:
        """Clamp several variables, then rerun LBP once (warm-started); returns ``self``."""
        for i, k in evidence.items():
            self._clamp(i, k)
        return self.run()

    @property
    def soft_evidence(self) -> dict[int, np.ndarray]:
        """Per softly observed variable, the product of its likelihoods so far (max 1; copies)."""
        return {i: v.copy() for i, v in self._soft.items()}

    def _multiply(self, i: int, likelihood: np.ndarray | list[float]) -> None:
        n, kk = self.mrf.n_vars, self.mrf.n_classes
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 0 <= i < n:
            raise InputError(f"unknown variable {i!r} (the model has 0..{n - 1})", field="evidence")
        lik = np.asarray(likelihood, dtype=np.float64)
        if lik.shape != (kk,):
            raise InputError(f"a likelihood of variable {i} needs {kk} numbers, got shape {lik.shape}",
                             field="evidence")
        if not np.all(np.isfinite(lik)) or np.any(lik < 0) or not lik.max() > 0:
            raise InputError(f"the likelihood of variable {i} must be finite, non-negative and not all 0",
                             field="evidence")
        u = self._unary[i] * lik
        total = u.sum()
        if not total > 0:
            raise InputError(f"the observation of variable {i} contradicts its earlier evidence or "
                             "its prior (every class has probability 0)", field="evidence")
        if int(i) in self._evidence:
            return  # clamped already, and the observation agrees with it
        positive = np.flatnonzero(u > 0)
        if len(positive) == 1:  # certain now (a perfect camera): exactly the clamp
            self._soft.pop(int(i), None)
            self._clamp(int(i), int(positive[0]))
            return
        prod = self._soft.get(int(i), np.ones(kk)) * lik
        self._soft[int(i)] = prod / prod.max()
        self._unary[i] = u / total
        self._dirty[i] = True
        self._touched[i] = True

    def observe_likelihood(self, i: int, likelihood: np.ndarray | list[float]) -> Belief:
        """Multiply ``likelihood[k] = P(observation | x_i = k)`` into variable ``i``; rerun LBP warm.

        Soft evidence: only the ratios of the likelihood matter; a variable may be observed again
        and again. A likelihood with a single positive entry clamps (:meth:`observe`). Returns ``self``.
        """
        self._multiply(i, likelihood)
        return self.run()

    def observe_likelihoods(self, items: Iterable[tuple[int, np.ndarray | list[float]]]) -> Belief:
        """Several ``(variable, likelihood)`` observations (one picture), then one warm LBP run."""
        for i, lik in items:
            self._multiply(i, lik)
        return self.run()

    # ------------------------------------------------------------------ inference
    def run(self, warm: bool = True) -> Belief:
        """Run LBP from the current messages (``warm``) or from uniform ones; returns ``self``."""
        if not warm or self.restart:
            self._msgs[:] = 1.0 / self.mrf.n_classes
            self._dirty[:] = True
            self._touched[:] = True
        if self.schedule != "sym":
            it, ok = self._libdai_passes()
            self.iterations, self.converged, self.damped = it, ok, False
            self._marginals = None
            self._touched[:] = True
            return self
        if self.engine == "numba":
            it, ok, self.damped = self._run_blocks()
        else:
            start = (self._msgs.copy(), self._dirty.copy()) if self.damping > 0 else None
            it, ok = self._sweeps(self._msgs, self._dirty, 0.0)
            self.damped = False
            if not ok and start is not None:
                self._msgs[:] = start[0]
                self._dirty[:] = start[1]
                it2, ok = self._sweeps(self._msgs, self._dirty, self.damping)
                it += it2
                self.damped = True
        self.iterations, self.converged = int(it), bool(ok)
        if self._marginals is not None:
            self._previous = self._marginals
        self._marginals = None
        return self

    def _run_blocks(self) -> tuple[int, bool, bool]:
        """The numba run (``sym``): sweeps over the dirty blocks, then, if they did not converge, the
        damped rerun from the same start; ``(sweeps, converged, damped)``.

        The start is kept as an undo log of the messages the run writes (:func:`_lbp_blocks`), not a
        copy of every message: a warm update after one observation writes a few hundred messages of
        millions. A run that writes more than the log holds is undone and run again with a log four
        times larger; one that starts with many dirty nodes (the first run) copies the messages.
        """
        g = self.mrf.graph
        msgs, dirty, touched = self._msgs, self._dirty, self._touched
        head = (self._unary, self._pairwise, g.ptr, g.nbr, g.msg_in, g.msg_out, msgs, dirty, self.tol,
                self.max_iter)
        no_log = _no_log(self.mrf.n_classes)
        if self.damping <= 0:
            it, ok, _ = _lbp_blocks(*head, 0.0, touched, *no_log, 0)
            return int(it), bool(ok), False
        start_dirty = dirty.copy()
        wide = np.count_nonzero(dirty) * LOG_DIRTY_SHARE > len(dirty)
        while True:
            if wide or self._log_cap >= len(msgs):
                full = msgs.copy()
                it, ok, _ = _lbp_blocks(*head, 0.0, touched, *no_log, 0)
                log = None
                break
            log = self._log_arrays()
            it, ok, nlog = _lbp_blocks(*head, 0.0, touched, *log, 0)
            if nlog >= 0:
                break
            _undo_log(msgs, *log, len(log[1]), True)
            dirty[:] = start_dirty
            self._log_cap *= 4
            self._log = None
        if log is not None:
            _undo_log(msgs, *log, nlog, not ok)
        if ok:
            return int(it), True, False
        if log is None:
            msgs[:] = full
        dirty[:] = start_dirty
        it2, ok, _ = _lbp_blocks(*head, self.damping, touched, *no_log, 0)
        return int(it + it2), bool(ok), True

    def _log_arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The undo log of :meth:`_run_blocks` (``logged`` marks per message, indices, old values)."""
        if self._logged is None:
            self._logged = np.zeros(len(self._msgs), dtype=np.bool_)
        if self._log is None:
            self._log = (np.empty(self._log_cap, dtype=np.int64),
                         np.empty((self._log_cap, self.mrf.n_classes)))
        return self._logged, self._log[0], self._log[1]

    def _sweeps(self, msgs: np.ndarray, dirty: np.ndarray, damping: float) -> tuple[int, bool]:
        if self.engine == "numba":
            g = self.mrf.graph
            order = np.arange(self.mrf.n_vars, dtype=np.int64)
            it, ok = _lbp_kernel(self._unary, self._pairwise, g.ptr, g.nbr, g.msg_in, g.msg_out, order,
                                 msgs, dirty, self.tol, self.max_iter, damping, self._touched)
            return int(it), bool(ok)
        self._touched[:] = True
        if self._plan is None:
            self._plan = _NumpyPlan(self.mrf)
        it, ok = _lbp_numpy(self._plan, self._unary, msgs, self.tol, self.max_iter, damping)
        if ok:
            dirty[:] = False
        return it, ok

    def _libdai_passes(self) -> tuple[int, bool]:
        """libDAI's ``BP::run``: full passes until no belief moves by more than ``tol``."""
        g = self.mrf.graph
        n = self.mrf.n_vars
        old = self._current_beliefs()
        for it in range(self.max_iter):
            if self.schedule == "parall":
                self._parallel_pass()
            else:
                order = np.arange(n, dtype=np.int64)
                if self.schedule == "seqrnd":
                    self._rng.shuffle(order)
                self._dirty[:] = True
                if self.engine == "numba":
                    _lbp_kernel(self._unary, self._pairwise, g.ptr, g.nbr, g.msg_in, g.msg_out, order,
                                self._msgs, self._dirty, 0.0, 1, self.damping, self._touched)
                else:
                    self._sequential_pass_numpy(order)
            new = self._current_beliefs()
            diff = float(np.abs(new - old).max()) if new.size else 0.0
            old = new
            if diff <= self.tol:
                self._dirty[:] = False
                return it + 1, True
        return self.max_iter, False

    def _current_beliefs(self) -> np.ndarray:
        self._marginals = None
        self._touched[:] = True  # libDAI's passes keep no previous marginals to patch
        return self.marginals.copy()

    def _parallel_pass(self) -> None:
        """libDAI's PARALL: every message computed from the previous pass's messages at once."""
        if self._plan is None:
            self._plan = _NumpyPlan(self.mrf)
        plan = self._plan
        k = self.mrf.n_classes
        ext = np.vstack([self._msgs, np.ones((1, k))])
        updates = []
        for out, src, others in plan.groups:
            cav = self._unary[src] * ext[others].prod(axis=1)
            new = np.einsum("gk,gkl->gl", cav, plan.mats[out])
            total = new.sum(axis=1, keepdims=True)
            new = np.divide(new, total, out=np.full_like(new, 1.0 / k), where=total > 0)
            if self.damping > 0:
                new = (1.0 - self.damping) * new + self.damping * ext[out]
            updates.append((out, new))
        for out, new in updates:
            self._msgs[out] = new

    def _sequential_pass_numpy(self, order: np.ndarray) -> None:
        """One sequential pass over ``order`` without numba (slow; the numba kernel does the same)."""
        g = self.mrf.graph
        k = self.mrf.n_classes
        for i in order.tolist():
            for s in range(g.ptr[i], g.ptr[i + 1]):
                cav = self._unary[i].copy()
                for t in range(g.ptr[i], g.ptr[i + 1]):
                    if t != s:
                        cav *= self._msgs[g.msg_in[t]]
                d = int(g.msg_out[s])
                mat = self._pairwise[d >> 1] if d % 2 == 0 else self._pairwise[d >> 1].T
                new = cav @ mat
                total = new.sum()
                new = new / total if total > 0 else np.full(k, 1.0 / k)
                if self.damping > 0:
                    new = (1.0 - self.damping) * new + self.damping * self._msgs[d]
                self._msgs[d] = new

    @property
    def messages(self) -> np.ndarray:
        """``(2E, K)`` current messages (message ``2e`` is ``i -> j`` for ``edges[e] = (i, j)``)."""
        return self._msgs

    @property
    def unary(self) -> np.ndarray:
        """``(N, K)`` normalised unary potentials with the evidence clamped in (read-only use)."""
        return self._unary

    @property
    def pairwise(self) -> np.ndarray:
        """``(E, K, K)`` pairwise potentials scaled to a maximum of 1 per edge (read-only use)."""
        return self._pairwise

    @property
    def marginals(self) -> np.ndarray:
        """``(N, K)`` approximate conditional marginals ``P(x_i = k | x_A)``; observed rows are one-hot."""
        if self._marginals is None:
            if self.engine == "numba":
                g = self.mrf.graph
                rows = np.flatnonzero(self._touched)
                if self._previous is not None and len(rows) < self.mrf.n_vars // 2:
                    # only the rows whose unary or incoming messages changed: the same numbers as a
                    # full pass (each row is computed alone), in a new array when a caller still holds
                    # the old one, else in place (no one can see the difference)
                    out = self._previous if _unshared(self._previous, 3) else self._previous.copy()
                    self._previous = None
                    _belief_rows_kernel(self._unary, g.ptr, g.msg_in, self._msgs, out, rows)
                    if self._changed is not None:
                        self._changed.append(rows)
                else:
                    out = np.empty_like(self._unary)
                    _beliefs_kernel(self._unary, g.ptr, g.msg_in, self._msgs, out)
                    self._changed = None
                self._touched[:] = False
            else:
                if self._plan is None:
                    self._plan = _NumpyPlan(self.mrf)
                out = _beliefs_numpy(self._plan, self._unary, self._msgs)
                self._changed = None
            self._marginals = out
        return self._marginals

    def pair_marginals(self) -> np.ndarray:
        """``(E, K, K)`` LBP pairwise beliefs ``P(x_i = a, x_j = b | x_A)`` for ``edges[e] = (i, j)``.

        Used e.g. for the expected neighbour agreement ``sum_a P(x_i = a, x_j = a)``.
        """
        e = self.mrf.edges
        b = self.marginals
        m = self._msgs
        with np.errstate(divide="ignore", invalid="ignore"):
            cav_i = np.where(m[1::2] > 0, b[e[:, 0]] / m[1::2], 0.0)
            cav_j = np.where(m[0::2] > 0, b[e[:, 1]] / m[0::2], 0.0)
        pm = cav_i[:, :, None] * self._pairwise * cav_j[:, None, :]
        total = pm.sum(axis=(1, 2), keepdims=True)
        return np.divide(pm, total, out=np.zeros_like(pm), where=total > 0)

    def mpm(self) -> np.ndarray:
        """``(N,)`` the Maximum Posterior Marginals map: each variable's most probable class.

        Kept between calls and patched on the rows whose marginals were recomputed (``argmax`` of
        each row, so the same map as ``np.argmax(marginals, axis=1)``); a new array when the caller
        still holds the last one.
        """
        p = self.marginals
        if self._mpm is None or self._changed is None:
            self._mpm = np.argmax(p, axis=1)
        elif self._changed:
            if not _unshared(self._mpm, 3):
                self._mpm = self._mpm.copy()
            rows = np.unique(np.concatenate(self._changed))
            self._mpm[rows] = np.argmax(p[rows], axis=1)
        self._changed = []
        return self._mpm

    def uncertainty(self) -> np.ndarray:
        """``(N,)`` probability that the MPM class is wrong, ``1 - max_k P(x_i = k | x_A)``."""
        return 1.0 - self.marginals.max(axis=1)

    def entropy(self) -> np.ndarray:
        """``(N,)`` Shannon entropy (nats) of each marginal."""
        p = self.marginals
        return -np.sum(np.where(p > 0, p * np.log(np.where(p > 0, p, 1.0)), 0.0), axis=1)

    def quality(self) -> float:
        """The map quality ``U(A, x_A) = sum_i max_k P(x_i = k | x_A)`` (Eq. 2): the expected number
        of well-classified plots when each takes its MPM class."""
        return float(self.marginals.max(axis=1).sum())

    def copy(self) -> Belief:
        """An independent copy (evidence, messages and settings) for what-if questions."""
        other = object.__new__(Belief)
        other.__dict__.update(self.__dict__)
        other._unary = self._unary.copy()
        other._msgs = self._msgs.copy()
        other._dirty = self._dirty.copy()
        other._touched = self._touched.copy()
        other._evidence = dict(self._evidence)
        other._soft = {i: v.copy() for i, v in self._soft.items()}
        other._marginals = None if self._marginals is None else self._marginals.copy()
        other._logged, other._log = None, None  # each copy its own undo log (copies may run in threads)
        other._mpm, other._changed = None, None
        return other


PRIOR_CACHE_MIN = 100_000
"""Models of at least this many variables keep their prior run for the next :class:`Belief` of the same
model (one model at a time); smaller ones run it again (it costs milliseconds)."""

_PRIORS: dict[str, tuple[Any, tuple[float, int, float], tuple[np.ndarray, np.ndarray, int, bool, bool]]] = {}

LOG_START = 1 << 14
"""Messages the undo log of a warm run first holds (it grows four-fold when a run writes more)."""

LOG_DIRTY_SHARE = 16
"""A run starting with more than one node in this many dirty copies the messages instead of logging."""

_NO_LOGS: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}


def _no_log(k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Empty undo-log arrays (a run that keeps no log)."""
    if k not in _NO_LOGS:
        _NO_LOGS[k] = (np.zeros(0, dtype=np.bool_), np.zeros(0, dtype=np.int64), np.zeros((0, k)))
    return _NO_LOGS[k]


def _unshared(a: np.ndarray, refs: int) -> bool:
    """Whether ``a`` is referenced only by its owner (``refs``: the count :func:`sys.getrefcount`
    sees then, from the caller's frame) and has no view: it can be changed in place unseen."""
    import sys

    return sys.getrefcount(a) <= refs


class ClampedRuns:
    """Many LBP runs on one model, each from uniform messages with hard evidence only.

    ``ClampedRuns(mrf).marginals(plots, classes)`` is ``Belief(mrf, dict(zip(plots, classes))).marginals``
    bit for bit (the same kernel on the same inputs: uniform start, every variable dirty, the damped
    rerun when the first run does not converge), without a :class:`Belief` per run: the potentials
    are normalised once and the evidence is clamped in one vectorised step. Scoring a static design
    over prior maps (:func:`uavmap.design.expected_ces`) runs hundreds of these.

    Parameters
    ----------
    mrf : PairwiseMRF
        The model.
    tol, max_iter, damping
        As :class:`Belief` (its defaults).
    """

    def __init__(self, mrf: PairwiseMRF, tol: float = DEFAULT_TOL, max_iter: int = DEFAULT_MAX_ITER,
                 damping: float = DEFAULT_DAMPING) -> None:
        self.mrf = mrf
        self.tol, self.max_iter, self.damping = float(tol), int(max_iter), float(damping)
        self.fast = check_engine("auto") == "numba"
        self._prior, self._pairwise = _normalised(mrf)
        self._order = np.arange(mrf.n_vars, dtype=np.int64)

    def marginals(self, plots: np.ndarray, classes: np.ndarray) -> np.ndarray:
        """``(N, K)`` marginals with ``plots`` clamped to ``classes`` (a new array).

        Evidence a :class:`Belief` would refuse (a class of prior probability 0, a plot outside the
        model) takes the :class:`Belief` path, which raises its error.
        """
        plots = np.asarray(plots, dtype=np.int64)
        classes = np.asarray(classes, dtype=np.int64)
        n, k = self.mrf.n_vars, self.mrf.n_classes
        valid = len(plots) == len(classes) and (len(plots) == 0 or (
            plots.min() >= 0 and plots.max() < n and classes.min() >= 0 and classes.max() < k
            and len(np.unique(plots)) == len(plots)))
        if not self.fast or not valid or np.any(self._prior[plots, classes] <= 0):
            ev = {int(i): int(c) for i, c in zip(plots.tolist(), classes.tolist())}
            return Belief(self.mrf, ev, self.tol, self.max_iter, self.damping).marginals.copy()
        unary = self._prior.copy()
        unary[plots] = 0.0
        unary[plots, classes] = 1.0
        g = self.mrf.graph
        tol, max_iter, damping = self.tol, self.max_iter, self.damping
        touched = np.ones(n, dtype=np.bool_)
        msgs = np.full((2 * len(self.mrf.edges), k), 1.0 / k)
        _, ok = _lbp_kernel(unary, self._pairwise, g.ptr, g.nbr, g.msg_in, g.msg_out, self._order, msgs,
                            np.ones(n, dtype=np.bool_), tol, max_iter, 0.0, touched)
        if not ok and damping > 0:  # Belief.run's damped rerun, from the same (uniform) start
            msgs[:] = 1.0 / k
            _lbp_kernel(unary, self._pairwise, g.ptr, g.nbr, g.msg_in, g.msg_out, self._order, msgs,
                        np.ones(n, dtype=np.bool_), tol, max_iter, damping, touched)
        out = np.empty_like(unary)
        _beliefs_kernel(unary, g.ptr, g.msg_in, msgs, out)
        return out

    def mpm(self, plots: np.ndarray, classes: np.ndarray) -> np.ndarray:
        """``(N,)`` the MPM map with ``plots`` clamped to ``classes`` (:meth:`Belief.mpm`)."""
        return np.argmax(self.marginals(plots, classes), axis=1)


def warm_up() -> None:
    """Compile (or load from the on-disk cache) the numba kernels on a tiny model.

    Called by the CLI before timing-sensitive work; a no-op without numba.
    """
    if not HAVE_NUMBA:
        return
    from uavmap.field import Field
    from uavmap.mrf import m1

    Belief(m1(Field.grid(2, 2)))
