"""Pairwise Markov random fields over the plots of a field (the paper's Eq. 1).

A :class:`PairwiseMRF` is the joint law ``P(x) ∝ prod_i f_i(x_i) prod_(i,j) f_ij(x_i, x_j)`` over ``N``
variables with ``K`` classes ``0..K-1`` (the paper's ``1..K`` minus one). It is plain data: unary
potentials ``(N, K)``, an edge list ``(E, 2)`` and one ``(K, K)`` pairwise table per edge, so a grid is
a special case and any graph (a masked field, a UAI file) is another. Inference lives elsewhere
(:mod:`uavmap.belief`), sampling in :mod:`uavmap.sampling`, the UAI format in :mod:`uavmap.uai`.

Models come from presets (:func:`m1`, :func:`m2`), from a TOML file (:func:`model_from_toml`), from a
pgmpy ``DiscreteMarkovNetwork`` (:func:`from_pgmpy`) or from a UAI file; :func:`load_model` picks by name.

Examples
--------
>>> from uavmap.field import paper_field
>>> mrf = m1(paper_field())
>>> mrf.n_vars, mrf.n_classes, len(mrf.edges)
(425, 4, 808)
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from dataclasses import field as dc_field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field, field_from_dict, paper_field, read_toml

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

    Raises
    ------
    InputError
        On wrong shapes, negative or non-finite potentials, self-loops or repeated edges.
    """

    unary: np.ndarray
    edges: np.ndarray
    pairwise: np.ndarray
    field: Field | None = None
    name: str = "mrf"
    source: str | None = dc_field(default=None, compare=False)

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

    def describe(self) -> str:
        """One line for humans."""
        where = f" on {self.field.describe()}" if self.field is not None else ""
        size = f"{self.n_vars} variables, {self.n_classes} classes, {len(self.edges)} edges"
        return f"{self.name}: {size}{where}"

    def with_field(self, field: Field | None) -> PairwiseMRF:
        """The same potentials attached to another (same-size) field."""
        return PairwiseMRF(self.unary, self.edges, self.pairwise, field, self.name, self.source)


def _check_potential(values: np.ndarray, what: str, source: str | None) -> None:
    if not np.all(np.isfinite(values)):
        raise InputError(f"{what} potentials contain NaN or infinity", source)
    if np.any(values < 0):
        raise InputError(f"{what} potentials must be non-negative", source)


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
    _check_params(beta=beta_t, k=k)
    _check_params(beta=beta_o, k=k)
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
    unary = np.ones((field.n_plots, k))
    unary[:, 0] = math.exp(zero_bonus)
    pairwise = np.broadcast_to(distance_potential(beta, k), (len(field.edges), k, k)).copy()
    return PairwiseMRF(unary, field.edges, pairwise, field, "M3")


def _check_params(beta: float, k: int) -> None:
    if not (isinstance(beta, (int, float)) and not isinstance(beta, bool) and math.isfinite(beta)):
        raise InputError(f"beta must be a finite number, got {beta!r}", field="model.beta")
    if not (isinstance(k, int) and not isinstance(k, bool) and k >= 2):
        raise InputError(f"classes must be an integer >= 2, got {k!r}", field="model.classes")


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


# ---------------------------------------------------------------------- TOML
_PRESET_KEYS = {"M1": {"beta": float, "classes": int}, "M2": {"beta_t": float, "beta_o": float,
                                                             "classes": int, "tillage": str},
                "M3": {"beta": float, "zero_bonus": float, "classes": int}}


