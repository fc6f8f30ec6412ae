"""How the UAV moves between plots, and what it costs: the one movement model everyone asks.

Two models (``--movement``):

``direct``
    straight lines between points; a leg costs its Euclidean length in metres.
``grid``
    the paper's 4-neighbour moves; a leg costs its Manhattan length, flown as an L (along x, then y).

The PDDL generator (distances of the problem), the planner (what a plan flies, which goals can be
reached), the strategies (what is affordable, what a tour costs) and the executor (the waypoints it
flies, the budget check) all use one :class:`Movement`, so they cannot disagree.

Altitude changes cost what :class:`ClimbCost` says (metres of flight per metre climbed, the
descent to come included; the take-off is a climb from the ground): the camera's costs
(:attr:`uavmap.camera.CameraModel.climb`) for the planner, the PDDL generator and the executor, and
the same object for the vehicles that fly the climbs (:attr:`uavmap.vehicle.Vehicle.climb`), so
what is planned is what is charged.

Examples
--------
>>> from uavmap.field import Field
>>> mv = Movement(Field.grid(3, 3, 3.0), "grid")
>>> mv.cost((1.5, 1.5), (7.5, 4.5))
9.0
>>> mv.path((1.5, 1.5), 8)
[(7.5, 1.5), (7.5, 7.5)]
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field

MOVEMENTS = ("grid", "direct")
"""The movement models."""

Point = tuple[float, float]


@dataclass(frozen=True)
class ClimbCost:
    """What a change of altitude costs, in metres of flight: the one rule everyone charges.

    Every flight starts and ends on the ground, so every metre climbed is a metre descended later.
    A climb is therefore charged its own way back down as well (``climb + descend`` per metre) and a
    descent is free: over a whole flight the charges sum to exactly ``climb`` per metre climbed plus
    ``descend`` per metre descended, but at any moment the energy spent already includes the
    descent still to come. So the take-off (a climb from the ground) pays for the landing, and a way
    home never owes a descent: every home reserve counted in horizontal metres stays honest at any
    height. The plot camera's rule (0, 0) charges nothing, as the paper's UAV.

    Parameters
    ----------
    climb : float
        Metres of flight one metre of climb costs.
    descend : float
        Metres of flight one metre of descent costs.

    Examples
    --------
    >>> rule = ClimbCost(1.0, 0.5)
    >>> rule.cost(0.0, 4.0), rule.cost(4.0, 12.0), rule.cost(12.0, 4.0), rule.cost(12.0, 12.0)
    (6.0, 12.0, 0.0, 0.0)
    """

    climb: float = 1.0
    descend: float = 0.5

    def cost(self, from_m: float, to_m: float) -> float:
        """Metres of flight going from altitude ``from_m`` to ``to_m`` (metres) is charged: a climb
        with its later descent, a descent nothing (already paid)."""
        dh = to_m - from_m
        return dh * (self.climb + self.descend) if dh > 0 else 0.0

    def take_off(self, alt_m: float) -> float:
        """Metres of flight the take-off from the ground to ``alt_m`` and the landing from there cost."""
        return self.cost(0.0, alt_m)


def plot_xy(field: Field, plot: int) -> Point:
    """Centre of a plot as a plain ``(x, y)`` pair of floats."""
    x, y = field.centers[plot]
    return float(x), float(y)


@dataclass(frozen=True)
class Movement:
    """A movement model on a field: cost of a leg, waypoints of a path, costs from a point to many.

    Parameters
    ----------
    field : Field
        The field flown over.
    kind : {"direct", "grid"}
        The movement model.

    Raises
    ------
    InputError
        For an unknown model.
    """

    field: Field
    kind: str = "direct"

    def __post_init__(self) -> None:
        if self.kind not in MOVEMENTS:
            raise InputError(f"unknown movement model {self.kind!r}: choose one of "
                             f"{', '.join(MOVEMENTS)}", field="--movement")

    @property
    def grid(self) -> bool:
        """Whether moves follow the grid (Manhattan legs)."""
        return self.kind == "grid"

    def cost(self, a: Point, b: Point) -> float:
        """Metres to fly from point ``a`` to point ``b``."""
        dx, dy = abs(a[0] - b[0]), abs(a[1] - b[1])
        return dx + dy if self.grid else math.hypot(dx, dy)

    def plot_cost(self, a: int, b: int) -> float:
        """Metres to fly from the centre of plot ``a`` to that of plot ``b``."""
        f = self.field.manhattan if self.grid else self.field.distance
        return float(f(a, b))

    def path(self, a: Point, b: int) -> list[Point]:
        """Waypoints from point ``a`` to plot ``b``: straight (``direct``) or an L along the grid."""
        bx, by = plot_xy(self.field, b)
        if self.grid and not (math.isclose(a[0], bx) or math.isclose(a[1], by)):
            return [(bx, a[1]), (bx, by)]
        return [(bx, by)]

    def path_cost(self, a: Point, b: int) -> float:
        """Metres flown along :meth:`path` from ``a`` to plot ``b``."""
        legs = self.path(a, b)
        return sum(self.cost(p, q) for p, q in zip([a] + legs, legs))

    def costs_from(self, a: Point, plots: np.ndarray) -> np.ndarray:
        """Metres from point ``a`` to the centre of each of ``plots`` (an index array)."""
        d = self.field.centers[plots] - np.asarray(a, dtype=float)
        return np.abs(d).sum(axis=1) if self.grid else np.hypot(d[:, 0], d[:, 1])

    def between(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Metres between point arrays ``a`` and ``b`` (``(..., 2)``, broadcast against each other)."""
        d = np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))
        return d.sum(axis=-1) if self.grid else np.hypot(d[..., 0], d[..., 1])

    def tour_cost(self, points: list[Point]) -> float:
        """Metres to fly through ``points`` in order."""
        return sum((self.cost(a, b) for a, b in zip(points, points[1:])), 0.0)


