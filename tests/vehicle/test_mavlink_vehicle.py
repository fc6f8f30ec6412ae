"""MavlinkVehicle flies the simulator through the Vehicle interface, failsafes included."""

from __future__ import annotations

import math
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from sims import MavlinkSim, SimConfig
from uavmap.errors import InputError
from uavmap.field import Field, GeoReference
from uavmap.vehicle import VehicleError, open_vehicle
from uavmap.vehicle.launch import start_sitl
from uavmap.vehicle.mavlink import BatteryReserveError, MavlinkVehicle
from uavmap.vehicle.signing import signing_key_bytes

pytestmark = pytest.mark.timeout(90)
RTL_CMD = 20  # MAV_CMD_NAV_RETURN_TO_LAUNCH
GEO = GeoReference(43.5296, 1.4990, 0.0, 10.0)


def small_field(**kw: Any) -> Field:
    return Field.grid(8, 6, 3.0, geo=GEO, **kw)


def make_sim(field: Field, **kw: Any) -> MavlinkSim:
    lat, lon = field.wgs84(field.home)
    kw.setdefault("speedup", 20.0)
    kw.setdefault("prearm_s", 2.0)
    sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], home_lat=lat, home_lon=lon, **kw))
    sim.start_thread()
    return sim


@pytest.fixture
def flight() -> Iterator[tuple[Field, MavlinkSim, MavlinkVehicle]]:
    f = small_field()
    sim = make_sim(f)
    v = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", hover_s=0.02)
    yield f, sim, v
    v.close()
    sim.stop()


def test_start_goto_observe_return_home(flight: tuple[Field, MavlinkSim, MavlinkVehicle]) -> None:
    f, sim, v = flight
    v.start()
    assert sim.armed and sim.mode == 4 and abs(sim.pos[2] - 10.0) < 0.3
    assert any(t.startswith("PreArm:") for t in sim.statustexts) or sim.t_sim > 2.0
    legs = 0.0
    prev = f.centers[f.home]
    for plot in (9, 30, 47):
        x, y = f.centers[plot]
        v.goto(float(x), float(y))
        px, py = v.position()
        assert abs(px - x) <= 0.5 and abs(py - y) <= 0.5
        assert f.plot_at(px, py) == plot
        v.observe(3.6)
        legs += float(((f.centers[plot] - prev) ** 2).sum() ** 0.5)
        prev = f.centers[plot]
    assert v.distance_m == pytest.approx(legs, abs=1.5)
    assert v.energy_m == pytest.approx(v.distance_m + 3 * 3.6)
    v.return_home()
    assert not sim.armed and sim.landed and abs(sim.pos[0]) < 0.01
    accepted = [t for t in sim.targets if t.accepted]
    assert accepted and all(t.kind == "SET_POSITION_TARGET_GLOBAL_INT" for t in accepted)


def test_geofence_refuses_before_sending(flight: tuple[Field, MavlinkSim, MavlinkVehicle]) -> None:
    f, sim, v = flight
    v.start()
    with pytest.raises(VehicleError, match="geofence"):
        v.goto(24.0 + 30.0, 5.0)
    for alt in (500.0, 0.5, float("nan")):  # and the altitude fence, (1, 120] m above home
        with pytest.raises(VehicleError, match="altitude fence"):
            v.goto(5.0, 5.0, alt)
    assert not sim.targets
    assert f.distance_outside(1.0, 1.0) == 0.0
    assert f.distance_outside(-4.0, 1.0) == pytest.approx(4.0)


def test_field_without_geo_reference_is_one_line_input_error() -> None:
    with pytest.raises(InputError, match=r"\[field.geo\]") as e:
        MavlinkVehicle(Field.grid(3, 3, 3.0), "tcp:127.0.0.1:9")
    assert "\n" not in str(e.value)
    with pytest.raises(InputError, match="geo-reference"):
        open_vehicle("sitl", field=Field.grid(3, 3, 3.0))


