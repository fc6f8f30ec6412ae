"""Pairwise Markov random fields over the plots of a field (the paper's Eq. 1).

A :class:`PairwiseMRF` is the joint law ``P(x) ∝ prod_i f_i(x_i) prod_(i,j) f_ij(x_i, x_j)`` over ``N``
variables with ``K`` classes ``0..K-1`` (the paper's ``1..K`` minus one). It is plain data: unary
potentials ``(N, K)``, an edge list ``(E, 2)`` and one ``(K, K)`` pairwise table per edge, so a grid is
a special case and any graph (a masked field, a UAI file) is another. Inference lives elsewhere
(:mod:`uavmap.belief`), sampling in :mod:`uavmap.sampling`, files in :mod:`uavmap.readwrite`.

Models come from presets (:func:`m1`, :func:`m2`, :func:`preset`) or from files and pgmpy networks
(:mod:`uavmap.readwrite`: TOML, UAI, pgmpy ``DiscreteMarkovNetwork``; ``load_model`` picks by name).
Those readers are re-exported here for old callers (``uavmap.mrf.to_pgmpy`` still works), lazily,
so this module never imports them.

Examples
--------
>>> from uavmap.field import paper_field
>>> mrf = m1(paper_field())
>>> mrf.n_vars, mrf.n_classes, len(mrf.edges)
(425, 4, 808)
"""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass
from dataclasses import field as dc_field
from functools import cached_property
from typing import Any

import numpy as np

from uavmap.errors import InputError, refuse_beyond_memory
from uavmap.field import Field, paper_field

PRESETS = ("M1", "M2", "M3")
"""Names :func:`load_model` accepts as presets (case-insensitive)."""

HOP_M = 3.0
"""Metres per graph hop for models without field geometry (one paper plot), see :meth:`PairwiseMRF.hops`."""


