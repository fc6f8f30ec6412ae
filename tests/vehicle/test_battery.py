"""The battery gauge: metres left from the user's figure, the simulator's, or the autopilot's mAh."""

from __future__ import annotations

import pytest

from uavmap.vehicle.battery import BatteryGauge, BatteryReading


def test_capacity_in_metres_scales_with_percent() -> None:
    g = BatteryGauge(capacity_m=1500.0, source="--battery-m")
    assert g.enabled and "--battery-m" in g.describe()
    assert g.metres_left(BatteryReading(pct=40.0), energy_m=0.0, speed_mps=5.0) == pytest.approx(600.0)
    assert g.metres_left(BatteryReading(), energy_m=0.0, speed_mps=5.0) is None


def test_mah_capacity_uses_the_draw_then_learns_metres_per_mah_from_the_flight() -> None:
    g = BatteryGauge(capacity_mah=1000.0, source="BATT_CAPACITY", learn_m=30.0)
    # before take-off data: 900 mAh at 20 A is 162 s, at 5 m/s 810 m
    first = g.metres_left(BatteryReading(pct=90.0, current_a=20.0, consumed_mah=100.0), 0.0, 5.0)
    assert first == pytest.approx(900 / 20_000 * 3600 * 5)
    g.took_off(BatteryReading(pct=90.0, consumed_mah=100.0), energy_m=0.0)
    # 20 m flown for 50 mAh: not yet learnt (under 30 m), still the draw model
    still = g.metres_left(BatteryReading(pct=85.0, current_a=20.0, consumed_mah=150.0), 20.0, 5.0)
    assert still == pytest.approx(850 / 20_000 * 3600 * 5)
    # 60 m flown for 150 mAh: 0.4 m per mAh, 750 mAh left -> 300 m
    learnt = g.metres_left(BatteryReading(pct=75.0, current_a=20.0, consumed_mah=250.0), 60.0, 5.0)
    assert learnt == pytest.approx(300.0)
    # without BATTERY_STATUS the percent stands for the mAh used
    g2 = BatteryGauge(capacity_mah=1000.0)
    g2.took_off(BatteryReading(pct=100.0), energy_m=0.0)
    assert g2.metres_left(BatteryReading(pct=80.0), 100.0, 5.0) == pytest.approx(400.0)


def test_no_source_says_the_check_is_off() -> None:
    g = BatteryGauge(source="no --battery-m, no BATT_CAPACITY from the autopilot")
    assert not g.enabled
    assert "OFF" in g.describe() and "--battery-m" in g.describe()
    assert g.metres_left(BatteryReading(pct=50.0, current_a=10.0), 0.0, 5.0) is None
