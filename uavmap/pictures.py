"""Expected quality gain of a picture: a camera footprint at an altitude, read by a noisy classifier.

A picture over plot ``c`` from level ``l`` covers the footprint ``F`` (:meth:`CameraModel.footprint`)
and returns one reading ``o_i`` per covered plot, drawn from the level's confusion matrix
``C[t, o] = P(o | x_i = t)``. Its expected quality gain is, over the *score set*
``S = F + ring(F)`` (the covered plots and the plots next to them: the domain's ``covered``),

    G(c, l) = E_o[ sum_{j in S} max_k P(x_j = k | x_A, o) ]  -  sum_{j in S} max_k P(x_j = k | x_A)

the increase of the map quality U (Eq. 2) on S that the picture is expected to bring. With a perfect
one-plot camera this is Eq. 4 with an expectation in place of the paper's optimistic max over
classes, on a radius of one plot.

Approximation (the *star*). The outcome space has ``K^|F|`` readings (4^165 from 40 m), so
``E_o`` is taken plot by plot: plot ``j`` of S is informed by the readings of itself (if covered)
and of its covered 4-neighbours only, these treated as conditionally independent given ``x_j`` (the
Bethe / tree assumption LBP itself makes), with the pairwise conditionals ``P(x_i | x_j)`` of the
current LBP beliefs. Then

    E_j = sum_{o_V} max_k P(x_j = k) prod_{v in V} Lambda_v[k, o_v],
    Lambda_j = C,   Lambda_i = P(x_i | x_j) C  (a neighbour's reading seen through the edge)

enumerated exactly over the at most ``K^5`` readings of the views ``V``. Readings two plots away are
ignored (they are screened by the nearer ones), so the estimate errs low, most for large footprints
on strongly coupled models; with a perfect camera the covered plots are exact. The second source of
error is LBP itself. Measured end to end against exact enumeration of the joint law and of every
reading on small fields (3 x 2 with K = 4, 3 x 3 with K = 3, 4 x 3 with K = 2; M1 and M2;
P(correct) 1 to 0.5; footprints 1 x 1, 3 x 1 and 3 x 3; with and without a hard observation;
``tests/test_pictures.py``): the error per plot of the score set is 0.005-0.02 on 3 x 2 fields and
at most 0.10 (K = 2, M2, a 3 x 3 footprint, perfect camera) on the 4 x 3 one, where small loops
make LBP's pairwise beliefs poorest. :data:`STAR_TOL` is the stated bound.

Examples
--------
>>> from uavmap.belief import Belief
>>> from uavmap.camera import rgb
>>> from uavmap.mrf import m1
>>> g = picture_gains(Belief(m1()), rgb())
>>> g.shape
(4, 425)
>>> bool(g[3].max() > g[0].max() > 0)
True
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from itertools import product
from typing import Any

import numpy as np

from uavmap.belief import Belief
from uavmap.camera import CameraModel
from uavmap.errors import InputError
from uavmap.field import Field

STAR_TOL = 0.11
"""Stated bound on ``|star - exact| / |S|``: the gain's error per plot of the score set, small fields."""

DIRECTIONS = ((-1, 0), (1, 0), (0, -1), (0, 1))
"""The four neighbour directions ``(dcol, drow)``; view bit ``d + 1`` is direction ``d``."""


@dataclass(frozen=True)
class LevelLayout:
    """Every picture of one level on one field, as flat (picture, score plot, view mask) triples.

    ``plot[t]`` is in the score set of the picture centred on ``cand[t]``; ``mask[t]`` has bit 0 set
    when it is covered and bit ``d + 1`` when its neighbour in direction ``d`` is covered.
    """

    cand: np.ndarray
    plot: np.ndarray
    mask: np.ndarray


def neighbour_table(field: Field) -> np.ndarray:
    """``(N, 4)`` the neighbour of each plot in each of :data:`DIRECTIONS`, ``-1`` if none."""
    out = np.full((field.n_plots, 4), -1, dtype=np.int64)
    for d, (dc, dr) in enumerate(DIRECTIONS):
        for i in range(field.n_plots):
            j = field.index(int(field.cols[i]) + dc, int(field.rows[i]) + dr)
            out[i, d] = -1 if j is None else j
    return out


