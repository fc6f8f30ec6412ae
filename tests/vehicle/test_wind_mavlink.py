"""WIND over MAVLink: ``uavmap sitl`` flies in wind and reports it; the vehicle parses it and replans."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest
from conftest import write_field

from uavmap.field import load_field
from uavmap.mission import MissionConfig, run_mission
from uavmap.vehicle.launch import start_sitl
from uavmap.vehicle.mavlink import MavlinkVehicle

pytestmark = pytest.mark.timeout(90)


def test_wind_from_uavmap_sitl_is_parsed_and_a_wind_change_replans(tmp_path: Path) -> None:
    path = write_field(tmp_path, w=6, h=5)
    field = load_field(path)
    sim = start_sitl(field, speedup=10.0, prearm_s=1.0, speed_mps=12.0,
                     extra=["--wind", "6@270:0.3", "--wind-seed", "3"])  # python -m sims: real sockets
    try:
        v = MavlinkVehicle(field, sim.connect, hover_s=0.01)
        j = tmp_path / "j.jsonl"
        t0 = time.monotonic()
        r = run_mission(MissionConfig(field=str(path), strategy="planning-tour", budget_m=400.0, stop_at=0.2,
                                      wind_met="6@270:0.3"), vehicle=v, journal=j)
        took = time.monotonic() - t0
    finally:
        sim.stop()
    est = r.to_json()["wind"]
    speed, frm = (float(x) for x in est["estimate"].split("@"))
    assert speed == pytest.approx(6.0, abs=0.6) and frm == pytest.approx(270.0, abs=8.0)
    events = [json.loads(line) for line in j.read_text().splitlines()]
    replans = [e for e in events if e["event"] == "replan" and "wind estimate" in e["reason"]]
    assert replans, "planned calm, the WIND estimate of 6 m/s replans at the first waypoint"
    first_obs = next(i for i, e in enumerate(events) if e["event"] == "observation")
    assert events.index(replans[0]) < first_obs
    assert took < 60.0
    planned, flown = est["planned_m"], est["flown_m"]
    assert flown == pytest.approx(planned, rel=0.05)
