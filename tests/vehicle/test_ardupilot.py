"""The MAVLink vehicle against ArduPilot's real ArduCopter SITL (skipped when it is not installed).

Each test starts its own SITL on a free instance at speed-up 10, right before connecting (so the
vehicle meets ArduPilot's boot: 0, 0 positions, PreArm refusals), and stops it by its pid.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
from conftest import write_field
from real_sitl import Observer, TcpRelay, ardupilot, needs_ardupilot

from uavmap.camera import preset
from uavmap.field import Field, load_field
from uavmap.mission import MissionConfig, run_mission
from uavmap.vehicle.mavlink import MavlinkVehicle

pytestmark = [pytest.mark.sitl, needs_ardupilot, pytest.mark.timeout(240)]
SPEEDUP = 10.0
MARGIN_M = 10.0


def config(path: Path) -> MissionConfig:
    """Ten observations by greedy on an 8 x 6 field: ends by count, so runs compare plot by plot."""
    return MissionConfig(field=str(path), seed=0, strategy="greedy", budget_m=600.0, stop_at=0.2)


@pytest.fixture(scope="module")
def field_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_field(tmp_path_factory.mktemp("ardupilot"))


@pytest.fixture(scope="module")
def kinematic(field_path: Path) -> Any:
    return run_mission(config(field_path))


def vehicle(f: Field, connect: str, lines: list[tuple[str, str]], **kw: Any) -> MavlinkVehicle:
    return MavlinkVehicle(f, connect, hover_s=0.1, log=lambda p, m: lines.append((p, m)), **kw)


def assert_landed_home(f: Field, eyes: Observer) -> None:
    """Landed and disarmed on the home plot, as ArduPilot reports it."""
    assert eyes.wait(eyes.on_ground_disarmed, 30.0), (eyes.armed, eyes.landed_state)
    assert eyes.lat is not None and eyes.lon is not None
    x, y = f.geo.from_wgs84(eyes.lat, eyes.lon)
    assert f.plot_at(x, y) == f.home


def assert_inside_geofence(f: Field, eyes: Observer) -> None:
    """Every target ArduPilot followed (POSITION_TARGET_GLOBAL_INT on SERIAL1) is in field + margin."""
    assert len(eyes.targets) > 10
    for lat, lon in eyes.targets:
        if lat == 0 and lon == 0:  # no target set (ArduPilot reports zeros outside GUIDED)
            continue
        x, y = f.geo.from_wgs84(lat, lon)
        assert f.distance_outside(x, y) <= MARGIN_M


def test_fresh_sitl_mission_same_plots_landed_inside_geofence(field_path: Path, kinematic: Any) -> None:
    f = load_field(field_path)
    lines: list[tuple[str, str]] = []
    with ardupilot(f, SPEEDUP) as sitl:
        v = vehicle(f, sitl.connect, lines)
        eyes = None
        try:
            v.open_link()  # the first client boots SITL; connect at once: the 0, 0 case
            assert sitl.observer is not None
            eyes = Observer(sitl.observer)
            r = run_mission(config(field_path), vehicle=v)
            assert_landed_home(f, eyes)
            assert_inside_geofence(f, eyes)
        finally:
            v.close()
            if eyes is not None:
                eyes.close()
    assert r.observed == kinematic.observed and r.classes == kinematic.classes
    said = [m for _, m in lines]
    assert any("0, 0" in m for m in said)  # it waited through ArduPilot's no-origin reports
    arming = [m for p, m in lines if p == "arming" and m.startswith("arming refused")]
    assert len(arming) == len(set(arming)) >= 1  # each PreArm reason once
    phases = [p for p, _ in lines]
    for p in ("connect", "position", "battery", "arming", "takeoff", "home", "rtl", "landed"):
        assert p in phases


def test_tcp_link_cut_for_5_s_is_survived(field_path: Path, kinematic: Any) -> None:
    f = load_field(field_path)
    lines: list[tuple[str, str]] = []
    with ardupilot(f, SPEEDUP) as sitl:
        relay = TcpRelay(sitl.port)
        eyes = None
        # at SPEEDUP the 5 s cut is 50 s or more of hovering for the autopilot, whose battery (read
        # in mAh) then sometimes falls below the home reserve: a correct RTL, but not what this test
        # is about. A battery counted in metres of flight (--battery-m) is not drained by the hover.
        v = vehicle(f, relay.connect, lines, battery_capacity_m=100_000.0)

        def progress(m: Any) -> None:
            if len(m.observed) == 3 and not relay.cuts:
                relay.cut(5.0)

        try:
            v.open_link()
            assert sitl.observer is not None
            eyes = Observer(sitl.observer)
            r = run_mission(config(field_path), vehicle=v, progress=progress)
            assert_landed_home(f, eyes)
        finally:
            v.close()
            relay.close()
            if eyes is not None:
                eyes.close()
    assert relay.cuts == 1 and v.reconnects >= 1
    assert any("link lost" in m for _, m in lines) and any("link back" in m for _, m in lines)
    assert r.observed == kinematic.observed


def _uavmap(*args: str) -> list[str]:
    return [sys.executable, "-m", "uavmap", "mission", *args]


def _events(journal: Path) -> list[dict[str, Any]]:
    return [json.loads(s) for s in journal.read_text().splitlines() if s.endswith("}")]


def test_killed_mission_resumes_from_its_journal(field_path: Path, kinematic: Any, tmp_path: Path) -> None:
    f = load_field(field_path)
    out = tmp_path / "run"
    journal = out / "journal.jsonl"
    common = ["--vehicle", "mavlink", "--quiet"]
    with ardupilot(f, SPEEDUP) as sitl:
        proc = subprocess.Popen(_uavmap("--field", str(field_path), "--seed", "0", "--strategy", "greedy",
                                        "--budget", "600", "--stop-at", "0.2", "--out", str(out),
                                        "--connect", sitl.connect, *common), stderr=subprocess.PIPE)
        deadline = time.monotonic() + 120.0
        while time.monotonic() < deadline and proc.poll() is None:
            if journal.exists() and sum(e["event"] == "observation" for e in _events(journal)) >= 4:
                break
            time.sleep(0.05)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
        before = _events(journal)
        assert sum(e["event"] == "observation" for e in before) >= 4
        assert not any(e["event"] == "end" for e in before)
        assert sitl.observer is not None
        eyes = Observer(sitl.observer)
        try:
            assert eyes.wait(lambda: eyes.armed is True, 10.0)  # still flying, abandoned in GUIDED
            done = subprocess.run(_uavmap("--resume", str(journal), "--connect", sitl.connect, *common),
                                  capture_output=True, text=True, timeout=180)
            assert done.returncode == 0, done.stderr
            assert_landed_home(f, eyes)
        finally:
            eyes.close()
    events = _events(journal)
    observed = [e["plot"] for e in events if e["event"] == "observation"]
    assert observed == kinematic.observed
    said = [e["message"] for e in events if e["event"] == "vehicle"]
    assert any("taking it over (resuming" in m for m in said)
    assert events[-1]["event"] == "end"
    phases = {e["phase"] for e in events if e["event"] == "vehicle"}
    assert {"connect", "position", "arming", "takeoff", "observe", "rtl", "landed", "resume"} <= phases


CAPACITY_MAH = 1500.0


def test_camera_levels_and_a_reserve_that_covers_rtl_on_ardupilots_battery(field_path: Path,
                                                                           tmp_path: Path) -> None:
    """One flight for two things: a camera mission reaches each picture's altitude, and the reserve,
    priced from ArduPilot's RTL parameters, sends it home with battery to spare as a normal stop."""
    f = load_field(field_path)
    cam = preset("rgb")
    journal = tmp_path / "journal.jsonl"
    with ardupilot(f, SPEEDUP) as sitl:
        eyes = Observer(sitl.connect)  # SERIAL0 boots SITL and sets the battery; the mission flies on SERIAL1
        try:
            assert eyes.wait(lambda: eyes.armed is not None, 15.0)
            eyes.set_param("BATT_CAPACITY", CAPACITY_MAH)
            cfg = ["--field", str(field_path), "--seed", "0", "--strategy", "camera-greedy",
                   "--camera", "rgb", "--budget", "600", "--journal", str(journal), "--vehicle", "mavlink",
                   "--connect", str(sitl.observer)]
            done = subprocess.run(_uavmap(*cfg), capture_output=True, text=True, timeout=180)
            assert_landed_home(f, eyes)
            assert eyes.wait(lambda: eyes.consumed_mah is not None, 5.0)
            consumed = eyes.consumed_mah
            followed = set(eyes.target_alts)
        finally:
            eyes.close()
    assert done.returncode == 0, done.stderr  # a normal stop, not a vehicle error
    assert "Traceback" not in done.stderr and "stopped: the vehicle went home: battery" in done.stdout
    events = _events(journal)
    said = [(e["phase"], e["message"]) for e in events if e["event"] == "vehicle"]
    assert ("battery", f"{CAPACITY_MAH:g} mAh (the autopilot's BATT_CAPACITY); metres left = mAh left x "
                       "metres per mAh flown so far (before 10 m: endurance at the present draw x cruise "
                       "speed)") in said
    assert any("RTL climbs to 15 m" in m and "(the autopilot's parameters)" in m for _, m in said)
    assert [p for p, _ in said][-3:] == ["battery", "rtl", "landed"]
    assert events[-1]["event"] == "end" and "home reserve" in events[-1]["stop_reason"]
    pictures = [e for e in events if e["event"] == "observation"]
    levels = {e["level"] for e in pictures}
    assert len(pictures) >= 3 and len(levels) >= 2  # sent home mid-mission, after pictures at two heights
    for e in pictures:  # ArduPilot's own reported height above home at each picture
        assert abs(e["alt"] - cam.levels[e["level"]].altitude_m) <= 0.5
    for n in levels:  # the targets ArduPilot followed had each level's height
        assert any(abs(a - cam.levels[n].altitude_m) < 0.2 for a in followed), (n, sorted(followed))
    assert consumed is not None and consumed < CAPACITY_MAH  # RTL and landing were paid for
