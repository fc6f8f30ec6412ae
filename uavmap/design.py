"""Static sampling designs: the best regular lattice whose whole tour fits a budget.

A static design is chosen before take-off and never adapts: it is the strongest honest
non-adaptive baseline the adaptive strategies must beat. For a budget ``B`` the candidates are
regular lattices of plots, flown whole as a boustrophedon (never a sweep cut short):

- ``plain``: every ``sx``-th column of every ``sy``-th row;
- ``staggered``: the same with every other lattice row shifted by ``sx / 2``; with ``sx = 2 sy``
  a true checkerboard (``sx = 2, sy = 1``: the plots with ``col + row`` even);

with steps from 1 to 8 plots in quarter steps (:data:`STEPS`; a fractional step rounds each point
to its plot, so the density can match the budget), starting at the field's edge or centred on it,
and each flown in the cheapest of eight boustrophedon orders (along rows or columns, from
either end, first pass either way) from the vehicle's position back home. A design fits ``B`` when
its whole tour, its observations and the way home cost at most ``B``.

Among the designs that fit, :func:`best_design` takes the one with the most plots (cheapest tour on
ties), or, with ``prior`` samples, the one whose map is best in expectation under the prior: the
mean CES over maps drawn from the model (never the mission's own ground truth), each estimated by
LBP from the design's observations. Both are static: nothing observed in flight changes the design.

Examples
--------
>>> from uavmap.field import paper_field
>>> f = paper_field()
>>> d = best_design(f, budget_m=1000.0, obs_cost_m=20.0)
>>> d.cost_m <= 1000.0, len(d.plots) > 20
(True, True)
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

import numpy as np

from uavmap.field import Field
from uavmap.kernels import worker_threads
from uavmap.movement import Movement, MovementLike, as_movement


@dataclass(frozen=True)
class Design:
    """One static design: a lattice and the order its plots are flown in.

    Parameters
    ----------
    kind : str
        ``plain`` or ``staggered``.
    step : tuple of float
        ``(sx, sy)``: plots between lattice columns and between lattice rows (rounded per point).
    offset : tuple of float
        ``(ox, oy)``: column and row of the lattice's first point.
    plots : tuple of int
        The plots in flight order.
    cost_m : float
        Energy of the whole tour from the start point, observations and the way home included.
    """

    kind: str
    step: tuple[float, float]
    offset: tuple[float, float]
    plots: tuple[int, ...]
    cost_m: float

    def describe(self) -> dict[str, Any]:
        """Plain JSON for the journal."""
        return {"kind": self.kind, "step": list(self.step), "offset": list(self.offset),
                "points": len(self.plots), "tour_m": round(self.cost_m, 1)}


STEPS = (1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 7.0, 8.0)
"""Lattice steps (plots) along each axis; fractional steps round each point to its nearest plot, so a
design's density can match the budget instead of jumping from every 2nd to every 3rd plot."""


def _line_of(start: float, step: float, n: int) -> np.ndarray:
    """Plots ``round(start + k step)`` for ``k >= 0`` inside ``0..n-1``."""
    k = np.arange(int(math.ceil((n - start) / step)) + 1)
    idx = np.floor(start + k * step + 0.5).astype(np.int64)
    return np.unique(idx[(idx >= 0) & (idx < n)])


def lattice_points(field: Field, kind: str, sx: float, sy: float, ox: float, oy: float) -> np.ndarray:
    """Boolean ``(height, width)`` mask of a lattice's points (plots of the field only).

    ``plain`` puts points at ``(ox + i sx, oy + j sy)``; ``staggered`` shifts every other lattice
    row by ``sx / 2`` (with ``sx = 2 sy`` a true checkerboard: a square lattice turned 45 degrees).
    """
    return _lattice_mask(field, _present(field), kind, sx, sy, ox, oy)


def _present(field: Field) -> np.ndarray:
    """``(height, width)`` mask of the cells that are plots."""
    return field.to_grid(np.ones(field.n_plots, dtype=bool), fill=False).astype(bool)


