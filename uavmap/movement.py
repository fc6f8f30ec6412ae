"""How the UAV moves between plots, and what it costs: the one movement model everyone asks.

Two models (``--movement``):

``direct``
    straight lines between points; a leg costs its Euclidean length in metres.
``grid``
    the paper's 4-neighbour moves; a leg costs its Manhattan length, flown as an L (along x, then y).

The PDDL generator (distances of the problem), the planner (what a plan flies, which goals can be
reached), the strategies (what is affordable, what a tour costs) and the executor (the waypoints it
flies, the budget check) all use one :class:`Movement`, so they cannot disagree.

**Wind** (:class:`Wind`, :func:`wind_leg_cost`). In a uniform wind a leg's energy is the time in the air
at the commanded airspeed ``V``, with the ground speed ``g`` along the track from the wind triangle,
converted to the budget's unit, metres of still-air flight: ``cost = length x V / g``. The power model is
constant power at a constant airspeed (the multirotor's power is a function of its airspeed only:
Di Franco & Buttazzo, *Energy-aware coverage path planning of UAVs*, ICARSC 2015, measured power
against speed; the wind triangle as in the FAA *Pilot's Handbook of Aeronautical Knowledge*,
FAA-H-8083-25B, ch. 16): energy = P(V) x time, and one metre of budget is the energy of one metre
at V in still air, P(V) / V. With a tail wind ``g > V`` and a leg costs less than its length, against
the wind more; a leg whose track cannot be held (crosswind >= V, or ``g <= 0``) costs ``inf`` and
every budget check refuses it. Costs are asymmetric (a->b is not b->a): ask :meth:`Movement.costs_to`
for the way home, never :meth:`Movement.costs_from` from home. Observations (hover) and climbs keep
their still-air costs. At zero wind every function takes its still-air code path, so costs are
today's bit for bit.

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
import re
from dataclasses import dataclass

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field

MOVEMENTS = ("grid", "direct")
"""The movement models."""

Point = tuple[float, float]

AIRSPEED_MPS = 12.0
"""Commanded airspeed of the wind model, m/s (a survey multirotor's cruise; ``[wind] airspeed``)."""

WIND_KEYS = ("speed", "direction", "gust", "airspeed")
"""The keys of a ``[wind]`` table (speed m/s, meteorological "from" direction in degrees, gust m/s)."""


@dataclass(frozen=True)
class Wind:
    """A uniform horizontal wind: the forecast a plan is made on, or the wind a simulator flies in.

    Parameters
    ----------
    speed_mps : float
        Mean wind speed, m/s, >= 0.
    from_deg : float
        Meteorological direction the wind blows **from**, degrees clockwise from true north, 0-360
        (270: a westerly, blowing towards the east).
    gust_mps : float
        Standard deviation of the gusts (turbulence) around the mean, m/s per axis; a simulator draws
        them from its seed, a plan ignores them.

    Raises
    ------
    InputError
        For a negative, NaN or infinite speed or gust, or a direction outside 0-360 (naming the key).

    Examples
    --------
    >>> w = Wind(10.0, 270.0)          # from the west: it blows towards +x (east) on a field heading north
    >>> [round(v, 9) + 0.0 for v in w.vector()]
    [10.0, 0.0]
    >>> Wind.parse("8@90:1.5")
    Wind(speed_mps=8.0, from_deg=90.0, gust_mps=1.5)
    """

    speed_mps: float = 0.0
    from_deg: float = 0.0
    gust_mps: float = 0.0

    def __post_init__(self) -> None:
        for key, v in (("speed", self.speed_mps), ("gust", self.gust_mps)):
            if not (_is_number(v) and v >= 0):
                raise InputError(f"must be a finite number of m/s >= 0, got {v!r}", field=f"wind.{key}")
        d = self.from_deg
        if not (_is_number(d) and 0 <= d <= 360):
            raise InputError(f"must be a direction in degrees between 0 and 360, got {d!r}",
                             field="wind.direction")

    @property
    def calm(self) -> bool:
        """No wind and no gusts (a plan's costs are then the still-air ones)."""
        return self.speed_mps == 0 and self.gust_mps == 0

    def vector(self, heading_deg: float = 0.0) -> tuple[float, float]:
        """The air's velocity (where it blows **to**) in field metres per second, for a field whose +y
        axis points ``heading_deg`` clockwise from north (:class:`uavmap.field.GeoReference`)."""
        t = math.radians(self.from_deg)
        east, north = -self.speed_mps * math.sin(t), -self.speed_mps * math.cos(t)
        h = math.radians(heading_deg)
        return east * math.cos(h) - north * math.sin(h), east * math.sin(h) + north * math.cos(h)

    def label(self) -> str:
        """``SPEED@DIRECTION[:GUST]``, the form :meth:`parse` reads."""
        g = f":{self.gust_mps:g}" if self.gust_mps else ""
        return f"{self.speed_mps:g}@{self.from_deg:g}{g}"

    @classmethod
    def parse(cls, text: str, option: str = "--wind") -> Wind:
        """A wind from ``SPEED@DIRECTION[:GUST]`` (m/s, degrees from, m/s), e.g. ``8@270`` or ``8@270:2``."""
        m = re.fullmatch(r"\s*([^@:]+)@([^@:]+)(?::([^@:]+))?\s*", str(text))
        if m is None:
            raise InputError(f"expected SPEED@DIRECTION[:GUST] (m/s @ degrees from north), got {text!r}",
                             field=option)
        try:
            nums = [float(v) for v in m.groups() if v is not None]
        except ValueError:
            raise InputError(f"expected numbers in SPEED@DIRECTION[:GUST], got {text!r}",
                             field=option) from None
        try:
            return cls(*nums)
        except InputError as e:
            raise InputError(f"{e.field}: {e.message}", field=option) from None

    @classmethod
    def from_table(cls, d: object, source: str | None = None, text: str | None = None) -> tuple[Wind, float]:
        """The ``[wind]`` table of a field file: ``speed`` (m/s), ``direction`` (degrees from), optional
        ``gust`` (m/s) and ``airspeed`` (m/s); returns the wind and the airspeed. Bad input is one
        :class:`InputError` naming the key and its line."""
        from uavmap.field import toml_key_line

        def err(msg: str, key: str = "") -> InputError:
            return InputError(msg, source, toml_key_line(text, "wind", key) if key else None,
                              f"wind.{key}" if key else "wind")

        if not isinstance(d, dict):
            raise err(f"must be a table with speed and direction, got {d!r}")
        for key in d:
            if key not in WIND_KEYS:
                raise err(f"unknown key (known: {', '.join(WIND_KEYS)})", key)
        for key in ("speed", "direction"):
            if key not in d:
                raise err(f"the wind needs {key}")
        for key in d:
            v = d[key]
            if not _is_number(v):
                raise err(f"must be a finite number, got {v!r}", key)
        air = float(d.get("airspeed", AIRSPEED_MPS))
        if not air > 0:
            raise err(f"must be > 0 m/s, got {air!r}", "airspeed")
        try:
            return cls(float(d["speed"]), float(d["direction"]), float(d.get("gust", 0.0))), air
        except InputError as e:
            key = (e.field or "wind").removeprefix("wind.")
            raise err(e.message, key) from None


def _is_number(v: object) -> bool:
    """A finite int or float that is not a bool."""
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def wind_from_vector(v: tuple[float, float], heading_deg: float = 0.0, gust_mps: float = 0.0) -> Wind:
    """The :class:`Wind` whose :meth:`Wind.vector` on a field of heading ``heading_deg`` is ``v``
    (field metres per second, where the air blows to).

    >>> wind_from_vector(Wind(6.0, 200.0).vector(30.0), 30.0)
    Wind(speed_mps=6.0, from_deg=200.0, gust_mps=0.0)
    """
    h = math.radians(heading_deg)
    east = v[0] * math.cos(h) + v[1] * math.sin(h)
    north = -v[0] * math.sin(h) + v[1] * math.cos(h)
    speed = math.hypot(east, north)
    frm = math.degrees(math.atan2(-east, -north)) % 360.0 if speed > 0 else 0.0
    return Wind(round(speed, 9), round(frm, 9) % 360.0, gust_mps)


def load_wind(path: str | None) -> tuple[Wind, float] | None:
    """The ``[wind]`` table of a field TOML file (:meth:`Wind.from_table`) and its airspeed, or ``None``
    without one (or without a file); bad input is one :class:`InputError` naming the key."""
    if not path or not str(path).lower().endswith(".toml"):
        return None
    from uavmap.field import read_toml_text

    data, text = read_toml_text(path)
    return Wind.from_table(data["wind"], str(path), text) if "wind" in data else None


CALM = Wind()
"""No wind: every cost is the still-air one."""


MIN_GROUND_MPS = 0.5
"""Slowest ground speed of a vehicle in a gust it cannot fly against, m/s (it is charged that time)."""

GUST_TIME_S = 5.0
"""Correlation time of the gust model, seconds: the simulators draw gusts as an AR(1) (discrete
Ornstein-Uhlenbeck) process of standard deviation ``gust_mps`` per axis with this time constant."""

GUST_Z = 2.0
"""Radius, in standard deviations of the leg-averaged gust, of the gusts the home reserve is kept
against (any direction). A 2-D normal gust falls outside it with probability exp(-z^2/2) = 13.5 %,
and only its slowing side counts, so under the gust model a way home costs more than its reserve
in between 2.3 % (a gust along the track only) and 13.5 % of flights; measured on the kinematic
vehicle's gusts: ``tests/test_wind_reserve.py``."""


def gust_mean_sd(seconds: np.ndarray | float, gust_mps: float, tau_s: float = GUST_TIME_S) -> np.ndarray:
    """Standard deviation of the time average over ``seconds`` of one axis of the gust model.

    For an Ornstein-Uhlenbeck gust of standard deviation ``s`` and correlation time ``tau`` the mean
    over ``T`` seconds has variance ``s^2 * 2/x * (1 - (1 - exp(-x)) / x)`` with ``x = T / tau``
    (the integral of the exponential autocorrelation): ``s`` for a short leg, ``s * sqrt(2 tau / T)``
    for a long one. This is how much the ground speed averaged over a leg departs from the plan's.

    >>> round(float(gust_mean_sd(0.0, 1.5)), 6), round(float(gust_mean_sd(500.0, 1.5)), 3)
    (1.5, 0.211)
    """
    x = np.asarray(seconds, dtype=float) / tau_s
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(x > 1e-6, 2.0 / np.where(x > 1e-6, x, 1.0)
                     * (1.0 - (1.0 - np.exp(-x)) / np.where(x > 1e-6, x, 1.0)), 1.0)
    return gust_mps * np.sqrt(np.clip(f, 0.0, 1.0))


def wind_leg_cost(dx: np.ndarray, dy: np.ndarray, wind_xy: tuple[float, float], airspeed: float,
                  grid: bool = False, gust_mps: float = 0.0, z: float = 0.0) -> np.ndarray:
    """Energy (metres of still-air flight) of legs of displacement ``(dx, dy)`` metres in a wind.

    ``length x V / g``, with ``g`` the ground speed along the track from the wind triangle
    (``g = w.u + sqrt(V^2 - (w x u)^2)``); ``inf`` where the track cannot be held in the mean wind. A
    ``grid`` leg is flown along x, then along y. With gusts (``gust_mps``, a normal gust of that
    standard deviation per axis that changes in time as the vehicle flies through the air), the gust
    along the track averages out over the leg (to first order: the simulators draw it in time) and the
    gust across it is held off at the cost of airspeed, so ``g`` is the ground speed at the airspeed
    ``sqrt(V^2 - gust^2)`` while the energy is still paid at ``V``. The cost of a displacement is
    then ``V`` x the time to cover it, the gauge of a disc around the wind: it keeps the triangle
    inequality (a detour never costs less than the direct leg), which planners over a link graph
    rely on. With ``z > 0`` the leg is priced at the slowest ground speed the gust, averaged over
    the leg's time, gives within ``z`` of its standard deviations (:func:`_gust_low`): the cost a
    home reserve keeps against the gusts.

    Examples
    --------
    >>> float(wind_leg_cost(np.array(100.0), np.array(0.0), (-4.0, 0.0), 12.0))   # against 4 m/s
    150.0
    >>> float(wind_leg_cost(np.array(-100.0), np.array(0.0), (-4.0, 0.0), 12.0))  # with it
    75.0
    >>> round(float(wind_leg_cost(np.array(100.0), np.array(0.0), (-4.0, 0.0), 12.0, gust_mps=1.0)), 2)
    150.79
    """
    dx, dy = np.asarray(dx, dtype=float), np.asarray(dy, dtype=float)
    if grid:
        return (_axis_cost(dx, wind_xy[0], wind_xy[1], airspeed, gust_mps, z)
                + _axis_cost(dy, wind_xy[1], wind_xy[0], airspeed, gust_mps, z))
    d = np.hypot(dx, dy)
    safe = np.where(d > 0, d, 1.0)
    ux, uy = np.where(d > 0, dx / safe, 1.0), np.where(d > 0, dy / safe, 0.0)
    return _cost(d, ux, uy, wind_xy, airspeed, gust_mps, z)


def _axis_cost(s: np.ndarray, w_along: float, w_across: float, airspeed: float,
               gust_mps: float, z: float = 0.0) -> np.ndarray:
    """Energy of legs of signed length ``s`` along one axis (``w_along`` the wind along that axis)."""
    return _cost(np.abs(s), np.where(s < 0, -1.0, 1.0), np.zeros(np.shape(s)), (w_along, w_across), airspeed,
                 gust_mps, z)


def _cost(d: np.ndarray, ux: np.ndarray, uy: np.ndarray, wind_xy: tuple[float, float], airspeed: float,
          gust_mps: float, z: float = 0.0) -> np.ndarray:
    """``d x V / g`` along unit tracks ``(ux, uy)``: ``g`` in the mean wind (``inf`` cost where it
    cannot be held); with gusts, ``g`` at the airspeed left along the track once the gust across it
    is held off, ``sqrt(V^2 - gust^2)``; with ``z > 0``, ``g`` the slowest within ``z`` standard
    deviations of the gust averaged over the leg (:func:`_gust_low`)."""
    held = math.sqrt(max(airspeed * airspeed - gust_mps * gust_mps, 0.0)) if gust_mps > 0 else airspeed
    g = ground_speed(ux, uy, wind_xy, held, None)
    if z > 0 and gust_mps > 0:
        g = np.where(g > 0, _gust_low(d, ux, uy, g, wind_xy, airspeed, gust_mps, z), g)
    with np.errstate(divide="ignore", invalid="ignore"):
        cost = np.where(g > 0, d * airspeed / np.where(g > 0, g, 1.0), np.inf)
    return np.where(d > 0, cost, 0.0)


GUST_DIRECTIONS = 32
"""Directions of the gust on the circle :func:`_gust_low` searches."""


def _gust_low(d: np.ndarray, ux: np.ndarray, uy: np.ndarray, g: np.ndarray, wind_xy: tuple[float, float],
              airspeed: float, gust_mps: float, z: float) -> np.ndarray:
    """The slowest ground speed along tracks ``(ux, uy)`` of length ``d`` when the gust averaged over
    the leg lies anywhere within ``z`` of its standard deviations (:func:`gust_mean_sd`, over the
    leg's time at the plan's ground speed ``g``) of the mean wind, at the full airspeed; never below
    :data:`MIN_GROUND_MPS`. The gust across the track counts as well as the one along it: in a strong
    crosswind it is what slows the vehicle most (holding the track takes more of the airspeed). The
    ground speed is concave in the wind, so the slowest point is on the circle, searched at
    :data:`GUST_DIRECTIONS` directions."""
    with np.errstate(divide="ignore", invalid="ignore"):
        seconds = np.where(g > 0, d / np.where(g > 0, g, 1.0), 0.0)
    r = (z * gust_mean_sd(seconds, gust_mps))[..., None]
    a = np.linspace(0.0, 2.0 * math.pi, GUST_DIRECTIONS, endpoint=False)
    wx, wy = wind_xy[0] + r * np.cos(a), wind_xy[1] + r * np.sin(a)
    gs = ground_speed(ux[..., None], uy[..., None], (wx, wy), airspeed, None)  # type: ignore[arg-type]
    return np.maximum(gs.min(axis=-1), MIN_GROUND_MPS)


def ground_speed(ux: np.ndarray, uy: np.ndarray, wind_xy: tuple[float, float], airspeed: float,
                 floor: float | None = None) -> np.ndarray:
    """Ground speed along unit tracks ``(ux, uy)`` at ``airspeed`` in a steady wind (the wind
    triangle, crabbing to hold the track); where the track cannot be held, 0 (or with a ``floor``,
    that speed: the slowest a simulator lets a vehicle go).

    >>> round(float(ground_speed(np.array(1.0), np.array(0.0), (0.0, 4.0), 12.0)) ** 2, 9)  # crosswind: crab
    128.0
    """
    wx, wy = wind_xy
    along = wx * ux + wy * uy
    room = airspeed * airspeed - (wx * wx + wy * wy - along * along)
    g = np.where(room > 0, along + np.sqrt(np.maximum(room, 0.0)), 0.0)
    if floor is not None:
        return np.maximum(g, floor)
    return np.where(g > 0, g, 0.0)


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
    wind : Wind
        The wind the costs are priced in (default calm: still-air metres, the paper's distances).
    airspeed_mps : float
        Commanded airspeed of the wind model, m/s.

    Raises
    ------
    InputError
        For an unknown model.

    Examples
    --------
    >>> from uavmap.field import Field
    >>> mv = Movement(Field.grid(10, 1, 10.0), "direct", Wind(4.0, 270.0), 12.0)   # blowing to +x
    >>> mv.cost((5.0, 5.0), (95.0, 5.0)), mv.cost((95.0, 5.0), (5.0, 5.0))
    (67.5, 135.0)
    """

    field: Field
    kind: str = "direct"
    wind: Wind = CALM
    airspeed_mps: float = AIRSPEED_MPS

    def __post_init__(self) -> None:
        if self.kind not in MOVEMENTS:
            raise InputError(f"unknown movement model {self.kind!r}: choose one of "
                             f"{', '.join(MOVEMENTS)}", field="--movement")

    @property
    def grid(self) -> bool:
        """Whether moves follow the grid (Manhattan legs)."""
        return self.kind == "grid"

    @property
    def calm(self) -> bool:
        """No wind: the still-air costs (the paper's distances)."""
        return self.wind.calm

    @property
    def wind_xy(self) -> tuple[float, float]:
        """The wind's velocity in field metres per second (where it blows to)."""
        return self.wind.vector(self.field.geo.heading_deg if self.field.geo else 0.0)

    @property
    def key(self) -> object:
        """What identifies these costs (a cache key): the kind in still air, with the wind otherwise."""
        return self.kind if self.calm else (self.kind, self.wind.speed_mps, self.wind.from_deg,
                                            self.wind.gust_mps, self.airspeed_mps)

    def with_wind(self, wind: Wind) -> Movement:
        """The same movement priced in another wind (a new forecast or the vehicle's estimate)."""
        return Movement(self.field, self.kind, wind, self.airspeed_mps)

    def _legs(self, d: np.ndarray) -> np.ndarray:
        """Energy of legs of displacements ``d`` (``(..., 2)``, from -> to) in the wind (its gusts'
        expectation included)."""
        return wind_leg_cost(d[..., 0], d[..., 1], self.wind_xy, self.airspeed_mps, self.grid,
                             self.wind.gust_mps)

    def cost(self, a: Point, b: Point) -> float:
        """Metres (of still-air flight) to fly from point ``a`` to point ``b``."""
        if not self.calm:
            return float(self._legs(np.array([b[0] - a[0], b[1] - a[1]], dtype=float)))
        dx, dy = abs(a[0] - b[0]), abs(a[1] - b[1])
        return dx + dy if self.grid else math.hypot(dx, dy)

    def plot_cost(self, a: int, b: int) -> float:
        """Metres to fly from the centre of plot ``a`` to that of plot ``b``."""
        if not self.calm:
            c = self.field.centers
            return float(self._legs(c[b] - c[a]))
        f = self.field.manhattan if self.grid else self.field.distance
        return float(f(a, b))

    def reserve_cost(self, a: Point, b: Point, z: float = GUST_Z) -> float:
        """Metres to keep for flying from ``a`` to ``b`` (the way home) against the gusts: the leg
        priced with its along-track gust ``z`` standard deviations against it
        (:func:`wind_leg_cost`); without gusts (or in still air) exactly :meth:`cost`."""
        if self.calm or self.wind.gust_mps == 0:
            return self.cost(a, b)
        return float(wind_leg_cost(np.array(b[0] - a[0]), np.array(b[1] - a[1]), self.wind_xy,
                                   self.airspeed_mps, self.grid, self.wind.gust_mps, z))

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
        if not self.calm:
            return self._legs(d)
        return np.abs(d).sum(axis=1) if self.grid else np.hypot(d[:, 0], d[:, 1])

    def costs_to(self, plots: np.ndarray, b: Point) -> np.ndarray:
        """Metres from the centre of each of ``plots`` to point ``b`` (the way home of each)."""
        if self.calm:
            return self.costs_from(b, plots)
        return self._legs(np.asarray(b, dtype=float) - self.field.centers[plots])

    def home_costs(self, plots: np.ndarray, b: Point, z: float = GUST_Z) -> np.ndarray:
        """Metres to keep for the way home from the centre of each of ``plots`` to point ``b``: each
        leg as :meth:`reserve_cost` prices it (with the gust margin); without gusts exactly
        :meth:`costs_to`. What every budget check and planner keeps for the way home."""
        if self.calm or self.wind.gust_mps == 0:
            return self.costs_to(plots, b)
        d = np.asarray(b, dtype=float) - self.field.centers[plots]
        return wind_leg_cost(d[..., 0], d[..., 1], self.wind_xy, self.airspeed_mps, self.grid,
                             self.wind.gust_mps, z)

    def between(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Metres from point arrays ``a`` to ``b`` (``(..., 2)``, broadcast against each other)."""
        if not self.calm:
            return self._legs(np.asarray(b, dtype=float) - np.asarray(a, dtype=float))
        d = np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))
        return d.sum(axis=-1) if self.grid else np.hypot(d[..., 0], d[..., 1])

    def tour_cost(self, points: list[Point]) -> float:
        """Metres to fly through ``points`` in order."""
        return sum((self.cost(a, b) for a, b in zip(points, points[1:])), 0.0)


MovementLike = str | Movement
"""A movement model given by name (still air) or as a :class:`Movement` (its wind kept)."""


def as_movement(field: Field, movement: MovementLike) -> Movement:
    """The movement model a caller gave (a :class:`Movement`, its wind kept) or named (still air),
    on ``field``."""
    if isinstance(movement, Movement):
        return movement if movement.field is field else Movement(field, movement.kind, movement.wind,
                                                                 movement.airspeed_mps)
    return Movement(field, movement)


def movement_kind(movement: MovementLike) -> str:
    """The model's name (``direct`` or ``grid``) of a movement given either way."""
    return movement.kind if isinstance(movement, Movement) else movement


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
