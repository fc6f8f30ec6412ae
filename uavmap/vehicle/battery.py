"""The battery left, in metres of flight, from what the autopilot reports (or what the user says).

The executor counts energy in metres; an autopilot reports its battery in percent and milliamp-hours.
:class:`BatteryGauge` turns one into the other, from the first source that exists:

1. ``--battery-m M`` (the user's figure): metres left = percent left x M.
2. uavmap's simulator's ``SIM_BATT_M`` parameter (its battery *is* metres): the same with that M.
3. The autopilot's own battery (ArduPilot: ``BATT_CAPACITY`` mAh and BATTERY_STATUS / SYS_STATUS):
   metres left = (percent left x capacity mAh) / current draw (mA) x 3600 s/h x cruise speed (m/s),
   i.e. the time the charge left lasts at the present draw, flown at cruise speed. The draw is the
   mean current reported while airborne (hover and cruise alike), so the estimate is the endurance
   of the way the mission has flown so far.
4. None of them: the reserve check is off, and :meth:`BatteryGauge.describe` says so.

>>> g = BatteryGauge(capacity_m=2000.0)
>>> g.metres_left(pct=50.0, current_a=None, speed_mps=5.0)
1000.0
>>> g = BatteryGauge(capacity_mah=3300.0)
>>> round(g.metres_left(pct=100.0, current_a=30.0, speed_mps=5.0))
1980
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class BatteryGauge:
    """Metres of flight left, from one stated source.

    Parameters
    ----------
    capacity_m : float, optional
        The battery's capacity in metres of flight (sources 1 and 2).
    capacity_mah : float, optional
        The battery's capacity in mAh (source 3), used with the measured current draw.
    source : str
        Where the capacity came from, for the log line.
    """

    capacity_m: float | None = None
    capacity_mah: float | None = None
    source: str = ""
    _draw_a: float | None = None
    _samples: int = 0

    @property
    def enabled(self) -> bool:
        """Whether the reserve can be checked at all."""
        return bool(self.capacity_m) or bool(self.capacity_mah)

    def describe(self) -> str:
        """One line: which source is used and the model, or that the check is off."""
        if self.capacity_m:
            return (f"{self.capacity_m:g} m of flight ({self.source}); "
                    f"metres left = % left x capacity")
        if self.capacity_mah:
            return (f"{self.capacity_mah:g} mAh ({self.source}); metres left = mAh left / "
                    f"mean current while flying x cruise speed")
        return (f"unknown ({self.source or 'the autopilot reports no capacity'}); the home "
                f"reserve check is OFF (give --battery-m)")

    def sample_current(self, current_a: float | None, airborne: bool) -> None:
        """Feed a current reading; only airborne ones count (the draw the mission will see)."""
        if current_a is None or not airborne or current_a <= 0:
            return
        self._samples += 1
        self._draw_a = current_a if self._draw_a is None else self._draw_a + (current_a - self._draw_a) / min(
            self._samples, 50)

    def metres_left(self, pct: float | None, current_a: float | None, speed_mps: float) -> float | None:
        """Metres of flight the battery still holds, or None if it cannot tell yet."""
        if pct is None:
            return None
        if self.capacity_m:
            return pct / 100.0 * self.capacity_m
        if not self.capacity_mah:
            return None
        draw = self._draw_a if self._draw_a is not None else current_a
        if draw is None or draw <= 0 or speed_mps <= 0:
            return None
        mah_left = pct / 100.0 * self.capacity_mah
        return mah_left / (draw * 1000.0) * 3600.0 * speed_mps