def _lattice_mask(field: Field, present: np.ndarray, kind: str, sx: float, sy: float, ox: float,
                  oy: float) -> np.ndarray:
    """:func:`lattice_points` with the plots' mask given (lattice rows of one parity share columns)."""
    if kind not in ("plain", "staggered"):
        raise ValueError(f"unknown lattice kind {kind!r}")
    mask = np.zeros((field.height, field.width), dtype=bool)
    rows = _line(oy, sy, field.height)
    for parity in (0, 1):
        shift = sx / 2 if kind == "staggered" and parity else 0.0
        mask[np.ix_(rows[parity::2], _line((ox + shift) % sx, sx, field.width))] = True
    return mask & present


def _lattice_count(field: Field, kind: str, sx: float, sy: float, ox: float, oy: float) -> int:
    """The points of :func:`_lattice_mask` on a rectangular field, counted from its lines."""
    rows = _line(oy, sy, field.height)
    total = 0
    for parity in (0, 1):
        shift = sx / 2 if kind == "staggered" and parity else 0.0
        total += len(rows[parity::2]) * len(_line((ox + shift) % sx, sx, field.width))
    return total


_LINES: dict[tuple[float, float, int], np.ndarray] = {}


def _line(start: float, step: float, n: int) -> np.ndarray:
    """:func:`_line_of`, remembered (an enumeration asks for the same few lines hundreds of times)."""
    key = (float(start), float(step), int(n))
    if key not in _LINES:
        if len(_LINES) > 4096:
            _LINES.clear()
        _LINES[key] = _line_of(start, step, n)
        _LINES[key].flags.writeable = False
    return _LINES[key]


def lattice_specs(field: Field) -> Iterable[tuple[str, float, float, float, float]]:
    """Every candidate ``(kind, sx, sy, ox, oy)``, each distinct point set once.

    Offsets: the lattice starts at the field's first plot, or is centred on the field.
    """
    for spec, _ in _lattice_masks(field):
        yield spec


def _lattice_masks(field: Field, steps: tuple[float, ...] = STEPS,
                   affordable: tuple[float, float] | None = None, max_points: int | None = None
                   ) -> Iterable[tuple[tuple[str, float, float, float, float], np.ndarray]]:
    """:func:`lattice_specs` (over ``steps``) with each spec's mask (computed once).

    With ``affordable`` (a whole rectangular field, nothing observed: the budget and the observation
    cost), a lattice whose observations alone break the budget, of at most ``max_points``, is left out
    before its mask
    is built: :func:`_fitting` would drop it for its observations alone, and a later lattice of the
    same mask has the same points, so it is dropped too. The same designs, without a field-sized mask
    per lattice (2,000 masks of a million cells on a 100-hectare field).
    """
    seen: set[bytes] = set()
    present = _present(field)
    for sx in steps:
        for sy in steps:
            for kind in ("plain", "staggered"):
                if kind == "staggered" and sx < 2:
                    continue
                oxs = {0.0, ((field.width - 1) % sx) / 2}
                oys = {0.0, ((field.height - 1) % sy) / 2}
                for ox in sorted(oxs):
                    for oy in sorted(oys):
                        if affordable is not None:
                            points = _lattice_count(field, kind, sx, sy, ox, oy)
                            if points and (max_points is None or points <= max_points) and \
                                    affordable[1] * points > affordable[0] + 1e-6:
                                continue
                        mask = _lattice_mask(field, present, kind, sx, sy, ox, oy)
                        key = np.packbits(mask).tobytes()
                        if key in seen or not mask.any():
                            continue
                        seen.add(key)
                        yield (kind, sx, sy, ox, oy), mask


def plot_grid(field: Field) -> np.ndarray:
    """``(height, width)`` plot indices of the field's grid, ``-1`` off the field."""
    return field.to_grid(np.arange(field.n_plots), fill=-1).astype(np.int64)


