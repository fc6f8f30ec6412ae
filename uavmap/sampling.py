"""Ground-truth abundance maps drawn from a pairwise MRF by Gibbs sampling.

Each map is an independent chain: a uniformly random start, then ``sweeps`` chromatic sweeps. Nodes
are coloured so that no two neighbours share a colour (a checkerboard on a grid); within a sweep the
colours are updated in turn, and all nodes of one colour are conditionally independent given the
others, so they can be updated at once (the numpy path does exactly that, vectorised over nodes and
chains; the numba path runs the same scan node by node).

Reproducible by seed: chain ``c`` draws its start and its uniforms from
``numpy.random.SeedSequence(seed).spawn(count)[c]``, so map ``c`` does not depend on ``count``, on
the engine, or on the machine.

Examples
--------
>>> from uavmap.mrf import m1
>>> maps = sample_maps(m1(), count=2, seed=0)
>>> maps.shape, int(maps.max()) <= 3
((2, 425), True)
"""

from __future__ import annotations

from collections.abc import Mapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from uavmap.errors import InputError
from uavmap.kernels import HAVE_NUMBA, check_engine, njit, per_edge, worker_threads
from uavmap.mrf import PairwiseMRF, greedy_colouring

DEFAULT_SWEEPS = 200
"""Sweeps per chain; M1 and M2 on the paper's field mix well within about 50."""

UNIFORM_CHUNK = 16
"""Sweeps whose uniforms a compiled chain draws at a time (the stream is the same in any chunks)."""

SPLIT_MIN_PLOTS = 200_000
"""A single chain on at least this many free plots runs each colour's nodes in several threads (they are
independent given the other colours, so the map is the same); smaller ones run in one."""

STARTS = ("random", "constant")
"""Chain starts: uniformly random classes (ours), or every plot in one class drawn at random."""


@dataclass(frozen=True)
class GibbsSettings:
    """How ground-truth maps are drawn (defaults: ours), an ablation of the paper's unstated sampler.

    A chain is its burn-in: the map is its state after ``sweeps`` sweeps. Few sweeps from a
    ``constant`` start give maps smoother than the model's (not yet mixed); from a ``random`` start,
    rougher ones.
    """

    sweeps: int = DEFAULT_SWEEPS
    start: str = "random"

    def __post_init__(self) -> None:
        if isinstance(self.sweeps, bool) or not isinstance(self.sweeps, int) or self.sweeps < 1:
            raise InputError(f"sweeps must be a positive integer, got {self.sweeps!r}", field="gibbs-sweeps")
        if self.start not in STARTS:
            raise InputError(f"unknown chain start {self.start!r} (known: {', '.join(STARTS)})",
                             field="gibbs-start")


@njit(cache=True, nogil=True)
def _gibbs_kernel(logu, logpair, ptr, nbr, msg_out, order, x, uniforms):
    """Run ``uniforms.shape[0]`` sweeps over ``order`` on state ``x`` in place."""
    k = logu.shape[1]
    lp = np.empty(k)
    for sw in range(uniforms.shape[0]):
        for ii in range(order.shape[0]):
            i = order[ii]
            for a in range(k):
                lp[a] = logu[i, a]
            for s in range(ptr[i], ptr[i + 1]):
                xj = x[nbr[s]]
                d = msg_out[s]
                e = d >> 1
                if d & 1 == 0:
                    for a in range(k):
                        lp[a] += logpair[e, a, xj]
                else:
                    for a in range(k):
                        lp[a] += logpair[e, xj, a]
            top = lp[0]
            for a in range(1, k):
                top = max(top, lp[a])
            total = 0.0
            for a in range(k):
                lp[a] = np.exp(lp[a] - top)
                total += lp[a]
            u = uniforms[sw, i] * total
            pick = 0
            cum = 0.0
            for a in range(k):
                cum += lp[a]
                if cum <= u:
                    pick = a + 1
            x[i] = min(pick, k - 1)


def _logs(mrf: PairwiseMRF) -> tuple[np.ndarray, np.ndarray]:
    with np.errstate(divide="ignore"):
        return np.log(mrf.unary), per_edge(mrf.pairwise, np.log)