@dataclass(frozen=True, eq=False)
class PairwiseMRF:
    """A pairwise MRF with ``N`` variables and ``K`` classes.

    Parameters
    ----------
    unary : numpy.ndarray
        ``(N, K)`` non-negative order-1 potentials ``f_i``.
    edges : numpy.ndarray
        ``(E, 2)`` integer pairs ``i < j``, each edge once.
    pairwise : numpy.ndarray
        ``(E, K, K)`` non-negative order-2 potentials; ``pairwise[e, a, b] = f_ij(x_i=a, x_j=b)``
        for ``edges[e] = (i, j)``.
    field : Field, optional
        The plots the variables stand for (variable ``i`` is plot ``i``); ``None`` for abstract
        graphs such as UAI files, where distances fall back to graph hops.
    name : str
        A label for reports.
    source : str, optional
        The file it was read from, for error messages.
    cards : tuple of int, optional
        Each variable's own number of states when they differ (a UAI or pgmpy network with mixed
        cardinalities): variable ``i`` takes ``0..cards[i]-1`` and its states from ``cards[i]`` to
        ``K-1`` are padding, impossible (zero unary potential), so inference never gives them
        probability; :meth:`own_states` trims them from reported tables. ``None``: all ``K``.

    Raises
    ------
    InputError
        On wrong shapes, negative or non-finite potentials, self-loops or repeated edges, or
        padding states with a non-zero potential.
    """

    unary: np.ndarray
    edges: np.ndarray
    pairwise: np.ndarray
    field: Field | None = None
    name: str = "mrf"
    source: str | None = dc_field(default=None, compare=False)
    cards: tuple[int, ...] | None = None

    def __post_init__(self) -> None:
        unary = np.ascontiguousarray(self.unary, dtype=np.float64)
        edges = np.ascontiguousarray(np.asarray(self.edges, dtype=np.int64).reshape(-1, 2))
        pairwise = np.ascontiguousarray(self.pairwise, dtype=np.float64)
        src = self.source
        if unary.ndim != 2 or unary.shape[0] == 0 or unary.shape[1] < 1:
            raise InputError(f"unary potentials must be (N, K) with N >= 1, got shape {unary.shape}", src)
        n, k = unary.shape
        if pairwise.shape != (len(edges), k, k):
            raise InputError(f"pairwise potentials must be ({len(edges)}, {k}, {k}), got {pairwise.shape}",
                             src)
        _check_potential(unary, "unary", src)
        _check_potential(pairwise, "pairwise", src)
        if len(edges):
            if edges.min() < 0 or edges.max() >= n:
                raise InputError(f"an edge names a variable outside 0..{n - 1}", src)
            if np.any(edges[:, 0] == edges[:, 1]):
                raise InputError("an edge joins a variable to itself", src)
            lo, hi = edges.min(axis=1), edges.max(axis=1)
            if len(np.unique(lo * n + hi)) != len(edges):
                raise InputError("an edge appears twice", src)
            flip = edges[:, 0] > edges[:, 1]
            if flip.any():
                edges = np.column_stack([lo, hi])
                pairwise = pairwise.copy()
                pairwise[flip] = pairwise[flip].transpose(0, 2, 1)
        if self.field is not None and self.field.n_plots != n:
            raise InputError(f"the model has {n} variables but the field has {self.field.n_plots} plots",
                             src)
        object.__setattr__(self, "unary", unary)
        object.__setattr__(self, "edges", edges)
        object.__setattr__(self, "pairwise", pairwise)
        object.__setattr__(self, "cards", _check_cards(self.cards, unary, src))
        why = zero_partition(unary, edges, pairwise)
        if why is not None:
            raise InputError(f"the model is infeasible (its partition function is zero): {why}", src)

    @property
    def n_vars(self) -> int:
        """Number of variables (plots) N."""
        return self.unary.shape[0]

    @property
    def n_classes(self) -> int:
        """Number of classes K."""
        return self.unary.shape[1]

    @cached_property
    def neighbours(self) -> tuple[np.ndarray, ...]:
        """Per variable, the sorted array of its neighbours in the graph."""
        adj: list[list[int]] = [[] for _ in range(self.n_vars)]
        for i, j in self.edges.tolist():
            adj[i].append(j)
            adj[j].append(i)
        return tuple(np.array(sorted(a), dtype=np.int64) for a in adj)

    @cached_property
    def graph(self) -> MessageGraph:
        """The directed-message layout used by the inference kernels (built once)."""
        return MessageGraph.of(self.edges, self.n_vars)

    def hops(self, source: int, max_hops: int | None = None) -> np.ndarray:
        """Graph distance (number of edges) from ``source`` to every variable; ``-1`` if unreached.

        Used as the distance for models without field geometry: one hop counts :data:`HOP_M` metres.
        """
        dist = np.full(self.n_vars, -1, dtype=np.int64)
        dist[source] = 0
        frontier = [source]
        d = 0
        while frontier and (max_hops is None or d < max_hops):
            d += 1
            nxt = []
            for u in frontier:
                for v in self.neighbours[u]:
                    if dist[v] < 0:
                        dist[v] = d
                        nxt.append(int(v))
            frontier = nxt
        return dist

    def fingerprint(self) -> str:
        """SHA-256 of the potentials and the edges: equal for models that give the same beliefs.

        The key of the process-wide caches of values that are pure functions of the model (prior
        maps, designs, the tour-or-sweep choice).
        """
        import hashlib

        h = hashlib.sha256()
        for a in (self.unary, self.edges, self.pairwise):
            h.update(np.ascontiguousarray(a).tobytes())
        return h.hexdigest()

    def describe(self) -> str:
        """One line for humans."""
        where = f" on {self.field.describe()}" if self.field is not None else ""
        size = f"{self.n_vars} variables, {self.n_classes} classes, {len(self.edges)} edges"
        if self.cards is not None:
            c = self.cardinalities
            size += f" (variables have {c.min()}-{c.max()} states, padded to {self.n_classes})"
        return f"{self.name}: {size}{where}"

    def with_field(self, field: Field | None) -> PairwiseMRF:
        """The same potentials attached to another (same-size) field."""
        return PairwiseMRF(self.unary, self.edges, self.pairwise, field, self.name, self.source,
                           self.cards)

    @property
    def cardinalities(self) -> np.ndarray:
        """``(N,)`` each variable's own number of states (``K`` everywhere unless padded)."""
        if self.cards is None:
            return np.full(self.n_vars, self.n_classes, dtype=np.int64)
        return np.array(self.cards, dtype=np.int64)

    def own_states(self, table: np.ndarray) -> list[list[float]]:
        """Rows of an ``(N, K)`` table (marginals, say) cut to each variable's own states.

        Examples
        --------
        >>> import numpy as np
        >>> mrf = PairwiseMRF(np.array([[1.0, 1.0, 0.0], [1.0, 2.0, 1.0]]), [[0, 1]],
        ...                   np.ones((1, 3, 3)), cards=(2, 3))
        >>> mrf.own_states(np.array([[0.5, 0.5, 0.0], [0.25, 0.5, 0.25]]))
        [[0.5, 0.5], [0.25, 0.5, 0.25]]
        """
        rows = np.asarray(table, dtype=float).tolist()
        return [row[:c] for row, c in zip(rows, self.cardinalities.tolist())]


