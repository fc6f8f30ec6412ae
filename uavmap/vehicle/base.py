"""What the executor needs from a vehicle and a sensor, and nothing more.

The mission executor flies through this interface only, so it cannot tell the kinematic simulator
(:mod:`uavmap.vehicle.kinematic`) from a MAVLink autopilot (:mod:`uavmap.vehicle.mavlink`). Positions
are local field metres (see :mod:`uavmap.field`); a MAVLink implementation converts them with the
field's geo-reference.

Energy is counted in metres of flight, the paper's unit: flying one metre costs one, and an
observation (hovering to stabilise and take a picture) costs the mission's observation cost.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable

VehicleLog = Callable[[str, str], None]
"""``log(phase, message)``: how a vehicle reports what it is doing (connect, arming, RTL...)."""


class VehicleError(RuntimeError):
    """The vehicle could not do what it was asked (link lost for good, refused to arm, ...)."""


class Vehicle(ABC):
    """A UAV the executor can command.

    Implementations block in :meth:`goto` until the vehicle is within its arrival radius, so the
    executor is a plain sequential loop.
    """

    @property
    @abstractmethod
    def home_xy(self) -> tuple[float, float]:
        """Where :meth:`return_home` lands, local metres (an autopilot's own home once known)."""

    @abstractmethod
    def start(self) -> None:
        """Get airborne above the home plot (arm and take off where that means something)."""

    @abstractmethod
    def restore(self, x: float, y: float, distance_m: float, energy_m: float) -> None:
        """Resume a journaled mission instead of :meth:`start`: airborne at ``(x, y)``, odometers set.

        The flight from wherever the vehicle is back to ``(x, y)`` is not charged to the mission.
        """

    @abstractmethod
    def goto(self, x: float, y: float) -> None:
        """Fly in a straight line to local point ``(x, y)`` metres and wait there."""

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
        """Energy used since :meth:`start`, in metres of flight: distance plus observations."""

    @abstractmethod
    def return_home(self) -> None:
        """Fly back to the take-off point and land."""

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release connections; the default has nothing to release."""


class Sensor(ABC):
    """Something that tells the abundance class of the plot under the vehicle."""

    @abstractmethod
    def read(self, x: float, y: float) -> int:
        """Class ``0..K-1`` of the plot containing local point ``(x, y)``."""
