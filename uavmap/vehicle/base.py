"""What the executor needs from a vehicle and a sensor, and nothing more.

The mission executor flies through this interface only, so it cannot tell the kinematic simulator
(:mod:`uavmap.vehicle.kinematic`) from a MAVLink autopilot (:mod:`uavmap.vehicle.mavlink`). Positions
are local field metres (see :mod:`uavmap.field`); a MAVLink implementation converts them with the
field's geo-reference.

Energy is counted in metres of flight, the paper's unit: flying one metre costs one, an
observation (hovering to stabilise and take a picture) costs the mission's observation cost, and a
change of altitude costs what the vehicle's :attr:`Vehicle.climb` rule says
(:class:`uavmap.movement.ClimbCost`; the executor gives it the mission camera's costs, so the vehicle
charges exactly what the planner budgeted), the take-off included: a climb pays its descent, so the
take-off pays the landing. Altitudes are metres above home.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable

from uavmap.movement import ClimbCost, Wind

VehicleLog = Callable[[str, str], None]
"""``log(phase, message)``: how a vehicle reports what it is doing (connect, arming, RTL...)."""


class VehicleError(RuntimeError):
    """The vehicle could not do what it was asked (link lost for good, refused to arm, ...)."""


class VehicleSentHome(VehicleError):
    """The vehicle ended the flight itself by going home and landing (e.g. its battery reserve).

    Not a failure: the executor ends the mission there as a normal stop, with this message as the
    reason (journaled, exit 0).
    """


class Vehicle(ABC):
    """A UAV the executor can command.

    Implementations block in :meth:`goto` until the vehicle is within its arrival radius, so the
    executor is a plain sequential loop.
    """

    climb: ClimbCost = ClimbCost(0.0, 0.0)
    """What a metre of climb and of descent costs in metres of flight: nothing (the paper's UAV, the
    plot camera's) until the mission sets its camera's."""

    @property
    @abstractmethod
    def home_xy(self) -> tuple[float, float]:
        """Where :meth:`return_home` lands, local metres (an autopilot's own home once known)."""

    @abstractmethod
    def start(self, alt_m: float | None = None) -> None:
        """Get airborne above the home plot (arm and take off where that means something).

        ``alt_m``: take-off height above home (default: the vehicle's own flight height). The climb
        from the ground is charged by :attr:`climb` (:meth:`ClimbCost.take_off`, the landing with it).
        """

    @abstractmethod
    def restore(self, x: float, y: float, distance_m: float, energy_m: float,
                alt_m: float | None = None) -> None:
        """Resume a journaled mission instead of :meth:`start`: airborne at ``(x, y)`` (and
        ``alt_m`` if given), odometers set.

        The flight from wherever the vehicle is back to ``(x, y)`` is not charged to the mission.
        """

    @abstractmethod
    def goto(self, x: float, y: float, alt_m: float | None = None) -> None:
        """Fly in a straight line to local point ``(x, y)`` metres, at ``alt_m`` metres above home
        (default: the present height), and wait there. A climb or descent is charged by :attr:`climb`.
        """

    @abstractmethod
    def altitude_m(self) -> float:
        """Current height above home, metres (as the vehicle reports it)."""

    @abstractmethod
    def observe(self, cost_m: float) -> None:
        """Hover to take a picture; charges ``cost_m`` metres-equivalent of energy."""

    @abstractmethod
    def position(self) -> tuple[float, float]:
        """Current local position ``(x, y)`` in metres."""

    @property
    @abstractmethod
    def distance_m(self) -> float:
        """Metres flown since :meth:`start` (horizontal odometer)."""

    @property
    @abstractmethod
    def energy_m(self) -> float:
        """Energy used since :meth:`start`, in metres of flight: distance, climbs and observations."""

    @abstractmethod
    def return_home(self) -> None:
        """Fly back to the take-off point and land."""

    def wind_estimate(self) -> Wind | None:
        """The vehicle's own estimate of the wind (an autopilot's ``WIND``), or ``None`` if it has none."""
        return None

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release connections; the default has nothing to release."""


class Sensor(ABC):
    """Something that tells the abundance class of the plot under the vehicle."""

    @abstractmethod
    def read(self, x: float, y: float) -> int:
        """Class ``0..K-1`` of the plot containing local point ``(x, y)``."""
