"""pgmpy in and out: a :class:`~uavmap.mrf.PairwiseMRF` as a ``DiscreteMarkovNetwork`` and back.

pgmpy is the interchange format and the exact reference of the tests (its VariableElimination on
small models), not the engine. pgmpy is imported only when a conversion is asked for.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.mrf import PairwiseMRF


def var_name(i: int) -> str:
    """The pgmpy/UAI-style name of variable ``i``."""
    return f"x{i}"


def to_pgmpy(mrf: PairwiseMRF) -> Any:
    """A pgmpy ``DiscreteMarkovNetwork`` with one unary factor per variable and one per edge.

    Variables are named ``x0 .. x{N-1}`` (:func:`var_name`); states are ``0..K-1``.
    """
    from pgmpy.factors.discrete import DiscreteFactor
    from pgmpy.models import DiscreteMarkovNetwork

    names = [var_name(i) for i in range(mrf.n_vars)]
    net = DiscreteMarkovNetwork()
    net.add_nodes_from(names)
    net.add_edges_from([(names[i], names[j]) for i, j in mrf.edges.tolist()])
    k = mrf.n_classes
    factors = [DiscreteFactor([names[i]], [k], mrf.unary[i]) for i in range(mrf.n_vars)]
    factors += [DiscreteFactor([names[i], names[j]], [k, k], mrf.pairwise[e])
                for e, (i, j) in enumerate(mrf.edges.tolist())]
    net.add_factors(*factors)
    return net


def from_pgmpy(net: Any, field: Field | None = None, name: str = "pgmpy") -> PairwiseMRF:
    """A :class:`PairwiseMRF` from a pgmpy ``DiscreteMarkovNetwork`` (or anything with ``nodes()``
    and ``get_factors()``).

    Variable ``i`` is the ``i``-th node in ``net.nodes()`` order. Factors over one or two variables
    are multiplied into the unary and pairwise tables; every variable must have the same
    cardinality K.

    Raises
    ------
    InputError
        On factors over three or more variables, or mixed cardinalities.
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
    ks = set(cards.values())
    if len(ks) > 1:
        raise InputError(f"variables have different cardinalities {sorted(ks)}; uavmap needs one K")
    if not ks:
        raise InputError("the pgmpy network has no factors")
    k = ks.pop()
    unary = np.ones((len(nodes), k))
    pair: dict[tuple[int, int], np.ndarray] = {}
    for f in factors:
        vals = np.asarray(f.values, dtype=np.float64)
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
    return PairwiseMRF(unary, edges, pairwise, field, name)