def boustrophedons(field: Field, mask: np.ndarray, grid: np.ndarray | None = None) -> list[np.ndarray]:
    """The eight boustrophedon orders of a lattice's plots (rows or columns, either end, either way).

    ``grid`` is :func:`plot_grid` of ``field`` when the caller already has it (one per enumeration).
    """
    if grid is None:
        grid = plot_grid(field)
    orders = []
    for transpose in (False, True):
        g = grid.T if transpose else grid
        m = mask.T if transpose else mask
        flat = g[m]  # the lines' plots, line after line
        counts = m.sum(axis=1)
        counts = counts[counts > 0]
        seg = np.repeat(np.arange(len(counts)), counts)
        ends = np.cumsum(counts)
        flipped = flat[(2 * ends - counts - 1)[seg] - np.arange(len(flat))]  # each line reversed in place
        odd = seg % 2 == 1
        forward = (np.where(odd, flipped, flat), np.where(odd, flat, flipped))  # first line either way
        # lines taken from the last one: a forward order flown backwards (which one: the parity of lines)
        even = len(counts) % 2 == 0
        orders += [forward[0], forward[1], forward[0 if even else 1][::-1], forward[1 if even else 0][::-1]]
    return orders


def tour_energy(field: Field, movement: MovementLike, start_xy: tuple[float, float],
                home_xy: tuple[float, float],
                plots: np.ndarray, obs_cost_m: float) -> float:
    """Energy of flying from ``start_xy`` through ``plots`` (observing each) and back home."""
    pts = np.vstack([np.asarray(start_xy)[None], field.centers[np.asarray(plots, dtype=np.int64)],
                     np.asarray(home_xy)[None]])
    legs = as_movement(field, movement).between(pts[:-1], pts[1:])
    return float(legs.sum() + obs_cost_m * len(plots))


def tour_energies(field: Field, movement: MovementLike, start_xy: tuple[float, float],
                  home_xy: tuple[float, float],
                  orders: np.ndarray, obs_cost_m: float) -> np.ndarray:
    """:func:`tour_energy` of each row of ``orders`` (``(R, L)`` plots; the same numbers, in one pass)."""
    r, n = orders.shape
    pts = np.empty((r, n + 2, 2))
    pts[:, 0] = start_xy
    pts[:, 1:-1] = field.centers[orders]
    pts[:, -1] = home_xy
    legs = as_movement(field, movement).between(pts[:, :-1], pts[:, 1:])
    return np.asarray(legs.sum(axis=1) + obs_cost_m * n, dtype=float)


def designs_within(field: Field, budget_m: float, obs_cost_m: float, movement: MovementLike = "direct",
                   start_xy: tuple[float, float] | None = None, home_xy: tuple[float, float] | None = None,
                   observed: Iterable[int] = (), max_points: int | None = None) -> list[Design]:
    """Every lattice design whose whole tour fits ``budget_m``, in its cheapest order.

    Parameters
    ----------
    field : Field
        The plots.
    budget_m : float
        Energy available, the way home included.
    obs_cost_m : float
        Energy of one observation.
    movement : str
        ``direct`` or ``grid`` (see :func:`uavmap.strategies.travel_cost`).
    start_xy, home_xy : tuple of float, optional
        Where the tour starts and ends (default: the field's home plot).
    observed : iterable of int
        Plots already observed: left out of every design (they need no second visit).
    max_points : int, optional
        Designs with more plots are not candidates (``--stop-at``): a design is never cut short.
    """
    hx, hy = field.centers[field.home]
    home = (float(hx), float(hy)) if home_xy is None else home_xy
    start = home if start_xy is None else start_xy
    seen = np.zeros(field.n_plots, dtype=bool)
    seen[list(observed)] = True
    out = _fitting(field, STEPS, budget_m, obs_cost_m, movement, start, home, seen, max_points)
    if not out:  # a large field or a small budget: coarser lattices (never tried when a standard one fits)
        out = _fitting(field, COARSE_STEPS, budget_m, obs_cost_m, movement, start, home, seen, max_points)
    return out


COARSE_STEPS = (10.0, 12.0, 14.0, 16.0, 20.0, 24.0, 28.0, 32.0, 40.0, 48.0, 64.0)
"""Lattice steps tried only when no design of :data:`STEPS` fits (a field far larger than the budget
can sample densely: 200 x 200 plots at 20 km, where every 8th plot is already too many)."""


