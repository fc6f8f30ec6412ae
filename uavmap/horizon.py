"""How many goals one planning episode may have: sized by the budget and a planning-time target.

The paper gives every episode n = 5 % of the plots as goals (21 of 425). On a real field that is
500 goals for 10,000 plots while the budget affords about 250 observations, and the episode's
problem grows with the square of its goals (every pair of goals is a move). A UAV replans in
flight, so an episode's planning should take about the time of flying a few plots. The horizon
here is receding: plan the next k goals well, fly them, replan, with

    k = min(observations the remaining budget affords, goals planned within the time target)

so k does not grow with the field. The planning strategy
(:meth:`uavmap.mission.strategies.PlanningStrategy.receding`) still chooses the paper's pool of
goals by gain (5 % of the plots, dense enough for short legs) and gives the episode the first k of
them in nearest-neighbour order from the UAV. The paper's rule stays available
(``--horizon paper``: all of the pool in every episode).

Examples
--------
>>> goal_horizon(4500.0, 20.0, 8.0)
20
>>> goal_horizon(100.0, 20.0, 5.0)
4
>>> goal_horizon(4500.0, 20.0, 8.0, time_target_s=0.25)
10
"""

from __future__ import annotations

import math

HORIZONS = ("budget", "paper")
"""Goal horizons: ``budget`` (:func:`goal_horizon`) or ``paper`` (5 % of the plots)."""

MAX_SECONDS = 86400.0
"""Longest planning-time target and planner time limit: a day (longer ones overflow the goal count
of :func:`goals_within_time` and the engines' timers, and no mission waits that long)."""

SECONDS_PER_GOAL_PAIR = 1.0 / 400.0
"""Planning seconds per squared goal count of one episode (objects, moves and the plan check grow
with the pairs of goals), measured with our SIW engine on the direct movement model on this
project's 2-core machine under load: 20 goals plan in about 1 s, 10 in about 0.25 s."""


def goals_within_time(time_target_s: float, seconds_per_pair: float = SECONDS_PER_GOAL_PAIR) -> int:
    """The most goals an episode can have for its planning to stay within ``time_target_s``.

    Parameters
    ----------
    time_target_s : float
        Planning-time target of one episode, seconds (``inf``: no cap).
    seconds_per_pair : float
        Planning seconds per squared goal count (:data:`SECONDS_PER_GOAL_PAIR`).

    Returns
    -------
    int
        At least 1.
    """
    if not time_target_s > 0:
        return 1
    if math.isinf(time_target_s):
        return 1 << 30
    return max(1, int(math.floor(math.sqrt(time_target_s / seconds_per_pair) + 1e-9)))


def goal_horizon(budget_left_m: float, obs_cost_m: float, typical_leg_m: float,
                 time_target_s: float = 1.0, seconds_per_pair: float = SECONDS_PER_GOAL_PAIR) -> int:
    """Goals for the next episode: what the budget affords, capped by the planning-time target.

    A pure function of its arguments, so a resumed mission (same budget left, same observations)
    makes the same choice.

    Parameters
    ----------
    budget_left_m : float
        Energy the episode may spend, metres (the way home already set aside; ``inf`` for none).
    obs_cost_m : float
        Metres one observation costs.
    typical_leg_m : float
        Metres typically flown between two observations (e.g. the mean so far).
    time_target_s : float
        Planning-time target of one episode, seconds.
    seconds_per_pair : float
        Planning seconds per squared goal count (:data:`SECONDS_PER_GOAL_PAIR`).

    Returns
    -------
    int
        At least 1 (the planner and the budget check say whether that one goal fits).
    """
    cap = goals_within_time(time_target_s, seconds_per_pair)
    per_obs = max(0.0, float(obs_cost_m)) + max(0.0, float(typical_leg_m))
    if per_obs <= 0 or math.isinf(budget_left_m):
        return cap
    affordable = int(math.floor(max(0.0, budget_left_m) / per_obs + 1e-9))
    return max(1, min(cap, affordable))