def pad_states(values: np.ndarray, k: int) -> np.ndarray:
    """A potential table over ``c <= k`` states per axis, zero-padded to ``k`` per axis.

    The padding states get potential 0: they are impossible, so a model padded to one ``K`` has the
    same law as the original over the original states.

    Examples
    --------
    >>> pad_states(np.array([[1.0, 2.0], [3.0, 4.0]]), 3)
    array([[1., 2., 0.],
           [3., 4., 0.],
           [0., 0., 0.]])
    """
    values = np.asarray(values, dtype=np.float64)
    return np.pad(values, [(0, k - n) for n in values.shape])


def _check_cards(cards: tuple[int, ...] | None, unary: np.ndarray, src: str | None) -> tuple[int, ...] | None:
    """Validate per-variable cardinalities against the padded unary table; ``None`` if all are K."""
    if cards is None:
        return None
    n, k = unary.shape
    c = tuple(int(x) for x in cards)
    if len(c) != n:
        raise InputError(f"cards must give one cardinality per variable ({n}), got {len(c)}", src)
    for i, ci in enumerate(c):
        if not 1 <= ci <= k:
            raise InputError(f"variable {i} has cardinality {ci}, outside 1..{k}", src)
        if np.any(unary[i, ci:] != 0):
            raise InputError(f"variable {i} has {ci} states but a non-zero potential on a padding state",
                             src)
    return None if all(ci == k for ci in c) else c


def _check_potential(values: np.ndarray, what: str, source: str | None) -> None:
    if not np.all(np.isfinite(values)):
        raise InputError(f"{what} potentials contain NaN or infinity", source)
    if np.any(values < 0):
        raise InputError(f"{what} potentials must be non-negative", source)
    if values.size:
        totals = values.reshape(values.shape[0], -1).sum(axis=1)
        if np.any(totals == 0):
            i = int(np.flatnonzero(totals == 0)[0])
            noun = "variable" if what == "unary" else "edge"
            raise InputError(f"{what} potentials of {noun} {i} are all zero: no state is possible", source)


SUPPORT_SWEEPS = 1000
"""Most sweeps :func:`zero_partition` makes (each removes a state or ends it); beyond, it says nothing."""