def _fitting(field: Field, steps: tuple[float, ...], budget_m: float, obs_cost_m: float,
             movement: MovementLike,
             start: tuple[float, float], home: tuple[float, float], seen: np.ndarray,
             max_points: int | None) -> list[Design]:
    """The designs over lattices of ``steps`` that fit (see :func:`designs_within`)."""
    left_grid = field.to_grid(~seen, fill=False).astype(bool)
    grid = plot_grid(field)
    out = []
    whole = field.is_rectangle and not seen.any()
    for spec, mask in _lattice_masks(field, steps, (budget_m, obs_cost_m) if whole else None, max_points):
        points = int(np.count_nonzero(mask & left_grid))
        if points and (max_points is None or points <= max_points) and obs_cost_m * points > budget_m + 1e-6:
            continue  # its observations alone break the budget: it cannot fit (the same answer, sooner)
        orders = np.stack([order[~seen[order]] for order in boustrophedons(field, mask, grid)])
        if orders.shape[1] == 0 or (max_points is not None and orders.shape[1] > max_points):
            continue
        costs = tour_energies(field, movement, start, home, orders, obs_cost_m)
        b = int(np.argmin(costs))  # the first cheapest order
        if costs[b] <= budget_m + 1e-6:
            kind, sx, sy, ox, oy = spec
            out.append(Design(kind, (sx, sy), (ox, oy), tuple(orders[b].tolist()), float(costs[b])))
    return out


def sweep_left(field: Field, budget_m: float, obs_cost_m: float, movement: MovementLike,
               start_xy: tuple[float, float],
               home_xy: tuple[float, float], observed: Iterable[int]) -> Design | None:
    """A boustrophedon over every plot not yet observed, if its whole tour fits ``budget_m``."""
    seen = np.zeros(field.n_plots, dtype=bool)
    seen[list(observed)] = True
    left = int((~seen).sum())
    if left == 0 or budget_m < left * obs_cost_m:
        return None
    best: tuple[float, np.ndarray] | None = None
    for order in boustrophedons(field, field.to_grid(np.ones(field.n_plots, dtype=bool), fill=False)
                                .astype(bool)):
        order = order[~seen[order]]
        cost = tour_energy(field, movement, start_xy, home_xy, order, obs_cost_m)
        if best is None or cost < best[0]:
            best = (cost, order)
    if best is None or best[0] > budget_m + 1e-6:
        return None
    return Design("plain", (1.0, 1.0), (0.0, 0.0), tuple(int(p) for p in best[1]), best[0])


def expected_ces(mrf: Any, plots: Iterable[int], maps: np.ndarray) -> float:
    """Mean CES over ``maps`` of the MPM map estimated by LBP from observing ``plots`` in each."""
    return expected_ces_many(mrf, [plots], maps)[0]


def expected_ces_many(mrf: Any, plot_sets: Iterable[Iterable[int]], maps: np.ndarray) -> list[float]:
    """:func:`expected_ces` of each plot set, on the same ``maps``.

    Each map's LBP run is :class:`uavmap.belief.Belief`'s, bit for bit (:class:`uavmap.belief.ClampedRuns`),
    and each score sums its maps' CES in map order, so the scores are those of one run after another;
    the runs are shared among :func:`uavmap.kernels.worker_threads` threads (the kernel releases
    the GIL). A score
    already computed in this process for the same model, plots and maps is taken up again (the design
    choice and the tour-or-sweep choice score the chosen design on the same maps).
    """
    from uavmap.belief import ClampedRuns

    sets = [np.asarray(list(p), dtype=np.int64) for p in plot_sets]
    base = (mrf.fingerprint(), maps.shape, _digest(maps))
    keys = [base + (idx.tobytes(),) for idx in sets]
    first = {key: i for i, key in reversed(list(enumerate(keys)))}  # each set once, at its first place
    todo = sorted(i for key, i in first.items() if key not in _SCORES)
    if todo:
        runs = ClampedRuns(mrf)

        def ces(task: tuple[int, int]) -> float:
            idx, truth = sets[task[0]], maps[task[1]]
            return float((runs.mpm(idx, truth[idx]) == truth).mean())

        tasks = [(i, m) for i in todo for m in range(len(maps))]
        threads = min(worker_threads(), len(tasks))
        if threads <= 1:
            values = [ces(t) for t in tasks]
        else:
            with ThreadPoolExecutor(max_workers=threads) as pool:
                values = list(pool.map(ces, tasks))
        if len(_SCORES) + len(todo) > SCORE_MEMO:
            _SCORES.clear()
        for n, i in enumerate(todo):
            total = 0.0
            for v in values[n * len(maps):(n + 1) * len(maps)]:
                total += v
            _SCORES[keys[i]] = total / len(maps)
    return [_SCORES[key] for key in keys]