def _chain_streams(seed: int, count: int) -> list[np.random.Generator]:
    return [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(count)]


def _start(rng: np.random.Generator, mrf: PairwiseMRF, sweeps: int, clamp: dict[int, int],
           start: str = "random") -> tuple:
    x = rng.integers(0, mrf.n_classes, size=mrf.n_vars).astype(np.int64)
    if start == "constant":
        x[:] = x[0]  # the same draws as a random start, so seeds keep their streams
    u = rng.random((sweeps, mrf.n_vars))
    for i, k in clamp.items():
        x[i] = k
    return x, u


def sample_maps(mrf: PairwiseMRF, count: int, seed: int = 0, sweeps: int = DEFAULT_SWEEPS,
                evidence: Mapping[int, int] | None = None, engine: str = "auto",
                start: str = "random") -> np.ndarray:
    """Draw ``count`` maps from ``mrf`` (optionally conditioned on ``evidence``) by chromatic Gibbs.

    Parameters
    ----------
    mrf : PairwiseMRF
        The model.
    count : int
        Number of maps (independent chains).
    seed : int
        Seed; the same seed gives the same maps.
    sweeps : int
        Full sweeps per chain before its state is taken.
    evidence : mapping of int to int, optional
        Variables held fixed at the given classes.
    engine : {"auto", "numba", "numpy"}
        Kernel; both give the same maps up to floating-point ties.
    start : {"random", "constant"}
        Chain start (:class:`GibbsSettings`).

    Returns
    -------
    numpy.ndarray
        ``(count, N)`` int64 classes ``0..K-1``.
    """
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < 0:
        raise InputError(f"count must be a non-negative integer, got {count!r}", field="--count")
    if isinstance(sweeps, bool) or not isinstance(sweeps, (int, np.integer)) or sweeps < 1:
        raise InputError(f"sweeps must be a positive integer, got {sweeps!r}", field="--sweeps")
    GibbsSettings(int(sweeps), start)
    clamp = {int(i): int(k) for i, k in (evidence or {}).items()}
    for i, k in clamp.items():
        if not (0 <= i < mrf.n_vars and 0 <= k < mrf.n_classes):
            raise InputError(f"evidence {i} = {k} is outside the model", field="evidence")
    engine = check_engine(engine)
    logu, logpair = _logs(mrf)
    colours = greedy_colouring(mrf)
    held = np.zeros(mrf.n_vars, dtype=bool)
    held[list(clamp)] = True
    free = np.flatnonzero(~held).astype(np.int64)
    order = free[np.argsort(colours[free], kind="stable")]
    out = np.empty((count, mrf.n_vars), dtype=np.int64)
    streams = _chain_streams(int(seed), int(count))
    if engine == "numba" and HAVE_NUMBA:
        g = mrf.graph

        threads = min(worker_threads(), count)
        split = worker_threads() if count == 1 and len(order) >= SPLIT_MIN_PLOTS else 1
        parts = _colour_parts(colours[order], split)

        def sweeps_of(x: np.ndarray, u: np.ndarray, pool: ThreadPoolExecutor | None) -> None:
            if pool is None:
                _gibbs_kernel(logu, logpair, g.ptr, g.nbr, g.msg_out, order, x, u)
                return
            for sw in range(u.shape[0]):  # a colour's nodes are independent: its parts run at once
                row = u[sw:sw + 1]
                for colour in parts:
                    jobs = [pool.submit(_gibbs_kernel, logu, logpair, g.ptr, g.nbr, g.msg_out, order[a:b], x,
                                        row) for a, b in colour]
                    for job in jobs:
                        job.result()

        def chain(c: int, pool: ThreadPoolExecutor | None = None) -> None:
            # one chain on its own stream: the same map in any thread. The uniforms are drawn a few
            # sweeps at a time: the same stream as one (sweeps, N) draw, without holding sweeps x N
            # numbers (1.6 GB on a million plots)
            rng = streams[c]
            x, u = _start(rng, mrf, min(sweeps, UNIFORM_CHUNK), clamp, start)
            sweeps_of(x, u, pool)
            for done in range(UNIFORM_CHUNK, sweeps, UNIFORM_CHUNK):
                u = rng.random((min(UNIFORM_CHUNK, sweeps - done), mrf.n_vars))
                sweeps_of(x, u, pool)
            out[c] = x

        if split > 1:  # one large chain (a mission's ground truth): each colour shared among threads
            with ThreadPoolExecutor(max_workers=split) as pool:
                chain(0, pool)
        elif threads <= 1:
            for c in range(count):
                chain(c)
        else:  # the kernel releases the GIL
            with ThreadPoolExecutor(max_workers=threads) as pool:
                list(pool.map(chain, range(count)))
        return out
    return _sample_numpy(mrf, logu, logpair, colours, free, streams, sweeps, clamp, out, start=start)