def zero_partition(unary: np.ndarray, edges: np.ndarray, pairwise: np.ndarray,
                   evidence: dict[int, int] | None = None) -> str | None:
    """Why no joint state has positive probability, if arc consistency shows it; else ``None``.

    A state of a variable is possible only if its unary potential is positive and, for every edge,
    some possible state of the neighbour pairs with it at a positive potential. Removing the states
    that fail until none does (arc consistency, AC-3) and finding a variable with no state left
    proves the partition function zero: no map is possible, and loopy belief propagation would
    still report converged marginals (normalising messages that are all zero). Potentials that
    are all positive (every preset) return at once; the check is sound, not complete (a model
    that passes may still be infeasible in rare cyclic cases).

    Parameters
    ----------
    unary, edges, pairwise : numpy.ndarray
        As :class:`PairwiseMRF` holds them.
    evidence : dict of int to int, optional
        Variables clamped to a class.

    Examples
    --------
    >>> u = np.array([[1.0, 0.0], [1.0, 0.0]])
    >>> zero_partition(u, np.array([[0, 1]]), np.array([[[0.0, 1.0], [1.0, 0.0]]]))
    "variable 0 has no state that its unary and pairwise potentials allow together with its neighbours'"

    """
    if not evidence and unary.min() > 0 and (pairwise.size == 0 or pairwise.min() > 0):
        return None
    possible = unary > 0
    for i, x in (evidence or {}).items():
        keep = possible[i, x]
        possible[i] = False
        possible[i, x] = keep
    empty = np.flatnonzero(~possible.any(axis=1))
    if len(empty):
        what = "the observed class" if evidence and int(empty[0]) in evidence else "any state"
        return f"variable {int(empty[0])} has a unary potential of 0 for {what}"
    if pairwise.size == 0 or pairwise.min() > 0:
        return None  # every pair of states is allowed: the unary potentials alone decide
    allowed = pairwise > 0
    lo, hi = edges[:, 0], edges[:, 1]
    for _ in range(SUPPORT_SWEEPS):
        before = int(possible.sum())
        # a state a of lo keeps a supporter b of hi (and the other way round)
        for this, other, table in ((lo, hi, allowed), (hi, lo, allowed.transpose(0, 2, 1))):
            supported = (table & possible[other][:, None, :]).any(axis=2)
            np.logical_and.at(possible, this, supported)
            empty = np.flatnonzero(~possible.any(axis=1))
            if len(empty):
                return (f"variable {int(empty[0])} has no state that its unary and pairwise potentials "
                        "allow together with its neighbours'")
        if int(possible.sum()) == before:
            break
    else:
        return None
    return _search_for_a_map(possible, edges, allowed)


SEARCH_NODES = 200_000
"""Most assignments :func:`_search_for_a_map` tries before it says nothing (a fraction of a second)."""


def _search_for_a_map(possible: np.ndarray, edges: np.ndarray, allowed: np.ndarray,
                      max_nodes: int = SEARCH_NODES) -> str | None:
    """Look for one map every factor allows, over the edges whose tables hold a zero; say why none.

    Arc consistency misses what only a whole cycle forbids (three plots in a triangle that must
    each differ from their neighbours, with two classes). Only edges with a zero constrain; each
    connected set of them is searched depth first with forward checking, variables in breadth-first
    order. ``None``: a map exists, or the search ran out of ``max_nodes`` (nothing is claimed).
    """
    zero = np.flatnonzero(~allowed.reshape(len(allowed), -1).all(axis=1))
    if not len(zero):
        return None
    nbrs: dict[int, list[tuple[int, np.ndarray]]] = {}
    for e in zero.tolist():
        i, j = int(edges[e, 0]), int(edges[e, 1])
        nbrs.setdefault(i, []).append((j, allowed[e]))
        nbrs.setdefault(j, []).append((i, allowed[e].T))
    dom = possible.copy()
    nodes = 0
    seen: set[int] = set()
    for root in sorted(nbrs):
        if root in seen:
            continue
        order, at = [root], {root: 0}
        seen.add(root)
        for v in order:  # breadth first: each variable next to one already placed
            for u, _ in nbrs[v]:
                if u not in at:
                    at[u] = len(order)
                    order.append(u)
                    seen.add(u)
        choice = [-1] * len(order)
        marks = [0] * len(order)
        trail: list[tuple[int, int]] = []
        pos = 0
        while 0 <= pos < len(order):
            v = order[pos]
            if choice[pos] >= 0:  # undo what the last choice here removed
                while len(trail) > marks[pos]:
                    u, t = trail.pop()
                    dom[u, t] = True
            left = np.flatnonzero(dom[v, choice[pos] + 1:])
            if not len(left):
                choice[pos] = -1
                pos -= 1
                continue
            a = choice[pos] = choice[pos] + 1 + int(left[0])
            nodes += 1
            if nodes > max_nodes:
                return None
            marks[pos] = len(trail)
            ok = True
            for u, table in nbrs[v]:
                if at[u] > pos:
                    gone = np.flatnonzero(dom[u] & ~table[a])
                    dom[u, gone] = False
                    trail.extend((u, int(t)) for t in gone)
                    if not dom[u].any():
                        ok = False
                        break
            if ok:
                pos += 1
                if pos < len(order):
                    choice[pos] = -1
        if pos < 0:
            return (f"no map gives the {len(order)} variables joined by zero pairwise potentials around "
                    f"variable {root} an allowed state each (an exhaustive search)")
    return None