def test_unreachable_connection_fails_clearly_and_quickly() -> None:
    import socket

    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()  # nothing listens there now
    v = MavlinkVehicle(small_field(), f"tcp:127.0.0.1:{port}", connect_timeout_s=1.0)
    t = time.monotonic()
    with pytest.raises(InputError, match=f"no MAVLink vehicle answered at tcp:127.0.0.1:{port}"):
        v.start()
    assert time.monotonic() - t < 4.0
    with pytest.raises(InputError, match="connection string"):
        MavlinkVehicle(small_field(), "tcp:no-port-here", connect_timeout_s=0.5).start()


def test_never_leaving_prearm_gives_up_with_the_reason() -> None:
    f = small_field()
    sim = make_sim(f, prearm_s=1e9)
    v = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", arm_timeout_s=1.0)
    try:
        with pytest.raises(VehicleError, match=r"arm for 1 s \(--arm-timeout\): Need Position Estimate"):
            v.start()
    finally:
        v.close()
        sim.stop()


def test_link_cut_holds_reconnects_and_resumes() -> None:
    f = small_field()
    sim = make_sim(f, speedup=5.0, prearm_s=0.5)
    lines: list[str] = []
    v = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", hover_s=0.02, log=lambda _p, line: lines.append(line))
    try:
        v.start()
        x, y = f.centers[47]
        sent: list[int] = []
        sim.hub.cut(0.0)
        import threading

        def cut_later() -> None:
            time.sleep(0.3)
            sent.append(len(sim.targets))
            sim.hub.cut(3.0)

        threading.Thread(target=cut_later, daemon=True).start()
        v.goto(float(x), float(y))
        assert v.reconnects >= 1
        assert any("link lost" in s for s in lines)
        assert f.plot_at(*v.position()) == 47
        v.return_home()
    finally:
        v.close()
        sim.stop()


def test_battery_below_home_reserve_sends_it_home() -> None:
    f = small_field()
    sim = make_sim(f, battery_m=150.0)
    lines: list[tuple[str, str]] = []
    v = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", hover_s=0.02, reserve_m=20.0,
                       log=lambda phase, line: lines.append((phase, line)))
    try:
        v.start()
        assert v.battery_capacity_m == 150.0  # read from the SIM_BATT_M parameter
        assert ("battery", "150 m of flight (the simulator's SIM_BATT_M); metres left = % left x "
                           "capacity") in lines
        with pytest.raises(BatteryReserveError, match="home reserve"):
            for _ in range(20):
                for plot in (47, 0):
                    v.goto(*map(float, f.centers[plot]))
        # sent home (RTL) and waited for the landing, with battery left: not the simulator's own LAND
        assert sim.counters.get(f"cmd_{RTL_CMD}", 0) >= 1
        assert sim.landed and not sim.armed and sim.copter.failsafe == ""
        assert math.hypot(sim.pos[0], sim.pos[1]) < 1.0
        assert [p for p, _ in lines][-2:] == ["rtl", "landed"]
    finally:
        v.close()
        sim.stop()


def test_signing_key_flies_a_signing_sim() -> None:
    assert signing_key_bytes("ab" * 32) == bytes.fromhex("ab" * 32)
    f = small_field()
    sim = make_sim(f, signing_key="field-key")
    try:
        bad = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", arm_timeout_s=0.5, position_timeout_s=1.0,
                             command_retries=2)
        with pytest.raises(VehicleError, match="signing"):
            bad.start()
        bad.close()
        assert not sim.armed and sim.hub.stats.unsigned_refused > 0
        good = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", signing_key="field-key", hover_s=0.02)
        good.start()
        good.goto(*map(float, f.centers[10]))
        assert sim.armed
        good.return_home()
        good.close()
    finally:
        sim.stop()


def test_twenty_percent_loss_still_flies() -> None:
    f = small_field()
    sim = make_sim(f, loss=0.2, seed=3)
    v = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", hover_s=0.02)
    try:
        v.start()
        for plot in (5, 40, 23):
            v.goto(*map(float, f.centers[plot]))
            assert f.plot_at(*v.position()) == plot
        v.return_home()
        assert sim.hub.stats.rx_lost > 0 and sim.hub.stats.tx_lost > 0
    finally:
        v.close()
        sim.stop()


