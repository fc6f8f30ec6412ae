"""A kinematic UAV: straight 3-D legs at constant speeds, observations charged their energy cost.

It is the vehicle of campaigns and tests: exact, deterministic and instant (no wall-clock sleep
unless asked), and it implements the same :class:`~uavmap.vehicle.Vehicle` interface as the MAVLink
vehicle, so the executor cannot tell them apart.

A leg from ``(x, y, h)`` to ``(x', y', h')`` costs its horizontal length plus the climb rule's cost of
``h -> h'`` (:class:`uavmap.movement.ClimbCost`, the mission camera's costs; the take-off is the climb
from the ground, and pays the landing), and takes
``max(horizontal / speed, climb / climb rate)`` simulated seconds (descents at the descent rate): a
multirotor moves along and up at once, as ArduCopter's position controller and uavmap's simulator do.

**In wind** (``wind``, the wind met: :class:`uavmap.movement.Wind`) the vehicle flies its legs at the
airspeed ``airspeed_mps``, crabbing to hold the track, and a leg costs what the movement model says
(:func:`uavmap.movement.wind_leg_cost`, time in the air x airspeed), flown in steps of
:data:`GUST_STEP_S` each met in the mean wind plus a gust drawn from ``wind_seed`` (an AR(1)
process of standard deviation ``gust_mps`` per axis, correlated over
:data:`uavmap.movement.GUST_TIME_S`, the gust model's). A gust
the airspeed cannot hold the track against slows the vehicle to :data:`MIN_GROUND_MPS` over the
ground (it is charged that time). Its wind estimate (:meth:`wind_estimate`) follows the wind met
with a lag of :data:`ESTIMATE_TIME_S`. In calm air (no mean wind, no gusts)
nothing changes: the odometer's metres, bit for bit.
"""

from __future__ import annotations

import math
import time

import numpy as np

from uavmap.field import Field
from uavmap.movement import (
    AIRSPEED_MPS,
    CALM,
    GUST_TIME_S,
    MIN_GROUND_MPS,
    Wind,
    ground_speed,
    wind_from_vector,
)
from uavmap.vehicle.base import Vehicle, VehicleError

GUST_STEP_S = 1.0
"""Seconds over which one gust holds (the AR(1) process's step)."""


ESTIMATE_TIME_S = 20.0
"""Time constant of the vehicle's wind estimate, seconds."""


DEFAULT_ALT_M = 10.0
"""Flight height of a field without a geo-reference, metres above home."""