@dataclass(frozen=True)
class FlightModel:
    """How the distances of a mission are counted: the plain odometer (default) or a model of the
    paper's flights, whose distances cannot come from straight legs (docs/paper.md, "Where uavmap departs").

    The count is ``obs + leg_factor * legs + per_obs_m * n``: ``obs`` the observations' energy, ``legs``
    the metres flown between plots (or, with ``home_between``, home -> plot -> home for every
    observation, as if each step were flown from the start pose), ``n`` the observations. It changes
    how distances are reported, not what the UAV chooses (the budget is still the odometer's).

    Parameters
    ----------
    leg_factor : float
        Metres counted per metre of leg (waypoint overshoot, a non-straight path), >= 0.
    per_obs_m : float
        Metres counted per observation (approach and climb of the platform), >= 0.
    home_between : bool
        Count a return home between observations instead of the legs flown.

    Examples
    --------
    >>> FlightModel().distance(energy_m=120.0, flown_m=100.0, n_obs=5, home_legs_m=400.0)
    120.0
    >>> FlightModel(2.0, 10.0).distance(energy_m=120.0, flown_m=100.0, n_obs=5, home_legs_m=400.0)
    270.0
    """

    leg_factor: float = 1.0
    per_obs_m: float = 0.0
    home_between: bool = False

    def __post_init__(self) -> None:
        for name in ("leg_factor", "per_obs_m"):
            v = getattr(self, name)
            if not (v >= 0 and math.isfinite(v)):
                raise InputError(f"{name} must be a finite number >= 0, got {v}", field="flight")

    @property
    def is_odometer(self) -> bool:
        """Whether this is the plain count (distances as flown)."""
        return self == FlightModel()

    def distance(self, energy_m: float, flown_m: float, n_obs: int, home_legs_m: float) -> float:
        """The distance counted for a mission that spent ``energy_m`` with ``flown_m`` of legs."""
        if self.is_odometer:
            return float(energy_m)
        legs = home_legs_m if self.home_between else flown_m
        return float(energy_m - flown_m + self.leg_factor * legs + self.per_obs_m * n_obs)