def model_from_dict(d: dict[str, Any], field: Field, source: str | None = None,
                    text: str | None = None) -> PairwiseMRF:
    """Build a model from a ``[model]`` table over ``field`` (see :func:`model_from_toml` for keys)."""

    def err(msg: str, key: str) -> InputError:
        return InputError(msg, source, _key_line(text, "model", key), f"model.{key}")

    name = str(d.get("name", d.get("preset", "model")))
    if "preset" in d:
        p = str(d["preset"]).upper()
        if p not in _PRESET_KEYS:
            raise err(f"unknown preset {d['preset']!r} (known: {', '.join(PRESETS)})", "preset")
        params: dict[str, Any] = {}
        for key, value in d.items():
            if key in ("preset", "name"):
                continue
            if key not in _PRESET_KEYS[p]:
                raise err(f"unknown key for preset {p} (known: {', '.join(_PRESET_KEYS[p])})", key)
            want = _PRESET_KEYS[p][key]
            ok = isinstance(value, want) or (want is float and isinstance(value, int))
            if not ok or isinstance(value, bool):
                raise err(f"must be a {want.__name__}, got {value!r}", key)
            params["k" if key == "classes" else key] = value
        try:
            mrf = preset(p, field, **params)
        except InputError as e:
            key = (e.field or "model.x").split(".")[-1]
            raise InputError(e.message, source, _key_line(text, "model", key), e.field) from None
        return PairwiseMRF(mrf.unary, mrf.edges, mrf.pairwise, field, name, source)

    known = {"name", "classes", "unary", "pairwise", "pairwise_x", "pairwise_y"}
    for key in d:
        if key not in known:
            raise err(f"unknown key (known: preset, {', '.join(sorted(known))})", key)
    if "classes" not in d:
        raise InputError("give a preset or the number of classes", source, None, "model.classes")
    k = d["classes"]
    if not isinstance(k, int) or isinstance(k, bool) or k < 2:
        raise err(f"classes must be an integer >= 2, got {k!r}", "classes")
    n = field.n_plots
    unary = np.ones((n, k))
    if "unary" in d:
        u = _table(d["unary"], "unary", err)
        if u.shape == (k,):
            unary = np.broadcast_to(u, (n, k)).copy()
        elif u.shape == (n, k):
            unary = u
        else:
            raise err(f"unary must be a list of {k} numbers or {n} lists of {k}, got shape {u.shape}",
                      "unary")
    tables = {}
    for key in ("pairwise", "pairwise_x", "pairwise_y"):
        if key in d:
            t = _table(d[key], key, err)
            if t.shape != (k, k):
                raise err(f"must be a {k} x {k} table, got shape {t.shape}", key)
            tables[key] = t
    if "pairwise" in tables and len(tables) > 1:
        raise err("give pairwise, or pairwise_x and pairwise_y, not both", "pairwise")
    if "pairwise" in tables:
        pairwise = np.broadcast_to(tables["pairwise"], (len(field.edges), k, k)).copy()
    elif len(tables) == 2:
        along_x = (field.edge_axis == 0)[:, None, None]
        pairwise = np.where(along_x, tables["pairwise_x"], tables["pairwise_y"])
    else:
        raise InputError("give pairwise (a K x K table) or both pairwise_x and pairwise_y", source,
                         None, "model.pairwise")
    return PairwiseMRF(unary, field.edges, pairwise, field, name, source)


def _table(value: Any, key: str, err: Any) -> np.ndarray:
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise err("must be a list (of lists) of numbers", key) from None
    if not np.all(np.isfinite(arr)):
        raise err("contains NaN or infinity", key)
    if np.any(arr < 0):
        raise err("potentials must be non-negative", key)
    return arr


def _key_line(text: str | None, table: str, key: str) -> int | None:
    """Best-effort 1-based line of ``key = ...`` inside ``[table]`` of a TOML text."""
    if text is None:
        return None
    current = None
    for n, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        m = re.match(r"^\[\s*([^\]]+?)\s*\]", s)
        if m:
            current = m.group(1)
        elif current == table and re.match(rf"^{re.escape(key)}\s*=", s):
            return n
    return None