def score_set(field: Field, footprint: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The score set of a footprint (covered plots and their 4-neighbours) and each one's view mask."""
    nb = _cached(field, "nbr", lambda: neighbour_table(field))
    inside = np.zeros(field.n_plots, dtype=bool)
    inside[footprint] = True
    mask = inside.astype(np.int64)
    for d in range(4):
        j = nb[:, d]
        mask |= np.where((j >= 0) & inside[np.maximum(j, 0)], 1 << (d + 1), 0)
    plots = np.flatnonzero(mask)
    return plots, mask[plots]


def level_layout(field: Field, camera: CameraModel, level: int) -> LevelLayout:
    """The (cached) :class:`LevelLayout` of every picture centre of ``level`` on ``field``."""

    def build() -> LevelLayout:
        cand, plots, masks = [], [], []
        for c in range(field.n_plots):
            s, m = score_set(field, camera.footprint(field, c, level))
            cand.append(np.full(len(s), c, dtype=np.int64))
            plots.append(s)
            masks.append(m)
        return LevelLayout(np.concatenate(cand), np.concatenate(plots), np.concatenate(masks))

    return _cached(field, ("layout", id(camera), level), build, keep=camera)


_CACHE: weakref.WeakKeyDictionary[Field, dict[object, tuple[object, Any]]] = weakref.WeakKeyDictionary()
"""Per field, values derived from its geometry (kept as long as the field lives, not written into it)."""


def _cached(field: Field, key: object, build, keep: object = None):  # type: ignore[no-untyped-def]
    """A value cached for the field; ``keep`` pins the object ``key`` names (a camera, by id)."""
    cache = _CACHE.setdefault(field, {})
    hit = cache.get(key)
    if hit is None or hit[0] is not keep:
        hit = (keep, build())
        cache[key] = hit
    return hit[1]


def _edge_lookup(field: Field, edges: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(N, 4)`` edge id of each plot's neighbour link and whether the plot is the edge's first end."""
    nb = _cached(field, "nbr", lambda: neighbour_table(field))
    index = {(int(u), int(v)): e for e, (u, v) in enumerate(edges)}
    eid = np.full(nb.shape, -1, dtype=np.int64)
    first = np.zeros(nb.shape, dtype=bool)
    for j, d in zip(*np.nonzero(nb >= 0)):
        i = int(nb[j, d])
        if (int(j), i) in index:
            eid[j, d], first[j, d] = index[(int(j), i)], True
        else:
            eid[j, d] = index[(i, int(j))]
    return eid, first


def neighbour_conditionals(belief: Belief) -> np.ndarray:
    """``(N, 4, K, K)`` ``P(x_i = t | x_j = k)`` at ``[j, d, k, t]`` for the neighbour ``i`` of ``j``
    in direction ``d``, from the LBP pairwise beliefs (uniform rows where ``j`` has none)."""
    mrf = belief.mrf
    field = mrf.field
    if field is None:
        raise InputError("picture gains need a model on a field (plot geometry)", mrf.source)
    k = mrf.n_classes
    eid, first = _cached(field, "edges", lambda: _edge_lookup(field, mrf.edges))
    pair = belief.pair_marginals()  # [e, a, b] = P(x_u = a, x_v = b) for edges[e] = (u, v)
    joint = pair[np.maximum(eid, 0)]  # (N, 4, K, K)
    joint = np.where(first[:, :, None, None], joint, joint.transpose(0, 1, 3, 2))
    pj = joint.sum(axis=3, keepdims=True)
    return np.divide(joint, pj, out=np.full_like(joint, 1.0 / k), where=pj > 0)


def star_expectation(prior: np.ndarray, views: list[np.ndarray]) -> np.ndarray:
    """``E_j = sum_o max_k prior[j, k] prod_v views[v][j, k, o_v]`` by enumerating the readings.

    Parameters
    ----------
    prior : numpy.ndarray
        ``(n, K)`` current marginals of the plots.
    views : list of numpy.ndarray
        Each ``(n, K, K)``: ``P(reading o | x_j = k)`` of one view.
    """
    acc = prior[:, :, None]
    for lam in views:
        acc = (acc[:, :, :, None] * lam[:, :, None, :]).reshape(len(prior), prior.shape[1], -1)
    return acc.max(axis=1).sum(axis=1)


def picture_gains(belief: Belief, camera: CameraModel, levels: list[int] | None = None,
                  seen: np.ndarray | None = None) -> np.ndarray:
    """``(L, N)`` star-approximated expected quality gain of a picture over each plot from each level.

    Parameters
    ----------
    belief : Belief
        The current posterior (hard and soft evidence); left unchanged.
    camera : CameraModel
        Footprints and confusion matrices.
    levels : list of int, optional
        Only these levels (others are NaN); default all.
    seen : numpy.ndarray, optional
        ``(L, N)`` plots already read from each level: their readings from that level are no
        news (the camera reads a plot the same again), so they are left out of the views.
    """
    mrf = belief.mrf
    field = mrf.field
    if field is None:
        raise InputError("picture gains need a model on a field (plot geometry)", mrf.source)
    marg = belief.marginals
    base = marg.max(axis=1)
    cond = neighbour_conditionals(belief)
    out = np.full((camera.n_levels, mrf.n_vars), np.nan)
    for lv in range(camera.n_levels) if levels is None else levels:
        lay = level_layout(field, camera, lv)
        conf = camera.confusion(lv, mrf.n_classes)
        lam = cond @ conf  # (N, 4, K, K): a neighbour's reading seen through the edge
        mask = lay.mask
        if seen is not None and seen[lv].any():
            nb = _cached(field, "nbr", lambda: neighbour_table(field))
            old = seen[lv].astype(np.int64)
            for d in range(4):
                old |= np.where((nb[:, d] >= 0) & seen[lv][np.maximum(nb[:, d], 0)], 1 << (d + 1), 0)
            mask = mask & ~old[lay.plot]
        value = np.zeros(len(lay.plot))
        for m in np.unique(mask).tolist():
            if m == 0:
                continue
            rows = np.flatnonzero(mask == m)
            js, inv = np.unique(lay.plot[rows], return_inverse=True)
            views = ([np.broadcast_to(conf, (len(js),) + conf.shape)] if m & 1 else []) + \
                [lam[js, d] for d in range(4) if m >> (d + 1) & 1]
            value[rows] = (star_expectation(marg[js], views) - base[js])[inv]
        out[lv] = np.bincount(lay.cand, weights=value, minlength=mrf.n_vars)
    return out


def exact_picture_gain(belief: Belief, camera: CameraModel, plot: int, level: int,
                       max_states: int = 1 << 16) -> float:
    """The exact expected quality gain of one picture, by enumerating the joint law and the readings.

    The slow reference for :func:`picture_gains` on small fields (``K^N <= max_states``): the
    joint law is the model with the belief's unary potentials (its hard and soft evidence folded in).
    """
    mrf = belief.mrf
    field = mrf.field
    if field is None:
        raise InputError("picture gains need a model on a field (plot geometry)", mrf.source)
    n, k = mrf.n_vars, mrf.n_classes
    if k ** n > max_states:
        raise InputError(f"{k}^{n} states is too many to enumerate (max {max_states})", field="field")
    conf = camera.confusion(level, k)
    fp = camera.footprint(field, plot, level)
    s_plots, _ = score_set(field, fp)
    states = np.array(list(product(range(k), repeat=n)), dtype=np.int64)  # (K^N, N)
    logp = np.log(np.clip(belief.unary[np.arange(n), states], 1e-300, None)).sum(axis=1)
    for e, (u, v) in enumerate(mrf.edges):
        logp += np.log(np.clip(mrf.pairwise[e][states[:, u], states[:, v]], 1e-300, None))
    p = np.exp(logp - logp.max())
    p /= p.sum()
    readings = np.array(list(product(range(k), repeat=len(fp))), dtype=np.int64)  # (K^F, F)
    lik = np.ones((len(readings), len(states)))
    for col, i in enumerate(fp.tolist()):
        lik *= conf[states[:, i]][:, readings[:, col]].T
    joint = lik * p[None, :]  # P(o, x)
    after = 0.0
    before = 0.0
    for j in s_plots.tolist():
        onehot = states[:, j][:, None] == np.arange(k)[None, :]
        pk = joint @ onehot  # (K^F, K): P(o, x_j = k)
        after += float(pk.max(axis=1).sum())
        before += float((p @ onehot).max())
    return after - before