def test_start_sitl_subprocess_and_open_vehicle(tmp_path: Path) -> None:
    f = small_field()
    record = tmp_path / "targets.jsonl"
    with start_sitl(f, speedup=20.0, record=record) as sitl:
        v = MavlinkVehicle(f, sitl.connect, hover_s=0.02)
        v.start()
        v.goto(*map(float, f.centers[12]))
        v.return_home()
        v.close()
    assert sitl.process.poll() is not None
    assert record.read_text().count("SET_POSITION_TARGET_GLOBAL_INT") >= 1
    v2 = open_vehicle("sitl", field=f, speedup=20.0)
    assert isinstance(v2, MavlinkVehicle) and v2.process is not None
    process = v2.process
    assert v2.connect == process.connect
    v2.close()
    assert process.process.poll() is not None


def test_sitl_cli_bad_input_exits_2(tmp_path: Path) -> None:
    nogeo = tmp_path / "nogeo.toml"
    nogeo.write_text('[field]\nwidth = 3\nheight = 3\n')
    root = Path(__file__).resolve().parent.parent
    r = subprocess.run([sys.executable, "-m", "uavmap", "sitl", "--field", str(nogeo)], cwd=root,
                       capture_output=True, text=True, timeout=30)
    assert r.returncode == 2 and "[field.geo]" in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    r = subprocess.run([sys.executable, "-m", "uavmap", "sitl", "--loss", "1.5"], cwd=root,
                       capture_output=True, text=True, timeout=30)
    assert r.returncode == 2 and "--loss" in r.stderr


def test_connected_at_boot_waits_for_a_position_and_says_each_prearm_reason_once() -> None:
    f = small_field()
    sim = make_sim(f, speedup=10.0, prearm_s=8.0)  # origin at 4 s simulated, armable at 8 s
    lines: list[tuple[str, str]] = []
    v = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", hover_s=0.02,
                       log=lambda phase, line: lines.append((phase, line)))
    try:
        v.start()
        assert sim.armed and sim.t_sim >= 8.0
        v.return_home()
    finally:
        v.close()
        sim.stop()
    waits = [m for p, m in lines if p == "position" and m.startswith("waiting")]
    assert any("0, 0" in m for m in waits) and len(waits) == len(set(waits))
    refused = [m for p, m in lines if p == "arming" and m.startswith("arming refused")]
    assert refused == ["arming refused: Need Position Estimate"]  # refused many times, said once
    assert sim.counters["cmd_400"] > 1  # MAV_CMD_COMPONENT_ARM_DISARM, retried
    phases = [p for p, _ in lines]
    assert phases.index("position") < phases.index("arming") < phases.index("takeoff") < phases.index("rtl")


def test_an_armed_vehicle_is_refused_unless_take_over() -> None:
    f = small_field()
    sim = make_sim(f)
    first = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", hover_s=0.02)
    lines: list[str] = []
    try:
        first.start()  # someone else's flight: armed, in GUIDED, 10 m up
        first.close()
        other = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", hover_s=0.02)
        with pytest.raises(VehicleError, match=r"already armed \(mode GUIDED.*give --take-over") as e:
            other.start()
        other.close()
        assert "\n" not in str(e.value)
        n_targets = len(sim.targets)
        ours = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", hover_s=0.02, take_over=True,
                              log=lambda _p, line: lines.append(line))
        ours.start()
        ours.goto(*map(float, f.centers[20]))
        ours.return_home()
        ours.close()
    finally:
        sim.stop()
    assert any("taking it over (--take-over)" in s for s in lines)
    assert len(sim.targets) > n_targets and sim.landed  # only the one asked to took it over


def test_bad_vehicle_options_are_one_line_input_errors() -> None:
    f = small_field()
    cases = (({"arm_timeout_s": 0.0}, "--arm-timeout"), ({"battery_capacity_m": -5.0}, "--battery-m"))
    for kw, name in cases:
        with pytest.raises(InputError, match=name) as e:
            MavlinkVehicle(f, "tcp:127.0.0.1:9", **kw)  # type: ignore[arg-type]
        assert "\n" not in str(e.value)