def model_from_toml(path: str | Path, field: Field | None = None) -> PairwiseMRF:
    """Read a model from a TOML file with a ``[field]`` and an optional ``[model]`` table.

    ``[field]`` is what :func:`uavmap.field.load_field` reads (it may be omitted if ``field`` is
    given). ``[model]`` is either a preset, ``preset = "M1"`` (keys ``beta``, ``classes``) or
    ``preset = "M2"`` (``beta_t``, ``beta_o``, ``classes``, ``tillage = "x" | "y"``), or your own
    potentials (values, not logs, non-negative): ``classes = K``; ``unary`` a list of K numbers
    (every plot) or N lists of K; ``pairwise`` a K x K table for every edge, or ``pairwise_x`` and
    ``pairwise_y`` for edges along x and along y. Without ``[model]`` the model is M1.
    """
    p = Path(path)
    data = read_toml(p)
    text = p.read_text()
    if "field" in data:
        if not isinstance(data["field"], dict):
            raise InputError("[field] must be a table", p, _key_line(text, "", "field"), "field")
        field = field_from_dict(data["field"], str(p))
    elif field is None:
        raise InputError("no [field] table", p)
    model = data.get("model", {"preset": "M1"})
    if not isinstance(model, dict):
        raise InputError("[model] must be a table", p, None, "model")
    return model_from_dict(model, field, str(p), text)


def model_to_toml(mrf: PairwiseMRF) -> str:
    """A TOML text (``[field]`` + ``[model]``) that :func:`model_from_toml` reads back.

    Needs a field whose edges carry at most two distinct tables, one per axis, and a shared unary
    (the case of every preset); other models are better written as UAI (:mod:`uavmap.uai`).
    """
    if mrf.field is None:
        raise InputError("a model without a field cannot be written as TOML; write UAI instead")
    f = mrf.field
    lines = ["[field]"]
    for key, value in f.to_dict().items():
        if key != "geo":
            lines.append(f"{key} = {_toml_value(value)}")
    if f.geo is not None:
        lines += ["", "[field.geo]", f"lat = {f.geo.lat!r}", f"lon = {f.geo.lon!r}",
                  f"heading = {f.geo.heading_deg!r}", f"alt = {f.geo.alt_m!r}"]
    lines += ["", "[model]", f"name = {_toml_value(mrf.name)}", f"classes = {mrf.n_classes}"]
    if np.allclose(mrf.unary, mrf.unary[0]):
        lines.append(f"unary = {_toml_value(mrf.unary[0].tolist())}")
    else:
        lines.append(f"unary = {_toml_value(mrf.unary.tolist())}")
    axis = f.edge_axis
    tx = mrf.pairwise[axis == 0]
    ty = mrf.pairwise[axis == 1]
    if (len(tx) and not np.allclose(tx, tx[0])) or (len(ty) and not np.allclose(ty, ty[0])):
        raise InputError("edge potentials differ within an axis: write the model as UAI instead")
    if len(tx) and len(ty) and not np.allclose(tx[0], ty[0]):
        lines.append(f"pairwise_x = {_toml_value(tx[0].tolist())}")
        lines.append(f"pairwise_y = {_toml_value(ty[0].tolist())}")
    else:
        lines.append(f"pairwise = {_toml_value((tx if len(tx) else ty)[0].tolist())}")
    return "\n".join(lines) + "\n"


def _toml_value(v: Any) -> str:
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    return str(v)


# ---------------------------------------------------------------------- pgmpy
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


# ---------------------------------------------------------------------- one entry point
def load_model(spec: str, field: Field | None = None) -> PairwiseMRF:
    """A model from a preset name, a TOML file or a UAI file.

    Parameters
    ----------
    spec : str
        ``"M1"`` / ``"M2"`` (on ``field``, or the paper's field), a ``.toml`` file with ``[field]``
        and ``[model]`` (:func:`model_from_toml`), or a ``.uai`` file (:func:`uavmap.uai.read_uai`).
    field : Field, optional
        Field for presets, or for a TOML file without ``[field]``.

    Raises
    ------
    InputError
        If ``spec`` is none of these, or the file is bad.
    """
    if spec.upper() in PRESETS:
        return preset(spec, field)
    p = Path(spec)
    suffix = p.suffix.lower()
    if suffix == ".uai":
        from uavmap.uai import read_uai

        mrf = read_uai(p)
        return mrf.with_field(field) if field is not None else mrf
    if suffix == ".toml":
        return model_from_toml(p, field)
    raise InputError(f"unknown model {spec!r}: give a preset ({', '.join(PRESETS)}), a .toml or a .uai file")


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