def _colour_parts(sorted_colours: np.ndarray, parts: int) -> list[list[tuple[int, int]]]:
    """Per colour (in order), its run of ``order`` cut into ``parts`` contiguous ``(start, stop)``."""
    cuts = np.flatnonzero(np.diff(sorted_colours)) + 1
    bounds = np.concatenate([[0], cuts, [len(sorted_colours)]]).astype(int)
    out = []
    for lo, hi in zip(bounds[:-1].tolist(), bounds[1:].tolist()):
        edges = np.linspace(lo, hi, parts + 1).round().astype(int).tolist()
        out.append([(a, b) for a, b in zip(edges[:-1], edges[1:]) if b > a])
    return out


def _sample_numpy(mrf: PairwiseMRF, logu: np.ndarray, logpair: np.ndarray, colours: np.ndarray,
                  free: np.ndarray, streams: list, sweeps: int, clamp: dict[int, int],
                  out: np.ndarray, batch: int = 16, start: str = "random") -> np.ndarray:
    """The same chains, vectorised over the nodes of one colour and over a batch of chains."""
    g = mrf.graph
    n, k = mrf.n_vars, mrf.n_classes
    deg = np.diff(g.ptr)
    dmax = max(int(deg.max()), 1) if len(deg) else 1
    src = np.repeat(np.arange(n), deg)
    pos = np.arange(len(g.nbr)) - g.ptr[src]
    nbr_t = np.zeros((n, dmax), dtype=np.int64)
    slot_l = np.zeros((n, dmax, k, k))  # slot_l[i, c, a, b]: log f(x_i = a, x_nbr = b)
    nbr_t[src, pos] = g.nbr
    fwd = (g.msg_out & 1) == 0
    e = g.msg_out >> 1
    slot_l[src, pos] = np.where(fwd[:, None, None], logpair[e], logpair[e].transpose(0, 2, 1))
    groups = [free[colours[free] == c] for c in np.unique(colours[free])]
    for b0 in range(0, len(streams), batch):
        chains = streams[b0:b0 + batch]
        starts = [_start(rng, mrf, sweeps, clamp, start) for rng in chains]
        x = np.stack([s[0] for s in starts])
        u = np.stack([s[1] for s in starts])
        rows = np.arange(len(chains))[:, None]
        for sw in range(sweeps):
            for nodes in groups:
                lp = np.broadcast_to(logu[nodes], (len(chains), len(nodes), k)).copy()
                for c in range(dmax):
                    xj = x[:, nbr_t[nodes, c]]
                    lp += slot_l[nodes[None, :], c, :, xj]
                p = np.exp(lp - lp.max(axis=2, keepdims=True))
                cum = np.cumsum(p, axis=2)
                thr = u[:, sw, nodes] * cum[:, :, -1]
                pick = (cum <= thr[:, :, None]).sum(axis=2)
                x[rows, nodes[None, :]] = np.minimum(pick, k - 1)
        out[b0:b0 + len(chains)] = x
    return out


def neighbour_agreement(maps: np.ndarray, mrf: PairwiseMRF, axis: int | None = None) -> float:
    """Share of edges whose two plots have the same class, over all maps.

    ``axis`` 0 or 1 keeps only edges along x or along y (needs a field), to see the tillage effect.
    """
    edges = mrf.edges
    if axis is not None:
        if mrf.field is None:
            raise InputError("per-axis agreement needs a model on a field")
        edges = edges[mrf.field.edge_axis == axis]
    maps = np.asarray(maps)
    return float((maps[:, edges[:, 0]] == maps[:, edges[:, 1]]).mean())