SCORE_MEMO = 4096
"""Scores :func:`expected_ces_many` keeps (then forgets all and starts again): a design choice makes at
most a few dozen."""

_SCORES: dict[tuple[Any, ...], float] = {}


def _digest(a: np.ndarray) -> str:
    """SHA-256 of an array's bytes (a cache key)."""
    import hashlib

    return hashlib.sha256(np.ascontiguousarray(a).tobytes()).hexdigest()


SHORTLIST_SHARE = 0.85
"""Designs with fewer plots than this share of the largest fitting design are not scored."""

PRIOR_SEED = 2_000_003
"""Seed of the prior maps a design is scored on: far from every mission seed (fields are 0..)."""


def best_design(field: Field, budget_m: float, obs_cost_m: float, movement: MovementLike = "direct",
                start_xy: tuple[float, float] | None = None, home_xy: tuple[float, float] | None = None,
                observed: Iterable[int] = (), max_points: int | None = None, mrf: Any | None = None,
                prior_maps: int = 0, shortlist: int = 40) -> Design | None:
    """The design to fly for a budget: the most plots, or the best expected map under the prior.

    Parameters
    ----------
    field, budget_m, obs_cost_m, movement, start_xy, home_xy, observed, max_points
        As :func:`designs_within`.
    mrf : PairwiseMRF, optional
        The model; needed to score designs by expected map quality.
    prior_maps : int
        Maps drawn from the model (seed :data:`PRIOR_SEED`) to score the ``shortlist`` designs with
        the most plots by their mean CES; ``0`` takes the design with the most plots.
    shortlist : int
        How many of the largest designs (at least :data:`SHORTLIST_SHARE` of the most plots) are
        scored.

    Returns
    -------
    Design or None
        ``None`` when no design fits.
    """
    cands = designs_within(field, budget_m, obs_cost_m, movement, start_xy, home_xy, observed, max_points)
    if not cands:
        return None
    cands.sort(key=lambda d: (-len(d.plots), d.cost_m, d.kind, d.step, d.offset))
    if prior_maps <= 0 or mrf is None or len(cands) == 1:
        return cands[0]
    floor = SHORTLIST_SHARE * len(cands[0].plots)
    if field.n_plots > SHORTLIST_FULL_PLOTS:
        shortlist = min(shortlist, WINDOW_SHORTLIST)
    short = [d for d in cands if len(d.plots) >= floor][:shortlist]
    window = scoring_window(mrf, SCORE_MAX_PLOTS)
    if window is None:
        maps = prior_sample(mrf, prior_maps)
        scores = expected_ces_many(mrf, [d.plots for d in short], maps)
    else:
        sub, index = window
        maps = prior_sample(sub, min(prior_maps, WINDOW_MAPS))
        short = short[:WINDOW_SHORTLIST]
        inside = [[int(index[p]) for p in d.plots if index[p] >= 0] for d in short]
        scores = expected_ces_many(sub, inside, maps)
    scored = [(score, -i, d) for i, (score, d) in enumerate(zip(scores, short))]
    return max(scored, key=lambda s: (s[0], s[1]))[2]


SCORE_MAX_PLOTS = 2500
"""Designs are scored on at most this many plots: a larger field scores them on a centred square
window of it (:func:`scoring_window`), so choosing a design costs the same on any field. Fields of up
to this size (the paper's, 50 x 50) are scored whole, as before."""


WINDOW_MAPS = 6
"""At most this many prior maps score designs on a window (a large field's choice before take-off)."""

