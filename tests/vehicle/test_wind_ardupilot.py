"""A real ArduPilot SITL mission in wind: its EKF estimates the wind, the mission replans on it and
lands with its reserve intact (skipped when ArduPilot SITL is not installed)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from conftest import write_field
from real_sitl import ardupilot, needs_ardupilot

from uavmap.field import load_field
from uavmap.mission import MissionConfig, run_mission
from uavmap.vehicle.mavlink import MavlinkVehicle

pytestmark = [pytest.mark.sitl, pytest.mark.slow, needs_ardupilot, pytest.mark.timeout(300)]

WIND_PARM = """SIM_WIND_SPD 8
SIM_WIND_DIR 270
SIM_WIND_TURB 1.5
SIM_WIND_T 0
SIM_WIND_T_ALT 10
EK3_DRAG_BCOEF_X 9.5
EK3_DRAG_BCOEF_Y 9.5
EK3_DRAG_MCOEF 0.082
"""
"""8 m/s from the west with turbulence, full speed at the 10 m flight height (ArduPilot's square-law
profile below it), and EKF3 drag fusion (ArduPilot's autotest values), without which WIND says 0."""


def test_ardupilot_estimates_the_wind_and_a_mission_in_it_lands_with_its_reserve(tmp_path: Path,
                                                                                monkeypatch) -> None:
    parm = tmp_path / "wind.parm"
    parm.write_text(WIND_PARM)
    monkeypatch.setenv("SITL_PARAMS", str(parm))  # run-sitl adds it after copter.parm
    path = write_field(tmp_path)
    field = load_field(path)
    j = tmp_path / "j.jsonl"
    budget = 300.0
    with ardupilot(field, speedup=5.0) as sitl:
        v = MavlinkVehicle(field, sitl.connect, speed_mps=12.0, hover_s=0.05)
        r = run_mission(MissionConfig(field=str(path), strategy="planning-tour", cost_model="hover",
                                      budget_m=budget, wind="4@270:1.5", wind_met="8@270:1.5"),
                        vehicle=v, journal=j)
        home = math.dist(v.position(), v.home_xy)
    events = [json.loads(line) for line in j.read_text().splitlines()]
    replans = [e for e in events if e["event"] == "replan" and "wind estimate" in e["reason"]]
    assert replans, "the forecast says 4 m/s, ArduPilot's estimate about 8: the mission replans"
    speed, frm = (float(x) for x in replans[0]["wind"].split(":")[0].split("@"))
    assert speed == pytest.approx(8.0, abs=2.0) and frm == pytest.approx(270.0, abs=25.0)
    assert "went home" not in r.stop_reason  # no reserve RTL
    assert len(r.observed) >= 3
    assert r.distance_m <= budget  # the energy counted in ArduPilot's wind estimate
    assert home < 3.0  # landed at home
