"""What ArduCopter's RTL will fly from here, from its parameters: the legs and the time of the way home.

RTL (ArduCopter's ``mode_rtl``): climb to ``RTL_ALT`` (or ``RTL_CLIMB_MIN`` above the present height,
whichever is higher; never down), fly home at ``RTL_SPEED`` (0: ``WPNAV_SPEED``) with ``WPNAV_ACCEL``,
hover ``RTL_LOIT_TIME`` above home, then descend to ``RTL_ALT_FINAL`` (0: land): at ``LAND_SPEED_HIGH``
(0: ``WPNAV_SPEED_DN``) down to ``LAND_ALT_LOW``, then at ``LAND_SPEED``; the landing detector needs
about :data:`LAND_DETECT_S` more before it disarms. ``RTL_CONE_SLOPE`` can only lower the climb near
home, so it is left out (the reserve errs on the safe side).

The battery reserve (:mod:`uavmap.vehicle.battery`) prices these legs in metres of flight.

>>> rtl = RtlProfile()
>>> legs = rtl.legs(distance_m=40.0, alt_m=10.0)
>>> legs.climb_m, legs.horizontal_m, legs.descent_m, round(legs.seconds, 1)
(5.0, 40.0, 15.0, 40.3)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

LAND_DETECT_S = 2.0
"""Seconds on the ground before ArduCopter's landing detector says landed and it disarms (about)."""

PARAMS: dict[str, tuple[str, float]] = {
    "rtl_alt_m": ("RTL_ALT", 0.01),
    "climb_min_m": ("RTL_CLIMB_MIN", 0.01),
    "rtl_speed_mps": ("RTL_SPEED", 0.01),
    "speed_mps": ("WPNAV_SPEED", 0.01),
    "accel_mpss": ("WPNAV_ACCEL", 0.01),
    "climb_mps": ("WPNAV_SPEED_UP", 0.01),
    "descent_mps": ("WPNAV_SPEED_DN", 0.01),
    "loiter_s": ("RTL_LOIT_TIME", 0.001),
    "final_alt_m": ("RTL_ALT_FINAL", 0.01),
    "land_high_mps": ("LAND_SPEED_HIGH", 0.01),
    "land_alt_low_m": ("LAND_ALT_LOW", 0.01),
    "land_mps": ("LAND_SPEED", 0.01),
}
"""Profile field -> (ArduCopter parameter, factor to SI units: cm, cm/s, cm/s/s and ms)."""


@dataclass(frozen=True)
class RtlLegs:
    """The way home RTL flies: metres climbed, flown and descended, and the seconds it takes."""

    climb_m: float
    horizontal_m: float
    descent_m: float
    seconds: float


@dataclass(frozen=True)
class RtlProfile:
    """ArduCopter's RTL parameters in SI units (defaults: ArduCopter's own).

    ``source`` names the parameters read from the autopilot (the rest are ArduCopter's defaults).
    """

    rtl_alt_m: float = 15.0
    climb_min_m: float = 0.0
    rtl_speed_mps: float = 0.0
    speed_mps: float = 10.0
    accel_mpss: float = 2.5
    climb_mps: float = 2.5
    descent_mps: float = 1.5
    loiter_s: float = 5.0
    final_alt_m: float = 0.0
    land_high_mps: float = 0.0
    land_alt_low_m: float = 10.0
    land_mps: float = 0.5
    source: str = "ArduCopter's defaults"

    @classmethod
    def read(cls, read_params: Callable[[list[str]], dict[str, float]]) -> RtlProfile:
        """The profile from an autopilot's parameters (``read_params(names) -> {name: value}``);
        parameters it does not have keep ArduCopter's defaults."""
        got = read_params([name for name, _ in PARAMS.values()])
        values = {key: got[name] * unit for key, (name, unit) in PARAMS.items()
                  if name in got and math.isfinite(got[name]) and got[name] >= 0}
        missing = [name for key, (name, _) in PARAMS.items() if key not in values]
        source = ("the autopilot's parameters" if not missing else
                  f"the autopilot's parameters, ArduCopter's defaults for {', '.join(missing)}"
                  if values else "ArduCopter's defaults (no RTL parameter read)")
        return cls(**values, source=source)

    def describe(self) -> str:
        """One line: what RTL will do."""
        speed = self.rtl_speed_mps or self.speed_mps
        return (f"RTL climbs to {self.rtl_alt_m:g} m, flies home at {speed:g} m/s, hovers "
                f"{self.loiter_s:g} s, lands at {self.land_mps:g} m/s below {self.land_alt_low_m:g} m "
                f"({self.source})")

    def legs(self, distance_m: float, alt_m: float) -> RtlLegs:
        """The legs and seconds of an RTL begun ``distance_m`` from home at ``alt_m`` above it."""
        top = max(alt_m, self.rtl_alt_m, alt_m + self.climb_min_m) if self.rtl_alt_m > 0 else alt_m
        climb = top - alt_m
        t = climb / self.climb_mps if climb > 0 and self.climb_mps > 0 else 0.0
        t += _travel_s(distance_m, self.rtl_speed_mps or self.speed_mps, self.accel_mpss)
        t += self.loiter_s
        final = min(self.final_alt_m, top)
        high = max(0.0, top - max(final, self.land_alt_low_m))
        low = max(0.0, min(top, self.land_alt_low_m) - final)
        high_mps = self.land_high_mps or self.descent_mps
        t += high / high_mps if high_mps > 0 else 0.0
        t += low / self.land_mps if self.land_mps > 0 else 0.0
        if final <= 0:
            t += LAND_DETECT_S
        return RtlLegs(climb, float(distance_m), top - final, t)


def _travel_s(distance_m: float, speed_mps: float, accel_mpss: float) -> float:
    """Seconds to fly ``distance_m`` from and to a stop: accelerate, cruise, brake (a trapezoid)."""
    if distance_m <= 0 or speed_mps <= 0:
        return 0.0
    if accel_mpss <= 0:
        return distance_m / speed_mps
    if distance_m >= speed_mps ** 2 / accel_mpss:
        return distance_m / speed_mps + speed_mps / accel_mpss
    return 2.0 * math.sqrt(distance_m / accel_mpss)
