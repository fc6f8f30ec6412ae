"""Adaptive lawnmower: fly the best static design's boustrophedon, adapting it point by point.

The budget-aware tour (:mod:`uavmap.goal_choice`) chases gain across the field and flies about twice
a lattice's metres per observation under the hover cost model. This strategy keeps the lattice's
travel: it starts from the static baseline's design for the budget (:func:`uavmap.design.best_design`,
the same design the ``static`` strategy flies, chosen for ``1 - reserve`` of the budget) and flies
its order, deciding before each observation from the current belief:

- **skip** the next lattice point when its max-marginal is already at least ``skip_conf`` (its
  neighbours' observations settled it); the metres saved join the slack;
- **insert** an extra observation ahead of it: the unobserved plot of highest value per metre of
  detour (value = uncertainty removed around it, :class:`uavmap.goal_choice.Uncertainty`), when its
  detour fits the slack and its value per metre beats the lattice point's own;
- otherwise **observe** the lattice point.

The slack is the budget left minus the energy of the remaining lattice tour and the way home, so the
remaining design can always be finished and every insertion is paid from metres saved (or reserved).
Once the design is done, what is left of the budget goes to the budget-aware tour.

:func:`prior_choice` is how the default ``planning`` strategy picks, before take-off, between this
sweep and the tour: whichever's plan maps drawn from the prior better.

Examples
--------
>>> from uavmap.mission import MissionConfig, run_mission
>>> r = run_mission(MissionConfig(model="M3", seed=3, strategy="planning-sweep", cost_model="hover",
...                               budget_m=1000.0))
>>> r.distance_m <= 1000.0 + 1e-6, len(set(r.observed)) == len(r.observed)
(True, True)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

SKIP_CONF = 0.75
"""A lattice point whose max-marginal reaches this is skipped."""

RESERVE = 0.0
"""Share of the budget kept out of the initial design, for insertions."""


@dataclass
class SweepPlan:
    """The remaining lattice tour and the counts of decisions taken so far."""

    queue: list[int]
    skipped: int = 0
    inserted: int = 0
    log: list[str] = field(default_factory=list)


def tour_left_m(move: Any, centers: np.ndarray, start: tuple[float, float], home: tuple[float, float],
                queue: list[int], obs_cost_m: float) -> float:
    """Energy of flying ``start -> queue -> home`` and observing every plot of ``queue``."""
    pts = np.vstack([np.asarray(start)[None], centers[np.asarray(queue, dtype=np.int64)],
                     np.asarray(home)[None]]) if queue else np.vstack([start, home])
    return float(move.between(pts[:-1], pts[1:]).sum() + obs_cost_m * len(queue))


def next_decision(plan: SweepPlan, marginals: np.ndarray, values: np.ndarray, observed: set[int],
                  move: Any, centers: np.ndarray, position: tuple[float, float], home: tuple[float, float],
                  budget_left_m: float, obs_cost_m: float, skip_conf: float = SKIP_CONF) -> int | None:
    """The next plot to observe (skipping settled lattice points, maybe inserting one); ``None`` when done.

    Parameters
    ----------
    plan : SweepPlan
        The remaining lattice tour; skipped and observed points are removed from it.
    marginals : numpy.ndarray
        ``(N, K)`` current marginals.
    values : numpy.ndarray
        ``(N,)`` what observing each plot is worth now (0 on observed plots).
    observed : set of int
        Plots already observed (never chosen again).
    move : Movement
        The mission's travel cost.
    centers : numpy.ndarray
        ``(N, 2)`` plot centres.
    position, home : tuple of float
        Where the vehicle is and where it must end.
    budget_left_m, obs_cost_m : float
        Energy left (the way home included) and one observation's cost.
    skip_conf : float
        Max-marginal at which a lattice point is skipped.
    """
    conf = marginals.max(axis=1)
    q = plan.queue
    while q and (q[0] in observed or conf[q[0]] >= skip_conf):
        if q[0] not in observed:
            plan.skipped += 1
        q.pop(0)
    if not q:
        return None
    slack = budget_left_m - tour_left_m(move, centers, position, home, q, obs_cost_m)
    p = q[0]
    after = centers[q[1]] if len(q) > 1 else np.asarray(home)
    here_p = move.cost(position, tuple(centers[p]))
    own = here_p + move.cost(tuple(centers[p]), tuple(after)) - move.cost(position, tuple(after)) + obs_cost_m
    if slack > obs_cost_m:
        cand = np.ones(len(values), dtype=bool)
        cand[list(observed)] = False
        cand[q] = False
        idx = np.flatnonzero(cand)
        if len(idx):
            detour = (move.costs_from(position, idx) + move.costs_to(idx, tuple(centers[p])) - here_p
                      + obs_cost_m)
            ratio = np.where(detour <= slack + 1e-9, values[idx] / np.maximum(detour, 1e-9), -np.inf)
            k = int(np.argmax(ratio))
            if np.isfinite(ratio[k]) and ratio[k] > values[p] / max(own, 1e-9):
                plan.inserted += 1
                return int(idx[k])
    q.pop(0)
    return p


def prior_choice(field: Any, mrf: Any, design_plots: list[int], budget_m: float, obs_cost_m: float,
                 movement: Any, start: tuple[float, float], home: tuple[float, float],
                 prior_maps: int) -> tuple[str, float, float]:
    """``"tour"`` or ``"sweep"``: the plan whose prior version maps the field better in expectation.

    Both candidates are scored as static plans, before take-off, on the same ``prior_maps`` maps drawn
    from the model (:data:`uavmap.design.PRIOR_SEED`, never the mission's field): the budget-aware
    tour's first whole-budget plan (:func:`uavmap.goal_choice.plan_tour` from the prior) and the
    static design the sweep flies. Each score is the mean CES of LBP's map from observing the
    plan's plots (:func:`uavmap.design.expected_ces`). On a field of more than
    :data:`uavmap.design.SCORE_MAX_PLOTS` plots both plans are scored, like the designs, on the
    centred window and its maps (drawn once, :func:`uavmap.design.prior_sample`), so the choice
    costs about the same on any field. The tour is chosen only when its plan scores strictly higher:
    the sweep, which keeps the lattice's travel, is the safer default.

    Returns
    -------
    tuple
        ``(choice, tour score, design score)``.
    """
    from uavmap.belief import Belief
    from uavmap.design import SCORE_MAX_PLOTS, WINDOW_MAPS, expected_ces, prior_sample, scoring_window
    from uavmap.goal_choice import Uncertainty, influence_kernel, plan_tour

    u = 1.0 - Belief(mrf, {}).marginals.max(axis=1)
    tour = plan_tour(field, Uncertainty(u, influence_kernel(mrf).matrix(), None), None, start, home,
                     budget_m, obs_cost_m, movement, set())
    window = scoring_window(mrf, SCORE_MAX_PLOTS)
    if window is None:
        maps = prior_sample(mrf, prior_maps)
        t = expected_ces(mrf, tour.plots, maps)
        d = expected_ces(mrf, design_plots, maps)
    else:  # a large field: both plans scored on the design's window and maps (drawn once)
        sub, index = window
        maps = prior_sample(sub, min(prior_maps, WINDOW_MAPS))
        t = expected_ces(sub, [int(index[p]) for p in tour.plots if index[p] >= 0], maps)
        d = expected_ces(sub, [int(index[p]) for p in design_plots if index[p] >= 0], maps)
    return ("tour" if t > d else "sweep"), float(t), float(d)


_CHOICES: dict[tuple[Any, ...], tuple[str, float, float]] = {}


def cached_prior_choice(field: Any, mrf: Any, design_plots: list[int], budget_m: float, obs_cost_m: float,
                        movement: Any, start: tuple[float, float], home: tuple[float, float],
                        prior_maps: int) -> tuple[str, float, float]:
    """:func:`prior_choice`, remembered for the life of the process (a pure function of its arguments)."""
    key = (field.fingerprint(), mrf.fingerprint(), tuple(int(p) for p in design_plots), round(budget_m, 6),
           obs_cost_m, getattr(movement, "key", movement), start, home, prior_maps)
    if key not in _CHOICES:
        _CHOICES[key] = prior_choice(field, mrf, design_plots, budget_m, obs_cost_m, movement, start, home,
                                     prior_maps)
    return _CHOICES[key]
