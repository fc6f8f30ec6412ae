"""A kinematic UAV: straight lines at constant speed, observations charged their energy cost.

It is the vehicle of campaigns and tests: exact, deterministic and instant (no wall-clock sleep
unless asked), and it implements the same :class:`~uavmap.vehicle.Vehicle` interface as the MAVLink
vehicle, so the executor cannot tell them apart.
"""

from __future__ import annotations

import math
import time

from uavmap.field import Field
from uavmap.vehicle.base import Vehicle, VehicleError


class KinematicVehicle(Vehicle):
    """Fly straight lines at ``speed_mps``; hover ``hover_s`` seconds per observation.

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
    """

    def __init__(self, field: Field, speed_mps: float = 5.0, hover_s: float = 2.0,
                 realtime: float = 0.0, geofence_margin_m: float = 10.0) -> None:
        self.field = field
        self.speed_mps = speed_mps
        self.hover_s = hover_s
        self.realtime = realtime
        self.margin = geofence_margin_m
        hx, hy = field.centers[field.home]
        self._home = (float(hx), float(hy))
        self._xy = self._home
        self._distance = 0.0
        self._energy = 0.0
        self.sim_time_s = 0.0
        self.airborne = False

    def restore(self, x: float, y: float, distance_m: float, energy_m: float) -> None:
        """Put the vehicle back where a journal says it was (mission resume)."""
        self._xy = (float(x), float(y))
        self._distance = float(distance_m)
        self._energy = float(energy_m)
        self.airborne = True

    @property
    def home_xy(self) -> tuple[float, float]:
        """The home plot's centre."""
        return self._home

    def start(self) -> None:
        self.airborne = True

    def goto(self, x: float, y: float) -> None:
        if not self.airborne:
            raise VehicleError("goto before start")
        if self.field.distance_outside(x, y) > self.margin:
            raise VehicleError(f"target ({x:.1f}, {y:.1f}) m is outside the geofence")
        d = math.hypot(x - self._xy[0], y - self._xy[1])
        self._xy = (float(x), float(y))
        self._distance += d
        self._energy += d
        self._advance(d / self.speed_mps)

    def observe(self, cost_m: float) -> None:
        self._energy += cost_m
        self._advance(self.hover_s)

    def position(self) -> tuple[float, float]:
        return self._xy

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
