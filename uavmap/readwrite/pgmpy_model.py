"""pgmpy in and out: a :class:`~uavmap.mrf.PairwiseMRF` as a ``DiscreteMarkovNetwork`` and back.

pgmpy is the interchange format and the exact reference of the tests (its VariableElimination on
small models), not the engine. pgmpy is imported only when a conversion is asked for.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.mrf import PairwiseMRF, pad_states


def var_name(i: int) -> str:
    """The pgmpy/UAI-style name of variable ``i``."""
    return f"x{i}"


def to_pgmpy(mrf: PairwiseMRF) -> Any:
    """A pgmpy ``DiscreteMarkovNetwork`` with one unary factor per variable and one per edge.

    Variables are named ``x0 .. x{N-1}`` (:func:`var_name`); states are ``0..K-1``, or each
    variable's own states for a padded model (:attr:`~uavmap.mrf.PairwiseMRF.cards`).
    """
    from pgmpy.factors.discrete import DiscreteFactor
    from pgmpy.models import DiscreteMarkovNetwork

    names = [var_name(i) for i in range(mrf.n_vars)]
    net = DiscreteMarkovNetwork()
    net.add_nodes_from(names)
    net.add_edges_from([(names[i], names[j]) for i, j in mrf.edges.tolist()])
    c = mrf.cardinalities.tolist()
    factors = [DiscreteFactor([names[i]], [c[i]], mrf.unary[i, :c[i]]) for i in range(mrf.n_vars)]
    factors += [DiscreteFactor([names[i], names[j]], [c[i], c[j]], mrf.pairwise[e, :c[i], :c[j]])
                for e, (i, j) in enumerate(mrf.edges.tolist())]
    net.add_factors(*factors)
    return net


def from_pgmpy(net: Any, field: Field | None = None, name: str = "pgmpy") -> PairwiseMRF:
    """A :class:`PairwiseMRF` from a pgmpy ``DiscreteMarkovNetwork`` (or anything with ``nodes()``
    and ``get_factors()``).

    Variable ``i`` is the ``i``-th node in ``net.nodes()`` order. Factors over one or two variables
    are multiplied into the unary and pairwise tables; variables of different cardinalities are
    padded to the largest (see :attr:`~uavmap.mrf.PairwiseMRF.cards`).

    Raises
    ------
    InputError
        On factors over three or more variables.
    """
    nodes = list(net.nodes())
    if not nodes:
        raise InputError("the pgmpy network has no variables")
    index = {v: i for i, v in enumerate(nodes)}
    factors = net.get_factors()
    cards: dict[Any, int] = {}
    for f in factors:
        for v, c in zip(f.variables, f.cardinality):
            if v not in index:
                raise InputError(f"a factor names {v!r}, which is not a node of the network")
            cards[v] = int(c)
    if not cards:
        raise InputError("the pgmpy network has no factors")
    k = max(cards.values())
    own = [cards.get(v, k) for v in nodes]
    unary = np.array([pad_states(np.ones(c), k) for c in own])
    pair: dict[tuple[int, int], np.ndarray] = {}
    for f in factors:
        vals = pad_states(np.asarray(f.values, dtype=np.float64), k)
        idx = [index[v] for v in f.variables]
        if len(idx) == 1:
            unary[idx[0]] *= vals
        elif len(idx) == 2:
            i, j = idx
            if i > j:
                i, j, vals = j, i, vals.T
            pair[(i, j)] = pair.get((i, j), np.ones((k, k))) * vals
        else:
            raise InputError(f"factor over {list(f.variables)} has {len(idx)} variables; "
                             "uavmap models are pairwise")
    for u, v in net.edges():
        i, j = sorted((index[u], index[v]))
        pair.setdefault((i, j), np.ones((k, k)))
    keys = sorted(pair)
    edges = np.array(keys, dtype=np.int64).reshape(-1, 2)
    pairwise = np.array([pair[key] for key in keys]).reshape(-1, k, k)
    return PairwiseMRF(unary, edges, pairwise, field, name, None, tuple(own))
