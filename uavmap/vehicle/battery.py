"""The battery left, in metres of flight, from what the autopilot reports (or what the user says).

The executor counts energy in metres; an autopilot reports its battery in percent and milliamp-hours.
:class:`BatteryGauge` turns one into the other, from the first source that exists:

1. ``--battery-m M`` (the user's figure): metres left = percent left x M.
2. uavmap's simulator's ``SIM_BATT_M`` parameter (its battery *is* metres): the same with that M.
3. The autopilot's own battery (ArduPilot: ``BATT_CAPACITY`` mAh, with BATTERY_STATUS' consumed
   mAh or the percent of SYS_STATUS): metres left = mAh left x metres per mAh, where metres per mAh
   is what this flight has shown (mission energy since take-off / mAh used since take-off, once
   ``learn_m`` metres are flown); before that, the endurance at the present draw flown at cruise
   speed (mAh left / current x 3600 s/h x m/s), an optimistic guess since hovering moves nowhere.
4. None of them: the reserve check is off, and :meth:`BatteryGauge.describe` says so.

What the way home costs (:meth:`BatteryGauge.rtl_need_m`) is priced in the same source's terms from
the legs ArduCopter's RTL will fly (:mod:`uavmap.vehicle.rtl`): on uavmap's simulator, whose battery
is metres moved plus ``SIM_HOVER_MPS`` per second in the air, exactly that; on an autopilot's mAh,
the RTL's seconds at the present current draw, in metres by this flight's metres per mAh; with
``--battery-m`` alone, the RTL's seconds at cruise speed (a multirotor draws about the same power
hovering, climbing and cruising).

>>> g = BatteryGauge(capacity_m=2000.0)
>>> g.metres_left(BatteryReading(pct=50.0), energy_m=0.0, speed_mps=5.0)
1000.0
>>> g = BatteryGauge(capacity_mah=3300.0)
>>> round(g.metres_left(BatteryReading(pct=100.0, current_a=30.0), energy_m=0.0, speed_mps=5.0))
1980
>>> g.took_off(BatteryReading(pct=100.0, consumed_mah=0.0), energy_m=0.0)
>>> g.metres_left(BatteryReading(pct=90.0, consumed_mah=330.0), energy_m=100.0, speed_mps=5.0)
900.0
"""

from __future__ import annotations

from dataclasses import dataclass

from uavmap.vehicle.rtl import RtlLegs


@dataclass(frozen=True)
class BatteryReading:
    """What the autopilot last said: percent left, current (A), mAh consumed since boot."""

    pct: float | None = None
    current_a: float | None = None
    consumed_mah: float | None = None


@dataclass
class BatteryGauge:
    """Metres of flight left, from one stated source.

    Parameters
    ----------
    capacity_m : float, optional
        The battery's capacity in metres of flight (sources 1 and 2).
    capacity_mah : float, optional
        The battery's capacity in mAh (source 3).
    source : str
        Where the capacity came from, for the log line.
    learn_m : float
        Mission metres after take-off from which the flight's own metres per mAh are used.
    hover_mps : float, optional
        Metres of capacity a second in the air costs besides the metres moved (uavmap's simulator's
        ``SIM_HOVER_MPS``); with it the way home is priced as that battery model charges.
    """

    capacity_m: float | None = None
    capacity_mah: float | None = None
    source: str = ""
    learn_m: float = 10.0
    hover_mps: float | None = None
    _start: tuple[float, float] | None = None  # (mAh used, mission energy) at take-off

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
            return (f"{self.capacity_mah:g} mAh ({self.source}); metres left = mAh left x metres per "
                    f"mAh flown so far (before {self.learn_m:g} m: endurance at the present draw x "
                    f"cruise speed)")
        return (f"unknown ({self.source or 'the autopilot reports no capacity'}); the home "
                f"reserve check is OFF (give --battery-m)")

    def _used_mah(self, r: BatteryReading) -> float | None:
        assert self.capacity_mah
        if r.consumed_mah is not None:
            return r.consumed_mah
        return None if r.pct is None else (1.0 - r.pct / 100.0) * self.capacity_mah

    def took_off(self, r: BatteryReading, energy_m: float) -> None:
        """Mark the take-off: metres per mAh are learnt from here."""
        if self.capacity_mah and (used := self._used_mah(r)) is not None:
            self._start = (used, energy_m)

    def metres_left(self, r: BatteryReading, energy_m: float, speed_mps: float) -> float | None:
        """Metres of flight the battery still holds, or None if it cannot tell."""
        if self.capacity_m:
            return None if r.pct is None else r.pct / 100.0 * self.capacity_m
        if not self.capacity_mah or (used := self._used_mah(r)) is None:
            return None
        per_mah = self.metres_per_mah(r, energy_m, speed_mps)
        return None if per_mah is None else max(0.0, self.capacity_mah - used) * per_mah

    def metres_per_mah(self, r: BatteryReading, energy_m: float, speed_mps: float) -> float | None:
        """Metres of flight a mAh buys: this flight's once learnt, else cruise at the present draw."""
        if not self.capacity_mah or (used := self._used_mah(r)) is None:
            return None
        if self._start is not None:
            d_mah, d_m = used - self._start[0], energy_m - self._start[1]
            if d_m >= self.learn_m and d_mah > 0:
                return d_m / d_mah
        if r.current_a is None or r.current_a <= 0 or speed_mps <= 0:
            return None
        return 3.6 * speed_mps / r.current_a

    def rtl_need_m(self, legs: RtlLegs, r: BatteryReading, energy_m: float, speed_mps: float) -> float:
        """Metres of this battery's capacity the RTL ``legs`` will use (see the module's notes).

        >>> legs = RtlLegs(climb_m=5.0, horizontal_m=40.0, descent_m=15.0, seconds=40.0)
        >>> BatteryGauge(capacity_m=2000.0, hover_mps=0.5).rtl_need_m(legs, BatteryReading(), 0.0, 5.0)
        60.0
        >>> BatteryGauge(capacity_m=2000.0).rtl_need_m(legs, BatteryReading(), 0.0, 5.0)
        200.0
        >>> g = BatteryGauge(capacity_mah=3300.0)
        >>> g.took_off(BatteryReading(consumed_mah=0.0), energy_m=0.0)
        >>> g.rtl_need_m(legs, BatteryReading(current_a=18.0, consumed_mah=100.0), 400.0, 5.0)
        800.0
        """
        if self.hover_mps is not None:
            return legs.horizontal_m + self.hover_mps * legs.seconds
        if self.capacity_mah and r.current_a and r.current_a > 0:
            per_mah = self.metres_per_mah(r, energy_m, speed_mps)
            if per_mah is not None:
                return legs.seconds * r.current_a / 3.6 * per_mah
        return legs.seconds * speed_mps
