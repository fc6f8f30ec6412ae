"""A mission's first planning episode, for ``uavmap pddl`` and ``uavmap bench planners``.

It sits above the PDDL layer: goals come from the belief and the expected quality gain, then the
episode is handed to :mod:`uavmap.pddl` as a plain :class:`~uavmap.pddl.episode.EpisodeState`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from uavmap.belief import Belief
from uavmap.camera import CameraModel
from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.gains import best_plots, expected_gains
from uavmap.pddl.altitude import AltitudeEpisode
from uavmap.pddl.episode import EpisodeState
from uavmap.readwrite import load_model


def first_episode(model: str, seed: int = 0, n_goals: int = 21, budget_m: float = 4500.0,
                  field: Field | None = None) -> tuple[Field, EpisodeState]:
    """A mission's first planning episode: goals by expected quality gain from the belief layer.

    Seed 0 is the prior, from home. Seed ``s > 0`` first observes five random plots (classes drawn
    from their marginals, seeded) and starts from the last one, so seeds give different episodes.

    Parameters
    ----------
    model : str
        ``M1``, ``M2``, a TOML or a ``.uai`` file (:func:`uavmap.readwrite.load_model`).
    seed : int
        See above.
    n_goals : int
        Goal plots, highest gain first.
    budget_m : float
        Flight budget of the episode.
    field : Field, optional
        The field for a preset model (default: the paper's).
    """
    fld, belief, position = _start(model, field, seed, n_goals)
    observed = set(belief.evidence)
    goals = best_plots(expected_gains(belief), fld, observed, n_goals)
    return fld, EpisodeState(position, fld.home, [int(g) for g in goals], observed, budget_m)


def _start(model: str, field: Field | None, seed: int, n_goals: int) -> tuple[Field, Belief, int]:
    """The field, the seeded belief and the UAV's plot a first episode starts from (inputs checked)."""
    if n_goals < 1:
        raise InputError(f"--goals must be at least 1, got {n_goals}", field="--goals")
    mrf = load_model(model, field)
    fld = mrf.field if getattr(mrf, "field", None) is not None else field
    if fld is None:
        raise InputError("the model has no field geometry to plan over", model)
    if n_goals > fld.n_plots:  # as gains --n and mission --n refuse it, not capped silently
        raise InputError(f"must be at most the field's {fld.n_plots} plots, got {n_goals}", field="--goals")
    belief, position = _seeded_belief(mrf, fld, seed)
    return fld, belief, position


def _seeded_belief(mrf: Any, fld: Field, seed: int) -> tuple[Belief, int]:
    """The prior belief and home (seed 0), or five seeded observations and the last one's plot."""
    belief = Belief(mrf)
    position = fld.home
    if seed:
        rng = np.random.default_rng(seed)
        plots = rng.choice(fld.n_plots, size=min(5, fld.n_plots), replace=False)
        for i in plots:
            p = belief.marginals[int(i)]
            belief.observe(int(i), int(rng.choice(len(p), p=p / p.sum())))
        position = int(plots[-1])
    return belief, position


def first_picture_episode(model: str, camera: CameraModel, seed: int = 0, n_goals: int = 8,
                          budget_m: float = 4500.0, obs_cost_m: float = 20.0, movement: str = "direct",
                          field: Field | None = None) -> tuple[Field, AltitudeEpisode]:
    """The first planned episode of a mission with a camera with altitudes (``uavmap pddl --camera``).

    The belief is :func:`first_episode`'s (seed 0: the prior, from home at the lowest level); the
    goals are the pictures ``(plot, level)`` the altitude-choice planner would pick there
    (:func:`uavmap.mission.strategies.pick_pictures`: expected gain per metre, footprints of one
    level apart, the way home kept).
    """
    from uavmap.mission.strategies import pick_pictures
    from uavmap.movement import Movement, plot_xy
    from uavmap.pictures import picture_gains

    fld, belief, position = _start(model, field, seed, n_goals)
    seen = np.zeros((camera.n_levels, fld.n_plots), dtype=bool)
    seen[0, list(belief.evidence)] = True  # the seeded observations: read from the lowest level
    gains = picture_gains(belief, camera, seen=seen)
    goals = pick_pictures(gains, fld, camera, Movement(fld, movement), plot_xy(fld, position), 0,
                          plot_xy(fld, fld.home), budget_m, obs_cost_m, n_goals)
    if not goals:
        raise InputError(f"no picture fits a budget of {budget_m:g} m", field="--budget")
    return fld, AltitudeEpisode(position, 0, fld.home, goals, budget_m)