WINDOW_SHORTLIST = 20
"""At most this many designs are scored on a window, or on a whole field of more than
:data:`SHORTLIST_FULL_PLOTS` plots."""

SHORTLIST_FULL_PLOTS = 1600
"""Fields of up to this many plots (the paper's) score the whole shortlist: on 50 x 50 the first 20
designs chose the same design as 40 on seeds 1-4 in 2.6 s instead of 3.9 s (the issue's 3 s cap on a
decision)."""


_PRIOR_MAPS: dict[tuple[str, int], np.ndarray] = {}


def prior_sample(mrf: Any, count: int) -> np.ndarray:
    """``count`` maps drawn from ``mrf`` with :data:`PRIOR_SEED`, remembered for the life of the process.

    The design choice and the default strategy's tour-or-sweep choice score on the same maps, so
    they are drawn once per model (Gibbs on a 200 x 200 field takes about a second). A pure function
    of the model and ``count``: the cache never changes a map.
    """
    from uavmap.sampling import sample_maps

    key = (mrf.fingerprint(), int(count))
    if key not in _PRIOR_MAPS:
        _PRIOR_MAPS[key] = sample_maps(mrf, count, PRIOR_SEED)
    return _PRIOR_MAPS[key]


def scoring_window(mrf: Any, max_plots: int) -> tuple[Any, np.ndarray] | None:
    """The model restricted to a centred square window of at most ``max_plots`` plots, or ``None``
    when the field is no larger.

    Returns
    -------
    (PairwiseMRF, numpy.ndarray) or None
        The window's model (its own field, plots renumbered) and, per plot of the field, its index in
        the window (-1 outside). A lattice is periodic, so its map quality on the window stands for
        the whole field's.
    """
    from uavmap.mrf import PairwiseMRF

    field: Field = mrf.field
    if field.n_plots <= max_plots:
        return None
    side = max(1, int(math.isqrt(max_plots)))
    c0 = max(0, (field.width - side) // 2)
    r0 = max(0, (field.height - side) // 2)
    keep = (field.cols >= c0) & (field.cols < c0 + side) & (field.rows >= r0) & (field.rows < r0 + side)
    index = np.full(field.n_plots, -1, dtype=np.int64)
    index[keep] = np.arange(int(keep.sum()))
    both = keep[mrf.edges[:, 0]] & keep[mrf.edges[:, 1]]
    sub_field = Field(field.cols[keep] - c0, field.rows[keep] - r0, field.plot_size)
    cards = None if mrf.cards is None else tuple(int(c) for c in np.asarray(mrf.cards)[keep])
    sub = PairwiseMRF(mrf.unary[keep], index[mrf.edges[both]], mrf.pairwise[both], sub_field,
                      f"{mrf.name} window", cards=cards)
    return sub, index


_CACHE: dict[tuple[Any, ...], Design | None] = {}


def cached_best_design(field: Field, budget_m: float, obs_cost_m: float, movement: MovementLike,
                       start_xy: tuple[float, float], home_xy: tuple[float, float], observed: Iterable[int],
                       max_points: int | None, mrf: Any | None, prior_maps: int) -> Design | None:
    """:func:`best_design`, remembered for the life of the process.

    A design is a pure function of its arguments (the prior maps have a fixed seed), so a campaign
    worker flying many fields of one model and budget computes it once; the cache never changes an
    answer. The key holds the field's and the model's fingerprints.
    """
    key = (field.fingerprint(), None if mrf is None else mrf.fingerprint(), round(budget_m, 6), obs_cost_m,
           movement.key if isinstance(movement, Movement) else movement, start_xy, home_xy,
           tuple(sorted(observed)), max_points, prior_maps)
    if key not in _CACHE:
        _CACHE[key] = best_design(field, budget_m, obs_cost_m, movement, start_xy, home_xy, observed,
                                  max_points, mrf, prior_maps)
    return _CACHE[key]


def budget_fits(design: Design, budget_m: float) -> bool:
    """Whether a design's whole tour fits a budget (the property the tests check)."""
    return design.cost_m <= budget_m + 1e-6 and math.isfinite(design.cost_m)
