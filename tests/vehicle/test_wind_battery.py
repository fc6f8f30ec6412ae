"""In wind the MAVLink vehicle counts the energy its battery measured, so the budget is the one spent."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import write_field

from sims import MavlinkSim, SimConfig
from uavmap.field import load_field
from uavmap.mission import MissionConfig, run_mission
from uavmap.vehicle.mavlink import MavlinkVehicle

pytestmark = pytest.mark.timeout(60)


def test_in_gusts_the_vehicle_counts_what_the_simulators_battery_paid(tmp_path: Path) -> None:
    """uavmap sitl in 8 m/s with 1.5 m/s gusts (its battery pays the flight only): the executor's
    energy is the battery's use plus the observations' charge, within a metre, and within the budget."""
    path = write_field(tmp_path, w=8, h=6)
    field = load_field(path)
    lat, lon = field.wgs84(field.home)
    sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], home_lat=lat, home_lon=lon, prearm_s=1.0,
                               speedup=20.0, speed_mps=12.0, battery_m=700.0, hover_mps=0.0, wind_mps=8.0,
                               wind_from_deg=270.0, wind_turb_mps=1.5, wind_seed=4))
    sim.start_thread()
    try:
        v = MavlinkVehicle(field, f"tcp:127.0.0.1:{sim.port}", hover_s=0.01)
        r = run_mission(MissionConfig(field=str(path), strategy="greedy", budget_m=300.0,
                                      cost_model="hover", wind="8@270:1.5"), vehicle=v)
        paid = sim.copter.battery_used_m
    finally:
        sim.stop()
    assert v._m_per_mah == pytest.approx(700.0 / 5200.0)  # SIM_BATT_M over BATT_CAPACITY: metres measured
    spent = paid + r.obs_cost_m * len(r.observed)
    assert len(r.observed) >= 3
    assert r.distance_m == pytest.approx(spent, abs=1.0)
    assert spent <= 300.0