BYTES_PER_ENTRY = 64
"""Memory per potential entry once inferred (tables, messages, window copies), bytes; a low estimate."""

MAX_BETA = 50.0
"""Largest coupling ``|beta|`` a preset takes: ``exp(50)`` products across a node's messages stay finite."""


def check_model_size(n: int, e: int, k: int, source: str | None = None) -> None:
    """Refuse a model of ``n`` variables, ``e`` edges and ``k`` classes that memory cannot hold."""
    refuse_beyond_memory(BYTES_PER_ENTRY * (n * k + e * k * k), f"a model of {n} plots and {k} classes",
                         source, "model.classes")


# ---------------------------------------------------------------------- presets
def distance_potential(beta: float, k: int) -> np.ndarray:
    """The paper's ``(K, K)`` table ``f(a, b) = exp(beta * (1 - |a - b| / K))``."""
    a = np.arange(k)
    return np.exp(beta * (1.0 - np.abs(a[:, None] - a[None, :]) / k))


def m1(field: Field | None = None, beta: float = 2.0, k: int = 4) -> PairwiseMRF:
    """The paper's isotropic model M1: ``log f_ij = beta (1 - |x_i - x_j| / K)``, unary = 1.

    Parameters
    ----------
    field : Field, optional
        Plots to model; the paper's 25 x 17 field by default.
    beta : float
        Spatial coupling (paper: 2).
    k : int
        Number of classes (paper: 4).
    """
    field = field or paper_field()
    _check_params(beta=beta, k=k)
    check_model_size(field.n_plots, len(field.edges), k)
    table = distance_potential(beta, k)
    pairwise = np.broadcast_to(table, (len(field.edges), k, k)).copy()
    return PairwiseMRF(np.ones((field.n_plots, k)), field.edges, pairwise, field, "M1")


def m2(field: Field | None = None, beta_t: float = 4.0, beta_o: float = 1.0, k: int = 4,
       tillage: str = "x") -> PairwiseMRF:
    """The paper's anisotropic model M2: coupling ``beta_t`` along tillage, ``beta_o`` across.

    Parameters
    ----------
    field : Field, optional
        Plots to model; the paper's 25 x 17 field by default.
    beta_t, beta_o : float
        Coupling of edges along the tillage direction and orthogonal to it (paper: 4 and 1).
    k : int
        Number of classes (paper: 4).
    tillage : {"x", "y"}
        Tillage direction: ``"x"`` gives ``beta_t`` to edges along x (same row), ``"y"`` to edges along y.
    """
    field = field or paper_field()
    _check_params(beta=beta_t, k=k, name="beta_t")
    _check_params(beta=beta_o, k=k, name="beta_o")
    check_model_size(field.n_plots, len(field.edges), k)
    if tillage not in ("x", "y"):
        raise InputError(f"tillage must be 'x' or 'y', got {tillage!r}", field="model.tillage")
    along = field.edge_axis == (0 if tillage == "x" else 1)
    pairwise = np.where(along[:, None, None], distance_potential(beta_t, k), distance_potential(beta_o, k))
    return PairwiseMRF(np.ones((field.n_plots, k)), field.edges, pairwise, field, "M2")


M3_BETA = 2.75
"""M3's spatial coupling (stronger than M1's 2: weed patches are more aggregated than M1's maps)."""