class KinematicVehicle(Vehicle):
    """Fly straight legs at ``speed_mps`` and the climb and descent rates; hover ``hover_s`` per observation.

    Parameters
    ----------
    field : Field
        The field flown over; the vehicle takes off above ``field.home``.
    speed_mps : float
        Cruise speed, used for simulated time.
    hover_s : float
        Simulated time to stabilise and take a picture.
    realtime : float
        If positive, sleep ``simulated seconds / realtime`` so a demo looks alive; 0 never sleeps.
    geofence_margin_m : float
        How far outside the field a target may be before it is refused.
    alt_m : float, optional
        Flight height above home (default: the field's ``[field.geo] alt``, else 10 m).
    climb_mps, descent_mps : float
        Vertical speeds (ArduCopter's WPNAV_SPEED_UP / _DN defaults: 2.5 and 1.5 m/s).
    max_alt_m : float
        Highest target accepted (the altitude fence).
    wind : Wind
        The wind the vehicle flies in (its gusts drawn from ``wind_seed``); calm by default.
    airspeed_mps : float
        Airspeed the legs are flown at in wind (the movement model's).
    wind_seed : int
        Seed of the gusts.
    """

    def __init__(self, field: Field, speed_mps: float = 5.0, hover_s: float = 2.0,
                 realtime: float = 0.0, geofence_margin_m: float = 10.0, alt_m: float | None = None,
                 climb_mps: float = 2.5, descent_mps: float = 1.5, max_alt_m: float = 120.0,
                 wind: Wind = CALM, airspeed_mps: float = AIRSPEED_MPS, wind_seed: int = 0) -> None:
        self.field = field
        self.wind = wind
        self.airspeed_mps = float(airspeed_mps)
        self._wind_xy = wind.vector(field.geo.heading_deg if field.geo else 0.0)
        self._gusts = np.random.default_rng(wind_seed)
        self._felt: tuple[float, float] | None = None
        self._felt_s = 0.0
        self._gust = np.zeros(2)
        self.speed_mps = speed_mps
        self.hover_s = hover_s
        self.realtime = realtime
        self.margin = geofence_margin_m
        self.alt_m = float(alt_m if alt_m is not None else field.geo.alt_m if field.geo else DEFAULT_ALT_M)
        self.climb_mps = climb_mps
        self.descent_mps = descent_mps
        self.max_alt_m = max_alt_m
        hx, hy = field.centers[field.home]
        self._home = (float(hx), float(hy))
        self._xy = self._home
        self._z = 0.0
        self._distance = 0.0
        self._energy = 0.0
        self.sim_time_s = 0.0
        self.airborne = False

    def restore(self, x: float, y: float, distance_m: float, energy_m: float,
                alt_m: float | None = None) -> None:
        """Put the vehicle back where a journal says it was (mission resume)."""
        self._xy = (float(x), float(y))
        self._z = float(alt_m if alt_m is not None else self.alt_m)
        self._distance = float(distance_m)
        self._energy = float(energy_m)
        self.airborne = True

    @property
    def home_xy(self) -> tuple[float, float]:
        """The home plot's centre."""
        return self._home

    def start(self, alt_m: float | None = None) -> None:
        """Take off to ``alt_m``: a climb from the ground, charged by :attr:`climb` (the landing's
        descent with it)."""
        if alt_m is not None:
            self._check_alt(float(alt_m))
        self._z = float(alt_m if alt_m is not None else self.alt_m)
        self._energy += self.climb.take_off(self._z)
        self.airborne = True

    def _check_alt(self, z: float) -> None:
        if not 0.0 < z <= self.max_alt_m:
            raise VehicleError(f"altitude {z:g} m is outside the altitude fence (0, {self.max_alt_m:g}] m")

    def goto(self, x: float, y: float, alt_m: float | None = None) -> None:
        if not self.airborne:
            raise VehicleError("goto before start")
        if self.field.distance_outside(x, y) > self.margin:
            raise VehicleError(f"target ({x:.1f}, {y:.1f}) m is outside the geofence")
        z = self._z if alt_m is None else float(alt_m)
        if alt_m is not None:
            self._check_alt(z)
        d = math.hypot(x - self._xy[0], y - self._xy[1])
        dz = z - self._z
        calm = self.wind.calm and not self.wind.gust_mps
        air, seconds = ((d, d / self.speed_mps) if calm
                        else self._windy_leg(x - self._xy[0], y - self._xy[1], d))
        self._xy = (float(x), float(y))
        self._distance += d
        self._energy += air + self.climb.cost(self._z, z) if dz else air
        self._z = z
        rate = self.climb_mps if dz > 0 else self.descent_mps
        self._advance(max(seconds, abs(dz) / rate))

    def _windy_leg(self, dx: float, dy: float, d: float) -> tuple[float, float]:
        """Energy (still-air metres) and seconds of a leg flown at the airspeed in the gusty wind, in
        steps of :data:`GUST_STEP_S` each flown in the mean wind plus the gust of that moment."""
        if d == 0:
            return 0.0, 0.0
        u = (np.array(dx / d), np.array(dy / d))
        rho = math.exp(-GUST_STEP_S / GUST_TIME_S)
        kick = self.wind.gust_mps * math.sqrt(1 - rho * rho)
        left, seconds, felt = d, 0.0, np.zeros(2)
        while left > 0:  # an AR(1) gust, correlated over GUST_TIME_S, carried from leg to leg
            self._gust = rho * self._gust + kick * self._gusts.standard_normal(2)
            w = np.asarray(self._wind_xy) + self._gust
            g = float(ground_speed(*u, (float(w[0]), float(w[1])), self.airspeed_mps, MIN_GROUND_MPS))
            dt = min(GUST_STEP_S, left / g)
            left = left - g * dt if dt == GUST_STEP_S else 0.0
            seconds += dt
            felt += w * dt
        felt /= seconds
        if self._felt is None:
            self._felt = (float(felt[0]), float(felt[1]))
        elif self._felt_s < ESTIMATE_TIME_S:  # converging: the mean of the wind felt so far
            keep = self._felt_s / (self._felt_s + seconds)
            self._felt = (keep * self._felt[0] + (1 - keep) * float(felt[0]),
                          keep * self._felt[1] + (1 - keep) * float(felt[1]))
        else:  # the estimate follows the wind met with ESTIMATE_TIME_S of lag, as an EKF's does
            keep = math.exp(-seconds / ESTIMATE_TIME_S)
            self._felt = (keep * self._felt[0] + (1 - keep) * float(felt[0]),
                          keep * self._felt[1] + (1 - keep) * float(felt[1]))
        self._felt_s += seconds
        return seconds * self.airspeed_mps, seconds

    def wind_estimate(self) -> Wind | None:
        """The wind met, smoothed over :data:`ESTIMATE_TIME_S`: ``None`` until that long has been flown
        in wind (an estimator converging: a first short leg's gust is no estimate of the wind), the
        mean of the wind felt over that time then, and a low-pass of it after."""
        if self._felt is None or self._felt_s < ESTIMATE_TIME_S:
            return None
        return wind_from_vector(self._felt, self.field.geo.heading_deg if self.field.geo else 0.0)

    def observe(self, cost_m: float) -> None:
        self._energy += cost_m
        self._advance(self.hover_s)

    def position(self) -> tuple[float, float]:
        return self._xy

    def altitude_m(self) -> float:
        return self._z if self.airborne else 0.0

    @property
    def distance_m(self) -> float:
        return self._distance

    @property
    def energy_m(self) -> float:
        return self._energy

    def return_home(self) -> None:
        if self.airborne:
            self.goto(*self.home_xy)
            self.airborne = False

    def _advance(self, seconds: float) -> None:
        self.sim_time_s += seconds
        if self.realtime > 0:
            time.sleep(seconds / self.realtime)