M3_ZERO_BONUS = 0.21
"""M3's log unary weight of class 0 (weed-free) over the weedy classes 1..K-1."""

M3_CLASS0_SHARE = (0.58, 0.72)
"""Share of class-0 plots M3's Gibbs maps show on the paper's field (mean over maps ~0.65)."""


def m3(field: Field | None = None, beta: float = M3_BETA, zero_bonus: float = M3_ZERO_BONUS,
       k: int = 4) -> PairwiseMRF:
    """Patchy weeds: mostly weed-free plots with strongly aggregated weedy patches.

    ``log f_i(x_i) = zero_bonus * [x_i = 0]`` and the paper's distance potential
    ``log f_ij = beta (1 - |x_i - x_j| / K)``, with ``beta = 2.75`` and ``zero_bonus = 0.21``: on the
    paper's 25 x 17 field the Gibbs maps have about 65 % of class-0 plots (10-90 % of maps:
    0.52-0.73), 30 % class 1, 6 % class 2, 1 % class 3, and neighbouring plots agree 68 % of the
    time (M1: 46 %). M1 and M2 give the four classes symmetric shares (0.13/0.37/0.37/0.13), which
    favours a uniform lattice; real weed maps are mostly weed-free with aggregated patches whose
    density grows towards their core: weed populations are aggregated at every scale studied, with
    most of a field at zero density (Cardina, Johnson & Sparrow 1997, "The nature and consequence
    of weed spatial distribution", Weed Science 45:364-373; Rew & Cousens 2001, "Spatial
    distribution of weeds in arable crops: are current sampling and analytical methods
    appropriate?", Weed Research 41:1-18), and the MRF weed maps of Bonneau et al. (2014, CSDA 72)
    are of this kind. The class shares are measured, not derived (the model sits near its
    ordering transition, so they move quickly with ``zero_bonus``); the tests check them.

    Parameters
    ----------
    field : Field, optional
        Plots to model; the paper's 25 x 17 field by default.
    beta : float
        Spatial coupling.
    zero_bonus : float
        Log weight of class 0 in every unary potential.
    k : int
        Number of classes.
    """
    field = field or paper_field()
    _check_params(beta=beta, k=k)
    if not (isinstance(zero_bonus, (int, float)) and math.isfinite(zero_bonus)):
        raise InputError(f"zero_bonus must be a finite number, got {zero_bonus!r}", field="model.zero_bonus")
    if abs(zero_bonus) > MAX_BETA:
        raise InputError(f"zero_bonus must be between -{MAX_BETA:g} and {MAX_BETA:g} (a log-potential: "
                         "beyond, class 0 is certain or impossible and exp() overflows)",
                         field="model.zero_bonus")
    check_model_size(field.n_plots, len(field.edges), k)
    unary = np.ones((field.n_plots, k))
    unary[:, 0] = math.exp(zero_bonus)
    pairwise = np.broadcast_to(distance_potential(beta, k), (len(field.edges), k, k)).copy()
    return PairwiseMRF(unary, field.edges, pairwise, field, "M3")


def _check_params(beta: float, k: int, name: str = "beta") -> None:
    if not (isinstance(beta, (int, float)) and not isinstance(beta, bool) and math.isfinite(beta)):
        raise InputError(f"{name} must be a finite number, got {beta!r}", field=f"model.{name}")
    if abs(beta) > MAX_BETA:
        raise InputError(f"{name} must be between -{MAX_BETA:g} and {MAX_BETA:g} (stronger couplings "
                         f"overflow inference), got {beta!r}", field=f"model.{name}")
    if not (isinstance(k, int) and not isinstance(k, bool) and k >= 2):
        raise InputError(f"classes must be an integer >= 2, got {k!r}", field="model.classes")


@dataclass(frozen=True)
class PresetParams:
    """Overrides of the presets' parameters (``None``: the paper's value), an ablation of M1/M2.

    Each preset takes the ones it has (M1 and M3: ``beta``; M2: ``beta_t``, ``beta_o``,
    ``tillage``) and ignores the others, so one setting can be flown on both models.

    Examples
    --------
    >>> PresetParams(beta_t=2.0, beta=1.5).for_preset("M2")
    {'beta_t': 2.0}
    """

    beta: float | None = None
    beta_t: float | None = None
    beta_o: float | None = None
    tillage: str | None = None

    def for_preset(self, name: str) -> dict[str, Any]:
        """The keyword arguments of :func:`preset` ``name`` that are set."""
        keys = {"M1": ("beta",), "M2": ("beta_t", "beta_o", "tillage"), "M3": ("beta",)}.get(name.upper(), ())
        return {k: getattr(self, k) for k in keys if getattr(self, k) is not None}


def preset(name: str, field: Field | None = None, **params: Any) -> PairwiseMRF:
    """A preset model by name (``"M1"``, ``"M2"`` or ``"M3"``, case-insensitive) with optional parameters."""
    key = name.upper()
    if key == "M1":
        return m1(field, **params)
    if key == "M2":
        return m2(field, **params)
    if key == "M3":
        return m3(field, **params)
    raise InputError(f"unknown preset {name!r} (known: {', '.join(PRESETS)})", field="model.preset")


@dataclass(frozen=True)
class MessageGraph:
    """The directed-message layout of a model's graph, shared by the LBP, gain and Gibbs kernels.

    Edge ``e = (i, j)`` carries message ``2e`` from ``i`` to ``j`` and ``2e + 1`` from ``j`` to ``i``.
    Node ``i``'s incident slots are ``ptr[i]:ptr[i+1]``; slot ``s`` names the neighbour ``nbr[s]``,
    the message coming in ``msg_in[s]`` and the one going out ``msg_out[s]``.
    """

    ptr: np.ndarray
    nbr: np.ndarray
    msg_in: np.ndarray
    msg_out: np.ndarray

    @classmethod
    def of(cls, edges: np.ndarray, n: int) -> MessageGraph:
        """Build the layout of ``edges`` over ``n`` nodes (linear time)."""
        e = np.arange(len(edges), dtype=np.int64)
        src = np.concatenate([edges[:, 0], edges[:, 1]])
        dst = np.concatenate([edges[:, 1], edges[:, 0]])
        out = np.concatenate([2 * e, 2 * e + 1])
        order = np.lexsort((dst, src))
        counts = np.bincount(src, minlength=n)
        ptr = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(counts, out=ptr[1:])
        msg_out = out[order].astype(np.int64)
        return cls(ptr, dst[order].astype(np.int64), (msg_out ^ 1).astype(np.int64), msg_out)


def greedy_colouring(mrf: PairwiseMRF) -> np.ndarray:
    """A proper node colouring (no two neighbours share a colour); two colours on a grid.

    Bipartite lattices get the checkerboard ``(col + row) % 2``; other graphs a greedy colouring.
    """
    f = mrf.field
    if f is not None and len(mrf.edges) and np.array_equal(mrf.edges, f.edges):
        return ((f.cols + f.rows) % 2).astype(np.int64)
    colours = np.full(mrf.n_vars, -1, dtype=np.int64)
    for i in range(mrf.n_vars):
        used = {int(colours[j]) for j in mrf.neighbours[i]}
        c = 0
        while c in used:
            c += 1
        colours[i] = c
    return colours


_MOVED = {
    "load_model": "uavmap.readwrite",
    "model_from_dict": "uavmap.readwrite.toml_model",
    "model_from_toml": "uavmap.readwrite.toml_model",
    "model_to_toml": "uavmap.readwrite.toml_model",
    "to_pgmpy": "uavmap.readwrite.pgmpy_model",
    "from_pgmpy": "uavmap.readwrite.pgmpy_model",
    "var_name": "uavmap.readwrite.pgmpy_model",
}
"""Readers and writers that moved to :mod:`uavmap.readwrite`, still importable from here."""


def __getattr__(name: str) -> Any:
    """Re-export :data:`_MOVED` names on first use (a lazy import: no cycle with the readers)."""
    if name in _MOVED:
        return getattr(importlib.import_module(_MOVED[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
